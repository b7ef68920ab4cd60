// The integrator's predictor over a block of free nodes (integrator.cpp): the positions and
// velocities component by component, and the orientations four nodes at a time.  Compiled
// twice, as corrector_loop.h: inlined in integrator.cpp (the baseline instruction set) and
// in predictor_avx.cpp with -mavx and without FMA (used only where the CPU has AVX).  Every
// value's operations are the same in both builds and the same as rotate_spatial()'s and
// rotate_spatial_pair()'s (rotation.h), so the results are bitwise the same; the check sums
// are 0 or NaN in either association.  Plain doubles and GCC vector types, no Eigen and no
// inline code with external linkage.
#pragma once

#include "core/rotation_lanes.h"

namespace braid::predictor {

struct Arrays {
  const double *x, *v, *a;  ///< position, velocity, acceleration at the step's start
  const double *w, *al;     ///< angular velocity and acceleration at the start
  const double* q;          ///< orientations at the start, 4 per node (x, y, z, w: Eigen's order)
  double *tx, *tv, *tw;     ///< out: predicted position, velocity, angular velocity
  double* tq;               ///< out: predicted orientations (4 per node)
};

struct Coefficients {
  double h, h2, hv;  ///< h, h^2 / 2, the velocity term's step (h or h / 2)
};

/// The four-lane builds (predictor_avx.cpp); call only where beam_forces_quad_vectorized().
void translations_avx(const Arrays& a, const Coefficients& c, int m, double& check);
int rotations_avx(const Arrays& a, const Coefficients& c, int n, double& check);

namespace {

/// x + h v + h^2/2 a, v + hv a, w + hv alpha over m components (3 per node), and the
/// check sum of x - x over the new positions.
inline void translations(const Arrays& p, const Coefficients& c, int m, double& check) {
  const double *x = p.x, *v = p.v, *a = p.a, *w = p.w, *al = p.al;
  double *tx = p.tx, *tv = p.tv, *tw = p.tw;
  const double h = c.h, h2 = c.h2, hv = c.hv;
  double ch = 0;
#pragma omp simd reduction(+ : ch)
  for (int k = 0; k < m; ++k) {
    tx[k] = x[k] + h * v[k] + h2 * a[k];
    tv[k] = v[k] + hv * a[k];
    tw[k] = w[k] + hv * al[k];
    ch += tx[k] - tx[k];
  }
  check += ch;
}

/// The orientations of nodes 0, 1, ... of the block, four at a time: q rotated by theta
/// = h w + h^2/2 alpha (rotate_spatial_pair's series and renormalisation, lane by lane).
/// Stops before the first group where a lane is off the series' range (|theta|^2 >= 1e-4)
/// or its norm's (|n^2 - 1| >= 1e-8), or where fewer than four nodes are left: returns the
/// number of nodes done (a multiple of 4); the caller does the rest node by node.  Adds
/// w - w of the new orientations to `check`.
inline int rotations(const Arrays& p, const Coefficients& c, int n, double& check) {
  using lanes::L4;
  const double *w = p.w, *al = p.al, *q = p.q;
  double* tq = p.tq;
  const double h = c.h, h2 = c.h2;
  int i = 0;
  double ch = 0;
  for (; i + 4 <= n; i += 4) {
    const double* W = w + 3 * i;
    const double* AL = al + 3 * i;
    L4 tx, ty, tz;
    for (int j = 0; j < 4; ++j) {
      tx[j] = h * W[3 * j] + h2 * AL[3 * j];
      ty[j] = h * W[3 * j + 1] + h2 * AL[3 * j + 1];
      tz[j] = h * W[3 * j + 2] + h2 * AL[3 * j + 2];
    }
    const L4 t2 = (tx * tx + ty * ty) + tz * tz;
    if (!(t2[0] < 1e-4 && t2[1] < 1e-4 && t2[2] < 1e-4 && t2[3] < 1e-4)) break;
    const L4 s = 0.5 - t2 * (1.0 / 48 - t2 * (1.0 / 3840 - t2 * (1.0 / 645120)));
    const L4 aw = 1 - t2 * (1.0 / 8 - t2 * (1.0 / 384 - t2 * (1.0 / 46080 - t2 * (1.0 / 10321920))));
    const L4 ax = s * tx, ay = s * ty, az = s * tz;
    L4 bx, by, bz, bw;
    lanes::quats4(q + 4 * i, bx, by, bz, bw);
    L4 rx = (aw * bx + ay * bz) - (az * by - ax * bw);
    L4 ry = (aw * by + ay * bw) + (az * bx - ax * bz);
    L4 rz = (aw * bz - ay * bx) + (az * bw + ax * by);
    L4 rw = (aw * bw - ay * by) - (az * bz + ax * bx);
    const L4 n2 = (rx * rx + rz * rz) + (ry * ry + rw * rw);
    const L4 d = n2 - 1;
    bool near = true;
    for (int j = 0; j < 4; ++j) near = near && (d[j] < 1e-8 && d[j] > -1e-8);
    if (!near) break;
    const L4 f = 0.5 * (3 - n2);
    rx *= f;
    ry *= f;
    rz *= f;
    rw *= f;
    double* T = tq + 4 * i;
    for (int j = 0; j < 4; ++j) {
      T[4 * j] = rx[j];
      T[4 * j + 1] = ry[j];
      T[4 * j + 2] = rz[j];
      T[4 * j + 3] = rw[j];
    }
    const L4 cw = rw - rw;
    ch += (cw[0] + cw[1]) + (cw[2] + cw[3]);
  }
  check += ch;
  return i;
}

}  // namespace
}  // namespace braid::predictor
