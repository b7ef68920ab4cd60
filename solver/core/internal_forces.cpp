#include "core/internal_forces.h"

#include <omp.h>

#include <algorithm>

#include "core/node_partition.h"
#include "core/rotation_lanes.h"

namespace braid {

void InternalForceWorkspace::prepare(const RodModel& model) {
  const int ne = model.num_elements(), nn = model.num_nodes();
  if (prepared_elements == ne && prepared_nodes == nn) return;
  prepared_elements = ne;
  prepared_nodes = nn;
  element.clear();
  node_begin.assign(nn + 1, 0);
  for (const Element& e : model.elements) {
    ++node_begin[e.nodes[0] + 1];
    ++node_begin[e.nodes[1] + 1];
  }
  for (int i = 0; i < nn; ++i) node_begin[i + 1] += node_begin[i];
  ordered = true;  // elements in order of their first node (every wire of the builders)
  for (int e = 1; e < ne; ++e) ordered = ordered && model.elements[e].nodes[0] >= model.elements[e - 1].nodes[0];
  // A chain: element e joins a and a + 1, the first nodes strictly increase, and every node
  // is the end of some element.  Then a node's ends in element order are at most the end b
  // of the element before it and the end a of the element after it.
  chain = ne > 0;
  for (int e = 0; e < ne && chain; ++e) {
    const Element& E = model.elements[e];
    chain = E.nodes[1] == E.nodes[0] + 1 && (e == 0 || E.nodes[0] > model.elements[e - 1].nodes[0]);
  }
  for (int n = 0; n < nn && chain; ++n) chain = node_begin[n + 1] > node_begin[n];
  node_slot.assign(2 * ne, 0);
  std::vector<int> fill(node_begin.begin(), node_begin.end() - 1);
  for (int e = 0; e < ne; ++e)  // increasing e, so every node's list is sorted
    for (int end = 0; end < 2; ++end) node_slot[fill[model.elements[e].nodes[end]]++] = 2 * e + end;
}

namespace {

/// The first group of `lanes` elements of thread t of nt (t == nt: the number of groups):
/// the group of the first element whose first node is in the thread's nodes, rounded up.
int first_group(const RodModel& model, bool ordered, int lanes, int t, int nt) {
  const int ne = model.num_elements(), nn = model.num_nodes(), ngroups = ne / lanes;
  if (t == 0) return 0;
  if (t == nt) return ngroups;
  if (!ordered) {  // no node order to follow: the static split of the groups
    const int q = ngroups / nt, r = ngroups % nt;
    return t * q + std::min(t, r);
  }
  const int node = thread_nodes(nn, t, nt).lo;
  const Element* el = model.elements.data();
  const Element* e = std::partition_point(el, el + ne, [node](const Element& x) { return x.nodes[0] < node; });
  return std::min(ngroups, static_cast<int>((e - el + lanes - 1) / lanes));
}

BeamPairInput pair_input(const RodModel& model, const RodState& s, const Mat3* Ra, const Mat3* Rb, int e) {
  const Element& E = model.elements[e];
  return BeamPairInput{&model.sections[E.section], &E, &s.x[E.nodes[0]], &s.x[E.nodes[1]], Ra, Rb};
}

// The elements e0 ... e0 + lanes - 1 into out[0 ...]: four per kernel call with AVX
// (`quad`), else two (the lanes of a vector register; bitwise the same as one at a time).
template <class Input>
void group_forces(bool quad, int e0, const Input& input, ElementForces* out) {
  if (quad) {
    const BeamPairInput in[4] = {input(e0), input(e0 + 1), input(e0 + 2), input(e0 + 3)};
    const BeamPairInput* pin[4] = {&in[0], &in[1], &in[2], &in[3]};
    ElementForces* pout[4] = {&out[0], &out[1], &out[2], &out[3]};
    beam_forces_quad(pin, pout);
  } else {
    beam_forces_pair(input(e0), input(e0 + 1), out[0], out[1]);
  }
}

/// One element alone (the rest of the division into groups).
void element_forces(const BeamPairInput& in, ElementForces& out) {
  beam_forces(*in.s, *in.e, *in.xa, *in.xb, *in.Ra, *in.Rb, out);
}

// The gather path: every node's matrix, every element into the buffer, then every node
// sums its element ends through the lists.
void gather_path(const RodModel& model, const RodState& s, NodalForces& out, ElementEnergies* energies,
                 InternalForceWorkspace& w) {
  const int ne = model.num_elements(), nn = model.num_nodes();
  const Element* el = model.elements.data();
  w.element.resize(ne);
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
    const int g_lo = first_group(model, w.ordered, lanes, t, nt), g_hi = first_group(model, w.ordered, lanes, t + 1, nt);
    const int nblocks = node_blocks(nn);
    // Each node's matrix once (an interior node is the end of two elements); the same
    // conversion the kernel would do, so the forces are bitwise those of the quaternion call.
#pragma omp for schedule(static)
    for (int b = 0; b < nblocks; ++b) {
      const NodeRange nodes = block_nodes(nn, b);
      for (int n = nodes.lo; n < nodes.hi; ++n) R[n] = s.q[n].toRotationMatrix();
    }
    // The groups of elements, the rest of the division alone.
    auto input = [&](int e) { return pair_input(model, s, &R[el[e].nodes[0]], &R[el[e].nodes[1]], e); };
    for (int g = g_lo; g < g_hi; ++g) group_forces(quad, lanes * g, input, buf + lanes * g);
    if (t == nt - 1)
      for (int e = lanes * ngroups; e < ne; ++e) element_forces(input(e), buf[e]);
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

// The chain path (see internal_forces.h): no per-node matrix array, no per-element buffer,
// no lists.  Node a's sum is started from zero by the element that ends there (or, for a
// wire's first node, by the element that starts there) and completed by the next one, the
// operations of the gather path's loop in its order.
void chain_path(const RodModel& model, const RodState& s, NodalForces& out, ElementEnergies* energies) {
  const int ne = model.num_elements();
  const Element* el = model.elements.data();
  const bool quad = beam_forces_quad_vectorized();
  Vec3* F = out.f.data();
  Vec3* M = out.m.data();
#pragma omp parallel if (ne >= 512)
  {
    const int nt = omp_get_num_threads(), t = omp_get_thread_num();
    const int lanes = quad ? 4 : 2;
    const int ngroups = ne / lanes;
    const int e_lo = lanes * first_group(model, true, lanes, t, nt);
    const int e_hi = t == nt - 1 ? ne : lanes * first_group(model, true, lanes, t + 1, nt);
    // The triads as matrices in a ring, converted in node order as the elements need them:
    // a group of four elements spans at most 8 nodes (a + 1 per element, a wire's start
    // skipping one), so 16 slots hold every matrix a group reads.
    constexpr int kRing = 16;
    Mat3 ring[kRing];
    int next = e_lo < e_hi ? el[e_lo].nodes[0] : 0;
    // Four at a time where the CPU has AVX (bitwise toRotationMatrix's, rotation_lanes.h;
    // the orientations are packed, 4 doubles each).
    static_assert(sizeof(Quat) == 4 * sizeof(double), "Quat must be four packed doubles");
    auto need = [&](int upto) {
      if (quad)
        for (; next + 3 <= upto; next += 4) {
          double* const slots[4] = {ring[next & (kRing - 1)].data(), ring[(next + 1) & (kRing - 1)].data(),
                                    ring[(next + 2) & (kRing - 1)].data(), ring[(next + 3) & (kRing - 1)].data()};
          lanes::matrices4_avx(s.q[next].coeffs().data(), slots);
        }
      for (; next <= upto; ++next) ring[next & (kRing - 1)] = s.q[next].toRotationMatrix();
    };
    auto input = [&](int e) {
      return pair_input(model, s, &ring[el[e].nodes[0] & (kRing - 1)], &ring[el[e].nodes[1] & (kRing - 1)], e);
    };
    // Node b's sum waits in `pending` until the next element adds its end a (or starts
    // another wire), so that every node is written once.  The end a of this thread's first
    // element, when the previous element (another thread's) ends at its node, is added
    // after the barrier.
    int pending = -1;
    Vec3 pf = Vec3::Zero(), pm = Vec3::Zero();
    bool deferred = false;
    Vec3 fa_first = Vec3::Zero(), ma_first = Vec3::Zero();
    auto add = [&](int e, const ElementForces& r) {
      const int a = el[e].nodes[0], b = el[e].nodes[1];
      if (pending == a) {  // a is the end of element e - 1
        pf += r.f_a;
        pm += r.m_a;
        F[a] = pf;
        M[a] = pm;
      } else {
        if (pending >= 0) {  // the last node of a wire
          F[pending] = pf;
          M[pending] = pm;
        }
        if (e == e_lo && e > 0 && el[e - 1].nodes[1] == a) {
          deferred = true;
          fa_first = r.f_a;
          ma_first = r.m_a;
        } else {
          Vec3 f = Vec3::Zero(), m = Vec3::Zero();
          f += r.f_a;
          m += r.m_a;
          F[a] = f;
          M[a] = m;
        }
      }
      pending = b;  // element e is b's first
      pf.setZero();
      pm.setZero();
      pf += r.f_b;
      pm += r.m_b;
      if (energies) {
        energies->stretch[e] = r.stretch;
        energies->bend[e] = r.bend;
        energies->twist[e] = r.twist;
      }
    };
    ElementForces r[4];
    const int e_groups = std::min(e_hi, lanes * ngroups);
    for (int e0 = e_lo; e0 < e_groups; e0 += lanes) {
      need(el[e0 + lanes - 1].nodes[1]);
      group_forces(quad, e0, input, r);
      for (int j = 0; j < lanes; ++j) add(e0 + j, r[j]);
    }
    for (int e = std::max(e_lo, e_groups); e < e_hi; ++e) {  // the last thread: the rest alone
      need(el[e].nodes[1]);
      element_forces(input(e), r[0]);
      add(e, r[0]);
    }
    if (pending >= 0) {
      F[pending] = pf;
      M[pending] = pm;
    }
#pragma omp barrier
    if (deferred) {
      const int a = el[e_lo].nodes[0];
      F[a] += fa_first;
      M[a] += ma_first;
    }
  }
}

}  // namespace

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
  if (w.chain && w.chain_path)
    chain_path(model, s, out, energies);
  else
    gather_path(model, s, out, energies, w);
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
