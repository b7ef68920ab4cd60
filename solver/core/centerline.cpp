#include "core/centerline.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/beam_element.h"  // beam_forces_quad_vectorized(): the CPU has AVX, the AVX files are built
#include "core/centerline_lanes.h"
#include "core/errors.h"

namespace braid {

Centerline::Centerline(std::vector<Vec3> points, Real s0) : p_(std::move(points)) {
  if (p_.size() < 2) throw InputError("a centerline needs at least 2 points");
  s_.resize(p_.size());
  s_[0] = s0;
  for (size_t i = 1; i < p_.size(); ++i) {
    const Real d = (p_[i] - p_[i - 1]).norm();
    if (!(d > 0)) throw InputError("centerline points " + std::to_string(i - 1) + " and " +
                                   std::to_string(i) + " coincide");
    s_[i] = s_[i - 1] + d;
  }
  init_directions();
}

Centerline::Centerline(std::vector<Vec3> points, std::vector<Real> s, bool lanes)
    : p_(std::move(points)), s_(std::move(s)) {
  if (p_.size() < 2 || p_.size() != s_.size())
    throw InputError("a centerline needs at least 2 points, each with a coordinate");
  for (size_t i = 1; i < s_.size(); ++i)
    if (!(s_[i] > s_[i - 1])) throw InputError("centerline coordinates must increase strictly");
  init_directions(lanes);
}

void Centerline::init_directions(bool lanes) {
  const size_t n = p_.size() - 1;
  dir_.resize(n);
  d_.resize(n);
  dd_.resize(n);
  for (size_t i = 0; i < n; ++i) {
    d_[i] = p_[i + 1] - p_[i];
    dd_[i] = d_[i].squaredNorm();
    dir_[i] = d_[i].normalized();
  }
  // the same as structure of arrays for project_from's trials in lanes, padded so that four
  // doubles can be read from any segment index (padding: 1, an unused lane's |d|^2)
  // (a centerline built only for its points, e.g. the catheter's previous one in the bend,
  // has none: project_from then walks without lanes)
  lanes_.clear();
  if (!lanes) return;
  const size_t stride = lanes_stride();
  lanes_.resize(7 * stride);
  for (size_t i = 0; i < n; ++i) {
    const Real v[7] = {p_[i].x(), p_[i].y(), p_[i].z(), d_[i].x(), d_[i].y(), d_[i].z(), dd_[i]};
    for (int c = 0; c < 7; ++c) lanes_[c * stride + i] = v[c];
  }
  for (int c = 0; c < 7; ++c) std::fill(&lanes_[c * stride + n], &lanes_[c * stride + stride], Real(1));
}

int Centerline::segment_of(Real s) const {
  const auto it = std::upper_bound(s_.begin(), s_.end(), s);
  const int i = static_cast<int>(it - s_.begin()) - 1;
  return std::clamp(i, 0, static_cast<int>(p_.size()) - 2);
}

Vec3 Centerline::point(Real s) const { return point_on(s, segment_of(s)); }

Vec3 Centerline::tangent(Real s) const { return tangent_on(s, segment_of(s)); }

Vec3 Centerline::point_on(Real s, int i) const {
  const Real t = (s - s_[i]) / (s_[i + 1] - s_[i]);
  return p_[i] + t * d_[i];
}

Vec3 Centerline::tangent_on(Real s, int i) const {
  const int n = static_cast<int>(p_.size()) - 1;
  auto seg_t = [&](int k) { return dir_[k]; };
  const Real mid = 0.5 * (s_[i] + s_[i + 1]);
  Vec3 t;
  if (s < mid && i > 0) {
    const Real w = std::clamp((s - 0.5 * (s_[i - 1] + s_[i])) / (mid - 0.5 * (s_[i - 1] + s_[i])), Real(0), Real(1));
    t = (1 - w) * seg_t(i - 1) + w * seg_t(i);
  } else if (s >= mid && i < n - 1) {
    const Real mid1 = 0.5 * (s_[i + 1] + s_[i + 2]);
    const Real w = std::clamp((s - mid) / (mid1 - mid), Real(0), Real(1));
    t = (1 - w) * seg_t(i) + w * seg_t(i + 1);
  } else {
    t = seg_t(i);
  }
  return t.normalized();
}

Centerline::Projection Centerline::project(const Vec3& x, bool extend) const {
  return project_range(x, 0, static_cast<int>(p_.size()) - 2, extend);
}

Centerline::Projection Centerline::project_near(const Vec3& x, int stride) const {
  const int m = static_cast<int>(p_.size());
  int best = 0;
  Real d2 = std::numeric_limits<Real>::infinity();
  for (int i = 0; i < m; i += stride) {
    const Real d = (p_[i] - x).squaredNorm();
    if (d < d2) {
      d2 = d;
      best = i;
    }
  }
  if ((p_[m - 1] - x).squaredNorm() < d2) best = m - 1;
  return project_range(x, std::max(best - stride - 1, 0), std::min(best + stride, m - 2), true);
}

// segment_param and projection_on are inlined where they are called (in this file only):
// project_from and its walk call them for nearly every node and force evaluation of the
// catheter contact (segment_param where the three trials in lanes do not apply, or the
// node moved to another segment).
[[gnu::always_inline]] inline Real Centerline::segment_param(const Vec3& x, int i, bool extend, Real& t,
                                                             Real t_max) const {
  const int n = static_cast<int>(p_.size()) - 1;
  const Vec3& d = d_[i];
  t = (x - p_[i]).dot(d) / dd_[i];
  if (i > 0 && i < n - 1 && !(t_max < 1)) {
    t = std::clamp(t, Real(0), Real(1));  // an interior segment, not cut short: [0, 1]
  } else {
    const Real lo = (extend && i == 0) ? -std::numeric_limits<Real>::infinity() : 0;
    const Real hi = std::min((extend && i == n - 1) ? std::numeric_limits<Real>::infinity() : Real(1), t_max);
    t = std::clamp(t, std::min(lo, hi), hi);
  }
  return (x - (p_[i] + t * d)).squaredNorm();
}

[[gnu::always_inline]] inline Centerline::Projection Centerline::projection_on(int i, Real t, Real d2) const {
  Projection pr;
  pr.point = p_[i] + t * d_[i];
  pr.distance = std::sqrt(d2);
  pr.segment = i;
  pr.s = s_[i] + t * (s_[i + 1] - s_[i]);
  return pr;
}

Centerline::Projection Centerline::project_segment(const Vec3& x, int i, bool extend) const {
  Real t;
  const Real d2 = segment_param(x, i, extend, t);
  return projection_on(i, t, d2);
}

Centerline::Projection Centerline::project_range(const Vec3& x, int first, int last,
                                                 bool extend) const {
  Projection best;
  best.distance = std::numeric_limits<Real>::infinity();
  for (int i = first; i <= last; ++i) {
    const Projection p = project_segment(x, i, extend);
    if (p.distance < best.distance) best = p;
  }
  return best;
}

Centerline::Projection Centerline::project_from(const Vec3& x, int hint) const {
  const int last = static_cast<int>(p_.size()) - 2;
  if (hint >= 2 && hint <= last - 2 && !lanes_.empty()) {
    // The first three trials (hint - 1, hint, hint + 1: interior segments) at once in lanes
    // (centerline_lanes.h, bitwise segment_param's), then the walk's own first decisions;
    // most calls end here (the node stayed on its segment).
    const long stride = static_cast<long>(lanes_stride());
    static const bool avx = beam_forces_quad_vectorized();
    double t3[3], d3[3];
    if (avx)
      centerline_lanes::trials3_avx(lanes_.data(), stride, hint - 1, x.data(), t3, d3);
    else
      centerline_lanes::trials3(lanes_.data(), stride, hint - 1, x.data(), t3, d3);
    const int j = d3[0] <= d3[1] ? 0 : d3[2] < d3[1] ? 2 : 1;
    if (j == 1) return projection_on(hint, t3[1], d3[1]);
    return walk(x, hint, hint - 1 + j, t3[j], d3[j]);
  }
  if (hint < 0 || hint > last) return project_near(x);
  Real t;
  const Real d2 = segment_param(x, hint, true, t);
  return walk(x, hint, hint, t, d2);
}

// The walk compares squared distances (segment_param, as project_segment; the square root
// only for the answer).  Down while the lower neighbour is at least as close (ties go to
// the lower index, as in the full scan); where it did not move, up while the upper one is
// strictly closer.  `best` is hint or a neighbour the walk already moved to.
Centerline::Projection Centerline::walk(const Vec3& x, int hint, int best, Real best_t, Real best_d2) const {
  const int last = static_cast<int>(p_.size()) - 2;
  auto trial = [&](int i, Real& t) { return segment_param(x, i, true, t); };
  if (best <= hint)
    while (best > 0) {
      Real t;
      const Real d2 = trial(best - 1, t);
      if (!(d2 <= best_d2)) break;
      best = best - 1;
      best_t = t;
      best_d2 = d2;
    }
  if (best >= hint)
    while (best < last) {
      Real t;
      const Real d2 = trial(best + 1, t);
      if (!(d2 < best_d2)) break;
      best = best + 1;
      best_t = t;
      best_d2 = d2;
    }
  return projection_on(best, best_t, best_d2);
}

Real Centerline::distance_up_to(const Vec3& x, Real s_max) const {
  int i = segment_of(s_max);
  // The segment holding s_max, cut at it (the last segment may be extended up to s_max).
  Real u;
  Real best = segment_param(x, i, true, u, (s_max - s_[i]) / (s_[i + 1] - s_[i]));
  while (i > 0) {
    const Real d2 = segment_param(x, i - 1, true, u);
    if (!(d2 <= best)) break;
    best = d2;
    --i;
  }
  return std::sqrt(best);
}

}  // namespace braid
