// The integrator's corrector over the components of a block of free nodes (integrator.cpp):
// new velocities, accelerations, the error terms' squares and the damping work's products,
// component by component, and the finiteness checks as sums of x - x.  Compiled twice: in
// integrator.cpp for the baseline instruction set (two lanes with SSE2) and in
// corrector_avx.cpp with -mavx and without FMA (four lanes; used only where the CPU has
// AVX).  Every component's operations are the same in both, so the results are bitwise the
// same; the check sums are 0 or NaN in either association.  Plain doubles, no Eigen and no
// inline code with external linkage, so that nothing compiled with -mavx can be shared with
// the rest of the program.
#pragma once

namespace braid::corrector {

struct Arrays {
  const double *F, *M;           ///< trial forces and moments
  const double *V, *A, *X;       ///< velocity, acceleration, position at the step's start
  const double *W, *AL;          ///< angular velocity and acceleration at the start
  const double *TX;              ///< predicted position
  const double *fm, *mj;         ///< M^-1 f and J^-1 m
  double *TV, *TW, *A1, *AL1;    ///< out: new velocities and accelerations
  double *sq, *sqr, *sd, *sdr;   ///< out: squared acceleration changes, damping-work products
};

struct Coefficients {
  double hh, h, h2, damp, psi;  ///< h / 2, h, h^2 / 2, 1 / (1 + psi h / 2), psi
};

/// The four-lane build (corrector_avx.cpp); where the AVX files are not compiled in
/// (other compilers and processors) the baseline build.  Call only where
/// beam_forces_quad_vectorized() (the CPU has AVX, the AVX files are built).
void components_avx(const Arrays& a, const Coefficients& c, int m, double& check_force, double& check_state);

namespace {

inline void components(const Arrays& a, const Coefficients& c, int m, double& check_force, double& check_state) {
  // the pointers and coefficients as locals: the stores cannot then change them
  const double *F = a.F, *M = a.M, *V = a.V, *A = a.A, *X = a.X, *W = a.W, *AL = a.AL, *TX = a.TX;
  const double *fm = a.fm, *mj = a.mj;
  double *TV = a.TV, *TW = a.TW, *A1 = a.A1, *AL1 = a.AL1, *sq = a.sq, *sqr = a.sqr, *sd = a.sd, *sdr = a.sdr;
  const double hh = c.hh, h = c.h, h2 = c.h2, damp = c.damp, psi = c.psi;
  double cf = 0, cs = 0;
#pragma omp simd reduction(+ : cf, cs)
  for (int j = 0; j < m; ++j) {
    cf += (F[j] - F[j]) + (M[j] - M[j]);
    const double v1 = (V[j] + hh * (A[j] + fm[j])) * damp;
    TV[j] = v1;
    const double an = fm[j] - psi * v1;
    A1[j] = an;
    const double da = an - A[j];
    sq[j] = da * da;
    sd[j] = (V[j] + v1) * (TX[j] - X[j]);
    const double w1 = (W[j] + hh * (AL[j] + mj[j])) * damp;
    TW[j] = w1;
    const double aln = mj[j] - psi * w1;
    AL1[j] = aln;
    const double dal = aln - AL[j];
    sqr[j] = dal * dal;
    sdr[j] = (W[j] + w1) * (h * W[j] + h2 * AL[j]);
    cs += (v1 - v1) + (w1 - w1);
  }
  check_force = cf;
  check_state = cs;
}

}  // namespace

}  // namespace braid::corrector
