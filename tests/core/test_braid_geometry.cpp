// Braided-stent generator: dimensions, braid angle, reference curvature/twist, crossings,
// over/under alternation (docs/geometry.md).
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "core/braid_geometry.h"
#include "core/errors.h"

using namespace braid;

namespace {
constexpr Real kPi = 3.14159265358979323846;

BraidParams paper() { return BraidParams{}; }  // defaults = the paper's stent

// Rotation vector of a rotation matrix (log map).
Vec3 log_so3(const Mat3& R) {
  const Eigen::AngleAxis<Real> aa(R);
  return aa.angle() * aa.axis();
}
}  // namespace

TEST(BraidGeometry, DimensionsMatchParameters) {
  const BraidParams p = paper();
  const BraidGeometry g = braided_stent(p);
  const Real R = 0.5 * (p.outer_diameter - p.wire_diameter);
  ASSERT_EQ(static_cast<int>(g.wire_hand.size()), 24);
  EXPECT_EQ(g.wire_node_count[0] - 1, 214);  // 32.10 mm / 0.15 mm
  Real max_r = 0;
  for (int w = 0; w < 24; ++w) {
    const int n0 = g.wire_first_node[w], nn = g.wire_node_count[w], e0 = g.wire_first_element[w];
    Real len = 0;
    for (int e = e0; e < e0 + nn - 1; ++e) len += g.rest_length[e];
    // chord polygon of the helix: shorter than L / cos(alpha) by ~ kappa^2 l^2 / 24
    EXPECT_NEAR(len, p.length / std::cos(p.braid_angle), 1e-4 * len) << "wire " << w;
    EXPECT_NEAR(g.ref_position[n0].z(), -0.5 * p.length, 1e-15);
    EXPECT_NEAR(g.ref_position[n0 + nn - 1].z(), 0.5 * p.length, 1e-15);
    for (int n = n0; n < n0 + nn; ++n) {
      const Real r = g.ref_position[n].head<2>().norm();
      EXPECT_NEAR(r, R, 1e-15);
      max_r = std::max(max_r, g.position[n].head<2>().norm());
      // braid angle: between the reference tangent and the axis
      EXPECT_NEAR(std::acos(g.ref_triad[n].col(0).z()), p.braid_angle, 1e-12);
    }
    for (int e = e0; e < e0 + nn - 1; ++e) {  // chord angle of every element
      const Vec3 d = g.ref_position[e - e0 + n0 + 1] - g.ref_position[e - e0 + n0];
      EXPECT_NEAR(std::acos(d.normalized().z()), p.braid_angle, 2e-4);
    }
  }
  // outer diameter: reference wires touch OD/2 with their outer surface; the initial
  // (undulated) wires go up to OD/2 + A.
  EXPECT_NEAR(R + 0.5 * p.wire_diameter, 0.5 * p.outer_diameter, 1e-15);
  EXPECT_NEAR(max_r, R + p.undulation, 1e-9);
}

TEST(BraidGeometry, TriadsOrthonormalAndTangentAligned) {
  const BraidGeometry g = braided_stent(paper());
  for (size_t n = 0; n < g.position.size(); ++n)
    for (const Mat3* m : {&g.triad[n], &g.ref_triad[n]}) {
      EXPECT_TRUE(((*m).transpose() * (*m) - Mat3::Identity()).isZero(1e-12));
      EXPECT_NEAR((*m).determinant(), 1.0, 1e-12);
    }
  for (size_t e = 0; e < g.element_nodes.size(); ++e) {
    const auto [a, b] = g.element_nodes[e];
    // the interlaced initial wire is placed at the reference spacing: unstretched
    EXPECT_NEAR((g.position[b] - g.position[a]).norm(), g.rest_length[e], 3e-4 * g.rest_length[e]);  // chord vs arc of the bump
    const Vec3 chord = (g.position[b] - g.position[a]).normalized();
    EXPECT_GT(chord.dot(g.triad[a].col(0)), 0.999);
    EXPECT_GT(chord.dot(g.triad[b].col(0)), 0.999);
    // d2 of the reference triad points towards the axis
    const Vec3 radial(g.ref_position[a].x(), g.ref_position[a].y(), 0);
    EXPECT_NEAR(g.ref_triad[a].col(1).dot(radial.normalized()), -1.0, 1e-12);
  }
}

// The reference triads rotate with the constant Darboux vector kappa0 (twist, 0, kappa):
// R_b = R_a exp(l [kappa0]x) with l the helix arc between the nodes; against the chord
// rest length the relative difference is kappa^2 l^2 / 24 (< 1e-4 here).
TEST(BraidGeometry, ReferenceCurvatureAndTwistAreTheHelix) {
  for (int hand_test = 0; hand_test < 2; ++hand_test) {
    BraidParams p = paper();
    if (hand_test) p.braid_angle = 30 * kPi / 180;
    const BraidGeometry g = braided_stent(p);
    const Real R = g.wire_radius_center, sa = std::sin(p.braid_angle), ca = std::cos(p.braid_angle);
    Real worst = 0;
    for (size_t e = 0; e < g.element_nodes.size(); ++e) {
      const auto [a, b] = g.element_nodes[e];
      const int hand = g.wire_hand[g.element_wire[e]];
      const Vec3 k0 = g.kappa0[e];
      EXPECT_NEAR(k0.x(), hand * sa * ca / R, 1e-12 / R);
      EXPECT_NEAR(k0.y(), 0, 1e-12);
      EXPECT_NEAR(k0.z(), sa * sa / R, 1e-12 / R);
      const Vec3 discrete = log_so3(g.ref_triad[a].transpose() * g.ref_triad[b]) / g.rest_length[e];
      worst = std::max(worst, (discrete - k0).norm() / k0.norm());
    }
    EXPECT_LT(worst, 1e-4) << "relative error of the discrete Darboux vector";
  }
}

TEST(BraidGeometry, CrossingCountIsAnalytic) {
  for (int n_wires : {12, 24, 48}) {
    BraidParams p = paper();
    p.n_wires = n_wires;
    const BraidGeometry g = braided_stent(p);
    const int nh = n_wires / 2;
    const Real R = g.wire_radius_center;
    // every pair (i, j) of opposite hands crosses once per axial distance pi R / tan(alpha)
    const Real dz = kPi * R / (nh * std::tan(p.braid_angle));
    const int expected = nh * (2 * static_cast<int>(std::floor(0.5 * p.length / dz)) + 1);
    EXPECT_EQ(static_cast<int>(g.crossings.size()), expected);
    EXPECT_EQ(braid_crossing_count(p), expected);
    const Real continuum = nh * nh * p.length * std::tan(p.braid_angle) / (kPi * R);
    EXPECT_NEAR(g.crossings.size(), continuum, nh);
    if (n_wires == 24) {
      EXPECT_EQ(g.crossings.size(), 420u);
    }
    // pairs cross 2 or 3 times; every wire crosses once per level
    std::map<std::pair<int, int>, int> pair_count;
    for (const auto& c : g.crossings) pair_count[{c.wire_a, c.wire_b}]++;
    for (const auto& kv : pair_count) EXPECT_NEAR(kv.second, p.length / (nh * dz), 1.0);
  }
}

TEST(BraidGeometry, CrossingsAreWhereTheWiresMeet) {
  const BraidGeometry g = braided_stent(paper());
  auto at = [&](const std::vector<Vec3>& x, int e, Real t) {
    const auto [a, b] = g.element_nodes[e];
    return Vec3((1 - t) * x[a] + t * x[b]);
  };
  for (const auto& c : g.crossings) {
    EXPECT_EQ(g.element_wire[c.element_a], c.wire_a);
    EXPECT_EQ(g.element_wire[c.element_b], c.wire_b);
    EXPECT_EQ(g.wire_hand[c.wire_a], 1);
    EXPECT_EQ(g.wire_hand[c.wire_b], -1);
    // reference helices intersect there (up to the chord sagitta, ~6e-7 m)
    const Vec3 pa = at(g.ref_position, c.element_a, c.param_a), pb = at(g.ref_position, c.element_b, c.param_b);
    EXPECT_LT((pa - pb).norm(), 2e-6);
    EXPECT_NEAR(pa.z(), c.z, 1e-6);
  }
}

// Over at +A, under at -A: the over wire is radially outside by ~2A at every crossing,
// and along every wire the sequence follows the pattern.
void check_pattern(BraidPattern pattern) {
  BraidParams p = paper();
  p.pattern = pattern;
  const BraidGeometry g = braided_stent(p);
  const Real A = p.undulation;
  std::map<int, std::vector<std::pair<Real, bool>>> seq;  // wire -> (z, over)
  for (const auto& c : g.crossings) {
    const auto [a0, a1] = g.element_nodes[c.element_a];
    const auto [b0, b1] = g.element_nodes[c.element_b];
    const Real ra = ((1 - c.param_a) * g.position[a0] + c.param_a * g.position[a1]).head<2>().norm();
    const Real rb = ((1 - c.param_b) * g.position[b0] + c.param_b * g.position[b1]).head<2>().norm();
    EXPECT_NEAR(c.a_over ? ra - rb : rb - ra, 2 * A, 0.1 * A);  // linear interpolation of the bump
    seq[c.wire_a].push_back({c.z, c.a_over});
    seq[c.wire_b].push_back({c.z, !c.a_over});
  }
  ASSERT_EQ(static_cast<int>(seq.size()), p.n_wires);
  for (auto& kv : seq) {
    auto& s = kv.second;
    std::sort(s.begin(), s.end());
    for (size_t k = 1; k < s.size(); ++k) {
      if (pattern == BraidPattern::kOneOverOne) {
        EXPECT_NE(s[k].second, s[k - 1].second) << "wire " << kv.first << " crossing " << k;
      } else if (k >= 2) {
        // two-over-two: O O U U ...: equal to the previous or the one before, never three alike
        EXPECT_FALSE(s[k].second == s[k - 1].second && s[k - 1].second == s[k - 2].second);
        EXPECT_FALSE(s[k].second != s[k - 1].second && s[k - 1].second != s[k - 2].second);
      }
    }
  }
}

TEST(BraidGeometry, OneOverOneAlternates) { check_pattern(BraidPattern::kOneOverOne); }
TEST(BraidGeometry, TwoOverTwoPairs) { check_pattern(BraidPattern::kTwoOverTwo); }

TEST(BraidGeometry, ElementCountOrLength) {
  BraidParams p = paper();
  p.elements_per_wire = 198;
  const BraidGeometry g = braided_stent(p);
  EXPECT_EQ(g.wire_node_count[0], 199);
  EXPECT_NEAR(g.rest_length[0], p.length / std::cos(p.braid_angle) / 198, 1e-7);
}

TEST(BraidGeometry, ScaleInvariance) {
  // 1e3 times larger stent: same shape scaled, curvature scaled by 1e-3.
  BraidParams p = paper(), q = paper();
  q.outer_diameter *= 1e3;
  q.length *= 1e3;
  q.wire_diameter *= 1e3;
  q.undulation *= 1e3;
  q.element_length *= 1e3;
  const BraidGeometry a = braided_stent(p), b = braided_stent(q);
  ASSERT_EQ(a.position.size(), b.position.size());
  for (size_t n = 0; n < a.position.size(); n += 97) EXPECT_LT((1e3 * a.position[n] - b.position[n]).norm(), 1e-9);
  EXPECT_NEAR(a.kappa0[5].z(), 1e3 * b.kappa0[5].z(), 1e-9 * a.kappa0[5].z());
}

TEST(BraidGeometry, RejectsImpossibleInput) {
  BraidParams p = paper();
  p.n_wires = 23;
  EXPECT_THROW(braided_stent(p), InputError);
  p = paper();
  p.n_wires = 10;
  p.pattern = BraidPattern::kTwoOverTwo;  // 5 per hand
  EXPECT_THROW(braided_stent(p), InputError);
  p = paper();
  p.outer_diameter = 0.05e-3;
  EXPECT_THROW(braided_stent(p), InputError);
}

// ---- with the rod mechanics (beam_element.h, rod_builder.h) -----------------------------
#include "core/beam_element.h"
#include "core/rod_builder.h"

namespace {
RodModel stent_model(const BraidGeometry& g, bool reference_as_current, RodState& state) {
  std::vector<WireInput> wires;
  for (size_t w = 0; w < g.wire_hand.size(); ++w) {
    WireInput in;
    for (int n = g.wire_first_node[w]; n < g.wire_first_node[w] + g.wire_node_count[w]; ++n) {
      in.reference.x.push_back(g.ref_position[n]);
      in.reference.R.push_back(g.ref_triad[n]);
      in.current.x.push_back(reference_as_current ? g.ref_position[n] : g.position[n]);
      in.current.R.push_back(reference_as_current ? g.ref_triad[n] : g.triad[n]);
    }
    in.hand = g.wire_hand[w];
    wires.push_back(in);
  }
  return rod_model({circular_section(40e-6, 225e9, 98e9, 9130)}, wires, {}, state);
}
}  // namespace

// The stress-free configuration written to stent.h5 has zero elastic energy in the
// simulator's element, and the element's kappa0 (theta0_b - theta0_a)/l0 is the helix's.
TEST(BraidGeometry, ReferenceShapeHasZeroElasticEnergy) {
  const BraidGeometry g = braided_stent(paper());
  RodState s;
  const RodModel m = stent_model(g, true, s);
  ASSERT_EQ(m.num_elements(), static_cast<int>(g.element_nodes.size()));
  Real total = 0, worst_k = 0;
  for (int e = 0; e < m.num_elements(); ++e) {
    const Element& el = m.elements[e];
    total += beam_energy(m.sections[0], el, s.x[el.nodes[0]], s.x[el.nodes[1]], s.q[el.nodes[0]], s.q[el.nodes[1]]);
    worst_k = std::max(worst_k, (element_kappa0(el) - g.kappa0[e]).norm() / g.kappa0[e].norm());
  }
  // scale: bending energy of the helix curvature, EI kappa^2 L / 2, is ~1e-5 J
  EXPECT_LT(std::abs(total), 1e-18) << "reference energy [J]";
  EXPECT_LT(worst_k, 1e-3) << "element kappa0 vs the analytic helix values";
  // the undulated initial configuration is slightly strained
  RodState s1;
  const RodModel m1 = stent_model(g, false, s1);
  Real e1 = 0, st = 0, be = 0, tw = 0;
  for (const Element& el : m1.elements) {
    ElementForces f;
    beam_forces(m1.sections[0], el, s1.x[el.nodes[0]], s1.x[el.nodes[1]], s1.q[el.nodes[0]], s1.q[el.nodes[1]], f);
    st += f.stretch;
    be += f.bend;
    tw += f.twist;
    e1 += f.stretch + f.bend + f.twist;
  }
  EXPECT_GT(e1, 1e-12);
  std::printf("stent reference energy %.3g J; initial (undulated) energy %.3g J (stretch %.3g, bend %.3g, "
              "twist %.3g); kappa0 mismatch %.2g\n", total, e1, st, be, tw, worst_k);
}
