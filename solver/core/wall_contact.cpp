#include "core/wall_contact.h"

#include <algorithm>
#include <string>
#include <type_traits>

#include "core/errors.h"
#include "core/node_partition.h"

namespace braid {

std::vector<Real> node_axial_stiffness(const RodModel& model) {
  const int n = model.num_nodes();
  std::vector<Real> k(n, 0);
  std::vector<int> count(n, 0);
  for (const Element& e : model.elements) {
    const Real ke = model.sections[e.section].EA / e.rest_length;
    for (int a : e.nodes) {
      k[a] += ke;
      ++count[a];
    }
  }
  for (int i = 0; i < n; ++i)
    if (count[i]) k[i] /= count[i];
  return k;
}

WallContact::WallContact(const RodModel& model) : n_(model.num_nodes()) {
  default_k_ = node_axial_stiffness(model);
  mass_ = model.node_mass;
  radius_ = model.node_radius;
  if (static_cast<int>(mass_.size()) != n_ || static_cast<int>(radius_.size()) != n_)
    throw InputError("wall contact: node_mass / node_radius do not match the node count");
}

int WallContact::add_wall(std::shared_ptr<const Wall> wall, const ContactParams& p, std::string label) {
  if (!wall) throw InputError("wall contact: null wall");
  p.validate();
  wall->bind_nodes(n_);
  Entry e;
  e.wall = std::move(wall);
  e.params = p;
  e.label = std::move(label);
  e.zeta = damping_ratio_for_restitution(p.restitution);
  e.k_n.resize(n_);
  for (int i = 0; i < n_; ++i) {
    e.k_n[i] = p.k_n > 0 ? p.k_n : p.stiffness_fraction * default_k_[i];
    if (!(e.k_n[i] > 0)) throw InputError("wall contact: node " + std::to_string(i) + " has no stiffness (no element)");
  }
  if (p.has_friction()) {
    e.xi.assign(n_, Vec3::Zero());
    e.xi_staged.assign(n_, Vec3::Zero());
  }
  e.fn_staged.assign(n_, 0);
  e.fd.assign(n_, 0);
  e.fd_staged.assign(n_, 0);
  e.f.assign(n_, Vec3::Zero());
  e.f_staged.assign(n_, Vec3::Zero());
  if (p.has_friction()) {
    e.ft.assign(n_, Vec3::Zero());
    e.ft_staged.assign(n_, Vec3::Zero());
  }
  e.dirty.assign(n_, 0);
  if (e.wall->has_quiet_balls()) {
    e.quiet_c.assign(n_, Vec3::Zero());
    e.quiet_r2.assign(n_, 0);
  }
  walls_.push_back(std::move(e));
  return static_cast<int>(walls_.size()) - 1;
}

void WallContact::accumulate(const RodModel&, const RodState& s, Real dt, NodalForces& out) {
  // Over the blocks of the node partition (node_partition.h): each block's sums on the
  // thread that computed its nodes, then over the blocks in order (the same operations at
  // any thread count; no thread reads another's per-node records: a serial sum over the
  // nodes made the first thread read the second's half of them every step).
  const int nblocks = node_blocks(n_);
  block_sums_.resize(nblocks);
  for (Entry& w : walls_) {
    const bool fric = w.params.has_friction();
    const Vec3 zero = Vec3::Zero();
    // One block's nodes, with or without the quiet balls (a loop of its own for each).
    auto block = [&](int b, auto with_quiet) {
      constexpr bool kQuiet = decltype(with_quiet)::value;
      Sums sum;
      const NodeRange nodes = block_nodes(n_, b);
      int skipped = 0;
      // (locals: the byte stores below may alias any array, which would make the compiler
      // reload every array's address for every node)
      const Vec3* x = s.x.data();
      const Vec3* quiet_c = w.quiet_c.data();
      const Real* quiet_r2 = w.quiet_r2.data();
      unsigned char* dirty = w.dirty.data();
      // A free node: its staged records must be 0; written only where they may not be yet
      // (`dirty`: wall_contact.h).
      auto free_node = [&](int i) {
        const unsigned char d = dirty[i];
        if (!d) return;
        if (d & kDirtyStaged) {
          w.fd_staged[i] = 0;
          w.f_staged[i].setZero();
          if (fric) {
            w.ft_staged[i].setZero();
            w.xi_staged[i].setZero();
          }
        }
        if (d & kDirtyFn) w.fn_staged[i] = 0;
        if (fric && (d & kDirtyCommitted)) {
          // Leaving the wall releases the spring: its energy is lost to friction.  (No spring
          // would add 1/2 k 0 = +0 for the finite k of a valid scene, which changes no sum:
          // one that starts at +0 is never -0; a node whose committed records are not dirty
          // has no spring.)
          const Vec3& xi = w.xi[i];
          if (xi.x() != 0 || xi.y() != 0 || xi.z() != 0)
            sum.friction += 0.5 * w.params.tangential_stiffness_ratio * w.k_n[i] * xi.squaredNorm();
        }
        dirty[i] = d & kDirtyCommitted;
      };
      for (int i = nodes.lo; i < nodes.hi; ++i) {
        if (kQuiet && (x[i] - quiet_c[i]).squaredNorm() < quiet_r2[i]) {
          ++skipped;  // inside its quiet ball: free (before the sample's construction)
          free_node(i);
          continue;
        }
        WallSample ws;
        Real delta = -1;
        if (w.wall->sample_node(i, x[i], s.time, radius_[i], ws)) delta = radius_[i] - ws.distance;
        if (!(delta > 0)) {
          if (kQuiet) w.wall->quiet_ball(i, radius_[i], w.quiet_c[i], w.quiet_r2[i]);
          free_node(i);
          continue;
        }
        const ContactCoefficients c = contact_coefficients(w.params, w.k_n[i], mass_[i], w.zeta);
        ContactResult r;
        const Vec3 v_rel = s.v[i] - ws.velocity;
        contact_force(c, ws.normal, delta, v_rel, fric ? w.xi[i] : zero, fric, dt, r, ws.gradient_norm);
        trapezoid_dissipation(ws.normal, v_rel, dt, w.fd[i], fric ? w.ft[i] : zero, r);
        out.f[i] += r.force;
        if (fric) {
          w.xi_staged[i] = r.xi;
          w.ft_staged[i] = r.f_t;
        }
        w.fn_staged[i] = r.f_n;
        w.fd_staged[i] = r.f_damp;
        w.f_staged[i] = r.force;
        dirty[i] |= kDirtyStaged | kDirtyFn;
        sum.elastic += r.elastic_energy;
        sum.damping += r.damping_work;
        sum.friction += r.friction_work;
        sum.external += Real(0.5) * (w.f[i] + r.force).dot(ws.velocity) * dt;
        sum.fn += r.f_n;
      }
      sum.quiet = skipped;
      block_sums_[b] = sum;
    };
    const unsigned long epoch = w.quiet_r2.empty() ? Wall::kNoQuietBalls : w.wall->quiet_epoch();
    const bool quiet = skip_quiet_ && epoch != Wall::kNoQuietBalls;
    if (quiet && epoch != w.quiet_epoch) {  // the balls given before no longer hold
      std::fill(w.quiet_r2.begin(), w.quiet_r2.end(), Real(0));
      w.quiet_epoch = epoch;
    }
#pragma omp parallel for schedule(static) if (n_ >= kParallelNodes)
    for (int b = 0; b < nblocks; ++b) quiet ? block(b, std::true_type{}) : block(b, std::false_type{});
    Sums total;
    for (const Sums& b : block_sums_) {
      total.elastic += b.elastic;
      total.damping += b.damping;
      total.friction += b.friction;
      total.external += b.external;
      total.fn += b.fn;
      total.quiet += b.quiet;
    }
    w.quiet_staged = total.quiet;
    w.fn_sum_staged = total.fn;
    w.elastic_staged = total.elastic;
    w.d_damping = total.damping;
    w.d_friction = total.friction;
    w.d_external = total.external;
    w.staged = true;
  }
}

void WallContact::commit() {
  for (Entry& w : walls_) {
    w.damping += w.d_damping;
    w.friction += w.d_friction;
    w.external += w.d_external;
    w.elastic = w.elastic_staged;
    w.d_damping = w.d_friction = w.d_external = 0;
    if (w.staged) {
      w.fd.swap(w.fd_staged);
      w.f.swap(w.f_staged);
      // the staged lists are the committed ones now, and the other way round: so are their flags
      for (unsigned char& d : w.dirty)
        d = (d & kDirtyFn) | ((d & kDirtyStaged) << 2) | ((d & kDirtyCommitted) >> 2);
      if (w.params.has_friction()) {
        w.xi.swap(w.xi_staged);
        w.ft.swap(w.ft_staged);
      }
    }
    w.staged = false;
  }
}

void WallContact::add_energies(EnergyTally& t) const {
  for (const Entry& w : walls_) {
    t.contact += w.elastic;
    t.contact_damping_dissipated += w.damping;
    t.friction_dissipated += w.friction;
    t.external_work += w.external;
  }
}

int WallContact::active_contacts(int wall) const {
  int n = 0;
  for (Real f : walls_.at(wall).fn_staged) n += f > 0;
  return n;
}

const std::vector<Vec3>& WallContact::tangential_spring(int wall) const { return walls_.at(wall).xi; }

Real WallContact::node_stiffness(int node, int wall) const { return walls_.at(wall).k_n.at(node); }

// Layout: per wall [damping, friction, external, elastic, (xi x 3N if friction), fd x N,
// f x 3N, (ft x 3N if friction)].  The layout before the trapezoidal booking (without
// fd, f, ft) still loads, with those forces 0: one step of one-point booking.
void WallContact::save_state(std::vector<Real>& out) const {
  for (const Entry& w : walls_) {
    out.insert(out.end(), {w.damping, w.friction, w.external, w.elastic});
    for (const Vec3& x : w.xi) out.insert(out.end(), {x.x(), x.y(), x.z()});
    out.insert(out.end(), w.fd.begin(), w.fd.end());
    for (const Vec3& x : w.f) out.insert(out.end(), {x.x(), x.y(), x.z()});
    for (const Vec3& x : w.ft) out.insert(out.end(), {x.x(), x.y(), x.z()});
  }
}

void WallContact::load_state(const std::vector<Real>& in) {
  size_t old_size = 0, need = 0;
  for (const Entry& w : walls_) {
    old_size += 4 + 3 * w.xi.size();
    need += 4 + 3 * w.xi.size() + 4 * w.fd.size() + 3 * w.ft.size();
  }
  const bool forces = in.size() == need;
  if (!forces && in.size() != old_size) throw InputError("wall contact: checkpoint state has the wrong size");
  size_t k = 0;
  auto vec = [&](Vec3& x) {
    x = Vec3(in[k], in[k + 1], in[k + 2]);
    k += 3;
  };
  for (Entry& w : walls_) {
    w.damping = in[k++];
    w.friction = in[k++];
    w.external = in[k++];
    w.elastic = in[k++];
    w.elastic_staged = w.elastic;
    w.d_damping = w.d_friction = w.d_external = 0;
    for (Vec3& x : w.xi) vec(x);
    w.xi_staged = w.xi;
    if (forces) {
      for (Real& x : w.fd) x = in[k++];
      for (Vec3& x : w.f) vec(x);
      for (Vec3& x : w.ft) vec(x);
    } else {
      std::fill(w.fd.begin(), w.fd.end(), Real(0));
      std::fill(w.f.begin(), w.f.end(), Vec3(Vec3::Zero()));
      std::fill(w.ft.begin(), w.ft.end(), Vec3(Vec3::Zero()));
    }
    // every record may be nonzero now: the first accumulate() writes each free node's 0
    std::fill(w.dirty.begin(), w.dirty.end(), kDirtyStaged | kDirtyFn | kDirtyCommitted);
    w.staged = false;
  }
}

}  // namespace braid
