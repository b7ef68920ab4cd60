// A signed distance field sampled on a Cartesian grid (paper eq. 5), positive inside the
// lumen (free side), negative in the wall.
//
// Layout: node (i, j, k) sits at origin + h * (i, j, k), 0 <= i < nx etc.; values are
// stored with k fastest: values[(i * ny + j) * nz + k]   (#values = nx * ny * nz).
//
// Queries (paper section 2.1.2): the value is the trilinear interpolation of the eight
// surrounding nodes (the linear shape functions of an eight-node hexahedron).  The
// normal is the trilinear interpolation of nodal gradients (central differences inside,
// one-sided differences on the boundary faces), normalised.
//
// Outside the grid (documented rule): a query point is first clamped onto the grid box;
// value() returns the clamped value minus the distance to the box, so the field keeps
// decreasing away from the grid and never reports free space it has not seen.
// contains() tells whether a point is inside the box; stages that need the grid to
// cover the stent check it up front and refuse the input otherwise.
#pragma once

#include <array>
#include <vector>

#include "core/types.h"

namespace braid {

struct SdfGrid {
  Vec3 origin = Vec3::Zero();             ///< position of node (0,0,0) [m]
  Real spacing = 1e-3;                    ///< cell size h [m]
  std::array<int, 3> dims{{0, 0, 0}};     ///< nx, ny, nz (each >= 2)
  std::vector<Real> values;               ///< #nx*ny*nz signed distances [m]

  int index(int i, int j, int k) const { return (i * dims[1] + j) * dims[2] + k; }
  Vec3 node(int i, int j, int k) const { return origin + spacing * Vec3(i, j, k); }
  Vec3 upper() const { return origin + spacing * Vec3(dims[0] - 1, dims[1] - 1, dims[2] - 1); }
  bool contains(const Vec3& x) const;

  /// Trilinear signed distance at x [m] (outside rule above).
  Real value(const Vec3& x) const;
  /// Which direction value_and_normal() gives: kInterpolated, the trilinear interpolation
  /// of the nodal (central-difference) gradients, normalised (paper section 2.1.2, the
  /// default); kGradient, the gradient g of the trilinear value itself, normalised, with
  /// |g| in *gradient_norm: a wall force k delta |g| n is then the exact gradient of
  /// 1/2 k delta^2, a conservative wall (docs/model_contact.md, docs/performance.md §21).
  enum class Normal { kInterpolated, kGradient };
  /// Value and unit normal at x; *gradient_norm (if given) = |g| with kGradient, else 1.
  Real value_and_normal(const Vec3& x, Vec3& normal, Normal mode = Normal::kInterpolated,
                        Real* gradient_norm = nullptr) const;

  /// Throws InputError unless dims >= 2, spacing > 0 and #values matches.
  void validate() const;

 private:
  Vec3 nodal_gradient(int i, int j, int k) const;
};

}  // namespace braid
