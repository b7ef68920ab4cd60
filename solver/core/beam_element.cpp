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

#include "core/beam_kernel.h"
#include "core/rotation.h"

namespace braid {
using namespace beam_kernel;  // the lane-generic kernel (beam_kernel.h)

namespace {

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
// The fast kernel (beam_kernel.h) for one, two or four elements.
namespace {

ElementRef element_ref(const BeamPairInput& p) {
  return ElementRef{p.xa->data(), p.xb->data(), p.Ra->data(), p.Rb->data(), p.e->theta0_a.data(),
                    p.e->theta0_b.data(), p.e->rest_length, p.s->EA, p.s->GJ, p.s->EI};
}

// Lane j of `o` into `out[j]`.
template <class T>
inline void store(const KernelOut<T>& o, ElementForces* const* out) {
  for (int j = 0; j < kLanes<T>; ++j) {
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
  const ElementRef element = element_ref(BeamPairInput{&s, &e, &xa, &xb, &Ra, &Rb});
  const ElementRef* p = &element;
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
#ifdef BRAID_PACK2
  ElementForces* out[2] = {&out0, &out1};
  const ElementRef r[2] = {element_ref(p0), element_ref(p1)};
  const ElementRef* pr[2] = {&r[0], &r[1]};
  KernelOut<Pack2> o;
  if (series_kernel(pr, o)) {
    store(o, out);
    return;
  }
#endif
  // some end off the series path (or no vector extension): one element at a time
  beam_forces(*p0.s, *p0.e, *p0.xa, *p0.xb, *p0.Ra, *p0.Rb, out0);
  beam_forces(*p1.s, *p1.e, *p1.xa, *p1.xb, *p1.Ra, *p1.Rb, out1);
}

bool beam_forces_quad_vectorized() {
#if defined(BRAID_PACK2) && defined(BRAID_AVX4_KERNEL)
  static const bool avx = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx") != 0;
  }();
  return avx;
#else
  return false;
#endif
}

void beam_forces_quad(const BeamPairInput* const in[4], ElementForces* const out[4]) {
#if defined(BRAID_PACK2) && defined(BRAID_AVX4_KERNEL)
  if (beam_forces_quad_vectorized()) {
    const ElementRef r[4] = {element_ref(*in[0]), element_ref(*in[1]), element_ref(*in[2]), element_ref(*in[3])};
    const ElementRef* pr[4] = {&r[0], &r[1], &r[2], &r[3]};
    KernelOut<Pack4> o;
    if (series_kernel_avx4(pr, o)) {
      store(o, out);
      return;
    }
  }
#endif
  // no AVX, or some end off the series path: two at a time
  beam_forces_pair(*in[0], *in[1], *out[0], *out[1]);
  beam_forces_pair(*in[2], *in[3], *out[2], *out[3]);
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
