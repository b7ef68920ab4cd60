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
  /// Cumulative energy the wire-wire contact rules put into loaded contact springs that no
  /// force paid for (wire_contact.h): pair weights that change, 1/2 k delta^2 dw + 1/2 k_t
  /// |xi|^2 dw, and contact points that are not the closest pair, f_el (n.d_b Dt - n.d_a
  /// Ds), Ds and Dt the changes of the contact parameters.  Not a ledger of the balance:
  /// the force k w delta n lacks the -1/2 k delta^2 grad w that a potential would have, so
  /// this is the part of the wire-wire audit residual (Integrator::energy_audit) that is the
  /// model's, not the time step's.
  Real nonconservative_work = 0;

  Real strain() const { return stretch + bend + twist; }
};

}  // namespace braid
