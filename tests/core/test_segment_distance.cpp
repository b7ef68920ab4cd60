// segment_closest: against a reference minimisation on random segments (at the wire
// scale 1e-4 m and at 1e-8 / 1e3 m), parallel overlaps (midpoint rule), disjoint parallel
// segments, degenerate (point) segments, intersecting segments.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "core/segment_distance.h"

using namespace braid;

namespace {

// Distance from point x to segment [q0, q1].
Real point_segment(const Vec3& x, const Vec3& q0, const Vec3& q1) {
  const Vec3 d = q1 - q0;
  const Real L2 = d.squaredNorm();
  const Real t = L2 > 0 ? std::clamp((x - q0).dot(d) / L2, Real(0), Real(1)) : Real(0);
  return (x - q0 - t * d).norm();
}

// Reference: golden-section search over s of the convex function dist(P(s), Q).
Real reference_distance(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1) {
  auto f = [&](Real s) { return point_segment(p0 + s * (p1 - p0), q0, q1); };
  Real a = 0, b = 1;
  const Real g = (std::sqrt(5.0) - 1) / 2;
  for (int i = 0; i < 200; ++i) {
    const Real c = b - g * (b - a), d = a + g * (b - a);
    (f(c) < f(d) ? b : a) = (f(c) < f(d) ? d : c);
  }
  return std::min({f(0.5 * (a + b)), f(0), f(1)});
}

}  // namespace

TEST(SegmentDistance, RandomAgainstReferenceAtSeveralScales) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<Real> u(-1, 1);
  for (Real scale : {1e-8, 1.5e-4, 1e3}) {
    Real worst = 0;
    for (int k = 0; k < 2000; ++k) {
      const Vec3 p0(u(rng), u(rng), u(rng)), p1(u(rng), u(rng), u(rng));
      const Vec3 q0(u(rng), u(rng), u(rng)), q1(u(rng), u(rng), u(rng));
      const SegmentClosest r = segment_closest(scale * p0, scale * p1, scale * q0, scale * q1);
      const Real ref = reference_distance(scale * p0, scale * p1, scale * q0, scale * q1);
      worst = std::max(worst, std::abs(r.distance - ref) / scale);
      // The returned points are on the segments and realise the distance.
      EXPECT_GE(r.s, 0);
      EXPECT_LE(r.s, 1);
      EXPECT_GE(r.t, 0);
      EXPECT_LE(r.t, 1);
      EXPECT_NEAR((r.point_p - r.point_q).norm(), r.distance, 1e-14 * scale);
    }
    EXPECT_LT(worst, 1e-9) << "scale " << scale;
  }
}

TEST(SegmentDistance, ParallelOverlapGivesMidpoint) {
  const Real l = 1.5e-4, g = 3.9e-5;
  // Q is P shifted by 0.3 l along the axis and g sideways: overlap s in [0.3, 1].
  const SegmentClosest r = segment_closest(Vec3(0, 0, 0), Vec3(l, 0, 0), Vec3(0.3 * l, g, 0), Vec3(1.3 * l, g, 0));
  EXPECT_NEAR(r.s, 0.65, 1e-12);
  EXPECT_NEAR(r.t, 0.35, 1e-12);
  EXPECT_NEAR(r.distance, g, 1e-18);
  EXPECT_NEAR(r.overlap_lo, 0.3, 1e-12);
  EXPECT_NEAR(r.overlap_hi, 1.0, 1e-12);
  EXPECT_EQ(r.sin_angle, 0);
  // Anti-parallel direction gives the same point.
  const SegmentClosest r2 = segment_closest(Vec3(0, 0, 0), Vec3(l, 0, 0), Vec3(1.3 * l, g, 0), Vec3(0.3 * l, g, 0));
  EXPECT_NEAR(r2.s, 0.65, 1e-12);
  EXPECT_NEAR(r2.t, 0.65, 1e-12);
}

TEST(SegmentDistance, ParallelDisjointAndCollinear) {
  const Real l = 1.0;
  SegmentClosest r = segment_closest(Vec3(0, 0, 0), Vec3(l, 0, 0), Vec3(2, 1, 0), Vec3(3, 1, 0));
  EXPECT_NEAR(r.distance, std::sqrt(2.0), 1e-14);
  EXPECT_EQ(r.s, 1);
  EXPECT_EQ(r.t, 0);
  r = segment_closest(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(-3, 0, 0), Vec3(-1, 0, 0));  // collinear, apart
  EXPECT_NEAR(r.distance, 1, 1e-14);
  EXPECT_EQ(r.s, 0);
  EXPECT_EQ(r.t, 1);
}

TEST(SegmentDistance, DegenerateSegments) {
  SegmentClosest r = segment_closest(Vec3(1, 1, 0), Vec3(1, 1, 0), Vec3(0, 0, 0), Vec3(2, 0, 0));
  EXPECT_NEAR(r.distance, 1, 1e-14);
  EXPECT_NEAR(r.t, 0.5, 1e-14);
  r = segment_closest(Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(3, 1, 0), Vec3(3, 1, 0));
  EXPECT_NEAR(r.distance, std::sqrt(2.0), 1e-14);
  EXPECT_EQ(r.s, 1);
  r = segment_closest(Vec3(0, 0, 0), Vec3(0, 0, 0), Vec3(0, 3, 4), Vec3(0, 3, 4));
  EXPECT_NEAR(r.distance, 5, 1e-14);
  // A wire-scale point segment (1e-20 m long) is handled as a point.
  r = segment_closest(Vec3(0, 0, 0), Vec3(1e-20, 0, 0), Vec3(-1e-4, 1e-5, 0), Vec3(1e-4, 1e-5, 0));
  EXPECT_NEAR(r.distance, 1e-5, 1e-18);
}

TEST(SegmentDistance, IntersectingAndCrossing) {
  SegmentClosest r = segment_closest(Vec3(-1, 0, 0), Vec3(1, 0, 0), Vec3(0, -1, 0), Vec3(0, 1, 0));
  EXPECT_NEAR(r.distance, 0, 1e-15);
  EXPECT_NEAR(r.s, 0.5, 1e-15);
  EXPECT_NEAR(r.sin_angle, 1, 1e-15);
  r = segment_closest(Vec3(-1, 0, 0), Vec3(1, 0, 0), Vec3(0.5, -1, 0.2), Vec3(0.5, 1, 0.2));
  EXPECT_NEAR(r.distance, 0.2, 1e-15);
  EXPECT_NEAR(r.s, 0.75, 1e-15);
  EXPECT_NEAR(r.t, 0.5, 1e-15);
}

TEST(SegmentDistance, NearlyParallelIsContinuous) {
  // Turning Q through the parallel threshold must not make the distance jump.
  const Real g = 1e-5;
  Real prev = -1;
  for (Real ang = 1e-4; ang > 1e-9; ang *= 0.5) {
    const SegmentClosest r = segment_closest(Vec3(0, 0, 0), Vec3(1e-4, 0, 0), Vec3(0.2e-4, g, 0),
                                             Vec3(1.2e-4, g + ang * 1e-4, 0));
    if (prev >= 0) {
      // The parallel rule switches on at |sin| = 1e-6: a jump of at most 1e-6 x length.
      EXPECT_NEAR(r.distance, prev, 1e-6 * 1e-4);
    }
    prev = r.distance;
  }
}

// The narrow phase's reach: within it, every field equals the call without a reach; beyond
// it, distance is +inf (random segments at the stent scale, reaches around the distance).
TEST(SegmentDistance, ReachGivesTheSameAnswerOrInfinity) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<Real> u(-1.5e-4, 1.5e-4);
  auto rv = [&] { return Vec3(u(rng), u(rng), u(rng)); };
  int within = 0, beyond = 0;
  for (int k = 0; k < 2000; ++k) {
    const Vec3 p0 = rv(), p1 = rv(), q0 = rv(), q1 = rv();
    const SegmentClosest full = segment_closest(p0, p1, q0, q1);
    const Real reach = full.distance * (k % 2 ? 1.01 : 0.99);
    const SegmentClosest r = segment_closest(p0, p1, q0, q1, kParallelSin, reach);
    if (k % 2) {
      ++within;
      EXPECT_EQ(r.distance, full.distance);
      EXPECT_EQ(r.s, full.s);
      EXPECT_EQ(r.t, full.t);
      EXPECT_EQ(r.sin_angle, full.sin_angle);
      EXPECT_EQ(r.point_p, full.point_p);
    } else {
      ++beyond;
      EXPECT_EQ(r.distance, std::numeric_limits<Real>::infinity());
    }
  }
  EXPECT_EQ(within, 1000);
  EXPECT_EQ(beyond, 1000);
}

// segment_closest_gradient against central differences of segment_closest, on random
// crossing segments at the wire scale: both parameters interior, one clamped (the other
// segment's end point against a segment), and both clamped.  Central differences with
// step 1e-9 m on 1e-4 m segments are good to ~1e-7 of the derivatives.
TEST(SegmentDistance, ClosestPointGradientMatchesFiniteDifferences) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<Real> u(-1e-4, 1e-4);
  auto rnd = [&] { return Vec3(u(rng), u(rng), u(rng)); };
  int cases[3] = {0, 0, 0};  // free parameters: 2, 1, 0
  for (int trial = 0; trial < 400; ++trial) {
    Vec3 x[4] = {rnd(), rnd(), rnd(), rnd()};
    const SegmentClosest c = segment_closest(x[0], x[1], x[2], x[3]);
    if (c.sin_angle < 0.1 || !(c.distance > 1e-6)) continue;
    // skip parameters within 1e-3 of a clamp, where the difference straddles the kink
    auto near_kink = [](Real p) { return (p > 0 && p < 1e-3) || (p < 1 && p > 1 - 1e-3); };
    if (near_kink(c.s) || near_kink(c.t)) continue;
    const int n_free = (c.s > 0 && c.s < 1) + (c.t > 0 && c.t < 1);
    ++cases[2 - n_free];
    const SegmentClosestGradient g = segment_closest_gradient(x[0], x[1], x[2], x[3], c);
    const Real h = 1e-9;
    for (int i = 0; i < 4; ++i)
      for (int k = 0; k < 3; ++k) {
        Vec3 xp[4] = {x[0], x[1], x[2], x[3]}, xm[4] = {x[0], x[1], x[2], x[3]};
        xp[i][k] += h;
        xm[i][k] -= h;
        const SegmentClosest cp = segment_closest(xp[0], xp[1], xp[2], xp[3]);
        const SegmentClosest cm = segment_closest(xm[0], xm[1], xm[2], xm[3]);
        const Real ds = (cp.s - cm.s) / (2 * h), dt = (cp.t - cm.t) / (2 * h);
        const Real dd = (cp.distance - cm.distance) / (2 * h);
        const Real scale = 1 / 1e-4;  // parameters change by O(1) per segment length
        EXPECT_NEAR(g.s[i][k], ds, 1e-5 * scale + 1e-5 * std::abs(ds)) << "trial " << trial << " point " << i;
        EXPECT_NEAR(g.t[i][k], dt, 1e-5 * scale + 1e-5 * std::abs(dt)) << "trial " << trial << " point " << i;
        EXPECT_NEAR(g.distance[i][k], dd, 1e-6) << "trial " << trial << " point " << i;
      }
  }
  std::printf("[measured] gradient cases: %d with both parameters free, %d with one, %d with none\n", cases[0], cases[1],
              cases[2]);
  EXPECT_GT(cases[0], 20);
  EXPECT_GT(cases[1], 20);
  EXPECT_GT(cases[2], 5);
}
