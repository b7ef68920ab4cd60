// Finite rotations: rotation vectors, unit quaternions and rotation matrices.
//
// Conventions (used by the whole solver):
//  - A rotation vector theta (angle |theta| [rad] about theta/|theta|) maps to the rotation
//    matrix exp(skew(theta)) (Rodrigues).  log() returns the vector with |theta| <= pi.
//  - Spatial (left) perturbations: R <- exp(skew(w)) R with w a spatial spin vector.  This
//    is how nodal orientations are updated by the integrator and how the beam element
//    defines its variations (Battini & Pacoste 2002, sec. 2).
//  - tangent_inverse(theta) = T_s^{-1}(theta) maps a left spin to the change of the
//    rotation vector:  exp(skew(theta + dtheta)) = exp(skew(dw)) exp(skew(theta)) with
//    dtheta = T_s^{-1}(theta) dw  (Battini & Pacoste 2002, eq. 7; Ibrahimbegovic 1995).
//
// All functions are robust near 0 (Taylor series) and near pi (quaternion-based log).
#pragma once

#include <cmath>

#include "core/types.h"

namespace braid {

/// The skew-symmetric matrix of v: skew(v) a = v x a.
Mat3 skew(const Vec3& v);
/// The axial vector of the skew-symmetric part of A: vee(A) = ½(A32-A23, A13-A31, A21-A12).
Vec3 vee(const Mat3& A);

/// Unit quaternion of a rotation vector.
inline Quat quat_exp(const Vec3& theta);
/// Rotation vector of a unit quaternion, |theta| <= pi (q and -q give the same result).
Vec3 quat_log(const Quat& q);
/// Rotation matrix of a rotation vector (Rodrigues' formula).
Mat3 rotation_exp(const Vec3& theta);
/// Rotation vector of a rotation matrix, |theta| <= pi; accurate near 0 and near pi.
Vec3 rotation_log(const Mat3& R);

/// T_s^{-1}(theta) = c I + (1 - c) e e^T - ½ skew(theta),  c = (t/2) cot(t/2), t = |theta|,
/// e = theta / t.  Singular only at t = 2 pi.
Mat3 tangent_inverse(const Vec3& theta);

/// Rotate q by the spatial rotation vector w: exp(w) * q, renormalised.
inline Quat rotate_spatial(const Quat& q, const Vec3& w);

// Inline: called for every node in every step (the integrator's predictor).
inline Quat quat_exp(const Vec3& theta) {
  const Real t2 = theta.squaredNorm();
  Real s, c;  // sin(t/2)/t and cos(t/2)
  if (t2 < 1e-4) {
    // Taylor series (t < 0.01; the next terms are below 1e-19 relative): no sqrt, sin or
    // cos for the per-step rotation increments, which are far smaller.
    s = Real(0.5) - t2 * (Real(1.0 / 48) - t2 * (Real(1.0 / 3840) - t2 * Real(1.0 / 645120)));
    c = 1 - t2 * (Real(1.0 / 8) - t2 * (Real(1.0 / 384) - t2 * (Real(1.0 / 46080) - t2 * Real(1.0 / 10321920))));
  } else {
    const Real t = std::sqrt(t2);
    s = std::sin(Real(0.5) * t) / t;
    c = std::cos(Real(0.5) * t);
  }
  return Quat(c, s * theta.x(), s * theta.y(), s * theta.z());
}

inline Quat rotate_spatial(const Quat& q, const Vec3& w) {
  Quat r = quat_exp(w) * q;
  // Re-normalise: for |r|^2 = 1 + e with |e| < 1e-8 (always, for unit inputs) one Newton
  // step for 1/sqrt, (3 - |r|^2)/2, is exact to O(e^2) and costs no sqrt or division.
  const Real n2 = r.squaredNorm();
  if (std::abs(n2 - 1) < 1e-8)
    r.coeffs() *= Real(0.5) * (3 - n2);
  else
    r.normalize();
  return r;
}

/// rotate_spatial() of two orientations at once, q[j] by w[j] (j = 0, 1), in the two lanes
/// of an SSE2 register: bitwise rotate_spatial()'s results (the same operations in the
/// same order, including Eigen 3.4's SSE2 quaternion product and its four-term squared
/// norm, (x^2 + z^2) + (y^2 + w^2); tests/core/test_rotation.cpp).  Only on the fast path
/// of both (|w| < 0.01 and the one-step renormalisation): false, with `out` untouched,
/// when a lane is off it; the caller then calls rotate_spatial() for each.
inline bool rotate_spatial_pair(const Quat q[2], const Vec3 w[2], Quat out[2]);

#if defined(__GNUC__) && defined(__SSE2__)
inline bool rotate_spatial_pair(const Quat q[2], const Vec3 w[2], Quat out[2]) {
  typedef double Lanes __attribute__((vector_size(16)));
  const Lanes tx = {w[0].x(), w[1].x()}, ty = {w[0].y(), w[1].y()}, tz = {w[0].z(), w[1].z()};
  const Lanes t2 = (tx * tx + ty * ty) + tz * tz;
  if (!(t2[0] < 1e-4 && t2[1] < 1e-4)) return false;
  // quat_exp's Taylor series, then Eigen's product exp(w) * q (a * b, a = exp(w))
  const Lanes s = Real(0.5) - t2 * (Real(1.0 / 48) - t2 * (Real(1.0 / 3840) - t2 * Real(1.0 / 645120)));
  const Lanes aw = 1 - t2 * (Real(1.0 / 8) - t2 * (Real(1.0 / 384) - t2 * (Real(1.0 / 46080) - t2 * Real(1.0 / 10321920))));
  const Lanes ax = s * tx, ay = s * ty, az = s * tz;
  const Lanes bx = {q[0].x(), q[1].x()}, by = {q[0].y(), q[1].y()}, bz = {q[0].z(), q[1].z()},
              bw = {q[0].w(), q[1].w()};
  Lanes rx = (aw * bx + ay * bz) - (az * by - ax * bw);
  Lanes ry = (aw * by + ay * bw) + (az * bx - ax * bz);
  Lanes rz = (aw * bz - ay * bx) + (az * bw + ax * by);
  Lanes rw = (aw * bw - ay * by) - (az * bz + ax * bx);
  const Lanes n2 = (rx * rx + rz * rz) + (ry * ry + rw * rw);
  if (!(std::abs(n2[0] - 1) < 1e-8 && std::abs(n2[1] - 1) < 1e-8)) return false;
  const Lanes f = Real(0.5) * (3 - n2);
  rx *= f;
  ry *= f;
  rz *= f;
  rw *= f;
  out[0] = Quat(rw[0], rx[0], ry[0], rz[0]);
  out[1] = Quat(rw[1], rx[1], ry[1], rz[1]);
  return true;
}
#else
inline bool rotate_spatial_pair(const Quat*, const Vec3*, Quat*) { return false; }
#endif

}  // namespace braid
