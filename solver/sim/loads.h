// Boundary conditions of rod scenes: prescribed nodal motion (clamps, drivers) and
// external loads (nodal forces/moments, gravity) as ForceTerms.
//
// All loads keep their own external-work account (trapezoidal rule over accepted steps),
// reported as EnergyTally::external_work, so the energy balance
//   strain + kinetic + damping_dissipated - external_work = const
// can be checked.
#pragma once

#include <vector>

#include "core/force_term.h"
#include "core/integrator.h"

namespace braid {

/// Ramp factor r(t): 0 for t <= t0, 1 for t >= t1, linear in between (t1 <= t0: a step at t0).
struct Ramp {
  Real t0 = 0;  ///< [s]
  Real t1 = 0;  ///< [s]
  Real value(Real t) const;
  Real rate(Real t) const;  ///< dr/dt [1/s]
};

/// A node whose translation and/or rotation is prescribed:
///   x(t) = x0 + r(t) displacement,  q(t) = exp(r(t) rotation) q0  (rotation about the node)
struct NodeDriver {
  int node = 0;
  bool translation = true;              ///< prescribe x (else free)
  bool rotation_fixed = true;           ///< prescribe q (else free)
  Vec3 displacement = Vec3::Zero();     ///< [m]
  Vec3 rotation = Vec3::Zero();         ///< spatial rotation vector [rad]
  Ramp ramp;
};

class PrescribedMotion : public Kinematics {
 public:
  /// x0, q0 are taken from `initial`.
  PrescribedMotion(const RodState& initial, std::vector<NodeDriver> drivers);
  const std::vector<int>& translated_nodes() const override { return translated_; }
  const std::vector<int>& rotated_nodes() const override { return rotated_; }
  void apply(Real t, RodState& s) const override;

 private:
  std::vector<NodeDriver> drivers_;
  std::vector<Vec3> x0_;
  std::vector<Quat> q0_;
  std::vector<int> translated_, rotated_;
};

/// A force [N] and moment [N m] on one node, scaled by ramp(t).  Fixed direction, or
/// follower: the vectors are given in the node's initial triad and turn with the node.
struct NodalLoad {
  int node = 0;
  Vec3 force = Vec3::Zero();
  Vec3 moment = Vec3::Zero();
  bool follower = false;
  Ramp ramp;
};

class NodalLoads : public ForceTerm {
 public:
  NodalLoads(const RodState& initial, std::vector<NodalLoad> loads);
  std::string name() const override { return "nodal loads"; }
  void accumulate(const RodModel& model, const RodState& s, Real dt, NodalForces& out) override;
  void commit() override;
  void add_energies(EnergyTally& tally) const override { tally.external_work += work_; }
  void save_state(std::vector<Real>& out) const override;
  void load_state(const std::vector<Real>& in) override;

 private:
  struct Snapshot {
    Vec3 x, f, m;
    Quat q;
  };
  std::vector<NodalLoad> loads_;
  std::vector<Quat> q0_;
  std::vector<Snapshot> committed_, trial_;
  Real work_ = 0, trial_work_ = 0;
  bool started_ = false, trial_started_ = false;
};

/// Gravity f = m g on every node (uses the lumped, possibly mass-scaled, masses).  Its
/// external work is exact: sum m g . (x - x_initial).
class Gravity : public ForceTerm {
 public:
  Gravity(const RodState& initial, const Vec3& g) : g_(g), x0_(initial.x) {}
  std::string name() const override { return "gravity"; }
  void accumulate(const RodModel& model, const RodState& s, Real dt, NodalForces& out) override;
  void commit() override { work_ = trial_work_; }
  void add_energies(EnergyTally& tally) const override { tally.external_work += work_; }
  void save_state(std::vector<Real>& out) const override { out = {work_}; }
  void load_state(const std::vector<Real>& in) override { work_ = trial_work_ = in.at(0); }

 private:
  Vec3 g_;
  std::vector<Vec3> x0_;
  Real work_ = 0, trial_work_ = 0;
};

}  // namespace braid
