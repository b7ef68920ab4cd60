// Centerline: arc length, projection onto a sampled arc, continuous tangent.
#include <gtest/gtest.h>

#include <cmath>

#include "core/beam_element.h"
#include "core/centerline.h"
#include "core/centerline_lanes.h"

using namespace braid;

TEST(Centerline, ArcLengthProjectionTangent) {
  const Real R = 10e-3;
  std::vector<Vec3> p;
  const int n = 400;
  for (int i = 0; i <= n; ++i) {
    const Real phi = -0.5 + i * (1.0 / n);
    p.emplace_back(R * (1 - std::cos(phi)), 0, R * std::sin(phi));
  }
  Centerline c(p, -0.5 * 2 * R * n * std::sin(0.5 / n));  // s = 0 at the midpoint
  EXPECT_NEAR(c.length(), R * 1.0, 1e-8);  // chord polygon: R(1 - 1/(24 n^2))
  const Vec3 inward(std::cos(0.2), 0, -std::sin(0.2));
  const auto pr = c.project(Vec3(R * (1 - std::cos(0.2)), 0, R * std::sin(0.2)) + 1e-4 * inward);
  EXPECT_NEAR(pr.distance, 1e-4, 1e-8);
  // the fast projection agrees with the exhaustive one for points within the tube
  for (int k = 0; k < 200; ++k) {
    const Real phi = -0.6 + 1.2 * k / 199.0;
    const Vec3 q(R * (1 - std::cos(phi)) + 2e-3 * std::sin(7.0 * k), 1e-3 * std::cos(3.0 * k), R * std::sin(phi));
    const auto a = c.project(q), b = c.project_near(q);
    EXPECT_NEAR(a.s, b.s, 1e-15);
    EXPECT_NEAR(a.distance, b.distance, 1e-15);
  }
  EXPECT_NEAR(pr.s, R * 0.2, 2e-7);
  EXPECT_NEAR(c.point(0).norm(), 0, 1e-12);
  // tangent continuity: tiny change of s gives a tiny change of tangent
  Real worst = 0;
  for (Real s = c.s_begin(); s < c.s_end() - 1e-6; s += 1e-6)
    worst = std::max(worst, (c.tangent(s + 1e-6) - c.tangent(s)).norm());
  EXPECT_LT(worst, 1e-3);
  EXPECT_NEAR((c.tangent(0) - Vec3::UnitZ()).norm(), 0, 1e-3);
}

// The hinted descent (the catheter's per-node search) returns exactly the full scan's
// answer, from any start segment, for points within the radius of curvature, including
// points past the ends (extended end segments) and points exactly on vertices.
TEST(Centerline, HintedProjectionEqualsFullScan) {
  const Real R = 6.7e-3;  // kappa = 0.15/mm, the stress suite's extreme
  std::vector<Vec3> p;
  const int n = 300;
  for (int i = 0; i <= n; ++i) {
    const Real phi = -1.2 + 2.4 * i / n;
    p.emplace_back(R * (1 - std::cos(phi)), 0, R * std::sin(phi));
  }
  Centerline c(p, 0.0);
  const int last = n - 1;
  int mismatches = 0, count = 0;
  for (int k = 0; k < 400; ++k) {
    const Real phi = -1.4 + 2.8 * k / 399.0;  // beyond both ends too
    const Real r = 2.5e-3 * std::sin(5.0 * k);  // up to the catheter's initial radius
    const Vec3 q(R * (1 - std::cos(phi)) + r * std::cos(phi), 1.5e-3 * std::cos(3.0 * k), R * std::sin(phi) - r * std::sin(phi));
    const auto full = c.project(q);
    // hints beside the answer too (the lanes' first decisions: one down, one up, or none)
    for (int hint : {0, last / 3, last / 2, last, full.segment, full.segment - 1, full.segment + 1, full.segment - 2,
                     full.segment + 2, (full.segment + 7) % (last + 1), -1, last + 5}) {
      const auto h = c.project_from(q, hint);
      ++count;
      if (h.segment != full.segment || h.s != full.s || h.distance != full.distance || h.point != full.point)
        ++mismatches;
    }
  }
  EXPECT_EQ(mismatches, 0) << "of " << count;
  // a centerline without the lanes (built for its points only) walks to the same answers
  const Centerline plain(c.points(), c.s(), false);
  for (int k = 0; k < 100; ++k) {
    const Vec3 q(R * (1 - std::cos(0.02 * k - 1)) + 1e-3 * std::sin(3.0 * k), 1e-3 * std::cos(k), R * std::sin(0.02 * k - 1));
    const int hint = c.project(q).segment + (k % 5) - 2;
    const auto a = c.project_from(q, hint), b = plain.project_from(q, hint);
    EXPECT_TRUE(a.segment == b.segment && a.s == b.s && a.distance == b.distance && a.point == b.point) << k;
  }
  for (int i = 1; i < n; i += 37) {  // on a vertex: the lower of the two segments, as the scan
    const auto full = c.project(p[i]);
    EXPECT_EQ(c.project_from(p[i], last).segment, full.segment);
    EXPECT_EQ(c.project_from(p[i], 0).segment, full.segment);
  }
  // tangent_on / point_on agree with the searched versions inside a segment
  for (Real s = 0.1e-3; s < c.s_end(); s += 0.37e-3) {
    const int seg = c.project(c.point(s)).segment;
    EXPECT_LT((c.tangent_on(s, seg) - c.tangent(s)).norm(), 1e-12);
    EXPECT_LT((c.point_on(s, seg) - c.point(s)).norm(), 1e-15);
  }
}

// The projection's three trials in lanes (centerline_lanes.h), both builds: bitwise the
// scalar segment_param of an interior segment, written here as Centerline writes it with
// Eigen, for points on, inside and beyond segments and a NaN.
TEST(Centerline, LaneTrialsAreBitwiseTheScalarSegmentParameters) {
  const int n = 12;
  std::vector<double> soa(7 * (n + 4), 1.0);
  std::vector<Vec3> p(n + 1);
  for (int i = 0; i <= n; ++i) p[i] = Vec3(1e-3 * std::sin(0.3 * i), 2e-4 * i * i, 1e-4 * i + 3e-5 * std::cos(7.0 * i));
  for (int i = 0; i < n; ++i) {
    const Vec3 d = p[i + 1] - p[i];
    const double v[7] = {p[i].x(), p[i].y(), p[i].z(), d.x(), d.y(), d.z(), d.squaredNorm()};
    for (int k = 0; k < 7; ++k) soa[k * (n + 4) + i] = v[k];
  }
  const long w = n + 4;
  const bool avx = beam_forces_quad_vectorized();
  int compared = 0;
  for (int first = 0; first + 2 < n; ++first)
    for (int k = 0; k < 40; ++k) {
      Vec3 x = p[first + (k % 4)] + Vec3(3e-4 * std::sin(1.3 * k), 5e-4 * std::cos(2.1 * k), 2e-4 * std::sin(0.7 * k));
      if (k == 7) x = p[first + 1];
      if (k == 9) x.y() = std::nan("");
      for (int build = 0; build < (avx ? 2 : 1); ++build) {
        double t[3], d2[3];
        if (build == 0)
          centerline_lanes::trials3(soa.data(), w, first, x.data(), t, d2);
        else
          centerline_lanes::trials3_avx(soa.data(), w, first, x.data(), t, d2);
        for (int j = 0; j < 3; ++j) {
          const int i = first + j;
          const Vec3 d = p[i + 1] - p[i];
          Real tt = (x - p[i]).dot(d) / d.squaredNorm();
          tt = std::clamp(tt, Real(0), Real(1));
          const Real r2 = (x - (p[i] + tt * d)).squaredNorm();
          if (std::isnan(r2)) {
            EXPECT_TRUE(std::isnan(d2[j]) && std::isnan(t[j])) << "build " << build;
            continue;
          }
          EXPECT_EQ(t[j], tt) << "build " << build << " segment " << i << " point " << k;
          EXPECT_EQ(d2[j], r2) << "build " << build << " segment " << i << " point " << k;
          ++compared;
        }
      }
    }
  EXPECT_GT(compared, 1000);
}

// distance_up_to (the catheter's release bound): the distance to the polyline cut at
// s_max, against the full scan of an explicitly cut polyline, for cuts inside segments
// and on vertices and for points on both sides of the cut.
TEST(Centerline, DistanceUpToEqualsTheCutPolyline) {
  const Real R = 10.6e-3;  // kappa = 0.094/mm, the paper's largest
  std::vector<Vec3> p;
  const int n = 200;
  for (int i = 0; i <= n; ++i) {
    const Real phi = -2.0 + 4.0 * i / n;
    p.emplace_back(R * (1 - std::cos(phi)), 0, R * std::sin(phi));
  }
  const Centerline c(p, 0.0);
  int count = 0;
  for (Real s_max : {0.3 * c.s_end(), 0.5 * c.s_end(), c.s()[117], 0.77 * c.s_end()}) {
    std::vector<Vec3> cut;
    for (int i = 0; i < n + 1 && c.s()[i] < s_max; ++i) cut.push_back(p[i]);
    cut.push_back(c.point(s_max));
    const Centerline part(cut, 0.0);
    for (int k = 0; k < 300; ++k) {
      const Real phi = -0.8 + 1.6 * k / 299.0;  // away from the proximal end (no extension)
      const Real r = 2.5e-3 * std::sin(7.0 * k);
      const Vec3 q(R * (1 - std::cos(phi)) + r * std::cos(phi), 1e-3 * std::cos(3.0 * k), R * std::sin(phi) - r * std::sin(phi));
      const Real want = part.project(q, false).distance;
      EXPECT_NEAR(c.distance_up_to(q, s_max), want, 1e-15) << "s_max " << s_max << " k " << k;
      ++count;
    }
  }
  EXPECT_EQ(count, 1200);
  // beyond the distal end: the last segment is extended up to s_max
  const Vec3 far = p[n] + 3e-3 * (p[n] - p[n - 1]).normalized();
  EXPECT_NEAR(c.distance_up_to(far, c.s_end() + 1e-3), 2e-3, 1e-12);
}
