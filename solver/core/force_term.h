// A force term adds nodal forces to the rods: contact with walls, wire-wire contact,
// external loads.  The integrator calls every term of a scene once per force evaluation;
// a scene that has no such term pays nothing for it.
//
// Step protocol (predictor-corrector with accept/reject):
//   for each trial step:   accumulate(model, state, dt, out)   // may stage history
//   if the step is kept:    commit()                            // history becomes permanent
//   if it is rejected:      nothing; the next accumulate() starts again from the
//                           last committed history.
#pragma once

#include <string>
#include <vector>

#include "core/energy.h"
#include "core/rod_model.h"

namespace braid {

class ForceTerm {
 public:
  virtual ~ForceTerm() = default;

  /// Short name for logs ("wire-wire contact", "catheter", ...).
  virtual std::string name() const = 0;

  /// Add this term's forces and moments at the trial state `s` (time s.time) of a step of
  /// size dt [s] to `out`.  Friction springs are advanced by dt from the committed history.
  virtual void accumulate(const RodModel& model, const RodState& s, Real dt, NodalForces& out) = 0;

  /// The last trial step was accepted.
  virtual void commit() {}

  /// Add this term's stored energy and cumulative dissipation/work to `tally`.
  virtual void add_energies(EnergyTally& tally) const { (void)tally; }

  /// Serialise / restore the history (friction springs, cumulative energies) for exact
  /// checkpoint-restart.  A term without history keeps the defaults.
  virtual void save_state(std::vector<Real>& out) const { (void)out; }
  virtual void load_state(const std::vector<Real>& in) { (void)in; }
};

}  // namespace braid
