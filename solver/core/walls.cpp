#include "core/walls.h"

#include <cmath>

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

SdfWall::SdfWall(std::shared_ptr<const SdfGrid> grid) : grid_(std::move(grid)) {
  if (!grid_) throw InputError("SDF wall: no grid");
  grid_->validate();
}

bool SdfWall::sample(const Vec3& x, Real, WallSample& out) const {
  out.distance = grid_->value_and_normal(x, out.normal);
  out.velocity.setZero();
  return true;
}

TubeWall::TubeWall(Centerline centerline, TubeMotion motion)
    : c_(std::move(centerline)), m_(std::move(motion)) {
  if (!m_.radius || !m_.s_lo || !m_.s_hi) throw InputError("tube wall: radius, s_lo and s_hi are required");
}

bool TubeWall::sample(const Vec3& x, Real t, WallSample& out) const {
  const Centerline::Projection pr = c_.project(x, true);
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
