// Explicit time integration of  M U'' + psi M U' + F_int(U) = F_ext(U, U')  (paper eq. 9)
// for the rod model: lumped translational mass, isotropic (sphere) rotational inertia,
// Rayleigh mass damping, rotations updated on SO(3).
//
// One step of size h from (x, q, v, w, a, alpha) (predictor-corrector = velocity Verlet,
// Newmark beta = 0, gamma = 1/2, with the damping term treated implicitly):
//
//   predictor   x' = x + h v + h^2/2 a          q' = exp(h w + h^2/2 alpha) q
//               v* = v + h/2 a                  w* = w + h/2 alpha  (seen by force terms:
//               the central difference's half-step velocity, v* h = x' - x; v + h a,
//               w + h alpha with term_velocity = kPredictor, the default before session 19)
//   forces      F' = F_int(x', q') + sum_terms F(x', q', v*, w*)     (kinematics applied)
//   corrector   v' = (v + h/2 (a + F'/m)) / (1 + psi h / 2),   a' = F'/m - psi v'
//               (same for w', alpha' with J and the moments)
//   error       e = h^2/6 |a' - a|  per node  (Zienkiewicz & Xie 1991 for beta = 0),
//               eta = max_i max(e_x,i / l_i, e_theta,i) / tolerance,  l_i = node's element length
//   adaptive    eta <= 1: accept, h <- min(h * min(growth_max, safety eta^(-1/3)), cap)
//               eta  > 1: reject (terms not committed), h <- h * max(0.2, safety eta^(-1/3))
//   cap         stability_factor * 2 / omega_max, omega_max^2 from a Gershgorin bound of the
//               lumped-mass-normalised linear element stiffness (axial, bending, torsion).
//               Not in the cap: a force damping a mode of frequency omega at the rate
//               d = c/m through v* needs h^2 omega^2 / 4 + h d <= 1 (docs/model_rods.md §5).
//
// The inertia is isotropic (J I), so the gyroscopic term w x (J w) of Euler's equations
// vanishes identically and spatial angular momentum J w obeys J w' = m exactly: the
// rotational update above needs no correction term.
//
// Prescribed (clamped/driven) DOFs are set by Kinematics at every trial state and are
// excluded from the dynamics, from the kinetic energy and from the damping; the support
// reactions do external work  -1/2 (F_n + F_n+1) . dx  (and moments . dtheta).
//
// Threading: internal_forces() (deterministic), the force terms, and the node loops here
// from kParallelNodes nodes on, over the node blocks of node_partition.h (the partition
// the internal forces and the contacts follow too).  Every sum over nodes runs over those
// fixed blocks and then the blocks in order, so runs are bitwise reproducible for any
// thread count when the terms are.
#pragma once

#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/energy.h"
#include "core/force_term.h"
#include "core/internal_forces.h"
#include "core/node_partition.h"
#include "core/rod_model.h"

namespace braid {

struct IntegratorSettings {
  enum class Mode { kAdaptive, kFixed };
  Mode mode = Mode::kAdaptive;
  Real dt = 1e-8;            ///< initial (adaptive) or constant (fixed) step [s]
  Real dt_min = 1e-14;       ///< step floor; going below it is an InstabilityError [s]
  Real dt_max = 1e-3;        ///< user cap [s]
  Real tolerance = 1e-3;     ///< adaptive: local error tolerance, relative (dimensionless)
  Real safety = 0.9;         ///< adaptive: factor on the optimal new step
  Real growth_max = 1.5;     ///< adaptive: largest step growth per accepted step
  Real stability_factor = 0.8;  ///< cap dt <= factor * element stability bound
  Real psi = 100.0;          ///< Rayleigh mass damping C = psi M [1/s]
  bool allow_unstable = false;  ///< fixed mode: do not cap at the stability bound
  /// The velocity the force terms see at the trial state: v + theta h a with theta = 1/2
  /// (kMidpoint, the default: the half-step velocity of the central difference, whose
  /// damping limit is h^2 omega^2 / 4 + h d / 2 <= 1, and with which a friction spring's
  /// increment v_t h is the tangential displacement of the step) or 1 (kPredictor: the
  /// first-order estimate of the new velocity, limit h^2 omega^2 / 4 + h d <= 1; the
  /// default before session 19, whose stacked contact dashpots in the squeezed braid
  /// broke that limit: docs/model_rods.md §5, docs/performance.md §21).
  enum class TermVelocity { kPredictor, kMidpoint };
  TermVelocity term_velocity = TermVelocity::kMidpoint;
  /// Which masses psi multiplies when the scene scales the masses by a factor a (the
  /// integrator itself applies `psi` to the masses it is given; the scenes, which know a,
  /// pass it psi_for(a)):
  ///  kScaled (default): C = psi M_scaled, i.e. psi a on the real masses: the damping
  ///    force grows with the mass scaling;
  ///  kReal: C = psi M_real, the paper's damping (psi / a on the scaled masses);
  ///  kModal: every mode keeps its real-mass damping ratio psi / (2 omega), omega ~ a^-1/2
  ///    (psi / sqrt(a) on the scaled masses).
  /// docs/performance.md §25.
  enum class DampingMass { kScaled, kReal, kModal };
  DampingMass damping_mass = DampingMass::kScaled;
  /// psi to apply to masses scaled by `mass_scaling` [1/s].
  Real psi_for(Real mass_scaling) const {
    switch (damping_mass) {
      case DampingMass::kReal: return psi / mass_scaling;
      case DampingMass::kModal: return psi / std::sqrt(mass_scaling);
      default: return psi;
    }
  }
  /// These settings for an integrator of masses scaled by `mass_scaling`: psi_for() as
  /// psi, on the masses it is given (kScaled).
  IntegratorSettings for_mass_scaling(Real mass_scaling) const {
    IntegratorSettings c = *this;
    c.psi = psi_for(mass_scaling);
    c.damping_mass = DampingMass::kScaled;
    return c;
  }
};

/// Prescribed motion of some nodes (clamps, drivers).  After every step the integrator
/// calls apply(); the listed DOFs are then excluded from the dynamics.
class Kinematics {
 public:
  virtual ~Kinematics() = default;
  /// Nodes whose translation (resp. rotation) is prescribed.
  virtual const std::vector<int>& translated_nodes() const = 0;
  virtual const std::vector<int>& rotated_nodes() const = 0;
  /// Set x, v (resp. q, w) of the prescribed nodes at time t.
  virtual void apply(Real t, RodState& s) const = 0;
};

/// Quasi-static mode: damped dynamics until the residual (elastic + external) force and
/// moment on every free node are below the tolerances.
struct RelaxSettings {
  Real force_tolerance = 0;    ///< max |f| over free nodes [N]
  Real moment_tolerance = 0;   ///< max |m| over free nodes [N m]
  Real max_time = std::numeric_limits<Real>::infinity();  ///< give up after this much simulated time [s]
  long max_steps = 10000000;   ///< give up after this many steps
};

/// Where the energy balance of a run goes wrong (set_energy_audit): the residual of the
/// balance  d(stored) + dissipated - external work = 0  split by who keeps the books.
/// Every force source's work on the rods is summed with the trapezoidal rule
///   W = sum_i 1/2 (F_i,n + F_i,n+1) . dx_i  (+ moments . dtheta_i),  dx = x_n+1 - x_n,
/// and each source's residual compares its own energy ledger with that work:
///   force term k   R_k   = d(stored_k) + d(dissipated_k) - d(external_k) + W_k
///                        (its add_energies(): contact springs, dashpots, friction,
///                        moving-wall or load work);
///   elastic forces R_int = d(strain energy) + W_int;
///   dynamics       R_dyn = d(kinetic) + d(Rayleigh dissipation) - W_free
///                        (the work of all forces on the free DOFs against the kinetic
///                        energy they produced: the integrator's own discretisation).
/// The parts add up to the global residual of energies() (up to rounding), and the
/// prescribed DOFs' work is the support work by construction.  For a conservative,
/// smooth force each part is a quadrature error, O(h^2) over a fixed time; a part that
/// does not shrink with h is a ledger that does not match its forces.
struct EnergyAuditTerm {
  std::string name;   ///< the term's name() (or the label it was added with)
  Real work = 0;      ///< W_k since the audit started [J]
  Real residual = 0;  ///< R_k [J]
  /// Of R_k, what the term says its own non-conservative forces put in (EnergyTally::
  /// nonconservative_work: the wire-wire contact rules; 0 for the other terms) [J].
  /// R_k - this is the part a smaller step should shrink.
  Real nonconservative_work = 0;
};
struct EnergyAudit {
  std::vector<EnergyAuditTerm> terms;  ///< in the order the terms were added
  Real internal_work = 0;              ///< W_int [J]
  Real internal_residual = 0;          ///< R_int [J]
  Real dynamics_residual = 0;          ///< R_dyn [J]
  long steps = 0;                      ///< accepted steps since the audit started
  Real total() const;                  ///< the sum of every part's residual [J]
  /// "residual by source [J]: <term> R (work W[, non-conservative Wn]); ...; elastic R (work
  /// W); dynamics R; total R", for the logs.
  std::string describe() const;
  /// The output attributes: energy_audit_<term>_residual / _work / _nonconservative_work per term,
  /// energy_audit_elastic_residual, energy_audit_dynamics_residual, energy_audit_steps
  /// (braid-post reads them into summary.json).
  std::map<std::string, double> attributes() const;
};

struct RelaxResult {
  bool converged = false;
  long steps = 0;
  Real force_residual = 0;   ///< [N]
  Real moment_residual = 0;  ///< [N m]
};

class Integrator {
 public:
  /// The model must outlive the integrator; `state` is advanced in place (its vectors
  /// are swapped with internal buffers on every accepted step: do not cache .data()).
  Integrator(const RodModel& model, RodState& state, const IntegratorSettings& settings = {});

  /// Force terms (not owned) and the prescribed motion (not owned, may be null); the
  /// label names the term in energy_audit() ("" = its name()).
  void add_term(ForceTerm* term, std::string label = "");
  void set_kinematics(const Kinematics* kinematics);

  /// Evaluate the forces at the current state, the stability bound and the initial
  /// accelerations.  step() calls it on first use; call it earlier to query energies(),
  /// forces() or stable_dt() before stepping.  Add terms and kinematics first.
  void initialize();
  /// One accepted step, at most `dt_limit` long; returns its size [s].
  Real step(Real dt_limit = std::numeric_limits<Real>::infinity());
  /// Steps until state.time == t_end (the last step is shortened to land on it).
  void advance_to(Real t_end);
  /// Damped dynamics to equilibrium (see RelaxSettings).
  RelaxResult relax(const RelaxSettings& settings);

  /// Energies at the current state: strain split, kinetic, damping dissipation, support
  /// work, plus every term's add_energies().
  EnergyTally energies() const;
  /// Keep the energy audit (EnergyAudit) from the current state on: each force term's
  /// forces are then kept apart (one more nodal force array per term and state, and a
  /// pass over the nodes per accepted step); off by default, and then free.  Turning it
  /// on again restarts it; after load_state() it restarts at the first accepted step.
  void set_energy_audit(bool on);
  bool energy_audit_on() const { return audit_on_; }
  /// The audit since it started (std::logic_error when it is off).
  EnergyAudit energy_audit() const;
  /// Per-element energies and total nodal forces (internal + terms) at the current state.
  const ElementEnergies& element_energies() const { return element_energies_; }
  const NodalForces& forces() const { return force_; }
  /// Largest |f| and |m| over free nodes at the current state.
  void residual(Real& force, Real& moment) const;

  /// Blocks of nodes without prescribed DOFs run the predictor and corrector as loops over
  /// the vector components (on, the default) or node by node (off): the same operations,
  /// bitwise the same results; off is the baseline of tests and benchmarks.
  void set_component_loops(bool on);

  Real stable_dt() const { return dt_stable_; }  ///< element stability bound (unfactored) [s]
  Real next_dt() const { return dt_; }           ///< the next trial step [s]
  long steps() const { return steps_; }
  long rejected_steps() const { return rejected_; }
  const IntegratorSettings& settings() const { return settings_; }
  void set_settings(const IntegratorSettings& s);

  /// Full dynamic state, tallies and term histories, for bitwise checkpoint-restart.
  void save_state(std::vector<Real>& out) const;
  void load_state(const std::vector<Real>& in);

 private:
  /// Forces at state s; with `check`, a non-finite force or moment throws (the step
  /// checks them in its corrector pass instead, one parallel region fewer).
  /// With `per_term` (the audit), each term's forces also go to its own array.
  void evaluate(RodState& s, Real dt, NodalForces& out, ElementEnergies& energies, bool check = true,
                std::vector<NodalForces>* per_term = nullptr);
  /// The audit's work sums of an accepted step from state_ to trial_ of size h (before
  /// the swap); nothing while the committed per-term forces are not known.
  void audit_step(Real h);
  /// (Re)start the audit at the current state: its ledgers, zero work, zero steps.
  void audit_restart();
  /// The audit's ledgers at the current state: per term, then strain, kinetic, Rayleigh.
  void audit_ledgers(std::vector<Real>& out) const;
  void check_forces(const NodalForces& out, Real time) const;
  [[noreturn]] void throw_force_error(const NodalForces& out, int node, Real time) const;
  Real cap() const;
  /// fm = M^-1 (f - B^T mu c) on the translational DOFs with the model's stretch inertia
  /// (c: the centripetal stretch acceleration; zero for prescribed nodes), at the chords
  /// and velocities of s; fills stretch_t_ with those chords.
  void solve_stretch_inertia(const RodState& s, const std::vector<Vec3>& f, std::vector<Vec3>& fm);
  /// 1/2 sum mu_e (t_e . dv_e)^2 at s [J].
  Real stretch_kinetic(const RodState& s) const;

  const RodModel& model_;
  RodState& state_;
  IntegratorSettings settings_;
  std::vector<ForceTerm*> terms_;
  std::vector<std::string> labels_;  ///< per term, for the audit
  const Kinematics* kinematics_ = nullptr;
  std::vector<char> fixed_x_, fixed_r_;
  std::vector<Real> length_scale_;
  std::vector<Real> inv_mass_, inv_inertia_, inv_length2_;  ///< 1/m, 1/J, 1/l^2 per node
  /// Per node block (node_partition.h): 1 when none of its nodes has a prescribed DOF.
  /// The predictor and corrector run such a block as loops over its vector components
  /// (update_plain_blocks(), step()).
  std::vector<char> plain_block_;
  bool component_loops_ = true;
  void update_plain_blocks();
  // Stretch inertia (RodModel::element_stretch_mass), off when the model has none: 1/mu per
  // element, the chords of the last solve, the tridiagonal solve's scratch and M^-1 f.
  bool stretch_ = false;
  std::vector<Real> inv_stretch_mass_, free_inv_mass_, stretch_c_, stretch_d_;  ///< free_inv_mass_: 0 if prescribed
  std::vector<Vec3> stretch_t_, stretch_fm_;
  std::vector<Vec3> a_, alpha_, a_next_, alpha_next_;
  NodalForces force_, trial_force_;
  ElementEnergies element_energies_, trial_energies_;
  InternalForceWorkspace workspace_;
  RodState trial_;
  // Per block of nodes (node_partition.h) in the corrector, reduced in block order afterwards.
  struct BlockSum {
    Real eta = 0;
    int worst = -1;
    Real dissipated = 0, support = 0;
    /// Node `node`'s error measure and work, the nodes taken in order (first node on ties).
    void add(int node, Real e, Real node_dissipated, Real node_support) {
      if (e > eta) {
        eta = e;
        worst = node;
      }
      dissipated += node_dissipated;
      support += node_support;
    }
  };
  std::vector<BlockSum> block_;
  Real dt_ = 0, dt_stable_ = 0;
  Real damping_dissipated_ = 0, support_work_ = 0;
  long steps_ = 0, rejected_ = 0;
  bool initialized_ = false;
  // Energy audit: per-term forces at the committed and trial states, the work sums and
  // the ledgers where the audit started (audit_ledgers() layout).
  bool audit_on_ = false;
  bool audit_fresh_ = false;  ///< term_force_ holds the committed state's per-term forces
  std::vector<NodalForces> term_force_, trial_term_force_;
  std::vector<Real> audit_work_;   ///< per term, then the total and the free DOFs' work
  std::vector<Real> audit_start_;  ///< audit_ledgers() where it started
  long audit_steps_ = 0;
};

}  // namespace braid
