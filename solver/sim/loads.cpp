#include "sim/loads.h"

#include <string>

#include "core/errors.h"
#include "core/rotation.h"

namespace braid {

Real Ramp::value(Real t) const {
  if (t <= t0) return t1 <= t0 && t >= t0 ? 1 : 0;
  if (t >= t1) return 1;
  return (t - t0) / (t1 - t0);
}

Real Ramp::rate(Real t) const { return (t1 > t0 && t > t0 && t < t1) ? 1 / (t1 - t0) : 0; }

PrescribedMotion::PrescribedMotion(const RodState& initial, std::vector<NodeDriver> drivers)
    : drivers_(std::move(drivers)) {
  for (const NodeDriver& d : drivers_) {
    if (d.node < 0 || d.node >= static_cast<int>(initial.x.size()))
      throw InputError("prescribed motion: node " + std::to_string(d.node) + " does not exist");
    x0_.push_back(initial.x[d.node]);
    q0_.push_back(initial.q[d.node]);
    if (d.translation) translated_.push_back(d.node);
    if (d.rotation_fixed) rotated_.push_back(d.node);
  }
}

void PrescribedMotion::apply(Real t, RodState& s) const {
  for (size_t k = 0; k < drivers_.size(); ++k) {
    const NodeDriver& d = drivers_[k];
    const Real r = d.ramp.value(t), rd = d.ramp.rate(t);
    if (d.translation) {
      s.x[d.node] = x0_[k] + r * d.displacement;
      s.v[d.node] = rd * d.displacement;
    }
    if (d.rotation_fixed) {
      s.q[d.node] = (quat_exp(r * d.rotation) * q0_[k]).normalized();
      s.w[d.node] = rd * d.rotation;
    }
  }
}

NodalLoads::NodalLoads(const RodState& initial, std::vector<NodalLoad> loads)
    : loads_(std::move(loads)) {
  for (const NodalLoad& l : loads_) {
    if (l.node < 0 || l.node >= static_cast<int>(initial.x.size()))
      throw InputError("nodal load: node " + std::to_string(l.node) + " does not exist");
    q0_.push_back(initial.q[l.node]);
  }
  committed_.resize(loads_.size());
  trial_.resize(loads_.size());
}

void NodalLoads::accumulate(const RodModel&, const RodState& s, Real, NodalForces& out) {
  trial_work_ = work_;
  for (size_t k = 0; k < loads_.size(); ++k) {
    const NodalLoad& l = loads_[k];
    const Real r = l.ramp.value(s.time);
    Vec3 f = r * l.force, m = r * l.moment;
    if (l.follower) {
      const Quat turn = s.q[l.node] * q0_[k].conjugate();
      f = turn * f;
      m = turn * m;
    }
    out.f[l.node] += f;
    out.m[l.node] += m;
    Snapshot& t = trial_[k];
    t.x = s.x[l.node];
    t.q = s.q[l.node];
    t.f = f;
    t.m = m;
    if (started_) {
      const Snapshot& c = committed_[k];
      trial_work_ += Real(0.5) * (c.f + f).dot(t.x - c.x) +
                     Real(0.5) * (c.m + m).dot(quat_log(t.q * c.q.conjugate()));
    }
  }
  trial_started_ = true;
}

void NodalLoads::commit() {
  if (!trial_started_) return;
  committed_ = trial_;
  work_ = trial_work_;
  started_ = true;
}

void NodalLoads::save_state(std::vector<Real>& out) const {
  out = {work_, Real(started_)};
  for (const Snapshot& c : committed_)
    out.insert(out.end(), {c.x.x(), c.x.y(), c.x.z(), c.f.x(), c.f.y(), c.f.z(), c.m.x(), c.m.y(),
                           c.m.z(), c.q.w(), c.q.x(), c.q.y(), c.q.z()});
}

void NodalLoads::load_state(const std::vector<Real>& in) {
  if (in.size() != 2 + 13 * committed_.size()) throw InputError("nodal loads: checkpoint size mismatch");
  work_ = trial_work_ = in[0];
  started_ = trial_started_ = in[1] != 0;
  size_t p = 2;
  for (Snapshot& c : committed_) {
    c.x = Vec3(in[p], in[p + 1], in[p + 2]);
    c.f = Vec3(in[p + 3], in[p + 4], in[p + 5]);
    c.m = Vec3(in[p + 6], in[p + 7], in[p + 8]);
    c.q = Quat(in[p + 9], in[p + 10], in[p + 11], in[p + 12]);
    p += 13;
  }
  trial_ = committed_;
}

void Gravity::accumulate(const RodModel& model, const RodState& s, Real, NodalForces& out) {
  Real w = 0;
  for (int i = 0; i < model.num_nodes(); ++i) {
    out.f[i] += model.node_mass[i] * g_;
    w += model.node_mass[i] * g_.dot(s.x[i] - x0_[i]);
  }
  trial_work_ = w;
}

}  // namespace braid
