#include "core/internal_forces.h"

namespace braid {

void InternalForceWorkspace::prepare(const RodModel& model) {
  const int ne = model.num_elements(), nn = model.num_nodes();
  if (static_cast<int>(element.size()) == ne && static_cast<int>(node_begin.size()) == nn + 1)
    return;
  element.assign(ne, ElementForces());
  node_begin.assign(nn + 1, 0);
  for (const Element& e : model.elements) {
    ++node_begin[e.nodes[0] + 1];
    ++node_begin[e.nodes[1] + 1];
  }
  for (int i = 0; i < nn; ++i) node_begin[i + 1] += node_begin[i];
  node_slot.assign(2 * ne, 0);
  std::vector<int> fill(node_begin.begin(), node_begin.end() - 1);
  for (int e = 0; e < ne; ++e)  // increasing e, so every node's list is sorted
    for (int end = 0; end < 2; ++end) node_slot[fill[model.elements[e].nodes[end]]++] = 2 * e + end;
}

void internal_forces(const RodModel& model, const RodState& s, NodalForces& out,
                     ElementEnergies* energies, InternalForceWorkspace* ws) {
  InternalForceWorkspace local;
  InternalForceWorkspace& w = ws ? *ws : local;
  w.prepare(model);
  const int ne = model.num_elements(), nn = model.num_nodes();
  if (static_cast<int>(out.f.size()) != nn) out.reset(nn);
  if (energies) {
    energies->stretch.resize(ne);
    energies->bend.resize(ne);
    energies->twist.resize(ne);
  }
  const Element* el = model.elements.data();
  ElementForces* buf = w.element.data();
  w.rotation.resize(nn);
  Mat3* R = w.rotation.data();
  const bool quad = beam_forces_quad_vectorized();
#pragma omp parallel if (ne >= 512)
  {
    // Each node's matrix once (an interior node is the end of two elements); the same
    // conversion the kernel would do, so the forces are bitwise those of the quaternion call.
#pragma omp for schedule(static)
    for (int n = 0; n < nn; ++n) R[n] = s.q[n].toRotationMatrix();
    // Four elements per kernel call with AVX, else two (the lanes of a vector register;
    // bitwise the same as one at a time), the rest of the division alone.
    auto input = [&](int e) {
      const Element& E = el[e];
      const int a = E.nodes[0], b = E.nodes[1];
      return BeamPairInput{&model.sections[E.section], &E, &s.x[a], &s.x[b], &R[a], &R[b]};
    };
    const int lanes = quad ? 4 : 2;
    const int ngroups = ne / lanes;
#pragma omp for schedule(static)
    for (int g = 0; g < ngroups; ++g) {
      const int e0 = lanes * g;
      if (quad) {
        const BeamPairInput in[4] = {input(e0), input(e0 + 1), input(e0 + 2), input(e0 + 3)};
        const BeamPairInput* pin[4] = {&in[0], &in[1], &in[2], &in[3]};
        ElementForces* pout[4] = {&buf[e0], &buf[e0 + 1], &buf[e0 + 2], &buf[e0 + 3]};
        beam_forces_quad(pin, pout);
      } else {
        beam_forces_pair(input(e0), input(e0 + 1), buf[e0], buf[e0 + 1]);
      }
    }
#pragma omp single
    for (int e = lanes * ngroups; e < ne; ++e) {
      const BeamPairInput in = input(e);
      beam_forces(*in.s, *in.e, *in.xa, *in.xb, *in.Ra, *in.Rb, buf[e]);
    }
#pragma omp for schedule(static)
    for (int n = 0; n < nn; ++n) {
      Vec3 f = Vec3::Zero(), m = Vec3::Zero();
      for (int k = w.node_begin[n]; k < w.node_begin[n + 1]; ++k) {
        const int slot = w.node_slot[k];
        const ElementForces& r = buf[slot >> 1];
        if (slot & 1) {
          f += r.f_b;
          m += r.m_b;
        } else {
          f += r.f_a;
          m += r.m_a;
        }
      }
      out.f[n] = f;
      out.m[n] = m;
    }
    if (energies) {
#pragma omp for schedule(static)
      for (int e = 0; e < ne; ++e) {
        energies->stretch[e] = buf[e].stretch;
        energies->bend[e] = buf[e].bend;
        energies->twist[e] = buf[e].twist;
      }
    }
  }
}

void add_strain_energies(const ElementEnergies& e, EnergyTally& tally) {
  Real s = 0, b = 0, t = 0;
  for (size_t i = 0; i < e.stretch.size(); ++i) {
    s += e.stretch[i];
    b += e.bend[i];
    t += e.twist[i];
  }
  tally.stretch += s;
  tally.bend += b;
  tally.twist += t;
}

}  // namespace braid
