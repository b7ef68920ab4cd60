// Concrete rigid walls (wall.h): an analytic plane, the inside or outside of a cylinder,
// a grid SDF (the artery, paper eq. 5), and a tube of time-dependent radius around a
// centerline that acts only on a range of its arc length (the catheter).
// Every sample() is const and thread-safe; all lengths [m], times [s].
#pragma once

#include <functional>
#include <limits>
#include <memory>
#include <vector>

#include "core/centerline.h"
#include "core/sdf_grid.h"
#include "core/wall.h"

namespace braid {

/// Half-space: free side {(x - p(t)) . n > 0}, p(t) = point + velocity t.
class PlaneWall : public Wall {
 public:
  PlaneWall(const Vec3& point, const Vec3& normal, const Vec3& velocity = Vec3::Zero());
  bool sample(const Vec3& x, Real t, WallSample& out) const override;

 private:
  Vec3 p_, n_, v_;
};

/// Infinite circular cylinder (axis through `point` along `axis`, radius R).
/// kInside: wires live inside (distance R - rho, normal towards the axis).
/// kOutside: wires live outside (distance rho - R, normal away from the axis).
class CylinderWall : public Wall {
 public:
  enum class Side { kInside, kOutside };
  CylinderWall(const Vec3& point, const Vec3& axis, Real radius, Side side);
  bool sample(const Vec3& x, Real t, WallSample& out) const override;

 private:
  Vec3 p_, a_;
  Real R_;
  Side side_;
};

/// A grid SDF, positive in the lumen (sdf_grid.h, including its outside-the-grid rule).
/// Static wall: velocity 0.
class SdfWall : public Wall {
 public:
  explicit SdfWall(std::shared_ptr<const SdfGrid> grid, SdfGrid::Normal normal = SdfGrid::Normal::kInterpolated);
  bool sample(const Vec3& x, Real t, WallSample& out) const override;
  /// Farther than `reach` from the wall: no gradient, and for a bound node (bind_nodes)
  /// often not even the value.  Each bound node keeps the point and value of its last
  /// interpolation; while value - L |x - x_last| (L = lipschitz()) still exceeds `reach`
  /// (with a 1e-9 relative margin for rounding), the node cannot touch the wall and
  /// out.distance is set to a lower bound just above reach, without a grid lookup.
  /// Otherwise the value
  /// (and, within reach, the normal) are exactly sample()'s.
  bool sample_node(int node, const Vec3& x, Real t, Real reach, WallSample& out) const override;
  void bind_nodes(int num_nodes) const override;
  /// The ball of the bound above: centre x_last, radius (value - reach - margin) / L,
  /// shrunk by 1e-12 so that every point inside passes sample_node()'s own test.
  bool has_quiet_balls() const override { return true; }
  bool quiet_ball(int node, Real reach, Vec3& center, Real& radius2) const override;
  const SdfGrid& grid() const { return *grid_; }
  /// A Lipschitz constant of the interpolated field, outside rule included:
  /// |value(x) - value(y)| <= L |x - y|, with L = sqrt(Lx^2 + Ly^2 + Lz^2) + 1 and L_a the
  /// largest |difference| / h of neighbouring grid values along axis a (an exact distance
  /// grid has L_a <= 1).  Trilinear interpolation bounds each partial derivative by L_a;
  /// the outside rule subtracts the distance to the box, which adds at most 1.
  Real lipschitz() const { return lipschitz_; }

 private:
  struct NodeBound {
    Vec3 x = Vec3::Zero();
    Real value = -std::numeric_limits<Real>::infinity();  // -inf: none yet
  };
  std::shared_ptr<const SdfGrid> grid_;
  SdfGrid::Normal normal_;
  Real lipschitz_ = 0;
  mutable std::vector<NodeBound> bound_;  ///< per bound node: last interpolated point and value
};

/// Motion of a tube wall: all functions of time t [s].
struct TubeMotion {
  std::function<Real(Real)> radius;          ///< inner radius r(t) [m]
  std::function<Real(Real)> s_lo;            ///< lower end of the active s-range [m]
  std::function<Real(Real)> s_hi;            ///< upper end of the active s-range [m]
  /// Axial velocity of the tube material along the centerline tangent [m/s] (e.g. a
  /// catheter being pulled back); empty = 0.
  std::function<Real(Real)> axial_speed;
  /// dr/dt [m/s]; empty = central difference of radius() with step radius_rate_step.
  std::function<Real(Real)> radius_rate;
  Real radius_rate_step = 1e-6;  ///< [s]
};

/// Free inside a tube of radius r(t) around a centerline; acts only where the node's
/// projection s onto the centerline lies in [s_lo(t), s_hi(t)] (sample() returns false
/// elsewhere).  distance = r - rho (rho = distance to the centerline, ends extended
/// linearly), normal towards the centerline, wall velocity = dr/dt * (radial outward) +
/// axial_speed * tangent(s).
/// The projection equals Centerline::project(x, true) but prunes segments with bounding
/// spheres of chunks of 8 segments (cost ~ M/4 + a few chunks instead of M).
class TubeWall : public Wall {
 public:
  TubeWall(Centerline centerline, TubeMotion motion);
  bool sample(const Vec3& x, Real t, WallSample& out) const override;
  const Centerline& centerline() const { return c_; }
  const TubeMotion& motion() const { return m_; }
  /// Closest point on the (end-extended) centerline.
  Centerline::Projection project(const Vec3& x) const;

 private:
  Centerline c_;
  TubeMotion m_;
  std::vector<Vec3> chunk_center_;
  std::vector<Real> chunk_radius_;
};

/// A unit vector perpendicular to a (|a| > 0).
Vec3 any_perpendicular(const Vec3& a);

}  // namespace braid
