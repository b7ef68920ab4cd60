#include "core/internal_forces.h"

#include <omp.h>

#include <algorithm>

#include "core/node_partition.h"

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
  ordered = true;  // elements in order of their first node (every wire of the builders)
  for (int e = 1; e < ne; ++e) ordered = ordered && model.elements[e].nodes[0] >= model.elements[e - 1].nodes[0];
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
    // The threads' shares follow the node partition (node_partition.h): each node's matrix
    // and force on the thread of its block, each element on the thread of its first node's
    // block (groups of lanes elements: the group of its first element).
    const int nt = omp_get_num_threads(), t = omp_get_thread_num();
    const int lanes = quad ? 4 : 2;
    const int ngroups = ne / lanes;
    auto first_group = [&](int thread) {  // the first group of `thread`'s share
      if (thread == 0) return 0;
      if (thread == nt) return ngroups;
      if (!w.ordered) {  // no node order to follow: the static split of the groups
        const int q = ngroups / nt, r = ngroups % nt;
        return thread * q + std::min(thread, r);
      }
      const int node = thread_nodes(nn, thread, nt).lo;
      const Element* e = std::partition_point(el, el + ne, [node](const Element& x) { return x.nodes[0] < node; });
      return std::min(ngroups, static_cast<int>((e - el + lanes - 1) / lanes));
    };
    const int g_lo = first_group(t), g_hi = first_group(t + 1);
    const int nblocks = node_blocks(nn);
    // Each node's matrix once (an interior node is the end of two elements); the same
    // conversion the kernel would do, so the forces are bitwise those of the quaternion call.
#pragma omp for schedule(static)
    for (int b = 0; b < nblocks; ++b) {
      const NodeRange nodes = block_nodes(nn, b);
      for (int n = nodes.lo; n < nodes.hi; ++n) R[n] = s.q[n].toRotationMatrix();
    }
    // Four elements per kernel call with AVX, else two (the lanes of a vector register;
    // bitwise the same as one at a time), the rest of the division alone.
    auto input = [&](int e) {
      const Element& E = el[e];
      const int a = E.nodes[0], b = E.nodes[1];
      return BeamPairInput{&model.sections[E.section], &E, &s.x[a], &s.x[b], &R[a], &R[b]};
    };
    for (int g = g_lo; g < g_hi; ++g) {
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
    if (t == nt - 1)
      for (int e = lanes * ngroups; e < ne; ++e) {
        const BeamPairInput in = input(e);
        beam_forces(*in.s, *in.e, *in.xa, *in.xb, *in.Ra, *in.Rb, buf[e]);
      }
#pragma omp barrier
#pragma omp for schedule(static)
    for (int b = 0; b < nblocks; ++b) {
      const NodeRange nodes = block_nodes(nn, b);
      for (int n = nodes.lo; n < nodes.hi; ++n) {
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
    }
    if (energies)  // by the kernel's shares (no barrier needed before: each its own elements)
      for (int e = lanes * g_lo; e < (t == nt - 1 ? ne : lanes * g_hi); ++e) {
        energies->stretch[e] = buf[e].stretch;
        energies->bend[e] = buf[e].bend;
        energies->twist[e] = buf[e].twist;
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
