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
};

class Wall {
 public:
  virtual ~Wall() = default;
  /// Sample the wall at point x [m] and time t [s].  Returns false when the wall does not
  /// act there at all (e.g. beyond the catheter tip); `out` is then unspecified.
  virtual bool sample(const Vec3& x, Real t, WallSample& out) const = 0;
};

}  // namespace braid
