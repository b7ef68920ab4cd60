// Integrator: free vibration frequency and energy conservation of a cantilever, damped
// energy balance, bitwise checkpoint-restart, thread-count independence, instability
// detection, stability bound at the paper's wire scale, the step limit of damping seen at the
// predictor velocity.
#include <gtest/gtest.h>
#include <omp.h>

#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "core/corrector_loop.h"
#include "core/predictor_loop.h"
#include "core/errors.h"
#include "core/integrator.h"
#include "core/rod_builder.h"
#include "core/rotation.h"
#include "sim/loads.h"

using namespace braid;

namespace {

// Paper wire: d = 0.04 mm, E = 225 GPa, G = 98 GPa, rho = 9130 kg/m^3.
Section paper_wire() { return circular_section(40e-6, 225e9, 98e9, 9130); }

struct Cantilever {
  RodModel model;
  RodState state;
  std::unique_ptr<PrescribedMotion> clamp;
};

// Cantilever along x of length L, N elements, clamped at node 0; optional initial
// deflection in y with the first mode shape (amplitude A at the tip).
Cantilever cantilever(Real L, int N, Real sphere_radius, Real A = 0, Real mass_scaling = 1) {
  Cantilever c;
  WireInput w;
  w.reference = straight_wire(Vec3::Zero(), Vec3::UnitX(), L, N);
  w.current = w.reference;
  if (A != 0) {
    const Real b = 1.875104068711961;
    const Real sg = (std::cosh(b) + std::cos(b)) / (std::sinh(b) + std::sin(b));
    auto phi = [&](Real s) { return std::cosh(b * s) - std::cos(b * s) - sg * (std::sinh(b * s) - std::sin(b * s)); };
    auto dphi = [&](Real s) { return b * (std::sinh(b * s) + std::sin(b * s) - sg * (std::cosh(b * s) - std::cos(b * s))); };
    const Real scale = A / phi(1);
    for (int i = 0; i <= N; ++i) {
      const Real s = Real(i) / N;
      w.current.x[i].y() = scale * phi(s);
      w.current.R[i] = rotation_exp(Vec3(0, 0, std::atan(scale * dphi(s) / L)));
    }
  }
  MassOptions mo;
  mo.sphere_radius = sphere_radius;
  mo.mass_scaling = mass_scaling;
  c.model = rod_model({paper_wire()}, {w}, mo, c.state);
  NodeDriver d;
  d.node = 0;
  c.clamp = std::make_unique<PrescribedMotion>(c.state, std::vector<NodeDriver>{d});
  return c;
}

// 12 wires of one helical turn (radius 2.5 mm, pitch 15.7 mm, 200 elements: 2,412 nodes,
// above the parallel threshold) as their reference, laid out straight along `direction`,
// 1 mm apart: every element strained.
std::vector<WireInput> straightened_helices(const Vec3& direction) {
  std::vector<WireInput> wires;
  for (int k = 0; k < 12; ++k) {
    WireInput w;
    w.reference = helix_wire(Vec3::Zero(), 2.5e-3, 15.7e-3, 1.0, 200, k * M_PI / 6);
    w.current = straight_wire(Vec3(0, 1e-3 * k, 0), direction, 0.03, 200);
    wires.push_back(w);
  }
  return wires;
}

// Four wires of one helical turn (radius 2.5 mm, pitch 8 mm) of counts[k] elements as their
// reference, laid out straight 20 mm long along (1, 0.2, 0.1), 1 mm apart.
std::vector<WireInput> straightened_helices4(const std::array<int, 4>& counts) {
  std::vector<WireInput> wires;
  for (int k = 0; k < 4; ++k) {
    WireInput w;
    w.reference = helix_wire(Vec3::Zero(), 2.5e-3, 8e-3, 1.0, counts[k], k * M_PI / 2);
    w.current = straight_wire(Vec3(0, 1e-3 * k, 0), Vec3(1, 0.2, 0.1), 20e-3, counts[k]);
    wires.push_back(w);
  }
  return wires;
}

}  // namespace

// First bending frequency within 1 % of 1.875104^2 sqrt(EI / (rho A L^4)) / (2 pi), and
// total energy of the undamped run bounded (|E - E0| / E0 < 1e-3 over 3 periods).
TEST(Integrator, CantileverFrequencyAndEnergyDrift) {
  const Real L = 5e-3;
  const int N = 20;
  for (auto mode : {IntegratorSettings::Mode::kFixed, IntegratorSettings::Mode::kAdaptive}) {
    Cantilever c = cantilever(L, N, 0.5 * L / N, 1e-3 * L);
    IntegratorSettings s;
    s.mode = mode;
    s.psi = 0;
    s.dt = 1.0;  // capped by the stability bound
    s.dt_max = 1.0;
    Integrator integ(c.model, c.state, s);
    integ.set_kinematics(c.clamp.get());
    const Section sec = paper_wire();
    const Real f_exact = std::pow(1.875104068711961, 2) * std::sqrt(sec.EI / (sec.rho_A * std::pow(L, 4))) / (2 * M_PI);
    const int tip = N;
    Real E0 = -1, drift = 0;
    std::vector<Real> crossings;
    Real y_prev = c.state.x[tip].y(), t_prev = 0;
    while (crossings.size() < 7) {
      integ.step();
      const EnergyTally e = integ.energies();
      const Real E = e.strain() + e.kinetic;
      if (E0 < 0) E0 = E;
      drift = std::max(drift, std::abs(E - E0) / E0);
      const Real y = c.state.x[tip].y(), t = c.state.time;
      if ((y_prev > 0) != (y > 0)) crossings.push_back(t_prev + (t - t_prev) * y_prev / (y_prev - y));
      y_prev = y;
      t_prev = t;
      ASSERT_LT(t, 20 / f_exact);
    }
    const Real period = (crossings[6] - crossings[0]) / 3;
    const Real err = std::abs(1 / period - f_exact) / f_exact;
    std::printf("[measured] mode %d: f = %.6g Hz (exact %.6g), rel error %.2e, energy drift %.2e, steps %ld, dt %.3g s\n",
                int(mode), 1 / period, f_exact, err, drift, integ.steps(), integ.stable_dt());
    EXPECT_LT(err, 0.01);
    EXPECT_LT(drift, 1e-3);
  }
}

// IntegratorSettings::damping_mass on the cantilever's first mode, masses scaled by a = 16
// against a = 1: the period grows by sqrt(a) = 4, and the logarithmic decrement per period
// (psi / 2 times the period, on the masses the integrator is given) is
//   scaled: psi on the scaled masses, 4 x the real mass's (sqrt(a));
//   real:   psi / a on the scaled masses, 1/4 of it (1 / sqrt(a));
//   modal:  psi / sqrt(a), the real mass's: the damping ratio kept.
// Tolerance 3 %: the damped period differs from the undamped one by 0.7 % at the largest
// damping ratio here (0.11).
TEST(Integrator, DampingMassKeepsTheChosenDampingAcrossMassScaling) {
  const Real L = 5e-3;
  const int N = 10;
  struct Measured { Real period = 0, decrement = 0; };
  auto measure = [&](Real a, IntegratorSettings::DampingMass dm) {
    Cantilever c = cantilever(L, N, 0.5 * L / N, 1e-3 * L, a);
    IntegratorSettings s;
    s.psi = 400;
    s.damping_mass = dm;
    s.dt = 1.0;
    s.dt_max = 1.0;
    Integrator integ(c.model, c.state, s.for_mass_scaling(a));
    integ.set_kinematics(c.clamp.get());
    std::vector<Real> peaks, times;
    Real y0 = c.state.x[N].y(), y1 = y0;
    while (peaks.size() < 4) {
      integ.step();
      const Real y2 = c.state.x[N].y();
      if (y1 > y0 && y1 >= y2 && y1 > 0) {  // a maximum of the tip deflection
        peaks.push_back(y1);
        times.push_back(c.state.time);
      }
      y0 = y1;
      y1 = y2;
      if (c.state.time > 0.1) break;
    }
    EXPECT_EQ(peaks.size(), 4u);
    Measured m;
    if (peaks.size() == 4) {
      m.period = (times[3] - times[0]) / 3;
      m.decrement = std::log(peaks[0] / peaks[3]) / 3;
    }
    return m;
  };
  using DM = IntegratorSettings::DampingMass;
  const Measured ref = measure(1, DM::kScaled);
  EXPECT_NEAR(ref.decrement, 0.5 * 400 * ref.period, 0.03 * ref.decrement);
  for (DM dm : {DM::kScaled, DM::kReal, DM::kModal}) {
    IntegratorSettings s;
    s.damping_mass = dm;
    EXPECT_EQ(s.psi_for(1), s.psi);  // at the real mass all three are one run
    const Measured m = measure(16, dm);
    const Real expected = dm == DM::kScaled ? 4 * ref.decrement : dm == DM::kReal ? ref.decrement / 4 : ref.decrement;
    std::printf("[measured] damping_mass %d, a = 16: period %.4g s (a = 1: %.4g), decrement %.4f (a = 1: %.4f, "
                "expected %.4f)\n", int(dm), m.period, ref.period, m.decrement, ref.decrement, expected);
    EXPECT_NEAR(m.period / ref.period, 4, 0.03 * 4);
    EXPECT_NEAR(m.decrement, expected, 0.03 * expected);
  }
}

// With damping and a ramped tip load, strain + kinetic + damping - external work stays
// constant to 1e-3 of the external work.
TEST(Integrator, DampedEnergyBalance) {
  const Real L = 5e-3;
  Cantilever c = cantilever(L, 10, 0.5 * L / 10);
  IntegratorSettings s;
  s.psi = 2000;
  s.dt = 1.0;
  s.dt_max = 1.0;
  Integrator integ(c.model, c.state, s);
  integ.set_kinematics(c.clamp.get());
  NodalLoad l;
  l.node = 10;
  l.force = Vec3(0, 1e-4, 2e-5);
  l.moment = Vec3(1e-8, 0, 0);
  l.ramp = {0, 2e-3};
  NodalLoads loads(c.state, {l});
  integ.add_term(&loads);
  integ.advance_to(5e-3);
  const EnergyTally e = integ.energies();
  const Real balance = e.strain() + e.kinetic + e.damping_dissipated - e.external_work;
  std::printf("[measured] W = %.4e J, U = %.4e, K = %.3e, D = %.4e, imbalance %.2e\n", e.external_work,
              e.strain(), e.kinetic, e.damping_dissipated, balance / e.external_work);
  EXPECT_GT(e.damping_dissipated, 0);
  EXPECT_LT(std::abs(balance), 1e-3 * e.external_work);
}

// A run split at a checkpoint is bitwise identical to the unsplit run.
TEST(Integrator, CheckpointRestartIsBitwise) {
  auto run = [](int split) {
    Cantilever c = cantilever(5e-3, 10, 2.5e-4);
    IntegratorSettings s;
    s.dt = 1.0;
    s.dt_max = 1.0;
    s.psi = 500;
    NodalLoad l;
    l.node = 10;
    l.force = Vec3(0, 1e-4, 0);
    l.follower = true;
    std::vector<Real> ckpt;
    const RodState initial = c.state;  // a restart rebuilds the scene from its initial state
    {
      NodalLoads loads(c.state, {l});
      Integrator integ(c.model, c.state, s);
      integ.set_kinematics(c.clamp.get());
      integ.add_term(&loads);
      for (int i = 0; i < split; ++i) integ.step();
      integ.save_state(ckpt);
    }
    RodState fresh = initial;  // overwritten by load_state
    NodalLoads loads(initial, {l});
    Integrator integ(c.model, fresh, s);
    integ.set_kinematics(c.clamp.get());
    integ.add_term(&loads);
    integ.load_state(ckpt);
    for (int i = split; i < 300; ++i) integ.step();
    return std::make_pair(fresh, integ.energies());
  };
  const auto a = run(0), b = run(137);
  for (size_t i = 0; i < a.first.x.size(); ++i) {
    EXPECT_EQ(a.first.x[i], b.first.x[i]);
    EXPECT_EQ(a.first.q[i].coeffs(), b.first.q[i].coeffs());
    EXPECT_EQ(a.first.w[i], b.first.w[i]);
  }
  EXPECT_EQ(a.second.external_work, b.second.external_work);
  EXPECT_EQ(a.second.damping_dissipated, b.second.damping_dissipated);
  EXPECT_EQ(a.first.time, b.first.time);
}

// internal_forces gives bitwise identical results with 1 and 2 threads.
TEST(Integrator, InternalForcesIndependentOfThreadCount) {
  RodState st;
  RodModel m = rod_model({paper_wire()}, straightened_helices4({200, 200, 200, 200}), {}, st);
  NodalForces f1, f2;
  ElementEnergies e1, e2;
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  internal_forces(m, st, f1, &e1);
  omp_set_num_threads(2);
  internal_forces(m, st, f2, &e2);
  omp_set_num_threads(saved);
  for (int i = 0; i < m.num_nodes(); ++i) {
    EXPECT_EQ(f1.f[i], f2.f[i]);
    EXPECT_EQ(f1.m[i], f2.m[i]);
  }
  EXPECT_EQ(e1.bend, e2.bend);
  EXPECT_GT(f1.f[50].norm(), 0);
}

// The chain path of internal_forces (the triads converted as the elements need them, the
// ends added straight into the nodes' sums) is bitwise the gather path (matrix array,
// element buffer, lists) at 1, 2 and 3 threads: wires of 200, 201, 199 and 203 elements, so
// that the four-element groups straddle wires, the threads' shares split wires (the end
// added after the barrier) and three elements are left over.  A model whose elements are
// not in chain order takes the gather path.
TEST(Integrator, InternalForcesChainPathIsBitwiseTheGatherPath) {
  RodState st;
  const RodModel m = rod_model({paper_wire()}, straightened_helices4({200, 201, 199, 203}), {}, st);
  ASSERT_EQ(m.num_elements() % 4, 3);
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  NodalForces ref;
  ElementEnergies eref;
  InternalForceWorkspace gather;
  gather.chain_path = false;
  internal_forces(m, st, ref, &eref, &gather);
  for (int threads : {1, 2, 3}) {
    omp_set_num_threads(threads);
    NodalForces f;
    ElementEnergies e;
    InternalForceWorkspace ws;
    internal_forces(m, st, f, &e, &ws);
    EXPECT_TRUE(ws.chain);
    for (int i = 0; i < m.num_nodes(); ++i) {
      ASSERT_EQ(f.f[i], ref.f[i]) << "node " << i << ", " << threads << " threads";
      ASSERT_EQ(f.m[i], ref.m[i]) << "node " << i << ", " << threads << " threads";
    }
    EXPECT_EQ(e.stretch, eref.stretch);
    EXPECT_EQ(e.bend, eref.bend);
    EXPECT_EQ(e.twist, eref.twist);
    // the same workspace again (the forces overwritten, not added to)
    internal_forces(m, st, f, &e, &ws);
    EXPECT_EQ(f.f, ref.f);
  }
  omp_set_num_threads(saved);
  EXPECT_GT(ref.f[300].norm(), 0);
  // Two elements swapped: no longer a chain; the same forces up to the order of the sums.
  RodModel swapped = m;
  std::swap(swapped.elements[10], swapped.elements[11]);
  NodalForces fs;
  InternalForceWorkspace ws;
  internal_forces(swapped, st, fs, nullptr, &ws);
  EXPECT_FALSE(ws.chain);
  for (int i = 0; i < m.num_nodes(); ++i) EXPECT_LE((fs.f[i] - ref.f[i]).norm(), 1e-12 * ref.f[i].norm() + 1e-30) << i;
}

// The corrector's component loop built with -mavx (four lanes, corrector_avx.cpp) is
// bitwise the baseline build's (two lanes, inlined here): random states over six
// decades, 96 and 93 components (a remainder for the lanes), and the checks' verdicts
// (0, or NaN for a non-finite force or velocity) the same.
TEST(Integrator, CorrectorFourLaneBuildIsBitwiseTheBaseline) {
  if (!beam_forces_quad_vectorized()) GTEST_SKIP() << "no AVX build or CPU";
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int m : {96, 93}) {
    for (int poison = 0; poison < 3; ++poison) {
      std::vector<double> in[10], out[2][8];
      for (auto& v : in) {
        v.resize(m);
        for (double& x : v) x = u(rng) * std::pow(10.0, 3 * u(rng));
      }
      if (poison == 1) in[0][17] = std::numeric_limits<double>::infinity();  // a force
      if (poison == 2) in[2][40] = std::nan("");                           // a velocity
      double check[2][2];
      for (int k = 0; k < 2; ++k) {
        for (auto& v : out[k]) v.assign(m, 0);
        const corrector::Arrays a{in[0].data(), in[1].data(), in[2].data(), in[3].data(), in[4].data(),
                                  in[5].data(), in[6].data(), in[7].data(), in[8].data(), in[9].data(),
                                  out[k][0].data(), out[k][1].data(), out[k][2].data(), out[k][3].data(),
                                  out[k][4].data(), out[k][5].data(), out[k][6].data(), out[k][7].data()};
        const corrector::Coefficients c{0.5e-7, 1e-7, 0.5e-14, 1 / (1 + 0.5 * 100 * 1e-7), 100};
        if (k == 0)
          corrector::components(a, c, m, check[k][0], check[k][1]);
        else
          corrector::components_avx(a, c, m, check[k][0], check[k][1]);
      }
      for (int q = 0; q < 8; ++q)
        for (int j = 0; j < m; ++j)
          if (!(std::isnan(out[0][q][j]) && std::isnan(out[1][q][j]))) {
            ASSERT_EQ(out[0][q][j], out[1][q][j]) << "array " << q << ", component " << j << ", m " << m;
          }
      EXPECT_EQ(check[0][0] == 0, poison != 1);
      EXPECT_EQ(check[0][1] == 0, poison != 2);
      EXPECT_EQ(check[1][0] == 0, check[0][0] == 0);
      EXPECT_EQ(check[1][1] == 0, check[0][1] == 0);
    }
  }
}

// The predictor's loops (predictor_loop.h), both builds: the positions and velocities are
// the per-node expressions', and every orientation done four at a time is bitwise
// rotate_spatial(q, h w + h^2/2 alpha) (rotation.h, which rotate_spatial_pair matches);
// the groups stop before the first one with a lane off the series' range (an angle with
// |theta|^2 >= 1e-4, or an orientation far from unit norm) and before a remainder of
// fewer than four, and a NaN shows in the check.
TEST(Integrator, PredictorFourLaneBuildsAreBitwiseTheNodeExpressions) {
  std::mt19937 rng(9);
  std::normal_distribution<double> n01;
  const bool avx = beam_forces_quad_vectorized();
  for (const int n : {64, 63}) {
    for (int poison = 0; poison < 4; ++poison) {  // none, a large angle, a bad norm, a NaN position
      std::vector<Vec3> x(n), v(n), a(n), w(n), al(n), tx(n), tv(n), tw(n);
      std::vector<Quat> q(n), tq(n);
      const double h = 2e-7, h2 = 0.5 * h * h, hv = h;
      for (int i = 0; i < n; ++i) {
        x[i] = 1e-3 * Vec3(n01(rng), n01(rng), n01(rng));
        v[i] = 1e-1 * Vec3(n01(rng), n01(rng), n01(rng));
        a[i] = 1e3 * Vec3(n01(rng), n01(rng), n01(rng));
        w[i] = std::pow(10.0, i % 4) * Vec3(n01(rng), n01(rng), n01(rng));  // angles 2e-7 ... 2e-4
        al[i] = 1e7 * Vec3(n01(rng), n01(rng), n01(rng));
        q[i] = Quat(n01(rng), n01(rng), n01(rng), n01(rng)).normalized();
        q[i].coeffs() *= 1 + 1e-12 * n01(rng);
      }
      if (poison == 1) w[22] = Vec3(6e4, 0, 0);  // theta = 1.2e-2 rad
      if (poison == 2) q[41].coeffs() *= 1.001;
      if (poison == 3) x[30].y() = std::nan("");
      const int stop = poison == 1 ? 20 : poison == 2 ? 40 : n / 4 * 4;
      for (int build = 0; build < (avx ? 2 : 1); ++build) {
        const predictor::Arrays pa{x[0].data(),  v[0].data(),  a[0].data(),  w[0].data(),  al[0].data(),
                                   q[0].coeffs().data(), tx[0].data(), tv[0].data(), tw[0].data(),
                                   tq[0].coeffs().data()};
        const predictor::Coefficients pc{h, h2, hv};
        for (auto& r : tq) r = Quat(2, 0, 0, 0);
        double check = 0;
        int done;
        if (build == 0) {
          predictor::translations(pa, pc, 3 * n, check);
          done = predictor::rotations(pa, pc, n, check);
        } else {
          predictor::translations_avx(pa, pc, 3 * n, check);
          done = predictor::rotations_avx(pa, pc, n, check);
        }
        ASSERT_EQ(done, stop) << "build " << build << ", n " << n << ", poison " << poison;
        EXPECT_EQ(check == 0, poison != 3);
        for (int i = 0; i < n; ++i) {
          const Vec3 px = x[i] + h * v[i] + h2 * a[i];
          if (poison != 3 || i != 30) {
            ASSERT_EQ(tx[i], px) << i;
          }
          ASSERT_EQ(tv[i], Vec3(v[i] + hv * a[i])) << i;
          ASSERT_EQ(tw[i], Vec3(w[i] + hv * al[i])) << i;
          if (i < done) {
            ASSERT_EQ(tq[i].coeffs(), rotate_spatial(q[i], h * w[i] + h2 * al[i]).coeffs()) << "build " << build << ", node " << i;
          } else {
            ASSERT_EQ(tq[i].w(), 2) << i;  // left to the caller
          }
        }
      }
    }
  }
}

// NaN input and a collapsing step are InstabilityErrors naming the node / dt_min.
TEST(Integrator, DetectsInstability) {
  Cantilever c = cantilever(5e-3, 4, 0);
  c.state.x[2].x() = std::nan("");
  Integrator integ(c.model, c.state);
  try {
    integ.step();
    FAIL() << "no exception";
  } catch (const InstabilityError& e) {
    EXPECT_NE(std::string(e.what()).find("node"), std::string::npos) << e.what();
  }
  Cantilever d = cantilever(5e-3, 4, 0);
  IntegratorSettings s;
  s.tolerance = 1e-300;  // impossible accuracy: the step must collapse
  s.dt_min = 1e-12;
  d.state.v[4] = Vec3(0, 1, 0);
  Integrator i2(d.model, d.state, s);
  EXPECT_THROW(for (int k = 0; k < 100; ++k) i2.step(), InstabilityError);
}

// A term whose force or moment turns non-finite during a step: the step names the first
// such node and whether force or moment (the check sits in the step's corrector pass,
// evaluate() keeps its own for the initial evaluation), at 1 and at 2 threads.
TEST(Integrator, NonFiniteForceOrMomentNamesTheNode) {
  struct Poison : ForceTerm {
    int calls = 0, node = 0, after = 0;
    bool moment = false;
    std::string name() const override { return "poison"; }
    void accumulate(const RodModel&, const RodState&, Real, NodalForces& out) override {
      if (++calls <= after) return;
      (moment ? out.m : out.f)[node].y() = std::nan("");
      (moment ? out.m : out.f)[node + 2].x() = INFINITY;
    }
  };
  for (int threads : {1, 2}) {
    for (bool moment : {false, true}) {
      for (int after : {0, 3}) {  // 0: at the initial evaluation, 3: in the third step
        Cantilever c = cantilever(5e-3, 3000, 0);  // above the parallel threshold
        Poison p;
        p.node = 2101;
        p.moment = moment;
        p.after = after;
        Integrator integ(c.model, c.state);
        integ.add_term(&p);
        const int saved = omp_get_max_threads();
        omp_set_num_threads(threads);
        std::string what;
        try {
          for (int k = 0; k < 10; ++k) integ.step();
        } catch (const InstabilityError& e) {
          what = e.what();
        }
        omp_set_num_threads(saved);
        const std::string want = std::string(moment ? "non-finite moment" : "non-finite force") + " at node 2101";
        EXPECT_NE(what.find(want), std::string::npos) << threads << " threads, after " << after << ": '" << what << "'";
        EXPECT_EQ(p.calls, after + 1);
      }
    }
  }
}

// A finite force too large for the node's mass makes its new velocity infinite (the
// positions predicted from the previous state stay finite): the accepted step (fixed
// mode, no error control to reject it) names the first such node, in the component loops
// and node by node, at 1 and 2 threads.
TEST(Integrator, NonFiniteVelocityNamesTheNode) {
  struct Kick : ForceTerm {
    int calls = 0;
    std::string name() const override { return "kick"; }
    void accumulate(const RodModel&, const RodState&, Real, NodalForces& out) override {
      if (++calls == 1) return;  // not at the initial evaluation: the prediction stays finite
      out.f[2101].y() = 1e308;
      out.f[2400].x() = -1e308;
    }
  };
  for (int threads : {1, 2})
    for (bool component_loops : {true, false}) {
      Cantilever c = cantilever(5e-3, 3000, 0);
      Kick k;
      IntegratorSettings s;
      s.mode = IntegratorSettings::Mode::kFixed;
      Integrator integ(c.model, c.state, s);
      integ.set_component_loops(component_loops);
      integ.add_term(&k);
      const int saved = omp_get_max_threads();
      omp_set_num_threads(threads);
      std::string what;
      try {
        integ.step();
      } catch (const InstabilityError& e) {
        what = e.what();
      }
      omp_set_num_threads(saved);
      EXPECT_NE(what.find("non-finite position/velocity at node 2101"), std::string::npos)
          << threads << " threads, component loops " << component_loops << ": '" << what << "'";
    }
}

// SPEC "Scales": bending with the sphere inertia of the wire radius governs at
// ~2.2e-8 s for 0.15 mm elements; the Gershgorin bound is at most ~20 % below it.  An
// unstable fixed step (2x the exact limit) blows up; the capped step does not.
TEST(Integrator, StabilityBoundAtPaperScale) {
  const int N = 30;
  Cantilever c = cantilever(N * 0.15e-3, N, 0);
  Integrator integ(c.model, c.state);
  integ.set_kinematics(c.clamp.get());
  integ.step();
  std::printf("[measured] stability bound %.4g s (SPEC estimate 2.2e-8 s)\n", integ.stable_dt());
  EXPECT_GT(integ.stable_dt(), 0.75 * 2.2e-8);
  EXPECT_LT(integ.stable_dt(), 1.02 * 2.2e-8);

  Cantilever u = cantilever(N * 0.15e-3, N, 0);
  u.state.w[N / 2] = Vec3(0, 0, 1);  // excite the highest modes
  IntegratorSettings s;
  s.mode = IntegratorSettings::Mode::kFixed;
  s.dt = 2.0 * 2.2e-8;
  s.allow_unstable = true;
  s.psi = 0;
  Integrator bad(u.model, u.state, s);
  bad.set_kinematics(u.clamp.get());
  EXPECT_THROW(for (int k = 0; k < 20000; ++k) bad.step(), InstabilityError);
}

// A whole run is bitwise identical at 1 and 2 threads: 12 wires x 200 elements (2,412
// nodes), so both the element loops and the integrator's node loops (from
// Integrator::kParallelNodes nodes) go parallel; the energy totals too.
TEST(Integrator, RunIsBitwiseIndependentOfThreadCount) {
  auto run = [](int threads, Real& damping) {
    omp_set_num_threads(threads);
    RodState st;
    RodModel m = rod_model({paper_wire()}, straightened_helices(Vec3(0, 0, 1)), {}, st);
    EXPECT_GE(m.num_nodes(), 2048);
    Integrator integ(m, st);
    for (int i = 0; i < 20; ++i) integ.step();
    damping = integ.energies().damping_dissipated;
    return st;
  };
  const int saved = omp_get_max_threads();
  Real da = 0, db = 0;
  const RodState a = run(1, da), b = run(2, db);
  omp_set_num_threads(saved);
  for (size_t i = 0; i < a.x.size(); ++i) {
    ASSERT_EQ(a.x[i], b.x[i]) << i;
    ASSERT_EQ(a.q[i].coeffs(), b.q[i].coeffs()) << i;
    ASSERT_EQ(a.v[i], b.v[i]) << i;
  }
  EXPECT_GT(da, 0);
  EXPECT_EQ(da, db);
}

// The predictor and corrector of blocks without prescribed DOFs run as loops over the
// vector components; they must give bitwise the node-by-node code's run: positions,
// orientations, velocities, the step sizes and the damping and support work, with a
// clamped node (its block node by node, the others not), a follower load, initial
// velocities (damping work from the first step), the stretch inertia on and off, at one
// and two threads.
TEST(Integrator, ComponentLoopsAreBitwiseTheNodeLoops) {
  for (const Real stretch : {0.0, 1.0}) {
    for (const int threads : {1, 2}) {
      auto run = [&](bool component_loops, EnergyTally& e, Real& next_dt) {
        RodState st;
        MassOptions mo;
        mo.stretch_inertia_factor = stretch;
        RodModel m = rod_model({paper_wire()}, straightened_helices(Vec3(0, 0.1, 1)), mo, st);
        for (int i = 0; i < m.num_nodes(); ++i) {
          st.v[i] = Vec3(std::sin(0.1 * i), std::cos(0.07 * i), 0.3) * 1e-2;
          st.w[i] = Vec3(std::cos(0.05 * i), 0.2, std::sin(0.03 * i));
        }
        NodeDriver d;
        d.node = 40;  // in the second block of 32 nodes
        PrescribedMotion clamp(st, {d});
        NodalLoad l;
        l.node = 700;
        l.force = Vec3(1e-4, 2e-4, 0);
        l.follower = true;
        NodalLoads loads(st, {l});
        IntegratorSettings s;
        s.psi = 300;
        Integrator integ(m, st, s);
        integ.set_component_loops(component_loops);
        integ.set_kinematics(&clamp);
        integ.add_term(&loads);
        omp_set_num_threads(threads);
        for (int i = 0; i < 60; ++i) integ.step();
        e = integ.energies();
        next_dt = integ.next_dt();
        return st;
      };
      const int saved = omp_get_max_threads();
      EnergyTally ea, eb;
      Real ha = 0, hb = 0;
      const RodState a = run(true, ea, ha), b = run(false, eb, hb);
      omp_set_num_threads(saved);
      ASSERT_GE(a.x.size(), 2048u);
      for (size_t i = 0; i < a.x.size(); ++i) {
        ASSERT_EQ(a.x[i], b.x[i]) << i;
        ASSERT_EQ(a.q[i].coeffs(), b.q[i].coeffs()) << i;
        ASSERT_EQ(a.v[i], b.v[i]) << i;
        ASSERT_EQ(a.w[i], b.w[i]) << i;
      }
      EXPECT_NE(ea.external_work, 0) << "no support work";
      EXPECT_EQ(a.time, b.time);
      EXPECT_EQ(ha, hb);
      EXPECT_GT(ea.damping_dissipated, 0);
      EXPECT_EQ(ea.damping_dissipated, eb.damping_dissipated) << stretch << " " << threads;
      EXPECT_EQ(ea.external_work, eb.external_work);
      EXPECT_EQ(ea.kinetic, eb.kinetic);
    }
  }
}

// The error estimator acts: a tip load and a kick at one node with a tight tolerance cause
// rejections and steps below the stability cap, and the adaptive run is closer to a
// 10x-refined fixed-step reference than a fixed run at the cap.
TEST(Integrator, AdaptiveStepControlsLocalError) {
  auto run = [](IntegratorSettings::Mode mode, Real dt, Real tol, long* steps, long* rejected) {
    Cantilever c = cantilever(5e-3, 10, 2.5e-4);
    IntegratorSettings s;
    s.mode = mode;
    s.psi = 0;
    s.dt = dt;
    s.dt_max = 1.0;
    s.tolerance = tol;
    s.allow_unstable = false;
    Integrator integ(c.model, c.state, s);
    integ.set_kinematics(c.clamp.get());
    NodalLoad l;
    l.node = 10;
    l.force = Vec3(0, 1e-4, 0);
    NodalLoads loads(c.state, {l});
    integ.add_term(&loads);
    c.state.v[5] = Vec3(0, 0, 0.1);  // a kick: every mode is excited
    integ.advance_to(5e-5);
    if (steps) *steps = integ.steps();
    if (rejected) *rejected = integ.rejected_steps();
    return c.state.x[10];
  };
  long s_fix = 0, s_ad = 0, rej = 0;
  const Vec3 at_cap = run(IntegratorSettings::Mode::kFixed, 1.0, 1, &s_fix, nullptr);
  // reference: 1/10 of the cap
  Cantilever probe = cantilever(5e-3, 10, 2.5e-4);
  Integrator p(probe.model, probe.state);
  p.set_kinematics(probe.clamp.get());
  p.initialize();
  const Real cap = 0.8 * p.stable_dt();
  const Vec3 ref = run(IntegratorSettings::Mode::kFixed, cap / 10, 1, nullptr, nullptr);
  const Vec3 ad = run(IntegratorSettings::Mode::kAdaptive, 1.0, 1e-8, &s_ad, &rej);
  std::printf("[measured] adaptive: %ld steps (%ld rejected) vs %ld at the cap; tip error %.2e vs %.2e m\n", s_ad,
              rej, s_fix, (ad - ref).norm(), (at_cap - ref).norm());
  EXPECT_GT(rej, 0);
  EXPECT_GT(s_ad, s_fix);
  EXPECT_LT((ad - ref).norm(), (at_cap - ref).norm());
}

// Velocity-dependent forces (contact dashpots, friction) see the predictor velocity
// v* = v + h a by default.  For a mode of frequency omega damped at the rate d = c/m by
// such a force the step is then stable only while h^2 omega^2 / 4 + h d <= 1
// (equivalently h omega <= 2 (sqrt(1 + 4 zeta^2) - 2 zeta), zeta = d / (2 omega): twice the
// damping ratio of the central-difference limit 2 (sqrt(1 + zeta^2) - zeta)).  With
// term_velocity = midpoint they see v + h/2 a, and the limit is h^2 omega^2 / 4 + h d / 2
// <= 1, the central difference's.  A two-node wire vibrating axially (omega^2 = EA/l
// (1/m_a + 1/m_b)) with a ground dashpot of rate d on both nodes, at h omega = 1.6 (the
// default stability factor 0.8 at a mode on the bound): 3 % below each scheme's limiting d
// the vibration decays (to 3.5e-6 and 4.5e-9 of its amplitude in 300 steps), 3 % above it
// grows (8.8e4x, 1.5e7x):
// the limits are where the analysis puts them.  docs/model_rods.md section 5
// "Velocity-dependent forces".
TEST(Integrator, TermVelocityDampingLimitsTheStep) {
  struct GroundDashpot : ForceTerm {
    Real rate = 0;  // d [1/s]: force -d m v on every node
    std::string name() const override { return "ground dashpot"; }
    void accumulate(const RodModel& m, const RodState& s, Real, NodalForces& out) override {
      for (int i = 0; i < m.num_nodes(); ++i) out.f[i] -= rate * m.node_mass[i] * s.v[i];
    }
  };
  using TV = IntegratorSettings::TermVelocity;
  // amplitude after 300 steps at h omega = 1.6 with d = factor x the limit of `scheme`
  auto amplitude_ratio = [](TV scheme, Real factor) {
    const Real l = 0.15e-3;
    WireInput w;
    w.reference = straight_wire(Vec3::Zero(), Vec3::UnitX(), l, 1);
    w.current = w.reference;
    RodState state;
    RodModel model = rod_model({paper_wire()}, {w}, MassOptions{}, state);
    const Real omega = std::sqrt(model.sections[0].EA / l * (1 / model.node_mass[0] + 1 / model.node_mass[1]));
    const Real h = 1.6 / omega;
    GroundDashpot dash;
    dash.rate = factor * (scheme == TV::kMidpoint ? 2 : 1) * (1 - 1.6 * 1.6 / 4) / h;
    state.v[0] = Vec3(-1e-3, 0, 0);
    state.v[1] = Vec3(1e-3, 0, 0);
    IntegratorSettings s;
    s.mode = IntegratorSettings::Mode::kFixed;
    s.dt = h;
    s.allow_unstable = true;
    s.psi = 0;
    s.term_velocity = scheme;
    Integrator integ(model, state, s);
    integ.add_term(&dash);
    integ.initialize();
    const Real e0 = integ.energies().kinetic + integ.energies().strain();
    for (int k = 0; k < 300; ++k) integ.step();
    return std::sqrt((integ.energies().kinetic + integ.energies().strain()) / e0);
  };
  for (TV scheme : {TV::kPredictor, TV::kMidpoint}) {
    const Real below = amplitude_ratio(scheme, 0.97), above = amplitude_ratio(scheme, 1.03);
    std::printf("[measured] %s: amplitude after 300 steps at h omega = 1.6: %.3g (d 0.97x its limit), %.3g (1.03x)\n",
                scheme == TV::kMidpoint ? "midpoint" : "predictor", below, above);
    EXPECT_LT(below, 1e-3);
    EXPECT_GT(above, 1e3);
  }
}
