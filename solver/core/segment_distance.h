// Closest points of two segments P(s) = p0 + s (p1 - p0), Q(t) = q0 + t (q1 - q0),
// s, t in [0, 1] (Lumelsky 1985; the clamping scheme of Ericson, "Real-Time Collision
// Detection", 2005, section 5.1.9), written for this code with two additions:
//  - degenerate segments (zero length) reduce to point-segment / point-point;
//  - (nearly) parallel segments, where the closest pair is not unique, return the
//    midpoint of the overlap of Q's projection onto P (so that the contact point moves
//    smoothly as parallel wires slide), together with the overlap interval.
#pragma once

#include <limits>

#include "core/types.h"

namespace braid {

struct SegmentClosest {
  Real s = 0, t = 0;          ///< parameters of the closest points on P and Q, in [0, 1]
  Vec3 point_p = Vec3::Zero();  ///< P(s) [m]
  Vec3 point_q = Vec3::Zero();  ///< Q(t) [m]
  Real distance = 0;          ///< |P(s) - Q(t)| [m]
  /// |sin| of the angle between the segment directions (0 parallel, 1 perpendicular;
  /// 0 also when a segment is degenerate).
  Real sin_angle = 0;
  /// Overlap of Q projected onto P's line, in P's parameter, clipped to [0, 1]
  /// (overlap_hi < overlap_lo when they do not overlap).  Filled by segment_overlap_point,
  /// so by segment_closest only when it takes the parallel rule; otherwise [0, -1].
  Real overlap_lo = 0, overlap_hi = -1;
};

/// Default |sin angle| below which segment_closest treats two segments as parallel.
constexpr Real kParallelSin = 1e-6;

/// Closest points; `parallel_sin` is the |sin angle| below which the segments are
/// treated as parallel (overlap midpoint rule).  When the closest distance is >= `reach`
/// (and the segments are not parallel) only s, t and the points are filled and distance
/// is +inf: the narrow phase's test without square roots.
SegmentClosest segment_closest(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1,
                               Real parallel_sin = kParallelSin,
                               Real reach = std::numeric_limits<Real>::infinity());

/// Closest parameters when the overlap midpoint rule is forced (used for the parallel
/// line-contact weighting of wire_contact even at small non-zero angles): s = midpoint
/// of the overlap (or the nearer end if none), t = the projection of P(s) onto Q, then s
/// re-projected if t was clamped.
SegmentClosest segment_overlap_point(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1);

/// First derivatives of the closest points `c` (from segment_closest, not parallel)
/// with respect to the four end points, in the order p0, p1, q0, q1: of the parameters s
/// and t (implicit differentiation of the orthogonality conditions (P - Q).d_P = 0 where
/// s is interior, (P - Q).d_Q = 0 where t is interior; a clamped parameter is constant)
/// and of the distance (the unit vector n = (P - Q) / |P - Q| weighted by the shape
/// functions: the parameters' own change does not move a minimum distance).  Needs a
/// finite distance > 0.
struct SegmentClosestGradient {
  Vec3 s[4], t[4], distance[4];
};
SegmentClosestGradient segment_closest_gradient(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1,
                                                const SegmentClosest& c);

}  // namespace braid
