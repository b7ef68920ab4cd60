// Means over the interval since the last sample of quantities known at every accepted
// step (a wall's total normal force, a clamp's reaction moment), as integral / interval:
// the instantaneous values chatter as single nodes touch and leave a wall, their means
// do not.  After every accepted step of length h, add(k, h, value) with the value of that
// step's force evaluation; at a sample, mean(k, t) for each quantity, then restart(t).
// The bench scenes (radial force, end moments) and the deployment's history (catheter and
// pusher forces) use it; save()/load() keep a sample interval across a restart.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "core/errors.h"
#include "core/types.h"

namespace braid {

template <int N>
class IntervalMeans {
 public:
  explicit IntervalMeans(Real t_start = 0) : t_start_(t_start) {}

  void add(int k, Real h, Real value) { integral_[k] += h * value; }
  /// Whether time has passed since the interval started (a zero interval has no mean).
  bool elapsed(Real t) const { return t > t_start_; }
  /// The mean of quantity k over [start, t]; needs elapsed(t).
  Real mean(int k, Real t) const { return integral_[k] / (t - t_start_); }
  /// Start a new interval at t.
  void restart(Real t) {
    integral_.fill(0);
    t_start_ = t;
  }

  /// Checkpoint layout: the N integrals, then the start time.
  std::vector<double> save() const {
    std::vector<double> out(integral_.begin(), integral_.end());
    out.push_back(t_start_);
    return out;
  }
  /// `what` names the dataset for the error on a wrong size.
  void load(const std::vector<double>& in, const std::string& what) {
    if (in.size() != N + 1) throw InputError(what + ": expected " + std::to_string(N + 1) + " values");
    for (int k = 0; k < N; ++k) integral_[k] = in[k];
    t_start_ = in[N];
  }

 private:
  std::array<Real, N> integral_{};
  Real t_start_ = 0;
};

}  // namespace braid
