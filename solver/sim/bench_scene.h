// Virtual bench tests of a free stent (docs/bench_tests.md).
//
// `scene: radial-force` — ISO 25539-style radial-force test: the free stent (axis z, as
// in the stent file) sits in a rigid cylinder whose diameter follows
//
//        D(t)
//   D_0  ----\                      /----  D_end          settle : D_0, stent relaxes
//             \                    /                      load   : D_0 -> D_min (smoothstep)
//              \                  /                       hold   : D_min
//   D_min       \________________/                        unload : D_min -> D_end (smoothstep)
//        settle   load     hold   unload
//
// and the wall acts on the wire nodes through the node-wall contact law (frictionless
// by default, or with a set friction).  At `samples_per_phase` equally spaced diameters of
// the load and unload phases the scene records
//   radial force  F = sum over nodes of the wall normal force f_n, averaged over the
//                 time since the previous sample (impulse / interval)        [N]
//   pressure      p = F / (pi D L)                                            [Pa]
//   length        L = axial extent of all node centres                        [m]
//   contact band  L_c = axial extent of the nodes in contact                  [m]
//   mean diameter 2 * mean node distance to the axis (wire centres)           [m]
// plus kinetic and strain energy (quasi-static check).  Wire-wire friction (mu 0.8)
// makes loading and unloading differ (hysteresis); the chronic outward force (COF) is
// the unloading force at the artery diameter.
//
// Output: HDF5 of kind "bench" (docs/formats.md) and the same table as CSV.  Both bench
// scenes write periodic checkpoints (and one on SIGINT/SIGTERM, --stop-after-steps or an
// instability); `--restart` continues from the last one, bitwise at the same thread count.
#pragma once

#include <string>

#include "core/contact_law.h"
#include "core/integrator.h"
#include "core/wire_contact.h"
#include "sim/checkpoint.h"

namespace braid {

class Config;

struct RadialForceSettings {
  std::string stent_file;            ///< resolved path
  // cylinder diameters [m]; initial 0 = the stent's outer envelope + 0.1 mm
  Real initial_diameter = 0;
  Real minimum_diameter = 2e-3;
  Real final_diameter = 0;           ///< 0 = the initial diameter
  Real chronic_diameter = 4e-3;      ///< where the chronic outward force is reported
  // procedure [s]
  Real settle_duration = 0.005;
  Real load_duration = 0.05;
  Real hold_duration = 0.005;
  Real unload_duration = 0.05;
  int samples_per_phase = 40;
  // contact
  bool wire_wire = true;
  WireContactParams wire_contact;
  ContactParams wall_contact;        ///< frictionless by default
  // mechanics and solver
  Real mass_scaling = 1;             ///< [-]
  Real sphere_radius = 0;            ///< [m]; 0 = wire radius
  Real stretch_inertia_factor = 0;   ///< stretch-only mass scaling, MassOptions [-]; 0 = off
  IntegratorSettings integrator;
  Real checkpoint_every_wall_s = 300;///< wall-clock interval between checkpoints [s]
  bool energy_audit = false;         ///< output.energy_audit (Integrator::set_energy_audit)
  std::string csv_file;              ///< "" = the output with extension .csv
  std::string scene_text;
};

/// Read and validate a `scene: radial-force` config (`stent_override` from --stent).
RadialForceSettings read_radial_force_settings(const Config& cfg, const std::string& stent_override);

/// The effective parameters, one per line.
std::string describe(const RadialForceSettings& s);

/// Run the test; writes `opt.output` (HDF5) and the CSV.  Returns the exit code (0, or 1
/// if interrupted by SIGINT/SIGTERM or --stop-after-steps after writing a checkpoint;
/// `opt.restart` continues from it); errors are thrown (errors.h).
int run_radial_force(const RadialForceSettings& s, const RunOptions& opt);

/// `scene: flexural-rigidity` — bending test of the free stent: the nodes within
/// `clamp_length` of each end are rotated rigidly about the y axis through the end's
/// centre by -phi(t) (proximal, z < 0) and +phi(t) (distal), phi a smoothstep ramp 0 ->
/// phi_max -> 0 (loading, unloading).  The stent bends in the x-z plane with mean
/// curvature kappa = 2 phi / L0 (L0 = initial distance between the end centres); the
/// bending moment is the y-moment of the clamp reactions about the end centre,
/// M = -sum_i [(x_i - c) x f_i + m_i] . y over the clamped nodes (f, m the net nodal
/// forces the clamp must cancel), averaged over the time since the previous sample and
/// over the two ends with the distal sign.
/// Flexural rigidity EI_stent = M / kappa (secant, and the slope over the first samples).
struct FlexuralSettings {
  std::string stent_file;
  Real end_angle = 0.1745;           ///< phi_max [rad]
  Real clamp_length = 0.5e-3;        ///< [m]
  Real settle_duration = 0.002, load_duration = 0.02, hold_duration = 0.002, unload_duration = 0.02;  ///< [s]
  int samples_per_phase = 21;
  bool wire_wire = true;
  WireContactParams wire_contact;
  Real mass_scaling = 1;             ///< [-]
  Real sphere_radius = 0;            ///< [m]
  Real stretch_inertia_factor = 0;   ///< stretch-only mass scaling, MassOptions [-]; 0 = off
  IntegratorSettings integrator;
  Real checkpoint_every_wall_s = 300;///< [s]
  bool energy_audit = false;         ///< output.energy_audit
  std::string scene_text;
};

FlexuralSettings read_flexural_settings(const Config& cfg, const std::string& stent_override);
/// As run_radial_force (checkpoints and restart included), without a CSV.
int run_flexural(const FlexuralSettings& s, const RunOptions& opt);

}  // namespace braid
