// Wire-wire contact (paper section 2.1.2): element pairs from the broad phase
// (broad_phase.h), closest points of the two segments (segment_distance.h), the contact
// law (contact_law.h) at the closest points, and the pair force split to the four nodes
// by the segment parameters: (1-s, s) on element a, (1-t, t) on element b.
//
//        a0 o-------*-------o a1        P(s): contact point on a,  force +F
//                   | n (from b to a), delta = r_a + r_b - |P - Q|
//        b0 o-------*-------o b1        Q(t): contact point on b,  force -F
//
// One contact per element pair, evaluated so that a contact is counted once:
//  * crossing pairs (|sin angle| >= 2 parallel_sin): the exact closest points, counted
//    once near a node that two elements of a wire share (likewise for b's wire):
//      - a point clamped at the END node of a (s = 1) when a has a next element: skipped,
//        the next element's pair sees the same node or its own interior point;
//      - a point clamped at the START node (s = 0) when a has a previous element:
//        skipped if the previous element's closest point is interior (that pair owns the
//        contact: a straight crossing just before a node), kept if it is clamped too;
//      - an interior point whose neighbour across the nearer node is interior and touching
//        as well (a polyline of a curved wire puts the two a fraction of a micrometre
//        either side of the node): the two share one contact, weights u delta / (u delta
//        + u' delta'), u the distance of each point from the node, continuous as either
//        point reaches the node.  Only points within r_a + r_b of the node look at the
//        neighbour (both interior needs u <= (r_a + r_b) tan(kink): exact up to 45 degrees).
//        With share_gradient (an option) the force is the gradient of the shared energy:
//        -1/2 k delta^2 grad(w) on the nodes of both pairs as well (add_share_gradient),
//        where every share's neighbour pair is a crossing too (|sin| >= max(2
//        parallel_sin, 0.1); a nearly parallel neighbour's share changes as 1 / sin^2, and
//        its change is booked instead), with an exact prefilter before the neighbour's
//        closest points.
//    Before session 18 only the first rule existed, and the braid's crossings on nodes
//    counted two or four times (docs/performance.md §20.3).
//  * parallel pairs (|sin angle| <= parallel_sin): the closest pair is a whole interval.
//    The contact point is the midpoint of the overlap of b projected on a, and the pair
//    force is weighted by w = overlap length / mean element length, so that a run of
//    parallel elements carries one k_n delta per element length whatever the relative
//    node offset: the force is smooth as parallel wires slide past each other, and the
//    aligned case is not double counted (end-to-end neighbours overlap with length 0).
//  * in between, w blends linearly in |sin angle| from the parallel to the crossing rule,
//    and the contact parameters (s, t) with it, so that delta and n are continuous.
// k_n = params.k_n or stiffness_fraction * mean(EA_a/l_a, EA_b/l_b); m_eff = m_a m_b /
// (m_a + m_b) with m_a = (1-s) m_a0 + s m_a1 (likewise b).  Forces act on translations
// only (no contact moments, as in the paper).
//
// Friction history: one tangential spring per element pair in contact, keyed by (a, b),
// staged in accumulate(), made permanent in commit(), dropped when the pair separates.
// The same record keeps the pair's weight, penetration and contact point (with or without
// friction), for EnergyTally::nonconservative_work, the energy the rules put into the
// springs without a force doing that work, booked per step over the pairs in contact:
//  * a weight that changes while the pair is loaded (the force is k w delta n, not the
//    gradient of 1/2 w k delta^2; except a crossing's kink shares with share_gradient,
//    paid by their gradient at both ends of the step): 1/4 k (delta_n^2 +
//    delta_n+1^2)(w_n+1 - w_n)
//    (trapezoid) + 1/2 (w_n+1 - w_n) k_t |xi_n|^2 (exact: the spring's ledger is evaluated
//    at xi_n), with w = 0 for a pair out of contact and delta held across the step it
//    enters or leaves: a pair that enters or leaves through its weight (a share that goes
//    to 0 at delta > 0) is booked like any weight change; one that does through delta = 0
//    books ~1/2 w k (v h)^2, negligible;
//  * a contact point that is not the closest pair (the parallel rule's overlap midpoint,
//    and the blend, whose point interpolates between the two rules' points so that it and
//    delta are continuous in the angle) moves along the segments without the force doing
//    the work: f_el (n.(b1 - b0) Dt - n.(a1 - a0) Ds), Ds and Dt the changes of the
//    contact parameters, trapezoid.  (Until session 20 the
//    blend switched from the overlap point to the closest points at 2 parallel_sin: delta
//    jumped there, and that jump was most of the wire-wire energy residual.)
// The record also keeps the pair's dashpot and tangential forces, so that the dashpots'
// and the friction's dissipation is booked by the trapezoidal rule over each step
// (trapezoid_dissipation in contact_law.h; from 0 for a pair entering contact).
// Threads: OpenMP over candidate pairs writing per-pair slots; the nodal gather and the
// energy sums run in pair order, so results are bitwise identical for any thread count
// and do not depend on when the candidate list was rebuilt.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/broad_phase.h"
#include "core/contact_law.h"
#include "core/force_term.h"
#include "core/segment_distance.h"

namespace braid {

struct WireContactParams {
  ContactParams contact = default_wire_contact();
  /// Verlet skin [m]; <= 0 selects 2 x the largest node radius.
  Real skin = 0;
  /// Second-level skin of the broad phase [m] (broad_phase.h): < 0 selects skin / 4,
  /// 0 switches the second list off; otherwise it must be < skin.
  Real inner_skin = -1;
  /// Where inner_skin came from (the config's file and key), for the error when it is not
  /// below the default skin, which is known only once the model is built; "" = unnamed.
  std::string inner_skin_source;
  /// Same-wire elements whose indices differ by <= this never touch (>= 1) [-].
  int exclude_neighbours = 1;
  /// |sin angle| below which two segments are treated as parallel (line contact) [-].
  Real parallel_sin = 0.05;
  /// The kink share's force is the gradient of its energy: with the weights' own
  /// gradient -1/2 k_n delta^2 grad(w) beside k_n w delta n, on the five or six nodes the
  /// share depends on, and an exact prefilter (config key share_gradient).  Off by
  /// default (k_n w delta n alone, bitwise the force of session 20, whose shares' work is
  /// non-conservative): on, the paper stent's crimp and bend residuals fall 4x and 2x,
  /// but the bent deployments' grow (docs/performance.md §23).
  bool share_gradient = false;
  /// Skip the candidates the broad phase shows cannot touch (BroadPhase::certainly_apart:
  /// the gap at its last filter exceeds twice their nodes' largest move since), before
  /// their closest points.  Exact, so the forces are bitwise those without it; false (the
  /// baseline of the tests and benchmarks) evaluates every candidate.
  bool skip_far_pairs = true;
};

/// One active contact (diagnostics).
struct WireContactPoint {
  int a = 0, b = 0;       ///< elements
  Real s = 0, t = 0;      ///< parameters on a and b
  Real delta = 0;         ///< penetration [m]
  Real weight = 1;        ///< pair weight w
  Real f_n = 0;           ///< normal force [N]
  Vec3 force = Vec3::Zero();  ///< total force on a [N]
  Vec3 normal = Vec3::Zero();
  bool slipping = false;
};

class WireContact : public ForceTerm {
 public:
  /// The model must outlive the term (the broad phase keeps a pointer to it); element
  /// stiffnesses are read here, masses and radii at every evaluation.
  WireContact(const RodModel& model, const WireContactParams& params);

  std::string name() const override { return "wire-wire contact"; }
  void accumulate(const RodModel& model, const RodState& s, Real dt, NodalForces& out) override;
  void commit() override;
  void add_energies(EnergyTally& tally) const override;
  void save_state(std::vector<Real>& out) const override;
  void load_state(const std::vector<Real>& in) override;

  const BroadPhase& broad_phase() const { return bp_; }
  const WireContactParams& params() const { return p_; }
  /// Keep the diagnostics of each active contact for contacts() (off by default: a run
  /// does not pay for writing them at every step).
  void record_contacts(bool on) { record_ = on; }
  /// Active contacts of the last accumulate() (staged), in pair order; needs
  /// record_contacts(true) before that accumulate() (std::logic_error otherwise).
  std::vector<WireContactPoint> contacts() const;
  /// Committed pair records (friction spring, weight, penetration; sorted by pair).
  size_t history_size() const { return hist_.size(); }
  /// Candidates of the last accumulate() skipped as certainly apart (skip_far_pairs).
  long skipped_pairs() const { return skipped_; }

 private:
  struct Hist {
    uint64_t key = 0;
    Vec3 xi = Vec3::Zero();
    Real energy = 0;  // 1/2 k_t |xi|^2 [J]
    Real w = -1;      // pair weight (-1: unknown, a checkpoint of the layout before it)
    Real delta = 0;   // penetration [m]
    Real f_damp = 0;  // normal dashpot force [N] (for the trapezoidal dissipation)
    Vec3 f_t = Vec3::Zero();  // tangential force on a [N] (likewise)
    Real s = -1, t = -1;      // contact parameters (-1: unknown)
    Real g_s = 0, g_t = 0;    // f_el n . (a1 - a0), f_el n . (b1 - b0) [N m]
    Real paid = 0;            // 1: the weight was a crossing's, its shares paid by their gradient
  };
  // Per candidate pair, valid where active_[k]: what the ordered gather and commit() read
  // (force, parameters, nodes and elastic energy fill the first 64 bytes); the
  // diagnostics are kept apart (points_, for contacts()).
  struct Slot {
    Vec3 force = Vec3::Zero();  // on a [N]
    Real s = 0, t = 0;
    int nodes[4] = {0, 0, 0, 0};  // a0, a1, b0, b1
    Real elastic = 0, damping = 0, friction = 0;
    Vec3 xi = Vec3::Zero();
    Real e_t = 0;
    Real w = 0, delta = 0, nonconservative_work = 0, f_damp = 0, g_s = 0, g_t = 0;
    Vec3 f_t = Vec3::Zero();
    Real paid = 0;
    bool corrected = false;  // corrections_[k] holds the share gradients' forces
  };
  // A kink share of one side of a pair (near_node_weight's third rule), for its gradient.
  struct KinkShare {
    int nb = -1;                // the neighbour element across the shared node (-1: no share)
    bool next_side = false;     // the neighbour is the next element
    SegmentClosest c;           // the neighbour pair's closest points, in its own order
    Real delta_nb = 0;          // its penetration [m]
    Real u_own = 0, u_nb = 0;   // the two points' distances from the shared node [m]
    Real w = 1;                 // the share
  };
  // The share gradients' nodal forces of one pair (at most six nodes).
  struct Correction {
    int n = 0;
    int node[6] = {0, 0, 0, 0, 0, 0};
    Vec3 f[6];
    void add(int i, const Vec3& v) {
      for (int j = 0; j < n; ++j)
        if (node[j] == i) {
          f[j] += v;
          return;
        }
      node[n] = i;
      f[n++] = v;
    }
  };
  uint64_t key(int a, int b) const { return uint64_t(a) * uint64_t(num_elements_) + uint64_t(b); }
  /// The pair's k_n before its weight [N/m].
  Real pair_k_n(int a, int b) const {
    return p_.contact.k_n > 0 ? p_.contact.k_n : p_.contact.stiffness_fraction * Real(0.5) * (elem_k_[a] + elem_k_[b]);
  }
  Real pair_k_n(uint64_t key) const {
    const uint64_t E = uint64_t(num_elements_);
    return pair_k_n(int(key / E), int(key % E));
  }
  /// Weight of element e's side of the pair (e, o) near e's end nodes (wire_contact.cpp).
  Real near_node_weight(const RodModel& m, const RodState& s, int e, int o, Real u, Real delta, const Vec3& q,
                        bool e_first, KinkShare* share = nullptr) const;
  /// coef x grad(share) of e's side of the pair (e, o) into `out` (wire_contact.cpp).
  void add_share_gradient(const RodModel& m, const RodState& s, int e, int o, bool e_first, const int own_nodes[4],
                          const SegmentClosestGradient& own_grad, Real delta, const KinkShare& share, Real coef,
                          Correction& out) const;
  /// hist_of_ for a new candidate list (one merge of the two sorted key sequences).
  void remap(const std::vector<ElementPair>& pairs);

  WireContactParams p_;
  int num_elements_ = 0;
  Real zeta_ = 0;
  std::vector<Real> elem_k_;  // EA/l_e per element [N/m]
  BroadPhase bp_;
  // Per candidate pair of bp_.pairs() (which changes only inside accumulate()):
  std::vector<Slot> slots_;
  std::vector<Correction> corrections_;  // where slots_[k].corrected
  std::vector<WireContactPoint> points_;  // where record_
  bool record_ = false;
  bool recorded_ = false;  // the last accumulate() recorded points_
  std::vector<unsigned char> active_;  // in contact at the last accumulate()
  std::vector<int> in_contact_;        // the k with active_[k], in increasing order
  std::vector<int> hist_of_;           // index of its committed spring in hist_, or -1
  bool remap_ = true;                  // hist_of_ must be rebuilt before use
  std::vector<Hist> hist_;  // committed, sorted by key
  std::vector<Hist> next_;  // commit() scratch
  Real damping_ = 0, friction_ = 0, elastic_ = 0, nonconservative_work_ = 0;
  Real d_damping_ = 0, d_friction_ = 0, d_nonconservative_work_ = 0, elastic_staged_ = 0;
  bool staged_ = false;  // an accumulate() since the last commit()/load_state()
  long skipped_ = 0;
};

}  // namespace braid
