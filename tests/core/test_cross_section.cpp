// Cross-section kernels: gyration-tensor shape of exact ellipses and cylinders, the
// half-open plane rule at nodes, the search radius, absent stations, energy bins.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "core/cross_section.h"

using namespace braid;

namespace {

constexpr double kPi = 3.14159265358979323846;

/// Orthonormal (e1, e2) perpendicular to n.
void basis(const Vec3& n, Vec3& e1, Vec3& e2) {
  e1 = n.unitOrthogonal();
  e2 = n.cross(e1);
}

/// Helical wires on an elliptic cylinder along z: 12 + 12 hands, node spacing dz;
/// x = a cos θ, y = b sin θ, θ = θ_w ± z / r.
struct Braid {
  std::vector<Vec3> x;
  std::vector<std::array<int64_t, 2>> el;
};

Braid elliptic_braid(double a, double b, double z0, double dz, int n_nodes, int wires = 24) {
  Braid br;
  const double r = 0.5 * (a + b);
  for (int w = 0; w < wires; ++w) {
    const int hand = w < wires / 2 ? 1 : -1;
    const double th0 = 2 * kPi * (w % (wires / 2)) / (wires / 2) + (hand < 0 ? 0.1 : 0.0);
    const int64_t first = static_cast<int64_t>(br.x.size());
    for (int i = 0; i < n_nodes; ++i) {
      const double z = z0 + i * dz;
      const double th = th0 + hand * z / r;
      br.x.emplace_back(a * std::cos(th), b * std::sin(th), z);
      if (i) br.el.push_back({first + i - 1, first + i});
    }
  }
  return br;
}

}  // namespace

TEST(SectionShape, EllipseIsExactAtEveryScaleAndOrientation) {
  for (double scale : {1e-8, 1e-3, 1.0, 1e8}) {
    const double a = 2.5 * scale, b = 1.5 * scale;
    const Vec3 n = Vec3(0.3, -0.5, 0.8).normalized();
    Vec3 e1, e2;
    basis(n, e1, e2);
    const Vec3 c = Vec3(1, 2, 3) * scale;
    std::vector<Vec3> pts;
    const int N = 17;
    for (int k = 0; k < N; ++k) {
      const double th = 0.37 + 2 * kPi * k / N;
      pts.push_back(c + a * std::cos(th) * e1 + b * std::sin(th) * e2);
    }
    const SectionShape s = section_shape(pts, n, 6);
    EXPECT_EQ(s.count, N);
    EXPECT_NEAR(s.a, a, 1e-12 * a) << scale;
    EXPECT_NEAR(s.b, b, 1e-12 * a) << scale;
    EXPECT_NEAR(s.phi, 0.25, 1e-12) << scale;
    EXPECT_NEAR(s.diameter, a + b, 1e-12 * a) << scale;
    EXPECT_NEAR((s.centroid - c).norm(), 0, 1e-12 * a);
  }
}

TEST(SectionShape, TwoInterleavedRingsOfPointsAreStillExact) {
  // Two hands: two sets of 12 equally spaced angles with different offsets.
  std::vector<Vec3> pts;
  for (int k = 0; k < 12; ++k)
    for (double off : {0.0, 0.2}) {
      const double th = off + 2 * kPi * k / 12;
      pts.emplace_back(3 * std::cos(th), 1 * std::sin(th), 0);
    }
  const SectionShape s = section_shape(pts, Vec3::UnitZ(), 6);
  EXPECT_NEAR(s.a, 3, 1e-13);
  EXPECT_NEAR(s.b, 1, 1e-13);
  EXPECT_NEAR(s.phi, 0.5, 1e-13);
}

TEST(SectionShape, TooFewPointsIsAbsentNotGuessed) {
  std::vector<Vec3> pts = {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(-1, 0, 0), Vec3(0, -1, 0), Vec3(0.7, 0.7, 0)};
  const SectionShape s = section_shape(pts, Vec3::UnitZ(), 6);
  EXPECT_EQ(s.count, 5);
  EXPECT_FALSE(s.valid());
  EXPECT_TRUE(std::isnan(s.a) && std::isnan(s.phi) && std::isnan(s.diameter));
  EXPECT_FALSE(section_shape({}, Vec3::UnitZ(), 6).valid());
}

TEST(PlaneCrossings, CylinderDiameterIsExactWhenPlanesPassThroughNodes) {
  const double R = 2e-3, dz = 0.125e-3;
  const Braid br = elliptic_braid(R, R, -5e-3, dz, 81);
  for (int j : {3, 40, 77}) {
    const Vec3 o = br.x[j].cwiseProduct(Vec3(0, 0, 1));  // (0, 0, z_j), the node's own z
    const auto pts = plane_crossings(br.x, br.el, o, Vec3::UnitZ(), 3e-3);
    ASSERT_EQ(pts.size(), 24u) << "each wire counted once at its node";
    const SectionShape s = section_shape(pts, Vec3::UnitZ(), 6);
    EXPECT_NEAR(s.diameter, 2 * R, 1e-15);
    EXPECT_NEAR(s.phi, 0, 1e-12);
  }
}

TEST(PlaneCrossings, EllipticCylinderBetweenNodesWithinChordError) {
  const double a = 2.2e-3, b = 1.8e-3, dz = 0.1e-3;
  const Braid br = elliptic_braid(a, b, -5e-3, dz, 101);
  const auto pts = plane_crossings(br.x, br.el, Vec3(0, 0, 0.05e-3), Vec3::UnitZ(), 3e-3);
  ASSERT_EQ(pts.size(), 24u);
  const SectionShape s = section_shape(pts, Vec3::UnitZ(), 6);
  // Chords cut inside the ellipse: each semi-axis shrinks by at most the sagitta
  // ≈ a dθ²/8 of a chord spanning dθ = dz / r (here 3e-4 relative); φ is a ratio and
  // barely moves.
  const double dth = dz / (0.5 * (a + b));
  EXPECT_LT(s.a, a);
  EXPECT_GT(s.a, a * (1 - 1.01 * dth * dth / 8));
  EXPECT_LT(s.b, b);
  EXPECT_GT(s.b, b * (1 - 1.01 * dth * dth / 8));
  EXPECT_NEAR(s.phi, (a - b) / (a + b), 1e-5);
}

TEST(PlaneCrossings, NodeExactlyOnThePlaneCountsOnce) {
  // A zig-zag wire: nodes at z = -1, 0, +1, crossing at the middle node.
  const std::vector<Vec3> x = {Vec3(0.1, 0, -1), Vec3(0.2, 0, 0), Vec3(0.3, 0, 1)};
  const std::vector<std::array<int64_t, 2>> el = {{0, 1}, {1, 2}};
  auto pts = plane_crossings(x, el, Vec3::Zero(), Vec3::UnitZ(), 10);
  ASSERT_EQ(pts.size(), 1u);
  EXPECT_EQ(pts[0], x[1]);
  // Reversed element direction gives the same single point.
  pts = plane_crossings(x, {{1, 0}, {2, 1}}, Vec3::Zero(), Vec3::UnitZ(), 10);
  ASSERT_EQ(pts.size(), 1u);
  EXPECT_EQ(pts[0], x[1]);
  // Opposite normal: still one.
  pts = plane_crossings(x, el, Vec3::Zero(), -Vec3::UnitZ(), 10);
  ASSERT_EQ(pts.size(), 1u);
  // A free wire end on the plane counts once, whichever side the wire lies on.
  EXPECT_EQ(plane_crossings(x, {{1, 2}}, Vec3::Zero(), Vec3::UnitZ(), 10).size(), 1u);
  EXPECT_EQ(plane_crossings(x, {{0, 1}}, Vec3::Zero(), Vec3::UnitZ(), 10).size(), 1u);
  // A wire touching the plane at a node and turning back: one point.
  const std::vector<Vec3> v = {Vec3(0, 0, -1), Vec3(1, 0, 0), Vec3(2, 0, -1)};
  EXPECT_EQ(plane_crossings(v, el, Vec3::Zero(), Vec3::UnitZ(), 10).size(), 1u);
  // A wire lying in the plane (both nodes at d = 0) does not cross it.
  pts = plane_crossings({Vec3(0, 0, 0), Vec3(1, 0, 0)}, {{0, 1}}, Vec3::Zero(), Vec3::UnitZ(), 10);
  EXPECT_TRUE(pts.empty());
}

TEST(PlaneCrossings, SearchRadiusDropsFarWires) {
  // Two parallel wires through z = 0, at distance 1 and 10 from the axis.
  const std::vector<Vec3> x = {Vec3(1, 0, -1), Vec3(1, 0, 1), Vec3(10, 0, -1), Vec3(10, 0, 1)};
  const std::vector<std::array<int64_t, 2>> el = {{0, 1}, {2, 3}};
  EXPECT_EQ(plane_crossings(x, el, Vec3::Zero(), Vec3::UnitZ(), 3).size(), 1u);
  EXPECT_EQ(plane_crossings(x, el, Vec3::Zero(), Vec3::UnitZ(), 30).size(), 2u);
}

TEST(BinnedSum, BinsSumToTheTotalAndUseHalfOpenBins) {
  std::vector<double> s, v;
  for (int i = 0; i < 1000; ++i) {
    s.push_back(-5e-3 + 1e-5 * i);
    v.push_back(1e-9 * (1 + i % 7));
  }
  const double total = std::accumulate(v.begin(), v.end(), 0.0);
  const auto bins = binned_sum(s, v, -5e-3, 0.5e-3, 21);
  EXPECT_NEAR(std::accumulate(bins.begin(), bins.end(), 0.0), total, 1e-12 * total);
  const auto edge = binned_sum({0.0, 0.5, 1.0}, {1, 2, 4}, 0.0, 0.5, 2);
  EXPECT_EQ(edge[0], 1);
  EXPECT_EQ(edge[1], 2);  // 1.0 is outside [0, 1)
}
