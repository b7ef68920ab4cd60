// WireContact: crossed rods pressed together (force balance, penetration = load / k_n,
// also when the crossing sits on a shared node of one or both rods: no double counting),
// parallel rods along their length (constant total force whatever the node offset,
// continuous nodal forces, steady friction while sliding), history staging and release,
// checkpoint round trip (and the old layout), bitwise independence of thread count and
// candidate list, the contact rules' non-conservative work (pair weights, the blend).
#include <gtest/gtest.h>

#include <omp.h>

#include <random>
#include <stdexcept>

#include "core/errors.h"
#include "core/wire_contact.h"
#include "test_contact_util.h"

using namespace braid;
using braid::testing::Scene;

namespace {

constexpr Real kL = 1.5e-4;   // element length [m]
constexpr Real kR = 0.02e-3;  // wire radius [m]

// Rod A along x at height z, rod B along y at z = 0; B's axis crosses A at x = xa; A's
// axis crosses B at y = yb.
Scene crossed(Real xa, Real yb, Real z) {
  Scene sc;
  braid::testing::add_straight(sc, Vec3(-xa, 0, z), Vec3(10 * kL - xa, 0, z), 10);
  braid::testing::add_straight(sc, Vec3(0, -yb, 0), Vec3(0, 10 * kL - yb, 0), 10);
  return sc;
}

Vec3 total_force(const NodalForces& f, int n0, int n1) {
  Vec3 s = Vec3::Zero();
  for (int i = n0; i < n1; ++i) s += f.f[i];
  return s;
}

// Rigid-body relaxation of rod A (translation along z only) under a total downward load
// P spread over its nodes; B is held.  Returns the final penetration.
Real press(Scene& sc, Real P, Vec3& fa, Vec3& fb) {
  WireContactParams wp;
  wp.contact.mu_stick = 0;
  WireContact wc(sc.model, wp);
  const int nA = sc.model.wires[0].node_count, N = sc.model.num_nodes();
  Real M = 0;
  for (int i = 0; i < nA; ++i) M += sc.model.node_mass[i];
  const Real k = 0.01 * sc.model.sections[0].EA / kL;
  const Real dt = 0.05 * std::sqrt(M / k);
  Real vz = 0;
  NodalForces f;
  for (int it = 0; it < 5000; ++it) {
    for (int i = 0; i < nA; ++i) sc.state.v[i] = Vec3(0, 0, vz);
    f.reset(N);
    wc.accumulate(sc.model, sc.state, dt, f);
    wc.commit();
    const Real Fz = total_force(f, 0, nA).z() - P;
    vz = (vz + dt * Fz / M) * 0.995;  // extra numerical damping for a fast static answer
    for (int i = 0; i < nA; ++i) sc.state.x[i].z() += dt * vz;
  }
  for (int i = 0; i < nA; ++i) sc.state.v[i].setZero();
  f.reset(N);
  wc.accumulate(sc.model, sc.state, dt, f);
  fa = total_force(f, 0, nA);
  fb = total_force(f, nA, N);
  return 2 * kR - sc.state.x[0].z();
}

// The nodal forces of one frictionless contact evaluation at the scene's state.
NodalForces frictionless_forces(const Scene& sc) {
  WireContactParams wp;
  wp.contact.mu_stick = 0;
  WireContact wc(sc.model, wp);
  NodalForces f;
  f.reset(sc.model.num_nodes());
  wc.accumulate(sc.model, sc.state, 1e-9, f);
  return f;
}

}  // namespace

TEST(WireContact, CrossedRodsBalanceLoadWithPenetrationLoadOverKn) {
  const Real P = 1e-3;  // 1 mN
  const Real k = 0.01 * braid::testing::paper_section().EA / kL;
  struct Case {
    Real xa, yb;
    const char* what;
  };
  // Just before a node (1.5 um) the next element's pair sees the node, clamped at its
  // start, in contact too: it must not count (before session 18 it did, halving delta).
  for (const Case& c : {Case{4.5 * kL, 4.5 * kL, "mid-element on both"},
                        Case{5.0 * kL, 4.3 * kL, "on a node of A"},
                        Case{5.0 * kL, 5.0 * kL, "on a node of A and of B"},
                        Case{4.5 * kL, 4.99 * kL, "just before a node of B"},
                        Case{4.99 * kL, 4.5 * kL, "just before a node of A"},
                        Case{4.99 * kL, 4.99 * kL, "just before a node of A and of B"},
                        Case{5.01 * kL, 4.99 * kL, "just after a node of A, before one of B"}}) {
    Scene sc = crossed(c.xa, c.yb, 2 * kR);
    Vec3 fa, fb;
    const Real delta = press(sc, P, fa, fb);
    EXPECT_NEAR(fa.z(), P, 1e-8 * P) << c.what;
    EXPECT_NEAR((fa + fb).norm(), 0, 1e-12 * P) << c.what;
    EXPECT_NEAR(delta, P / k, 1e-6 * P / k) << c.what;
  }
}

// A braid's wires are polylines of a curved line: at a crossing on a node that bends
// away from the other wire (a valley under it) the closest points of both elements are
// interior, a fraction of a micrometre either side of the node, and both pairs touch.
// They count once (the share of wire_contact.cpp's near_node_weight): the penetration under a
// load P is P / k_n, on a kinked B and when A is kinked too (four pairs).  Before
// session 18 they counted two and four times (delta P / 2k, P / 4k).
TEST(WireContact, CrossingOnAKinkedNodeCountsOnce) {
  const Real P = 1e-3;
  const Real k = 0.01 * braid::testing::paper_section().EA / kL;
  const Real h = 1e-6;  // the node sits 1 um below (B) / above (A) its neighbours
  for (bool kink_a : {false, true}) {
    Scene sc;
    std::vector<Vec3> pa, pb;
    for (int i = 0; i <= 10; ++i) pa.push_back(Vec3(-5 * kL + i * kL, 0, 2 * kR + (kink_a && i == 5 ? h : 0)));
    for (int i = 0; i <= 10; ++i) pb.push_back(Vec3(0, -5 * kL + i * kL, i == 5 ? -h : 0));
    braid::testing::add_wire(sc, pa);
    braid::testing::add_wire(sc, pb);
    Vec3 fa, fb;
    press(sc, P, fa, fb);
    // penetration at the valley: A's lowest point against B's node region
    WireContactParams wp;
    wp.contact.mu_stick = 0;
    WireContact wc(sc.model, wp);
    wc.record_contacts(true);
    NodalForces f;
    f.reset(sc.model.num_nodes());
    wc.accumulate(sc.model, sc.state, 1e-9, f);
    Real weight = 0, delta = 0;
    for (const WireContactPoint& c : wc.contacts()) {
      weight += c.weight;
      delta = std::max(delta, c.delta);
    }
    EXPECT_EQ(wc.contacts().size(), kink_a ? 4u : 2u) << "kinked A " << kink_a;
    EXPECT_NEAR(weight, 1, 1e-9) << "kinked A " << kink_a;
    EXPECT_NEAR(fa.z(), P, 1e-8 * P);
    EXPECT_NEAR(delta, P / k, 1e-3 * P / k) << "kinked A " << kink_a;
  }
}

// The kink share's force is the gradient of its energy with share_gradient:
// A crosses B's valley node (B kinked by 1 um, A kinked by 0.5 um at its node 5 too) off
// the node by a fraction of a micrometre, so that two (four) pairs share the contact
// with unequal weights.  The frictionless, undamped nodal forces against central
// differences of the stored energy (1/2 k_n w delta^2 over the pairs) at every node
// coordinate: equal to 1e-6 of the largest force with the gradient (measured 4e-10);
// without it (share_gradient false, the force before session 21) off by 0.25 % of it.
TEST(WireContact, KinkShareForceIsTheGradientOfItsEnergy) {
  const Real h = 1e-6;
  for (bool kink_a : {false, true}) {
    Scene sc;
    std::vector<Vec3> pa, pb;
    // A is 50 nm into B at the crossing, 0.1 um off B's node and 30 nm off its own
    const Real z = 2 * kR - h - 5e-8 - (kink_a ? h / 2 : 0);
    for (int i = 0; i <= 10; ++i) pa.push_back(Vec3(-5 * kL + i * kL + 3e-8, 1e-7, z + (kink_a && i == 5 ? h / 2 : 0)));
    for (int i = 0; i <= 10; ++i) pb.push_back(Vec3(0, -5 * kL + i * kL, i == 5 ? -h : 0));
    braid::testing::add_wire(sc, pa);
    braid::testing::add_wire(sc, pb);
    const int n = sc.model.num_nodes();
    auto evaluate = [&](bool gradient, NodalForces* f, std::vector<WireContactPoint>* points) {
      WireContactParams wp;
      wp.contact.mu_stick = 0;
      wp.contact.restitution = 1;  // no dashpots
      wp.share_gradient = gradient;
      WireContact wc(sc.model, wp);
      wc.record_contacts(points != nullptr);
      NodalForces local;
      NodalForces& out = f ? *f : local;
      out.reset(n);
      wc.accumulate(sc.model, sc.state, 1e-9, out);
      if (points) *points = wc.contacts();
      wc.commit();
      EnergyTally e;
      wc.add_energies(e);
      return e.contact;
    };
    std::vector<WireContactPoint> points;
    NodalForces f_grad, f_old;
    evaluate(true, &f_grad, &points);
    evaluate(false, &f_old, nullptr);
    ASSERT_EQ(points.size(), kink_a ? 4u : 2u);
    Real w_max = 0, w_min = 1, f_max = 0;
    for (const WireContactPoint& c : points) {
      w_max = std::max(w_max, c.weight);
      w_min = std::min(w_min, c.weight);
    }
    ASSERT_LT(w_max, 0.9);           // shared
    ASSERT_GT(w_max - w_min, 0.05);  // unequally
    for (int i = 0; i < n; ++i) f_max = std::max(f_max, f_grad.f[i].norm());
    Real err_grad = 0, err_old = 0;
    const Real dx = 1e-11;
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < 3; ++k) {
        const Real x0 = sc.state.x[i][k];
        // each mode against its own stored energy (the prefilters differ)
        Real force[2];
        for (int g = 0; g < 2; ++g) {
          sc.state.x[i][k] = x0 + dx;
          const Real ep = evaluate(g == 1, nullptr, nullptr);
          sc.state.x[i][k] = x0 - dx;
          const Real em = evaluate(g == 1, nullptr, nullptr);
          sc.state.x[i][k] = x0;
          force[g] = -(ep - em) / (2 * dx);
        }
        err_grad = std::max(err_grad, std::abs(f_grad.f[i][k] - force[1]));
        err_old = std::max(err_old, std::abs(f_old.f[i][k] - force[0]));
      }
    std::printf("[measured] kinked A %d: largest weight %.3f, force - (-dE/dx): %.3g with the share gradient, %.3g "
                "without (largest force %.3g N)\n",
                int(kink_a), w_max, err_grad, err_old, f_max);
    EXPECT_LT(err_grad, 1e-6 * f_max) << "kinked A " << kink_a;
    EXPECT_GT(err_old, 1e-3 * f_max) << "kinked A " << kink_a;  // the test can tell
  }
}

// Sliding A across B's kinked node (and past it) at a fixed height: the normal force on A
// varies continuously (no jump as the pairs hand over) and stays that of one contact.
TEST(WireContact, CrossingSlidingOverAKinkedNodeIsContinuous) {
  const Real d0 = 5e-7, h = 1e-7;
  const Real k = 0.01 * braid::testing::paper_section().EA / kL;
  Real prev = -1, worst_jump = 0, lo = 1e30, hi = 0;
  for (int step = 0; step <= 400; ++step) {
    const Real y = (4.8 + 0.4 * step / 400.0) * kL;  // A's axis at B's parameter 4.8 ... 5.2 elements
    Scene sc;
    std::vector<Vec3> pb;
    for (int i = 0; i <= 10; ++i) pb.push_back(Vec3(0, -y + i * kL, i == 5 ? -h : 0));
    braid::testing::add_straight(sc, Vec3(-4.5 * kL, 0, 2 * kR - d0), Vec3(5.5 * kL, 0, 2 * kR - d0), 10);
    braid::testing::add_wire(sc, pb);
    const NodalForces f = frictionless_forces(sc);
    const Real fz = total_force(f, 0, 11).z();
    lo = std::min(lo, fz);
    hi = std::max(hi, fz);
    if (prev >= 0) worst_jump = std::max(worst_jump, std::abs(fz - prev));
    prev = fz;
  }
  std::printf("[measured] kinked node: normal force %.4g ... %.4g N (k d0 %.4g N), largest step change %.3g N\n", lo, hi,
              k * d0, worst_jump);
  EXPECT_GT(lo, 0.75 * k * d0);  // one contact; the valley adds at most h = d0 / 5 to the gap
  EXPECT_LT(hi, 1.05 * k * d0);
  EXPECT_LT(worst_jump, 0.05 * k * d0);
}

TEST(WireContact, ParallelRodsSmoothAndNotDoubleCounted) {
  const Real d0 = 1e-7;
  const Real k = 0.01 * braid::testing::paper_section().EA / kL;
  std::vector<Vec3> prev;
  Real worst_jump = 0;
  for (int step = 0; step <= 30; ++step) {
    const Real c = kL * step / 30.0;
    Scene sc;
    braid::testing::add_straight(sc, Vec3(0, 0, 0), Vec3(10 * kL, 0, 0), 10);
    braid::testing::add_straight(sc, Vec3(-2 * kL + c, 2 * kR - d0, 0), Vec3(12 * kL + c, 2 * kR - d0, 0), 14);
    const NodalForces f = frictionless_forces(sc);
    const Vec3 fa = total_force(f, 0, 11);
    // One k_n delta per element of A, whatever the offset (no double counting).
    EXPECT_NEAR(fa.y(), -10 * k * d0, 1e-9 * k * d0) << "offset " << c;
    EXPECT_NEAR((fa + total_force(f, 11, 26)).norm(), 0, 1e-12 * k * d0);
    if (step == 0) {  // aligned nodes: k delta on interior nodes, half at the ends
      EXPECT_NEAR(f.f[0].y(), -0.5 * k * d0, 1e-9 * k * d0);
      for (int i = 1; i < 10; ++i) EXPECT_NEAR(f.f[i].y(), -k * d0, 1e-9 * k * d0) << i;
    }
    std::vector<Vec3> cur(f.f.begin(), f.f.begin() + 11);
    if (!prev.empty())
      for (int i = 0; i < 11; ++i) worst_jump = std::max(worst_jump, (cur[i] - prev[i]).norm());
    prev = cur;
  }
  // Nodal forces vary continuously with the offset: each 1/30 of an element moves at
  // most ~1/30 of k delta between nodes.
  EXPECT_LT(worst_jump, 0.05 * k * d0);
}

TEST(WireContact, ParallelRodsSlidingGiveSteadyForces) {
  const Real d0 = 1e-7, v = 1e-3, dt = 1e-7;
  const Real k = 0.01 * braid::testing::paper_section().EA / kL;
  Scene sc;
  braid::testing::add_straight(sc, Vec3(0, 0, 0), Vec3(10 * kL, 0, 0), 10);
  braid::testing::add_straight(sc, Vec3(-3 * kL, 2 * kR - d0, 0), Vec3(13 * kL, 2 * kR - d0, 0), 16);
  for (int i = 11; i < sc.model.num_nodes(); ++i) sc.state.v[i] = Vec3(v, 0, 0);
  WireContactParams wp;  // wire-wire friction 0.8 / 0.72
  WireContact wc(sc.model, wp);
  NodalForces f;
  Real fx_min = 1e9, fx_max = -1e9, fy_dev = 0;
  const int steps = 4000;  // B slides 2.7 element lengths
  for (int s = 0; s < steps; ++s) {
    f.reset(sc.model.num_nodes());
    wc.accumulate(sc.model, sc.state, dt, f);
    wc.commit();
    const Vec3 fa = total_force(f, 0, 11);
    fy_dev = std::max(fy_dev, std::abs(fa.y() + 10 * k * d0));
    if (s > 1000) {  // after the initial stick phase (mu_stick delta / (v dt) = 800 steps)
      fx_min = std::min(fx_min, fa.x());
      fx_max = std::max(fx_max, fa.x());
    }
    for (int i = 11; i < sc.model.num_nodes(); ++i) sc.state.x[i] += dt * sc.state.v[i];
  }
  const Real slip = 0.72 * 10 * k * d0 * v / (v + wp.contact.eps_t), stick = 0.8 * 10 * k * d0;
  EXPECT_LT(fy_dev, 1e-9 * k * d0);
  // Friction drags A along +x.  With mu_slip < mu_stick a driven slide is the model's
  // regular stick-slip saw-tooth between the slip and stick limits (period
  // (mu_stick - mu_slip) delta / v); pair hand-overs as B's nodes pass A's add no dips.
  EXPECT_GT(fx_min, 0.99 * slip);
  EXPECT_LT(fx_max, 1.01 * stick);
  EXPECT_GT(fx_max, 0.99 * stick);
}

// The diagnostics are recorded only on request, and asking for them otherwise is an
// error, not an empty list; recording does not change the forces.
TEST(WireContact, ContactsNeedRecordingAndDoNotChangeForces) {
  Scene sc = crossed(4.5 * kL, 4.5 * kL, 2 * kR - 1e-7);
  WireContact plain(sc.model, WireContactParams()), rec(sc.model, WireContactParams());
  rec.record_contacts(true);
  NodalForces f0, f1;
  f0.reset(sc.model.num_nodes());
  f1.reset(sc.model.num_nodes());
  EXPECT_TRUE(plain.contacts().empty());  // nothing evaluated yet
  plain.accumulate(sc.model, sc.state, 1e-8, f0);
  rec.accumulate(sc.model, sc.state, 1e-8, f1);
  EXPECT_THROW(plain.contacts(), std::logic_error);
  ASSERT_EQ(rec.contacts().size(), 1u);
  for (int i = 0; i < sc.model.num_nodes(); ++i) EXPECT_EQ(f0.f[i], f1.f[i]) << "node " << i;
  EXPECT_GT(rec.contacts()[0].f_n, 0);
}

TEST(WireContact, HistoryStagedKeptAndDroppedOnSeparation) {
  Scene sc = crossed(4.5 * kL, 4.5 * kL, 2 * kR - 1e-7);
  for (int i = 0; i < 11; ++i) sc.state.v[i] = Vec3(1e-5, 0, 0);
  WireContact wc(sc.model, WireContactParams());
  wc.record_contacts(true);
  NodalForces f;
  f.reset(sc.model.num_nodes());
  RodState wild = sc.state;
  for (int i = 0; i < 11; ++i) wild.v[i] = Vec3(0, 0.3, 0);
  wc.accumulate(sc.model, wild, 1e-8, f);  // rejected trial
  f.reset(sc.model.num_nodes());
  wc.accumulate(sc.model, sc.state, 1e-8, f);
  EXPECT_EQ(wc.history_size(), 0u);  // nothing committed yet
  wc.commit();
  ASSERT_EQ(wc.history_size(), 1u);
  const auto c = wc.contacts();
  ASSERT_EQ(c.size(), 1u);
  // Stick: the spring carries k_t v dt + eta_t v along -x, no y component from the wild trial.
  EXPECT_LT(c[0].force.x(), 0);
  EXPECT_NEAR(c[0].force.y(), 0, 1e-20);
  // Separate: the spring is dropped and its energy booked as friction dissipation.
  EnergyTally t0;
  wc.add_energies(t0);
  for (int i = 0; i < 11; ++i) sc.state.x[i].z() += 1e-5;
  f.reset(sc.model.num_nodes());
  wc.accumulate(sc.model, sc.state, 1e-8, f);
  wc.commit();
  EXPECT_EQ(wc.history_size(), 0u);
  EnergyTally t1;
  wc.add_energies(t1);
  EXPECT_EQ(t1.contact, 0);
  EXPECT_GT(t1.friction_dissipated, t0.friction_dissipated);
}

namespace {
// Random crossing wires in a small box with some penetrations, random velocities.
Scene jumble(unsigned seed, int wires = 48) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<Real> u(0, 1), d(-1, 1);
  Scene sc;
  for (int w = 0; w < wires; ++w) {
    std::vector<Vec3> pts{Vec3(u(rng), u(rng), u(rng)) * 6e-4};
    Vec3 dir = Vec3(d(rng), d(rng), d(rng)).normalized();
    for (int i = 0; i < 12; ++i) {
      dir = (dir + 0.3 * Vec3(d(rng), d(rng), d(rng))).normalized();
      pts.push_back(pts.back() + kL * dir);
    }
    braid::testing::add_wire(sc, pts);
  }
  for (Vec3& v : sc.state.v) v = 1e-3 * Vec3(d(rng), d(rng), d(rng));
  return sc;
}

// `move` scales the position update per step (1: the velocities over dt = 1e-8 s).
std::vector<Vec3> run_jumble(int threads, Real skin, int steps, std::vector<Real>* state = nullptr,
                             Real move = 1, Real inner_skin = 0) {
  omp_set_num_threads(threads);
  Scene sc = jumble(5);
  WireContactParams wp;
  wp.skin = skin;
  wp.inner_skin = inner_skin;
  WireContact wc(sc.model, wp);
  wc.record_contacts(true);
  NodalForces f;
  for (int s = 0; s < steps; ++s) {
    f.reset(sc.model.num_nodes());
    wc.accumulate(sc.model, sc.state, 1e-8, f);
    wc.commit();
    for (int i = 0; i < sc.model.num_nodes(); ++i) sc.state.x[i] += move * 1e-8 * sc.state.v[i];
  }
  EnergyTally t;
  wc.add_energies(t);
  f.f.push_back(Vec3(t.contact, t.friction_dissipated, t.contact_damping_dissipated));
  if (state) wc.save_state(*state);
  f.f.push_back(Vec3(wc.broad_phase().pairs().size(), wc.contacts().size(),
                     wc.broad_phase().builds() + 1000 * wc.broad_phase().filters()));
  return f.f;
}

// `steps` evaluations and commits of `wc` on `sc` (dt = 1e-8 s), the nodes moved by `move`
// x their velocity x dt after each; each(f) sees every step's forces before the commit.
// Returns every step's forces, then the energies and the checkpoint state.
template <class Each>
std::vector<Vec3> forces_and_state(WireContact& wc, Scene& sc, int steps, Real move, Each each) {
  NodalForces f;
  std::vector<Vec3> all;
  for (int s = 0; s < steps; ++s) {
    f.reset(sc.model.num_nodes());
    wc.accumulate(sc.model, sc.state, 1e-8, f);
    each(f);
    wc.commit();
    all.insert(all.end(), f.f.begin(), f.f.end());
    for (int i = 0; i < sc.model.num_nodes(); ++i) sc.state.x[i] += move * 1e-8 * sc.state.v[i];
  }
  EnergyTally t;
  wc.add_energies(t);
  all.push_back(Vec3(t.contact, t.friction_dissipated, t.contact_damping_dissipated));
  all.push_back(Vec3(t.nonconservative_work, 0, 0));
  std::vector<Real> st;
  wc.save_state(st);
  for (Real v : st) all.push_back(Vec3(v, 0, 0));
  return all;
}
}  // namespace

TEST(WireContact, BitwiseIndependentOfThreadsAndCandidateList) {
  const int n0 = omp_get_max_threads();
  const auto a = run_jumble(1, 1.5e-4, 20);
  const auto b = run_jumble(2, 1.5e-4, 20);
  const auto c = run_jumble(2, 4e-4, 20, nullptr, 1, 1e-4);  // larger skins: a different superset
  omp_set_num_threads(n0);
  ASSERT_GT(a.back().y(), 20);   // the scene has contacts
  ASSERT_GT(a.back().x(), 512);  // enough candidates for the threaded path
  EXPECT_EQ(a, b);
  EXPECT_EQ(std::vector<Vec3>(a.begin(), a.end() - 1), std::vector<Vec3>(c.begin(), c.end() - 1));
  EXPECT_NE(c.back().x(), a.back().x());  // c really had a different candidate list
  EXPECT_GT(c.back().x(), 512);           // and took the threaded path
}

// From 2048 nodes on, every thread gathers the forces of its own range of nodes, each
// running through all pairs in contact in order, and commit() writes the pair records in
// parallel from 1024 pairs in contact on: the same sums as the serial gather, bitwise,
// with and without the kink shares' gradient (which adds to the neighbours' nodes too).
TEST(WireContact, ThreadedGatherIsBitwiseTheSerialOne) {
  const int n0 = omp_get_max_threads();
  auto run = [](int threads, bool gradient, int* nodes, size_t* in_contact, Real* boundary_force) {
    omp_set_num_threads(threads);
    Scene sc = jumble(7, 301);  // 3913 nodes: an odd count, unequal ranges
    *nodes = sc.model.num_nodes();
    // The wire of the node where two threads' ranges meet (1956 | 1957) moved to the
    // middle of the jumble, so that both nodes are in contact.
    const int mid = *nodes / 2;
    for (const braid::Wire& w : sc.model.wires)
      if (mid >= w.first_node && mid < w.first_node + w.node_count) {
        const Vec3 shift = Vec3(3e-4, 3e-4, 3e-4) - sc.state.x[mid];
        for (int i = w.first_node; i < w.first_node + w.node_count; ++i) sc.state.x[i] += shift;
      }
    WireContactParams wp;
    wp.share_gradient = gradient;
    WireContact wc(sc.model, wp);
    wc.record_contacts(true);
    return forces_and_state(wc, sc, 5, 1, [&](const NodalForces& f) {
      *in_contact = wc.contacts().size();
      *boundary_force = std::min(f.f[mid].norm(), f.f[mid + 1].norm());  // the last step's contact forces
    });
  };
  int nodes = 0;
  size_t in_contact = 0;
  Real boundary = 0;
  const auto a = run(1, false, &nodes, &in_contact, &boundary);
  ASSERT_GE(nodes, 2048);        // the threaded gather
  ASSERT_GE(in_contact, 1024u);  // and the threaded commit
  ASSERT_GT(boundary, 0);        // both nodes at the ranges' boundary are in contact
  const auto b = run(2, false, &nodes, &in_contact, &boundary);
  const auto ga = run(1, true, &nodes, &in_contact, &boundary);
  const auto gb = run(2, true, &nodes, &in_contact, &boundary);
  omp_set_num_threads(n0);
  EXPECT_EQ(a, b);
  EXPECT_EQ(ga, gb);
  EXPECT_NE(a, ga);  // the gradient's corrections were gathered
}

// Friction springs are looked up by their index in the candidate list; a rebuild of the
// list mid-contact must carry every spring over to its pair's new index.
TEST(WireContact, FrictionHistorySurvivesCandidateListRebuilds) {
  const int n0 = omp_get_max_threads();
  std::vector<Real> sa, sb, sc;
  const auto a = run_jumble(1, 1e-7, 40, &sa, 1e3);  // nodes move 1e-8 m per step: rebuilds
  const auto b = run_jumble(1, 4e-4, 40, &sb, 1e3);  // moves stay inside the skin: one build
  // One build, the second-level list refiltered every few steps, on two threads.
  const auto c = run_jumble(2, 4e-4, 40, &sc, 1e3, 1e-7);
  omp_set_num_threads(n0);
  ASSERT_GE(a.back().z(), 5);  // builds (no filters: inner list off)
  ASSERT_EQ(b.back().z(), 1);
  ASSERT_GE(c.back().z(), 1 + 1000 * 5);  // one build, >= 5 filters
  ASSERT_LT(c.back().z(), 2000 * 1000);
  ASSERT_GT(a.back().y(), 20);
  ASSERT_GT(sa.size(), 4u + 5 * 20);  // > 20 committed springs
  const std::vector<Vec3> fa(a.begin(), a.end() - 1);
  EXPECT_EQ(fa, std::vector<Vec3>(b.begin(), b.end() - 1));
  EXPECT_EQ(fa, std::vector<Vec3>(c.begin(), c.end() - 1));
  EXPECT_EQ(sa, sb);
  EXPECT_EQ(sa, sc);
  EXPECT_LT(c.back().x(), b.back().x());  // the filtered list is shorter
}

// The pair weights' energy (EnergyTally::nonconservative_work): rod B has a valley at
// its node 5 (h = 10 um deep, a 3.8 degree kink: near the node two of its elements share
// the contact by the weight rule, and their penetrations differ).  Rod A, across B, is
// driven along B over the node, following the valley at a gap that widens, in N steps; B
// is held.  The force without the shares' gradient (share_gradient false, the force
// before session 21; with it, the next test).  The contact ledger R = d(stored) + d(dissipated) + W (W the trapezoidal work
// of the contact forces on the rods) is then the weights' work plus a quadrature error:
// R - (booked non-conservative work) falls with the step, R does not.  Frictionless
// without dashpots, with friction, with friction and dashpots (restitution 0.1).
// Measured: the rest is 1e-4 of R at N = 1000 in all three, 17x / 9.4x / 10x smaller than
// at N = 250 (with the one-point dissipation booking before trapezoid_dissipation,
// friction left an O(h) rest larger than the weights' work).
struct WeightLedger {
  Real residual = 0, nonconservative_work = 0, stored_max = 0;
};
WeightLedger slide_over_kink(int N, Real mu, Real restitution = 1, bool share_gradient = false) {
  const Real d0 = 5e-7, h = 1e-5, dt = 1e-6, half = 1e-5;  // A's path: y in [-half, half]
  WireContactParams wp;
  wp.contact.restitution = restitution;
  wp.contact.mu_stick = mu;
  wp.share_gradient = share_gradient;
  auto a_shift = [&](Real q) {  // A's offset at path parameter q in [0, 1]
    const Real y = half * (2 * q - 1);
    return Vec3(0, y, -h * (1 - std::abs(y) / kL) + 2e-7 * q);
  };
  Scene sc;
  const Vec3 a0(-4.5 * kL, 0, 2 * kR - d0), a1(5.5 * kL, 0, 2 * kR - d0);
  braid::testing::add_straight(sc, a0 + a_shift(0), a1 + a_shift(0), 10);
  std::vector<Vec3> pb;
  for (int i = 0; i <= 10; ++i) pb.push_back(Vec3(0, (i - 5) * kL, i == 5 ? -h : 0));
  braid::testing::add_wire(sc, pb);
  const int nA = sc.model.wires[0].node_count, n = sc.model.num_nodes();
  std::vector<Vec3> rest(sc.state.x.begin(), sc.state.x.begin() + nA);
  for (Vec3& x : rest) x -= a_shift(0);
  WireContact wc(sc.model, wp);
  NodalForces f0, f1;
  f0.reset(n);
  wc.accumulate(sc.model, sc.state, dt, f0);
  wc.commit();
  EnergyTally e0;
  wc.add_energies(e0);
  WeightLedger out;
  Real work = 0;
  for (int step = 1; step <= N; ++step) {
    std::vector<Vec3> dx(n, Vec3::Zero());
    for (int i = 0; i < nA; ++i) {
      const Vec3 x = rest[i] + a_shift(Real(step) / N);
      dx[i] = x - sc.state.x[i];
      sc.state.v[i] = dx[i] / dt;
      sc.state.x[i] = x;
    }
    f1.reset(n);
    wc.accumulate(sc.model, sc.state, dt, f1);
    wc.commit();
    for (int i = 0; i < n; ++i) work += 0.5 * (f0.f[i] + f1.f[i]).dot(dx[i]);
    std::swap(f0, f1);
    EnergyTally e;
    wc.add_energies(e);
    out.stored_max = std::max(out.stored_max, e.contact);
  }
  EnergyTally e1;
  wc.add_energies(e1);
  out.residual = (e1.contact - e0.contact) + (e1.friction_dissipated - e0.friction_dissipated) +
                 (e1.contact_damping_dissipated - e0.contact_damping_dissipated) + work;
  out.nonconservative_work = e1.nonconservative_work - e0.nonconservative_work;
  return out;
}

TEST(WireContact, PairWeightWorkIsTheLedgersResidual) {
  for (const auto& [mu, e] : {std::pair<Real, Real>{0.0, 1.0}, {0.8, 1.0}, {0.8, 0.1}}) {
    const WeightLedger c = slide_over_kink(250, mu, e), f = slide_over_kink(1000, mu, e);
    const Real rc = c.residual - c.nonconservative_work, rf = f.residual - f.nonconservative_work;
    std::printf("[measured] mu %.1f e %.1f: residual %.4g / %.4g J, non-conservative work %.4g / %.4g J, rest %.3g / %.3g J "
                "(N 250 / 1000; max stored %.3g J)\n",
                mu, e, c.residual, f.residual, c.nonconservative_work, f.nonconservative_work, rc, rf, f.stored_max);
    // the weights change under load
    EXPECT_GT(std::abs(f.nonconservative_work), 5e-3 * f.stored_max) << "mu " << mu << " e " << e;
    // a path integral; with friction the stick-slip history it follows depends on the step
    EXPECT_NEAR(f.nonconservative_work, c.nonconservative_work, (mu > 0 ? 0.15 : 2e-3) * std::abs(f.nonconservative_work))
        << "mu " << mu;
    EXPECT_LT(std::abs(rf), 1e-3 * std::abs(f.residual)) << "mu " << mu << " e " << e;  // the rest is small
    EXPECT_GT(std::abs(rc), 6 * std::abs(rf)) << "mu " << mu << " e " << e;  // and falls as h^2 (16x ideal)
  }
}

// The same path with the shares' gradient in the force (share_gradient): the shares' energy
// is paid by the force and no longer booked, so without friction the ledger's residual is
// the quadrature error alone and falls with the step; with friction the spring's
// energy, whose weight is not in the gradient, is still booked (the rest falls).
// Measured: frictionless residual 1.8e-12 / 3.0e-13 J at N = 250 / 1000 (without the
// gradient -4.5e-11 J at both); with friction residual - booked 1.7e-12 / 2.1e-13 J.
TEST(WireContact, ShareGradientPaysTheSharesWork) {
  for (const auto& [mu, e] : {std::pair<Real, Real>{0.0, 1.0}, {0.8, 1.0}, {0.8, 0.1}}) {
    const WeightLedger c = slide_over_kink(250, mu, e, true), f = slide_over_kink(1000, mu, e, true);
    const WeightLedger old = slide_over_kink(1000, mu, e, false);
    const Real rc = c.residual - c.nonconservative_work, rf = f.residual - f.nonconservative_work;
    std::printf("[measured] share gradient, mu %.1f e %.1f: residual %.4g / %.4g J, booked %.4g / %.4g J, rest %.3g / "
                "%.3g J (N 250 / 1000; without the gradient: residual %.4g J)\n",
                mu, e, c.residual, f.residual, c.nonconservative_work, f.nonconservative_work, rc, rf, old.residual);
    EXPECT_GT(std::abs(rc), 4 * std::abs(rf)) << "mu " << mu << " e " << e;          // falls with the step
    EXPECT_LT(std::abs(rf), 0.02 * std::abs(old.residual)) << "mu " << mu << " e " << e;  // a fraction of the shares' work
    if (mu == 0) {
      EXPECT_LT(std::abs(f.nonconservative_work), 0.01 * std::abs(old.nonconservative_work));
    }
  }
}

// n evaluations of `wc` at the scene's (fixed) state, each committed.
void evaluate_and_commit(WireContact& wc, const Scene& sc, int n) {
  NodalForces f;
  for (int s = 0; s < n; ++s) {
    f.reset(sc.model.num_nodes());
    wc.accumulate(sc.model, sc.state, 1e-8, f);
    wc.commit();
  }
}

// One (staged) evaluation of each at the scene's state: the same nodal forces.
void expect_same_forces(WireContact& a, WireContact& b, const Scene& sc) {
  NodalForces fa, fb;
  fa.reset(sc.model.num_nodes());
  fb.reset(sc.model.num_nodes());
  a.accumulate(sc.model, sc.state, 1e-8, fa);
  b.accumulate(sc.model, sc.state, 1e-8, fb);
  EXPECT_EQ(fa.f, fb.f);
}

TEST(WireContact, CheckpointRoundTripIsBitwise) {
  Scene sc = jumble(9);
  WireContact a(sc.model, WireContactParams());
  evaluate_and_commit(a, sc, 5);
  ASSERT_GT(a.history_size(), 0u);
  std::vector<Real> st;
  a.save_state(st);
  WireContact b(sc.model, WireContactParams());
  b.load_state(st);
  b.commit();  // a commit without an evaluation must not lose the restored history
  EXPECT_EQ(b.history_size(), a.history_size());
  expect_same_forces(a, b, sc);
  std::vector<Real> sa, sb;
  a.commit();
  b.commit();
  a.save_state(sa);
  b.save_state(sb);
  EXPECT_EQ(sa, sb);
}

// Rod B turns over rod A at a fixed height, about a point off the middle of their
// overlap, through the angles where the contact blends from the parallel rule (|sin| <=
// parallel_sin, the overlap midpoint) to the crossing rule (>= 2 parallel_sin, the closest
// points).  The contact point blends with the weight, so the normal force changes
// smoothly (measured: at most 0.14 % of the mean force per step; while the blend switched
// to the closest points at 2 parallel_sin it jumped by 109 % there, and that energy jump
// was not booked), and the contact's ledger closes on its non-conservative work.
TEST(WireContact, BlendedRuleIsContinuousInTheAngle) {
  const Real L = 4.5e-4, z = 2 * kR - 5e-7, dt = 1e-6;
  auto run = [&](int N, Real* worst_jump, Real* mean_force) {
    auto b_end = [&](Real th, int end) {
      const Vec3 c(0.75 * L, 0, z), d(std::cos(th), std::sin(th), 0);
      return Vec3(c + (end ? 0.5 : -0.5) * L * d);
    };
    auto angle = [&](int step) { return 0.03 + 0.12 * Real(step) / N; };  // sin 0.03 ... 0.15
    Scene sc;
    braid::testing::add_straight(sc, Vec3(0, 0, 0), Vec3(L, 0, 0), 1);
    braid::testing::add_wire(sc, {b_end(angle(0), 0), b_end(angle(0), 1)});
    WireContactParams wp;
    wp.contact.mu_stick = 0;
    wp.contact.restitution = 1;
    WireContact wc(sc.model, wp);
    NodalForces f0, f1;
    f0.reset(4);
    wc.accumulate(sc.model, sc.state, dt, f0);
    wc.commit();
    EnergyTally e0;
    wc.add_energies(e0);
    Real work = 0, prev = f0.f[0].norm() + f0.f[1].norm(), sum = 0;
    *worst_jump = 0;
    for (int step = 1; step <= N; ++step) {
      std::vector<Vec3> dx(4, Vec3::Zero());
      for (int e = 0; e < 2; ++e) {
        const Vec3 x = b_end(angle(step), e);
        dx[2 + e] = x - sc.state.x[2 + e];
        sc.state.v[2 + e] = dx[2 + e] / dt;
        sc.state.x[2 + e] = x;
      }
      f1.reset(4);
      wc.accumulate(sc.model, sc.state, dt, f1);
      wc.commit();
      for (int i = 0; i < 4; ++i) work += 0.5 * (f0.f[i] + f1.f[i]).dot(dx[i]);
      std::swap(f0, f1);
      const Real fa = f0.f[0].norm() + f0.f[1].norm();
      *worst_jump = std::max(*worst_jump, std::abs(fa - prev));
      prev = fa;
      sum += fa;
    }
    *mean_force = sum / N;
    EnergyTally e1;
    wc.add_energies(e1);
    const Real residual = e1.contact - e0.contact + work;
    return std::pair<Real, Real>{residual, e1.nonconservative_work - e0.nonconservative_work};
  };
  Real jump = 0, mean = 0, jump_f = 0, mean_f = 0;
  const auto [rc, nc] = run(250, &jump, &mean);
  const auto [rf, nf] = run(1000, &jump_f, &mean_f);
  std::printf("[measured] blend: largest force change per step %.3g of the mean force (N 1000); residual %.4g / %.4g J, "
              "non-conservative %.4g / %.4g J, rest %.3g / %.3g J (N 250 / 1000)\n",
              jump_f / mean_f, rc, rf, nc, nf, rc - nc, rf - nf);
  EXPECT_LT(jump_f / mean_f, 2e-3);           // 120 steps per parallel_sin: smooth
  EXPECT_GT(std::abs(rf), 1e-6 * mean_f * L);  // the rules do put energy in
  EXPECT_LT(std::abs(rf - nf), 1e-2 * std::abs(rf));
  EXPECT_GT(std::abs(rc - nc), 6 * std::abs(rf - nf));
}

// A checkpoint written before the pair records kept weights, forces and contact points
// (H x 5 values, no non-conservative work at the end) still loads: same springs, same
// forces; its pairs book no non-conservative work at the first step (their previous
// weight and point are unknown).
TEST(WireContact, CheckpointOfTheOldLayoutLoads) {
  Scene sc = jumble(9);
  WireContact a(sc.model, WireContactParams());
  evaluate_and_commit(a, sc, 5);
  std::vector<Real> st;
  a.save_state(st);
  const size_t H = a.history_size();
  ASSERT_GT(H, 0u);
  ASSERT_EQ(st.size(), 4 + 16 * H + 1);
  std::vector<Real> old(st.begin(), st.begin() + 4);
  for (size_t i = 0; i < H; ++i) old.insert(old.end(), st.begin() + 4 + 16 * i, st.begin() + 4 + 16 * i + 5);
  WireContact b(sc.model, WireContactParams());
  b.load_state(old);
  EXPECT_EQ(b.history_size(), H);
  expect_same_forces(a, b, sc);
  b.commit();
  EnergyTally e;
  b.add_energies(e);
  EXPECT_EQ(e.nonconservative_work, 0);
  old.pop_back();  // neither layout
  EXPECT_THROW(b.load_state(old), InputError);
  // session 20's layout: the pair records without the blend factor
  std::vector<Real> v2(st.begin(), st.begin() + 4);
  for (size_t i = 0; i < H; ++i) v2.insert(v2.end(), st.begin() + 4 + 16 * i, st.begin() + 4 + 16 * i + 15);
  v2.push_back(st.back());
  WireContact c(sc.model, WireContactParams());
  c.load_state(v2);
  EXPECT_EQ(c.history_size(), H);
  expect_same_forces(a, c, sc);
}

TEST(WireContact, NeighboursOfTheSameWireNeverTouch) {
  Scene sc;
  std::vector<Vec3> pts;
  for (int i = 0; i < 12; ++i) pts.push_back(Vec3(i * 1e-5, (i % 2) * 1.4e-4, 0));  // sharp zig-zag
  braid::testing::add_wire(sc, pts);
  WireContactParams wp;
  wp.exclude_neighbours = 1;
  WireContact wc(sc.model, wp);
  wc.record_contacts(true);
  NodalForces f;
  f.reset(sc.model.num_nodes());
  wc.accumulate(sc.model, sc.state, 1e-8, f);
  for (const auto& c : wc.contacts()) EXPECT_GT(c.b - c.a, 1);
  ASSERT_FALSE(wc.contacts().empty());  // the zig-zag folds onto itself two elements on
  wp.exclude_neighbours = 3;
  WireContact wc3(sc.model, wp);
  wc3.record_contacts(true);
  f.reset(sc.model.num_nodes());
  wc3.accumulate(sc.model, sc.state, 1e-8, f);
  for (const auto& c : wc3.contacts()) EXPECT_GT(c.b - c.a, 3);
}

// Skipping the candidates the broad phase shows apart changes nothing: forces, energies
// and pair records bitwise those of evaluating every candidate, at every step of a
// jumble whose wires move far enough for pairs to enter and leave contact and the inner
// list to be refiltered; and the skip spared a part of the candidates.
TEST(WireContact, SkippingFarPairsIsBitwiseEvaluatingThem) {
  auto run = [](bool skip, long* skipped, long* filters, std::vector<size_t>* contacts) {
    Scene sc = jumble(9);
    WireContactParams wp;
    wp.skip_far_pairs = skip;
    WireContact wc(sc.model, wp);
    wc.record_contacts(true);
    const auto all = forces_and_state(wc, sc, 40, 1e5, [&](const NodalForces&) {  // up to 1.7 um per step
      *skipped += wc.skipped_pairs();
      contacts->push_back(wc.contacts().size());
    });
    *filters = wc.broad_phase().filters();
    return all;
  };
  long skipped = 0, none = 0, filters = 0, filters0 = 0;
  std::vector<size_t> contacts, contacts0;
  const auto with = run(true, &skipped, &filters, &contacts);
  const auto without = run(false, &none, &filters0, &contacts0);
  EXPECT_EQ(with, without);
  EXPECT_EQ(none, 0);
  EXPECT_GT(skipped, 40 * 20);  // the skip was used
  EXPECT_GT(filters, 5);        // across refilters of the inner list
  EXPECT_EQ(filters, filters0);
  EXPECT_NE(*std::min_element(contacts.begin(), contacts.end()), *std::max_element(contacts.begin(), contacts.end()));
}
