// Broad phase of wire-wire contact: a cell list (binning, paper ref. [36]) over element
// bounding boxes with a Verlet skin.
//
//   build:   every element's AABB, inflated by (radius + skin/2), is binned by its centre
//            into cubic cells of side >= the largest inflated box extent, so boxes that
//            overlap sit in the same or adjacent cells (27-cell stencil).  Candidate pairs
//            are the non-excluded pairs whose boxes overlap AND whose segment distance
//            is <= r_a + r_b + skin.
//   reuse:   while every node has moved less than skin/2 since the build, no pair outside
//            the list can come closer than r_a + r_b (each segment point moves <= skin/2),
//            so the list stays a superset of the contacting pairs.  update() measures the
//            largest node displacement and rebuilds only when it exceeds skin/2.
//   inner:   optional second level (inner_skin in (0, skin)): pairs() is the subset of
//            the cell-list pairs with segment distance <= r_a + r_b + inner_skin, refiltered
//            from the (kept) outer list whenever some node has moved more than
//            inner_skin/2 since the last filter.  A pair left out had distance
//            > r_a + r_b + inner_skin at the filter (or > r_a + r_b + skin at the build),
//            so by the same argument it cannot be in contact: pairs() stays a superset of
//            the contacting pairs, with far fewer far pairs, for one pass over the outer
//            list per filter instead of a cell-list build.
//
//   gaps:    every listed pair keeps its gap at the positions of the last filter (the
//            build without an inner skin), g = segment distance - r_a - r_b, and update()
//            keeps each node's squared move since then.  A segment point moves no more
//            than the larger move of its element's two nodes, so a pair's distance has
//            fallen by at most 2 m, m the largest move of its four nodes: while g > 2 m
//            the pair cannot be in contact (certainly_apart), and the narrow phase may
//            skip it (bitwise the same forces: it would find no contact).
//
// Exclusion: two elements of the same wire whose indices along the wire differ by
// <= exclude_neighbours (>= 1: elements sharing a node are always excluded).
// The list is sorted (a < b, lexicographic), independent of the thread count.
#pragma once

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/rod_model.h"

namespace braid {

struct BroadPhaseParams {
  Real skin = 0;               ///< Verlet skin [m] (> 0)
  int exclude_neighbours = 1;  ///< same-wire exclusion half-width, in elements (>= 1) [-]
  Real inner_skin = 0;         ///< second-level skin [m]: 0 = off, else in (0, skin)
};

using ElementPair = std::pair<int, int>;

class BroadPhase {
 public:
  BroadPhase() = default;
  BroadPhase(const RodModel& model, const BroadPhaseParams& params);

  /// Rebuild if some node moved more than skin/2 since the last build (or never built);
  /// with an inner skin, refilter if some node moved more than inner_skin/2 since the
  /// last filter.  Returns true if pairs() changed (rebuilt or refiltered).
  bool update(const std::vector<Vec3>& x);
  /// Unconditional rebuild (and filter) at positions x.
  void build(const std::vector<Vec3>& x);

  /// Candidate pairs: a superset of the pairs in contact, sorted (a < b).
  const std::vector<ElementPair>& pairs() const { return pairs_; }
  /// The cell-list pairs (within r_a + r_b + skin at the last build); = pairs() without
  /// an inner skin.
  const std::vector<ElementPair>& outer_pairs() const { return inner_ ? outer_ : pairs_; }
  const BroadPhaseParams& params() const { return params_; }
  bool excluded(int a, int b) const;
  /// Contact radius of element e (max of its nodes' radii) [m].
  Real element_radius(int e) const { return radius_[e]; }
  /// True when pairs()[k], whose elements have the nodes a0, a1 and b0, b1, cannot be in
  /// contact at the positions of the last update(): its gap at the last filter, less a
  /// margin for rounding, exceeds twice the largest move of the four nodes since (the
  /// header's "gaps").  False for a NaN position or gap.
  bool certainly_apart(int k, int a0, int a1, int b0, int b1) const {
    const Real g = gap_[k];
    const Real m2 = std::max(std::max(moved2_[a0], moved2_[a1]), std::max(moved2_[b0], moved2_[b1]));
    return g > 0 && g * g > 4 * m2;
  }

  // Statistics.
  long builds() const { return builds_; }
  long filters() const { return filters_; }  ///< inner-list filters, including those of builds
  long updates() const { return updates_; }
  Real last_max_displacement() const { return last_max_disp_; }  ///< [m]
  int cells() const { return cells_; }

 private:
  const RodModel* model_ = nullptr;
  BroadPhaseParams params_;
  std::vector<Real> radius_;
  std::vector<int> wire_, local_;  // wire and index along it, per element
  void filter(const std::vector<Vec3>& x);
  /// Segment distance of elements a and b at positions x [m].
  Real distance(const std::vector<Vec3>& x, int a, int b) const;
  /// gap_ for pairs_ at positions x (the build without an inner skin).
  void fill_gaps(const std::vector<Vec3>& x);

  std::vector<Vec3> x_build_, x_filter_;
  std::vector<ElementPair> pairs_;  // the list in use (inner if enabled)
  std::vector<ElementPair> outer_;  // the cell-list pairs, when inner_
  // Per pair of pairs_: its gap at the last filter (build) less a rounding margin [m]; per
  // node: its squared move since then [m^2] (0 right after a filter).
  std::vector<Real> gap_, moved2_;
  bool inner_ = false;
  long builds_ = 0, filters_ = 0, updates_ = 0;
  Real last_max_disp_ = 0;
  int cells_ = 0;
};

/// Reference O(E^2) search with the same definition (non-excluded pairs with segment
/// distance <= r_a + r_b + skin), sorted.  For tests and the benchmark.
std::vector<ElementPair> brute_force_pairs(const RodModel& model, const std::vector<Vec3>& x,
                                           const BroadPhaseParams& params);

}  // namespace braid
