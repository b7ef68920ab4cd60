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

}  // namespace braid
