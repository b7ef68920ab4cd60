// Three segment trials of a centerline projection at once (Centerline::project_from's
// walk: the hint's segment and its two neighbours), each bitwise Centerline's scalar
// segment_param on an interior segment (the same products, sums, quotient and clamp,
// lane by lane).  Compiled twice, as rotation_lanes.h: inlined where it is used (the
// baseline instruction set) and in centerline_avx.cpp with -mavx and without FMA (used
// only where the CPU has AVX).  Plain doubles and GCC vector types, no Eigen and no
// inline code with external linkage.
#pragma once

namespace braid::centerline_lanes {

// `soa`: the segments as structure of arrays, seven arrays `stride` doubles apart: p (x,
// y, z), d = p[i+1] - p[i] (x, y, z) and |d|^2, each padded to hold four doubles from the
// last segment's index - 2 on.

/// The four-lane build (centerline_avx.cpp); call only where beam_forces_quad_vectorized().
void trials3_avx(const double* soa, long stride, int first, const double* x, double* t, double* d2);

namespace {

typedef double L4 __attribute__((vector_size(32)));

// (by reference: a function returning a 32-byte vector would warn of the ABI without AVX)
inline void load4(const double* p, L4& v) { __builtin_memcpy(&v, p, sizeof v); }

/// Segments first, first + 1, first + 2 of `soa` (interior: t clamped to [0, 1]) against
/// the point x (3 doubles): their parameters t[0..2] and squared distances d2[0..2] (lane 3
/// is the next segment's or padding, unused).
inline void trials3(const double* soa, long stride, int first, const double* x, double* t, double* d2) {
  L4 px, py, pz, dx, dy, dz, dd;
  const double* c = soa + first;
  load4(c, px);
  load4(c + stride, py);
  load4(c + 2 * stride, pz);
  load4(c + 3 * stride, dx);
  load4(c + 4 * stride, dy);
  load4(c + 5 * stride, dz);
  load4(c + 6 * stride, dd);
  const double x0 = x[0], x1 = x[1], x2 = x[2];
  // t = (x - p).dot(d) / |d|^2, then std::clamp(t, 0, 1) (a NaN stays NaN)
  L4 u = ((x0 - px) * dx + (x1 - py) * dy + (x2 - pz) * dz) / dd;
  const L4 zero = {0, 0, 0, 0}, one = {1, 1, 1, 1};
  u = u < zero ? zero : (one < u ? one : u);
  // |x - (p + t d)|^2
  const L4 rx = x0 - (px + u * dx), ry = x1 - (py + u * dy), rz = x2 - (pz + u * dz);
  const L4 r2 = rx * rx + ry * ry + rz * rz;
  for (int j = 0; j < 3; ++j) {
    t[j] = u[j];
    d2[j] = r2[j];
  }
}

}  // namespace
}  // namespace braid::centerline_lanes
