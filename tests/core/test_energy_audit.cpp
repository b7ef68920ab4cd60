// Energy audit (Integrator::set_energy_audit): its parts add up to the global energy
// balance of energies() and leave the run bitwise unchanged; a conservative wall's
// residual is a quadrature error that falls with the step at second order, a dashpot's at
// first order; a ledger that does not match its forces shows in its own term only.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "core/integrator.h"
#include "core/rod_builder.h"
#include "core/wall_contact.h"
#include "core/walls.h"
#include "sim/loads.h"

using namespace braid;

namespace {

Section paper_wire() { return circular_section(40e-6, 225e9, 98e9, 9130); }

// The global residual of the balance between two tallies (the definition of the
// summary's energy_balance: stored change + dissipated - external work).
Real balance(const EnergyTally& a, const EnergyTally& b) {
  return (b.strain() + b.kinetic + b.contact) - (a.strain() + a.kinetic + a.contact) +
         (b.friction_dissipated - a.friction_dissipated) +
         (b.contact_damping_dissipated - a.contact_damping_dissipated) +
         (b.damping_dissipated - a.damping_dissipated) - (b.external_work - a.external_work);
}

struct Bouncer {
  RodModel model;
  RodState state;
};

// A free straight rod (2 mm, 20 elements) above the plane z = 0, tilted so that its
// nodes reach the plane one after another, falling at 0.2 m/s and sliding along x at
// 0.05 m/s.
Bouncer bouncer() {
  Bouncer b;
  WireInput w;
  const Real L = 2e-3, r = 20e-6;
  w.current = straight_wire(Vec3(0, 0, r + 1e-6), Vec3(1, 0, 0.002).normalized(), L, 20);
  w.reference = w.current;
  MassOptions mo;
  mo.sphere_radius = 0.1e-3;  // the element length: the axial modes set the stable step
  b.model = rod_model({paper_wire()}, {w}, mo, b.state);
  for (Vec3& v : b.state.v) v = Vec3(0.05, 0, -0.2);
  return b;
}

// Run the bouncer for 0.1 ms (the rod lands and leaves the plane) at the fixed step
// fraction x its stability bound, with the wall's contact parameters p: the wall term's
// audit residual [J], relative to the initial kinetic energy.
Real bounce(Real fraction, const ContactParams& p, IntegratorSettings::TermVelocity tv) {
  Bouncer b = bouncer();
  IntegratorSettings s;
  s.mode = IntegratorSettings::Mode::kFixed;
  s.psi = 0;
  s.term_velocity = tv;
  Integrator integ(b.model, b.state, s);
  WallContact wall(b.model);
  wall.add_wall(std::make_shared<PlaneWall>(Vec3::Zero(), Vec3::UnitZ()), p, "floor");
  integ.add_term(&wall, "floor");
  integ.set_energy_audit(true);
  integ.initialize();
  s.dt = fraction * integ.stable_dt();
  integ.set_settings(s);
  const Real k0 = integ.energies().kinetic;
  integ.advance_to(0.1e-3);
  return integ.energy_audit().terms.at(0).residual / k0;
}

}  // namespace

// A clamped cantilever pushed by a ramped tip load onto a frictional plane, with Rayleigh
// damping: the audit's parts sum to the balance of energies() over the same interval
// (to 1e-9 of the external work), the load's own ledger matches its work (the load books
// the same trapezoidal work), and the run is bitwise the one without the audit.  Turning
// the audit on mid-run restarts it there.
TEST(EnergyAudit, PartsAddUpToTheBalanceAndChangeNothing) {
  auto run = [](bool audit, EnergyAudit* out, Real* global, Real* w_ext, RodState* final_state) {
    WireInput w;
    const Real L = 5e-3, r = 20e-6;
    w.current = straight_wire(Vec3(0, 0, r + 1e-6), Vec3::UnitX(), L, 10);
    w.reference = w.current;
    MassOptions mo;
    mo.sphere_radius = 0.25e-3;
    RodState st;
    RodModel m = rod_model({paper_wire()}, {w}, mo, st);
    NodeDriver d;
    d.node = 0;
    PrescribedMotion clamp(st, {d});
    IntegratorSettings s;
    s.psi = 500;
    Integrator integ(m, st, s);
    integ.set_kinematics(&clamp);
    NodalLoad l;
    l.node = 10;
    l.force = Vec3(2e-5, 0, -3e-4);
    l.ramp = {0, 1e-3};
    NodalLoads loads(st, {l});
    WallContact wall(m);
    ContactParams p = default_artery_contact();
    p.mu_stick = 0.3;
    wall.add_wall(std::make_shared<PlaneWall>(Vec3::Zero(), Vec3::UnitZ()), p, "floor");
    integ.add_term(&loads, "load");
    integ.add_term(&wall, "floor");
    integ.advance_to(0.2e-3);
    if (audit) integ.set_energy_audit(true);
    integ.step();  // the audit (re)starts at the end of the first accepted step
    const EnergyTally e0 = integ.energies();
    const long steps0 = integ.steps();
    integ.advance_to(3e-3);
    const EnergyTally e1 = integ.energies();
    if (out) {
      *out = integ.energy_audit();
      EXPECT_EQ(out->steps, integ.steps() - steps0);
    }
    *global = balance(e0, e1);
    *w_ext = e1.external_work - e0.external_work;
    *final_state = st;
  };
  EnergyAudit a;
  Real g_on = 0, g_off = 0, w_on = 0, w_off = 0;
  RodState s_on, s_off;
  run(true, &a, &g_on, &w_on, &s_on);
  run(false, nullptr, &g_off, &w_off, &s_off);
  ASSERT_EQ(a.terms.size(), 2u);
  EXPECT_EQ(a.terms[0].name, "load");
  EXPECT_EQ(a.terms[1].name, "floor");
  std::printf("[measured] W_ext %.4e J, global residual %.3e, audit: load %.3e, floor %.3e, elastic %.3e, "
              "dynamics %.3e, total %.3e\n",
              w_on, g_on, a.terms[0].residual, a.terms[1].residual, a.internal_residual, a.dynamics_residual,
              a.total());
  ASSERT_GT(w_on, 0);
  EXPECT_NEAR(a.total(), g_on, 1e-9 * w_on);
  EXPECT_LT(std::abs(a.terms[0].residual), 1e-9 * w_on);  // the load's ledger is its work
  EXPECT_LT(a.terms[1].work, 0);                           // the floor took energy
  for (size_t i = 0; i < s_on.x.size(); ++i) {
    EXPECT_EQ(s_on.x[i], s_off.x[i]);
    EXPECT_EQ(s_on.v[i], s_off.v[i]);
  }
  EXPECT_EQ(g_on, g_off);
}

// A frictionless elastic wall (restitution 1): its ledger (1/2 k delta^2) is the
// potential of its force, so its residual is the trapezoidal rule's error at the nodes'
// landing and lift-off and falls as h^2 (a rate of 1.6 or more between h and h/4).
// With a dashpot and friction (restitution 0.3, mu 0.3) the dissipation is booked by the
// trapezoidal rule over the step (trapezoid_dissipation) at the term velocity: with the
// midpoint velocity, which is the step's displacement / h, the residual falls as h^2
// (measured rate 1.94; 1.02 with the one-point booking before); with the predictor
// velocity v + h a it does not match the displacement, first order (measured 0.99).
TEST(EnergyAudit, WallResidualIsAQuadratureErrorThatFallsWithTheStep) {
  ContactParams elastic = default_artery_contact();
  elastic.mu_stick = 0;
  elastic.restitution = 1;
  ContactParams lossy = default_artery_contact();
  lossy.mu_stick = 0.3;
  lossy.restitution = 0.3;
  auto rate = [&](const ContactParams& p, IntegratorSettings::TermVelocity tv, const char* what) {
    const Real coarse = bounce(0.4, p, tv), fine = bounce(0.1, p, tv);
    const Real q = std::log(std::abs(coarse) / std::abs(fine)) / std::log(4.0);
    std::printf("[measured] %s: residual / initial kinetic energy %.3e (h = 0.4 dt_stable), %.3e (h / 4): rate %.2f\n",
                what, coarse, fine, q);
    EXPECT_LT(std::abs(coarse), 5e-2);
    return q;
  };
  using TV = IntegratorSettings::TermVelocity;
  EXPECT_GT(rate(elastic, TV::kMidpoint, "elastic wall"), 1.6);
  EXPECT_GT(rate(lossy, TV::kMidpoint, "dashpot + friction, midpoint"), 1.6);
  EXPECT_GT(rate(lossy, TV::kPredictor, "dashpot + friction, predictor"), 0.8);
}

// Off by default; energy_audit() then refuses.
TEST(EnergyAudit, OffByDefault) {
  Bouncer b = bouncer();
  Integrator integ(b.model, b.state);
  EXPECT_FALSE(integ.energy_audit_on());
  EXPECT_THROW(integ.energy_audit(), std::logic_error);
}

// After load_state() the audit restarts at the first accepted step (the committed state's
// per-term forces are not in a checkpoint) and then balances from there.
TEST(EnergyAudit, RestartsAfterLoadState) {
  std::vector<Real> saved;
  ContactParams p = default_artery_contact();
  p.mu_stick = 0.3;
  {
    Bouncer b = bouncer();
    Integrator integ(b.model, b.state);
    WallContact wall(b.model);
    wall.add_wall(std::make_shared<PlaneWall>(Vec3::Zero(), Vec3::UnitZ()), p, "floor");
    integ.add_term(&wall);
    integ.advance_to(10e-6);
    integ.save_state(saved);
  }
  Bouncer b = bouncer();
  Integrator integ(b.model, b.state);
  WallContact wall(b.model);
  wall.add_wall(std::make_shared<PlaneWall>(Vec3::Zero(), Vec3::UnitZ()), p, "floor");
  integ.add_term(&wall);
  integ.set_energy_audit(true);
  integ.load_state(saved);
  EXPECT_EQ(integ.energy_audit().steps, 0);
  EXPECT_EQ(integ.energy_audit().terms.at(0).name, "wall contact");  // no label: the term's name()
  integ.step();  // the restart
  const EnergyTally e0 = integ.energies();
  const long s0 = integ.steps();
  integ.advance_to(40e-6);
  const EnergyAudit a = integ.energy_audit();
  const EnergyTally e1 = integ.energies();
  EXPECT_EQ(a.steps, integ.steps() - s0);
  EXPECT_GT(a.steps, 100);
  EXPECT_LT(a.terms.at(0).work, 0);  // the rod landed in this interval
  EXPECT_NEAR(a.total(), balance(e0, e1), 1e-9 * e0.kinetic);
}
