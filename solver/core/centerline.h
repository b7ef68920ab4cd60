// A centerline polyline with an arc-length coordinate s (SPEC.md: s = 0 at the arc
// midpoint, negative on the proximal side).  Used for the catheter path, for the artery
// SDF tube and for projecting wire points onto the vessel axis in postprocessing.
//
//   points  #M by 3 (proximal -> distal), s  #M increasing.
#pragma once

#include <limits>
#include <vector>

#include "core/types.h"

namespace braid {

class Centerline {
 public:
  Centerline() = default;
  /// `s0` is the coordinate of the first point; s grows by segment length.
  Centerline(std::vector<Vec3> points, Real s0);
  /// Given explicit coordinates (must increase strictly).  `lanes`: keep the segments also
  /// for project_from's trials in lanes (off for a centerline that is never projected).
  Centerline(std::vector<Vec3> points, std::vector<Real> s, bool lanes = true);

  Real s_begin() const { return s_.front(); }
  Real s_end() const { return s_.back(); }
  Real length() const { return s_.back() - s_.front(); }
  const std::vector<Vec3>& points() const { return p_; }
  const std::vector<Real>& s() const { return s_; }

  /// Point at coordinate s; beyond the ends the end segments are extended linearly.
  Vec3 point(Real s) const;
  /// Unit tangent (distal direction) at s: piecewise constant per segment, blended
  /// linearly over half a segment on either side of each vertex so it is continuous.
  Vec3 tangent(Real s) const;

  struct Projection {
    Real s = 0;                   ///< coordinate of the closest point
    Vec3 point = Vec3::Zero();    ///< closest point on the polyline
    Real distance = 0;            ///< distance from the query to it [m]
    int segment = 0;              ///< segment index
  };
  /// Closest point on the polyline (ends extended linearly if `extend`).
  Projection project(const Vec3& x, bool extend = true) const;
  /// The same for points near a smooth centerline (closer to it than its radius of
  /// curvature): nearest of every `stride`-th vertex, then exact projection onto the
  /// segments around it.  O(M / stride + stride) instead of O(M).
  Projection project_near(const Vec3& x, int stride = 8) const;
  /// The same, by descent over segments from `hint` (a segment index, e.g. the previous
  /// answer for this point): O(distance moved) instead of O(M).  Along a smooth
  /// centerline the distance to a point within the radius of curvature is unimodal in
  /// the segment index, so the descent ends at the answer of the full scan (the lowest
  /// such segment on exact ties).  A hint outside [0, M-2] falls back to project_near.
  Projection project_from(const Vec3& x, int hint) const;
  /// Distance from x to the part of the polyline with coordinate <= s_max (proximal end
  /// extended linearly, as project()): descent over segments from the one holding s_max,
  /// under project_from's assumption (x closer than the radius of curvature), so O(1)
  /// when the closest point of the whole polyline lies beyond s_max.
  Real distance_up_to(const Vec3& x, Real s_max) const;
  /// tangent(s) when s is known to lie on `segment` (skips the search for it).
  Vec3 tangent_on(Real s, int segment) const;
  /// point(s) when s is known to lie on `segment`.
  Vec3 point_on(Real s, int segment) const;

 private:
  int segment_of(Real s) const;
  Projection project_segment(const Vec3& x, int i, bool extend) const;
  /// Squared distance from x to segment i and the clamped parameter t of the closest point;
  /// t is also capped at t_max (a segment cut short, e.g. at the catheter tip).  Inline
  /// (as projection_on): defined and used in centerline.cpp only.
  inline Real segment_param(const Vec3& x, int i, bool extend, Real& t,
                            Real t_max = std::numeric_limits<Real>::infinity()) const;
  inline Projection projection_on(int i, Real t, Real d2) const;
  Projection project_range(const Vec3& x, int first, int last, bool extend) const;
  /// project_from's walk on from `best` (hint or a neighbour), its trial there given.
  Projection walk(const Vec3& x, int hint, int best, Real best_t, Real best_d2) const;
  void init_directions(bool lanes = true);
  std::vector<Vec3> p_;
  std::vector<Real> s_;
  std::vector<Vec3> dir_;  ///< unit direction of each segment
  std::vector<Vec3> d_;    ///< each segment's vector p[i+1] - p[i] (the projections' hot loop)
  std::vector<Real> dd_;   ///< and its squared length
  /// p_, d_ and dd_ of the segments as structure of arrays (x, y, z of p, of d, |d|^2),
  /// each of (segments + 4) doubles: project_from's trials in lanes
  std::vector<Real> lanes_;
  size_t lanes_stride() const { return p_.size() + 3; }  ///< segments + 4: one array of lanes_
};

}  // namespace braid
