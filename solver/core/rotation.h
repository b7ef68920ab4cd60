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

#include "core/types.h"

namespace braid {

/// The skew-symmetric matrix of v: skew(v) a = v x a.
Mat3 skew(const Vec3& v);
/// The axial vector of the skew-symmetric part of A: vee(A) = ½(A32-A23, A13-A31, A21-A12).
Vec3 vee(const Mat3& A);

/// Unit quaternion of a rotation vector.
Quat quat_exp(const Vec3& theta);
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
Quat rotate_spatial(const Quat& q, const Vec3& w);

}  // namespace braid
