// The stent HDF5 file (kind "stent", docs/formats.md): node chains with initial and
// stress-free positions and triads, elements with rest length and reference Darboux
// vector kappa0, wires with their hands, and the crossings with over/under.
//
//   StentData s = read_stent("results/x/stent.h5");
//   s.geometry.position[n], s.geometry.ref_triad[n], s.geometry.element_nodes[e] ...
//   circular_section(s.wire_diameter, s.youngs_modulus, s.shear_modulus, s.density)
#pragma once

#include <string>

#include "core/braid_geometry.h"

namespace braid {

struct StentData {
  BraidGeometry geometry;       ///< arrays (SI); see core/braid_geometry.h for shapes
  int n_wires = 0;
  Real wire_diameter = 0;       ///< [m]
  Real youngs_modulus = 0;      ///< E [Pa]
  Real shear_modulus = 0;       ///< G [Pa]
  Real density = 0;             ///< [kg/m^3]
  Real outer_diameter = 0;      ///< braid OD [m]
  Real length = 0;              ///< axial length [m]
  Real braid_angle = 0;         ///< [rad]
  Real undulation = 0;          ///< radial interlacing amplitude [m]
  std::string pattern;          ///< "1-over-1" or "2-over-2"
  std::string source_config;    ///< YAML it was made from
};

/// Read and check a stent file (shapes, index ranges, orthonormal triads); InputError
/// naming the file and dataset otherwise.
StentData read_stent(const std::string& path);
/// Write atomically (`<path>.part`, renamed when complete).
void write_stent(const std::string& path, const StentData& s);

}  // namespace braid
