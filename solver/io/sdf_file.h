// The SDF HDF5 file (kind "sdf", docs/formats.md): /sdf/values nx x ny x nz (k fastest,
// positive inside the lumen, metres) with the grid and its provenance as attributes.
//
//   SdfGrid g = read_sdf("results/x/sdf.h5");        // validated; g.value(x), g.value_and_normal(x, n)
#pragma once

#include <string>

#include "core/sdf_grid.h"

namespace braid {

/// Where the grid came from (attributes of /sdf).
struct SdfProvenance {
  std::string source;        ///< "analytic-tube" or "mesh"
  std::string input_file;    ///< the artery HDF5 or mesh file
  std::string input_sha256;  ///< hash of input_file
  std::string mesh_file;     ///< mesh actually used (source "mesh" via an artery file), else ""
  Real padding = 0;          ///< [m]
};

/// Read and validate; InputError naming the file and dataset otherwise.
SdfGrid read_sdf(const std::string& path, SdfProvenance* provenance = nullptr);
/// Write atomically.
void write_sdf(const std::string& path, const SdfGrid& grid, const SdfProvenance& provenance);

}  // namespace braid
