// SdfGrid: trilinear interpolation is exact for fields linear in x, y, z; the normal is
// the normalised gradient; the outside rule keeps the field decreasing; the gradient
// normal is the interpolant's gradient and makes the wall force (nearly) conservative,
// the paper's interpolated normal does not.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/errors.h"
#include "core/sdf_grid.h"

using namespace braid;

namespace {
SdfGrid linear_grid(const Vec3& g, Real c) {
  SdfGrid s;
  s.origin = Vec3(-1e-3, -2e-3, 0.5e-3);
  s.spacing = 0.5e-3;
  s.dims = {{5, 7, 4}};
  s.values.resize(5 * 7 * 4);
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 7; ++j)
      for (int k = 0; k < 4; ++k) s.values[s.index(i, j, k)] = g.dot(s.node(i, j, k)) + c;
  return s;
}

// The inside of a sphere (radius 1.5 mm, centre off the grid nodes) on a 0.5 mm grid.
SdfGrid sphere_grid() {
  SdfGrid s;
  s.origin = Vec3(-2.5e-3, -2.5e-3, -2.5e-3);
  s.spacing = 0.5e-3;
  s.dims = {{11, 11, 11}};
  s.values.resize(11 * 11 * 11);
  const Vec3 c(0.11e-3, -0.07e-3, 0.05e-3);
  for (int i = 0; i < 11; ++i)
    for (int j = 0; j < 11; ++j)
      for (int k = 0; k < 11; ++k) s.values[s.index(i, j, k)] = 1.5e-3 - (s.node(i, j, k) - c).norm();
  return s;
}
}  // namespace

TEST(SdfGrid, TrilinearExactForLinearField) {
  const Vec3 g = Vec3(0.3, -0.5, 0.8).normalized();
  SdfGrid s = linear_grid(g, 1e-4);
  s.validate();
  for (const Vec3& x : {Vec3(-0.7e-3, 0.1e-3, 1.1e-3), Vec3(0.9e-3, -1.9e-3, 2e-3), Vec3(0, 0, 1e-3)}) {
    ASSERT_TRUE(s.contains(x));
    Vec3 n;
    const Real v = s.value_and_normal(x, n);
    EXPECT_NEAR(v, g.dot(x) + 1e-4, 1e-15);
    EXPECT_NEAR((n - g).norm(), 0, 1e-12);
    EXPECT_NEAR(s.value(x), v, 1e-18);
    Vec3 ng;
    Real gn = 0;
    EXPECT_EQ(s.value_and_normal(x, ng, SdfGrid::Normal::kGradient, &gn), v);
    EXPECT_NEAR((ng - g).norm(), 0, 1e-12);
    EXPECT_NEAR(gn, 1, 1e-12);
  }
}

// kGradient is the direction and length of the interpolant's own gradient (central
// differences of value(), 1e-9 m, inside a cell); kInterpolated's direction is not, on a
// curved wall.
TEST(SdfGrid, GradientNormalIsTheInterpolantsGradient) {
  const SdfGrid s = sphere_grid();
  Real worst = 0, interp_off = 0;
  for (const Vec3& x : {Vec3(1.23e-3, 0.31e-3, -0.17e-3), Vec3(-0.4e-3, 1.1e-3, 0.77e-3), Vec3(0.2e-3, -0.3e-3, -1.37e-3)}) {
    const Real e = 1e-9;
    Vec3 fd;
    for (int a = 0; a < 3; ++a) fd[a] = (s.value(x + e * Vec3::Unit(a)) - s.value(x - e * Vec3::Unit(a))) / (2 * e);
    Vec3 ng, ni;
    Real gn = 0;
    s.value_and_normal(x, ng, SdfGrid::Normal::kGradient, &gn);
    s.value_and_normal(x, ni);
    worst = std::max(worst, (ng - fd.normalized()).norm() + std::abs(gn - fd.norm()));
    interp_off = std::max(interp_off, (ni - fd.normalized()).norm());
  }
  EXPECT_LT(worst, 1e-6);
  EXPECT_GT(interp_off, 1e-3);  // the paper's normal differs by more than a milliradian
}

// The wall force k delta g n (delta = r - value > 0, g = gradient_norm) around closed
// loops through the contact zone does work with the paper's interpolated normal (g = 1:
// the field has a curl) and none, to the loop's quadrature, with the gradient normal
// (the force is the gradient of 1/2 k delta^2): the reason the artery's energy ledger
// does not close with the paper's rule (docs/performance.md §21).
TEST(SdfGrid, GradientNormalMakesTheWallForceConservative) {
  const SdfGrid s = sphere_grid();
  const Real r = 0.05e-3;  // delta = r - value: > 0 within r of the wall
  auto loop_work = [&](SdfGrid::Normal mode, const Vec3& centre, const Vec3& e1, const Vec3& e2) {
    const int n = 4000;
    const Real a = 0.3e-3;
    Real w = 0;
    for (int i = 0; i < n; ++i) {
      const Real t0 = 2 * M_PI * i / n, t1 = 2 * M_PI * (i + 1) / n, tm = 0.5 * (t0 + t1);
      const Vec3 x0 = centre + a * (std::cos(t0) * e1 + std::sin(t0) * e2);
      const Vec3 x1 = centre + a * (std::cos(t1) * e1 + std::sin(t1) * e2);
      const Vec3 xm = centre + a * (std::cos(tm) * e1 + std::sin(tm) * e2);
      Vec3 nn;
      Real g = 1;
      const Real v = s.value_and_normal(xm, nn, mode, &g);
      w += std::max(Real(0), r - v) * g * nn.dot(x1 - x0);  // per unit stiffness [m^2]
    }
    return w;
  };
  Real wi = 0, wg = 0;
  const Vec3 on_wall = Vec3(0.11e-3, -0.07e-3, 0.05e-3) + 1.5e-3 * Vec3(0.6, 0.48, 0.64);
  const Vec3 radial = Vec3(0.6, 0.48, 0.64);
  for (const Vec3& t : {Vec3(0.8, -0.6, 0), Vec3(0, 0.8, -0.6)}) {
    const Vec3 e2 = radial.cross(t).normalized();
    wi = std::max(wi, std::abs(loop_work(SdfGrid::Normal::kInterpolated, on_wall, radial, e2)));
    wg = std::max(wg, std::abs(loop_work(SdfGrid::Normal::kGradient, on_wall, radial, e2)));
  }
  std::printf("[measured] loop work per unit stiffness: interpolated normal %.3e m^2, gradient %.3e m^2\n", wi, wg);
  EXPECT_GT(wi, 1e-11);
  EXPECT_LT(wg, 0.05 * wi);
}

TEST(SdfGrid, OutsideRuleDecreases) {
  SdfGrid s = linear_grid(Vec3::UnitX(), 0);
  const Vec3 inside = s.upper();
  const Vec3 out = inside + Vec3(0, 2e-3, 0);
  EXPECT_FALSE(s.contains(out));
  EXPECT_NEAR(s.value(out), s.value(inside) - 2e-3, 1e-15);
  Vec3 n;
  s.value_and_normal(out, n);
  EXPECT_NEAR((n + Vec3::UnitY()).norm(), 0, 1e-12);
}

TEST(SdfGrid, ValidateRejectsBadSizes) {
  SdfGrid s = linear_grid(Vec3::UnitX(), 0);
  s.values.pop_back();
  EXPECT_THROW(s.validate(), InputError);
}
