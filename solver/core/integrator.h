// Explicit time integration of  M U'' + psi M U' + F_int(U) = F_ext(U, U')  (paper eq. 9)
// for the rod model: lumped translational mass, isotropic (sphere) rotational inertia,
// Rayleigh mass damping, rotations updated on SO(3).
//
// CONTRACT (implemented by integrator.cpp; see the essay there):
//  - Adaptive mode: explicit predictor-corrector with a local error estimate
//    (Zienkiewicz & Xie 1991 style), accept/reject, growth limits, and a hard cap from
//    the element stability bound.
//  - Fixed mode: the same scheme at a constant dt (still capped by stability unless
//    `allow_unstable`).
//  - relax(): damped dynamics to equilibrium under a residual-force tolerance
//    (the quasi-static mode).
// Force terms (contact, loads) are called through ForceTerm; driven/clamped nodes through
// Kinematics.  A scene that adds no term pays nothing for it.
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "core/energy.h"
#include "core/force_term.h"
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

}  // namespace braid
