// Analytic and published verification cases of the rod mechanics.  Every case is a
// config in configs/verification/ (runnable with braid-sim); the tests load it, may vary
// one parameter (load level, mesh) and check the result with the stated tolerance.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/internal_forces.h"
#include "core/rod_builder.h"
#include "core/rotation.h"
#include "io/config.h"
#include "sim/rod_scene.h"

using namespace braid;

namespace {

RodScene load(const std::string& name) {
  return read_rod_scene(Config::load(std::string(BRAID_SOURCE_DIR) + "/configs/verification/" + name));
}

// Rebuild the scene's model with a different element count for rod 0 (mesh refinement).
RodScene load_with_elements(const std::string& name, int elements) {
  const std::string path = std::string(BRAID_SOURCE_DIR) + "/configs/verification/" + name;
  std::FILE* f = std::fopen(path.c_str(), "r");
  std::string text;
  char buf[4096];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) text.append(buf, n);
  std::fclose(f);
  const size_t at = text.find("elements: ");
  const size_t end = text.find('\n', at);
  text.replace(at, end - at, "elements: " + std::to_string(elements));
  return read_rod_scene(Config::parse(text, name));
}

Real max_displacement(const RodScene& s) {
  Real d = 0;
  for (size_t i = 0; i < s.state.x.size(); ++i) d = std::max(d, (s.state.x[i] - s.initial.x[i]).norm());
  return d;
}

}  // namespace

// A 90 deg arc turned rigidly by 170 deg about a skew axis and translated: zero energy
// (< 1e-25 J, the arc's bending scale being 2e-5 J), zero force (< 1e-10 N, round-off
// of EA times machine precision) and no motion (< 1e-12 m).
TEST(RodVerification, RigidRotationOfCurvedRodIsStressFree) {
  RodScene s = load("rigid_rotation.yaml");
  NodalForces f;
  ElementEnergies e;
  internal_forces(s.model, s.state, f, &e);
  EnergyTally t;
  add_strain_energies(e, t);
  Real fmax = 0;
  for (const Vec3& v : f.f) fmax = std::max(fmax, v.norm());
  std::printf("[measured] rigid 170 deg: strain %.3g J, max |f| %.3g N\n", t.strain(), fmax);
  EXPECT_LT(t.strain(), 1e-25);
  EXPECT_LT(fmax, 1e-10);
  const RodRunResult r = run_rod_scene(s, nullptr, nullptr);
  EXPECT_LT(r.energy.strain(), 1e-25);
  EXPECT_LT(max_displacement(s), 1e-12);
}

// Rigid translation + 170 deg rotation of a curved, twisted rod (a helix) built in code.
TEST(RodVerification, RigidMotionOfHelixHasNoForce) {
  WireInput w;
  w.reference = helix_wire(Vec3::Zero(), 2.5e-3, 15.7e-3, 1.0, 100);
  w.current = w.reference;
  const Mat3 Q = rotation_exp((170 * M_PI / 180) * Vec3(1, -2, 0.5).normalized());
  for (size_t i = 0; i < w.current.x.size(); ++i) {
    w.current.x[i] = Q * w.current.x[i] + Vec3(1e-2, -3e-3, 2e-2);
    w.current.R[i] = Q * w.current.R[i];
  }
  RodState st;
  const RodModel m = rod_model({circular_section(40e-6, 225e9, 98e9, 9130)}, {w}, {}, st);
  NodalForces f;
  ElementEnergies e;
  internal_forces(m, st, f, &e);
  EnergyTally t;
  add_strain_energies(e, t);
  Real fmax = 0, mmax = 0;
  for (int i = 0; i < m.num_nodes(); ++i) {
    fmax = std::max(fmax, f.f[i].norm());
    mmax = std::max(mmax, f.m[i].norm());
  }
  EXPECT_LT(t.strain(), 1e-25);
  EXPECT_LT(fmax, 1e-9);
  EXPECT_LT(mmax, 1e-13);
}

// The paper's wire on a stress-free 45 deg helix: energy < 1e-20 J and no motion
// (< 1e-11 m) over 2e-5 s of free dynamics.
TEST(RodVerification, StressFreeHelixStaysAtRest) {
  RodScene s = load("helix_rest.yaml");
  const RodRunResult r = run_rod_scene(s, nullptr, nullptr);
  std::printf("[measured] helix at rest: strain %.3g J, kinetic %.3g J, max displacement %.3g m\n",
              r.energy.strain(), r.energy.kinetic, max_displacement(s));
  EXPECT_LT(r.energy.strain(), 1e-20);
  EXPECT_LT(max_displacement(s), 1e-11);
}

// A straight wire with the helix's natural curvature and twist relaxes into the helix:
// all pairwise node distances match the helix's to 1e-4 of its radius, energy ~ 0.
TEST(RodVerification, StraightRodRelaxesIntoNaturalHelix) {
  RodScene s = load("helix_relax.yaml");
  const Real initial_strain = [&] {
    NodalForces f;
    ElementEnergies e;
    internal_forces(s.model, s.state, f, &e);
    EnergyTally t;
    add_strain_energies(e, t);
    return t.strain();
  }();
  const RodRunResult r = run_rod_scene(s, nullptr, nullptr);
  ASSERT_TRUE(r.converged);
  const WireShape helix = helix_wire(Vec3::Zero(), 2.5e-3, 15.707963267948966e-3, 1.0, 40);
  Real worst = 0;
  for (size_t i = 0; i < helix.x.size(); ++i)
    for (size_t j = i + 1; j < helix.x.size(); ++j)
      worst = std::max(worst, std::abs((s.state.x[i] - s.state.x[j]).norm() - (helix.x[i] - helix.x[j]).norm()));
  std::printf("[measured] helix relax: strain %.3g J (from %.3g J), worst distance error %.3g m, steps %ld\n",
              r.energy.strain(), initial_strain, worst, r.steps);
  EXPECT_LT(worst, 1e-4 * 2.5e-3);
  EXPECT_LT(r.energy.strain(), 1e-8 * initial_strain);
}

// End moment M = lambda 2 pi EI / L: the tip lies on the exact arc of curvature M/EI
// (within 0.1 % of L with 20 elements) and its rotation is kappa L; lambda = 1 closes
// the circle.
TEST(RodVerification, EndMomentCantileverFollowsExactArc) {
  const Real L = 0.1, EI = 1.0;
  for (Real lambda : {0.25, 0.5, 1.0}) {
    RodScene s = load("end_moment.yaml");
    s.loads[0].moment *= lambda;
    const RodRunResult r = run_rod_scene(s, nullptr, nullptr);
    ASSERT_TRUE(r.converged);
    const Real k = lambda * 2 * M_PI / L;
    const Vec3 exact(std::sin(k * L) / k, (1 - std::cos(k * L)) / k, 0);
    const int tip = s.node_index(0, -1);
    const Real err = (s.state.x[tip] - exact).norm() / L;
    const Vec3 t = s.state.q[tip] * Vec3::UnitX();
    const Real angle = std::atan2(t.y(), t.x());
    Real angle_exact = std::remainder(k * L, 2 * M_PI);
    std::printf("[measured] end moment lambda %.2f: tip error %.2e L, tip angle %.6f (exact %.6f), energy %.6g (exact %.6g)\n",
                lambda, err, angle, angle_exact, r.energy.strain(), lambda * lambda * 2 * M_PI * M_PI * EI / L);
    EXPECT_LT(err, 1e-3);
    EXPECT_NEAR(std::remainder(angle - angle_exact, 2 * M_PI), 0, 1e-6);
  }
}

// Cantilever under uniform load q (gravity): tip deflection q L^4/(8EI) and rotation
// q L^3/(6EI); errors decrease with the mesh at order >= 1.8 (lumped loads: O(h^2)),
// and are below 0.3 % with 16 elements.
TEST(RodVerification, UniformLoadCantileverConvergesToEulerBernoulli) {
  const Real L = 0.1, EI = 1.0, q = 8.0;  // rho A g with rho A = 1 kg/m
  const Real d_exact = q * std::pow(L, 4) / (8 * EI), r_exact = q * std::pow(L, 3) / (6 * EI);
  Real prev_d = 0, prev_r = 0;
  for (int n : {2, 4, 8, 16}) {
    RodScene s = load_with_elements("cantilever_gravity.yaml", n);
    s.mass.sphere_radius = 0.5 * L / n;
    const RodRunResult r = run_rod_scene(s, nullptr, nullptr);
    ASSERT_TRUE(r.converged);
    const int tip = s.node_index(0, -1);
    const Real d = -s.state.x[tip].y();
    const Vec3 t = s.state.q[tip] * Vec3::UnitX();
    const Real rot = -std::atan2(t.y(), t.x());
    const Real ed = std::abs(d - d_exact) / d_exact, er = std::abs(rot - r_exact) / r_exact;
    std::printf("[measured] uniform load, %2d elements: deflection error %.3e, rotation error %.3e", n, ed, er);
    if (prev_d > 0)
      std::printf(", order %.2f / %.2f", std::log2(prev_d / ed), std::log2(prev_r / er));
    std::printf(" (%ld steps)\n", r.steps);
    if (prev_d > 0) {
      EXPECT_GT(std::log2(prev_d / ed), 1.8);
      EXPECT_GT(std::log2(prev_r / er), 1.8);
    }
    if (n == 16) {
      EXPECT_LT(ed, 3e-3);
      EXPECT_LT(er, 3e-3);
    }
    prev_d = ed;
    prev_r = er;
  }
}

// Pure torsion: tip twist T L / GJ = 0.5 rad to 1e-6.
TEST(RodVerification, PureTorsion) {
  RodScene s = load("torsion.yaml");
  const RodRunResult r = run_rod_scene(s, nullptr, nullptr);
  ASSERT_TRUE(r.converged);
  const int tip = s.node_index(0, -1);
  const Vec3 phi = quat_log(s.state.q[tip] * s.initial.q[tip].conjugate());
  std::printf("[measured] torsion: twist %.9f rad (exact 0.5)\n", phi.x());
  EXPECT_NEAR(phi.x(), 0.5, 1e-6);
  EXPECT_LT(phi.tail<2>().norm(), 1e-9);
}

// 45 deg bend (Bathe & Bolourchi 1979), 8 elements, P = 600: tip within 1 % (of the
// tip displacement) of Simo & Vu-Quoc's (47.23, 15.79, 53.37).
TEST(RodVerification, FortyFiveDegreeBend) {
  RodScene s = load("bend45.yaml");
  const RodRunResult r = run_rod_scene(s, nullptr, nullptr);
  ASSERT_TRUE(r.converged);
  const int tip = s.node_index(0, -1);
  const Vec3 x = s.state.x[tip] * 1e3;  // in the problem's units
  const Vec3 ref(47.23, 15.79, 53.37);
  const Vec3 u_ref = ref - s.initial.x[tip] * 1e3;
  const Real err = (x - ref).norm() / u_ref.norm();
  std::printf("[measured] 45 deg bend: tip (%.3f, %.3f, %.3f), reference (47.23, 15.79, 53.37), error %.2e of |u|\n",
              x.x(), x.y(), x.z(), err);
  EXPECT_LT(err, 0.01);
}

// Driven end (linear ramps of displacement and rotation): strain energy ½EA d²/L +
// ½GJ phi²/L to 1e-6, and the supports' work = strain + damping dissipation to 1e-4.
TEST(RodVerification, DrivenEndEnergyAndWork) {
  RodScene s = load("driven_end.yaml");
  const RodRunResult r = run_rod_scene(s, nullptr, nullptr);
  ASSERT_TRUE(r.converged);
  const Real L = 0.1, d = 1e-4, phi = M_PI / 6;
  const Real exact = 0.5 * 1e4 * d * d / L + 0.5 * 1.0 * phi * phi / L;
  const EnergyTally& e = r.energy;
  std::printf("[measured] driven end: strain %.9g J (exact %.9g), work %.6g, damping %.6g, balance %.2e\n",
              e.strain(), exact, e.external_work, e.damping_dissipated,
              (e.strain() + e.kinetic + e.damping_dissipated - e.external_work) / e.external_work);
  EXPECT_NEAR(e.strain(), exact, 1e-6 * exact);
  EXPECT_NEAR(e.strain() + e.kinetic + e.damping_dissipated, e.external_work, 1e-4 * e.external_work);
  const int tip = s.node_index(0, -1);
  EXPECT_NEAR(s.state.x[tip].x(), L + d, 1e-15);
}
