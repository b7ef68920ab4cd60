// Cross-section kernels for postprocessing (SPEC.md "What the user gets per case").
//
// A station is a plane through a centerline point o with the unit centerline tangent n
// as its normal.  The wires cross it at points p_k (k = 1..N); in the plane, with an
// orthonormal basis (e1, e2) ⟂ n and x_k the 2-D coordinates of p_k about their
// centroid, the gyration tensor is
//
//     S_ij = (1/N) Σ_k x_ki x_kj                      (2×2, symmetric)
//
// with eigenvalues λ1 ≥ λ2 ≥ 0.  For points spread uniformly (in the ellipse's
// parameter) around an ellipse with semi-axes a ≥ b, λ1 = a²/2 and λ2 = b²/2, hence
//
//     a = √(2 λ1),  b = √(2 λ2),  φ = (a − b)/(a + b)  (0 circle, 1 flat),  D = a + b.
//
//           n (centerline tangent)
//           ^
//    wire \ |        plane {x : n·(x − o) = 0}
//   -------*+-------  <- crossing point p = x_i + t (x_j − x_i),  t = d_i / (d_i − d_j)
//           \|                d = n·(x − o) signed distance of a node
//            o
//
// A segment (i, j) crosses the plane where its signed distances have strictly opposite
// signs (d_i d_j < 0).  A node lying exactly on the plane (d = 0) is one crossing point,
// counted once however many of its segments touch the plane (a wire passing through the
// plane at a node gives one point, not two; a free wire end on the plane gives one point
// on either side).  A segment lying in the plane adds no point of its own.  Crossings
// farther than `search_radius` from o are dropped, so that in a strongly curved vessel
// a plane does not pick up distant parts of the stent.
//
// Kernels are pure functions (no I/O); all lengths in metres.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/types.h"

namespace braid {

/// Shape of one cross-section.  a, b, phi, diameter are NaN when count < min_points.
struct SectionShape {
  int count = 0;            ///< number of crossing points N
  Real a = 0;               ///< major semi-axis √(2λ1) [m]
  Real b = 0;               ///< minor semi-axis √(2λ2) [m]
  Real phi = 0;             ///< flatness ratio |a−b|/(a+b) [-]
  Real diameter = 0;        ///< a + b [m]
  Vec3 centroid = Vec3::Zero();  ///< centroid of the points [m]
  bool valid() const { return count > 0 && a == a; }
};

/// Points where the segments `elements` (#E, node index pairs into `x`, #N by 3) cross
/// the plane through `origin` with unit `normal`, keeping those within `search_radius`
/// of the origin.  A node on the plane is counted once (rule above).
std::vector<Vec3> plane_crossings(const std::vector<Vec3>& x,
                                  const std::vector<std::array<int64_t, 2>>& elements,
                                  const Vec3& origin, const Vec3& normal, Real search_radius);

/// Gyration-tensor shape of points lying in the plane with unit `normal`
/// (components along the normal are removed first).  Fewer than `min_points`
/// points give NaN a, b, phi, diameter (reported as absent, never guessed).
SectionShape section_shape(const std::vector<Vec3>& points, const Vec3& normal, int min_points);

/// Sum `value` (#E) into bins of width `width` starting at `s0`, by the coordinate `s`
/// (#E): bin k holds s in [s0 + k·width, s0 + (k+1)·width).  Values outside
/// [s0, s0 + nbins·width) are not counted.  Returns #nbins sums (same unit as value).
std::vector<Real> binned_sum(const std::vector<Real>& s, const std::vector<Real>& value,
                             Real s0, Real width, int nbins);

}  // namespace braid
