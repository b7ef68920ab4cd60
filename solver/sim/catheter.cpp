#include "sim/catheter.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <omp.h>

#include "core/errors.h"

namespace braid {

Real smoothstep(Real u) {
  u = std::clamp(u, Real(0), Real(1));
  return u * u * (3 - 2 * u);
}

namespace {
Real smoothstep_rate(Real u) { return (u <= 0 || u >= 1) ? 0 : 6 * u * (1 - u); }
}  // namespace

CatheterWall::CatheterWall(const CatheterPath& path, const CatheterSchedule& schedule)
    : path_(path), sched_(schedule) {
  current_ = previous_ = path_.at(0);
  update(0);
}

Real CatheterWall::radius(Real t) const {
  const Real T = sched_.crimp_end;
  const Real u = T > 0 ? t / T : 1;
  return sched_.r_initial + (sched_.r_crimped - sched_.r_initial) * smoothstep(u);
}

Real CatheterWall::bend(Real t) const {
  const Real T = sched_.bend_end - sched_.crimp_end;
  if (t <= sched_.crimp_end) return 0;
  return T > 0 ? smoothstep((t - sched_.crimp_end) / T) : 1;
}

Real CatheterWall::tip(Real t) const {
  const Real T = sched_.deploy_end - sched_.bend_end;
  if (t <= sched_.bend_end) return sched_.tip_start;
  const Real u = T > 0 ? std::min((t - sched_.bend_end) / T, Real(1)) : 1;
  return sched_.tip_start + (sched_.tip_end - sched_.tip_start) * u;
}

Real CatheterWall::tip_speed(Real t) const {
  const Real T = sched_.deploy_end - sched_.bend_end;
  if (t <= sched_.bend_end || t >= sched_.deploy_end || T <= 0) return 0;
  return (sched_.tip_end - sched_.tip_start) / T;
}

void CatheterWall::update(Real t) {
  if (t == t_) return;
  const Real tip_before = tip_;
  const bool final_before = final_shape_;
  r_ = radius(t);
  const Real T = sched_.crimp_end;
  r_rate_ = T > 0 ? (sched_.r_crimped - sched_.r_initial) * smoothstep_rate(t / T) / T : 0;
  tip_ = tip(t);
  tip_rate_ = tip_speed(t);
  const Real b = bend(t);
  moving_path_ = t > sched_.crimp_end && t < sched_.bend_end;
  const bool rebuild = b != bend(t_) || t_ < 0;
  if (moving_path_) {
    // Path velocity by a backward difference over a fixed interval: a function of t only,
    // so a restarted run sees exactly the same wall.
    path_dt_ = 1e-3 * (sched_.bend_end - sched_.crimp_end);
    const Real b_prev = bend(t - path_dt_);
    // The two paths are independent: on two threads they are built side by side (this is
    // serial work of every force evaluation in the bend).
#pragma omp parallel sections num_threads(2) if (rebuild && omp_get_max_threads() > 1)
    {
#pragma omp section
      {
        if (rebuild) current_ = path_.at(b);
      }
#pragma omp section
      {
        previous_ = path_.at(b_prev, false);  // for point_on only (the path's velocity)
      }
    }
  } else if (rebuild) {
    current_ = path_.at(b);
  }
  final_shape_ = t >= sched_.bend_end && sched_.tip_end <= sched_.tip_start;
  // a ball made at a tip holds while the tip is proximal of it, and only in the final shape
  bool new_epoch = final_shape_ != final_before || tip_ > tip_before;
  // the inside balls: while the wall moved in by at most inside_slack since the epoch began
  // (D changes only with the path: rebuilt where the bend fraction changed)
  const std::vector<Vec3>& pts = current_.points();
  if (path_epoch_.size() != pts.size()) {
    new_epoch = true;
  } else if (rebuild) {
    Real d2 = 0;
    for (size_t i = 0; i < pts.size(); ++i) d2 = std::max(d2, (pts[i] - path_epoch_[i]).squaredNorm());
    moved_ = std::sqrt(d2);
  }
  if (!(r_epoch_ - r_ + moved_ <= inside_slack)) new_epoch = true;
  if (new_epoch) {
    ++epoch_;
    r_epoch_ = r_;
    path_epoch_ = pts;
    moved_ = 0;
  }
  t_ = t;
}

void CatheterWall::reset(const CatheterPath& path, const CatheterSchedule& schedule) {
  const int n = bound_nodes();
  const bool use = use_release_, inside = use_inside_;
  const Real slack = inside_slack;
  const unsigned long epoch = epoch_;
  *this = CatheterWall(path, schedule);
  bind_nodes(n);
  use_release_ = use;
  use_inside_ = inside;
  inside_slack = slack;
  epoch_ = epoch + 1;  // no ball given before holds for the new schedule
}

bool CatheterWall::quiet_ball(int node, Real /*reach*/, Vec3& center, Real& radius2) const {
  if (node < 0 || node >= static_cast<int>(release_.size())) return false;
  const ReleaseBound& rb = release_[node];
  if (!(rb.inside ? rb.rho2 > 0 && !final_shape_ && use_inside_ : release_holds(rb))) return false;
  center = rb.x0;
  radius2 = rb.rho2;  // a release bound: sample_node's own test, (x - x0)^2 < rho2
  return true;
}

int CatheterWall::released_bounds() const {
  int k = 0;
  for (const ReleaseBound& b : release_) k += b.rho2 > 0 && !b.inside;
  return k;
}

int CatheterWall::count_touching(const std::vector<Vec3>& x, const std::vector<Real>& radius) const {
  int k = 0;
  WallSample ws;
  for (size_t i = 0; i < x.size(); ++i)
    k += sample_at(x[i], current_.project_near(x[i]), 0, ws) && ws.distance < radius[i];
  return k;
}

// The wall's profile at s, at the current time: the radius R (the flare opens it from r
// to max(r_open, r) with S(u), u = (s - (tip - flare)) / flare), its slope R' =
// (R_open - r) S'(u) / flare and R'' (0 off the flare), and 1 - S, the share of the
// crimp's shrink r'(t) the wall moves with there (1 off the flare).
// profile_at and sample_at are inlined into sample_node (every node and force evaluation
// of the catheter contact)
[[gnu::always_inline]] inline CatheterWall::Profile CatheterWall::profile_at(Real s) const {
  Profile f;
  const Real u = (s - (tip_ - sched_.flare)) / sched_.flare;
  if (u <= 0) {
    f.radius = r_;
    return f;
  }
  const Real S = smoothstep(u);
  f.radius = r_ + (std::max(sched_.r_open, r_) - r_) * S;
  if (!(sched_.r_open > r_)) return f;
  f.shrink_share = 1 - S;
  if (u >= 1) return f;
  const Real a = (sched_.r_open - r_) / sched_.flare;
  f.slope = a * smoothstep_rate(u);
  f.curvature = a * (6 - 12 * u) / sched_.flare;
  return f;
}

[[gnu::always_inline]] inline bool CatheterWall::sample_at(const Vec3& x, const Centerline::Projection& p, Real reach,
                             WallSample& out) const {
  if (p.s > tip_) return false;
  const Profile f = profile_at(p.s);
  // The wall is the surface rho = R(s).  Its distance is (R - rho) / g with g = sqrt(1 +
  // R'^2), the surface's to first order in the gap; on the straight part R' = 0 and it is
  // r - rho.  The normal is that distance's gradient G (within a path segment, s grows
  // along t and rho along the radial direction):
  //   G = (R' / g - (R - rho) R' R'' / g^3) t - radial / g,
  // and the elastic force k delta |G| along G / |G| (gradient_norm, as the SDF's gradient
  // normal) is the gradient of 1/2 k delta^2 exactly.  The R'' term matters: a node in
  // contact sits a wire radius off the wall, where without it the normal is up to 0.25 off
  // the gradient (test Catheter.FlareNormalIsTheGradientOfTheDistance).  In the flare, a
  // cone as steep as 73 degrees, the wall thus pushes an expanding wire out of the tip
  // along the axis (docs/deployment.md "Tip", docs/performance.md §24.3).
  const Real slope = f.slope, curvature = f.curvature;
  // off the flare g = sqrt(1) = 1 and gap / 1 = gap exactly: no square root, no division
  const Real g2 = 1 + slope * slope, g = slope == 0 ? Real(1) : std::sqrt(g2);
  const Real gap = f.radius - p.distance;
  out.distance = slope == 0 ? gap : gap / g;
  if (out.distance < -outside_tolerance) return false;
  if (out.distance > reach) return true;  // free inside the tube: no normal needed
  const Vec3 tangent = current_.tangent_on(p.s, p.segment);
  const Vec3 radial = p.distance > 0 ? Vec3((x - p.point) / p.distance) : Vec3(tangent.unitOrthogonal());
  if (slope == 0) {
    out.normal = -radial;
    out.gradient_norm = 1;
  } else {
    // along the segment itself (s's gradient there), not the blended tangent
    const auto& pts = current_.points();
    const Vec3 along = (pts[p.segment + 1] - pts[p.segment]).normalized();
    const Vec3 grad = (slope / g - gap * slope * curvature / (g2 * g)) * along - radial / g;
    out.gradient_norm = grad.norm();
    out.normal = grad / out.gradient_norm;
  }
  // Wall velocity: the wall's own material velocity, the radial shrink of the crimp
  // (r'(t) (1 - S) in the flare), the withdrawal along the path and the path's motion in
  // the bend.  Its normal part is then the rate at which the wall approaches a fixed point
  // on it, v_wall . n = -d(distance)/dt, the flare's passing cone included (R' tip' / g):
  // the dashpot sees the true approach rate, the external work F . v_wall dt is the moving
  // wall's (docs/performance.md §21, §24.3), and a wire carried along with the catheter
  // has no approach rate and no slip.
  out.velocity = r_rate_ * f.shrink_share * radial + tip_rate_ * tangent;
  if (moving_path_) out.velocity += (current_.point_on(p.s, p.segment) - previous_.point_on(p.s, p.segment)) / path_dt_;
  return true;
}

bool CatheterWall::sample(const Vec3& x, Real /*t*/, WallSample& out) const {
  return sample_at(x, current_.project_near(x), std::numeric_limits<Real>::infinity(), out);
}

bool CatheterWall::sample_node(int node, const Vec3& x, Real /*t*/, Real reach, WallSample& out) const {
  if (node < 0 || node >= static_cast<int>(hint_.size())) return sample_at(x, current_.project_near(x), reach, out);
  ReleaseBound& rb = release_[node];
  const bool bounds = final_shape_ && use_release_;
  if (release_holds(rb) && (x - rb.x0).squaredNorm() < rb.rho2) return false;
  const Centerline::Projection p = current_.project_from(x, hint_[node]);
  hint_[node] = p.segment;
  if (bounds && p.s > tip_) {
    // Released: b = p.distance (the closest point is beyond the tip), a = the distance to
    // the centerline up to the tip.  Moving by less than (a - b)/2 keeps a > b.  The 1e-12 m
    // absorbs the rounding of a and b.
    const Real rho = 0.5 * (current_.distance_up_to(x, tip_) - p.distance) - 1e-12;
    rb.x0 = x;
    rb.rho2 = rho > 0 ? rho * rho : -1;
    rb.tip0 = tip_;
    rb.inside = false;
    return false;
  }
  rb.rho2 = -1;
  const bool acts = sample_at(x, p, reach, out);
  if (!final_shape_ && use_inside_ && acts && out.distance > reach && p.s < tip_ - sched_.flare - 1e-3 &&
      p.s > current_.s_begin() + 1e-3 && p.s < current_.s_end() - 1e-3) {
    // free inside the tube, off the flare (distance r - rho) and the path's ends: its ball
    // (see the file comment), less a margin for the rounding of the distance
    const Real room = out.distance - reach + (r_epoch_ - r_) - inside_slack - moved_ -
                      1e-9 * (std::abs(out.distance) + reach + r_) - 1e-12;
    const Real rho = std::min(room, Real(0.2e-3));
    rb.x0 = x;
    rb.rho2 = rho > 0 ? rho * rho : -1;
    rb.inside = true;
  }
  return acts;
}

void PusherWall::place(const Vec3& centre, const Vec3& axis, Real radius, Real depth) {
  c_ = centre;
  a_ = axis.normalized();
  radius_ = radius;
  depth_ = depth;
  placed_ = true;
}

bool PusherWall::sample(const Vec3& x, Real /*t*/, WallSample& out) const {
  if (!placed_) return false;
  const Vec3 r = x - c_;
  const Real d = r.dot(a_);
  if (d < -depth_ || (r - d * a_).squaredNorm() > radius_ * radius_) return false;
  out.distance = d;
  out.normal = a_;
  out.velocity = Vec3::Zero();
  return true;
}

void ProximalHold::place(std::vector<Node> nodes, const Vec3& axis, Real release_time) {
  nodes_ = std::move(nodes);
  a_ = axis.normalized();
  release_ = release_time;
  placed_ = true;
  x_c_.assign(nodes_.size(), Vec3::Zero());
  f_c_ = x_t_ = f_t_ = x_c_;
  started_ = trial_started_ = false;
}

void ProximalHold::accumulate(const RodModel&, const RodState& s, Real, NodalForces& out) {
  trial_force_ = 0;
  if (!placed_) return;
  const bool on = holds(s.time);
  trial_work_ = work_;
  for (size_t k = 0; k < nodes_.size(); ++k) {
    const Node& n = nodes_[k];
    const int i = n.index;
    Vec3 f = Vec3::Zero();
    if (on) {
      f = -(n.k * (s.x[i] - n.x0).dot(a_) + n.eta * s.v[i].dot(a_)) * a_;
      out.f[i] += f;
      trial_force_ += f.dot(a_);
    }
    x_t_[k] = s.x[i];
    f_t_[k] = f;
    if (started_) trial_work_ += Real(0.5) * (f_c_[k] + f).dot(s.x[i] - x_c_[k]);
  }
  trial_started_ = true;
}

void ProximalHold::commit() {
  if (!trial_started_) return;
  x_c_ = x_t_;
  f_c_ = f_t_;
  work_ = trial_work_;
  started_ = true;
}

// Layout: [placed, release, a(3), work, started, count, per node: index x0(3) k eta x_c(3) f_c(3)]
void ProximalHold::save_state(std::vector<Real>& out) const {
  out = {Real(placed_), release_, a_.x(), a_.y(), a_.z(), work_, Real(started_), Real(nodes_.size())};
  for (size_t k = 0; k < nodes_.size(); ++k) {
    const Node& n = nodes_[k];
    out.insert(out.end(), {Real(n.index), n.x0.x(), n.x0.y(), n.x0.z(), n.k, n.eta, x_c_[k].x(), x_c_[k].y(),
                           x_c_[k].z(), f_c_[k].x(), f_c_[k].y(), f_c_[k].z()});
  }
}

void ProximalHold::load_state(const std::vector<Real>& in) {
  if (in.size() < 8 || !(in[7] >= 0) || in.size() != 8 + 12 * static_cast<size_t>(in[7]))
    throw InputError("proximal hold: checkpoint size mismatch");
  std::vector<Node> nodes(static_cast<size_t>(in[7]));
  size_t p = 8;
  std::vector<Vec3> xc, fc;
  for (Node& n : nodes) {
    if (!(in[p] >= 0)) throw InputError("proximal hold: checkpoint holds a negative node index");
    n.index = static_cast<int>(in[p]);
    n.x0 = Vec3(in[p + 1], in[p + 2], in[p + 3]);
    n.k = in[p + 4];
    n.eta = in[p + 5];
    xc.emplace_back(in[p + 6], in[p + 7], in[p + 8]);
    fc.emplace_back(in[p + 9], in[p + 10], in[p + 11]);
    p += 12;
  }
  place(std::move(nodes), Vec3(in[2], in[3], in[4]), in[1]);
  a_ = Vec3(in[2], in[3], in[4]);  // as saved (normalising it again could change its last bits)
  placed_ = in[0] != 0;
  work_ = trial_work_ = in[5];
  started_ = trial_started_ = in[6] != 0;
  x_c_ = x_t_ = xc;
  f_c_ = f_t_ = fc;
}

}  // namespace braid
