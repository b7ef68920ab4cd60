// Internal (elastic) nodal forces of all wires: F = -dE/dU of paper eq. 9, assembled from
// the corotational element kernel (beam_element.h).
//
// Threading: elements go to the threads by the node partition of node_partition.h (each
// element with its first node's block).  Every node's force is the sum of its element ends
// in increasing element order, started from zero.  Two paths form it:
//  - chains (every wire of the builders: element e joins nodes a and a + 1, first nodes
//    strictly increasing, every node on an element): each thread converts the triads it
//    needs into a small ring of matrices as it goes and adds every element's ends straight
//    into the nodes' sums; the one end per thread whose node the previous thread's last
//    element starts is added after a barrier;
//  - any other model (and `InternalForceWorkspace::chain_path = false`): the triads as
//    matrices per node, the elements into a per-element buffer, then each node gathers its
//    element ends through lists.
// Both perform the same floating-point operations in the same order, so the result is
// bitwise the same for either path and any thread count; there are no atomics and no
// reductions across threads.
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

/// Scratch memory reused between calls: the model's layout, and for models that are not
/// chains per-element results and the node -> element-end gather lists (built on first use
/// for a model, rebuilt if its size changes).
struct InternalForceWorkspace {
  std::vector<ElementForces> element;  ///< #E (gather path only)
  std::vector<int> node_begin;         ///< #N+1 offsets into node_slot
  std::vector<int> node_slot;          ///< 2 e + end, increasing e for every node
  std::vector<Mat3> rotation;          ///< #N: every node's triad as a matrix, per call (gather path)
  bool ordered = true;                 ///< elements in nondecreasing order of their first node
  bool chain = false;                  ///< the model is a set of chains (see above)
  /// Use the chain path where the model allows it; false forces the gather path (tests,
  /// the benchmark's baseline: bitwise the same forces).
  bool chain_path = true;
  int prepared_elements = -1, prepared_nodes = -1;  ///< the model size the lists were built for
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
