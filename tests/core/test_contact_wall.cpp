// WallContact: static force = k_n delta with the SPEC default stiffness, staged history
// (a rejected trial leaves no trace, a repeated commit changes nothing), release of the spring on separation, moving-wall
// relative velocity and external work, checkpoint round trip, frictionless = no state,
// thread-count independence.
#include <gtest/gtest.h>

#include <omp.h>

#include <memory>

#include "core/errors.h"
#include "core/sdf_fill.h"
#include "core/wall_contact.h"
#include "core/walls.h"
#include "test_contact_util.h"

using namespace braid;
using braid::testing::Scene;

namespace {

Scene rod_on_plane(Real gap) {
  Scene sc;
  const Real r = 0.02e-3;
  braid::testing::add_straight(sc, Vec3(0, 0, r + gap), Vec3(1.5e-3, 0, r + gap), 10);
  return sc;
}

std::shared_ptr<Wall> floor_plane(const Vec3& v = Vec3::Zero()) {
  return std::make_shared<PlaneWall>(Vec3::Zero(), Vec3::UnitZ(), v);
}

}  // namespace

TEST(WallContact, StaticForceIsKnDeltaWithSpecStiffness) {
  Scene sc = rod_on_plane(-1e-7);  // 0.1 um penetration
  WallContact wc(sc.model);
  wc.add_wall(floor_plane(), default_artery_contact(), "floor");
  NodalForces f;
  f.reset(sc.model.num_nodes());
  wc.accumulate(sc.model, sc.state, 1e-9, f);
  const Real k = 0.01 * sc.model.sections[0].EA / 1.5e-4;  // 1 % EA / l_e
  EXPECT_NEAR(wc.node_stiffness(3, 0), k, 1e-9 * k);
  for (int i = 0; i < sc.model.num_nodes(); ++i) {
    EXPECT_NEAR(f.f[i].z(), k * 1e-7, 1e-9 * k * 1e-7);
    EXPECT_EQ(f.f[i].x(), 0);
  }
  EXPECT_EQ(wc.active_contacts(0), 11);
  EXPECT_NEAR(wc.total_normal_force(0), 11 * k * 1e-7, 1e-6 * k * 1e-7);
  wc.commit();
  EnergyTally t;
  wc.add_energies(t);
  EXPECT_NEAR(t.contact, 11 * 0.5 * k * 1e-14, 1e-9 * t.contact);
  // Far from the wall: nothing.
  Scene far = rod_on_plane(1e-5);
  WallContact wc2(far.model);
  wc2.add_wall(floor_plane(), default_artery_contact());
  f.reset(far.model.num_nodes());
  wc2.accumulate(far.model, far.state, 1e-9, f);
  EXPECT_EQ(wc2.active_contacts(0), 0);
  for (const Vec3& x : f.f) EXPECT_EQ(x.norm(), 0);
}

TEST(WallContact, RejectedTrialLeavesNoTrace) {
  Scene sc = rod_on_plane(-1e-7);
  for (Vec3& v : sc.state.v) v = Vec3(1e-4, 0, 0);  // sliding slowly: the springs load
  WallContact a(sc.model), b(sc.model);
  a.add_wall(floor_plane(), default_artery_contact());
  b.add_wall(floor_plane(), default_artery_contact());
  NodalForces fa, fb;
  RodState wild = sc.state;
  for (Vec3& v : wild.v) v = Vec3(-3e-2, 1e-2, 0);
  for (int step = 0; step < 5; ++step) {
    fa.reset(sc.model.num_nodes());
    fb.reset(sc.model.num_nodes());
    // a: a rejected trial at a wild state first, then the real one.
    a.accumulate(sc.model, wild, 1e-8, fa);
    fa.reset(sc.model.num_nodes());
    a.accumulate(sc.model, sc.state, 1e-8, fa);
    b.accumulate(sc.model, sc.state, 1e-8, fb);
    a.commit();
    b.commit();
    for (int i = 0; i < sc.model.num_nodes(); ++i) EXPECT_EQ(fa.f[i], fb.f[i]);
  }
  EXPECT_EQ(a.tangential_spring(0), b.tangential_spring(0));
  EXPECT_GT(a.tangential_spring(0)[2].norm(), 0);
  EnergyTally ta, tb;
  a.add_energies(ta);
  b.add_energies(tb);
  EXPECT_EQ(ta.friction_dissipated, tb.friction_dissipated);
  EXPECT_EQ(ta.contact, tb.contact);
}

// commit() swaps the staged springs in (no copy): a second commit() without an
// accumulate() in between must leave the committed springs and energies as they were
// (a swap back would restore the previous step's springs).
TEST(WallContact, RepeatedCommitKeepsTheCommittedSprings) {
  Scene sc = rod_on_plane(-1e-7);
  for (Vec3& v : sc.state.v) v = Vec3(1e-4, 0, 0);
  NodalForces f, g;
  auto steps = [&](WallContact& wc, NodalForces& out, int n) {  // n accepted steps
    for (int step = 0; step < n; ++step) {
      out.reset(sc.model.num_nodes());
      wc.accumulate(sc.model, sc.state, 1e-8, out);
      wc.commit();
    }
  };
  WallContact wc(sc.model), ref(sc.model);
  wc.add_wall(floor_plane(), default_artery_contact());
  ref.add_wall(floor_plane(), default_artery_contact());
  steps(wc, f, 3);
  const std::vector<Vec3> springs = wc.tangential_spring(0);
  ASSERT_GT(springs[2].norm(), 0);
  EnergyTally t0;
  wc.add_energies(t0);
  wc.commit();
  wc.commit();
  EXPECT_EQ(wc.tangential_spring(0), springs);
  EnergyTally t1;
  wc.add_energies(t1);
  EXPECT_EQ(t1.contact, t0.contact);
  EXPECT_EQ(t1.friction_dissipated, t0.friction_dissipated);
  // and the next step loads the springs from the committed ones, as without the extra commits
  steps(ref, g, 4);
  steps(wc, f, 1);
  EXPECT_EQ(wc.tangential_spring(0), ref.tangential_spring(0));
  for (int i = 0; i < sc.model.num_nodes(); ++i) EXPECT_EQ(f.f[i], g.f[i]);
}

TEST(WallContact, SpringReleasedOnSeparationAndEnergyBooked) {
  Scene sc = rod_on_plane(-1e-7);
  // sliding at 5 cm/s for one step: a spring of 0.5 nm, below the stick limit mu delta =
  // 10 nm, whose energy (2.5e-5 of the normal one) the tolerance below resolves
  for (Vec3& v : sc.state.v) v = Vec3(5e-2, 0, 0);
  WallContact wc(sc.model);
  wc.add_wall(floor_plane(), default_artery_contact());
  NodalForces f;
  f.reset(sc.model.num_nodes());
  wc.accumulate(sc.model, sc.state, 1e-8, f);
  wc.commit();
  EnergyTally t0;
  wc.add_energies(t0);
  ASSERT_GT(t0.contact, 0);
  // Lift the rod off: springs vanish, their energy goes to friction dissipation.
  for (Vec3& x : sc.state.x) x.z() += 1e-5;
  for (Vec3& v : sc.state.v) v.setZero();
  f.reset(sc.model.num_nodes());
  wc.accumulate(sc.model, sc.state, 1e-8, f);
  wc.commit();
  EnergyTally t1;
  wc.add_energies(t1);
  EXPECT_EQ(t1.contact, 0);
  for (const Vec3& xi : wc.tangential_spring(0)) EXPECT_EQ(xi.norm(), 0);
  const Real spring_energy = t0.contact - 11 * 0.5 * wc.node_stiffness(0, 0) * 1e-14;
  ASSERT_GT(spring_energy, 1e-5 * t0.contact);
  EXPECT_NEAR(t1.friction_dissipated - t0.friction_dissipated, spring_energy, 1e-9 * t0.contact);
}

TEST(WallContact, MovingWallUsesRelativeVelocityAndDoesWork) {
  Scene sc = rod_on_plane(-1e-7);
  const Vec3 vw(2e-3, 0, 1e-3);
  for (Vec3& v : sc.state.v) v = vw;  // moving with the wall: no dashpot, no slip
  WallContact wc(sc.model);
  wc.add_wall(floor_plane(vw), default_catheter_contact());
  NodalForces f;
  f.reset(sc.model.num_nodes());
  const Real dt = 1e-8;
  wc.accumulate(sc.model, sc.state, dt, f);
  const Real k = wc.node_stiffness(0, 0);
  for (const Vec3& x : f.f) {
    EXPECT_NEAR(x.z(), k * 1e-7, 1e-9 * k * 1e-7);
    EXPECT_NEAR(x.x(), 0, 1e-20);
  }
  wc.commit();
  // The wall work is booked by the trapezoidal rule: the first step from no force (half),
  // a second at the same force whole.
  f.reset(sc.model.num_nodes());
  wc.accumulate(sc.model, sc.state, dt, f);
  wc.commit();
  EnergyTally t;
  wc.add_energies(t);
  EXPECT_NEAR(t.external_work, 1.5 * 11 * k * 1e-7 * vw.z() * dt, 1e-9 * std::abs(t.external_work));
  EXPECT_NEAR(t.contact_damping_dissipated, 0, 1e-30);
}

// A free node's records are written only where they may be nonzero (`dirty` in
// wall_contact.h): after contact, free steps and a rejected contact trial, a node that
// touches again must start from zero records (the trapezoidal terms read the committed
// dashpot, tangential and total force; the spring loads from the committed xi), as a
// fresh term does.  Fails if a free node's staged or committed records go stale.
TEST(WallContact, RecordsOfFreeNodesAreZeroWhateverCameBefore) {
  Scene touch = rod_on_plane(-1e-7);
  const Vec3 vw(2e-3, 0, 1e-3);
  // sliding at ~5 cm/s (springs of ~1 nm, sticking), approaching at 1.3 mm/s
  for (int i = 0; i < touch.model.num_nodes(); ++i) touch.state.v[i] = Vec3(5e-2 + 1e-3 * i, -2e-2, -3e-4);
  Scene free = touch;
  for (Vec3& x : free.state.x) x.z() += 1e-5;
  const int n = touch.model.num_nodes();
  const Real dt = 1e-8;
  auto step = [&](WallContact& wc, const Scene& sc, bool commit, NodalForces& f) {
    f.reset(n);
    wc.accumulate(sc.model, sc.state, dt, f);
    if (commit) wc.commit();
  };
  WallContact a(touch.model), fresh(touch.model);
  a.add_wall(floor_plane(vw), default_artery_contact());
  fresh.add_wall(floor_plane(vw), default_artery_contact());
  NodalForces fa, ff;
  step(a, touch, true, fa);
  step(a, touch, true, fa);  // committed and staged records both nonzero now
  ASSERT_GT(a.tangential_spring(0)[3].norm(), 0);
  step(a, free, true, fa);
  for (Real fn : a.normal_forces(0)) EXPECT_EQ(fn, 0);
  step(a, touch, false, fa);  // a rejected trial in contact
  step(a, free, true, fa);
  step(a, free, true, fa);
  for (Real fn : a.normal_forces(0)) EXPECT_EQ(fn, 0);
  for (const Vec3& xi : a.tangential_spring(0)) EXPECT_EQ(xi.norm(), 0);
  EnergyTally before;
  a.add_energies(before);
  step(a, touch, true, fa);
  step(fresh, touch, true, ff);
  for (int i = 0; i < n; ++i) EXPECT_EQ(fa.f[i], ff.f[i]) << "node " << i;
  EXPECT_EQ(a.normal_forces(0), fresh.normal_forces(0));
  EXPECT_EQ(a.tangential_spring(0), fresh.tangential_spring(0));
  EnergyTally after, t;
  a.add_energies(after);
  fresh.add_energies(t);
  ASSERT_GT(std::abs(t.external_work), 0);
  ASSERT_GT(t.contact_damping_dissipated, 0);
  auto tol = [](Real x, Real y) { return 1e-9 * (std::abs(x) + std::abs(y)); };
  EXPECT_NEAR(after.external_work - before.external_work, t.external_work, tol(after.external_work, t.external_work));
  EXPECT_NEAR(after.contact_damping_dissipated - before.contact_damping_dissipated, t.contact_damping_dissipated,
              tol(after.contact_damping_dissipated, t.contact_damping_dissipated));
  EXPECT_NEAR(after.friction_dissipated - before.friction_dissipated, t.friction_dissipated,
              tol(after.friction_dissipated, t.friction_dissipated));
  EXPECT_EQ(after.contact, t.contact);
  // and one more step of each: the committed records (swapped in) agree too
  step(a, touch, true, fa);
  step(fresh, touch, true, ff);
  for (int i = 0; i < n; ++i) EXPECT_EQ(fa.f[i], ff.f[i]) << "node " << i;
  // A rejected free trial before the accepted one: the springs' release is booked as
  // without it (from the committed springs, whatever the trial did).
  WallContact c(touch.model), d(touch.model);
  c.add_wall(floor_plane(vw), default_artery_contact());
  d.add_wall(floor_plane(vw), default_artery_contact());
  for (WallContact* wc : {&c, &d}) {
    step(*wc, touch, true, fa);
    step(*wc, touch, true, fa);
  }
  step(c, free, false, fa);
  step(c, free, true, fa);
  step(d, free, true, ff);
  EnergyTally tc, td;
  c.add_energies(tc);
  d.add_energies(td);
  ASSERT_GT(td.friction_dissipated, 0);
  EXPECT_EQ(tc.friction_dissipated, td.friction_dissipated);
  EXPECT_EQ(tc.contact_damping_dissipated, td.contact_damping_dissipated);
  EXPECT_EQ(tc.external_work, td.external_work);
}

// Without friction: no springs; the checkpoint keeps the tallies and, per node, the
// dashpot force and the total force of the trapezoidal booking (1 + 3 values).
TEST(WallContact, FrictionlessWallKeepsNoSpring) {
  Scene sc = rod_on_plane(-1e-7);
  WallContact wc(sc.model);
  ContactParams p = default_artery_contact();
  p.mu_stick = 0;
  wc.add_wall(floor_plane(), p);
  EXPECT_TRUE(wc.tangential_spring(0).empty());
  std::vector<Real> st;
  wc.save_state(st);
  EXPECT_EQ(st.size(), 4u + 4u * sc.model.num_nodes());
}

TEST(WallContact, CheckpointRoundTripIsBitwise) {
  Scene sc = rod_on_plane(-1e-7);
  for (int i = 0; i < sc.model.num_nodes(); ++i) sc.state.v[i] = Vec3(1e-4 * i, -2e-5, 1e-5);
  auto make = [&] {
    auto w = std::make_unique<WallContact>(sc.model);
    w->add_wall(floor_plane(), default_artery_contact());
    w->add_wall(std::make_shared<PlaneWall>(Vec3(0, 1e-5, 0), -Vec3::UnitY()), default_catheter_contact());
    return w;
  };
  auto a = make();
  NodalForces f;
  for (int s = 0; s < 3; ++s) {
    f.reset(sc.model.num_nodes());
    a->accumulate(sc.model, sc.state, 1e-8, f);
    a->commit();
  }
  std::vector<Real> st;
  a->save_state(st);
  auto b = make();
  b->load_state(st);
  NodalForces fa, fb;
  fa.reset(sc.model.num_nodes());
  fb.reset(sc.model.num_nodes());
  a->accumulate(sc.model, sc.state, 1e-8, fa);
  b->accumulate(sc.model, sc.state, 1e-8, fb);
  for (int i = 0; i < sc.model.num_nodes(); ++i) EXPECT_EQ(fa.f[i], fb.f[i]);
  // the trapezoidal booking's forces came back too: the same tallies after the step
  a->commit();
  b->commit();
  EnergyTally ta, tb;
  a->add_energies(ta);
  b->add_energies(tb);
  EXPECT_EQ(ta.contact_damping_dissipated, tb.contact_damping_dissipated);
  EXPECT_EQ(ta.friction_dissipated, tb.friction_dissipated);
  EXPECT_EQ(ta.external_work, tb.external_work);
  std::vector<Real> bad(st.begin(), st.end() - 1);
  EXPECT_THROW(b->load_state(bad), InputError);
  // The layout before the trapezoidal booking (per wall: tallies and springs only) loads.
  const size_t n = sc.model.num_nodes(), per_wall = 4 + 3 * n + n + 3 * n + 3 * n;
  ASSERT_EQ(st.size(), 2 * per_wall);
  std::vector<Real> old;
  for (size_t w = 0; w < 2; ++w) old.insert(old.end(), st.begin() + w * per_wall, st.begin() + w * per_wall + 4 + 3 * n);
  auto c = make();
  c->load_state(old);
  NodalForces fc;
  fc.reset(sc.model.num_nodes());
  c->accumulate(sc.model, sc.state, 1e-8, fc);
  for (int i = 0; i < sc.model.num_nodes(); ++i) EXPECT_EQ(fa.f[i], fc.f[i]);
}

TEST(WallContact, ThreadCountDoesNotChangeResults) {
  Scene sc;  // 3001 nodes: above the threading threshold
  braid::testing::add_straight(sc, Vec3(0, 0, 0.02e-3 - 1e-7), Vec3(0.45, 0, 0.02e-3 - 1e-7), 3000);
  for (int i = 0; i < sc.model.num_nodes(); ++i) sc.state.v[i] = Vec3(1e-3 * std::sin(i), 1e-4 * i, -1e-3);
  auto run = [&](int threads) {
    omp_set_num_threads(threads);
    WallContact wc(sc.model);
    wc.add_wall(std::make_shared<CylinderWall>(Vec3(0, 0, 1e-3), Vec3::UnitX(), 1e-3 - 1e-7,
                                               CylinderWall::Side::kInside),
                default_artery_contact());
    NodalForces f;
    f.reset(sc.model.num_nodes());
    wc.accumulate(sc.model, sc.state, 1e-8, f);
    wc.commit();
    EnergyTally t;
    wc.add_energies(t);
    f.f.push_back(Vec3(t.contact, t.friction_dissipated, t.contact_damping_dissipated));
    return f.f;
  };
  const int n0 = omp_get_max_threads();
  const auto r1 = run(1), r2 = run(2);
  omp_set_num_threads(n0);
  EXPECT_EQ(r1, r2);
}

// Nodes inside their quiet ball skip the SDF query: a wire moving through a grid SDF,
// into the wall and out again, gives bitwise the forces, energies and springs of querying
// every node; and nodes were skipped, and touched.
TEST(WallContact, QuietNodesAreBitwiseTheQueriedOnes) {
  // A box lumen |z| < 1 mm as a grid (the distance to the nearer face), the wire across it.
  auto g = std::make_shared<SdfGrid>(sdf_grid_box(Vec3(-1e-3, -1e-3, -1.5e-3), Vec3(3e-3, 1e-3, 1.5e-3), 0.25e-3, 0));
  fill_sdf(*g, [](const Vec3& p, int&) { return 1e-3 - std::abs(p.z()); });
  auto run = [&](bool skip, int* quiet, int* touching) {
    Scene sc;
    braid::testing::add_straight(sc, Vec3(-0.9e-3, 0, 0.5e-3), Vec3(0.9e-3, 0, 0.9e-3), 60);
    for (int i = 0; i < sc.model.num_nodes(); ++i) sc.state.v[i] = Vec3(0, 0.1 * std::sin(i), 1.0 + 0.5 * std::cos(i));
    WallContact wc(sc.model);
    wc.add_wall(std::make_shared<SdfWall>(g), default_artery_contact());
    wc.skip_quiet_nodes(skip);
    NodalForces f;
    std::vector<Vec3> all;
    for (int step = 0; step < 400; ++step) {
      if (step == 200)
        for (Vec3& v : sc.state.v) v = -v;  // back out of the wall
      f.reset(sc.model.num_nodes());
      wc.accumulate(sc.model, sc.state, 1e-6, f);
      *quiet += wc.quiet_nodes(0);
      *touching += wc.active_contacts(0);
      wc.commit();
      all.insert(all.end(), f.f.begin(), f.f.end());
      for (int i = 0; i < sc.model.num_nodes(); ++i) sc.state.x[i] += 1e-6 * sc.state.v[i];
    }
    EnergyTally t;
    wc.add_energies(t);
    all.push_back(Vec3(t.contact, t.friction_dissipated, t.contact_damping_dissipated));
    std::vector<Real> st;
    wc.save_state(st);
    for (Real v : st) all.push_back(Vec3(v, 0, 0));
    return all;
  };
  int quiet = 0, touching = 0, quiet0 = 0, touching0 = 0;
  const auto with = run(true, &quiet, &touching);
  const auto without = run(false, &quiet0, &touching0);
  EXPECT_EQ(with, without);
  EXPECT_EQ(quiet0, 0);
  EXPECT_EQ(touching, touching0);
  EXPECT_GT(touching, 1000);     // the wire pressed into the wall
  EXPECT_GT(quiet, 61 * 400 / 4);  // and a quarter of the queries were skipped
}
