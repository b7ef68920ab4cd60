// Filling an SdfGrid (sdf_grid.h, positive inside the lumen) from
//   * the analytic tube around a centerline: psi(x) = r(s*) - |x - c(s*)|, c(s*) the
//     closest point of the centerline polyline, r linear in s along each segment (exact
//     signed distance to the tube surface for a constant radius, away from the ends);
//     the end segments are extended straight, so the tube is open at both ends;
//   * a closed triangle mesh through MeshDistance (exact distance, pseudonormal sign).
//
// Threads: OpenMP over the grid lines (i, j); along a line (k fastest) the previous
// node's distance plus the spacing bounds the next one, which prunes the tree search.
#pragma once

#include <functional>
#include <vector>

#include "core/mesh_distance.h"
#include "core/sdf_grid.h"

namespace braid {

/// A grid with spacing h covering [lo - padding, hi + padding] (dims rounded up; each >= 2).
SdfGrid sdf_grid_box(const Vec3& lo, const Vec3& hi, Real spacing, Real padding);

/// Signed distance to the tube of radius r(s) around a polyline.   points, radii  #M.
class TubeDistance {
 public:
  /// `extension`: length by which both end segments are prolonged [m].
  TubeDistance(const std::vector<Vec3>& points, const std::vector<Real>& radii, Real extension);
  /// Signed distance [m] (> 0 inside).  `hint` (in/out): a segment likely closest, or -1;
  /// on return the closest segment.
  Real signed_distance(const Vec3& x, int& hint) const;
  Real signed_distance(const Vec3& x) const {
    int h = -1;
    return signed_distance(x, h);
  }

 private:
  std::vector<Vec3> p_;
  std::vector<Real> r_;
  AabbTree tree_;
};

/// f(x, hint) -> signed value; `hint` in: the closest primitive of the previous node on the
/// grid line (or -1), out: the closest primitive at x.
using DistanceFn = std::function<Real(const Vec3& x, int& hint)>;

/// Fill every node of `grid` (dims, origin, spacing set) in parallel.
void fill_sdf(SdfGrid& grid, const DistanceFn& f);
void fill_sdf(SdfGrid& grid, const TubeDistance& tube);
void fill_sdf(SdfGrid& grid, const MeshDistance& mesh);

}  // namespace braid
