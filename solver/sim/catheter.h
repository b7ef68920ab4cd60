// The catheter of the deployment procedure (SPEC.md "Procedure", paper Fig. 3): a rigid
// tube around a centerline, seen by the wire nodes from inside.
//
//        proximal                                   s_tip - L_f   s_tip      distal
//   ======================================================\_______  |
//   r(t) (crimp: r0 -> r1)                        flare  r -> r_open |  no wall beyond
//   ======================================================/-------  |
//
// Shape at time t (set by update(t) before the node queries of a force evaluation):
//  * centerline: CatheterPath::at(bend(t)), straight at bend 0, the artery at bend 1;
//  * radius r(t) along s <= s_tip - L_f; over the last L_f before the tip it opens
//    smoothly (C1 smoothstep) to r_open, so a wire leaving the tip is released gradually,
//    without the impulse of a step change; beyond s_tip the catheter does not act;
//  * a node more than `outside_tolerance` outside the tube wall (distance < -tol) is taken
//    to be outside the catheter (its outer side), and is not pulled in.
// Released nodes (sample_node only): once the shape is final (after the bend) and the tip
// only moves proximally, a node whose closest centerline point lies beyond the tip keeps a
// bound.  With a = its distance to the centerline up to the tip and b = its distance to
// the centerline (both 1-Lipschitz in x; a only grows as the tip withdraws), the closest
// point stays beyond the tip while the node is within (a - b)/2 of where the bound was
// made, so the catheter does not act there and the query returns false at once.  The
// answer is the one the projection would give (docs/performance.md section 10).  The
// bounds are also quiet balls (Wall::quiet_ball), which the wall contact tests itself
// without a query; their epoch changes on reset(), when the shape stops or starts being
// final and when the tip moves distally (a rejected step's retry at an earlier time).
// Free nodes inside (crimp and bend): an epoch also keeps the radius r_E and the path
// P_E of its start, and ends (update) as soon as the wall has moved in by more than
// inside_slack since: (r_E - r(t)) + D(t) > inside_slack, D = the largest distance of a
// path point from its place in P_E.  Within the epoch the wall's distance from a point x,
// r(t) - rho_t(x) (off the flare, the projection on the polyline's interior), is at least
// (r_E - rho_t0(x0)) - inside_slack - D(t0) - |x - x0| for a sample at x0, t0 of the
// epoch (r(t) >= r_E - slack + D(t), and the polylines at t and t0 are within D(t) +
// D(t0) of each other), so a node sampled free with distance d0 > reach at t0 stays out of
// reach within |x - x0| < d0 - reach + (r_E - r(t0)) - inside_slack - D(t0): its ball,
// taken only 1 mm or more off the flare and the path's ends and at most 0.2 mm wide.
// Wall velocity: radial rate dr/dt during crimp, the axial pull-back speed during
// deployment (the catheter material slides proximally), and the motion of the centerline
// during bending (backward difference of the path over 1/1000 of the bend duration).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/catheter_path.h"
#include "core/force_term.h"
#include "core/wall.h"

namespace braid {

/// Time schedule of the three phases (all times [s], lengths [m]).
struct CatheterSchedule {
  Real crimp_end = 0;      ///< crimp runs over [0, crimp_end]
  Real bend_end = 0;       ///< bend over [crimp_end, bend_end]
  Real deploy_end = 0;     ///< deploy over [bend_end, deploy_end]
  Real r_initial = 2.5e-3; ///< inner radius before crimping
  Real r_crimped = 0.35e-3;///< inner radius after crimping
  Real r_open = 2.5e-3;    ///< radius the flare opens to at the tip
  Real flare = 1e-3;       ///< flare length L_f
  Real tip_start = 0;      ///< s of the tip during crimp and bend and at deployment start
  Real tip_end = 0;        ///< s of the tip at the end of deployment
};

/// C1 ramp 0 -> 1 over u in [0, 1] (3u^2 - 2u^3), clamped.
Real smoothstep(Real u);

class CatheterWall : public Wall {
 public:
  CatheterWall(const CatheterPath& path, const CatheterSchedule& schedule);

  /// Set the shape for time t (not thread-safe; call before the parallel node queries).
  void update(Real t);
  bool sample(const Vec3& x, Real t, WallSample& out) const override;
  /// sample() with the node's previous centerline segment as the search start
  /// (Centerline::project_from): O(1) per node instead of a scan of the path; normal and
  /// velocity only within `reach` of the wall.
  bool sample_node(int node, const Vec3& x, Real t, Real reach, WallSample& out) const override;
  void bind_nodes(int num_nodes) const override {
    hint_.assign(num_nodes, -1);
    release_.assign(num_nodes, ReleaseBound{});
  }
  /// Number of nodes bound for hinted queries (0: every sample_node call scans the path).
  int bound_nodes() const { return static_cast<int>(hint_.size()); }
  /// Replace path and schedule (the deployment's switch to the withdrawal range after the
  /// bend, or a restart), keeping the node binding: a plain assignment of a new wall would
  /// drop it and send every later query through the path scan (6x dearer per node).
  void reset(const CatheterPath& path, const CatheterSchedule& schedule);

  Real radius(Real t) const;      ///< r(t) of the straight part [m]
  Real bend(Real t) const;        ///< bend fraction in [0, 1]
  Real tip(Real t) const;         ///< s of the tip [m]
  Real tip_speed(Real t) const;   ///< ds_tip/dt [m/s]
  const Centerline& centerline() const { return current_; }
  const CatheterSchedule& schedule() const { return sched_; }
  Real outside_tolerance = 40e-6; ///< [m]
  /// Number of bound nodes that hold a release bound now (see the file comment; the free
  /// nodes' balls inside are not counted).
  int released_bounds() const;
  /// Number of the points x (wire nodes of radius `radius`) the catheter touches at the
  /// current time: their closest centerline point is at or behind the tip, they are not
  /// outside the tube, and their distance to its wall is below their radius, so that the
  /// wall contact acts on them.  At the end of the withdrawal a clean deployment has none;
  /// more mean the catheter still holds part of the stent (carried along with it).
  int count_touching(const std::vector<Vec3>& x, const std::vector<Real>& radius) const;
  /// Switch the release bounds off (for the benchmark's baseline); on by default.
  void set_release_bounds(bool on) {
    use_release_ = on;
    ++epoch_;
  }
  /// Switch the free nodes' balls of the crimp and the bend off (tests); on by default.
  void set_inside_balls(bool on) {
    use_inside_ = on;
    ++epoch_;
  }
  /// How far the wall may move in within an epoch of the inside balls [m].
  Real inside_slack = 5e-6;
  /// Quiet balls: the release bounds while the shape is final, the free nodes' balls
  /// before (see the file comment); kNoQuietBalls where the kind in use is switched off.
  bool has_quiet_balls() const override { return true; }
  bool quiet_ball(int node, Real reach, Vec3& center, Real& radius2) const override;
  unsigned long quiet_epoch() const override {
    return (final_shape_ ? use_release_ : use_inside_) ? epoch_ : kNoQuietBalls;
  }

 private:
  struct Profile {
    Real radius = 0;        ///< R(s) [m], flare included
    Real slope = 0;         ///< dR/ds [1]
    Real curvature = 0;     ///< d2R/ds2 [1/m]
    Real shrink_share = 1;  ///< dR/dr: the share of r'(t) the wall moves with here [1]
  };
  // inline: defined (and used) in catheter.cpp only
  inline Profile profile_at(Real s) const;  ///< at the current time
  inline bool sample_at(const Vec3& x, const Centerline::Projection& p, Real reach, WallSample& out) const;
  mutable std::vector<int> hint_; ///< per node: segment of its last projection (-1: none)
  struct ReleaseBound {
    Vec3 x0 = Vec3::Zero();  ///< node position when the bound was made [m]
    Real rho2 = -1;          ///< squared radius around x0 it holds in [m^2]; <= 0: none
    Real tip0 = 0;           ///< tip coordinate then: it holds while the tip is <= tip0 [m]
    bool inside = false;     ///< a free node's ball inside the tube (crimp, bend), not a release bound
  };
  /// Whether rb is a release bound that holds now (the shape final, the bounds on, the
  /// tip at or proximal of where it was made); the point must still lie inside it.
  bool release_holds(const ReleaseBound& rb) const {
    return final_shape_ && use_release_ && !rb.inside && rb.rho2 > 0 && tip_ <= rb.tip0;
  }
  mutable std::vector<ReleaseBound> release_;  ///< per bound node
  bool final_shape_ = false;  ///< path at bend 1 and the tip withdrawing only (t >= bend_end)
  bool use_release_ = true;
  bool use_inside_ = true;
  unsigned long epoch_ = 0;   ///< quiet balls' epoch (see the file comment)
  Real r_epoch_ = 0;          ///< r_E: the radius at the epoch's start [m]
  std::vector<Vec3> path_epoch_;  ///< P_E: the path's points then
  Real moved_ = 0;            ///< D(t): the largest distance of a path point from P_E [m]
  CatheterPath path_;
  CatheterSchedule sched_;
  Centerline current_, previous_;
  Real t_ = -1, path_dt_ = 1, r_ = 0, r_rate_ = 0, tip_ = 0, tip_rate_ = 0;
  bool moving_path_ = false;
};

/// The pusher of the delivery system (a choice, not in the paper: `procedure.pusher`): a
/// disc across the catheter lumen, fixed in the lab frame, behind the stent's proximal
/// end.  While the catheter is pulled back it stops the catheter's friction from dragging
/// the stent proximally, as the held delivery wire of a real system does.
///
///     proximal   |  stent ->       free side: distance = (x - centre) . axis
///   -------------|-----------
///     pusher     |  axis (distal)  acts within `radius` of the axis line and less than
///   -------------|-----------      `depth` behind the face; nowhere before place()
///
/// Wall velocity 0 (the pusher is held).  Every query is O(1).
class PusherWall : public Wall {
 public:
  /// Put the face at `centre` [m] with the unit normal `axis` (towards the stent).
  void place(const Vec3& centre, const Vec3& axis, Real radius, Real depth);
  bool sample(const Vec3& x, Real t, WallSample& out) const override;

 private:
  bool placed_ = false;
  Vec3 c_ = Vec3::Zero(), a_ = Vec3::UnitZ();
  Real radius_ = 0, depth_ = 0;
};

/// The delivery wire's grip on the stent's proximal end (a choice, not in the paper:
/// `procedure.hold_proximal_mm`).  A clinical delivery system holds the stent's proximal
/// end until the sheath has passed it; without the grip the pusher (above) stops only a
/// proximal motion, and the stent the flared tip pushes out slides distally as far as
/// friction lets it, by an amount that grows as the inertia falls (docs/performance.md
/// §34.4).  The nodes within the held length of the proximal end when the deployment
/// starts are held axially, each by a spring and dashpot along the fixed unit axis a
/// (the path's tangent at the proximal end, distal), anchored where the node was:
///
///     f_i = -(k_i (x_i - x0_i) . a + eta_i v_i . a) a      for t < release_time,
///
/// free across the axis (the catheter holds the radius) and in rotation, and released,
/// all at once, when the tip passes the stent's proximal end (100 % deployed).
/// k_i and eta_i are the pusher's contact law's normal spring and dashpot (contact.pusher:
/// k_n, or stiffness_fraction x EA/l_e, and restitution).  The grip is an external agent:
/// its work on the stent (trapezoidal over accepted steps, as NodalLoads) is external work.
class ProximalHold : public ForceTerm {
 public:
  struct Node {
    int index = 0;
    Vec3 x0 = Vec3::Zero();  ///< anchor [m]
    Real k = 0;              ///< [N/m]
    Real eta = 0;            ///< [N s/m]
  };
  std::string name() const override { return "holder"; }
  /// Hold `nodes` along the unit `axis` until `release_time` [s].
  void place(std::vector<Node> nodes, const Vec3& axis, Real release_time);
  size_t held_count() const { return nodes_.size(); }
  Real release_time() const { return release_; }
  /// True while the grip acts at time t.
  bool holds(Real t) const { return placed_ && t < release_; }
  void accumulate(const RodModel& model, const RodState& s, Real dt, NodalForces& out) override;
  void commit() override;
  void add_energies(EnergyTally& tally) const override { tally.external_work += work_; }
  void save_state(std::vector<Real>& out) const override;
  void load_state(const std::vector<Real>& in) override;
  /// The axial force on the stent of the last evaluation, sum of f_i . a [N] (distal > 0).
  Real axial_force() const { return trial_force_; }

 private:
  bool placed_ = false;
  std::vector<Node> nodes_;
  Vec3 a_ = Vec3::UnitZ();
  Real release_ = 0;
  // work account: the committed and the trial state of each held node (position, force)
  std::vector<Vec3> x_c_, f_c_, x_t_, f_t_;
  Real work_ = 0, trial_work_ = 0, trial_force_ = 0;
  bool started_ = false, trial_started_ = false;
};

}  // namespace braid
