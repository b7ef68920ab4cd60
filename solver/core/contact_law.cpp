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



}  // namespace braid
