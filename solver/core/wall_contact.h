// Node-wall contact (paper section 2.1.2): every wire node against every wall of the
// scene (artery SDF, catheter tube, analytic planes/cylinders), each wall with its own
// ContactParams.  The force acts on the node (translational DOF only).
//
//   per node i, wall w:  d = wall.sample(x_i, t),  delta = r_i - d
//   if delta > 0:  n = wall normal, v_rel = v_i - v_wall  ->  contact_force (contact_law.h)
//   k_n = params.k_n, or stiffness_fraction * mean(EA/l_e) of the elements at node i;
//   m_eff = node mass (the wall is rigid).
//
// History: one tangential spring per (node, wall) with friction (mu_stick > 0); a wall
// without friction keeps no spring at all.  The spring is staged by accumulate() and
// made permanent by commit(); it is reset when the node leaves the wall (its stored
// energy is booked as friction dissipation).
// Energies: contact = sum 1/2 k_n delta^2 + 1/2 k_t |xi|^2; damping and friction
// dissipation by the trapezoidal rule over each step (trapezoid_dissipation in
// contact_law.h, from the node's committed dashpot and tangential forces); external_work
// += 1/2 (F_n + F_n+1) . v_wall dt (moving walls), likewise.
// Quiet nodes: a wall that keeps per-node bounds (the SDF; the catheter for the nodes it
// has released) gives a ball around a node's last sampled point inside which the node
// cannot touch it (Wall::quiet_ball); while the node stays inside, its query is skipped
// and it is treated as free (bitwise the same: the wall would report a distance > the
// node's radius, or not act).  The balls are dropped when the wall's quiet_epoch()
// changes.
// Threads: OpenMP over nodes, each node owns its slot; sums are gathered in node order,
// so results do not depend on the thread count.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/contact_law.h"
#include "core/force_term.h"
#include "core/wall.h"

namespace braid {

/// Per node, EA / l_e averaged over the node's elements [N/m] (0 for a node without one):
/// the scale of a wall contact's default normal stiffness (stiffness_fraction x this).
std::vector<Real> node_axial_stiffness(const RodModel& model);

class WallContact : public ForceTerm {
 public:
  /// The model fixes the node count, masses, radii and default stiffnesses (copied here:
  /// build the term after any mass scaling).
  explicit WallContact(const RodModel& model);

  /// Add a wall with its parameters (validated); returns its index.
  int add_wall(std::shared_ptr<const Wall> wall, const ContactParams& params, std::string label = "wall");
  int num_walls() const { return static_cast<int>(walls_.size()); }

  std::string name() const override { return "wall contact"; }
  void accumulate(const RodModel& model, const RodState& s, Real dt, NodalForces& out) override;
  void commit() override;
  void add_energies(EnergyTally& tally) const override;
  void save_state(std::vector<Real>& out) const override;
  void load_state(const std::vector<Real>& in) override;

  // Diagnostics of the last accumulate() (staged, i.e. the trial step).
  int active_contacts(int wall) const;                 ///< nodes in contact with the wall
  Real total_normal_force(int wall) const { return walls_.at(wall).fn_sum_staged; }  ///< sum of f_n [N]
  const std::vector<Real>& normal_forces(int wall) const { return walls_.at(wall).fn_staged; }  ///< f_n per node [N]
  const std::vector<Vec3>& tangential_spring(int wall) const;  ///< committed xi per node (empty without friction)
  Real node_stiffness(int node, int wall) const;       ///< k_n used at the node [N/m]
  /// Nodes of the last accumulate() whose query of the wall was skipped (quiet balls).
  int quiet_nodes(int wall) const { return walls_.at(wall).quiet_staged; }
  /// Skip the queries of nodes inside their quiet ball (default); off for the baseline of
  /// tests and benchmarks.
  void skip_quiet_nodes(bool on) { skip_quiet_ = on; }

 private:
  struct Entry {
    std::shared_ptr<const Wall> wall;
    ContactParams params;
    std::string label;
    Real zeta = 0;
    std::vector<Real> k_n;                 // per node [N/m]
    std::vector<Vec3> xi, xi_staged;       // per node, friction only
    std::vector<Real> fn_staged;           // per node [N]
    // Per node, committed and staged: the dashpot's part of f_n, the tangential force and
    // the total force at the end of the step, for the trapezoidal dissipation and wall work.
    std::vector<Real> fd, fd_staged;       // [N]
    std::vector<Vec3> ft, ft_staged;       // [N] (friction only)
    std::vector<Vec3> f, f_staged;         // [N]
    Real fn_sum_staged = 0;                // their sum (over the node blocks, accumulate()) [N]
    // Per node, flags: where the staged records (kDirtyStaged: xi, fd, f, ft), fn_staged
    // (kDirtyFn) and the committed records (kDirtyCommitted) may be nonzero; clear where
    // they are 0.  A free node's records are then not rewritten (most nodes are free, and
    // six zeroed records a node and step were most of the term's work).  commit() swaps
    // the staged and committed flags with the lists; all set after load_state().
    std::vector<unsigned char> dirty;
    // Per node, where the wall has quiet balls: the ball's centre and squared radius [m^2]
    // (0: none yet).  A ball holds while the wall's quiet_epoch() is quiet_epoch.
    std::vector<Vec3> quiet_c;
    std::vector<Real> quiet_r2;
    unsigned long quiet_epoch = 0;
    int quiet_staged = 0;                  // nodes skipped in the last accumulate()
    // Cumulative (committed) and staged step increments [J].
    Real damping = 0, friction = 0, external = 0, elastic = 0;
    Real d_damping = 0, d_friction = 0, d_external = 0, elastic_staged = 0;
    // After accumulate() every node's staged records are this step's (free nodes' are 0:
    // written, or 0 already), so commit() swaps the two lists instead of copying them;
    // `staged` makes a second commit() without an accumulate() a no-op.
    bool staged = false;
  };
  static constexpr unsigned char kDirtyStaged = 1, kDirtyFn = 2, kDirtyCommitted = 4;
  int n_ = 0;
  std::vector<Real> default_k_;  // stiffness_fraction = 1 version: mean EA/l_e per node [N/m]
  std::vector<Real> mass_, radius_;
  std::vector<Entry> walls_;
  bool skip_quiet_ = true;
  // One block's sums in accumulate(): energies [J], normal force [N], quiet nodes.
  struct Sums {
    Real elastic = 0, damping = 0, friction = 0, external = 0, fn = 0;
    int quiet = 0;
  };
  std::vector<Sums> block_sums_;
};

}  // namespace braid
