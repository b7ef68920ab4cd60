// Centerline: arc length, projection onto a sampled arc, continuous tangent.
#include <gtest/gtest.h>

#include <cmath>

#include "core/centerline.h"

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
