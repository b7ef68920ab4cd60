#include "core/segment_distance.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace braid {

namespace {

inline Real clamp01(Real x) { return std::clamp(x, Real(0), Real(1)); }

// Relative tolerance for a zero-length segment: |d|^2 <= kTiny * (scale)^2.
constexpr Real kTiny = 1e-28;

void finish(const Vec3& p0, const Vec3& d1, const Vec3& q0, const Vec3& d2, SegmentClosest& r) {
  r.point_p = p0 + r.s * d1;
  r.point_q = q0 + r.t * d2;
  r.distance = (r.point_p - r.point_q).norm();
}

void overlap(const Vec3& p0, const Vec3& d1, Real a, const Vec3& q0, const Vec3& q1, SegmentClosest& r) {
  if (a <= 0) {
    r.overlap_lo = 0;
    r.overlap_hi = -1;
    return;
  }
  const Real u0 = (q0 - p0).dot(d1) / a, u1 = (q1 - p0).dot(d1) / a;
  r.overlap_lo = std::max(Real(0), std::min(u0, u1));
  r.overlap_hi = std::min(Real(1), std::max(u0, u1));
}

}  // namespace

SegmentClosest segment_overlap_point(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1) {
  SegmentClosest r;
  const Vec3 d1 = p1 - p0, d2 = q1 - q0;
  const Real a = d1.squaredNorm(), e = d2.squaredNorm();
  const Real scale2 = std::max({a, e, (q0 - p0).squaredNorm()});
  overlap(p0, d1, a, q0, q1, r);
  if (a > 0 && e > 0) r.sin_angle = std::sqrt(std::max(Real(0), d1.cross(d2).squaredNorm() / (a * e)));
  if (a <= kTiny * scale2) {
    r.s = 0;
    r.t = e > kTiny * scale2 ? clamp01((p0 - q0).dot(d2) / e) : 0;
  } else {
    if (r.overlap_hi >= r.overlap_lo) {
      r.s = 0.5 * (r.overlap_lo + r.overlap_hi);
    } else {
      // No overlap: the nearer end of P.
      const Real u0 = (q0 - p0).dot(d1) / a;
      r.s = u0 > 1 ? 1 : 0;
    }
    if (e > kTiny * scale2) {
      const Vec3 ps = p0 + r.s * d1;
      const Real tu = (ps - q0).dot(d2) / e;
      r.t = clamp01(tu);
      if (tu != r.t) r.s = clamp01((q0 + r.t * d2 - p0).dot(d1) / a);
    } else {
      r.t = 0;
      r.s = clamp01((q0 - p0).dot(d1) / a);
    }
  }
  finish(p0, d1, q0, d2, r);
  return r;
}

SegmentClosest segment_closest(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1,
                               Real parallel_sin, Real reach) {
  const Vec3 d1 = p1 - p0, d2 = q1 - q0, rr = p0 - q0;
  const Real a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(rr);
  const Real scale2 = std::max({a, e, rr.squaredNorm()});
  SegmentClosest r;  // the overlap interval only on the parallel path (segment_overlap_point)
  const bool p_point = a <= kTiny * scale2, q_point = e <= kTiny * scale2;
  Real denom = 0;  // |d1 x d2|^2 when both are segments
  if (p_point && q_point) {
    r.s = r.t = 0;
  } else if (p_point) {
    r.s = 0;
    r.t = clamp01(f / e);
  } else {
    const Real c = d1.dot(rr);
    if (q_point) {
      r.t = 0;
      r.s = clamp01(-c / a);
    } else {
      const Real b = d1.dot(d2);
      denom = a * e - b * b;
      // |sin angle| <= parallel_sin, without the square root and division
      if (denom <= parallel_sin * parallel_sin * (a * e)) return segment_overlap_point(p0, p1, q0, q1);
      // Closest point of the infinite lines, clamped to P, then Q fitted and P re-fitted.
      r.s = clamp01((b * f - c * e) / denom);
      const Real tn = b * r.s + f;
      if (tn < 0) {
        r.t = 0;
        r.s = clamp01(-c / a);
      } else if (tn > e) {
        r.t = 1;
        r.s = clamp01((b - c) / a);
      } else {
        r.t = tn / e;
      }
    }
  }
  r.point_p = p0 + r.s * d1;
  r.point_q = q0 + r.t * d2;
  const Real dist2 = (r.point_p - r.point_q).squaredNorm();
  if (dist2 >= reach * reach) {  // out of reach: no square roots
    r.distance = std::numeric_limits<Real>::infinity();
    return r;
  }
  r.distance = std::sqrt(dist2);
  if (!p_point && !q_point) r.sin_angle = std::sqrt(std::max(Real(0), denom / (a * e)));
  return r;
}

SegmentClosestGradient segment_closest_gradient(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1,
                                                const SegmentClosest& c) {
  SegmentClosestGradient g;
  const Vec3 d1 = p1 - p0, d2 = q1 - q0, w = c.point_p - c.point_q;
  const Vec3 n = w / c.distance;
  const Real shape_p[2] = {1 - c.s, c.s}, shape_q[2] = {1 - c.t, c.t};
  for (int i = 0; i < 2; ++i) {
    g.distance[i] = shape_p[i] * n;
    g.distance[2 + i] = -shape_q[i] * n;
  }
  // g1 = w.d1, g2 = w.d2 at fixed (s, t), by end point
  Vec3 g1[4], g2[4];
  g1[0] = (1 - c.s) * d1 - w;
  g1[1] = c.s * d1 + w;
  g1[2] = -(1 - c.t) * d1;
  g1[3] = -c.t * d1;
  g2[0] = (1 - c.s) * d2;
  g2[1] = c.s * d2;
  g2[2] = -(1 - c.t) * d2 - w;
  g2[3] = -c.t * d2 + w;
  const bool s_free = c.s > 0 && c.s < 1, t_free = c.t > 0 && c.t < 1;
  const Real a = d1.squaredNorm(), b = d1.dot(d2), e = d2.squaredNorm();
  for (int i = 0; i < 4; ++i) {
    g.s[i].setZero();
    g.t[i].setZero();
  }
  if (s_free && t_free) {  // [a -b; b -e] [ds; dt] = -[dg1; dg2]
    const Real det = b * b - a * e;
    for (int i = 0; i < 4; ++i) {
      g.s[i] = (e * g1[i] - b * g2[i]) / det;
      g.t[i] = (b * g1[i] - a * g2[i]) / det;
    }
  } else if (s_free) {  // a ds + dg1 = 0
    for (int i = 0; i < 4; ++i) g.s[i] = -g1[i] / a;
  } else if (t_free) {  // -e dt + dg2 = 0
    for (int i = 0; i < 4; ++i) g.t[i] = g2[i] / e;
  }
  return g;
}

}  // namespace braid
