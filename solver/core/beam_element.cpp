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

#include "core/rotation.h"

namespace braid {
namespace {

// q(y) = sum_{j=0..11} (-y)^j / (2j + 3), by Estrin's scheme: the same 12 terms as
// Horner's rule, but the dependent chain is 5 operations deep instead of 24 (the chain
// was about a third of the kernel's time).
inline Real series_q(Real y) {
  const Real y2 = y * y, y4 = y2 * y2;
  const Real p0 = Real(1.0 / 3) - Real(1.0 / 5) * y;
  const Real p1 = Real(1.0 / 7) - Real(1.0 / 9) * y;
  const Real p2 = Real(1.0 / 11) - Real(1.0 / 13) * y;
  const Real p3 = Real(1.0 / 15) - Real(1.0 / 17) * y;
  const Real p4 = Real(1.0 / 19) - Real(1.0 / 21) * y;
  const Real p5 = Real(1.0 / 23) - Real(1.0 / 25) * y;
  return (p0 + y2 * p1) + y4 * ((p2 + y2 * p3) + y4 * (p4 + y2 * p5));
}

// Skew part v and cos t of a local rotation Rl: Rl - Rl^T = 2 skew(v), v = sin t n.
inline void skew_and_cos(const Mat3& Rl, Vec3& v, Real& cs) {
  v = Real(0.5) * Vec3(Rl(2, 1) - Rl(1, 2), Rl(0, 2) - Rl(2, 0), Rl(1, 0) - Rl(0, 1));
  cs = Real(0.5) * (Rl(0, 0) + Rl(1, 1) + Rl(2, 2) - 1);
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
  Vec3 v;
  Real cs;
  skew_and_cos(Rl, v, cs);
  const Real s2 = v.squaredNorm();
  const Real w = 1 + cs;
  if (cs > 0) {
    const Real iw = 1 / w;
    const Real y = s2 * iw * iw;
    if (y < kSeriesMaxY) {
      const Real q = series_q(y);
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

// log_tangent of both element ends.  When both take the series path (nearly always),
// the four divisions of two separate calls become two.
inline void log_tangent_pair(const Mat3& La, const Mat3& Lb, Vec3& tha, Real& ca, Real& da,
                             Vec3& thb, Real& cb, Real& db) {
  Vec3 va, vb;
  Real csa, csb;
  skew_and_cos(La, va, csa);
  skew_and_cos(Lb, vb, csb);
  if (csa > 0 && csb > 0) {
    const Real wa = 1 + csa, wb = 1 + csb;
    const Real iwab = 1 / (wa * wb);
    const Real iwa = wb * iwab, iwb = wa * iwab;
    const Real ya = va.squaredNorm() * iwa * iwa, yb = vb.squaredNorm() * iwb * iwb;
    if (ya < kSeriesMaxY && yb < kSeriesMaxY) {
      const Real qa = series_q(ya), qb = series_q(yb);
      const Real pa = 1 - ya * qa, pb = 1 - yb * qb;
      tha = (2 * pa * iwa) * va;
      thb = (2 * pb * iwb) * vb;
      ca = pa;
      cb = pb;
      const Real pa2 = pa * pa, pb2 = pb * pb;
      const Real quarter_ipp = Real(0.25) / (pa2 * pb2);
      da = qa * pb2 * quarter_ipp;
      db = qb * pa2 * quarter_ipp;
      return;
    }
  }
  log_tangent(La, tha, ca, da);
  log_tangent(Lb, thb, cb, db);
}

inline Vec3 tangent_inverse_transpose_times(const Vec3& th, Real c, Real d, const Vec3& m) {
  return c * m + d * th.dot(m) * th + Real(0.5) * th.cross(m);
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

void beam_forces(const Section& s, const Element& e, const Vec3& xa, const Vec3& xb,
                 const Mat3& Ra, const Mat3& Rb, ElementForces& out) {
  // Same algebra as local_deformations / local_energy / local_forces, written with
  // reciprocals (divisions dominate otherwise): with S = |dx x q| = l qbar2, one division
  // gives 1/l, 1/S and 1/l0.
  const Vec3 dx = xb - xa;
  const Vec3 qa2 = Ra.col(1), qb2v = Rb.col(1);
  const Vec3 q = Real(0.5) * (qa2 + qb2v);
  const Vec3 s3 = dx.cross(q);
  const Real l = dx.norm(), S = s3.norm(), l0 = e.rest_length;
  const Real inv_lSl0 = 1 / (l * S * l0);
  const Real inv_l = S * l0 * inv_lSl0, inv_S = l * l0 * inv_lSl0, inv_l0 = l * S * inv_lSl0;
  const Vec3 r1 = dx * inv_l;
  const Vec3 r3 = s3 * inv_S;
  const Vec3 r2 = r3.cross(r1);
  const Real qbar1 = q.dot(r1);
  const Real inv_q2 = l * inv_S;  // 1 / qbar2
  Mat3 Rr;
  Rr.col(0) = r1;
  Rr.col(1) = r2;
  Rr.col(2) = r3;

  Vec3 tha, thb;
  Real ca, da, cb, db;
  log_tangent_pair(Rr.transpose() * Ra, Rr.transpose() * Rb, tha, ca, da, thb, cb, db);

  const Real u = l - e.rest_length;
  const Vec3 Da = tha - e.theta0_a, Db = thb - e.theta0_b;
  // energies (eq. 1 integrated: linear axial/torsion, cubic Hermite bending)
  const Real tw = Db(0) - Da(0);
  out.stretch = Real(0.5) * s.EA * u * u * inv_l0;
  out.twist = Real(0.5) * s.GJ * tw * tw * inv_l0;
  const Real kb = 2 * s.EI * inv_l0;
  out.bend = kb * (Da(1) * Da(1) + Da(1) * Db(1) + Db(1) * Db(1) + Da(2) * Da(2) + Da(2) * Db(2) +
                   Db(2) * Db(2));
  // local forces (eq. 3)
  const Real N = s.EA * u * inv_l0;
  const Real T = s.GJ * tw * inv_l0;
  const Vec3 ma(-T, kb * (2 * Da(1) + Db(1)), kb * (2 * Da(2) + Db(2)));
  const Vec3 mb(T, kb * (Da(1) + 2 * Db(1)), kb * (Da(2) + 2 * Db(2)));

  const Vec3 mua = tangent_inverse_transpose_times(tha, ca, da, ma);
  const Vec3 mub = tangent_inverse_transpose_times(thb, cb, db, mb);
  const Vec3 M = mua + mub;  // local components
  const Vec3 h = N * r1 + ((M(0) * qbar1 * inv_q2 + M(1)) * inv_l) * r3 - (M(2) * inv_l) * r2;
  const Real k = Real(0.5) * M(0) * inv_q2;
  out.f_a = h;
  out.f_b = -h;
  out.m_a = k * qa2.cross(r3) - Rr * mua;
  out.m_b = k * qb2v.cross(r3) - Rr * mub;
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
