#include "core/contact_law.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/errors.h"

namespace braid {

void ContactParams::validate() const {
  auto bad = [](const std::string& what) { throw InputError("contact parameter " + what); };
  if (!(k_n >= 0) && !(k_n <= 0)) bad("k_n is NaN");
  if (k_n <= 0 && !(stiffness_fraction > 0)) bad("stiffness_fraction must be > 0");
  if (!(restitution > 0 && restitution <= 1)) bad("restitution must be in (0, 1]");
  if (!(mu_stick >= 0)) bad("mu_stick must be >= 0");
  if (!(slip_ratio > 0 && slip_ratio <= 1)) bad("slip_ratio must be in (0, 1]");
  if (!(tangential_stiffness_ratio > 0)) bad("tangential_stiffness_ratio must be > 0");
  if (!(tangential_damping_ratio >= 0)) bad("tangential_damping_ratio must be >= 0");
  if (!(eps_t > 0)) bad("eps_t must be > 0");
}

ContactParams default_wire_contact() {
  ContactParams p;
  p.mu_stick = 0.8;
  return p;
}
ContactParams default_artery_contact() {
  ContactParams p;
  p.mu_stick = 0.1;
  return p;
}
ContactParams default_catheter_contact() {
  ContactParams p;
  p.mu_stick = 0.01;
  return p;
}

// Free response of m x'' + eta x' + k x = 0 from x = 0, x' = v0 (x = penetration), in
// units of omega0 = sqrt(k/m) = 1 and zeta = eta/(2 sqrt(k m)).  Contact ends when the
// total force k x + eta x' reaches zero (release rule).  Closed forms (see the doc):
//   zeta < 1: omega = sqrt(1 - zeta^2), phi = atan2(2 zeta omega, 2 zeta^2 - 1),
//             e = exp(-zeta phi / omega)
//   zeta > 1: Omega = sqrt(zeta^2 - 1), tc = atanh(2 zeta Omega / (2 zeta^2 - 1)) / Omega,
//             e = exp(-zeta tc)
// and e = exp(-2) at zeta = 1; e decreases monotonically with zeta.
Real restitution_for_damping_ratio(Real zeta) {
  if (zeta <= 0) return 1;
  const Real d = zeta - 1;
  if (std::abs(d) < 1e-6) {  // both closed forms are 0/0 at zeta = 1: interpolate across
    const Real a = restitution_for_damping_ratio(1 - 2e-6), b = restitution_for_damping_ratio(1 + 2e-6);
    return a + (b - a) * (d + 2e-6) / 4e-6;
  }
  if (zeta < 1) {
    const Real w = std::sqrt(1 - zeta * zeta);
    const Real phi = std::atan2(2 * zeta * w, 2 * zeta * zeta - 1);
    return std::exp(-zeta * phi / w);
  }
  const Real W = std::sqrt(zeta * zeta - 1);
  const Real tc = std::atanh(2 * zeta * W / (2 * zeta * zeta - 1)) / W;
  return std::exp(-zeta * tc);
}

Real damping_ratio_for_restitution(Real e) {
  if (!(e > 0 && e <= 1)) throw InputError("restitution must be in (0, 1]");
  if (e == 1) return 0;
  // Bisection on the monotone forward map (e falls from 1 at zeta = 0 towards 0).
  Real lo = 0, hi = 1;
  while (restitution_for_damping_ratio(hi) > e) hi *= 2;
  for (int it = 0; it < 200 && hi - lo > 1e-15 * hi; ++it) {
    const Real mid = 0.5 * (lo + hi);
    (restitution_for_damping_ratio(mid) > e ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

Real damping_ratio_unclamped(Real e) {
  const Real l = std::log(e);
  return -l / std::sqrt(M_PI * M_PI + l * l);
}

ContactCoefficients contact_coefficients(const ContactParams& p, Real k_n, Real m_eff, Real zeta) {
  ContactCoefficients c;
  c.k_n = k_n;
  c.eta_n = 2 * zeta * std::sqrt(k_n * m_eff);
  c.k_t = p.tangential_stiffness_ratio * k_n;
  c.eta_t = p.tangential_damping_ratio * c.eta_n;
  c.mu_stick = p.mu_stick;
  c.mu_slip = p.mu_slip();
  c.eps_t = p.eps_t;
  return c;
}

void contact_force(const ContactCoefficients& c, const Vec3& n, Real delta, const Vec3& v_rel,
                   const Vec3& xi_in, bool friction, Real dt, ContactResult& out, Real elastic_scale) {
  const Vec3 xi_old = xi_in;  // may alias out.xi
  const Real vn = v_rel.dot(n);
  const Real delta_dot = -vn;
  const Real f_el = c.k_n * delta * elastic_scale;
  const Real f_n = std::max(Real(0), f_el + c.eta_n * delta_dot);
  out.f_n = f_n;
  out.force = f_n * n;
  out.damping_work = (f_n - f_el) * delta_dot * dt;
  out.f_damp = f_n - f_el;
  out.f_t.setZero();
  out.elastic_energy = 0.5 * c.k_n * delta * delta;
  out.slipping = false;
  out.friction_work = 0;
  out.xi.setZero();
  if (friction) {
    const Vec3 vt = v_rel - vn * n;
    // Rotate the spring into the current tangent plane, keeping its length.
    Vec3 xi = xi_old - xi_old.dot(n) * n;
    const Real len_old = xi_old.norm();
    const Real len = xi.norm();
    if (len > 0) xi *= len_old / len;
    const Real e_old = 0.5 * c.k_t * len_old * len_old;
    Vec3 xi_new = xi + vt * dt;
    Vec3 ft = -c.k_t * xi_new - c.eta_t * vt;
    const Real limit = c.mu_stick * f_n;
    if (ft.norm() > limit) {
      out.slipping = true;
      const Real vt_norm = vt.norm();
      ft = -c.mu_slip * f_n / (vt_norm + c.eps_t) * vt;
      const Real lx = xi_new.norm();
      const Real l_slip = c.mu_slip * f_n / c.k_t;
      if (lx > 0) xi_new *= l_slip / lx;
    }
    const Real e_new = 0.5 * c.k_t * xi_new.squaredNorm();
    out.xi = xi_new;
    out.f_t = ft;
    out.force += ft;
    out.elastic_energy += e_new;
    out.friction_work = -ft.dot(vt) * dt - (e_new - e_old);
  }
  out.work_on_pair = out.force.dot(v_rel) * dt;
}

void trapezoid_dissipation(const Vec3& n, const Vec3& v_rel, Real dt, Real f_damp_prev, const Vec3& f_t_prev,
                           ContactResult& out) {
  const Real vn = v_rel.dot(n);
  out.damping_work += Real(0.5) * (f_damp_prev - out.f_damp) * (-vn) * dt;
  out.friction_work += Real(0.5) * (out.f_t - f_t_prev).dot(v_rel - vn * n) * dt;
}

}  // namespace braid
