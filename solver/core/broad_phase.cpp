#include "core/broad_phase.h"

#include <algorithm>
#include <cmath>
#include <array>
#include <cstdlib>
#include <limits>
#include <string>

#include <omp.h>

#include "core/errors.h"
#include "core/node_partition.h"
#include "core/segment_distance.h"

namespace braid {

BroadPhase::BroadPhase(const RodModel& model, const BroadPhaseParams& params)
    : model_(&model), params_(params) {
  if (!(params.skin > 0)) throw InputError("broad phase: skin must be > 0");
  if (params.exclude_neighbours < 1) throw InputError("broad phase: exclude_neighbours must be >= 1");
  if (!(params.inner_skin >= 0 && params.inner_skin < params.skin))
    throw InputError("wire contact: the inner skin (" + std::to_string(params.inner_skin * 1e3) +
                     " mm) must be >= 0 (0 = off) and < the skin (" + std::to_string(params.skin * 1e3) + " mm)");
  inner_ = params.inner_skin > 0;
  const int E = model.num_elements();
  radius_.resize(E);
  wire_.resize(E);
  local_.resize(E);
  for (int e = 0; e < E; ++e) {
    const Element& el = model.elements[e];
    radius_[e] = std::max(model.node_radius[el.nodes[0]], model.node_radius[el.nodes[1]]);
    wire_[e] = el.wire;
    local_[e] = e - model.wires[el.wire].first_element;
  }
}

bool BroadPhase::excluded(int a, int b) const {
  if (wire_[a] == wire_[b] && std::abs(local_[a] - local_[b]) <= params_.exclude_neighbours) return true;
  const auto& na = model_->elements[a].nodes;
  const auto& nb = model_->elements[b].nodes;
  return na[0] == nb[0] || na[0] == nb[1] || na[1] == nb[0] || na[1] == nb[1];
}

bool BroadPhase::update(const std::vector<Vec3>& x) {
  ++updates_;
  if (x_build_.size() != x.size()) {
    build(x);
    return true;
  }
  Real m2 = 0, f2 = 0;
  const int n = static_cast<int>(x.size());
  const int nblocks = node_blocks(n);  // the threads' node ranges (node_partition.h)
  Real* moved2 = moved2_.data();       // each node's squared move since the last filter
  if (inner_) {
#pragma omp parallel for schedule(static) reduction(max : m2, f2) if (n >= kParallelNodes)
    for (int b = 0; b < nblocks; ++b) {
      const NodeRange nodes = block_nodes(n, b);
      for (int i = nodes.lo; i < nodes.hi; ++i) {
        m2 = std::max(m2, (x[i] - x_build_[i]).squaredNorm());
        moved2[i] = (x[i] - x_filter_[i]).squaredNorm();
        f2 = std::max(f2, moved2[i]);
      }
    }
  } else {
#pragma omp parallel for schedule(static) reduction(max : m2) if (n >= kParallelNodes)
    for (int b = 0; b < nblocks; ++b) {
      const NodeRange nodes = block_nodes(n, b);
      for (int i = nodes.lo; i < nodes.hi; ++i) {
        moved2[i] = (x[i] - x_build_[i]).squaredNorm();
        m2 = std::max(m2, moved2[i]);
      }
    }
  }
  last_max_disp_ = std::sqrt(m2);
  if (last_max_disp_ > 0.5 * params_.skin) {
    build(x);
    return true;
  }
  if (inner_ && std::sqrt(f2) > 0.5 * params_.inner_skin) {
    filter(x);
    return true;
  }
  return false;
}

namespace {
// body(k, out) for k in [0, n), on OpenMP threads when `parallel`; the per-thread outputs
// are joined in thread order, which with the static schedule (contiguous blocks in thread
// order) is k order: the result does not depend on the thread count.
template <class T, class Body>
std::vector<T> collect_in_order(int n, bool parallel, Body body) {
  std::vector<std::vector<T>> local(omp_get_max_threads());
#pragma omp parallel if (parallel)
  {
    std::vector<T>& out = local[omp_get_thread_num()];
#pragma omp for schedule(static)
    for (int k = 0; k < n; ++k) body(k, out);
  }
  std::vector<T> all;
  for (auto& l : local) all.insert(all.end(), l.begin(), l.end());
  return all;
}
// The gap kept for certainly_apart: distance - reach less a margin far above the rounding
// of the two distances compared (the filter's and the narrow phase's, ~1e-16 of the
// coordinates; the margin is 1e-9 of the contact distance).
inline Real kept_gap(Real distance, Real reach) { return distance - reach - 1e-9 * reach; }
}  // namespace

Real BroadPhase::distance(const std::vector<Vec3>& x, int a, int b) const {
  const auto& na = model_->elements[a].nodes;
  const auto& nb = model_->elements[b].nodes;
  return segment_closest(x[na[0]], x[na[1]], x[nb[0]], x[nb[1]]).distance;
}

void BroadPhase::fill_gaps(const std::vector<Vec3>& x) {
  const int P = static_cast<int>(pairs_.size());
  gap_.resize(P);
#pragma omp parallel for schedule(static) if (P > 4096)
  for (int k = 0; k < P; ++k) {
    const auto [a, b] = pairs_[k];
    gap_[k] = kept_gap(distance(x, a, b), radius_[a] + radius_[b]);
  }
}

void BroadPhase::filter(const std::vector<Vec3>& x) {
  ++filters_;
  x_filter_ = x;
  moved2_.assign(x.size(), 0);
  using Kept = std::pair<ElementPair, Real>;  // a pair and its kept gap
  const std::vector<Kept> kept = collect_in_order<Kept>(
      static_cast<int>(outer_.size()), outer_.size() > 4096, [&](int k, std::vector<Kept>& out) {
        const auto [a, b] = outer_[k];
        const Real d = distance(x, a, b), reach = radius_[a] + radius_[b];
        if (d <= reach + params_.inner_skin) out.emplace_back(outer_[k], kept_gap(d, reach));
      });
  pairs_.resize(kept.size());
  gap_.resize(kept.size());
  for (size_t k = 0; k < kept.size(); ++k) {
    pairs_[k] = kept[k].first;
    gap_[k] = kept[k].second;
  }
}

namespace {
struct Box {
  Vec3 lo, hi;
};
inline bool overlap(const Box& a, const Box& b) {
  return (a.lo.array() <= b.hi.array()).all() && (b.lo.array() <= a.hi.array()).all();
}
}  // namespace

void BroadPhase::build(const std::vector<Vec3>& x) {
  ++builds_;
  x_build_ = x;
  last_max_disp_ = 0;
  const RodModel& m = *model_;
  const int E = m.num_elements();
  pairs_.clear();
  outer_.clear();
  gap_.clear();
  moved2_.assign(x.size(), 0);
  if (E < 2) {
    if (inner_) filter(x);
    return;
  }
  // 1. Inflated boxes and the cell size.
  std::vector<Box> box(E);
  Real h = 0;
  Vec3 lo = Vec3::Constant(std::numeric_limits<Real>::infinity()), hi = -lo;
  for (int e = 0; e < E; ++e) {
    const Vec3& p = x[m.elements[e].nodes[0]];
    const Vec3& q = x[m.elements[e].nodes[1]];
    const Real pad = radius_[e] + 0.5 * params_.skin;
    box[e].lo = p.cwiseMin(q).array() - pad;
    box[e].hi = p.cwiseMax(q).array() + pad;
    h = std::max(h, (box[e].hi - box[e].lo).maxCoeff());
    lo = lo.cwiseMin(box[e].lo);
    hi = hi.cwiseMax(box[e].hi);
  }
  // 2. Grid: cap the cell count at ~8 per element so a spread-out scene stays cheap.
  std::array<long, 3> n;
  auto dims = [&](Real hh) {
    for (int a = 0; a < 3; ++a) n[a] = std::max<long>(1, static_cast<long>(std::floor((hi[a] - lo[a]) / hh)) + 1);
    return n[0] * n[1] * n[2];
  };
  const long cap = 8L * E + 64;
  long total = dims(h);
  while (total > cap) {
    h *= std::cbrt(static_cast<Real>(total) / cap) * 1.01;
    total = dims(h);
  }
  cells_ = static_cast<int>(total);
  std::vector<int> cell_of(E);
  std::vector<int> start(total + 1, 0);
  auto coord = [&](const Vec3& c, int a) {
    return std::clamp<long>(static_cast<long>(std::floor((c[a] - lo[a]) / h)), 0, n[a] - 1);
  };
  for (int e = 0; e < E; ++e) {
    const Vec3 c = 0.5 * (box[e].lo + box[e].hi);
    cell_of[e] = static_cast<int>((coord(c, 0) * n[1] + coord(c, 1)) * n[2] + coord(c, 2));
    ++start[cell_of[e] + 1];
  }
  for (long c = 0; c < total; ++c) start[c + 1] += start[c];
  std::vector<int> members(E);
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (int e = 0; e < E; ++e) members[fill[cell_of[e]]++] = e;
  }
  // 3. Pairs: 27-cell stencil, box test, then the exact segment distance cut.
  pairs_ = collect_in_order<ElementPair>(E, E > 1024, [&](int a, std::vector<ElementPair>& out) {
    const long c = cell_of[a];
    const long ci = c / (n[1] * n[2]), cj = (c / n[2]) % n[1], ck = c % n[2];
    for (long i = std::max<long>(ci - 1, 0); i <= std::min(ci + 1, n[0] - 1); ++i)
      for (long j = std::max<long>(cj - 1, 0); j <= std::min(cj + 1, n[1] - 1); ++j)
        for (long k = std::max<long>(ck - 1, 0); k <= std::min(ck + 1, n[2] - 1); ++k) {
          const long cc = (i * n[1] + j) * n[2] + k;
          for (int idx = start[cc]; idx < start[cc + 1]; ++idx) {
            const int b = members[idx];
            if (b <= a || !overlap(box[a], box[b]) || excluded(a, b)) continue;
            if (distance(x, a, b) <= radius_[a] + radius_[b] + params_.skin) out.emplace_back(a, b);
          }
        }
  });
  std::sort(pairs_.begin(), pairs_.end());
  if (inner_) {
    outer_.swap(pairs_);
    filter(x);
  } else {
    fill_gaps(x);
  }
}

std::vector<ElementPair> brute_force_pairs(const RodModel& model, const std::vector<Vec3>& x,
                                           const BroadPhaseParams& params) {
  BroadPhase bp(model, params);  // for radii and the exclusion rule only
  std::vector<ElementPair> out;
  const int E = model.num_elements();
  for (int a = 0; a < E; ++a)
    for (int b = a + 1; b < E; ++b) {
      if (bp.excluded(a, b)) continue;
      const SegmentClosest sc = segment_closest(x[model.elements[a].nodes[0]], x[model.elements[a].nodes[1]],
                                                x[model.elements[b].nodes[0]], x[model.elements[b].nodes[1]]);
      if (sc.distance <= bp.element_radius(a) + bp.element_radius(b) + params.skin) out.emplace_back(a, b);
    }
  return out;
}

}  // namespace braid
