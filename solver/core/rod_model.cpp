#include "core/rod_model.h"

#include <cmath>

namespace braid {

Section circular_section(Real diameter, Real E, Real G, Real rho) {
  const Real A = M_PI * diameter * diameter / 4;
  const Real I = M_PI * std::pow(diameter, 4) / 64;
  Section s;
  s.EA = E * A;
  s.EI = E * I;
  s.GJ = G * 2 * I;
  s.rho_A = rho * A;
  s.radius = diameter / 2;
  return s;
}

}  // namespace braid
