// The corotational beam kernel written once for a lane type T: double (one element),
// Pack2 (two elements in an SSE2 register) or Pack4 (four elements in an AVX register),
// with the GCC/Clang vector extension.  Private to beam_element.cpp, which calls the
// double and Pack2 instances, and beam_kernel_avx.cpp, the only file compiled with -mavx,
// which calls the Pack4 instance (beam_element.cpp dispatches to it at run time).
//
// Every lane performs the same IEEE operations in the same order as the scalar instance,
// so the results are bitwise those of one element at a time: no FMA (neither x86-64's
// baseline nor -mavx has it, so nothing is contracted), and divisions and square roots
// are correctly rounded in every width.
//
// Same algebra as local_deformations / local_energy / local_forces (beam_element.cpp),
// written with reciprocals (divisions dominate otherwise): with S = |dx x q| = l qbar2 one
// division gives 1/l, 1/S and 1/l0, and one division each gives both ends' 1/(1 + cos t)
// and 1/p^2 on the series path.
//
// No Eigen here: the -mavx file must not instantiate inline functions that other files
// also use (the linker keeps one copy of each, which could then be the AVX one).
#pragma once

#include <cmath>

namespace braid::beam_kernel {

#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
#define BRAID_PACK2 1
typedef double Pack2 __attribute__((vector_size(16)));
typedef double Pack4 __attribute__((vector_size(32)));
#endif

/// Lanes of T: 1 for double, else the vector's width.
template <class T>
constexpr int kLanes = static_cast<int>(sizeof(T) / sizeof(double));

// Largest y = tan^2(t/2) of the series path (t up to ~0.39 rad, the usual local
// rotations): the truncation after y^11 is then below 1e-18 relative.
constexpr double kSeriesMaxY = 0.04;

// Inputs and outputs of one lane set.  Matrices column-major (Eigen's layout): R[3 j + i].
template <class T>
struct KernelIn {
  T xa[3], xb[3], Ra[9], Rb[9], th0a[3], th0b[3], l0, EA, GJ, EI;
};
template <class T>
struct KernelOut {
  T f[3], ma[3], mb[3], stretch, bend, twist;  // f = force on a; on b it is -f
};
// Everything up to the local rotations.
template <class T>
struct Frame {
  T r1[3], r2[3], r3[3], q[3], l, inv_l, inv_l0, inv_q2, qbar1, La[9], Lb[9];
};

/// One element's data (plain pointers into Eigen's storage: vectors x, y, z; matrices
/// column-major).
struct ElementRef {
  const double *xa, *xb, *Ra, *Rb, *th0a, *th0b;
  double l0, EA, GJ, EI;
};

#if defined(BRAID_PACK2)
/// The Pack4 instance on the series path (beam_kernel_avx.cpp), element j in lane j:
/// false, with `o` unset, when some lane's end rotation is off it.  Call only where the
/// CPU has AVX.
bool series_kernel_avx4(const ElementRef* const e[4], KernelOut<Pack4>& o);
#endif

namespace {

template <class T>
inline T splat(double c) {
  if constexpr (kLanes<T> == 1) {
    return c;
  } else if constexpr (kLanes<T> == 2) {
    return T{c, c};
  } else {
    return T{c, c, c, c};
  }
}
template <class T>
inline T vsqrt(T x) {
  if constexpr (kLanes<T> == 1) {
    return std::sqrt(x);
  } else if constexpr (kLanes<T> == 2) {
#if defined(__SSE2__)
    return __builtin_ia32_sqrtpd(x);
#else
    return T{std::sqrt(x[0]), std::sqrt(x[1])};
#endif
  } else {
#if defined(__AVX__)
    return __builtin_ia32_sqrtpd256(x);
#else
    return T{std::sqrt(x[0]), std::sqrt(x[1]), std::sqrt(x[2]), std::sqrt(x[3])};
#endif
  }
}
template <class T, class M>
inline bool all_lanes(M m) {
  if constexpr (kLanes<T> == 1) {
    return m;
  } else {
    for (int j = 0; j < kLanes<T>; ++j)
      if (!m[j]) return false;
    return true;
  }
}
// Lane j of v (j = 0 for double), and a T made of f(j) for each lane j.  A T is built and
// returned by value only in the file that computes with it (the vector ABI differs
// between files with and without AVX).
template <class T>
inline double lane(const T& v, int j) {
  if constexpr (kLanes<T> == 1) {
    (void)j;
    return v;
  } else {
    return v[j];
  }
}
template <class T, class F>
inline T gather(F f) {
  if constexpr (kLanes<T> == 1) {
    return f(0);
  } else if constexpr (kLanes<T> == 2) {
    return T{f(0), f(1)};
  } else {
    return T{f(0), f(1), f(2), f(3)};
  }
}

// Element j of `p` into lane j of `in`.
template <class T>
inline void load(const ElementRef* const* p, KernelIn<T>& in) {
  for (int k = 0; k < 3; ++k) {
    in.xa[k] = gather<T>([&](int j) { return p[j]->xa[k]; });
    in.xb[k] = gather<T>([&](int j) { return p[j]->xb[k]; });
    in.th0a[k] = gather<T>([&](int j) { return p[j]->th0a[k]; });
    in.th0b[k] = gather<T>([&](int j) { return p[j]->th0b[k]; });
  }
  for (int k = 0; k < 9; ++k) {
    in.Ra[k] = gather<T>([&](int j) { return p[j]->Ra[k]; });
    in.Rb[k] = gather<T>([&](int j) { return p[j]->Rb[k]; });
  }
  in.l0 = gather<T>([&](int j) { return p[j]->l0; });
  in.EA = gather<T>([&](int j) { return p[j]->EA; });
  in.GJ = gather<T>([&](int j) { return p[j]->GJ; });
  in.EI = gather<T>([&](int j) { return p[j]->EI; });
}
template <class T>
inline T dot3(const T* a, const T* b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
template <class T>
inline void cross3(const T* a, const T* b, T* c) {
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}

// q(y) = sum_{j=0..11} (-y)^j / (2j + 3), by Estrin's scheme: the same 12 terms as
// Horner's rule, but the dependent chain is 5 operations deep instead of 24 (the chain
// was about a third of the kernel's time).
template <class T>
inline T series_q_k(T y) {
  const T y2 = y * y, y4 = y2 * y2;
  const T p0 = splat<T>(1.0 / 3) - splat<T>(1.0 / 5) * y;
  const T p1 = splat<T>(1.0 / 7) - splat<T>(1.0 / 9) * y;
  const T p2 = splat<T>(1.0 / 11) - splat<T>(1.0 / 13) * y;
  const T p3 = splat<T>(1.0 / 15) - splat<T>(1.0 / 17) * y;
  const T p4 = splat<T>(1.0 / 19) - splat<T>(1.0 / 21) * y;
  const T p5 = splat<T>(1.0 / 23) - splat<T>(1.0 / 25) * y;
  return (p0 + y2 * p1) + y4 * ((p2 + y2 * p3) + y4 * (p4 + y2 * p5));
}

template <class T>
inline void element_frame_k(const KernelIn<T>& in, Frame<T>& F) {
  const T half = splat<T>(0.5);
  T dx[3], s3[3];
  for (int k = 0; k < 3; ++k) {
    dx[k] = in.xb[k] - in.xa[k];
    F.q[k] = half * (in.Ra[3 + k] + in.Rb[3 + k]);
  }
  cross3(dx, F.q, s3);
  const T l = vsqrt(dot3(dx, dx)), S = vsqrt(dot3(s3, s3)), l0 = in.l0;
  const T inv = splat<T>(1) / (l * S * l0);
  const T inv_S = l * l0 * inv;
  F.l = l;
  F.inv_l = S * l0 * inv;
  F.inv_l0 = l * S * inv;
  for (int k = 0; k < 3; ++k) {
    F.r1[k] = dx[k] * F.inv_l;
    F.r3[k] = s3[k] * inv_S;
  }
  cross3(F.r3, F.r1, F.r2);
  F.qbar1 = dot3(F.q, F.r1);
  F.inv_q2 = l * inv_S;
  const T* r[3] = {F.r1, F.r2, F.r3};
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) {
      F.La[3 * j + i] = dot3(r[i], in.Ra + 3 * j);
      F.Lb[3 * j + i] = dot3(r[i], in.Rb + 3 * j);
    }
}

// Both ends' log and T_s^{-T} coefficients on the series path (see log_tangent); false
// when some lane's end rotation is outside it (nothing is then set).
template <class T>
inline bool local_logs_series(const Frame<T>& F, T* tha, T& ca, T& da, T* thb, T& cb, T& db) {
  const T half = splat<T>(0.5), one = splat<T>(1);
  const T* La = F.La;
  const T* Lb = F.Lb;
  const T va[3] = {half * (La[5] - La[7]), half * (La[6] - La[2]), half * (La[1] - La[3])};
  const T vb[3] = {half * (Lb[5] - Lb[7]), half * (Lb[6] - Lb[2]), half * (Lb[1] - Lb[3])};
  const T csa = half * (La[0] + La[4] + La[8] - one), csb = half * (Lb[0] + Lb[4] + Lb[8] - one);
  const T zero = splat<T>(0);
  if (!all_lanes<T>((csa > zero) & (csb > zero))) return false;
  const T wa = one + csa, wb = one + csb;
  const T iwab = one / (wa * wb);
  const T iwa = wb * iwab, iwb = wa * iwab;
  const T ya = dot3(va, va) * iwa * iwa, yb = dot3(vb, vb) * iwb * iwb;
  const T ymax = splat<T>(kSeriesMaxY);
  if (!all_lanes<T>((ya < ymax) & (yb < ymax))) return false;
  const T qa = series_q_k(ya), qb = series_q_k(yb);
  const T pa = one - ya * qa, pb = one - yb * qb;
  const T two = splat<T>(2);
  const T ka = two * pa * iwa, kb = two * pb * iwb;
  for (int k = 0; k < 3; ++k) {
    tha[k] = ka * va[k];
    thb[k] = kb * vb[k];
  }
  ca = pa;
  cb = pb;
  const T pa2 = pa * pa, pb2 = pb * pb;
  const T quarter_ipp = splat<T>(0.25) / (pa2 * pb2);
  da = qa * pb2 * quarter_ipp;
  db = qb * pa2 * quarter_ipp;
  return true;
}

// mu = T_s^{-T}(th) m = c m + d (th.m) th + ½ th x m
template <class T>
inline void tangent_k(const T* th, T c, T d, const T* m, T* mu) {
  T x[3];
  cross3(th, m, x);
  const T dm = d * dot3(th, m);
  const T half = splat<T>(0.5);
  for (int k = 0; k < 3; ++k) mu[k] = c * m[k] + dm * th[k] + half * x[k];
}

// Energies, local forces and the nodal forces and moments from the local rotations.
template <class T>
inline void element_tail(const KernelIn<T>& in, const Frame<T>& F, const T* tha, T ca, T da,
                         const T* thb, T cb, T db, KernelOut<T>& o) {
  const T half = splat<T>(0.5), two = splat<T>(2);
  const T u = F.l - in.l0;
  const T Da[3] = {tha[0] - in.th0a[0], tha[1] - in.th0a[1], tha[2] - in.th0a[2]};
  const T Db[3] = {thb[0] - in.th0b[0], thb[1] - in.th0b[1], thb[2] - in.th0b[2]};
  const T tw = Db[0] - Da[0];
  o.stretch = half * in.EA * u * u * F.inv_l0;
  o.twist = half * in.GJ * tw * tw * F.inv_l0;
  const T kb = two * in.EI * F.inv_l0;
  o.bend = kb * (Da[1] * Da[1] + Da[1] * Db[1] + Db[1] * Db[1] + Da[2] * Da[2] + Da[2] * Db[2] +
                 Db[2] * Db[2]);
  const T N = in.EA * u * F.inv_l0;
  const T Tq = in.GJ * tw * F.inv_l0;
  const T ma[3] = {-Tq, kb * (two * Da[1] + Db[1]), kb * (two * Da[2] + Db[2])};
  const T mb[3] = {Tq, kb * (Da[1] + two * Db[1]), kb * (Da[2] + two * Db[2])};
  T mua[3], mub[3];
  tangent_k(tha, ca, da, ma, mua);
  tangent_k(thb, cb, db, mb, mub);
  const T M[3] = {mua[0] + mub[0], mua[1] + mub[1], mua[2] + mub[2]};  // local components
  const T c3 = (M[0] * F.qbar1 * F.inv_q2 + M[1]) * F.inv_l, c2 = M[2] * F.inv_l;
  const T k = half * M[0] * F.inv_q2;
  T xa[3], xb[3];
  cross3(in.Ra + 3, F.r3, xa);
  cross3(in.Rb + 3, F.r3, xb);
  for (int i = 0; i < 3; ++i) {
    o.f[i] = N * F.r1[i] + c3 * F.r3[i] - c2 * F.r2[i];
    o.ma[i] = k * xa[i] - (F.r1[i] * mua[0] + F.r2[i] * mua[1] + F.r3[i] * mua[2]);
    o.mb[i] = k * xb[i] - (F.r1[i] * mub[0] + F.r2[i] * mub[1] + F.r3[i] * mub[2]);
  }
}

// The whole kernel on the series path, element j of `e` in lane j: false, with `o` unset,
// when some lane's end rotation is off it (the caller then takes one element at a time).
template <class T>
inline bool series_kernel(const ElementRef* const* e, KernelOut<T>& o) {
  KernelIn<T> in;
  load(e, in);
  Frame<T> F;
  element_frame_k(in, F);
  T tha[3], thb[3], ca, da, cb, db;
  if (!local_logs_series(F, tha, ca, da, thb, cb, db)) return false;
  element_tail(in, F, tha, ca, da, thb, cb, db, o);
  return true;
}

}  // namespace
}  // namespace braid::beam_kernel
