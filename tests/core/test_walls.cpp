// Walls: analytic plane (moving), cylinder inside/outside, tube wall (radius, s-range,
// wall velocity), SDF wall; and the accuracy of a grid SDF of a curved tube against the
// exact distance as the cell size h is refined (observed order printed and bounded).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <random>

#include "core/errors.h"
#include "core/walls.h"

using namespace braid;

TEST(Walls, MovingPlane) {
  PlaneWall w(Vec3(0, 0, 1e-3), Vec3(0, 0, 2), Vec3(0, 0, 0.1));
  WallSample s;
  ASSERT_TRUE(w.sample(Vec3(5, 6, 3e-3), 0.01, s));
  EXPECT_NEAR(s.distance, 3e-3 - 1e-3 - 1e-3, 1e-15);
  EXPECT_NEAR((s.normal - Vec3::UnitZ()).norm(), 0, 1e-15);
  EXPECT_NEAR(s.velocity.z(), 0.1, 1e-15);
  EXPECT_THROW(PlaneWall(Vec3::Zero(), Vec3::Zero()), InputError);
}

TEST(Walls, CylinderInsideAndOutside) {
  const Vec3 axis = Vec3(0, 1, 1).normalized();
  CylinderWall in(Vec3(1, 0, 0), axis, 2e-3, CylinderWall::Side::kInside);
  CylinderWall out(Vec3(1, 0, 0), axis, 2e-3, CylinderWall::Side::kOutside);
  const Vec3 x = Vec3(1, 0, 0) + 0.3 * axis + Vec3(1.5e-3, 0, 0);
  WallSample s;
  in.sample(x, 0, s);
  EXPECT_NEAR(s.distance, 0.5e-3, 1e-14);
  EXPECT_NEAR((s.normal + Vec3::UnitX()).norm(), 0, 1e-12);
  out.sample(x, 0, s);
  EXPECT_NEAR(s.distance, -0.5e-3, 1e-14);
  EXPECT_NEAR((s.normal - Vec3::UnitX()).norm(), 0, 1e-12);
  // On the axis the normal is still a unit vector normal to the axis.
  in.sample(Vec3(1, 0, 0), 0, s);
  EXPECT_NEAR(s.normal.norm(), 1, 1e-15);
  EXPECT_NEAR(s.normal.dot(axis), 0, 1e-15);
}

TEST(Walls, TubeRadiusRangeAndVelocity) {
  Centerline c({Vec3(0, 0, -5e-3), Vec3(0, 0, 0), Vec3(0, 0, 5e-3)}, -5e-3);
  TubeMotion m;
  m.radius = [](Real t) { return 2.5e-3 - 1e-3 * t; };   // shrinking 1 mm/s
  m.s_lo = [](Real) { return -1e-3; };
  m.s_hi = [](Real t) { return 2e-3 - 1e-3 * t; };        // tip pulled back 1 mm/s
  m.axial_speed = [](Real) { return -1e-3; };
  TubeWall w(c, m);
  WallSample s;
  ASSERT_TRUE(w.sample(Vec3(1e-3, 0, 0.5e-3), 0.5, s));
  EXPECT_NEAR(s.distance, 2.0e-3 - 1e-3, 1e-15);
  EXPECT_NEAR((s.normal + Vec3::UnitX()).norm(), 0, 1e-12);
  EXPECT_NEAR((s.velocity - Vec3(-1e-3, 0, -1e-3)).norm(), 0, 1e-9);  // dr/dt radial + axial
  EXPECT_FALSE(w.sample(Vec3(1e-3, 0, 1.6e-3), 0.5, s));  // beyond the tip at t = 0.5
  EXPECT_TRUE(w.sample(Vec3(1e-3, 0, 1.4e-3), 0.5, s));
  EXPECT_FALSE(w.sample(Vec3(0, 1e-3, -1.1e-3), 0.5, s));  // before s_lo
  // Explicit radius rate overrides the finite difference.
  m.radius_rate = [](Real) { return 7.0; };
  TubeWall w2(c, m);
  w2.sample(Vec3(0, 1e-3, 0), 0, s);
  EXPECT_NEAR(s.velocity.y(), 7.0, 1e-12);
}

// The pruned projection of TubeWall equals Centerline::project on a long curved polyline.
TEST(Walls, TubeProjectionMatchesCenterline) {
  std::vector<Vec3> pts;
  for (int i = 0; i <= 300; ++i) {
    const Real a = i * 0.01;
    pts.emplace_back(10e-3 * std::sin(a), 2e-3 * std::sin(3 * a), 10e-3 * (1 - std::cos(a)) + 1e-4 * i);
  }
  Centerline c(pts, -15e-3);
  TubeMotion m;
  m.radius = [](Real) { return 2e-3; };
  m.s_lo = [](Real) { return -1.0; };
  m.s_hi = [](Real) { return 1.0; };
  TubeWall w(c, m);
  std::mt19937 rng(5);
  std::uniform_real_distribution<Real> u(-1, 1);
  for (int k = 0; k < 3000; ++k) {
    const Vec3 x = c.point(-20e-3 + 0.05 * (k / 3000.0)) + 3e-3 * Vec3(u(rng), u(rng), u(rng));
    const auto a = w.project(x), b = c.project(x, true);
    EXPECT_EQ(a.distance, b.distance);
    EXPECT_EQ(a.s, b.s);
  }
}

namespace {

// Curved tube: centre circle of radius Rc in the x-z plane, lumen radius R (SDF > 0 inside).
struct Torus {
  Real Rc = 10e-3, R = 2e-3;
  Real distance(const Vec3& x) const {
    const Real rho = std::hypot(x.x(), x.z());
    return R - std::hypot(rho - Rc, x.y());
  }
  Vec3 normal(const Vec3& x) const {  // towards the centre circle
    const Real rho = std::hypot(x.x(), x.z());
    const Vec3 c = Vec3(x.x(), 0, x.z()) * (Rc / rho);
    return (c - x).normalized();
  }
};

std::shared_ptr<SdfGrid> torus_grid(const Torus& T, Real h) {
  auto g = std::make_shared<SdfGrid>();
  const Vec3 lo(T.Rc - 2.6e-3, -2.6e-3, -3.2e-3), hi(T.Rc + 2.6e-3, 2.6e-3, 3.2e-3);
  g->spacing = h;
  g->origin = lo;
  for (int a = 0; a < 3; ++a) g->dims[a] = static_cast<int>(std::ceil((hi[a] - lo[a]) / h)) + 1;
  g->values.resize(size_t(g->dims[0]) * g->dims[1] * g->dims[2]);
  for (int i = 0; i < g->dims[0]; ++i)
    for (int j = 0; j < g->dims[1]; ++j)
      for (int k = 0; k < g->dims[2]; ++k) g->values[g->index(i, j, k)] = T.distance(g->node(i, j, k));
  return g;
}

}  // namespace

// The artery SDF on a grid, filled from the exact distance, queried where contacts
// happen (lumen points within 0.3 mm of the wall).  Trilinear interpolation of a smooth
// field is second order in h; the normal from interpolated central-difference
// gradients also.  Observed (printed): order ~2 for value and normal.
TEST(Walls, SdfGridOfCurvedTubeConvergesWithCellSize) {
  const Torus T;
  std::mt19937 rng(11);
  std::uniform_real_distribution<Real> u(0, 1);
  std::vector<Vec3> pts;
  for (int k = 0; k < 2000; ++k) {
    const Real phi = (u(rng) - 0.5) * 0.3;          // along the arc (|z| < 1.5 mm)
    const Real th = 2 * M_PI * u(rng);             // around the tube
    const Real rho = T.R - 0.3e-3 * u(rng);        // 0..0.3 mm from the wall
    const Vec3 c(T.Rc * std::cos(phi), 0, T.Rc * std::sin(phi));
    const Vec3 er = Vec3(std::cos(phi), 0, std::sin(phi));
    pts.push_back(c + rho * (std::cos(th) * er + std::sin(th) * Vec3::UnitY()));
  }
  std::vector<Real> hs{1e-3, 0.5e-3, 0.25e-3, 0.125e-3, 0.0625e-3}, ev, en;
  for (Real h : hs) {
    SdfWall w(torus_grid(T, h));
    Real emax = 0, nmax = 0;
    for (const Vec3& x : pts) {
      WallSample s;
      w.sample(x, 0, s);
      emax = std::max(emax, std::abs(s.distance - T.distance(x)));
      nmax = std::max(nmax, (s.normal - T.normal(x)).norm());
    }
    ev.push_back(emax);
    en.push_back(nmax);
  }
  for (size_t i = 0; i < hs.size(); ++i) {
    std::printf("[ sdf tube ] h = %.4f mm  max|value err| = %.3e mm (%.2e h)  max|normal err| = %.3e",
                hs[i] * 1e3, ev[i] * 1e3, ev[i] / hs[i], en[i]);
    if (i) std::printf("  orders %.2f %.2f", std::log2(ev[i - 1] / ev[i]), std::log2(en[i - 1] / en[i]));
    std::printf("\n");
  }
  // Paper cell (1 mm): the value error stays below 10 % of the cell (observed 8 %: 83 um,
  // i.e. four wire radii; finer cells are advisable).
  EXPECT_LT(ev[0], 0.1 * hs[0]);
  // Second order on the refined grids.
  for (size_t i = 2; i < hs.size(); ++i) {
    EXPECT_GT(std::log2(ev[i - 1] / ev[i]), 1.8) << i;
    EXPECT_GT(std::log2(en[i - 1] / en[i]), 1.8) << i;
  }
  EXPECT_LT(ev.back(), 5e-7);  // 0.5 um at h = 62.5 um
}

// The per-node query of a contact term (sample_node with a reach) gives the same distance
// as sample() everywhere, and the same normal within reach, where it is used.
TEST(Walls, SdfSampleNodeEqualsSample) {
  const Torus T;
  SdfWall w(torus_grid(T, 0.5e-3));
  std::mt19937 rng(5);
  std::uniform_real_distribution<Real> u(-1, 1);
  const Real reach = 0.2e-3;
  int near = 0;
  for (int k = 0; k < 500; ++k) {
    const Real phi = 0.15 * u(rng), th = M_PI * u(rng), rho = T.R * (0.5 + 0.55 * std::abs(u(rng)));
    const Vec3 er(std::cos(phi), 0, std::sin(phi));
    const Vec3 x = T.Rc * er + rho * (std::cos(th) * er + std::sin(th) * Vec3::UnitY());
    WallSample a, b;
    ASSERT_TRUE(w.sample(x, 0, a));
    ASSERT_TRUE(w.sample_node(k, x, 0, reach, b));
    EXPECT_EQ(a.distance, b.distance);
    if (a.distance <= reach) {
      ++near;
      EXPECT_EQ(a.normal, b.normal);
    }
  }
  EXPECT_GT(near, 20);
}

// Bound nodes skip the grid while a Lipschitz bound keeps them out of reach: along random
// walks the touch decision, and within reach the distance and normal, are exactly
// sample()'s; farther away the distance is a lower bound > reach; and the walks both skip
// and look up.
TEST(Walls, SdfBoundNodesSkipOnlyWhereTheBoundHolds) {
  const Torus T;
  SdfWall w(torus_grid(T, 0.5e-3));
  EXPECT_GT(w.lipschitz(), 1.0);
  EXPECT_LT(w.lipschitz(), std::sqrt(3.0) + 1 + 1e-9);  // an exact distance grid
  const int n = 40;
  w.bind_nodes(n);
  std::mt19937 rng(8);
  std::uniform_real_distribution<Real> u(-1, 1);
  std::vector<Vec3> x(n);
  for (int i = 0; i < n; ++i) {
    const Real phi = 0.15 * u(rng), th = M_PI * u(rng), rho = T.R * (0.2 + 0.7 * std::abs(u(rng)));
    const Vec3 er(std::cos(phi), 0, std::sin(phi));
    x[i] = T.Rc * er + rho * (std::cos(th) * er + std::sin(th) * Vec3::UnitY());
  }
  const Real reach = 0.2e-3;
  int skipped = 0, near = 0;
  for (int step = 0; step < 400; ++step)
    for (int i = 0; i < n; ++i) {
      x[i] += 2e-5 * Vec3(u(rng), u(rng), u(rng));
      WallSample a, b;
      ASSERT_TRUE(w.sample(x[i], 0, a));
      ASSERT_TRUE(w.sample_node(i, x[i], 0, reach, b));
      ASSERT_EQ(a.distance > reach, b.distance > reach) << step << " " << i;
      if (a.distance <= reach) {
        ++near;
        EXPECT_EQ(a.distance, b.distance);
        EXPECT_EQ(a.normal, b.normal);
      } else {
        EXPECT_LE(b.distance, a.distance);
        skipped += b.distance < a.distance;
      }
    }
  EXPECT_GT(near, 100);
  EXPECT_GT(skipped, 1000);
}

// The quiet ball of a bound node (centre: its last looked-up point, radius (value - reach
// - margin) / L): every point inside is farther than reach from the wall, and inside
// sample_node() takes the bound (a lower bound > reach, no lookup); the radius is the
// bound's to 1e-9.  No ball for a node within reach, or not yet sampled.
TEST(Walls, SdfQuietBallIsFreeEverywhereInside) {
  const Torus T;
  SdfWall w(torus_grid(T, 0.5e-3));
  const int n = 200;
  w.bind_nodes(n);
  EXPECT_TRUE(w.has_quiet_balls());
  std::mt19937 rng(12);
  std::uniform_real_distribution<Real> u(-1, 1);
  const Real reach = 0.1e-3;
  Vec3 c;
  Real r2 = 0;
  EXPECT_FALSE(w.quiet_ball(0, reach, c, r2));  // never sampled
  int balls = 0, near = 0;
  for (int i = 0; i < n; ++i) {
    const Real phi = 0.15 * u(rng), th = M_PI * u(rng), rho = T.R * (0.2 + 0.8 * std::abs(u(rng)));
    const Vec3 er(std::cos(phi), 0, std::sin(phi));
    const Vec3 x = T.Rc * er + rho * (std::cos(th) * er + std::sin(th) * Vec3::UnitY());
    WallSample s;
    ASSERT_TRUE(w.sample_node(i, x, 0, reach, s));
    if (!w.quiet_ball(i, reach, c, r2)) {
      EXPECT_LE(s.distance, reach * (1 + 1e-6)) << i;
      ++near;
      continue;
    }
    ++balls;
    EXPECT_EQ(c, x);
    EXPECT_NEAR(std::sqrt(r2), (s.distance - reach) / w.lipschitz(), 1e-9 * s.distance);
    for (int k = 0; k < 50; ++k) {  // points inside, many near the sphere
      const Vec3 d = Vec3(u(rng), u(rng), u(rng)).normalized();
      const Real f = k % 2 ? 1 - 1e-9 : std::abs(u(rng));
      const Vec3 y = c + f * std::sqrt(r2) * d;
      WallSample a, b;
      w.sample(y, 0, a);
      ASSERT_GT(a.distance, reach) << i << " " << k;
      if (k == 49) {  // and sample_node() would skip it too (then it looks up y: the last sample)
        ASSERT_TRUE(w.sample_node(i, y, 0, reach, b));
        EXPECT_LT(b.distance, a.distance);
      }
    }
  }
  EXPECT_GT(balls, 100);
  EXPECT_GT(near, 5);
  EXPECT_FALSE(std::make_shared<CylinderWall>(Vec3::Zero(), Vec3::UnitX(), 1e-3, CylinderWall::Side::kInside)
                   ->has_quiet_balls());
}
