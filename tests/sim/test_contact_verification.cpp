// Dynamic verification of contact with the rod Integrator (corotational beams, lumped
// mass, velocity-Verlet predictor-corrector) on the paper's wire (Ø 0.04 mm Co-Cr,
// 0.15 mm elements, k_n = 1 % EA/l_e):
//  - restitution: a rod dropped flat on a plane rebounds with e within 2 % of the set
//    value (release rule: the pair separates when the total normal force reaches zero);
//  - incline: below atan(mu_stick) the rod stays put (drift < 1e-12 m over 1 ms); above
//    it, it slides with a = g (sin theta - mu_slip cos theta) within 2 %;
//  - energy balance of a frictional scene (a rod dropped across another lying on an
//    inclined plane, wall and wire-wire friction, gravity, Rayleigh damping) closes.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "core/integrator.h"
#include "core/rod_builder.h"
#include "core/wall_contact.h"
#include "core/walls.h"
#include "core/wire_contact.h"
#include "sim/loads.h"

using namespace braid;

namespace {

constexpr Real kR = 0.02e-3;   // wire radius [m]
constexpr Real kL = 0.15e-3;   // element length [m]

Section paper_wire() { return circular_section(2 * kR, 225e9, 98e9, 9130); }

struct Rods {
  RodModel model;
  RodState state;
};

Rods straight_rods(const std::vector<std::pair<Vec3, Vec3>>& rods, int elements) {
  Rods r;
  std::vector<WireInput> in;
  for (const auto& [start, dir] : rods) {
    WireInput w;
    const Vec3 n = std::abs(dir.normalized().z()) < 0.9 ? Vec3::UnitZ() : Vec3::UnitX();
    w.current = straight_wire(start, dir, elements * kL, elements, n);
    in.push_back(w);
  }
  r.model = rod_model({paper_wire()}, in, MassOptions{}, r.state);
  return r;
}

Vec3 mean_velocity(const Rods& r, int n0, int n1) {
  Vec3 p = Vec3::Zero();
  Real m = 0;
  for (int i = n0; i < n1; ++i) {
    p += r.model.node_mass[i] * r.state.v[i];
    m += r.model.node_mass[i];
  }
  return p / m;
}

Real measured_restitution(Real e) {
  Rods r = straight_rods({{Vec3(0, 0, kR + 1e-9), Vec3::UnitX()}}, 40);
  const Real v0 = 0.01;
  for (Vec3& v : r.state.v) v = Vec3(0, 0, -v0);
  WallContact wc(r.model);
  ContactParams p = default_artery_contact();
  p.restitution = e;
  wc.add_wall(std::make_shared<PlaneWall>(Vec3::Zero(), Vec3::UnitZ()), p);
  IntegratorSettings s;
  s.mode = IntegratorSettings::Mode::kFixed;
  s.psi = 0;     // no Rayleigh damping: only the contact dashpot dissipates
  s.dt = 2e-9;   // ~100 steps per contact (k_n = 1.9e4 N/m, node mass 1.7e-9 kg)
  Integrator integ(r.model, r.state, s);
  integ.add_term(&wc);
  integ.advance_to(4e-6);  // contact lasts ~0.6 us; then free flight
  EXPECT_EQ(wc.active_contacts(0), 0);
  return mean_velocity(r, 0, r.model.num_nodes()).z() / v0;
}

}  // namespace

TEST(ContactVerification, RestitutionOfRodDroppedFlat) {
  for (Real e : {0.1, 0.5}) {
    const Real got = measured_restitution(e);
    std::printf("[ restitution ] set e = %.3f  measured %.5f  (error %.2f %%)\n", e, got, 100 * (got / e - 1));
    EXPECT_NEAR(got, e, 0.02 * e);
  }
}

namespace {

struct InclineResult {
  Real drift = 0;         // max displacement of any node along the slope [m]
  Real acceleration = 0;  // measured along the slope (down positive) [m/s^2]
};

// A rod lying across the slope (along y) on a plane tilted by theta about y, gravity -z.
// `preload`: start from the static equilibrium, tangential springs included (set through
// the checkpoint interface, layout of WallContact::save_state), so that no start-up
// transient can push a contact past its stick limit.
InclineResult incline(Real theta, Real t1, Real t2, bool preload = false) {
  const Vec3 n(-std::sin(theta), 0, std::cos(theta));   // plane normal
  const Vec3 down(-std::cos(theta), 0, -std::sin(theta));  // down-slope unit vector
  const Real g = 9.81;
  ContactParams p = default_artery_contact();          // mu_stick 0.1, mu_slip 0.09
  const Real k = p.stiffness_fraction * paper_wire().EA / kL;
  const Real m = paper_wire().rho_A * kL;
  // Start every node at its own static penetration m_i g cos(theta) / k_n (end nodes
  // carry half the mass), so that the rod neither hops nor sinks at t = 0.
  Rods r = straight_rods({{n * kR, Vec3::UnitY()}}, 20);
  // Uniform nodal masses (the lumped end nodes carry half): the static state is then
  // exactly straight, so no bending vibration starts from it.
  for (int i = 0; i < r.model.num_nodes(); ++i) r.model.node_mass[i] = m;
  for (int i = 0; i < r.model.num_nodes(); ++i)
    r.state.x[i] -= n * (r.model.node_mass[i] * g * std::cos(theta) / k);
  WallContact wc(r.model);
  wc.add_wall(std::make_shared<PlaneWall>(Vec3::Zero(), n), p);
  if (preload) {
    std::vector<Real> st{0, 0, 0, 0};
    for (int i = 0; i < r.model.num_nodes(); ++i) {
      const Vec3 xi = down * (r.model.node_mass[i] * g * std::sin(theta) / k);
      st.insert(st.end(), {xi.x(), xi.y(), xi.z()});
    }
    wc.load_state(st);
  }
  Gravity grav(r.state, Vec3(0, 0, -g));
  IntegratorSettings s;
  s.mode = IntegratorSettings::Mode::kFixed;
  s.psi = 0;
  s.dt = 1e-8;
  Integrator integ(r.model, r.state, s);
  integ.add_term(&wc);
  integ.add_term(&grav);
  const std::vector<Vec3> x0 = r.state.x;
  integ.advance_to(t1);
  const Real v1 = mean_velocity(r, 0, r.model.num_nodes()).dot(down);
  integ.advance_to(t2);
  const Real v2 = mean_velocity(r, 0, r.model.num_nodes()).dot(down);
  InclineResult out;
  for (int i = 0; i < r.model.num_nodes(); ++i) out.drift = std::max(out.drift, std::abs((r.state.x[i] - x0[i]).dot(down)));
  out.acceleration = (v2 - v1) / (t2 - t1);
  EXPECT_EQ(wc.active_contacts(0), r.model.num_nodes());  // it stays on the plane
  return out;
}

}  // namespace

TEST(ContactVerification, InclineStickBelowAndSlideAbove) {
  const Real mu_stick = 0.1, mu_slip = 0.09, g = 9.81;
  const Real crit = std::atan(mu_stick);
  // (a) 0.5 atan(mu_stick), released at rest with unloaded springs (dynamic start-up);
  // (b) 0.85 and 0.95 atan(mu_stick), started from static equilibrium.  A contact that has been
  // pushed into slip re-sticks only when its trial force falls back below mu_stick f_n,
  // and the regularised slip force of eq. 7 lets a slipping contact creep at
  // v* = eps_t tan(theta) / (mu_slip - tan(theta)) (2e-5 m/s at 0.85 atan(mu_stick)): a
  // dynamic start at (b) does creep (measured 3e-8 m over 2 ms; docs/model_contact.md).
  for (auto [frac, preload] : {std::pair<Real, bool>{0.5, false}, {0.85, true}, {0.95, true}}) {
    const Real theta = frac * crit;
    const InclineResult r = incline(theta, 5e-4, 1e-3, preload);
    std::printf("[ incline ] theta = %.3f deg (< %.3f)%s: drift %.3e m, a = %.3e m/s^2\n", theta * 180 / M_PI,
                crit * 180 / M_PI, preload ? " from equilibrium" : "", r.drift, r.acceleration);
    EXPECT_LT(r.drift, 1e-12);  // the tangential spring stretch is m g sin(theta) / k_t ~ 1e-13 m
    EXPECT_LT(std::abs(r.acceleration), 1e-6);
  }
  for (Real deg : {10.0, 20.0}) {
    const Real theta = deg * M_PI / 180;
    const InclineResult r = incline(theta, 2e-4, 5e-4);
    const Real a = g * (std::sin(theta) - mu_slip * std::cos(theta));
    std::printf("[ incline ] theta = %.1f deg: a = %.5f m/s^2, expected %.5f (error %.2f %%)\n", deg,
                r.acceleration, a, 100 * (r.acceleration / a - 1));
    EXPECT_NEAR(r.acceleration, a, 0.02 * a);
  }
}

// Energy balance: strain + kinetic + contact (stored) + all dissipation - external work
// = initial energy.  A rod B falls across rod A, which lies on an inclined plane; both
// wall (artery, mu 0.1) and wire-wire (mu 0.8) friction act, with Rayleigh damping.
TEST(ContactVerification, EnergyBalanceOfFrictionalScene) {
  const Real theta = 15 * M_PI / 180;
  const Vec3 n(-std::sin(theta), 0, std::cos(theta));
  Rods r = straight_rods({{n * kR + Vec3(0, -10 * kL, 0), Vec3::UnitY()},
                          {n * (3 * kR + 2e-7) - 10 * kL * Vec3(std::cos(theta), 0.3, std::sin(theta)).normalized(),
                           Vec3(std::cos(theta), 0.3, std::sin(theta))}},
                         20);
  const int nA = r.model.wires[0].node_count;
  for (int i = nA; i < r.model.num_nodes(); ++i) r.state.v[i] = -0.05 * n + Vec3(0, 0.01, 0);
  WallContact wc(r.model);
  wc.add_wall(std::make_shared<PlaneWall>(Vec3::Zero(), n), default_artery_contact());
  WireContact ww(r.model, WireContactParams());
  ww.record_contacts(true);
  Gravity grav(r.state, Vec3(0, 0, -9.81));
  IntegratorSettings s;
  s.mode = IntegratorSettings::Mode::kAdaptive;
  s.psi = 100;
  Integrator integ(r.model, r.state, s);
  integ.add_term(&wc);
  integ.add_term(&ww);
  integ.add_term(&grav);
  integ.initialize();
  auto total = [](const EnergyTally& t) {
    return t.strain() + t.kinetic + t.contact + t.damping_dissipated + t.contact_damping_dissipated +
           t.friction_dissipated - t.external_work;
  };
  const EnergyTally t0 = integ.energies();
  const Real E0 = total(t0);
  Real worst = 0, scale = t0.kinetic;
  bool touched = false;
  while (r.state.time < 2e-5) {
    integ.step();
    const EnergyTally t = integ.energies();
    worst = std::max(worst, std::abs(total(t) - E0));
    scale = std::max({scale, t.kinetic, std::abs(t.external_work)});
    touched = touched || !ww.contacts().empty();
  }
  const EnergyTally t = integ.energies();
  std::printf("[ energy ] steps %ld: KE0 %.3e J, friction %.3e, contact damping %.3e, Rayleigh %.3e, "
              "external %.3e, worst imbalance %.3e J (%.3f %% of %.3e)\n",
              integ.steps(), t0.kinetic, t.friction_dissipated, t.contact_damping_dissipated,
              t.damping_dissipated, t.external_work, worst, 100 * worst / scale, scale);
  EXPECT_TRUE(touched);
  EXPECT_GT(t.friction_dissipated, 0.01 * t0.kinetic);
  EXPECT_GT(t.contact_damping_dissipated, 0.01 * t0.kinetic);
  EXPECT_LT(worst, 0.01 * scale);
}

namespace {
// The frictional scene of the energy test, N steps; optionally checkpointed after `split`
// steps into a fresh integrator + fresh terms.  Returns positions and the energy tally.
std::vector<Real> contact_run(int steps, int split) {
  const Real theta = 15 * M_PI / 180;
  const Vec3 n(-std::sin(theta), 0, std::cos(theta));
  auto build = [&](Rods& r) {
    r = straight_rods({{n * kR + Vec3(0, -10 * kL, 0), Vec3::UnitY()},
                       {n * (3 * kR + 2e-7) - 10 * kL * Vec3(std::cos(theta), 0.3, std::sin(theta)).normalized(),
                        Vec3(std::cos(theta), 0.3, std::sin(theta))}},
                      20);
    for (int i = r.model.wires[0].node_count; i < r.model.num_nodes(); ++i) r.state.v[i] = -0.05 * n;
  };
  struct Run {
    Rods r;
    std::unique_ptr<WallContact> wc;
    std::unique_ptr<WireContact> ww;
    std::unique_ptr<Gravity> grav;
    std::unique_ptr<Integrator> integ;
  };
  auto make = [&](Run& run) {
    build(run.r);
    run.wc = std::make_unique<WallContact>(run.r.model);
    run.wc->add_wall(std::make_shared<PlaneWall>(Vec3::Zero(), n), default_artery_contact());
    run.ww = std::make_unique<WireContact>(run.r.model, WireContactParams());
    run.grav = std::make_unique<Gravity>(run.r.state, Vec3(0, 0, -9.81));
    run.integ = std::make_unique<Integrator>(run.r.model, run.r.state, IntegratorSettings{});
    run.integ->add_term(run.wc.get());
    run.integ->add_term(run.ww.get());
    run.integ->add_term(run.grav.get());
  };
  Run a;
  make(a);
  for (int k = 0; k < split; ++k) a.integ->step();
  Run* cur = &a;
  Run b;
  if (split < steps) {
    std::vector<Real> ck;
    a.integ->save_state(ck);
    make(b);
    b.integ->load_state(ck);
    cur = &b;
  }
  for (int k = split; k < steps; ++k) cur->integ->step();
  std::vector<Real> out;
  for (const Vec3& x : cur->r.state.x) out.insert(out.end(), {x.x(), x.y(), x.z()});
  const EnergyTally t = cur->integ->energies();
  out.insert(out.end(), {t.contact, t.friction_dissipated, t.contact_damping_dissipated, t.external_work});
  out.push_back(Real(cur->ww->history_size()));
  return out;
}
}  // namespace

// Checkpoint-restart through the Integrator with both contact terms is bitwise exact,
// with the split in the middle of the impact (friction springs live).
TEST(ContactVerification, CheckpointRestartWithContactIsBitwise) {
  const auto whole = contact_run(600, 600);
  const auto split = contact_run(600, 350);
  ASSERT_GT(whole.back(), 0);  // wire-wire springs alive at the end
  EXPECT_EQ(whole, split);
}
