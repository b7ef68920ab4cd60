// Point-triangle distance, the bounding-box tree, pseudonormal sign, closedness checks.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/artery_geometry.h"
#include "core/errors.h"
#include "core/mesh_distance.h"
#include "core/triangle_mesh.h"

using namespace braid;

namespace {

// Brute-force distance to a triangle by dense barycentric sampling + refinement.
Real brute_triangle(const Vec3& x, const Vec3& a, const Vec3& b, const Vec3& c) {
  Real best = 1e300;
  const int n = 400;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; i + j <= n; ++j) {
      const Vec3 p = a + (b - a) * (Real(i) / n) + (c - a) * (Real(j) / n);
      best = std::min(best, (x - p).norm());
    }
  return best;
}

TriangleMesh cube(Real h) {  // [-h, h]^3, outward
  TriangleMesh m;
  for (int i = 0; i < 8; ++i) m.vertices.emplace_back(i & 1 ? h : -h, i & 2 ? h : -h, i & 4 ? h : -h);
  const int q[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (auto& f : q) {
    m.faces.push_back({{f[0], f[1], f[2]}});
    m.faces.push_back({{f[0], f[2], f[3]}});
  }
  if (signed_volume(m) < 0) flip_orientation(m);
  return m;
}

// A U-shaped (half-torus) closed tube: non-convex.
TriangleMesh u_tube(int n_around, std::vector<Vec3>* axis = nullptr) {
  std::vector<Vec3> p, t;
  std::vector<Real> r;
  const Real R = 5e-3, rho = 1.5e-3;
  for (int i = 0; i <= 60; ++i) {
    const Real a = M_PI * i / 60;
    p.emplace_back(R * std::cos(a), 0, R * std::sin(a));
    t.emplace_back(-std::sin(a), 0, std::cos(a));
    r.push_back(rho);
  }
  if (axis) *axis = p;
  return tube_mesh(p, t, r, n_around);
}

}  // namespace

TEST(MeshDistance, ClosestPointOnTriangleMatchesBruteForce) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<Real> u(-1, 1);
  for (int trial = 0; trial < 200; ++trial) {
    const Vec3 a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng)), c(u(rng), u(rng), u(rng));
    const Vec3 x = 2 * Vec3(u(rng), u(rng), u(rng));
    TriFeature f;
    const Vec3 p = closest_point_on_triangle(x, a, b, c, f);
    const Real d = (x - p).norm();
    EXPECT_LE(d, brute_triangle(x, a, b, c) + 1e-12);
    EXPECT_GE(d, brute_triangle(x, a, b, c) - 1e-2);  // sampling resolution
  }
}

TEST(MeshDistance, CubeExact) {
  const TriangleMesh m = cube(1.0);
  check_closed_manifold(m, "cube");
  EXPECT_NEAR(signed_volume(m), 8.0, 1e-12);
  const MeshDistance md(m);
  EXPECT_NEAR(md.signed_distance(Vec3(0, 0, 0)), 1.0, 1e-15);
  EXPECT_NEAR(md.signed_distance(Vec3(0.5, 0.2, -0.1)), 0.5, 1e-15);
  EXPECT_NEAR(md.signed_distance(Vec3(2, 0, 0)), -1.0, 1e-15);
  EXPECT_NEAR(md.signed_distance(Vec3(2, 2, 0)), -std::sqrt(2.0), 1e-15);      // edge region
  EXPECT_NEAR(md.signed_distance(Vec3(2, 2, 2)), -std::sqrt(3.0), 1e-15);      // vertex region
  EXPECT_NEAR(md.signed_distance(Vec3(1.0 + 1e-9, 1.0 + 1e-9, 0.3)), -std::sqrt(2.0) * 1e-9, 1e-15);
}

// Non-convex mesh: the BVH answer equals brute force over all triangles, and the sign
// agrees with the analytic tube wherever the point is clearly inside or outside.
TEST(MeshDistance, NonConvexSignAndDistance) {
  std::vector<Vec3> axis;
  const TriangleMesh m = u_tube(48, &axis);
  check_closed_manifold(m, "u_tube");
  const MeshDistance md(m);
  std::mt19937 rng(3);
  std::uniform_real_distribution<Real> ux(-8e-3, 8e-3), uz(-3e-3, 8e-3);
  int inside = 0, concave_outside = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const Vec3 x(ux(rng), 0.5 * ux(rng), uz(rng));
    // analytic: distance to the half circle (plus the flat end caps ignored: stay away)
    Real dax = 1e300;
    for (size_t i = 0; i + 1 < axis.size(); ++i) {
      const Vec3 d = axis[i + 1] - axis[i];
      const Real t = std::clamp((x - axis[i]).dot(d) / d.squaredNorm(), 0.0, 1.0);
      dax = std::min(dax, (x - axis[i] - t * d).norm());
    }
    if (x.z() < 0.1e-3) continue;  // below the flat end caps the analytic tube differs
    const Real analytic = 1.5e-3 - dax;
    const Real sd = md.signed_distance(x);
    // brute force unsigned distance
    Real brute = 1e300;
    for (const auto& f : m.faces) {
      TriFeature fe;
      brute = std::min(brute, (x - closest_point_on_triangle(x, m.vertices[f[0]], m.vertices[f[1]], m.vertices[f[2]], fe)).norm());
    }
    EXPECT_NEAR(std::abs(sd), brute, 1e-15);
    if (std::abs(analytic) > 0.05e-3) {
      EXPECT_EQ(sd > 0, analytic > 0) << x.transpose();
      inside += analytic > 0;
      concave_outside += (analytic < 0 && x.norm() < 5e-3);  // inside the U: outside the mesh
    }
    if (x.z() > 1.6e-3) {  // farther from the caps than the radius: value as the analytic tube
      EXPECT_NEAR(sd, analytic, 0.01e-3);  // 48-gon: r (1 - cos(pi/48)) = 3.2e-6 m
    }
  }
  EXPECT_GT(inside, 100);
  EXPECT_GT(concave_outside, 100);
}

TEST(MeshDistance, HintGivesTheSameAnswer) {
  const TriangleMesh m = u_tube(32);
  const MeshDistance md(m);
  std::mt19937 rng(5);
  std::uniform_real_distribution<Real> u(-8e-3, 8e-3);
  int hint = -1;
  for (int trial = 0; trial < 500; ++trial) {
    const Vec3 x(u(rng), u(rng), u(rng));
    EXPECT_EQ(md.signed_distance(x, &hint), md.signed_distance(x));
  }
}

TEST(TriangleMesh, OpenMeshIsRefused) {
  TriangleMesh m = cube(1.0);
  m.faces.pop_back();
  try {
    check_closed_manifold(m, "open.stl");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not closed"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("open.stl"), std::string::npos);
  }
}

TEST(TriangleMesh, InconsistentOrientationIsRefused) {
  TriangleMesh m = cube(1.0);
  std::swap(m.faces[3][1], m.faces[3][2]);
  EXPECT_THROW(check_closed_manifold(m, "bad"), InputError);
}

TEST(TriangleMesh, TubeIsClosedAndOutward) {
  ArteryParams p;
  p.curvature = 94;
  const CenterlineSamples c = artery_centerline(p);
  const TriangleMesh m = tube_mesh(c.point, c.tangent, std::vector<Real>(c.s.size(), 2e-3), 32);
  check_closed_manifold(m, "tube");
  const Real L = c.s.back() - c.s.front();
  const Real exact = M_PI * 4e-6 * L;  // pi r^2 L
  EXPECT_GT(signed_volume(m), 0);
  EXPECT_NEAR(signed_volume(m), exact, 0.01 * exact);  // 32-gon area deficit 0.64 %
}

// Sign robustness near the surface: pseudonormal sign vs the generalized winding number
// (Jacobson et al. 2013; solid angles by Van Oosterom & Strackee 1983) of the same mesh,
// at points within 20 um of a coarse non-convex mesh (many closest points on edges and
// vertices).
TEST(MeshDistance, SignMatchesWindingNumberNearTheSurface) {
  const TriangleMesh m = u_tube(12);
  const MeshDistance md(m);
  auto winding = [&](const Vec3& x) {
    Real w = 0;
    for (const auto& f : m.faces) {
      const Vec3 a = m.vertices[f[0]] - x, b = m.vertices[f[1]] - x, c = m.vertices[f[2]] - x;
      const Real la = a.norm(), lb = b.norm(), lc = c.norm();
      const Real num = a.dot(b.cross(c));
      const Real den = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
      w += 2 * std::atan2(num, den);
    }
    return w / (4 * M_PI);
  };
  std::mt19937 rng(9);
  std::uniform_int_distribution<size_t> uf(0, m.faces.size() - 1);
  std::uniform_real_distribution<Real> u(0, 1), un(-20e-6, 20e-6);
  int checked = 0;
  for (int trial = 0; trial < 1500; ++trial) {
    const auto& f = m.faces[uf(rng)];
    Real b1 = u(rng), b2 = u(rng);
    if (trial % 3 == 0) b2 = 0;                 // on an edge
    if (trial % 5 == 0) b1 = b2 = 0;            // at a vertex
    if (b1 + b2 > 1) { b1 = 1 - b1; b2 = 1 - b2; }
    const Vec3 p = m.vertices[f[0]] + b1 * (m.vertices[f[1]] - m.vertices[f[0]]) + b2 * (m.vertices[f[2]] - m.vertices[f[0]]);
    const Vec3 x = p + Vec3(un(rng), un(rng), un(rng));
    const Real sd = md.signed_distance(x);
    if (std::abs(sd) < 1e-9) continue;
    const Real w = winding(x);
    EXPECT_EQ(sd > 0, w > 0.5) << "sd " << sd << " winding " << w;
    ++checked;
  }
  EXPECT_GT(checked, 1400);
}
