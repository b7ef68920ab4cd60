// Straight-arc-straight centerline: length, curvature, tangent continuity, s = 0 at the
// arc midpoint.
#include <gtest/gtest.h>

#include <cmath>

#include "core/artery_geometry.h"
#include "core/errors.h"

using namespace braid;

TEST(ArteryGeometry, LengthAndOrigin) {
  for (Real kappa_mm : {0.0, 0.025, 0.094}) {
    ArteryParams p;
    p.curvature = kappa_mm * 1e3;
    const CenterlineSamples c = artery_centerline(p);
    EXPECT_NEAR(c.s.front(), -0.5 * p.arc_length - p.proximal_length, 1e-15);
    EXPECT_NEAR(c.s.back(), 0.5 * p.arc_length + p.distal_length, 1e-15);
    Real poly = 0;
    for (size_t i = 1; i < c.s.size(); ++i) {
      EXPECT_LE(c.s[i] - c.s[i - 1], p.sample_spacing * (1 + 1e-9));
      poly += (c.point[i] - c.point[i - 1]).norm();
    }
    // chord polygon: shorter than the arc by a kappa^2 h^2 / 24 fraction
    EXPECT_NEAR(poly, c.s.back() - c.s.front(),
                p.curvature * p.curvature * p.sample_spacing * p.sample_spacing * p.arc_length / 24 + 1e-12);
    const auto it = std::find(c.s.begin(), c.s.end(), 0.0);
    ASSERT_NE(it, c.s.end()) << "s = 0 is a sample";
    const size_t i0 = it - c.s.begin();
    EXPECT_LT(c.point[i0].norm(), 1e-15);
    EXPECT_LT((c.tangent[i0] - Vec3::UnitZ()).norm(), 1e-15);
    for (const auto& x : c.point) {
      EXPECT_GE(x.x(), -1e-15) << "bends towards +x";
      EXPECT_EQ(x.y(), 0.0) << "x-z plane";
    }
  }
}

TEST(ArteryGeometry, CurvatureOfTheArc) {
  ArteryParams p;
  p.curvature = 94;  // 0.094 / mm
  const Vec3 centre(1 / p.curvature, 0, 0);
  for (int k = -9; k <= 9; ++k) {
    const Real s = 0.05 * k * p.arc_length;
    EXPECT_NEAR((artery_point(p, s) - centre).norm(), 1 / p.curvature, 1e-12);
    // discrete curvature |dt/ds|
    const Real h = 1e-6;
    const Vec3 dt = (artery_tangent(p, s + h) - artery_tangent(p, s - h)) / (2 * h);
    EXPECT_NEAR(dt.norm(), p.curvature, 1e-4 * p.curvature);
    const Vec3 dx = (artery_point(p, s + h) - artery_point(p, s - h)) / (2 * h);
    EXPECT_LT((dx - artery_tangent(p, s)).norm(), 1e-6);
  }
  // straight parts: zero curvature, tangent = end tangent
  for (Real s : {-0.02, 0.02}) {
    const Vec3 t0 = artery_tangent(p, s), t1 = artery_tangent(p, s + 1e-3);
    EXPECT_LT((t0 - t1).norm(), 1e-15);
    const Vec3 dx = (artery_point(p, s + 1e-4) - artery_point(p, s - 1e-4)) / 2e-4;
    EXPECT_LT((dx - t0).norm(), 1e-9);
  }
}

TEST(ArteryGeometry, TangentAndPositionContinuousAtTheArcEnds) {
  ArteryParams p;
  p.curvature = 94;
  for (Real end : {-0.5 * p.arc_length, 0.5 * p.arc_length}) {
    const Real e = 1e-9;
    EXPECT_LT((artery_point(p, end + e) - artery_point(p, end - e)).norm(), 3e-9);
    EXPECT_LT((artery_tangent(p, end + e) - artery_tangent(p, end - e)).norm(), 1e-6);
  }
  const CenterlineSamples c = artery_centerline(p);
  for (size_t i = 1; i < c.s.size(); ++i)  // turning per sample <= kappa h
    EXPECT_LE(std::acos(std::min(1.0, c.tangent[i].dot(c.tangent[i - 1]))),
              p.curvature * (c.s[i] - c.s[i - 1]) + 1e-7);
}

TEST(ArteryGeometry, RejectsImpossibleInput) {
  ArteryParams p;
  p.curvature = -1;
  EXPECT_THROW(artery_centerline(p), InputError);
  p.curvature = 600;  // radius 1.7 mm < lumen radius 2 mm
  EXPECT_THROW(artery_centerline(p), InputError);
}
