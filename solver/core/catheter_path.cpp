#include "core/catheter_path.h"

#include <algorithm>

namespace braid {

CatheterPath::CatheterPath(const Centerline& artery, Real s_anchor)
    : CatheterPath(artery, s_anchor, artery.tangent(s_anchor)) {}

CatheterPath::CatheterPath(const Centerline& artery, Real s_anchor, const Vec3& anchor_tangent)
    : s_(artery.s()), s_anchor_(s_anchor) {
  const auto& p = artery.points();
  const int n = static_cast<int>(p.size()) - 1;
  dir_.resize(n);
  turn_.assign(n, Quat::Identity());
  for (int i = 0; i < n; ++i) dir_[i] = (p[i + 1] - p[i]).normalized();
  for (int i = 1; i < n; ++i) turn_[i] = Quat::FromTwoVectors(dir_[i - 1], dir_[i]);
  anchor_segment_ = static_cast<int>(std::upper_bound(s_.begin(), s_.end(), s_anchor) - s_.begin()) - 1;
  anchor_segment_ = std::clamp(anchor_segment_, 0, n - 1);
  anchor_ = artery.point(s_anchor);
  tangent_ = anchor_tangent;
  anchor_turn_ = Quat::FromTwoVectors(tangent_, dir_[anchor_segment_]);
}

Centerline CatheterPath::at(Real bend, bool lanes) const {
  const int n = static_cast<int>(dir_.size());
  const int a = anchor_segment_;
  std::vector<Vec3> d(n);
  const Quat id = Quat::Identity();
  d[a] = (id.slerp(bend, anchor_turn_) * tangent_).normalized();
  for (int i = a + 1; i < n; ++i) d[i] = (id.slerp(bend, turn_[i]) * d[i - 1]).normalized();
  for (int i = a - 1; i >= 0; --i) d[i] = (id.slerp(bend, turn_[i + 1]).conjugate() * d[i + 1]).normalized();
  std::vector<Vec3> pts(n + 1);
  pts[a] = anchor_ - (s_anchor_ - s_[a]) * d[a];
  for (int i = a; i < n; ++i) pts[i + 1] = pts[i] + (s_[i + 1] - s_[i]) * d[i];
  for (int i = a - 1; i >= 0; --i) pts[i] = pts[i + 1] - (s_[i + 1] - s_[i]) * d[i];
  return Centerline(std::move(pts), s_, lanes);
}

}  // namespace braid
