// SDF grids: analytic tube vs the exact distance; tessellated tube mesh converging to the
// analytic SDF; thread-count independence.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "core/artery_geometry.h"
#include "core/mesh_distance.h"
#include "core/sdf_fill.h"
#include "core/triangle_mesh.h"

using namespace braid;

namespace {

// Exact distance from x to the straight-arc-straight centerline (arc of a circle in y = 0
// with centre (1/kappa, 0, 0), plus the two straight rays).
Real exact_axis_distance(const ArteryParams& p, const Vec3& x) {
  const Real h = 0.5 * p.arc_length, k = p.curvature;
  Real best = 1e300;
  // straight parts (rays from the arc ends outward)
  for (int side : {-1, 1}) {
    const Vec3 e = artery_point(p, side * h), t = side * artery_tangent(p, side * h);
    const Real s = std::max(0.0, (x - e).dot(t));
    best = std::min(best, (x - e - s * t).norm());
  }
  // arc: closest point on the full circle, accepted if inside the arc's angle range
  const Vec3 c(1 / k, 0, 0);
  const Vec3 d(x.x() - c.x(), 0, x.z());
  const Real ang = std::atan2(d.z(), -d.x());  // phi with x = c + (1/k)(-cos phi, 0, sin phi)
  const Real phi = std::clamp(ang, -k * h, k * h);
  best = std::min(best, (x - artery_point(p, phi / k)).norm());
  return best;
}

}  // namespace

TEST(SdfFill, AnalyticTubeMatchesExactDistance) {
  ArteryParams p;
  p.curvature = 94;
  const CenterlineSamples c = artery_centerline(p);
  const std::vector<Real> radius(c.s.size(), 0.5 * p.diameter);
  const TubeDistance tube(c.point, radius, 0.1);
  Vec3 lo = Vec3::Constant(1e9), hi = -lo;
  for (const auto& x : c.point) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  SdfGrid g = sdf_grid_box(lo - Vec3::Constant(2e-3), hi + Vec3::Constant(2e-3), 0.25e-3, 1e-3);
  fill_sdf(g, tube);
  std::mt19937 rng(11);
  Real max_node = 0, max_interp = 0;
  for (int trial = 0; trial < 5000; ++trial) {
    const int i = rng() % g.dims[0], j = rng() % g.dims[1], k = rng() % g.dims[2];
    const Vec3 x = g.node(i, j, k);
    const Real exact = 0.5 * p.diameter - exact_axis_distance(p, x);
    // at nodes: only the polyline chord error kappa h^2 / 8 = 1.2e-7 m
    max_node = std::max(max_node, std::abs(g.values[g.index(i, j, k)] - exact));
    // trilinear interpolation near the wall (where contact happens)
    std::uniform_real_distribution<Real> u(0, 1);
    const Vec3 y = x + g.spacing * Vec3(u(rng), u(rng), u(rng));
    const Real ey = 0.5 * p.diameter - exact_axis_distance(p, y);
    if (std::abs(ey) < 0.5e-3 && g.contains(y)) max_interp = std::max(max_interp, std::abs(g.value(y) - ey));
  }
  std::printf("analytic tube: max error at nodes %.3g m, trilinear near the wall %.3g m (h = 0.25 mm)\n",
              max_node, max_interp);
  EXPECT_LT(max_node, 2e-7);
  EXPECT_LT(max_interp, 8e-6);  // ~ h^2 / (8 rho), rho >= 1.5 mm: 5.2e-6
}

// Tube mesh with n vertices around and rings spaced ~ 2 pi r / n: its SDF converges to the
// analytic tube's at second order (polygon sagitta r (1 - cos(pi / n))).
TEST(SdfFill, TessellatedTubeConvergesToAnalytic) {
  ArteryParams p;
  p.curvature = 50;
  p.proximal_length = p.distal_length = 5e-3;
  const Real r = 0.5 * p.diameter;
  std::vector<Real> err;
  std::vector<int> ns = {8, 16, 32, 64};
  std::mt19937 rng(2);
  std::vector<Vec3> pts;
  std::uniform_real_distribution<Real> us(-0.011, 0.011), ur(0, 1);
  for (int t = 0; t < 2000; ++t) {  // points in the arc part, |sdf| < 1 mm
    const Real s = us(rng);
    const Vec3 c = artery_point(p, s), tt = artery_tangent(p, s);
    const Vec3 a = tt.unitOrthogonal(), b = tt.cross(a);
    const Real ang = 2 * M_PI * ur(rng), rho = r + (2 * ur(rng) - 1) * 1e-3;
    pts.push_back(c + rho * (std::cos(ang) * a + std::sin(ang) * b));
  }
  for (int n : ns) {
    p.sample_spacing = 2 * M_PI * r / n;
    const CenterlineSamples c = artery_centerline(p);
    const TriangleMesh m = tube_mesh(c.point, c.tangent, std::vector<Real>(c.s.size(), r), n);
    const MeshDistance md(m);
    Real e = 0;
    for (const auto& x : pts) e = std::max(e, std::abs(md.signed_distance(x) - (r - exact_axis_distance(p, x))));
    err.push_back(e);
  }
  for (size_t i = 1; i < ns.size(); ++i) {
    const Real rate = std::log(err[i - 1] / err[i]) / std::log(2.0);
    std::printf("tube mesh n = %d: max |mesh SDF - analytic| = %.3g m, rate %.2f\n", ns[i], err[i], rate);
    EXPECT_GT(rate, 1.7);
  }
  EXPECT_LT(err.back(), 2 * r * (1 - std::cos(M_PI / 64)));
}

TEST(SdfFill, MeshGridMatchesDirectQueriesAndIsThreadIndependent) {
  ArteryParams p;
  p.curvature = 94;
  p.proximal_length = p.distal_length = 3e-3;
  p.sample_spacing = 0.3e-3;
  const CenterlineSamples c = artery_centerline(p);
  const TriangleMesh m = tube_mesh(c.point, c.tangent, std::vector<Real>(c.s.size(), 2e-3), 24);
  const MeshDistance md(m);
  Vec3 lo, hi;
  bounds(m, lo, hi);
  SdfGrid g1 = sdf_grid_box(lo, hi, 0.5e-3, 1e-3), g2 = g1;
  omp_set_num_threads(1);
  fill_sdf(g1, md);
  omp_set_num_threads(2);
  fill_sdf(g2, md);
  EXPECT_EQ(g1.values, g2.values);
  for (int i = 0; i < g1.dims[0]; i += 3)
    for (int j = 0; j < g1.dims[1]; j += 3)
      for (int k = 0; k < g1.dims[2]; k += 5)
        ASSERT_EQ(g1.values[g1.index(i, j, k)], md.signed_distance(g1.node(i, j, k)));
}

TEST(SdfFill, GridBoxCoversBoundsPlusPadding) {
  const SdfGrid g = sdf_grid_box(Vec3(0, 0, 0), Vec3(1e-3, 2e-3, 3e-3), 0.3e-3, 0.5e-3);
  EXPECT_LE(g.origin.x(), -0.5e-3 + 1e-15);
  EXPECT_GE(g.upper().x(), 1.5e-3 - 1e-12);
  EXPECT_GE(g.upper().z(), 3.5e-3 - 1e-12);
  EXPECT_EQ(g.values.size(), size_t(g.dims[0]) * g.dims[1] * g.dims[2]);
}
