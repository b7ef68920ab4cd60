// The catheter's centerline during the procedure (SPEC.md "Procedure"):
//   bend = 0: a straight line through the anchor point of the artery centerline, along
//             its tangent there (the stent is crimped in this straight catheter);
//   bend = 1: the artery centerline itself.
// In between, every turning rotation between consecutive centerline segments is scaled
// by `bend` (slerp from the identity) and the polyline is rebuilt outward from the
// anchor, so the anchor point and tangent stay fixed (the stent's midpoint is kept) and
// arc length is preserved at every bend (the catheter does not stretch the stent).
// For the paper's straight–arc–straight artery this is exactly the same family with
// curvature bend * kappa.
#pragma once

#include <vector>

#include "core/centerline.h"

namespace braid {

class CatheterPath {
 public:
  /// `artery`: the target centerline; `s_anchor`: the coordinate kept fixed (0 = arc midpoint).
  CatheterPath(const Centerline& artery, Real s_anchor = 0);
  /// The same with the tangent at the anchor given (unit; e.g. the artery file's stored
  /// tangent) instead of interpolated from the polyline's segment directions.
  CatheterPath(const Centerline& artery, Real s_anchor, const Vec3& anchor_tangent);

  /// The catheter centerline at bend fraction b in [0, 1] (same s coordinates as the artery);
  /// `lanes` as Centerline's (false: for its points only, never projected).
  Centerline at(Real bend, bool lanes = true) const;

  Vec3 anchor_point() const { return anchor_; }
  Vec3 anchor_tangent() const { return tangent_; }
  Real s_anchor() const { return s_anchor_; }

 private:
  std::vector<Real> s_;
  std::vector<Vec3> dir_;      ///< unit direction of every segment
  std::vector<Quat> turn_;     ///< turn_[i]: minimal rotation dir_[i-1] -> dir_[i] (i >= 1)
  int anchor_segment_ = 0;
  Real s_anchor_ = 0;
  Vec3 anchor_ = Vec3::Zero();
  Vec3 tangent_ = Vec3::UnitZ();  ///< continuous artery tangent at the anchor
  Quat anchor_turn_;              ///< tangent_ -> dir_[anchor_segment_]
};

}  // namespace braid
