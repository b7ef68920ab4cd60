// Internal (elastic) nodal forces of all wires: F = -dE/dU of paper eq. 9, assembled from
// the corotational element kernel (beam_element.h).
//
// Threading: elements are evaluated in parallel (OpenMP) into a per-element buffer, then
// each node gathers its element ends in increasing element order; nodes and elements go
// to the threads by the node partition of node_partition.h.  There are no atomics
// and no reductions across threads, so the result is bitwise identical for any thread
// count.
#pragma once

#include <vector>

#include "core/beam_element.h"
#include "core/energy.h"
#include "core/rod_model.h"

namespace braid {

/// Strain energy of every element [J] (#E each).
struct ElementEnergies {
  std::vector<Real> stretch, bend, twist;
};

/// Scratch memory reused between calls: per-element results and the node -> element-end
/// gather lists (built on first use for a model, rebuilt if its size changes).
struct InternalForceWorkspace {
  std::vector<ElementForces> element;  ///< #E
  std::vector<int> node_begin;         ///< #N+1 offsets into node_slot
  std::vector<int> node_slot;          ///< 2 e + end, increasing e for every node
  std::vector<Mat3> rotation;          ///< #N: every node's triad as a matrix, per call
  bool ordered = true;                 ///< elements in nondecreasing order of their first node
  void prepare(const RodModel& model);
};

/// Overwrites `out` (resized to #N) with the internal forces and moments acting ON the
/// nodes (= -gradient of the strain energy, spatial vectors) at state `s`.  If
/// `energies` is given it receives the per-element energy split.
void internal_forces(const RodModel& model, const RodState& s, NodalForces& out,
                     ElementEnergies* energies = nullptr, InternalForceWorkspace* ws = nullptr);

/// Sum of the element energies in element order (deterministic) into tally.stretch/bend/twist.
void add_strain_energies(const ElementEnergies& e, EnergyTally& tally);

}  // namespace braid
