#include "core/end_contacts.h"

#include <algorithm>
#include <cstdlib>
#include <map>
#include <string>

#include "core/errors.h"
#include "core/segment_distance.h"

namespace braid {

EndContactSet end_contact_set(const std::vector<std::array<int64_t, 2>>& elements,
                              const std::vector<int64_t>& element_wire,
                              const std::vector<Real>& rest_length,
                              const std::vector<Real>& node_axial,
                              const std::vector<int>& element_hand, Real diameter,
                              Real end_length) {
  const size_t ne = elements.size();
  if (element_wire.size() != ne || rest_length.size() != ne || element_hand.size() != ne)
    throw InputError("end contacts: " + std::to_string(ne) + " elements but " +
                     std::to_string(element_wire.size()) + " wire ids, " +
                     std::to_string(rest_length.size()) + " rest lengths and " +
                     std::to_string(element_hand.size()) + " hands");
  if (!(end_length > 0)) throw InputError("end contacts: the end length must be > 0");
  if (!(diameter > 0)) throw InputError("end contacts: the wire diameter must be > 0");
  for (const auto& e : elements)
    for (const int64_t n : e)
      if (n < 0 || static_cast<size_t>(n) >= node_axial.size())
        throw InputError("end contacts: node " + std::to_string(n) + " has no axial coordinate (" +
                         std::to_string(node_axial.size()) + " nodes)");
  EndContactSet set;
  set.elements = elements;
  set.element_wire = element_wire;
  set.element_hand = element_hand;
  set.diameter = diameter;
  std::map<int64_t, std::vector<int64_t>> wires;  // elements of each wire, in index order
  for (size_t e = 0; e < ne; ++e) wires[element_wire[e]].push_back(static_cast<int64_t>(e));
  std::vector<char> low(ne, 0), high(ne, 0);
  for (const auto& [w, ids] : wires) {
    Real total = 0;
    for (const int64_t e : ids) total += rest_length[e];
    const bool first_is_low = node_axial[elements[ids.front()][0]] <= node_axial[elements[ids.back()][1]];
    Real start = 0;  // arc length from the wire's first node to the element's first node
    for (const int64_t e : ids) {
      const bool near_first = start < end_length;
      const bool near_last = total - start - rest_length[e] < end_length;
      low[e] = first_is_low ? near_first : near_last;
      high[e] = first_is_low ? near_last : near_first;
      start += rest_length[e];
    }
  }
  for (size_t e = 0; e < ne; ++e) {
    if (low[e]) set.proximal.push_back(static_cast<int64_t>(e));
    if (high[e]) set.distal.push_back(static_cast<int64_t>(e));
  }
  return set;
}

namespace {

void count_one_end(const std::vector<Vec3>& x, const EndContactSet& set,
                   const std::vector<int64_t>& ids, int64_t& all, int64_t& same_hand) {
  all = same_hand = 0;
  const Real d = set.diameter;
  for (size_t a = 0; a < ids.size(); ++a) {
    const int64_t i = ids[a];
    const auto& ei = set.elements[i];
    for (size_t b = a + 1; b < ids.size(); ++b) {
      const int64_t j = ids[b];
      if (set.element_wire[i] == set.element_wire[j] && std::llabs(i - j) <= 2) continue;
      const auto& ej = set.elements[j];
      const SegmentClosest c = segment_closest(x[ei[0]], x[ei[1]], x[ej[0]], x[ej[1]], kParallelSin, d);
      if (!(c.distance < d)) continue;
      ++all;
      if (set.element_hand[i] == set.element_hand[j]) ++same_hand;
    }
  }
}

}  // namespace

EndContacts count_end_contacts(const std::vector<Vec3>& x, const EndContactSet& set) {
  for (const auto& e : set.elements)
    if (static_cast<size_t>(std::max(e[0], e[1])) >= x.size())
      throw InputError("end contacts: " + std::to_string(x.size()) + " positions, element node " +
                       std::to_string(std::max(e[0], e[1])) + " needs more");
  EndContacts c;
  count_one_end(x, set, set.proximal, c.proximal, c.proximal_same_hand);
  count_one_end(x, set, set.distal, c.distal, c.distal_same_hand);
  return c;
}

}  // namespace braid
