#include "core/rotation.h"

#include <cmath>

namespace braid {

Mat3 skew(const Vec3& v) {
  Mat3 S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

Vec3 vee(const Mat3& A) {
  return Vec3(A(2, 1) - A(1, 2), A(0, 2) - A(2, 0), A(1, 0) - A(0, 1)) * Real(0.5);
}

Quat quat_exp(const Vec3& theta) {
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

Vec3 quat_log(const Quat& qin) {
  // Use the hemisphere w >= 0 so the angle is in [0, pi].
  Quat q = qin;
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  const Vec3 u = q.vec();
  const Real sn = u.norm();           // sin(t/2)
  const Real half = std::atan2(sn, q.w());  // t/2 in [0, pi/2], accurate everywhere
  if (sn < 1e-8) return u * (2 / q.w()) * (1 - sn * sn / (3 * q.w() * q.w()));  // 2 atan(x)/sn
  return u * (2 * half / sn);
}

Mat3 rotation_exp(const Vec3& theta) {
  const Real t2 = theta.squaredNorm();
  Real a, b;  // sin t / t, (1 - cos t)/t^2
  if (t2 < 1e-8) {
    a = 1 - t2 / 6;
    b = Real(0.5) - t2 / 24;
  } else {
    const Real t = std::sqrt(t2);
    a = std::sin(t) / t;
    b = (1 - std::cos(t)) / t2;
  }
  const Mat3 S = skew(theta);
  return Mat3::Identity() + a * S + b * S * S;
}

Vec3 rotation_log(const Mat3& R) {
  // Eigen's matrix -> quaternion conversion picks the largest diagonal pivot, so it is
  // accurate near pi; quat_log is accurate near 0.
  return quat_log(Quat(R));
}

Mat3 tangent_inverse(const Vec3& theta) {
  const Real t2 = theta.squaredNorm();
  Real c, d;  // c = (t/2)cot(t/2), d = (1 - c)/t^2
  if (t2 < 1e-6) {
    c = 1 - t2 / 12 - t2 * t2 / 720;
    d = Real(1) / 12 + t2 / 720;
  } else {
    const Real t = std::sqrt(t2);
    c = Real(0.5) * t / std::tan(Real(0.5) * t);
    d = (1 - c) / t2;
  }
  return c * Mat3::Identity() + d * theta * theta.transpose() - Real(0.5) * skew(theta);
}

Quat rotate_spatial(const Quat& q, const Vec3& w) {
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

}  // namespace braid
