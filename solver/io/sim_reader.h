// Reader of the simulation HDF5 file written by braid-sim (kind "simulation",
// docs/formats.md): topology, frames (lazily, one at a time), history columns and the
// optional run attributes.  Every inconsistency is an InputError naming the file and
// the dataset or attribute.
//
//   SimReader sim("results/x/sim.h5");
//   for (size_t f = 0; f < sim.frames().size(); ++f) { SimFrame fr = sim.read_frame(f); ... }
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/types.h"
#include "io/h5.h"

namespace braid {

struct SimTopology {
  std::vector<std::array<int64_t, 2>> elements;  ///< #E node index pairs, along the wire
  std::vector<int64_t> element_wire;             ///< #E wire ids
  std::vector<int64_t> node_wire;                ///< #N wire ids
  std::vector<Real> rest_length;                 ///< #E l0 [m]
  size_t node_count() const { return node_wire.size(); }
  size_t element_count() const { return elements.size(); }
  /// Number of distinct wire ids.
  size_t wire_count() const;
};

/// Attributes of one frame (group /frames/NNNNNN).
struct SimFrameInfo {
  std::string name;         ///< group name, e.g. "000003"
  Real time = 0;            ///< [s]
  Real deployment = -1;     ///< [%], −1 outside the deployment phase
  int64_t step = 0;
  std::string label;        ///< "deploy_000", ..., "final", "step_NNN"
};

struct SimFrame {
  SimFrameInfo info;
  std::vector<Vec3> position;        ///< #N [m]
  std::vector<Real> energy_stretch;  ///< #E [J]
  std::vector<Real> energy_bend;     ///< #E [J]
  std::vector<Real> energy_twist;    ///< #E [J]
};

class SimReader {
 public:
  /// Open, check the kind, read and check the topology and the frame attributes.
  explicit SimReader(const std::string& path);

  const std::string& path() const { return h5_.path(); }
  const SimTopology& topology() const { return topo_; }
  /// Frames sorted by group name (= write order).
  const std::vector<SimFrameInfo>& frames() const { return frames_; }
  /// Read frame `i` and check its shapes and values (finite positions, energies).
  SimFrame read_frame(size_t i) const;

  /// History columns present under /history (all of one length); empty if none.
  std::map<std::string, std::vector<double>> history() const;
  /// Optional numeric root attribute (wall_time, steps, max_kinetic_strain_ratio).
  std::optional<double> root_number(const std::string& name) const;
  /// Optional string root attribute (artery_file, version, commit, ...).
  std::optional<std::string> root_string(const std::string& name) const;

 private:
  H5Reader h5_;
  SimTopology topo_;
  std::vector<SimFrameInfo> frames_;
};

}  // namespace braid
