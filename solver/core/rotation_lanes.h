// Rotation matrices of four orientations at once (the internal forces' triads): each
// matrix bitwise Eigen's Quaternion::toRotationMatrix() (the same products and sums, lane
// by lane).  Compiled twice, as corrector_loop.h: inlined where it is used (the baseline
// instruction set) and in rotation_avx.cpp with -mavx and without FMA (used only where
// the CPU has AVX).  Plain doubles and GCC vector types, no Eigen and no inline code with
// external linkage.
#pragma once

namespace braid::lanes {

/// Four doubles, one per lane.
typedef double L4 __attribute__((vector_size(32)));

/// The four-lane build (rotation_avx.cpp); call only where beam_forces_quad_vectorized().
void matrices4_avx(const double* q, double* const out[4]);

namespace {

/// The coefficients of four orientations (4 doubles each: x, y, z, w, Eigen's order) as
/// lanes.
inline void quats4(const double* q, L4& x, L4& y, L4& z, L4& w) {
  for (int j = 0; j < 4; ++j) {
    x[j] = q[4 * j];
    y[j] = q[4 * j + 1];
    z[j] = q[4 * j + 2];
    w[j] = q[4 * j + 3];
  }
}

/// q: four orientations (as quats4); out[j]: the 3 x 3 rotation matrix of q[j],
/// column-major (Eigen's Matrix3d storage).
inline void matrices4(const double* q, double* const out[4]) {
  L4 x, y, z, w;
  quats4(q, x, y, z, w);
  const L4 tx = 2 * x, ty = 2 * y, tz = 2 * z;
  const L4 twx = tx * w, twy = ty * w, twz = tz * w;
  const L4 txx = tx * x, txy = ty * x, txz = tz * x;
  const L4 tyy = ty * y, tyz = tz * y, tzz = tz * z;
  const L4 r00 = 1 - (tyy + tzz), r01 = txy - twz, r02 = txz + twy;
  const L4 r10 = txy + twz, r11 = 1 - (txx + tzz), r12 = tyz - twx;
  const L4 r20 = txz - twy, r21 = tyz + twx, r22 = 1 - (txx + tyy);
  for (int j = 0; j < 4; ++j) {
    double* m = out[j];
    m[0] = r00[j];
    m[1] = r10[j];
    m[2] = r20[j];
    m[3] = r01[j];
    m[4] = r11[j];
    m[5] = r21[j];
    m[6] = r02[j];
    m[7] = r12[j];
    m[8] = r22[j];
  }
}

}  // namespace
}  // namespace braid::lanes
