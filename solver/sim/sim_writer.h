// Writes the simulation HDF5 file of docs/formats.md (kind "simulation"): topology,
// frames (positions, triads, per-element energies) and the energy history.  Shared by
// the generic rod scenes and the deployment scene.
//
//   SimWriter out("sim.h5", model);
//   out.frame(state, energies, step, -1, "step_000000");     // flushed: survives a crash
//   out.history({time, -1, 0, dt, tally, steps});
//   out.finish({{"wall_time", 1.2}}, {{"scene", yaml_text}});  // history, root attrs, rename
#pragma once

#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/energy.h"
#include "core/internal_forces.h"
#include "core/rod_model.h"

namespace braid {

class H5Writer;

struct HistoryRow {
  Real time = 0;         ///< [s]
  Real deployment = -1;  ///< [%], -1 outside the deployment phase
  int phase = 0;         ///< scene-defined phase index (rods scene: 0)
  Real dt = 0;           ///< current step [s]
  EnergyTally energy;    ///< [J]
  int64_t steps = 0;     ///< accepted steps so far
  /// Deployment scene only (written where SimWriter::force_columns() says): the sum of
  /// the normal contact forces on the catheter [N] (0 once the catheter is gone) and on
  /// the pusher's face [N] (0 outside the deployment phase), each the mean over the
  /// interval since the previous row; NaN where not recorded (rows restored from a
  /// checkpoint of a binary before these columns).
  Real catheter_force = std::numeric_limits<Real>::quiet_NaN();
  Real pusher_force = std::numeric_limits<Real>::quiet_NaN();
};

class SimWriter {
 public:
  SimWriter(const std::string& path, const RodModel& model);
  ~SimWriter();
  SimWriter(const SimWriter&) = delete;
  SimWriter& operator=(const SimWriter&) = delete;

  /// /frames/NNNNNN with attributes time, deployment, step, label; flushed to disk.
  void frame(const RodState& s, const ElementEnergies& e, int64_t step, Real deployment,
             const std::string& label);
  /// One history row (kept in memory, written by finish()).
  void history(const HistoryRow& row);
  /// Also write the /history columns catheter_force and/or pusher_force.
  void force_columns(bool catheter, bool pusher) {
    catheter_column_ = catheter;
    pusher_column_ = pusher;
  }
  int frames() const { return frames_; }
  /// Largest kinetic / strain energy ratio over the history rows with strain > 0.
  Real max_kinetic_strain_ratio() const;

  /// Write /history, root attributes (numbers, then strings; `steps`,
  /// `max_kinetic_strain_ratio`, `version`, `commit` are added), close and rename.
  void finish(const std::map<std::string, double>& numbers,
              const std::map<std::string, std::string>& strings);

 private:
  std::unique_ptr<H5Writer> h5_;
  int frames_ = 0;
  std::vector<HistoryRow> rows_;
  bool catheter_column_ = false, pusher_column_ = false;
};

}  // namespace braid
