#include "core/walls.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/errors.h"

namespace braid {

Vec3 any_perpendicular(const Vec3& a) {
  const Vec3 u = std::abs(a.x()) < 0.9 * a.norm() ? Vec3::UnitX() : Vec3::UnitY();
  return a.cross(u).normalized();
}

PlaneWall::PlaneWall(const Vec3& point, const Vec3& normal, const Vec3& velocity)
    : p_(point), v_(velocity) {
  if (!(normal.norm() > 0)) throw InputError("plane wall: normal must be non-zero");
  n_ = normal.normalized();
}

bool PlaneWall::sample(const Vec3& x, Real t, WallSample& out) const {
  out.distance = (x - p_ - t * v_).dot(n_);
  out.normal = n_;
  out.velocity = v_;
  return true;
}

CylinderWall::CylinderWall(const Vec3& point, const Vec3& axis, Real radius, Side side)
    : p_(point), R_(radius), side_(side) {
  if (!(axis.norm() > 0)) throw InputError("cylinder wall: axis must be non-zero");
  if (!(radius > 0)) throw InputError("cylinder wall: radius must be > 0");
  a_ = axis.normalized();
}

bool CylinderWall::sample(const Vec3& x, Real, WallSample& out) const {
  const Vec3 r = x - p_;
  const Vec3 radial = r - r.dot(a_) * a_;
  const Real rho = radial.norm();
  const Vec3 er = rho > 0 ? Vec3(radial / rho) : any_perpendicular(a_);
  if (side_ == Side::kInside) {
    out.distance = R_ - rho;
    out.normal = -er;
  } else {
    out.distance = rho - R_;
    out.normal = er;
  }
  out.velocity.setZero();
  return true;
}

SdfWall::SdfWall(std::shared_ptr<const SdfGrid> grid, SdfGrid::Normal normal) : grid_(std::move(grid)), normal_(normal) {
  if (!grid_) throw InputError("SDF wall: no grid");
  grid_->validate();
  const SdfGrid& g = *grid_;
  Real slope[3] = {0, 0, 0};
  for (int i = 0; i < g.dims[0]; ++i)
    for (int j = 0; j < g.dims[1]; ++j)
      for (int k = 0; k < g.dims[2]; ++k) {
        const Real v = g.values[g.index(i, j, k)];
        if (i + 1 < g.dims[0]) slope[0] = std::max(slope[0], std::abs(g.values[g.index(i + 1, j, k)] - v));
        if (j + 1 < g.dims[1]) slope[1] = std::max(slope[1], std::abs(g.values[g.index(i, j + 1, k)] - v));
        if (k + 1 < g.dims[2]) slope[2] = std::max(slope[2], std::abs(g.values[g.index(i, j, k + 1)] - v));
      }
  lipschitz_ = std::sqrt(slope[0] * slope[0] + slope[1] * slope[1] + slope[2] * slope[2]) / g.spacing + 1;
  if (!std::isfinite(lipschitz_)) throw InputError("SDF wall: the grid has non-finite values");
}

void SdfWall::bind_nodes(int num_nodes) const { bound_.assign(num_nodes, NodeBound()); }

bool SdfWall::sample(const Vec3& x, Real, WallSample& out) const {
  out.distance = grid_->value_and_normal(x, out.normal, normal_, &out.gradient_norm);
  out.velocity.setZero();
  return true;
}

namespace {
// How far the last value exceeds reach, less a margin for rounding [m].
inline Real room_of(Real value, Real reach) { return value - reach - 1e-9 * (std::abs(value) + std::abs(reach)); }
}  // namespace

bool SdfWall::quiet_ball(int node, Real reach, Vec3& center, Real& radius2) const {
  if (node < 0 || node >= static_cast<int>(bound_.size())) return false;
  const NodeBound& nb = bound_[node];
  const Real room = room_of(nb.value, reach);
  if (!(room > 0)) return false;
  center = nb.x;
  radius2 = (room / lipschitz_) * (room / lipschitz_) * (1 - 1e-12);
  return radius2 > 0;
}

bool SdfWall::sample_node(int node, const Vec3& x, Real t, Real reach, WallSample& out) const {
  NodeBound* nb = node >= 0 && node < static_cast<int>(bound_.size()) ? &bound_[node] : nullptr;
  if (nb) {
    const Real room = room_of(nb->value, reach);
    if (room > 0) {
      const Real moved2 = (x - nb->x).squaredNorm();
      if (lipschitz_ * lipschitz_ * moved2 < room * room) {
        out.distance = nb->value - room;  // > reach and <= value - L |x - x_last|: a lower bound
        return true;
      }
    }
  }
  out.distance = grid_->value(x);
  if (nb) *nb = NodeBound{x, out.distance};
  if (out.distance > reach) return true;
  return sample(x, t, out);
}

namespace {
constexpr int kChunk = 8;  // segments per bounding sphere
}

TubeWall::TubeWall(Centerline centerline, TubeMotion motion)
    : c_(std::move(centerline)), m_(std::move(motion)) {
  if (!m_.radius || !m_.s_lo || !m_.s_hi) throw InputError("tube wall: radius, s_lo and s_hi are required");
  const auto& p = c_.points();
  const int n = static_cast<int>(p.size()) - 1;  // segments
  for (int c0 = 0; c0 < n; c0 += kChunk) {
    const int c1 = std::min(n, c0 + kChunk);  // segments c0..c1-1, points c0..c1
    Vec3 lo = p[c0], hi = p[c0];
    for (int i = c0; i <= c1; ++i) {
      lo = lo.cwiseMin(p[i]);
      hi = hi.cwiseMax(p[i]);
    }
    const Vec3 c = 0.5 * (lo + hi);
    Real r = 0;
    for (int i = c0; i <= c1; ++i) r = std::max(r, (p[i] - c).norm());
    chunk_center_.push_back(c);
    chunk_radius_.push_back(r * (1 + 1e-12));
  }
}

Centerline::Projection TubeWall::project(const Vec3& x) const {
  const auto& p = c_.points();
  const auto& sv = c_.s();
  const int n = static_cast<int>(p.size()) - 1;
  Centerline::Projection best;
  best.distance = std::numeric_limits<Real>::infinity();
  // Same arithmetic as Centerline::project; ties go to the lower segment index.
  auto try_segment = [&](int i) {
    const Vec3 d = p[i + 1] - p[i];
    Real t = (x - p[i]).dot(d) / d.squaredNorm();
    const Real lo = i == 0 ? -std::numeric_limits<Real>::infinity() : 0;
    const Real hi = i == n - 1 ? std::numeric_limits<Real>::infinity() : 1;
    t = std::clamp(t, lo, hi);
    const Vec3 c = p[i] + t * d;
    const Real dist = (x - c).norm();
    if (dist < best.distance || (dist == best.distance && i < best.segment)) {
      best.distance = dist;
      best.point = c;
      best.segment = i;
      best.s = sv[i] + t * (sv[i + 1] - sv[i]);
    }
  };
  const int nc = static_cast<int>(chunk_center_.size());
  auto scan_chunk = [&](int c) {
    for (int i = c * kChunk; i < std::min(n, (c + 1) * kChunk); ++i) try_segment(i);
  };
  // The end segments are extended to infinity: always test them (outside any sphere).
  try_segment(0);
  if (n > 1) try_segment(n - 1);
  int nearest = 0;
  Real dmin = std::numeric_limits<Real>::infinity();
  for (int c = 0; c < nc; ++c) {
    const Real d = (x - chunk_center_[c]).norm();
    if (d < dmin) {
      dmin = d;
      nearest = c;
    }
  }
  scan_chunk(nearest);
  for (int c = 0; c < nc; ++c)
    if (c != nearest && (x - chunk_center_[c]).norm() - chunk_radius_[c] <= best.distance) scan_chunk(c);
  return best;
}

bool TubeWall::sample(const Vec3& x, Real t, WallSample& out) const {
  const Centerline::Projection pr = project(x);
  if (pr.s < m_.s_lo(t) || pr.s > m_.s_hi(t)) return false;
  const Vec3 tangent = c_.tangent(pr.s);
  // Exact normal of the polyline tube: from the closest centerline point to x.
  const Vec3 er = pr.distance > 0 ? Vec3((x - pr.point) / pr.distance) : any_perpendicular(tangent);
  const Real r = m_.radius(t);
  out.distance = r - pr.distance;
  out.normal = -er;
  Real rdot;
  if (m_.radius_rate) {
    rdot = m_.radius_rate(t);
  } else {
    const Real h = m_.radius_rate_step;
    rdot = (m_.radius(t + h) - m_.radius(t - h)) / (2 * h);
  }
  out.velocity = rdot * er + (m_.axial_speed ? m_.axial_speed(t) : Real(0)) * tangent;
  return true;
}

}  // namespace braid
