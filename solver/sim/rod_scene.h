// Generic rod scenes (`scene: rods`): wires given as polylines or generated straight /
// arc / helix shapes, clamped or driven nodes, nodal forces and moments, gravity, run as
// dynamics over a duration or relaxed to equilibrium.  The verification cases in
// configs/verification/ are such scenes.  Keys and units: docs/model_rods.md.
//
//   Config cfg = Config::load("configs/verification/end_moment.yaml");
//   RodScene scene = read_rod_scene(cfg);     // strict: unknown keys are InputErrors
//   std::cout << describe(scene);
//   RodRunResult r = run_rod_scene(scene, &writer, &progress);
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/integrator.h"
#include "core/rod_builder.h"
#include "core/rod_model.h"
#include "sim/loads.h"

namespace braid {

class Config;
struct ContactParams;
struct WireContactParams;
class Progress;
class SimWriter;

struct RodScene {
  std::string title;
  RodModel model;
  RodState initial, state;
  std::vector<NodeDriver> drivers;
  std::vector<NodalLoad> loads;
  Vec3 gravity = Vec3::Zero();          ///< [m/s^2]
  IntegratorSettings integrator;
  enum class Run { kDynamic, kRelax } run = Run::kDynamic;
  Real duration = 0;                    ///< dynamic: simulated time; relax: loading phase [s]
  RelaxSettings relax;
  int frames = 2;                       ///< frames written (>= 2: initial and final)
  int history_every = 100;              ///< history row every N accepted steps
  MassOptions mass;
  /// Global index of node `node` of rod `rod` (negative counts from the end: -1 = last).
  int node_index(int rod, int node) const;
};

/// Integrator keys of a scene (mode, dt_s, dt_min_s, dt_max_s, tolerance, safety,
/// growth_max, stability_factor, psi_per_s, damping_mass, allow_unstable, term_velocity) into `s`; shared
/// by all scenes.
void read_integrator_settings(const Config& c, IntegratorSettings& s);

/// "scaled", "real" or "modal" (the `damping_mass` key's values).
const char* damping_mass_name(IntegratorSettings::DampingMass d);
/// The `key` of `c` as a damping_mass value ("scaled", "real" or "modal"; anything else
/// is an input error naming the key), `fallback` when absent.
IntegratorSettings::DampingMass read_damping_mass(const Config& c, const std::string& key,
                                                  IntegratorSettings::DampingMass fallback);

/// "psi 100 1/s on the scaled masses", or on the real ones with the value it gives the
/// scaled masses: the damping line of the scenes' descriptions.
std::string describe_damping(const IntegratorSettings& s, Real mass_scaling);

/// "predictor" or "midpoint" (the `term_velocity` key's values).
const char* term_velocity_name(IntegratorSettings::TermVelocity v);

/// Contact keys of one contact kind (mu_stick, slip_ratio, restitution, stiffness_fraction,
/// stiffness_N_per_m, tangential_stiffness_ratio, tangential_damping_ratio, eps_t_m_per_s)
/// into `p`, validated; shared by the deployment and bench scenes.
void read_contact_params(const Config& c, ContactParams& p);

/// Wire-wire keys: the contact keys above plus skin_mm, inner_skin_mm (the broad phase's
/// second-level skin: absent = skin/4, 0 = off, else < the skin), exclude_neighbours and
/// share_gradient (the kink shares' force is the gradient of their energy),
/// into `p`; shared by the deployment and bench scenes.
void read_wire_contact_params(const Config& c, WireContactParams& p);

/// Read and validate a `scene: rods` config (the `scene` key is consumed here).
RodScene read_rod_scene(const Config& cfg);

/// The effective parameters, one per line (printed at the start of a run).
std::string describe(const RodScene& scene);

struct RodRunResult {
  bool converged = true;   ///< relax: residual below tolerance
  long steps = 0;
  long rejected = 0;
  Real force_residual = 0, moment_residual = 0;  ///< [N], [N m]
  Real stable_dt = 0;      ///< element stability bound [s]
  EnergyTally energy;      ///< at the end
};

/// Run the scene (state advanced in place).  `writer` and `progress` may be null.
RodRunResult run_rod_scene(RodScene& scene, SimWriter* writer, Progress* progress);

}  // namespace braid
