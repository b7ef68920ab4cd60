// Wire-wire contacts at the two ends of a braid: the diagnostic of a bunched (jammed) end
// (docs/postprocessing.md "End contacts"; docs/performance.md section 17).
//
// An element is near an end if any part of it lies within `end_length` of arc length
// (rest lengths, summed along its wire) of that end of its wire.  The proximal end of a
// wire is the one at lower axial coordinate (the stent file's z: braid-sim places the
// proximal end at s < 0), the distal end the other.  A contact is a pair of elements,
// both near the same end, whose centre lines come closer than one wire diameter; pairs on
// one wire that are two or fewer elements apart are not candidates (neighbours share a
// node; contact_check.py leaves out the same pairs).  Same-hand contacts are those whose two wires have the same hand (a wire
// touching itself counts).  Wires of one hand run parallel in a braid and touch only where
// the braid is bunched or flattened, so same-hand contacts that stay after an end left the
// catheter mark a jammed end.
//
// The counts are those of analysis/braidsim_analysis/contact_check.py (end_contacts),
// which the workflow test compares on a simulated case.  Lengths in metres.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/types.h"

namespace braid {

/// Counts of one frame.  -1: not computed (no stent file).
struct EndContacts {
  int64_t proximal = -1, proximal_same_hand = -1;
  int64_t distal = -1, distal_same_hand = -1;
};

/// The per-element data the count needs, built once for a braid.
struct EndContactSet {
  std::vector<std::array<int64_t, 2>> elements;  ///< #E node pairs
  std::vector<int64_t> element_wire;             ///< #E
  std::vector<int> element_hand;                 ///< #E hand (+1 / -1) of the element's wire
  std::vector<int64_t> proximal, distal;         ///< elements near each end, ascending
  Real diameter = 0;                             ///< wire diameter = contact distance [m]
};

/// Elements near each end.  `elements` are listed along their wire (braid-geometry's
/// order), `node_axial` is the axial coordinate of every node, `hand` the hand of every
/// element's wire.  InputError if the sizes disagree, end_length <= 0 or diameter <= 0.
EndContactSet end_contact_set(const std::vector<std::array<int64_t, 2>>& elements,
                              const std::vector<int64_t>& element_wire,
                              const std::vector<Real>& rest_length,
                              const std::vector<Real>& node_axial,
                              const std::vector<int>& element_hand, Real diameter,
                              Real end_length);

/// Contacts at each end for node positions x.
EndContacts count_end_contacts(const std::vector<Vec3>& x, const EndContactSet& set);

}  // namespace braid
