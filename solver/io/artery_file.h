// The artery HDF5 file (kind "artery", docs/formats.md): a sampled centerline with its
// arc-length coordinate s (0 at the arc midpoint), tangent and lumen radius.
#pragma once

#include <string>
#include <vector>

#include "core/centerline.h"

namespace braid {

struct ArteryData {
  std::vector<Vec3> position;   ///< #M centerline samples [m], proximal -> distal
  std::vector<Real> s;          ///< #M arc length [m]
  std::vector<Vec3> tangent;    ///< #M unit tangents
  std::vector<Real> radius;     ///< #M lumen radius [m]
  std::string kind = "straight-arc-straight";  ///< or "user-mesh"
  Real curvature = 0;           ///< arc curvature [1/m] (generated arteries)
  Real arc_length = 0;          ///< [m]
  Real diameter = 0;            ///< nominal lumen diameter [m]
  std::string surface_mesh;     ///< surface mesh path relative to the HDF5 file ("" if none)
  std::string source_config;    ///< the YAML it was made from

  Centerline centerline() const { return Centerline(position, s); }
  /// Lumen radius at coordinate s (linear in s, clamped at the ends).
  Real radius_at(Real s) const;
  /// Unit tangent at coordinate s from the stored tangents (linear in s, normalised; at a
  /// sample, that sample's tangent).  The catheter's straight initial path and the
  /// stent's placement use it: for the generated family it is the exact analytic tangent,
  /// the same for every curvature, so every case crimps the same stent in the same place.
  Vec3 tangent_at(Real s) const;
};

/// Read and check an artery file; InputError naming the file and dataset otherwise.
ArteryData read_artery(const std::string& path);
/// Write atomically (tmp name + rename).
void write_artery(const std::string& path, const ArteryData& a);

}  // namespace braid
