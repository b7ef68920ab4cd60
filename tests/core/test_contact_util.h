// Small builders shared by the contact tests: straight rods of the paper's wire
// (Ø 0.04 mm Co-Cr), lumped masses, no mechanics (contact tests do not need the beams).
#pragma once

#include <cmath>
#include <vector>

#include "core/rod_model.h"

namespace braid::testing {

struct Scene {
  RodModel model;
  RodState state;
};

/// Paper wire: d = 0.04 mm, E = 225 GPa, G = 98 GPa, rho = 9130 kg/m^3.
inline Section paper_section() { return circular_section(0.04e-3, 225e9, 98e9, 9130); }

/// Append a wire through the given points (>= 2) to the scene.
inline void add_wire(Scene& sc, const std::vector<Vec3>& pts, int hand = 0) {
  RodModel& m = sc.model;
  if (m.sections.empty()) m.sections.push_back(paper_section());
  const Section& sec = m.sections[0];
  Wire w;
  w.first_node = m.num_nodes();
  w.node_count = static_cast<int>(pts.size());
  w.first_element = m.num_elements();
  w.hand = hand;
  const int wi = static_cast<int>(m.wires.size());
  m.wires.push_back(w);
  for (const Vec3& p : pts) {
    m.node_wire.push_back(wi);
    m.node_mass.push_back(0);
    m.node_inertia.push_back(0);
    m.node_radius.push_back(sec.radius);
    sc.state.x.push_back(p);
    sc.state.q.push_back(Quat::Identity());
    sc.state.v.push_back(Vec3::Zero());
    sc.state.w.push_back(Vec3::Zero());
  }
  for (int i = 0; i + 1 < w.node_count; ++i) {
    Element e;
    e.nodes = {{w.first_node + i, w.first_node + i + 1}};
    e.wire = wi;
    e.rest_length = (pts[i + 1] - pts[i]).norm();
    const Real half = 0.5 * sec.rho_A * e.rest_length;
    m.node_mass[e.nodes[0]] += half;
    m.node_mass[e.nodes[1]] += half;
    m.elements.push_back(e);
  }
}

/// Straight wire from a to b with n elements.
inline void add_straight(Scene& sc, const Vec3& a, const Vec3& b, int n) {
  std::vector<Vec3> pts;
  for (int i = 0; i <= n; ++i) pts.push_back(a + (b - a) * (Real(i) / n));
  add_wire(sc, pts);
}

}  // namespace braid::testing
