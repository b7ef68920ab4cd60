// A rigid wall as seen by a wire node: the signed distance from the node to the wall,
// the wall normal and the wall's own velocity at the closest point.
//
// Sign convention: distance > 0 on the free (fluid) side where wires may be, < 0 inside
// the wall.  The normal points from the wall into the free side, i.e. it is the
// direction in which a penetrating node is pushed.  A node of radius r penetrates by
// delta = r - distance when delta > 0.
#pragma once

#include "core/types.h"

namespace braid {

struct WallSample {
  Real distance = 0;           ///< signed distance [m]
  Vec3 normal = Vec3::UnitZ(); ///< unit normal into the free side
  Vec3 velocity = Vec3::Zero();///< wall velocity at the closest point [m/s]
  /// |grad distance| where the wall's force is the gradient of 1/2 k delta^2 (the SDF with
  /// the gradient normal): the elastic force k delta is scaled by it; 1 otherwise.
  Real gradient_norm = 1;
};

class Wall {
 public:
  virtual ~Wall() = default;
  /// Sample the wall at point x [m] and time t [s].  Returns false when the wall does not
  /// act there at all (e.g. beyond the catheter tip); `out` is then unspecified.
  virtual bool sample(const Vec3& x, Real t, WallSample& out) const = 0;

  /// The same query made for wire node `node` of a model with `num_nodes` nodes (set by
  /// bind_nodes before the first such query), by a caller that needs the normal and the
  /// velocity only where out.distance <= reach (a node of radius `reach` touches the
  /// wall): farther away a wall may set out.distance alone, to sample()'s distance or to
  /// any lower bound of it that is still > reach.  Within reach (and for the return
  /// value) the answer must equal sample()'s.  A wall may keep per-node state (a search
  /// hint, a bound); calls for different nodes may run concurrently, calls for one node
  /// never do.
  virtual bool sample_node(int /*node*/, const Vec3& x, Real t, Real /*reach*/, WallSample& out) const {
    return sample(x, t, out);
  }
  /// Called once by a contact term with its node count, before any sample_node().
  virtual void bind_nodes(int /*num_nodes*/) const {}
  /// Whether quiet_ball() can ever answer true (a wall that keeps per-node bounds).
  virtual bool has_quiet_balls() const { return false; }
  /// A ball (centre `center`, squared radius `radius2` > 0 [m^2]) inside which node `node`
  /// of radius `reach` cannot be acted on by the wall (sample_node() would return false or
  /// a distance > reach), now or later while quiet_epoch() stays the same, from what the
  /// node's last sample_node() saw; false where the wall knows none.  A caller may skip
  /// the node's sample_node() while the node stays inside and treat it as free.
  virtual bool quiet_ball(int /*node*/, Real /*reach*/, Vec3& /*center*/, Real& /*radius2*/) const { return false; }
  /// Changes whenever balls given before may no longer hold (a static wall: never); a
  /// caller drops its balls then.  kNoQuietBalls: the wall gives none at present (a
  /// caller need not ask; the epoch changes before it gives one again).
  virtual unsigned long quiet_epoch() const { return 0; }
  static constexpr unsigned long kNoQuietBalls = ~0UL;
};

}  // namespace braid
