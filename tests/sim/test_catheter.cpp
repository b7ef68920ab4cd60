// The catheter wall: crimp radius schedule, the smooth tip flare, no wall beyond the tip,
// the straight-to-artery bend, the wall velocities, and the count of the nodes it touches.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <omp.h>

#include "core/errors.h"
#include "sim/catheter.h"

using namespace braid;

namespace {
Centerline arc_line(Real kappa) {
  std::vector<Vec3> p;
  for (int i = 0; i <= 400; ++i) {
    const Real s = -20e-3 + 40e-3 * i / 400.0;
    p.push_back(kappa > 0 ? Vec3((1 - std::cos(kappa * s)) / kappa, 0, std::sin(kappa * s) / kappa) : Vec3(0, 0, s));
  }
  return Centerline(p, -20e-3);
}

CatheterSchedule schedule() {
  CatheterSchedule c;
  c.crimp_end = 1;
  c.bend_end = 2;
  c.deploy_end = 3;
  c.r_initial = 2.5e-3;
  c.r_crimped = 0.35e-3;
  c.r_open = 2.5e-3;
  c.flare = 1e-3;
  c.tip_start = 10e-3;
  c.tip_end = -10e-3;
  return c;
}

// The walk of the release-bound tests: n nodes along the path at radii 0.2 ... 1.8 mm, and
// each step a random move (large, small or nearly at rest), every third node also sliding
// back into the catheter faster than the tip withdraws.
std::vector<Vec3> walk_nodes(const CatheterWall& w, int n) {
  std::vector<Vec3> x(n);
  for (int i = 0; i < n; ++i) {
    const Real s = -11e-3 + 22e-3 * i / (n - 1);
    const Real r = (0.2 + 1.6 * ((i * 7) % 10) / 10.0) * 1e-3;
    x[i] = w.centerline().point(s) + r * Vec3(std::cos(1.7 * i), std::sin(1.7 * i), 0);
  }
  return x;
}
struct Lcg {
  unsigned seed;
  double operator()() {
    seed = seed * 1664525u + 1013904223u;
    return (seed >> 8) * (1.0 / 16777216.0) - 0.5;
  }
};
// The quiet balls as the wall contact keeps them: per node a centre and a squared radius,
// all dropped when the wall's epoch changes.
struct CallerBalls {
  explicit CallerBalls(int n) : c(n), r2(n, 0) {}
  /// Before a step's queries: whether the wall gives balls now (dropping the old ones if
  /// its epoch changed).
  bool refresh(const Wall& w) {
    const unsigned long e = w.quiet_epoch();
    if (e != epoch) {
      std::fill(r2.begin(), r2.end(), 0);
      epoch = e;
      ++epochs;
    }
    return e != Wall::kNoQuietBalls;
  }
  bool inside(int i, const Vec3& x) const { return (x - c[i]).squaredNorm() < r2[i]; }
  bool ask(const Wall& w, int i, Real reach) { return w.quiet_ball(i, reach, c[i], r2[i]); }
  unsigned long epoch = Wall::kNoQuietBalls;
  std::vector<Vec3> c;
  std::vector<Real> r2;
  int epochs = 0;
};
void walk_move(const CatheterWall& w, int i, Vec3& x, Lcg& uniform) {
  const Real amp = (i % 3 == 0) ? 120e-6 : (i % 3 == 1) ? 15e-6 : 1e-6;  // the last: nearly at rest
  x += amp * Vec3(uniform(), uniform(), uniform());
  if (i % 3 == 1) {  // sliding back into the catheter, faster than the tip withdraws
    const Centerline::Projection pr = w.centerline().project(x);
    x -= 150e-6 * w.centerline().tangent(pr.s);
    if (pr.s < -15e-3) x += w.centerline().point(12e-3) - pr.point;  // round again
  }
}
}  // namespace

TEST(Catheter, CrimpScheduleAndRadialVelocity) {
  CatheterWall w(CatheterPath(arc_line(0), 0), schedule());
  EXPECT_DOUBLE_EQ(w.radius(0), 2.5e-3);
  EXPECT_DOUBLE_EQ(w.radius(1), 0.35e-3);
  EXPECT_NEAR(w.radius(0.5), 0.5 * (2.5e-3 + 0.35e-3), 1e-15);
  w.update(0.5);
  WallSample ws;
  ASSERT_TRUE(w.sample(Vec3(1e-3, 0, 0), 0.5, ws));
  EXPECT_NEAR(ws.distance, w.radius(0.5) - 1e-3, 1e-12);
  EXPECT_NEAR((ws.normal - Vec3(-1, 0, 0)).norm(), 0, 1e-12);
  // dr/dt of the smoothstep at mid-crimp: 1.5 * (r1 - r0) / T; the wall moves inward
  EXPECT_NEAR(ws.velocity.x(), 1.5 * (0.35e-3 - 2.5e-3), 1e-9);
}

TEST(Catheter, TipFlareIsSmoothAndNothingActsBeyondTheTip) {
  CatheterWall w(CatheterPath(arc_line(0), 0), schedule());
  w.update(2.5);  // mid-deployment: tip at 0, crimped radius
  EXPECT_NEAR(w.tip(2.5), 0, 1e-15);
  WallSample ws;
  Real prev = -1;
  Real worst_jump = 0;
  for (Real z = -3e-3; z < -1e-6; z += 1e-5) {
    ASSERT_TRUE(w.sample(Vec3(0.3e-3, 0, z), 2.5, ws));
    if (prev >= 0) worst_jump = std::max(worst_jump, std::abs(ws.distance - prev));
    prev = ws.distance;
  }
  EXPECT_LT(worst_jump, 1e-4 * 3);  // smooth: < 3e-4 per 10 um step (max slope 1.5 (r_open-r)/L_f)
  // fully open at the tip: the last sample, 10 um before it, is where the slope is still
  // 1.5 (2.5 - 0.35) 6 u (1 - u) / 1 = 0.13 (u = 0.99): the surface's distance (R - rho) / g
  EXPECT_NEAR(prev, (2.5e-3 - 0.3e-3) / std::sqrt(1 + 0.1277 * 0.1277), 1e-6);
  EXPECT_FALSE(w.sample(Vec3(0.3e-3, 0, 0.1e-3), 2.5, ws));
  // the axial wall velocity is the pull-back speed
  ASSERT_TRUE(w.sample(Vec3(0.3e-3, 0, -5e-3), 2.5, ws));
  EXPECT_NEAR(ws.velocity.z(), -20e-3, 1e-12);
  // a node well outside the tube wall is outside the catheter, not pulled in
  EXPECT_FALSE(w.sample(Vec3(1.5e-3, 0, -5e-3), 2.5, ws));
}

TEST(Catheter, BendFollowsTheArtery) {
  const Real kappa = 94.0;
  CatheterWall w(CatheterPath(arc_line(kappa), 0), schedule());
  w.update(2.0);
  const Centerline target = arc_line(kappa);
  for (Real s = -15e-3; s <= 15e-3; s += 5e-3)
    EXPECT_NEAR((w.centerline().point(s) - target.point(s)).norm(), 0, 1e-9);
  w.update(1.0);
  EXPECT_NEAR(w.centerline().point(10e-3).x(), 0, 1e-6);  // polygon tangent at the anchor
  // mid-bend the path moves: the wall at the distal part moves towards +x
  w.update(1.5);
  WallSample ws;
  const Vec3 c = w.centerline().point(10e-3);
  ASSERT_TRUE(w.sample(c + Vec3(0, 0.2e-3, 0), 1.5, ws));
  EXPECT_GT(ws.velocity.x(), 0);
}

// In the bend the current and the lagged path are rebuilt side by side on two threads:
// the wall (centerline and the path velocity of the samples) is bitwise that of one thread.
TEST(Catheter, BendPathIsTheSameOnOneAndTwoThreads) {
  const int threads = omp_get_max_threads();
  CatheterWall one(CatheterPath(arc_line(94.0), 0), schedule());
  CatheterWall two(CatheterPath(arc_line(94.0), 0), schedule());
  int moving = 0;
  for (Real t : {0.5, 1.05, 1.3, 1.3, 1.5001, 1.77, 1.99, 2.0, 2.5}) {
    omp_set_num_threads(1);
    one.update(t);
    omp_set_num_threads(2);
    two.update(t);
    ASSERT_EQ(one.centerline().points(), two.centerline().points()) << "t " << t;
    for (int i = 0; i < 12; ++i) {
      const Vec3 x = one.centerline().point(-10e-3 + 2e-3 * i) + 0.3e-3 * Vec3(std::cos(i), std::sin(i), 0);
      WallSample a, b;
      ASSERT_EQ(one.sample(x, t, a), two.sample(x, t, b));
      EXPECT_EQ(a.distance, b.distance);
      EXPECT_EQ(a.velocity, b.velocity) << "t " << t << " point " << i;
      moving += t > 1 && t < 2 && a.velocity.norm() > 0;
    }
  }
  omp_set_num_threads(threads);
  EXPECT_GT(moving, 30);
}

// The per-node hinted query equals the plain one: same distance (and, within reach of
// the wall, normal and velocity) for nodes that move between calls, in every phase,
// nothing beyond the tip, and hints that survive a changing (bending) centerline.
TEST(Catheter, SampleNodeEqualsSample) {
  CatheterWall w(CatheterPath(arc_line(94.0), 0), schedule());
  const int n = 60;
  w.bind_nodes(n);
  const Real reach = 0.3e-3;
  int within = 0, acting = 0;
  for (Real t : {0.2, 0.9, 1.3, 1.7, 2.0, 2.4, 2.9}) {
    w.update(t);
    for (int i = 0; i < n; ++i) {
      const Real s = -12e-3 + 24e-3 * i / (n - 1);
      const Real r = (0.2 + 2.2 * ((i * 7) % 10) / 10.0) * 1e-3;
      const Vec3 c = w.centerline().point(s);
      const Vec3 x = c + r * Vec3(std::cos(i + t), std::sin(i + t), 0);
      WallSample a, b;
      const bool ka = w.sample(x, t, a), kb = w.sample_node(i, x, t, reach, b);
      ASSERT_EQ(ka, kb) << "t " << t << " node " << i;
      if (!ka) continue;
      ++acting;
      EXPECT_EQ(a.distance, b.distance);
      if (a.distance <= reach) {
        ++within;
        EXPECT_LT((a.normal - b.normal).norm(), 1e-15);
        EXPECT_LT((a.velocity - b.velocity).norm(), 1e-12 * (1 + a.velocity.norm()));
      }
    }
  }
  EXPECT_GT(acting, 100);
  EXPECT_GT(within, 10);
}

// The release bounds (catheter.h): in the deployment and the relaxation, nodes moving
// about at random get the answer of the full scan from every sample_node call, while most
// released nodes answer from their bound.  Random steps up to 0.12 mm (far more than a
// deployment step moves a node), nodes sliding back into the catheter faster than the tip
// withdraws, and steps back in time (a rejected step retried shorter: the tip is then
// distal of where a bound was made) test the bound's two conditions: bounds of radius
// 3 (a - b)/2 give 1,426 wrong answers, bounds that ignore the tip condition give 2.
// (Radius a - b passes: near the tip the exact margin is the distance to the tip's normal
// plane, which is >= a - b; the factor 1/2 is what a Lipschitz argument can promise.)
TEST(Catheter, ReleaseBoundsGiveTheProjectionsAnswer) {
  CatheterWall w(CatheterPath(arc_line(94.0), 0), schedule());
  const int n = 300;
  w.bind_nodes(n);
  std::vector<Vec3> x = walk_nodes(w, n);
  Lcg uniform{12345};
  int mismatches = 0, released = 0, bounded_max = 0, acting = 0, bend_bounds = 0;
  Real t = 1.5;  // from the bend (no bounds: the path moves) through deployment to relaxation
  for (int step = 0; step < 600; ++step) {
    t += (step % 17 == 16) ? -0.004 : 0.0035;
    w.update(t);
    for (int i = 0; i < n; ++i) {
      walk_move(w, i, x[i], uniform);
      WallSample a, b;
      const bool ka = w.sample(x[i], t, a), kb = w.sample_node(i, x[i], t, 0.05e-3, b);
      if (ka != kb || (ka && a.distance != b.distance)) ++mismatches;
      released += !ka;
      acting += ka;
    }
    if (t < 2) bend_bounds += w.released_bounds();
    bounded_max = std::max(bounded_max, w.released_bounds());
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_EQ(bend_bounds, 0);  // no bound while the path moves
  EXPECT_GT(acting, 5000);
  EXPECT_GT(released, 50000);
  EXPECT_GT(bounded_max, n / 2);  // the bounds are used
  EXPECT_GT(t, 3.1);              // and the walk reached the relaxation
}

// The release bounds as quiet balls (Wall::quiet_ball), used as the wall contact uses
// them: a node inside a ball given in the current epoch is not queried and taken to be
// free.  The walk of the test above, with steps back in time (the tip moves distally
// again, as in a rejected step's retry) and a reset to a schedule whose tip is 5.5 mm
// farther distal: no node inside a ball is one the catheter acts on.  Without the epoch's
// change on a distal tip move 5 such nodes are counted; without reset()'s own change 0
// (the new wall starts at t = 0, before its final shape, and reaching it changes the
// epoch as well).
TEST(Catheter, QuietBallsHoldWhileTheirEpochLasts) {
  CatheterWall w(CatheterPath(arc_line(94.0), 0), schedule());
  const int n = 300;
  w.bind_nodes(n);
  ASSERT_TRUE(w.has_quiet_balls());
  std::vector<Vec3> x = walk_nodes(w, n);
  CallerBalls balls(n);
  Lcg uniform{4242};
  const Real reach = 1.0;  // every point the catheter acts on is within reach
  int wrong = 0, skipped = 0, bend_balls = 0;
  Real t = 1.5;
  for (int step = 0; step < 600; ++step) {
    t += (step % 17 == 16) ? -0.008 : 0.0035;  // back by 160 um of the tip's withdrawal
    if (step == 300) {  // a new schedule: the tip 5.5 mm more distal than the old one's now
      CatheterSchedule s2 = schedule();
      s2.deploy_end = 4;
      w.reset(CatheterPath(arc_line(94.0), 0), s2);
    }
    w.update(t);
    const bool quiet = balls.refresh(w);
    for (int i = 0; i < n; ++i) {
      walk_move(w, i, x[i], uniform);
      if (quiet && balls.inside(i, x[i])) {
        ++skipped;
        WallSample a;
        wrong += w.sample(x[i], t, a);  // taken to be free: the catheter must not act here
        continue;
      }
      WallSample b;
      if (!w.sample_node(i, x[i], t, reach, b) && quiet) balls.ask(w, i, reach);
      if (!quiet) bend_balls += balls.ask(w, i, reach);
    }
  }
  EXPECT_EQ(wrong, 0);
  EXPECT_EQ(bend_balls, 0);    // none while the path moves
  EXPECT_GT(skipped, 25000);   // the balls are used (33,967)
  EXPECT_GT(balls.epochs, 20);  // the steps back in the deployment, the reset
  EXPECT_GT(t, 3.1);
}

// The free nodes' balls inside the tube (crimp and bend), used as the wall contact uses
// them: nodes near the shrinking and bending wall, a few micrometres either side of
// touching and drifting across it, placed on the path of a slightly earlier time (so the
// moving path comes at them), with steps back in time: no node inside a ball is one the
// catheter reaches.  With the balls' radius not reduced by the slack and D, 76 such nodes
// are counted; with the path's motion D never measured (epochs for the radius only), 1,577.
// The radius' D(t0) term alone is not caught here (a worst case this walk does not reach).
TEST(Catheter, InsideBallsHoldWhileTheWallClosesIn) {
  const CatheterPath path(arc_line(94.0), 0);
  CatheterWall w(path, schedule());
  w.inside_slack = 40e-6;  // this walk's steps move the wall by up to 10 um (a run's by nanometres)
  const int n = 240;
  w.bind_nodes(n);
  const Real reach = 20e-6;
  CallerBalls balls(n);
  const Centerline straight = path.at(0);
  int wrong = 0, skipped_crimp = 0, skipped_bend = 0, touching = 0;
  Real t = 0;
  for (int step = 0; step < 1400; ++step) {
    t += (step % 13 == 12) ? -0.004 : 0.0019;
    w.update(t);
    const bool quiet = balls.refresh(w);
    const Centerline late = path.at(w.bend(t - 0.01));
    const Real r = w.radius(t);
    for (int i = 0; i < n; ++i) {
      // every fourth node stays where the straight path had it: the bending wall sweeps over it
      const Centerline& c = i % 4 == 3 ? straight : late;
      const Real s = -9e-3 + 16.9e-3 * i / (n - 1);
      // gap to the wall: -8 ... +150 um, drifting
      const Real gap = (-8 + 158 * ((i * 7) % 12) / 11.0) * 1e-6 + 15e-6 * std::sin(3.1 * t + i);
      const Real phi = 2.4 * i;
      const Vec3 axis = c.tangent(s), u = axis.unitOrthogonal(), v = axis.cross(u);
      const Vec3 x = c.point(s) + std::max(Real(0), r - reach - gap) * (std::cos(phi) * u + std::sin(phi) * v);
      if (quiet && balls.inside(i, x)) {
        (t < 1 ? skipped_crimp : skipped_bend)++;
        WallSample a;
        wrong += w.sample(x, t, a) && a.distance <= reach;  // taken to be free: out of reach
        continue;
      }
      WallSample b;
      const bool acts = w.sample_node(i, x, t, reach, b);
      touching += acts && b.distance <= reach;
      if (quiet && !(acts && b.distance <= reach)) balls.ask(w, i, reach);
    }
  }
  EXPECT_EQ(wrong, 0);
  EXPECT_GT(skipped_crimp, 20000);
  EXPECT_GT(skipped_bend, 20000);
  EXPECT_GT(touching, 20000);  // nodes at and across the wall
  EXPECT_GT(balls.epochs, 100);
  EXPECT_GT(t, 2.0);           // through the crimp and the bend
}

// The deployment replaces the catheter's path and schedule after the bend (and on a
// restart); the node binding must survive, or every later query scans the whole path
// (measured: 43 % of a paper deployment step).  reset() keeps it; the queries after it
// still equal the unhinted ones.
TEST(Catheter, ResetKeepsTheNodeBinding) {
  CatheterWall w(CatheterPath(arc_line(94.0), 0), schedule());
  w.bind_nodes(25);
  w.update(0.9);
  w.reset(CatheterPath(arc_line(50.0), 0), schedule());
  EXPECT_EQ(w.bound_nodes(), 25);
  w.update(2.0);
  for (int i = 0; i < 25; ++i) {
    const Vec3 x = w.centerline().point(-10e-3 + 20e-3 * i / 24.0) + 0.3e-3 * Vec3(std::cos(i), std::sin(i), 0);
    WallSample a, b;
    const bool ka = w.sample(x, 2.0, a), kb = w.sample_node(i, x, 2.0, 1.0, b);
    ASSERT_EQ(ka, kb) << i;
    if (ka) {
      EXPECT_EQ(a.distance, b.distance) << i;
    }
  }
  CatheterWall fresh(CatheterPath(arc_line(50.0), 0), schedule());
  EXPECT_EQ(fresh.bound_nodes(), 0);
}

// The pusher's face: nothing before place(); the signed distance along the axis with the
// axis as normal and a held (zero) velocity, within the lumen radius and the depth only.
TEST(Pusher, FaceActsWithinTheLumenAndDepthOnly) {
  PusherWall p;
  WallSample out;
  EXPECT_FALSE(p.sample(Vec3::Zero(), 0, out));
  const Vec3 c(1e-3, -2e-3, 3e-3), a = Vec3(1, 2, 2) / 3;
  p.place(c, 2 * a, 0.35e-3, 1e-3);  // the axis is normalised
  const Vec3 side = a.unitOrthogonal();
  for (Real d : {-0.9e-3, -1e-5, 0.0, 2e-5, 5e-3}) {
    for (Real lat : {0.0, 0.34e-3}) {
      ASSERT_TRUE(p.sample(c + d * a + lat * side, 0, out)) << d << " " << lat;
      EXPECT_NEAR(out.distance, d, 1e-15);
      EXPECT_NEAR((out.normal - a).norm(), 0, 1e-15);
      EXPECT_EQ(out.velocity, Vec3::Zero());
    }
  }
  EXPECT_FALSE(p.sample(c + 1e-5 * a + 0.36e-3 * side, 0, out));  // beside the pusher, in the catheter wall
  EXPECT_FALSE(p.sample(c - 1.01e-3 * a, 0, out));                // past its depth
}

// The wall's normal velocity is the rate at which it approaches a fixed point on it:
// v_wall . n = -d(distance)/dt (central difference in time, 1e-6 of the phase), in the
// crimp and during the withdrawal, on the straight part and across the flare, where the
// passing cone moves the wall although the radius r(t) is constant.  A wall velocity
// without that part (before session 19: none in the flare) gives the dashpot the wrong
// approach rate and the moving wall's work a hole.  The point is put on the wall (the
// distance is linear in the radius at a fixed s: two samples give the wall's radius),
// where the distance is the surface's to first order.
TEST(Catheter, WallVelocityIsTheRateOfItsDistance) {
  CatheterWall w(CatheterPath(arc_line(0), 0), schedule());
  auto distance = [&](const Vec3& x, Real t) {
    w.update(t);
    WallSample ws;
    EXPECT_TRUE(w.sample(x, t, ws));
    return ws.distance;
  };
  int in_flare = 0;
  for (const Real t : {0.5, 2.5}) {
    for (Real z = -1.95e-3; z < -1e-5; z += 0.1e-3) {  // off the flare's start (a kink in time)
      const Real d1 = distance(Vec3(0.3e-3, 0, z), t), d2 = distance(Vec3(0.31e-3, 0, z), t);
      const Vec3 x(0.3e-3 + d1 * 0.01e-3 / (d1 - d2), 0, z);  // on the wall at t
      const Real eps = 1e-6;
      const Real rate = (distance(x, t + eps) - distance(x, t - eps)) / (2 * eps);
      w.update(t);
      WallSample ws;
      ASSERT_TRUE(w.sample(x, t, ws));
      EXPECT_NEAR(ws.distance, 0, 1e-15);
      EXPECT_NEAR(ws.velocity.dot(ws.normal), -rate, 1e-6 * (1 + std::abs(rate))) << "t " << t << " z " << z;
      in_flare += t > 2 && z > -1e-3 && std::abs(rate) > 1e-4;
    }
  }
  EXPECT_GT(in_flare, 5);  // the flare's points were tested
}

// The normal is the wall surface's, the gradient of the distance (central differences in
// space, 1e-8 m, at points on the wall): in the flare it leans along the axis, so the
// cone pushes an expanding wire out of the tip, and the contact force k delta n is the
// gradient of its energy.  The wall's velocity there is the catheter's own (the
// withdrawal, no radial part after the crimp): a wire carried along with the catheter
// neither approaches the wall nor slips on it.  A radial normal (before session 22) has
// no axial part: it fails the first two assertions.
TEST(Catheter, FlareNormalIsTheGradientOfTheDistance) {
  CatheterWall w(CatheterPath(arc_line(0), 0), schedule());
  const Real t = 2.5;  // mid-withdrawal: tip at 0, flare over z in (-1, 0) mm
  w.update(t);
  auto distance = [&](const Vec3& x) {
    WallSample ws;
    EXPECT_TRUE(w.sample(x, t, ws));
    return ws.distance;
  };
  auto gradient = [&](const Vec3& x) {  // central differences, 1e-8 m
    const Real h = 1e-8;
    Vec3 grad;
    for (int k = 0; k < 3; ++k) {
      Vec3 e = Vec3::Zero();
      e[k] = h;
      grad[k] = (distance(x + e) - distance(x - e)) / (2 * h);
    }
    return grad;
  };
  Real largest_axial = 0;
  for (Real z = -1.95e-3; z < -0.04e-3; z += 0.1e-3) {  // off the flare's start (a kink in R'')
    const Real d1 = distance(Vec3(0.3e-3, 0, z)), d2 = distance(Vec3(0.31e-3, 0, z));
    const Vec3 x = Vec3(0.3e-3 + d1 * 0.01e-3 / (d1 - d2), 0, z);  // on the wall
    WallSample ws;
    ASSERT_TRUE(w.sample(x, t, ws));
    EXPECT_NEAR((ws.normal - gradient(x)).norm(), 0, 1e-6) << "z " << z;
    EXPECT_NEAR(ws.normal.norm(), 1, 1e-12);
    EXPECT_NEAR(ws.gradient_norm, 1, 1e-12);  // on the wall the distance is the surface's
    // a wire radius (50 um) off the wall, in the lumen, where a node in contact sits: the force
    // direction times gradient_norm is still the distance's gradient
    const Vec3 y = x + 50e-6 * ws.normal;
    WallSample wy;
    ASSERT_TRUE(w.sample(y, t, wy));
    EXPECT_NEAR((wy.gradient_norm * wy.normal - gradient(y)).norm(), 0, 1e-6) << "z " << z;
    largest_axial = std::max(largest_axial, ws.normal.z());
    EXPECT_NEAR((ws.velocity - Vec3(0, 0, w.tip_speed(t))).norm(), 0, 1e-12) << "z " << z;
  }
  // the steepest flare slope is 1.5 (2.5 - 0.35) / 1 = 3.2: n_z = 3.2 / sqrt(1 + 3.2^2)
  EXPECT_NEAR(largest_axial, 3.225 / std::sqrt(1 + 3.225 * 3.225), 0.01);
}

// count_touching: a point counts when its closest centerline point is at or behind the
// tip, it is not outside the tube, and it is within its radius of the wall (the wall
// contact acts on it), on the straight and the bent path.
TEST(Catheter, CountTouchingCountsThePointsInContactBehindTheTip) {
  for (Real kappa : {0.0, 50.0}) {
    const Centerline c = arc_line(kappa);
    CatheterWall w(CatheterPath(c, 0), schedule());
    w.update(2.5);  // tip at s = 0, crimped radius 0.35 mm, flare over s in [-1, 0] mm
    auto at = [&](Real s, Real rho) {  // the point at arc length s, rho off the centerline
      const auto p = c.project_near(Vec3(kappa > 0 ? (1 - std::cos(kappa * s)) / kappa : 0, 0,
                                         kappa > 0 ? std::sin(kappa * s) / kappa : s));
      const Vec3 t = c.tangent_on(p.s, p.segment), off = t.unitOrthogonal();
      return Vec3(p.point + rho * off);
    };
    const Real r = 20e-6;  // the wire radius
    // on the straight part 10 um inside the wall, 5 um into it; in the flare (u = 0.5:
    // R = 1.425 mm) 10 um inside its wall
    const std::vector<Vec3> touching = {at(-5e-3, 0.34e-3), at(-5e-3, 0.355e-3), at(-0.5e-3, 1.415e-3)};
    const std::vector<Vec3> free = {at(-5e-3, 0), at(-5e-3, 0.3e-3),            // in the lumen
                                    at(-0.5e-3, 0.5e-3),                         // in the flare's mouth
                                    at(1e-4, 0.34e-3), at(5e-3, 0.2e-3),         // beyond the tip
                                    at(-5e-3, 0.35e-3 + 0.1e-3),                 // outside the tube wall
                                    at(-8e-3, 2e-3)};                            // in the artery, expanded
    const std::vector<Real> rt(touching.size(), r), rf(free.size(), r);
    EXPECT_EQ(w.count_touching(touching, rt), 3) << kappa;
    EXPECT_EQ(w.count_touching(free, rf), 0) << kappa;
    std::vector<Vec3> all = touching;
    all.insert(all.end(), free.begin(), free.end());
    EXPECT_EQ(w.count_touching(all, std::vector<Real>(all.size(), r)), 3) << kappa;
    // a thicker wire reaches the wall from further in
    EXPECT_EQ(w.count_touching({at(-5e-3, 0.3e-3)}, {60e-6}), 1) << kappa;
    // the tip withdrawn behind every point: none
    w.update(3);
    EXPECT_EQ(w.count_touching(touching, rt), 0) << kappa;
  }
}

// procedure.hold_proximal_mm's grip: a spring and dashpot along the axis only, on the held
// nodes only, until the release time; its work is the trapezoidal rule over the accepted
// states (exact for the linear spring: -k d^2 / 2 after a quasi-static pull by d), and a
// checkpoint's state gives the same forces and work account.
TEST(ProximalHold, AxialSpringAndDashpotUntilRelease) {
  RodModel model;  // the grip reads only the state
  RodState s;
  s.resize(3);
  s.x = {Vec3(1e-3, 0, 0), Vec3(0, 1e-3, 0), Vec3(0, 0, 1e-3)};
  NodalForces out;
  out.reset(3);
  ProximalHold h;
  h.accumulate(model, s, 1e-6, out);  // nowhere before place()
  EXPECT_EQ(out.f, std::vector<Vec3>(3, Vec3::Zero()));
  const Vec3 a = Vec3(1, 2, 2) / 3;
  const Real k = 200, eta = 0.5, t_rel = 1.0;
  h.place({{0, s.x[0], k, eta}, {1, s.x[1], 2 * k, 0}}, 3 * a, t_rel);  // the axis is normalised
  ASSERT_EQ(h.held_count(), 2u);
  const Vec3 side = a.unitOrthogonal();
  s.time = 0.5;
  s.x[0] += 3e-6 * a + 40e-6 * side;  // axial 3 um, across 40 um
  s.v[0] = 0.01 * a + 2.0 * side;
  s.x[2] += 5e-6 * a;                 // not held
  out.reset(3);
  h.accumulate(model, s, 1e-6, out);
  const Real f0 = -(k * 3e-6 + eta * 0.01);
  EXPECT_NEAR((out.f[0] - f0 * a).norm(), 0, 1e-15);
  EXPECT_EQ(out.f[1], Vec3::Zero());
  EXPECT_EQ(out.f[2], Vec3::Zero());
  EXPECT_EQ(out.m, std::vector<Vec3>(3, Vec3::Zero()));
  EXPECT_NEAR(h.axial_force(), f0, 1e-15);
  // two-sided: a node pushed proximally is pulled back distally
  s.x[1] -= 2e-6 * a;
  out.reset(3);
  h.accumulate(model, s, 1e-6, out);
  EXPECT_NEAR((out.f[1] - 2 * k * 2e-6 * a).norm(), 0, 1e-15);
  EXPECT_NEAR(h.axial_force(), f0 + 2 * k * 2e-6, 1e-15);
  EXPECT_TRUE(h.holds(0.999));
  s.time = t_rel;  // released: no force at or after the release time
  out.reset(3);
  h.accumulate(model, s, 1e-6, out);
  EXPECT_EQ(out.f[0], Vec3::Zero());
  EXPECT_EQ(h.axial_force(), 0);
  EXPECT_FALSE(h.holds(t_rel));

  // a quasi-static pull of node 1 by d in 100 accepted steps: work -k1 d^2 / 2 exactly
  ProximalHold g;
  RodState r;
  r.resize(3);
  r.x = s.x;
  const Vec3 x1 = r.x[1];
  g.place({{1, x1, 2 * k, 0}}, a, t_rel);
  const Real d = 10e-6;
  std::vector<Real> saved;
  Real work_half = 0;
  for (int n = 0; n <= 100; ++n) {
    r.x[1] = x1 + (d * n / 100) * a;
    out.reset(3);
    g.accumulate(model, r, 1e-6, out);
    g.commit();
    if (n == 50) {
      g.save_state(saved);
      EnergyTally e;
      g.add_energies(e);
      work_half = e.external_work;
    }
  }
  EnergyTally e;
  g.add_energies(e);
  EXPECT_NEAR(e.external_work, -0.5 * 2 * k * d * d, 1e-6 * k * d * d);
  EXPECT_NEAR(work_half, -0.5 * 2 * k * (d / 2) * (d / 2), 1e-6 * k * d * d);
  // a rejected trial does not count
  r.x[1] = x1 + 2 * d * a;
  g.accumulate(model, r, 1e-6, out);
  EnergyTally e2;
  g.add_energies(e2);
  EXPECT_EQ(e2.external_work, e.external_work);

  // from the checkpoint at step 50 the same forces and the same work to the end
  ProximalHold c;
  c.load_state(saved);
  ASSERT_EQ(c.held_count(), 1u);
  EXPECT_EQ(c.release_time(), t_rel);
  for (int n = 51; n <= 100; ++n) {
    r.x[1] = x1 + (d * n / 100) * a;
    out.reset(3);
    c.accumulate(model, r, 1e-6, out);
    c.commit();
  }
  EnergyTally e3;
  c.add_energies(e3);
  EXPECT_EQ(e3.external_work, e.external_work);
  saved.pop_back();
  EXPECT_THROW(c.load_state(saved), InputError);
}
