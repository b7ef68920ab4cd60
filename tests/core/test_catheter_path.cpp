// CatheterPath: straight at bend 0, the artery at bend 1, the anchor and arc length kept,
// and for a straight-arc-straight artery an intermediate bend is an arc of curvature
// bend * kappa.
#include <gtest/gtest.h>

#include <cmath>

#include "core/catheter_path.h"

using namespace braid;

namespace {
// Straight-arc-straight in the x-z plane, arc midpoint at the origin, tangent +z there.
std::vector<Vec3> sas(Real kappa, Real arc, Real straight, int n_per_mm) {
  std::vector<Vec3> p;
  const Real total = arc + 2 * straight;
  const int n = static_cast<int>(total * 1e3 * n_per_mm);
  for (int i = 0; i <= n; ++i) {
    const Real s = -0.5 * total + total * i / n;
    const Real sa = std::clamp(s, -0.5 * arc, 0.5 * arc);
    Vec3 c = kappa > 0 ? Vec3((1 - std::cos(kappa * sa)) / kappa, 0, std::sin(kappa * sa) / kappa)
                       : Vec3(0, 0, sa);
    const Vec3 t(std::sin(kappa * sa), 0, std::cos(kappa * sa));
    p.push_back(c + (s - sa) * t);
  }
  return p;
}
}  // namespace

TEST(CatheterPath, StraightToArteryKeepingAnchor) {
  const Real kappa = 94.0;  // 0.094 1/mm
  const auto pts = sas(kappa, 22e-3, 15e-3, 20);
  Centerline artery(pts, -(0.5 * 22e-3 + 15e-3));
  ASSERT_NEAR(artery.point(0).norm(), 0, 1e-6);
  CatheterPath path(artery, 0.0);
  const Centerline c0 = path.at(0), c1 = path.at(1), ch = path.at(0.5);
  for (Real s = -20e-3; s <= 20e-3; s += 1e-3) {
    EXPECT_NEAR((c1.point(s) - artery.point(s)).norm(), 0, 1e-12);
    const Vec3 q = c0.point(s);
    EXPECT_NEAR(q.x(), 0, 1e-7);  // polygon s vs exact arc length: ~1e-8 m
    EXPECT_NEAR(q.z(), s, 1e-7);
  }
  EXPECT_NEAR(ch.point(0).norm(), 0, 1e-7);
  EXPECT_NEAR(c0.length(), artery.length(), 1e-12);
  // half bend: the arc part has curvature kappa/2 (three points on it)
  const Vec3 a = ch.point(-8e-3), b = ch.point(0), c = ch.point(8e-3);
  const Real A = (b - a).norm(), B = (c - b).norm(), C = (c - a).norm();
  const Real area2 = ((b - a).cross(c - a)).norm();
  EXPECT_NEAR(2 * area2 / (A * B * C), 0.5 * kappa, 0.01 * kappa);
}
