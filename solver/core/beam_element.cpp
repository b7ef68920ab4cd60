// Corotational beam element, see beam_element.h for the formulation.
//
// Derivation of the fast kernel (equivalent to -B f_l):
//   dE = N du + m_a.dth_a + m_b.dth_b
//      = N r1.d + mu_a.dw_a + mu_b.dw_b - (mu_a + mu_b).dw_r,   d = dx_b - dx_a,
//   mu = R_r T_s^{-T}(th) m  (spatial).  With M = R_r^T (mu_a + mu_b) and the element spin
//   (Battini & Pacoste 2002, the G matrix; qb1, qb2 the local components of q):
//     wr1 = [½ dw_a.(q_a x r3) + ½ dw_b.(q_b x r3) - (qb1/l) r3.d] / qb2
//     wr2 = -r3.d / l,   wr3 = r2.d / l
//   one gets dE/dx_b = -dE/dx_a = h = N r1 + (M1 qb1/(qb2 l) + M2/l) r3 - (M3/l) r2,
//   dE/dw_a = mu_a - M1/(2 qb2) (q_a x r3), and the same for b.
#include "core/beam_element.h"

#include <cmath>
#include <type_traits>

#include "core/rotation.h"

namespace braid {
namespace {

// The kernel is written once for a lane type T: Real (one element) or Pack2 (two elements
// in the two lanes of an SSE2 register, GCC/Clang vector extension); see beam_forces_pair.
#if defined(__GNUC__)
#define BRAID_PACK2 1
typedef double Pack2 __attribute__((vector_size(16)));
#endif
template <class T>
constexpr bool kScalar = std::is_same_v<T, Real>;

template <class T>
inline T splat(Real c) {
  if constexpr (kScalar<T>) {
    return c;
  } else {
    return T{c, c};
  }
}
template <class T>
inline T vsqrt(T x) {
  if constexpr (kScalar<T>) {
    return std::sqrt(x);
  } else {
#if defined(__SSE2__)
    return __builtin_ia32_sqrtpd(x);
#else
    return T{std::sqrt(x[0]), std::sqrt(x[1])};
#endif
  }
}
template <class T, class M>
inline bool all_lanes(M m) {
  if constexpr (kScalar<T>) {
    return m;
  } else {
    return m[0] && m[1];
  }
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

// Lane j of v (j = 0 for Real), and a T made of f(j) for each lane j.
template <class T>
inline Real lane(const T& v, int j) {
  if constexpr (kScalar<T>) {
    (void)j;
    return v;
  } else {
    return v[j];
  }
}
template <class T, class F>
inline T gather(F f) {
  if constexpr (kScalar<T>) {
    return f(0);
  } else {
    return T{f(0), f(1)};
  }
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

// Largest y = tan^2(t/2) of the series path (t up to ~0.39 rad, the usual local
// rotations): the truncation after y^11 is then below 1e-18 relative.
constexpr Real kSeriesMaxY = 0.04;

// Rotation vector of a local rotation Rl and the coefficients of T_s^{-1}:
// c = (t/2) cot(t/2), d = (1 - c)/t^2.
// Series path: with x = tan(t/2) = s/(1 + cos t), s = sin t, y = x^2, the series
// p(y) = atan(x)/x = 1 - y q(y) gives c = p, theta = (2p/(1 + cos t)) v and d = q/(4 p^2):
// no sqrt, no atan2, no cancellation as t -> 0.
// Otherwise atan2 on the skew part, and near pi the quaternion-based log.
inline void log_tangent(const Mat3& Rl, Vec3& th, Real& c, Real& d) {
  const Vec3 v = Real(0.5) * Vec3(Rl(2, 1) - Rl(1, 2), Rl(0, 2) - Rl(2, 0), Rl(1, 0) - Rl(0, 1));
  const Real cs = Real(0.5) * (Rl(0, 0) + Rl(1, 1) + Rl(2, 2) - 1);  // cos t
  const Real s2 = v.squaredNorm();
  const Real w = 1 + cs;
  if (cs > 0) {
    const Real iw = 1 / w;
    const Real y = s2 * iw * iw;
    if (y < kSeriesMaxY) {
      const Real q = series_q_k(y);
      const Real p = 1 - y * q;
      th = (2 * p * iw) * v;
      c = p;
      d = q / (4 * p * p);
      return;
    }
  }
  Real t;
  if (cs > Real(-0.99)) {
    const Real s = std::sqrt(s2);
    const Real inv_s = 1 / s;
    t = std::atan2(s, cs);
    th = (t * inv_s) * v;
    c = Real(0.5) * t * w * inv_s;
  } else {
    th = rotation_log(Rl);
    t = th.norm();
    c = Real(0.5) * t / std::tan(Real(0.5) * t);
  }
  d = (1 - c) / (t * t);
}

using Vec7 = Eigen::Matrix<Real, 7, 1>;

inline void local_energy(const Section& s, Real l0, const Vec7& loc, Real& stretch, Real& bend,
                         Real& twist) {
  stretch = Real(0.5) * s.EA * loc(0) * loc(0) / l0;
  const Real tw = loc(4) - loc(1);
  twist = Real(0.5) * s.GJ * tw * tw / l0;
  bend = 2 * s.EI / l0 *
         (loc(2) * loc(2) + loc(2) * loc(5) + loc(5) * loc(5) + loc(3) * loc(3) + loc(3) * loc(6) +
          loc(6) * loc(6));
}

}  // namespace

Mat3 element_frame(const Vec3& xa, const Vec3& xb, const Mat3& Ra, const Mat3& Rb) {
  const Vec3 r1 = (xb - xa).normalized();
  const Vec3 q = Real(0.5) * (Ra.col(1) + Rb.col(1));
  const Vec3 r3 = r1.cross(q).normalized();
  Mat3 Rr;
  Rr.col(0) = r1;
  Rr.col(1) = r3.cross(r1);
  Rr.col(2) = r3;
  return Rr;
}

void reference_rotations(const Vec3& xa, const Vec3& xb, const Mat3& Ra, const Mat3& Rb,
                         Vec3& theta0_a, Vec3& theta0_b) {
  const Mat3 Rr = element_frame(xa, xb, Ra, Rb);
  Real c, d;
  log_tangent(Rr.transpose() * Ra, theta0_a, c, d);
  log_tangent(Rr.transpose() * Rb, theta0_b, c, d);
}

Vec3 element_kappa0(const Element& e) { return (e.theta0_b - e.theta0_a) / e.rest_length; }

Vec7 local_deformations(const Element& e, const Vec3& xa, const Vec3& xb, const Mat3& Ra,
                        const Mat3& Rb) {
  const Mat3 Rr = element_frame(xa, xb, Ra, Rb);
  Vec3 tha, thb;
  Real c, d;
  log_tangent(Rr.transpose() * Ra, tha, c, d);
  log_tangent(Rr.transpose() * Rb, thb, c, d);
  Vec7 loc;
  loc(0) = (xb - xa).norm() - e.rest_length;
  loc.segment<3>(1) = tha - e.theta0_a;
  loc.segment<3>(4) = thb - e.theta0_b;
  return loc;
}

Vec7 local_forces(const Section& s, Real l0, const Vec7& loc) {
  Vec7 f;
  f(0) = s.EA * loc(0) / l0;
  const Real T = s.GJ * (loc(4) - loc(1)) / l0;
  const Real k = 2 * s.EI / l0;
  f(1) = -T;
  f(4) = T;
  f(2) = k * (2 * loc(2) + loc(5));
  f(5) = k * (loc(2) + 2 * loc(5));
  f(3) = k * (2 * loc(3) + loc(6));
  f(6) = k * (loc(3) + 2 * loc(6));
  return f;
}

Eigen::Matrix<Real, 12, 7> transformation_matrix(const Element& e, const Vec3& xa, const Vec3& xb,
                                                 const Mat3& Ra, const Mat3& Rb) {
  (void)e;
  const Mat3 Rr = element_frame(xa, xb, Ra, Rb);
  const Vec3 r1 = Rr.col(0), r2 = Rr.col(1), r3 = Rr.col(2);
  const Real l = (xb - xa).norm();
  const Vec3 q = Real(0.5) * (Ra.col(1) + Rb.col(1));
  const Real qb1 = q.dot(r1), qb2 = q.dot(r2);
  // Omega (3x12): local components of the element spin, wr_local = Omega dp.
  Eigen::Matrix<Real, 3, 12> Om = Eigen::Matrix<Real, 3, 12>::Zero();
  Om.block<1, 3>(0, 0) = (qb1 / (qb2 * l)) * r3.transpose();
  Om.block<1, 3>(0, 3) = (Real(0.5) / qb2) * Ra.col(1).cross(r3).transpose();
  Om.block<1, 3>(0, 6) = -(qb1 / (qb2 * l)) * r3.transpose();
  Om.block<1, 3>(0, 9) = (Real(0.5) / qb2) * Rb.col(1).cross(r3).transpose();
  Om.block<1, 3>(1, 0) = r3.transpose() / l;
  Om.block<1, 3>(1, 6) = -r3.transpose() / l;
  Om.block<1, 3>(2, 0) = -r2.transpose() / l;
  Om.block<1, 3>(2, 6) = r2.transpose() / l;
  Eigen::Matrix<Real, 7, 12> Bt = Eigen::Matrix<Real, 7, 12>::Zero();
  Bt.block<1, 3>(0, 0) = -r1.transpose();
  Bt.block<1, 3>(0, 6) = r1.transpose();
  for (int end = 0; end < 2; ++end) {
    Vec3 th;
    Real c, d;
    const Mat3& R = end == 0 ? Ra : Rb;
    log_tangent(Rr.transpose() * R, th, c, d);
    Eigen::Matrix<Real, 3, 12> W = -Om;
    W.block<3, 3>(0, end == 0 ? 3 : 9) += Rr.transpose();
    Bt.block<3, 12>(1 + 3 * end, 0) = tangent_inverse(th) * W;
  }
  return Bt.transpose();
}

void beam_forces(const Section& s, const Element& e, const Vec3& xa, const Vec3& xb,
                 const Quat& qa, const Quat& qb, ElementForces& out) {
  beam_forces(s, e, xa, xb, Mat3(qa.toRotationMatrix()), Mat3(qb.toRotationMatrix()), out);
}

// ---------------------------------------------------------------------------------------
// The kernel for a lane type T (see the top of this file).  Each lane performs the
// same IEEE operations in the same order as the scalar instance, so the pair kernel's
// results are bitwise those of two scalar calls (no FMA contraction on x86-64's baseline).
// Same algebra as local_deformations / local_energy / local_forces, written with
// reciprocals (divisions dominate otherwise): with S = |dx x q| = l qbar2 one division
// gives 1/l, 1/S and 1/l0, and one division each gives both ends' 1/(1 + cos t) and
// 1/p^2 on the series path.
namespace {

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

// Element j of `p` into lane j of `in`, and lane j of `o` into `out[j]`.
template <class T>
inline void load(const BeamPairInput* const* p, KernelIn<T>& in) {
  for (int k = 0; k < 3; ++k) {
    in.xa[k] = gather<T>([&](int j) { return (*p[j]->xa)[k]; });
    in.xb[k] = gather<T>([&](int j) { return (*p[j]->xb)[k]; });
    in.th0a[k] = gather<T>([&](int j) { return p[j]->e->theta0_a[k]; });
    in.th0b[k] = gather<T>([&](int j) { return p[j]->e->theta0_b[k]; });
  }
  for (int k = 0; k < 9; ++k) {
    in.Ra[k] = gather<T>([&](int j) { return p[j]->Ra->data()[k]; });
    in.Rb[k] = gather<T>([&](int j) { return p[j]->Rb->data()[k]; });
  }
  in.l0 = gather<T>([&](int j) { return p[j]->e->rest_length; });
  in.EA = gather<T>([&](int j) { return p[j]->s->EA; });
  in.GJ = gather<T>([&](int j) { return p[j]->s->GJ; });
  in.EI = gather<T>([&](int j) { return p[j]->s->EI; });
}

template <class T>
inline void store(const KernelOut<T>& o, ElementForces* const* out) {
  for (int j = 0; j < (kScalar<T> ? 1 : 2); ++j) {
    ElementForces& r = *out[j];
    r.f_a = Vec3(lane(o.f[0], j), lane(o.f[1], j), lane(o.f[2], j));
    r.f_b = -r.f_a;
    r.m_a = Vec3(lane(o.ma[0], j), lane(o.ma[1], j), lane(o.ma[2], j));
    r.m_b = Vec3(lane(o.mb[0], j), lane(o.mb[1], j), lane(o.mb[2], j));
    r.stretch = lane(o.stretch, j);
    r.bend = lane(o.bend, j);
    r.twist = lane(o.twist, j);
  }
}

}  // namespace

void beam_forces(const Section& s, const Element& e, const Vec3& xa, const Vec3& xb,
                 const Mat3& Ra, const Mat3& Rb, ElementForces& out) {
  const BeamPairInput element{&s, &e, &xa, &xb, &Ra, &Rb};
  const BeamPairInput* p = &element;
  KernelIn<Real> in;
  load(&p, in);
  Frame<Real> F;
  element_frame_k(in, F);
  Real tha[3], thb[3], ca, da, cb, db;
  if (!local_logs_series(F, tha, ca, da, thb, cb, db)) {
    // large local rotations: atan2, or the quaternion log near pi
    Vec3 ta, tb;
    log_tangent(Eigen::Map<const Mat3>(F.La), ta, ca, da);
    log_tangent(Eigen::Map<const Mat3>(F.Lb), tb, cb, db);
    for (int k = 0; k < 3; ++k) {
      tha[k] = ta[k];
      thb[k] = tb[k];
    }
  }
  KernelOut<Real> o;
  element_tail(in, F, tha, ca, da, thb, cb, db, o);
  ElementForces* r = &out;
  store(o, &r);
}

void beam_forces_pair(const BeamPairInput& p0, const BeamPairInput& p1, ElementForces& out0,
                      ElementForces& out1) {
  const BeamPairInput* p[2] = {&p0, &p1};
  ElementForces* out[2] = {&out0, &out1};
#ifdef BRAID_PACK2
  {
    KernelIn<Pack2> in;
    load(p, in);
    Frame<Pack2> F;
    element_frame_k(in, F);
    Pack2 tha[3], thb[3], ca, da, cb, db;
    if (local_logs_series(F, tha, ca, da, thb, cb, db)) {
      KernelOut<Pack2> o;
      element_tail(in, F, tha, ca, da, thb, cb, db, o);
      store(o, out);
      return;
    }
  }
#endif
  // some end off the series path (or no vector extension): one element at a time
  for (int j = 0; j < 2; ++j) beam_forces(*p[j]->s, *p[j]->e, *p[j]->xa, *p[j]->xb, *p[j]->Ra, *p[j]->Rb, *out[j]);
}

Real beam_energy(const Section& s, const Element& e, const Vec3& xa, const Vec3& xb,
                 const Quat& qa, const Quat& qb) {
  const Vec7 loc =
      local_deformations(e, xa, xb, qa.toRotationMatrix(), qb.toRotationMatrix());
  Real st, be, tw;
  local_energy(s, e.rest_length, loc, st, be, tw);
  return st + be + tw;
}

}  // namespace braid
