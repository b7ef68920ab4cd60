// The contact law of one contacting pair: linear spring-dashpot normal force (paper
// eq. 6) and Coulomb stick-slip friction with an elastic tangential spring (paper eqs.
// 7-8, with the vector spring of Cundall & Strack 1979 in place of eq. 8; see
// docs/model_contact.md for why).  Pure kernels: no scene, no history storage.
//
//            body A (a wire node, or a point on wire element a)
//              |  n  (unit, from B into A: the direction A is pushed)
//     ---------+---------  body B (wall, or wire element b)
//
//   delta  = penetration [m] (> 0 in contact)
//   v_rel  = v_A - v_B at the contact point [m/s]
//   approach rate  delta_dot = -v_rel . n
//
// Normal:    f_n = max(0, k_n delta + eta_n delta_dot)             [N], force on A = f_n n
//   Release rule: the total normal force is clamped at zero, i.e. the pair separates (no
//   force) as soon as the dashpot would pull; the force is never attractive.
// Tangent:   v_t = v_rel - (v_rel . n) n;  xi = elastic tangential displacement [m],
//   kept per pair, rotated into the current tangent plane (length kept), then
//     xi_trial = xi + v_t dt,   f_trial = -k_t xi_trial - eta_t v_t
//     stick if |f_trial| <= mu_stick f_n:  f_t = f_trial,  xi <- xi_trial
//     slip otherwise:  f_t = -mu_slip f_n v_t / (|v_t| + eps_t)   (paper eq. 7)
//                      xi <- xi_trial scaled to length mu_slip f_n / k_t
// Force on A = f_n n + f_t; B receives the opposite.
#pragma once

#include <algorithm>
#include <cmath>

#include "core/types.h"

namespace braid {

/// Contact parameters of one contact kind (wire-wire, artery, catheter), as a scene sets
/// them.  Defaults follow SPEC.md; start from default_*_contact() below.
struct ContactParams {
  /// Normal stiffness k_n [N/m].  <= 0 selects the default k_n = stiffness_fraction * EA/l_e
  /// of the wire element(s) involved (SPEC.md reading of "k_n = 1 % of k_s").
  Real k_n = 0;
  Real stiffness_fraction = 0.01;  ///< used when k_n <= 0 [-]
  /// Coefficient of restitution e in (0, 1] [-]; sets eta_n = 2 zeta sqrt(k_n m_eff) with
  /// the zeta that gives exactly e under the release rule (damping_ratio_for_restitution).
  Real restitution = 0.1;
  Real mu_stick = 0;               ///< stick (static) friction coefficient [-]; 0 = frictionless
  Real slip_ratio = 0.9;           ///< mu_slip = slip_ratio * mu_stick [-]
  Real tangential_stiffness_ratio = 1.0;  ///< k_t = ratio * k_n [-] (paper: 1)
  Real tangential_damping_ratio = 1.0;    ///< eta_t = ratio * eta_n [-] (paper: 1)
  Real eps_t = 1e-6;               ///< regularising velocity of eq. 7 [m/s]

  bool has_friction() const { return mu_stick > 0; }
  Real mu_slip() const { return slip_ratio * mu_stick; }
  /// Throws InputError on a parameter out of range.
  void validate() const;
};

/// SPEC.md defaults: k_n = 1 % EA/l_e, e = 0.1, mu_slip = 0.9 mu_stick, and
/// mu_stick 0.8 (wire-wire), 0.1 (artery), 0.01 (catheter).
ContactParams default_wire_contact();
ContactParams default_artery_contact();
ContactParams default_catheter_contact();

/// Coefficients of one pair after k_n and m_eff are known.
struct ContactCoefficients {
  Real k_n = 0;       ///< [N/m]
  Real eta_n = 0;     ///< [N s/m]
  Real k_t = 0;       ///< [N/m]
  Real eta_t = 0;     ///< [N s/m]
  Real mu_stick = 0;  ///< [-]
  Real mu_slip = 0;   ///< [-]
  Real eps_t = 1e-6;  ///< [m/s]
};

/// Coefficients for stiffness k_n [N/m] and effective mass m_eff [kg] (node mass for a
/// wall; m1 m2 / (m1 + m2) for two wires).  `zeta` is damping_ratio_for_restitution(e),
/// passed in so that it is computed once per contact kind.
inline ContactCoefficients contact_coefficients(const ContactParams& p, Real k_n, Real m_eff, Real zeta);

/// Damping ratio zeta = eta / (2 sqrt(k m)) for which a linear spring-dashpot contact
/// with the release rule above (separation when the total force reaches zero) rebounds
/// with restitution e (Schwager & Poeschel 2007, Granular Matter 9:465; derived in
/// docs/model_contact.md).  e = 1 gives 0.  Note e >= exp(-2) needs zeta <= 1; e = 0.1
/// needs an overdamped zeta > 1.
Real damping_ratio_for_restitution(Real e);
/// Restitution of the release-rule contact with damping ratio zeta (the forward map).
Real restitution_for_damping_ratio(Real zeta);
/// The textbook relation zeta = -ln e / sqrt(pi^2 + ln^2 e), valid only if the dashpot
/// may pull until delta = 0 (not used by the solver; kept for comparison in tests/docs).
Real damping_ratio_unclamped(Real e);

/// Result of one pair evaluation over a step dt.
struct ContactResult {
  Vec3 force = Vec3::Zero();   ///< total force on A [N] (B gets -force)
  Real f_n = 0;                ///< clamped normal force magnitude [N]
  Vec3 xi = Vec3::Zero();      ///< updated tangential spring [m] (to be committed)
  bool slipping = false;
  Real elastic_energy = 0;     ///< 1/2 k_n delta^2 + 1/2 k_t |xi|^2 after the step [J]
  Real damping_work = 0;       ///< energy dissipated by the normal dashpot over dt [J] (>= 0 as contact_force books it)
  Real friction_work = 0;      ///< energy dissipated by friction over dt [J]
  Real work_on_pair = 0;       ///< force . v_rel dt: work of the contact force on the relative motion [J]
  Real f_damp = 0;             ///< the normal dashpot's part of f_n, f_n - k_n delta (after the release clamp) [N]
  Vec3 f_t = Vec3::Zero();     ///< tangential force on A [N]
};

/// Evaluate the law for penetration delta > 0 [m], unit normal n, relative velocity v_rel
/// [m/s] and the committed tangential spring xi_old [m] (ignored when mu_stick == 0), over
/// a step dt [s].  Energy accounting over the step:
///   damping_work  = (f_n - k_n delta) delta_dot dt          (>= 0 for the clamped law)
///   friction_work = -f_t . v_t dt - (1/2 k_t |xi|^2 - 1/2 k_t |xi_old|^2)
/// `elastic_scale` multiplies the elastic force k_n delta but not its energy 1/2 k_n
/// delta^2: a wall whose distance has a gradient of length g != 1 (an interpolated SDF)
/// pushes with k_n delta g along the unit normal, the exact gradient of that energy.
inline void contact_force(const ContactCoefficients& c, const Vec3& n, Real delta, const Vec3& v_rel,
                          const Vec3& xi_old, bool friction, Real dt, ContactResult& out, Real elastic_scale = 1);

/// Rebook `out`'s dissipations (from contact_force with the same n, v_rel, dt) by the
/// trapezoidal rule over the step, from the pair's dashpot force and tangential force at
/// its start (0 for a pair that was not in contact):
///   damping_work  = 1/2 (f_damp_prev + f_damp) delta_dot dt
///   friction_work = -1/2 (f_t_prev + f_t) . v_t dt - (1/2 k_t |xi|^2 - 1/2 k_t |xi_old|^2)
/// The one-point rule of contact_force books F_n+1 . v dt, an O(h) error over a run
/// against the trapezoidal work of the same forces (the energy audit's); this one is
/// O(h^2), and a stick spring's ledger is then exact (no 1/2 k_t |dxi|^2 per step).
inline void trapezoid_dissipation(const Vec3& n, const Vec3& v_rel, Real dt, Real f_damp_prev, const Vec3& f_t_prev,
                                  ContactResult& out);

// Inline definitions: every contact pair and wall node of every step evaluates them (the
// same operations wherever they are inlined: no FMA contraction in these builds).

inline ContactCoefficients contact_coefficients(const ContactParams& p, Real k_n, Real m_eff, Real zeta) {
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

inline void contact_force(const ContactCoefficients& c, const Vec3& n, Real delta, const Vec3& v_rel,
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

inline void trapezoid_dissipation(const Vec3& n, const Vec3& v_rel, Real dt, Real f_damp_prev, const Vec3& f_t_prev,
                           ContactResult& out) {
  const Real vn = v_rel.dot(n);
  out.damping_work += Real(0.5) * (f_damp_prev - out.f_damp) * (-vn) * dt;
  out.friction_work += Real(0.5) * (out.f_t - f_t_prev).dot(v_rel - vn * n) * dt;
}

}  // namespace braid
