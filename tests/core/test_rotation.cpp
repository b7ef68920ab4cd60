// Rotations: exp/log round trips near 0, generic and near pi; the tangent operator.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/beam_element.h"
#include "core/rotation.h"
#include "core/rotation_lanes.h"

using namespace braid;

TEST(Rotation, ExpLogRoundTripAllAngles) {
  std::mt19937 rng(3);
  std::normal_distribution<Real> n01;
  const Real angles[] = {0.0, 1e-12, 1e-7, 1e-3, 0.5, 2.0, 3.0, M_PI - 1e-6, M_PI - 1e-9};
  for (Real a : angles) {
    for (int k = 0; k < 20; ++k) {
      const Vec3 axis = Vec3(n01(rng), n01(rng), n01(rng)).normalized();
      const Vec3 th = a * axis;
      const Mat3 R = rotation_exp(th);
      EXPECT_LT((R.transpose() * R - Mat3::Identity()).norm(), 1e-14);
      EXPECT_LT((rotation_log(R) - th).norm(), 1e-9 + 1e-12 * a) << "angle " << a;
      EXPECT_LT((quat_log(quat_exp(th)) - th).norm(), 1e-12 * (1 + a)) << "angle " << a;
      EXPECT_LT((quat_exp(th).toRotationMatrix() - R).norm(), 1e-14);
    }
  }
}

TEST(Rotation, LogAtExactlyPi) {
  const Vec3 th = M_PI * Vec3(1, 2, 2) / 3;
  const Vec3 l = rotation_log(rotation_exp(th));
  EXPECT_NEAR(l.norm(), M_PI, 1e-12);
  EXPECT_LT(std::min((l - th).norm(), (l + th).norm()), 1e-7);
}

TEST(Rotation, TangentInverseMatchesLeftPerturbation) {
  // log(exp(h w) exp(th)) - th = h T^{-1}(th) w + O(h^2); central difference.
  std::mt19937 rng(5);
  std::normal_distribution<Real> n01;
  for (Real a : {1e-5, 0.3, 1.5, 2.8}) {
    const Vec3 th = a * Vec3(n01(rng), n01(rng), n01(rng)).normalized();
    const Mat3 R = rotation_exp(th);
    const Mat3 T = tangent_inverse(th);
    const Real h = 1e-6;
    for (int i = 0; i < 3; ++i) {
      const Vec3 w = Vec3::Unit(i);
      const Vec3 fd = (rotation_log(rotation_exp(h * w) * R) - rotation_log(rotation_exp(-h * w) * R)) / (2 * h);
      EXPECT_LT((fd - T.col(i)).norm(), 1e-7) << "angle " << a;
    }
  }
}

TEST(Rotation, SkewVee) {
  const Vec3 a(1, -2, 3), b(0.5, 4, -1);
  EXPECT_LT((skew(a) * b - a.cross(b)).norm(), 1e-15);
  EXPECT_LT((vee(skew(a)) - a).norm(), 1e-15);
}

// quat_exp's series branch (t < 0.01) against sin/cos in long double, on both sides of
// the switch; and rotate_spatial keeps unit length to rounding over a million updates.
TEST(Rotation, ExpSeriesBranchIsExactToRounding) {
  for (Real t : {1e-9, 1e-5, 1e-3, 5e-3, 0.0099999, 0.0100001, 0.02}) {
    const Vec3 th = t * Vec3(2, -1, 2) / 3;
    const Quat q = quat_exp(th);
    const long double lt = t;
    const long double c = std::cos(lt / 2), s = std::sin(lt / 2) / lt;
    EXPECT_NEAR(q.w(), static_cast<Real>(c), 2e-16) << "t = " << t;
    for (int i = 0; i < 3; ++i)
      EXPECT_NEAR(q.vec()(i), static_cast<Real>(s * th(i)), 2e-16 * std::abs(th(i)) + 1e-300) << "t = " << t;
  }
  Quat q = Quat::Identity();
  const Vec3 w(3e-5, -1e-5, 2e-5);
  for (int i = 0; i < 1000000; ++i) q = rotate_spatial(q, w);
  EXPECT_NEAR(q.squaredNorm(), 1.0, 1e-14);
  // one million equal increments = one rotation by 1e6 w
  EXPECT_LT((q.toRotationMatrix() - rotation_exp(1e6 * w)).norm(), 1e-9);
}

// rotate_spatial_pair() is rotate_spatial() for two orientations at once, bitwise: over
// random unit quaternions (slightly off unit, as after many steps) and increments from 1e-9
// to beyond the series branch (|w| up to ~0.03), every pair it takes equals the one-at-a-time
// result in all four coefficients; it declines (false, `out` untouched) exactly when a lane
// is off the fast path, and takes most pairs of the integrator's size (|w| ~ 1e-4).
TEST(Rotation, PairIsBitwiseTheSingleRotation) {
  std::mt19937 rng(11);
  std::normal_distribution<Real> n01;
  long taken = 0, small_pairs = 0, small_taken = 0;
  for (int k = 0; k < 200000; ++k) {
    Quat q[2];
    Vec3 w[2];
    const Real scale = std::pow(10.0, -9 + (k % 8));  // 1e-9 ... 1e-2
    for (int j = 0; j < 2; ++j) {
      q[j] = Quat(n01(rng), n01(rng), n01(rng), n01(rng)).normalized();
      q[j].coeffs() *= 1 + 1e-12 * n01(rng);
      w[j] = scale * Vec3(n01(rng), n01(rng), n01(rng));
    }
    Quat out[2] = {Quat(2, 0, 0, 0), Quat(2, 0, 0, 0)};
    const bool ok = rotate_spatial_pair(q, w, out);
    const bool fast = w[0].squaredNorm() < 1e-4 && w[1].squaredNorm() < 1e-4;
    ASSERT_EQ(ok, fast) << "k " << k << ", |w| " << w[0].norm() << " " << w[1].norm();
    if (scale <= 1e-4) {
      ++small_pairs;
      small_taken += ok;
    }
    if (!ok) {
      EXPECT_EQ(out[0].w(), 2);
      continue;
    }
    ++taken;
    for (int j = 0; j < 2; ++j) {
      const Quat r = rotate_spatial(q[j], w[j]);
      ASSERT_EQ(r.coeffs(), out[j].coeffs()) << "k " << k << ", lane " << j;
    }
  }
  EXPECT_GT(taken, 150000);
  EXPECT_EQ(small_taken, small_pairs);
}

// Four rotation matrices at once (rotation_lanes.h, the internal forces' triads), in both
// builds: bitwise Eigen's toRotationMatrix() of each orientation, unit or not.
TEST(Rotation, FourMatricesAreBitwiseToRotationMatrix) {
  std::mt19937 rng(13);
  std::normal_distribution<Real> n01;
  const bool avx = beam_forces_quad_vectorized();
  for (int k = 0; k < 20000; ++k) {
    Quat q[4];
    for (Quat& r : q) {
      r = Quat(n01(rng), n01(rng), n01(rng), n01(rng)).normalized();
      if (k % 3 == 0) r.coeffs() *= 1 + 1e-3 * n01(rng);  // off unit norm
    }
    for (int build = 0; build < (avx ? 2 : 1); ++build) {
      Mat3 m[4];
      double* const out[4] = {m[0].data(), m[1].data(), m[2].data(), m[3].data()};
      if (build == 0)
        lanes::matrices4(q[0].coeffs().data(), out);
      else
        lanes::matrices4_avx(q[0].coeffs().data(), out);
      for (int j = 0; j < 4; ++j) ASSERT_EQ(m[j], q[j].toRotationMatrix()) << "k " << k << ", lane " << j << ", build " << build;
    }
  }
}
