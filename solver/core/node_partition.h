// The threads' shares of the nodes in a step's loops.
//
// Nodes go to threads in contiguous ranges of whole blocks of kNodeBlock nodes, the blocks
// split as OpenMP's static schedule splits a loop over them (libgomp: the first
// nblocks % T threads get one block more).  Every per-node loop of a step follows this
// partition (the integrator's predictor and corrector, the internal forces' node loops and
// their elements, the walls, the broad phase's motion check, the wire-contact gather), so
// that a node's data stays in the cache of the core that wrote it from the predictor to
// the corrector: in this machine's slow periods a cache line that moves between the two
// cores costs more than the arithmetic on it (docs/performance.md §27).  Sums over nodes
// are formed per block and then over the blocks in order: the same operations at any
// thread count.
#pragma once

#include <algorithm>

namespace braid {

constexpr int kNodeBlock = 32;

/// The per-node loops run on several threads from this many nodes on (below it the fork
/// costs more than it saves); the partition matters only then.
constexpr int kParallelNodes = 2048;

inline int node_blocks(int n) { return (n + kNodeBlock - 1) / kNodeBlock; }

struct NodeRange {
  int lo = 0, hi = 0;  ///< [lo, hi)
};

/// The nodes of block b of n nodes.
inline NodeRange block_nodes(int n, int b) { return {b * kNodeBlock, std::min(n, (b + 1) * kNodeBlock)}; }

/// The nodes of thread t of nt: the blocks a schedule(static) loop over node_blocks(n)
/// gives that thread.
inline NodeRange thread_nodes(int n, int t, int nt) {
  const int nb = node_blocks(n), q = nb / nt, r = nb % nt;
  const int b0 = t * q + std::min(t, r), b1 = b0 + q + (t < r ? 1 : 0);
  return {std::min(n, b0 * kNodeBlock), std::min(n, b1 * kNodeBlock)};
}

}  // namespace braid
