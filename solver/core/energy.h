// Energy bookkeeping of a run [J].  Strain parts come from the elements, kinetic from
// the nodes, the rest from the force terms (contact, loads) and the integrator.
#pragma once

#include "core/types.h"

namespace braid {

struct EnergyTally {
  Real stretch = 0;              ///< axial strain energy
  Real bend = 0;                 ///< bending strain energy
  Real twist = 0;                ///< torsional strain energy
  Real kinetic = 0;              ///< translational + rotational kinetic energy
  Real contact = 0;              ///< elastic energy stored in contact springs (normal + tangential)
  Real friction_dissipated = 0;  ///< cumulative work dissipated by friction (slip + tangential dashpot)
  Real contact_damping_dissipated = 0;  ///< cumulative work dissipated by normal contact dashpots
  Real damping_dissipated = 0;   ///< cumulative work dissipated by Rayleigh damping C = psi M
  Real external_work = 0;        ///< cumulative work done on the rods by loads and moving walls

  Real strain() const { return stretch + bend + twist; }
};

}  // namespace braid
