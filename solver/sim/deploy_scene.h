// The deployment scene (`scene: deployment`, docs/deployment.md): a braided stent is
// crimped in a straight catheter, bent with it onto the artery centerline, and released
// by pulling the catheter back from the distal to the proximal end into a rigid artery
// given by its SDF; then relaxed to equilibrium (paper section 2.2, Fig. 3).
//
//   phase 0 crimp    catheter radius r0 -> r1            (no artery contact: far away)
//   phase 1 bend     catheter centerline straight -> artery centerline (stent midpoint kept)
//   phase 2 deploy   catheter tip from the stent's distal end to beyond its proximal end
//   phase 3 relax    catheter gone, damped dynamics until kinetic/strain and residual are small
//
// Output: the simulation HDF5 of docs/formats.md with frames at the requested deployment
// percentages (plus "crimped" and "final"), the energy history, and periodic checkpoints
// (`--restart` continues from the last one, bitwise at the same thread count).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/contact_law.h"
#include "core/integrator.h"
#include "core/sdf_grid.h"
#include "core/wire_contact.h"
#include "sim/checkpoint.h"

namespace braid {

class Config;

struct DeploySettings {
  std::string stent_file, artery_file, sdf_file;  ///< resolved paths
  // catheter [m]
  Real initial_diameter = 5e-3;
  Real crimped_diameter = 0.7e-3;
  Real tip_flare_length = 1e-3;
  Real tip_margin = 0.5e-3;          ///< tip starts this far beyond the stent's distal end
  /// While nodes still touch the catheter when its tip reaches tip_margin behind the
  /// stent's proximal end, the withdrawal goes on at the same speed, in steps of
  /// kWithdrawalExtensionStep, up to this much farther (0: it stops there) [m].
  Real withdrawal_extension_max = 2e-3;
  // procedure [s]
  Real crimp_duration = 0, bend_duration = 0, deploy_duration = 0;
  Real relax_max = 0;                ///< final relaxation, at most this long
  /// The relaxation ends when the kinetic energy at the real masses (the integrated, scaled
  /// kinetic energy / mass_scaling) is below this times the strain energy [-].  At the same
  /// velocities it does not depend on the mass scaling (docs/deployment.md).
  Real relax_real_kinetic_ratio = 1e-6;
  /// procedure.relax_damping_mass: the masses psi multiplies in the relaxation (a numerical
  /// device to reach the deployed stent's rest state, not part of the procedure); absent:
  /// the solver's solver.integrator.damping_mass throughout (docs/performance.md §25).
  std::optional<IntegratorSettings::DampingMass> relax_damping_mass;
  /// psi on the scaled masses in the relaxation [1/s].
  Real relax_psi() const {
    IntegratorSettings s = integrator;
    s.damping_mass = relax_damping_mass.value_or(integrator.damping_mass);
    return s.psi_for(mass_scaling);
  }
  /// A pusher held behind the stent's proximal end during the pull-back (sim/catheter.h;
  /// not in the paper, whose stent ends are both free)
  bool pusher = false;
  /// procedure.hold_proximal_mm: the delivery wire's axial grip on the stent's proximal end
  /// over this length [m] until the tip passes it (sim/catheter.h ProximalHold; not in the
  /// paper); 0 = no grip
  Real hold_proximal = 0;
  // contact
  bool wire_wire = true;
  WireContactParams wire_contact;
  ContactParams artery_contact = default_artery_contact();
  /// contact.artery.normal: the SDF's normal, interpolated nodal derivatives (the paper's)
  /// or the gradient of the interpolated distance (conservative; docs/model_contact.md)
  SdfGrid::Normal artery_normal = SdfGrid::Normal::kInterpolated;
  ContactParams catheter_contact = default_catheter_contact();
  ContactParams pusher_contact = default_catheter_contact();  ///< default: the catheter's
  // mechanics and solver
  Real mass_scaling = 1;             ///< factor on masses and inertias [-]
  /// The criterion on the kinetic energy of the scaled masses, which the history records:
  /// relax_real_kinetic_ratio x mass_scaling [-].
  Real relax_kinetic_ratio() const { return relax_real_kinetic_ratio * mass_scaling; }
  Real sphere_radius = 0;            ///< sphere inertia radius [m]; 0 = wire radius
  Real stretch_inertia_factor = 0;   ///< stretch-only mass scaling, MassOptions [-]; 0 = off
  IntegratorSettings integrator;
  Real kinetic_ratio_warning = 0.05; ///< quasi-static monitor threshold (kinetic/strain)
  /// Instability bound: stored energy (strain + kinetic + contact) above this factor times
  /// E_ref = sum_e EI l_e / r_crimped^2 (every element bent to the crimped radius) is an
  /// InstabilityError [-]
  Real energy_bound_factor = 1000;
  // output
  std::vector<Real> frame_percent{0, 25, 50, 75, 100};
  /// output.frames_at_relax_kinetic_ratio: a frame (label "relax_<ratio>") at the first
  /// history row of the relaxation whose real-mass kinetic/strain ratio is below each of
  /// these, in descending order; each larger than relax_real_kinetic_ratio.  Such a frame is
  /// bitwise the final frame of the same run with that relax_real_kinetic_ratio, so one run
  /// measures what a looser criterion would cost in accuracy (docs/performance.md §26).
  std::vector<Real> relax_frame_ratios;
  long frame_every_steps = 0;        ///< 0: only the deployment frames
  long history_every_steps = 200;
  Real checkpoint_every_wall_s = 300;///< wall-clock interval between checkpoints [s]
  /// Split the energy balance by force source (Integrator::set_energy_audit) and log it at
  /// every phase end; the totals go to the output's attributes (energy_audit_*).
  bool energy_audit = false;
  std::string scene_text;            ///< the scene file as read (provenance)
};

/// Read and validate a `scene: deployment` config; `overrides` (stent, artery, sdf) are
/// command-line paths that replace the scene's.
DeploySettings read_deploy_settings(const Config& cfg, const std::string& stent_override,
                                    const std::string& artery_override,
                                    const std::string& sdf_override);

/// The label of the relaxation frame for a real-mass kinetic/strain ratio: "relax_1e-05"
/// (three significant digits; output.frames_at_relax_kinetic_ratio).
std::string relax_frame_label(Real real_ratio);

/// The effective parameters, one per line.
std::string describe(const DeploySettings& s);

/// Run the whole procedure.  Returns the process exit code (0, or 1 if interrupted by
/// SIGINT/SIGTERM after writing a checkpoint); errors are thrown (errors.h).
int run_deployment(const DeploySettings& s, const RunOptions& opt);

}  // namespace braid
