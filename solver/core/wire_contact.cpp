#include "core/wire_contact.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <omp.h>

#include "core/errors.h"
#include "core/node_partition.h"
#include "core/segment_distance.h"
#include "core/walls.h"

namespace braid {

namespace {
// From this many pairs in contact on, commit() writes the pair records in parallel.
constexpr int kParallelCommitPairs = 1024;

BroadPhaseParams broad_params(const RodModel& m, const WireContactParams& p) {
  BroadPhaseParams b;
  b.exclude_neighbours = p.exclude_neighbours;
  b.skin = p.skin;
  if (!(b.skin > 0)) {
    Real r = 0;
    for (Real x : m.node_radius) r = std::max(r, x);
    b.skin = 2 * r;
  }
  b.inner_skin = p.inner_skin < 0 ? 0.25 * b.skin : p.inner_skin;
  if (!p.inner_skin_source.empty() && !(b.inner_skin < b.skin))
    throw InputError(p.inner_skin_source + ": must be < the skin (" + std::to_string(b.skin * 1e3) + " mm" +
                     (p.skin > 0 ? "" : ", the default: twice the largest wire radius") + "); 0 = off");
  return b;
}
// True when the two segments' bounding boxes are more than `gap` apart along some axis:
// then no point of one is within `gap` of the other (a cheap exact test before the
// segment closest points).  Branch-free: about a third of the candidates fail it, in no
// predictable order.
inline bool boxes_apart(const Vec3& a0, const Vec3& a1, const Vec3& b0, const Vec3& b1, Real gap) {
  Real g = -std::numeric_limits<Real>::infinity();
  for (int i = 0; i < 3; ++i) {
    const Real lo_a = std::min(a0[i], a1[i]), hi_a = std::max(a0[i], a1[i]);
    const Real lo_b = std::min(b0[i], b1[i]), hi_b = std::max(b0[i], b1[i]);
    g = std::max(g, std::max(lo_a - hi_b, lo_b - hi_a));
  }
  return g > gap;
}
}  // namespace

WireContact::WireContact(const RodModel& model, const WireContactParams& params)
    : p_(params), num_elements_(model.num_elements()), bp_(model, broad_params(model, params)) {
  p_.contact.validate();
  if (!(p_.parallel_sin >= 0 && p_.parallel_sin < 0.5)) throw InputError("wire contact: parallel_sin must be in [0, 0.5)");
  zeta_ = damping_ratio_for_restitution(p_.contact.restitution);
  elem_k_.resize(num_elements_);
  for (int e = 0; e < num_elements_; ++e) {
    const Element& el = model.elements[e];
    elem_k_[e] = model.sections[el.section].EA / el.rest_length;
  }
}

void WireContact::remap(const std::vector<ElementPair>& pairs) {
  // Both lists are sorted by key (pairs lexicographically, keys a * E + b), so one merge.
  hist_of_.assign(pairs.size(), -1);
  size_t j = 0;
  for (size_t k = 0; k < pairs.size() && j < hist_.size(); ++k) {
    const uint64_t kk = key(pairs[k].first, pairs[k].second);
    while (j < hist_.size() && hist_[j].key < kk) ++j;
    if (j < hist_.size() && hist_[j].key == kk) hist_of_[k] = static_cast<int>(j);
  }
  remap_ = false;
}

// The weight of element e's side of the pair (e, o) near e's end nodes (the crossing
// rule of wire_contact.h): u is the closest point's parameter on e, delta the pair's
// penetration, q the other element's closest point, e_first whether e is the pair's
// first element.  A neighbour is the next (previous) element of e's wire, if it is not
// excluded against o.  Clamped at the end node with a next element: 0 (the next element
// owns the node).  Clamped at the start node with a previous element: 0 if q's foot on the
// previous element is interior (that pair owns the contact), else 1.  Interior, with the
// neighbour across the nearer node also interior and touching (a kink that puts the two
// points either side of the node): the share u_own delta / (u_own delta + u_nb
// delta_nb), u_* the distances of the points from the node, so the two count once and
// the share goes continuously to 1 (to 0) as the neighbour's point (this one) reaches
// the node.
Real WireContact::near_node_weight(const RodModel& m, const RodState& s, int e, int o, Real u, Real delta,
                                   const Vec3& q, bool e_first, KinkShare* share) const {
  const Wire& w = m.wires[m.elements[e].wire];
  // each rule needs one of the two (the exclusion test is a search): asked only there
  auto has_next = [&] { return e + 1 < w.first_element + w.node_count - 1 && !bp_.excluded(e + 1, o); };
  auto has_prev = [&] { return e > w.first_element && !bp_.excluded(e - 1, o); };
  if (u >= 1) return has_next() ? 0 : 1;
  if (u <= 0) {  // is the previous element's foot of q interior (behind the node)?
    if (!has_prev()) return 1;
    const Element& prev = m.elements[e - 1];
    const Vec3& n0 = s.x[prev.nodes[1]];
    return (q - n0).dot(n0 - s.x[prev.nodes[0]]) < 0 ? 0 : 1;
  }
  const bool next_side = u > Real(0.5);
  // Both points interior and touching needs the own point within reach of the node (its
  // distance from the node is at most reach x tan(kink angle)): exact for kinks up to
  // 45 degrees, and most pairs skip the neighbour's closest point.  (Tested before the
  // neighbour's existence, the dearer test with the same answer.)
  const Real from_node = (next_side ? 1 - u : u) * m.elements[e].rest_length;
  if (from_node > bp_.element_radius(e) + bp_.element_radius(o)) return 1;
  if (next_side ? !has_next() : !has_prev()) return 1;
  const int nb = next_side ? e + 1 : e - 1;
  // A prefilter before the neighbour's closest points.  With the shares' gradient the
  // exact one: the neighbour's box farther than reach from o's (it cannot touch, its share
  // is 0), so the share is continuous and its gradient pays all of its work.  Without it
  // (the rule before session 21) one on q, the other element's closest point: the
  // neighbour's point can be interior and touching only if q's foot on the neighbour lies
  // past the shared node N and within reach; where it fails the neighbour's share is near
  // 0 but not 0 (a jump; with the gradient and this prefilter the paper kappa 0.05 case
  // left 6.0e-5 J of its wire-wire residual unbooked, with the exact one (and without
  // the neighbour guard in accumulate) 8.6e-6 J:
  // docs/performance.md §23); it spares most pairs the closest points.
  const Element& en = m.elements[nb];
  const Element& eo = m.elements[o];
  const Real reach = bp_.element_radius(nb) + bp_.element_radius(o);
  if (p_.share_gradient) {
    if (boxes_apart(s.x[en.nodes[0]], s.x[en.nodes[1]], s.x[eo.nodes[0]], s.x[eo.nodes[1]], reach)) return 1;
  } else {
    const Vec3& n0 = s.x[next_side ? en.nodes[0] : en.nodes[1]];  // the shared node
    const Vec3 along = s.x[next_side ? en.nodes[1] : en.nodes[0]] - n0;
    const Real len2 = along.squaredNorm();
    const Real f = (q - n0).dot(along);
    if (!(f > 0) || !(len2 > 0)) return 1;
    const Vec3 foot = n0 + std::min(Real(1), f / len2) * along;
    if (!((q - foot).squaredNorm() < reach * reach)) return 1;
  }
  // the closest points of the pair (nb, o), in the pair's own order
  const SegmentClosest c =
      e_first ? segment_closest(s.x[en.nodes[0]], s.x[en.nodes[1]], s.x[eo.nodes[0]], s.x[eo.nodes[1]], kParallelSin, reach)
              : segment_closest(s.x[eo.nodes[0]], s.x[eo.nodes[1]], s.x[en.nodes[0]], s.x[en.nodes[1]], kParallelSin, reach);
  const Real param = e_first ? c.s : c.t, delta_nb = reach - c.distance;  // -inf beyond reach
  const Real u_nb = next_side ? param : 1 - param;  // the neighbour's point from the shared node
  if (!(u_nb > 0) || !(delta_nb > 0)) return 1;
  const Real own = from_node * delta;
  const Real other = u_nb * m.elements[nb].rest_length * delta_nb;
  const Real weight = own + other > 0 ? own / (own + other) : Real(0.5);
  if (share && own > 0 && other > 0)
    *share = KinkShare{nb, next_side, c, delta_nb, from_node, u_nb * m.elements[nb].rest_length, weight};
  return weight;
}

// The share w = A / (A + B), A = u_own delta, B = u_nb delta_nb (near_node_weight), has
// grad w = w (1 - w) (grad A / A - grad B / B), grad A / A = grad u_own / u_own + grad
// delta / delta; u and delta are functions of the two pairs' closest points
// (segment_closest_gradient: delta = r - distance, u = the point's parameter from the
// shared node times the rest length).  Adds coef x grad w on the pair's four nodes and on
// the neighbour pair's (two of them shared).  `own_nodes` and `own_grad` are the pair's
// nodes in its order and its closest points' gradient (one per pair, for both sides).
void WireContact::add_share_gradient(const RodModel& m, const RodState& s, int e, int o, bool e_first,
                                     const int own_nodes[4], const SegmentClosestGradient& own_grad, Real delta,
                                     const KinkShare& ks, Real coef, Correction& out) const {
  const Real g = coef * ks.w * (1 - ks.w);
  auto add = [&](const int nodes[4], const SegmentClosestGradient& gr, Real d, Real du, Real factor) {
    for (int i = 0; i < 4; ++i) out.add(nodes[i], factor * (du * (e_first ? gr.s[i] : gr.t[i]) - gr.distance[i] / d));
  };
  // d(u)/d(param) / u: u_own = (next_side ? 1 - param : param) l_e, u_nb = (next_side ?
  // param : 1 - param) l_nb
  add(own_nodes, own_grad, delta, (ks.next_side ? -1 : 1) * m.elements[e].rest_length / ks.u_own, g);
  const Element& en = m.elements[ks.nb];
  const Element& eo = m.elements[o];
  const int nodes[4] = {e_first ? en.nodes[0] : eo.nodes[0], e_first ? en.nodes[1] : eo.nodes[1],
                        e_first ? eo.nodes[0] : en.nodes[0], e_first ? eo.nodes[1] : en.nodes[1]};
  const SegmentClosestGradient gr =
      segment_closest_gradient(s.x[nodes[0]], s.x[nodes[1]], s.x[nodes[2]], s.x[nodes[3]], ks.c);
  add(nodes, gr, ks.delta_nb, (ks.next_side ? 1 : -1) * m.elements[ks.nb].rest_length / ks.u_nb, -g);
}

void WireContact::accumulate(const RodModel& m, const RodState& s, Real dt, NodalForces& out) {
  const bool rebuilt = bp_.update(s.x);
  const std::vector<ElementPair>& pairs = bp_.pairs();
  const int P = static_cast<int>(pairs.size());
  const ContactParams& cp = p_.contact;
  const bool fric = cp.has_friction();
  if (rebuilt || remap_ || hist_of_.size() != pairs.size()) remap(pairs);
  slots_.resize(P);
  if (record_) points_.resize(P);
  const bool gradient = p_.share_gradient;
  if (gradient) corrections_.resize(P);
  recorded_ = record_;
  active_.resize(P);
  const Real ps = p_.parallel_sin;
  const Real min_sin = std::max(2 * ps, Real(0.1));  // a share's neighbour pair is a crossing (the gradient's guard)
  const bool skip_far = p_.skip_far_pairs;
  long skipped = 0;
  // A contiguous range of the candidates per thread (static): with the node partition,
  // 4-10 % less time per step on two threads than a dynamic schedule's chunks wherever
  // they fall (docs/performance.md §27); the results do not depend on the schedule.
#pragma omp parallel for schedule(static) reduction(+ : skipped) if (P > 512)
  for (int k = 0; k < P; ++k) {
    active_[k] = 0;
    const int a = pairs[k].first, b = pairs[k].second;
    const Element& ea = m.elements[a];
    const Element& eb = m.elements[b];
    const int a0 = ea.nodes[0], a1 = ea.nodes[1], b0 = eb.nodes[0], b1 = eb.nodes[1];
    if (skip_far && bp_.certainly_apart(k, a0, a1, b0, b1)) {  // exact: it would find no contact
      ++skipped;
      continue;
    }
    const Real ra = bp_.element_radius(a), rb = bp_.element_radius(b);
    if (boxes_apart(s.x[a0], s.x[a1], s.x[b0], s.x[b1], (ra + rb) * (1 + 1e-9))) continue;
    SegmentClosest sc = segment_closest(s.x[a0], s.x[a1], s.x[b0], s.x[b1], kParallelSin, ra + rb);
    if (sc.distance >= ra + rb) continue;  // the closest distance bounds every rule below
    // Weight: crossing rule (ownership of end points) blended with the parallel rule.
    const Real lambda = ps > 0 ? std::clamp((2 * ps - sc.sin_angle) / ps, Real(0), Real(1)) : Real(0);
    Real w_cross = 1;
    KinkShare share_a, share_b;  // the sides' kink shares, for their gradient where lambda = 0
    {
      const Real reach = ra + rb, delta0 = reach - sc.distance;  // > 0: the continue above
      const bool want = gradient && lambda == 0 && sc.distance > 0;
      // the common case, a point farther than reach from both ends of its element, inline
      auto far_from_nodes = [reach](Real u, Real l) { return u * l > reach && (1 - u) * l > reach; };
      if (!far_from_nodes(sc.s, ea.rest_length))
        w_cross = near_node_weight(m, s, a, b, sc.s, delta0, sc.point_q, true, want ? &share_a : nullptr);
      if (w_cross > 0 && !far_from_nodes(sc.t, eb.rest_length))
        w_cross *= near_node_weight(m, s, b, a, sc.t, delta0, sc.point_p, false, want ? &share_b : nullptr);
    }
    Real w = w_cross;
    if (lambda > 0) {
      const SegmentClosest so = segment_overlap_point(s.x[a0], s.x[a1], s.x[b0], s.x[b1]);
      const Real la = (s.x[a1] - s.x[a0]).norm(), lb = (s.x[b1] - s.x[b0]).norm();
      const Real overlap = std::max(Real(0), so.overlap_hi - so.overlap_lo) * la;
      const Real w_par = std::min(Real(1), overlap / (0.5 * (la + lb)));
      w = lambda * w_par + (1 - lambda) * w_cross;
      if (lambda >= 1) {
        sc = so;
      } else {  // the contact point blends too, so that it (and delta) is continuous in the angle
        sc.s = lambda * so.s + (1 - lambda) * sc.s;
        sc.t = lambda * so.t + (1 - lambda) * sc.t;
        sc.point_p = s.x[a0] + sc.s * (s.x[a1] - s.x[a0]);
        sc.point_q = s.x[b0] + sc.t * (s.x[b1] - s.x[b0]);
        sc.distance = (sc.point_p - sc.point_q).norm();
      }
    }
    const Real delta = ra + rb - sc.distance;
    if (!(delta > 0) || !(w > 0)) continue;
    const Vec3 d = sc.point_p - sc.point_q;
    Vec3 n;
    if (sc.distance > 1e-12 * (ra + rb)) {
      n = d / sc.distance;
    } else {  // axes intersect: push along the common normal of the two directions
      const Vec3 c = (s.x[a1] - s.x[a0]).cross(s.x[b1] - s.x[b0]);
      n = c.norm() > 0 ? Vec3(c.normalized()) : any_perpendicular(s.x[a1] - s.x[a0]);
    }
    const Real ma = (1 - sc.s) * m.node_mass[a0] + sc.s * m.node_mass[a1];
    const Real mb = (1 - sc.t) * m.node_mass[b0] + sc.t * m.node_mass[b1];
    const Real k_n = pair_k_n(a, b);
    ContactCoefficients c = contact_coefficients(cp, k_n, ma * mb / (ma + mb), zeta_);
    c.k_n *= w;
    c.eta_n *= w;
    c.k_t *= w;
    c.eta_t *= w;
    const Vec3 va = (1 - sc.s) * s.v[a0] + sc.s * s.v[a1];
    const Vec3 vb = (1 - sc.t) * s.v[b0] + sc.t * s.v[b1];
    const Hist* h = hist_of_[k] >= 0 ? &hist_[hist_of_[k]] : nullptr;
    Vec3 xi_old = Vec3::Zero();
    if (fric && h) xi_old = h->xi;
    ContactResult r;
    contact_force(c, n, delta, va - vb, xi_old, fric, dt, r);
    trapezoid_dissipation(n, va - vb, dt, h ? h->f_damp : Real(0), h ? h->f_t : Vec3(Vec3::Zero()), r);
    // A crossing's weight is paid by the shares' gradient (below) where every share's
    // neighbour pair is a crossing too: a nearly parallel neighbour's closest points, and
    // so its share, change as 1 / sin^2 of its angle (then the weight change is booked).
    auto gradient_ok = [&](const KinkShare& ks) { return ks.nb < 0 || (ks.c.sin_angle >= min_sin && ks.c.distance > 0); };
    const bool paid = gradient && lambda == 0 && sc.distance > 0 && gradient_ok(share_a) && gradient_ok(share_b);
    Real nonconservative_work = 0;  // the rules' since the last commit (wire_contact.h): weights, points
    if (!h) {  // a new pair: from weight 0 at its penetration
      nonconservative_work = Real(0.5) * k_n * delta * delta * w;
    } else if (h->w >= 0) {
      // a crossing's shares are paid by their gradient (below) where the force has it
      if (!(paid && h->paid == 1))
        nonconservative_work = Real(0.25) * k_n * (h->delta * h->delta + delta * delta) * (w - h->w);
      if (fric) nonconservative_work += Real(0.5) * c.k_t * xi_old.squaredNorm() - h->energy;
    }
    // A contact point that is not the closest pair (parallel and blended rules) moves along
    // the segments without the force doing the work: f_el (n.d_b Dt - n.d_a Ds).
    const Real f_el = c.k_n * delta;
    const Real g_s = f_el * n.dot(s.x[a1] - s.x[a0]), g_t = f_el * n.dot(s.x[b1] - s.x[b0]);
    if (h && h->s >= 0)
      nonconservative_work += Real(0.5) * ((h->g_t + g_t) * (sc.t - h->t) - (h->g_s + g_s) * (sc.s - h->s));
    active_[k] = 1;
    Slot& sl = slots_[k];
    // The shares' gradient (lambda = 0: sc are the closest points): E = 1/2 k_n w_a w_b
    // delta^2, so -1/2 k_n delta^2 (w_b grad w_a + w_a grad w_b) beside the force at the
    // contact point.
    sl.corrected = paid && (share_a.nb >= 0 || share_b.nb >= 0);
    if (sl.corrected) {
      Correction& co = corrections_[k];
      co.n = 0;
      const Real coef = -Real(0.5) * k_n * delta * delta;
      const int nodes[4] = {a0, a1, b0, b1};
      const SegmentClosestGradient grad = segment_closest_gradient(s.x[a0], s.x[a1], s.x[b0], s.x[b1], sc);
      if (share_a.nb >= 0) add_share_gradient(m, s, a, b, true, nodes, grad, delta, share_a, coef * share_b.w, co);
      if (share_b.nb >= 0) add_share_gradient(m, s, b, a, false, nodes, grad, delta, share_b, coef * share_a.w, co);
    }
    sl.force = r.force;
    sl.s = sc.s;
    sl.t = sc.t;
    sl.nodes[0] = a0;
    sl.nodes[1] = a1;
    sl.nodes[2] = b0;
    sl.nodes[3] = b1;
    sl.xi = r.xi;
    sl.e_t = fric ? 0.5 * c.k_t * r.xi.squaredNorm() : 0;
    sl.elastic = r.elastic_energy;
    sl.damping = r.damping_work;
    sl.friction = r.friction_work;
    sl.w = w;
    sl.delta = delta;
    sl.nonconservative_work = nonconservative_work;
    sl.f_damp = r.f_damp;
    sl.f_t = r.f_t;
    sl.g_s = g_s;
    sl.g_t = g_t;
    sl.paid = paid ? 1 : 0;
    if (record_) points_[k] = WireContactPoint{a, b, sc.s, sc.t, delta, w, r.f_n, r.force, n, r.slipping};
  }
  skipped_ = skipped;
  // The pairs in contact, in increasing k, listed without a branch (whether a candidate
  // touches follows no predictable pattern); the gather and commit() then visit only those.
  in_contact_.resize(P);
  int n_in = 0;
  for (int k = 0; k < P; ++k) {
    in_contact_[n_in] = k;
    n_in += active_[k];
  }
  in_contact_.resize(n_in);
  // Ordered gather, by node range: every thread runs through the pairs in contact in
  // increasing k and adds only to the nodes of its own range (node_partition.h).  Each
  // node's sum is then formed in the order of the serial gather (bitwise the same at any
  // thread count), and no thread writes forces of another thread's nodes: the serial
  // gather wrote the second thread's half of the forces from the first thread's core.
  // The first thread also sums the energies, in the same order.
  const int nn = static_cast<int>(out.f.size());
  Real el = 0, dd = 0, df = 0, dw = 0;
#pragma omp parallel if (nn >= kParallelNodes && n_in > 0)  // the node loops' threshold
  {
    const NodeRange own = thread_nodes(nn, omp_get_thread_num(), omp_get_num_threads());
    const int lo = own.lo, hi = own.hi, t = omp_get_thread_num();
    auto put = [&out, lo, hi](int i, const Vec3& v) {
      if (i >= lo && i < hi) out.f[i] += v;
    };
    for (const int k : in_contact_) {
      const Slot& sl = slots_[k];
      const Vec3& F = sl.force;
      put(sl.nodes[0], (1 - sl.s) * F);
      put(sl.nodes[1], sl.s * F);
      put(sl.nodes[2], -((1 - sl.t) * F));
      put(sl.nodes[3], -(sl.t * F));
      if (sl.corrected) {
        const Correction& co = corrections_[k];
        for (int j = 0; j < co.n; ++j) put(co.node[j], co.f[j]);
      }
    }
    if (t == 0)
      for (const int k : in_contact_) {
        const Slot& sl = slots_[k];
        el += sl.elastic;
        dd += sl.damping;
        df += sl.friction;
        dw += sl.nonconservative_work;
      }
  }
  elastic_staged_ = el;
  d_damping_ = dd;
  d_friction_ = df;
  d_nonconservative_work_ = dw;
  staged_ = true;
}

void WireContact::commit() {
  if (!staged_) return;  // nothing evaluated since the last commit or restart
  staged_ = false;
  Real released = 0;
  {
    // The pairs of the last accumulate(): the list only changes inside accumulate().
    const std::vector<ElementPair>& pairs = bp_.pairs();
    if (pairs.size() != active_.size()) throw std::logic_error("wire contact: commit without a matching accumulate");
    std::vector<Hist>& next = next_;
    const int n_in = static_cast<int>(in_contact_.size());
    next.resize(n_in);
    std::fill(hist_of_.begin(), hist_of_.end(), -1);
    // in the order of the pairs (increasing key), each record from its own slot
#pragma omp parallel for schedule(static) if (n_in >= kParallelCommitPairs)
    for (int j = 0; j < n_in; ++j) {
      const int k = in_contact_[j];
      const Slot& sl = slots_[k];
      hist_of_[k] = j;
      next[j] = Hist{key(pairs[k].first, pairs[k].second), sl.xi, sl.e_t, sl.w, sl.delta, sl.f_damp, sl.f_t,
                     sl.s, sl.t, sl.g_s, sl.g_t, sl.paid};
    }
    // Pairs that left: their friction spring's energy is dissipated (0 without friction),
    // and their weight goes to 0 at their last penetration (wire_contact.h).
    size_t j = 0;
    for (const Hist& h : hist_) {
      while (j < next.size() && next[j].key < h.key) ++j;
      if (j == next.size() || next[j].key != h.key) {
        released += h.energy;
        if (h.w > 0) d_nonconservative_work_ -= Real(0.5) * pair_k_n(h.key) * h.delta * h.delta * h.w;
      }
    }
    hist_.swap(next);
  }
  damping_ += d_damping_;
  friction_ += d_friction_ + released;
  nonconservative_work_ += d_nonconservative_work_;
  elastic_ = elastic_staged_;
  d_damping_ = d_friction_ = d_nonconservative_work_ = 0;
}

void WireContact::add_energies(EnergyTally& t) const {
  t.contact += elastic_;
  t.contact_damping_dissipated += damping_;
  t.friction_dissipated += friction_;
  t.nonconservative_work += nonconservative_work_;
}

std::vector<WireContactPoint> WireContact::contacts() const {
  if (!recorded_ && !active_.empty())
    throw std::logic_error("wire contact: contacts() needs record_contacts(true) before accumulate()");
  std::vector<WireContactPoint> out;
  for (size_t k = 0; k < active_.size(); ++k)
    if (active_[k]) out.push_back(points_[k]);
  return out;
}

// Layout: [damping, friction, elastic, H, then H x (key, xi.x, xi.y, xi.z, energy, w,
// delta, f_damp, f_t.x, f_t.y, f_t.z, s, t, g_s, g_t, paid), then nonconservative_work].
// Keys are < 2^53 for any model below ~9e7 elements, so they are exact as doubles.  Two
// older layouts still load: session 20's (H x 15 values, no paid flag: 0, so the pairs'
// next weight change is booked) and the one before the pair records kept more than
// the spring (H x 5 values, no nonconservative_work): its pairs' weights and points are
// unknown (nothing booked for them at the next step) and their forces 0 (one-point
// dissipation then).
namespace {
constexpr size_t kHistValues = 16, kHistValuesV2 = 15, kHistValuesV1 = 5;
}

void WireContact::save_state(std::vector<Real>& out) const {
  out.insert(out.end(), {damping_, friction_, elastic_, static_cast<Real>(hist_.size())});
  for (const Hist& h : hist_)
    out.insert(out.end(), {static_cast<Real>(h.key), h.xi.x(), h.xi.y(), h.xi.z(), h.energy, h.w, h.delta, h.f_damp,
                           h.f_t.x(), h.f_t.y(), h.f_t.z(), h.s, h.t, h.g_s, h.g_t, h.paid});
  out.push_back(nonconservative_work_);
}

void WireContact::load_state(const std::vector<Real>& in) {
  if (in.size() < 4) throw InputError("wire contact: checkpoint state too short");
  const size_t H = static_cast<size_t>(in[3]);
  const size_t stride = in.size() == 4 + kHistValues * H + 1     ? kHistValues
                        : in.size() == 4 + kHistValuesV2 * H + 1 ? kHistValuesV2
                        : in.size() == 4 + kHistValuesV1 * H     ? kHistValuesV1
                                                                 : 0;
  if (stride == 0) throw InputError("wire contact: checkpoint state has the wrong size");
  const bool current = stride != kHistValuesV1;  // has the pair records
  damping_ = in[0];
  friction_ = in[1];
  elastic_ = in[2];
  nonconservative_work_ = current ? in.back() : 0;
  d_damping_ = d_friction_ = d_nonconservative_work_ = 0;
  hist_.resize(H);
  for (size_t i = 0; i < H; ++i) {
    const Real* p = &in[4 + stride * i];
    Hist& h = hist_[i];
    h = Hist{static_cast<uint64_t>(p[0]), Vec3(p[1], p[2], p[3]), p[4]};
    if (current) {
      h.w = p[5];
      h.delta = p[6];
      h.f_damp = p[7];
      h.f_t = Vec3(p[8], p[9], p[10]);
      h.s = p[11];
      h.t = p[12];
      h.g_s = p[13];
      h.g_t = p[14];
      if (stride == kHistValues) h.paid = p[15];
    }
  }
  slots_.clear();
  points_.clear();
  recorded_ = false;
  active_.clear();
  in_contact_.clear();
  remap_ = true;  // the candidate list is rebuilt at the next accumulate()
  staged_ = false;
}

}  // namespace braid
