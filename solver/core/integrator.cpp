// Explicit predictor-corrector integrator; the scheme is described in integrator.h.
#include "core/integrator.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "core/corrector_loop.h"
#include "core/errors.h"
#include "core/predictor_loop.h"
#include "core/rotation.h"

namespace braid {
namespace {

std::string at(int node, const char* what, Real t) {
  std::ostringstream os;
  os << what << " at node " << node << ", t = " << t << " s";
  return os.str();
}

bool finite(const Vec3& v) { return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()); }

// The components of a node array, x y z per node (Eigen's fixed-size vectors are plain arrays).
static_assert(sizeof(Vec3) == 3 * sizeof(Real), "Vec3 must be three packed Reals");
Real* flat(std::vector<Vec3>& v) { return reinterpret_cast<Real*>(v.data()); }
// Likewise the coefficients of an orientation array, x y z w per node (Eigen's order).
static_assert(sizeof(Quat) == 4 * sizeof(Real), "Quat must be four packed Reals");
Real* flat(std::vector<Quat>& q) { return q.empty() ? nullptr : q.front().coeffs().data(); }

}  // namespace

Integrator::Integrator(const RodModel& model, RodState& state, const IntegratorSettings& settings)
    : model_(model), state_(state) {
  set_settings(settings);
  const int n = model.num_nodes();
  if (static_cast<int>(state.x.size()) != n || state.q.size() != state.x.size() ||
      state.v.size() != state.x.size() || state.w.size() != state.x.size())
    throw InputError("integrator: state size does not match the model's node count");
  fixed_x_.assign(n, 0);
  fixed_r_.assign(n, 0);
  length_scale_.assign(n, 0);
  std::vector<int> count(n, 0);
  for (const Element& e : model.elements)
    for (int k : e.nodes) {
      length_scale_[k] += e.rest_length;
      ++count[k];
    }
  for (int i = 0; i < n; ++i) length_scale_[i] = count[i] ? length_scale_[i] / count[i] : 1;
  // Reciprocals for the per-step node loops (multiplications instead of divisions).  The
  // masses are checked to be positive in initialize().
  inv_mass_.resize(n);
  inv_inertia_.resize(n);
  inv_length2_.resize(n);
  for (int i = 0; i < n; ++i) {
    inv_mass_[i] = 1 / model.node_mass[i];
    inv_inertia_[i] = 1 / model.node_inertia[i];
    inv_length2_[i] = 1 / (length_scale_[i] * length_scale_[i]);
  }
  update_plain_blocks();
  a_.assign(n, Vec3::Zero());
  alpha_.assign(n, Vec3::Zero());
  if (!model.element_stretch_mass.empty()) {
    const int ne = model.num_elements();
    if (static_cast<int>(model.element_stretch_mass.size()) != ne)
      throw InputError("integrator: element_stretch_mass has " + std::to_string(model.element_stretch_mass.size()) +
                       " entries for " + std::to_string(ne) + " elements");
    // The tridiagonal solve runs along each wire: element k of a wire joins its nodes k, k + 1.
    for (const Wire& w : model.wires)
      for (int k = 0; k + 1 < w.node_count; ++k) {
        const Element& e = model.elements.at(w.first_element + k);
        if (e.nodes[0] != w.first_node + k || e.nodes[1] != w.first_node + k + 1)
          throw InputError("integrator: stretch inertia needs every wire to be a chain of consecutive nodes");
      }
    stretch_ = true;
    inv_stretch_mass_.resize(ne);
    for (int e = 0; e < ne; ++e) {
      if (!(model.element_stretch_mass[e] > 0))
        throw InputError("integrator: element_stretch_mass must be > 0 on every element (or empty)");
      inv_stretch_mass_[e] = 1 / model.element_stretch_mass[e];
    }
    stretch_c_.assign(ne, 0);
    stretch_d_.assign(ne, 0);
    stretch_t_.assign(ne, Vec3::Zero());
    stretch_fm_.assign(n, Vec3::Zero());
    free_inv_mass_ = inv_mass_;
  }
}

// The stretch kinetic energy is 1/2 mu_e sdot_e^2, s_e = |x_b - x_a| the element length,
// sdot = t . dv (B v, B = ds/dx).  Its Lagrange equations give (M0 + B^T mu B) a = f -
// B^T mu c with c_e = |dv_perp|^2 / s_e = (ds/dx)' v, the centripetal part of s'': a
// rigidly spinning element keeps its length without working against the stretch inertia
// (without c a spinning rod's stretch energy is 51 % too high: test_stretch_inertia.cpp).
// By the Woodbury identity
// M^-1 g = M0^-1 (g - B^T y) with S y = B M0^-1 g, S = diag(1/mu) + B M0^-1 B^T: the
// elements' inertial tensions y.  S is tridiagonal along a wire (neighbouring elements
// share a node) and diagonally dominant, so the Thomas algorithm needs no pivoting.  A
// prescribed node has 1/m = 0 (exact for a clamp; a driven node's acceleration is not fed
// back into its neighbours).
void Integrator::solve_stretch_inertia(const RodState& s, const std::vector<Vec3>& f, std::vector<Vec3>& fm) {
  const int nw = static_cast<int>(model_.wires.size());
#pragma omp parallel for schedule(static) if (model_.num_nodes() >= kParallelNodes)
  for (int w = 0; w < nw; ++w) {
    const Wire& wire = model_.wires[w];
    const int n0 = wire.first_node, e0 = wire.first_element, ne = wire.node_count - 1;
    const Real* winv = &free_inv_mass_[n0];  // 1/m, 0 for a prescribed node
    Vec3* g = &fm[n0];
    for (int i = 0; i <= ne; ++i) g[i] = f[n0 + i] * winv[i];
    if (ne < 1) continue;
    Real* c = &stretch_c_[e0];
    Real* d = &stretch_d_[e0];
    Vec3* t = &stretch_t_[e0];
    const Real* mu = &model_.element_stretch_mass[e0];
    for (int k = 0; k < ne; ++k) {  // the chords first, and the centripetal forces mu c t
      const Vec3 dx = s.x[n0 + k + 1] - s.x[n0 + k];
      const Real len = dx.norm();
      t[k] = dx / len;
      const Vec3 dv = s.v[n0 + k + 1] - s.v[n0 + k];
      const Real rate = t[k].dot(dv);
      const Vec3 fc = (mu[k] * (dv.squaredNorm() - rate * rate) / len) * t[k];
      g[k] += winv[k] * fc;
      g[k + 1] -= winv[k + 1] * fc;
    }
    const Real* inv_mu = &inv_stretch_mass_[e0];
    Real off = 0, c_prev = 0, d_prev = 0;  // S(k, k-1) and the previous row's c, d
    for (int k = 0; k < ne; ++k) {
      const Real inv_piv = 1 / (inv_mu[k] + winv[k] + winv[k + 1] - off * c_prev);
      d_prev = d[k] = (t[k].dot(g[k + 1] - g[k]) - off * d_prev) * inv_piv;
      off = k + 1 < ne ? -winv[k + 1] * t[k].dot(t[k + 1]) : 0;
      c_prev = c[k] = off * inv_piv;
    }
    for (int k = ne - 2; k >= 0; --k) d[k] -= c[k] * d[k + 1];  // d now holds y
    for (int k = 0; k < ne; ++k) {
      const Vec3 ty = t[k] * d[k];
      g[k] += winv[k] * ty;
      g[k + 1] -= winv[k + 1] * ty;
    }
  }
}

Real Integrator::stretch_kinetic(const RodState& s) const {
  Real k = 0;
  for (size_t e = 0; e < model_.elements.size(); ++e) {
    const Element& el = model_.elements[e];
    const Vec3 t = (s.x[el.nodes[1]] - s.x[el.nodes[0]]).normalized();
    const Real rate = t.dot(s.v[el.nodes[1]] - s.v[el.nodes[0]]);
    k += model_.element_stretch_mass[e] * rate * rate;
  }
  return Real(0.5) * k;
}

void Integrator::set_settings(const IntegratorSettings& s) {
  if (!(s.dt > 0) || !(s.dt_min > 0) || !(s.dt_max > 0) || !(s.tolerance > 0) ||
      !(s.safety > 0) || !(s.growth_max >= 1) || !(s.stability_factor > 0) || !(s.psi >= 0))
    throw InputError("integrator: settings out of range (dt, dt_min, dt_max, tolerance, safety > 0, "
                     "growth_max >= 1, psi >= 0)");
  settings_ = s;
  if (dt_ == 0 || settings_.mode == IntegratorSettings::Mode::kFixed) dt_ = s.dt;
  dt_ = std::min(dt_, s.dt_max);
}

void Integrator::add_term(ForceTerm* term, std::string label) {
  terms_.push_back(term);
  labels_.push_back(label.empty() ? term->name() : std::move(label));
  audit_start_.clear();  // a new term: the audit restarts
  audit_fresh_ = false;
}

void Integrator::set_kinematics(const Kinematics* k) {
  kinematics_ = k;
  std::fill(fixed_x_.begin(), fixed_x_.end(), 0);
  std::fill(fixed_r_.begin(), fixed_r_.end(), 0);
  if (k) {
    for (int i : k->translated_nodes()) fixed_x_.at(i) = 1;
    for (int i : k->rotated_nodes()) fixed_r_.at(i) = 1;
  }
  if (stretch_)
    for (int i = 0; i < model_.num_nodes(); ++i) free_inv_mass_[i] = fixed_x_[i] ? 0 : inv_mass_[i];
  update_plain_blocks();
  if (k) initialized_ = false;
}

void Integrator::set_component_loops(bool on) {
  component_loops_ = on;
  update_plain_blocks();
}

void Integrator::update_plain_blocks() {
  const int n = model_.num_nodes();
  plain_block_.assign(node_blocks(n), component_loops_ ? 1 : 0);
  for (int i = 0; i < n; ++i)
    if (fixed_x_[i] || fixed_r_[i]) plain_block_[i / kNodeBlock] = 0;
}

Real Integrator::cap() const {
  return std::min(settings_.dt_max, settings_.stability_factor * dt_stable_);
}

void Integrator::evaluate(RodState& s, Real dt, NodalForces& out, ElementEnergies& energies, bool check,
                          std::vector<NodalForces>* per_term) {
  if (kinematics_) kinematics_->apply(s.time, s);
  internal_forces(model_, s, out, &energies, &workspace_);
  if (!per_term) {
    for (ForceTerm* t : terms_) t->accumulate(model_, s, dt, out);
  } else {
    // Each term still adds to `out` itself (the run stays bitwise the same with the audit
    // on); its own forces are the difference, exact to the rounding of the sum.
    const int n = model_.num_nodes();
    per_term->resize(terms_.size());
    for (size_t k = 0; k < terms_.size(); ++k) {
      NodalForces& tf = (*per_term)[k];
      tf.f = out.f;
      tf.m = out.m;
      terms_[k]->accumulate(model_, s, dt, out);
      for (int i = 0; i < n; ++i) {
        tf.f[i] = out.f[i] - tf.f[i];
        tf.m[i] = out.m[i] - tf.m[i];
      }
    }
  }
  if (check) check_forces(out, s.time);
}

Real EnergyAudit::total() const {
  Real r = internal_residual + dynamics_residual;
  for (const EnergyAuditTerm& t : terms) r += t.residual;
  return r;
}

std::string EnergyAudit::describe() const {
  std::ostringstream os;
  os << "residual by source [J]:";
  for (const EnergyAuditTerm& t : terms) {
    os << " " << t.name << " " << t.residual << " (work " << t.work;
    if (t.nonconservative_work != 0) os << ", non-conservative " << t.nonconservative_work;
    os << ");";
  }
  os << " elastic " << internal_residual << " (work " << internal_work << "); dynamics " << dynamics_residual
     << "; total " << total();
  return os.str();
}

std::map<std::string, double> EnergyAudit::attributes() const {
  std::map<std::string, double> a;
  for (const EnergyAuditTerm& t : terms) {
    a["energy_audit_" + t.name + "_residual"] = t.residual;
    a["energy_audit_" + t.name + "_work"] = t.work;
    a["energy_audit_" + t.name + "_nonconservative_work"] = t.nonconservative_work;
  }
  a["energy_audit_elastic_residual"] = internal_residual;
  a["energy_audit_dynamics_residual"] = dynamics_residual;
  a["energy_audit_steps"] = double(steps);
  return a;
}

void Integrator::set_energy_audit(bool on) {
  audit_on_ = on;
  audit_fresh_ = false;  // the committed state's per-term forces are not known yet
  audit_start_.clear();
  if (!on) {
    term_force_.clear();
    trial_term_force_.clear();
  }
}

void Integrator::audit_ledgers(std::vector<Real>& out) const {
  out.clear();
  for (const ForceTerm* t : terms_) {
    EnergyTally e;
    t->add_energies(e);
    out.push_back(e.strain() + e.kinetic + e.contact);
    out.push_back(e.friction_dissipated + e.contact_damping_dissipated + e.damping_dissipated);
    out.push_back(e.external_work);
    out.push_back(e.nonconservative_work);
  }
  const EnergyTally e = energies();
  out.push_back(e.strain());
  out.push_back(e.kinetic);
  out.push_back(e.damping_dissipated);
}

void Integrator::audit_restart() {
  audit_ledgers(audit_start_);
  audit_work_.assign(terms_.size() + 2, 0);
  audit_steps_ = 0;
}

void Integrator::audit_step(Real h) {
  if (!audit_fresh_) return;  // restarted after the swap (step())
  const int n = model_.num_nodes();
  const size_t T = terms_.size();
  const Real h2 = Real(0.5) * h * h;
  for (int i = 0; i < n; ++i) {
    const Vec3 dx = trial_.x[i] - state_.x[i];
    const Vec3 dth = fixed_r_[i] ? Vec3(quat_log(trial_.q[i] * state_.q[i].conjugate()))
                                 : Vec3(h * state_.w[i] + h2 * alpha_[i]);
    for (size_t k = 0; k < T; ++k)
      audit_work_[k] += Real(0.5) * ((term_force_[k].f[i] + trial_term_force_[k].f[i]).dot(dx) +
                                     (term_force_[k].m[i] + trial_term_force_[k].m[i]).dot(dth));
    const Real wf = Real(0.5) * (force_.f[i] + trial_force_.f[i]).dot(dx);
    const Real wm = Real(0.5) * (force_.m[i] + trial_force_.m[i]).dot(dth);
    audit_work_[T] += wf + wm;
    audit_work_[T + 1] += (fixed_x_[i] ? 0 : wf) + (fixed_r_[i] ? 0 : wm);
  }
  ++audit_steps_;
}

EnergyAudit Integrator::energy_audit() const {
  if (!audit_on_) throw std::logic_error("integrator: energy_audit() needs set_energy_audit(true)");
  EnergyAudit a;
  const size_t T = terms_.size();
  for (size_t k = 0; k < T; ++k) a.terms.push_back(EnergyAuditTerm{labels_[k], 0, 0});
  if (audit_start_.empty()) return a;  // not started yet (no state with known per-term forces)
  std::vector<Real> now;
  audit_ledgers(now);
  auto d = [&](size_t j) { return now[j] - audit_start_[j]; };
  Real w_terms = 0;  // audit_work_ is sized wherever audit_start_ is set (audit_restart)
  for (size_t k = 0; k < T; ++k) {
    const Real w = audit_work_[k];
    a.terms[k].work = w;
    a.terms[k].residual = d(4 * k) + d(4 * k + 1) - d(4 * k + 2) + w;
    a.terms[k].nonconservative_work = d(4 * k + 3);
    w_terms += w;
  }
  const Real w_free = audit_work_[T + 1];
  a.internal_work = audit_work_[T] - w_terms;
  a.internal_residual = d(4 * T) + a.internal_work;
  a.dynamics_residual = d(4 * T + 1) + d(4 * T + 2) - w_free;
  a.steps = audit_steps_;
  return a;
}

void Integrator::check_forces(const NodalForces& out, Real time) const {
  const int n = model_.num_nodes();
  int bad = n;  // first node with a non-finite force or moment (same node at any thread count)
#pragma omp parallel for schedule(static) reduction(min : bad) if (n >= kParallelNodes)
  for (int i = 0; i < n; ++i)
    if (!finite(out.f[i]) || !finite(out.m[i])) bad = std::min(bad, i);
  if (bad < n) throw_force_error(out, bad, time);
}

void Integrator::throw_force_error(const NodalForces& out, int node, Real time) const {
  if (!finite(out.f[node])) throw InstabilityError(at(node, "non-finite force", time));
  throw InstabilityError(at(node, "non-finite moment", time));
}

void Integrator::initialize() {
  // Element stability bound: Gershgorin row sums of M^-1/2 K M^-1/2 for the linear
  // straight-beam stiffness of every element (axial EA/l, bending EI/l^3 [12 6l 4l^2 2l^2],
  // torsion GJ/l), accumulated per node; omega_max^2 <= the largest row sum.
  const int n = model_.num_nodes();
  std::vector<Real> st(n, 0), sr(n, 0), sa, stt, tau2;
  if (stretch_) {
    sa.assign(n, 0);
    stt.assign(n, 0);
    tau2.assign(n, std::numeric_limits<Real>::infinity());
  }
  for (const Element& e : model_.elements) {
    const Section& s = model_.sections[e.section];
    const Real l = e.rest_length;
    for (int end = 0; end < 2; ++end) {
      const int i = e.nodes[end], j = e.nodes[1 - end];
      const Real mi = model_.node_mass[i], mj = model_.node_mass[j];
      const Real Ji = model_.node_inertia[i], Jj = model_.node_inertia[j];
      if (!(mi > 0) || !(Ji > 0) || !(mj > 0) || !(Jj > 0))
        throw InputError("integrator: every node needs a positive mass and rotational inertia");
      const Real kb = s.EI / (l * l * l);
      const Real axial = s.EA / l * (1 / mi + 1 / std::sqrt(mi * mj));
      const Real trans = kb * (12 / mi + 6 * l / std::sqrt(mi * Ji) + 12 / std::sqrt(mi * mj) +
                               6 * l / std::sqrt(mi * Jj));
      const Real bend = kb * (6 * l / std::sqrt(Ji * mi) + 4 * l * l / Ji + 6 * l / std::sqrt(Ji * mj) +
                              2 * l * l / std::sqrt(Ji * Jj));
      const Real tors = s.GJ / l * (1 / Ji + 1 / std::sqrt(Ji * Jj));
      if (stretch_) {
        // axial and transverse sums apart: the stretch inertia maps the axial bound G to
        // G / (1 + tau^2 G), tau^2 = mu l / EA (exact for a straight uniform wire, where
        // M_stretch = tau^2 K_axial and the axial and transverse modes decouple)
        sa[i] += axial;
        stt[i] += trans;
        tau2[i] = std::min(tau2[i], model_.element_stretch_mass[&e - model_.elements.data()] * l / s.EA);
      } else {
        st[i] += std::max(axial, trans);
      }
      sr[i] += std::max(bend, tors);
    }
  }
  if (stretch_)
    for (int i = 0; i < n; ++i) st[i] = std::max(sa[i] / (1 + tau2[i] * sa[i]), stt[i]);
  Real w2 = 0;
  for (int i = 0; i < n; ++i) {
    if (!fixed_x_[i]) w2 = std::max(w2, st[i]);
    if (!fixed_r_[i]) w2 = std::max(w2, sr[i]);
  }
  dt_stable_ = w2 > 0 ? 2 / std::sqrt(w2) : std::numeric_limits<Real>::infinity();
  // A floor above the cap would silently switch the error control off (steps at the floor
  // are always accepted), instead of reporting a collapse.
  if (settings_.mode == IntegratorSettings::Mode::kAdaptive && cap() < settings_.dt_min) {
    std::ostringstream os;
    os << "integrator: dt_min_s = " << settings_.dt_min << " s exceeds the largest allowed step " << cap()
       << " s (min of dt_max_s and stability_factor x the element stability bound " << dt_stable_ << " s)";
    throw InputError(os.str());
  }

  evaluate(state_, 0, force_, element_energies_, true, audit_on_ ? &term_force_ : nullptr);
  for (ForceTerm* t : terms_) t->commit();
  const Real psi = settings_.psi;
  if (stretch_) solve_stretch_inertia(state_, force_.f, stretch_fm_);
  for (int i = 0; i < n; ++i) {
    const Vec3 fm = stretch_ ? stretch_fm_[i] : Vec3(force_.f[i] / model_.node_mass[i]);
    a_[i] = fixed_x_[i] ? Vec3::Zero() : Vec3(fm - psi * state_.v[i]);
    alpha_[i] = fixed_r_[i] ? Vec3::Zero()
                            : Vec3(force_.m[i] / model_.node_inertia[i] - psi * state_.w[i]);
  }
  initialized_ = true;
  if (audit_on_) {
    audit_fresh_ = true;
    if (audit_start_.empty()) audit_restart();  // the audit starts here
  }
}

Real Integrator::step(Real dt_limit) {
  if (!initialized_) initialize();
  if (!(dt_limit > 0)) throw InputError("integrator: step limit must be > 0");
  const bool adaptive = settings_.mode == IntegratorSettings::Mode::kAdaptive;
  const int n = model_.num_nodes();
  const Real psi = settings_.psi;
  // The predictor's and corrector's four-lane builds (predictor_loop.h, corrector_loop.h)
  // where the CPU has AVX.
  const bool avx4 = beam_forces_quad_vectorized();
  std::vector<Vec3>& a1 = a_next_;
  std::vector<Vec3>& al1 = alpha_next_;
  a1.resize(n);
  al1.resize(n);
  for (;;) {
    Real h;
    if (adaptive)
      h = std::min(dt_, cap());
    else
      h = settings_.allow_unstable ? settings_.dt : std::min(settings_.dt, cap());
    bool clipped = false;
    if (h >= dt_limit) {
      h = dt_limit;
      clipped = true;
    }
    // predictor (fixed nodes keep their state; the kinematics moves them in evaluate)
    if (static_cast<int>(trial_.x.size()) != n) trial_.resize(n);
    trial_.time = state_.time + h;
    const Real h2 = Real(0.5) * h * h;
    const Real hv = settings_.term_velocity == IntegratorSettings::TermVelocity::kMidpoint ? Real(0.5) * h : h;
    const int nblocks = node_blocks(n);  // the threads' node ranges (node_partition.h)
    // A block without prescribed DOFs runs the translations as loops over the components
    // (vectorised; the same operations per component, so bitwise the per-node code's
    // result) and checks the new positions and orientations here, where they are made:
    // the corrector then need not read them again.  The check sums x - x over the block
    // (0 when every value is finite, NaN otherwise) and looks for the node only then.
    // The four-lane builds of the component loops and orientations (predictor_loop.h)
    // where the CPU has AVX; the rest of a block's orientations two at a time.
    const predictor::Coefficients pc{h, h2, hv};
    int bad_predicted = n;
#pragma omp parallel for schedule(static) reduction(min : bad_predicted) if (n >= kParallelNodes)
    for (int b = 0; b < nblocks; ++b) {
      const NodeRange nodes = block_nodes(n, b);
      if (plain_block_[b]) {
        const int k0 = 3 * nodes.lo, l0 = 4 * nodes.lo;
        const predictor::Arrays pa{flat(state_.x) + k0, flat(state_.v) + k0, flat(a_) + k0,
                                   flat(state_.w) + k0, flat(alpha_) + k0,  flat(state_.q) + l0,
                                   flat(trial_.x) + k0, flat(trial_.v) + k0, flat(trial_.w) + k0,
                                   flat(trial_.q) + l0};
        const int count = nodes.hi - nodes.lo;
        Real check = 0;
        int done = 0;
        if (avx4) {
          predictor::translations_avx(pa, pc, 3 * count, check);
          done = predictor::rotations_avx(pa, pc, count, check);
        } else {
          predictor::translations(pa, pc, 3 * count, check);
        }
        for (int i = nodes.lo + done; i < nodes.hi; i += 2) {  // two nodes at a time (the last may be alone)
          const int k = std::min(2, nodes.hi - i);
          Vec3 th[2];
          for (int j = 0; j < k; ++j) th[j] = h * state_.w[i + j] + h2 * alpha_[i + j];
          if (k < 2 || !rotate_spatial_pair(&state_.q[i], th, &trial_.q[i]))
            for (int j = 0; j < k; ++j) trial_.q[i + j] = rotate_spatial(state_.q[i + j], th[j]);
          for (int j = 0; j < k; ++j) check += trial_.q[i + j].w() - trial_.q[i + j].w();
        }
        if (!(check == 0))
          for (int i = nodes.lo; i < nodes.hi; ++i)
            if (!finite(trial_.x[i]) || !std::isfinite(trial_.q[i].w())) bad_predicted = std::min(bad_predicted, i);
        continue;
      }
      for (int i = nodes.lo; i < nodes.hi; ++i) {
        if (!fixed_x_[i]) {
          trial_.x[i] = state_.x[i] + h * state_.v[i] + h2 * a_[i];
          trial_.v[i] = state_.v[i] + hv * a_[i];
        } else {
          trial_.x[i] = state_.x[i];
          trial_.v[i] = state_.v[i];
        }
        if (!fixed_r_[i]) {
          trial_.q[i] = rotate_spatial(state_.q[i], h * state_.w[i] + h2 * alpha_[i]);
          trial_.w[i] = state_.w[i] + hv * alpha_[i];
        } else {
          trial_.q[i] = state_.q[i];
          trial_.w[i] = state_.w[i];
        }
      }
    }
    evaluate(trial_, h, trial_force_, trial_energies_, false, audit_on_ ? &trial_term_force_ : nullptr);
    // One pass over the nodes, in the blocks of the predictor: the corrector, the error
    // estimate (squared: one square root, for the largest), the finiteness checks of the
    // forces and of the new state, and each node's damping work or the support work of its
    // prescribed DOFs (for an accepted step; rejections are rare).  The largest error
    // (first node on ties) and the work totals are reduced within each block and then over
    // the blocks in order: the same operations at any thread count, so the totals are
    // bitwise reproducible.
    const Real damp = 1 / (1 + Real(0.5) * psi * h);
    if (stretch_) solve_stretch_inertia(trial_, trial_force_.f, stretch_fm_);
    block_.resize(nblocks);
    int bad = bad_predicted, bad_force = n;
    const Real hh = Real(0.5) * h;
#pragma omp parallel for schedule(static) reduction(min : bad, bad_force) if (n >= kParallelNodes)
    for (int b = 0; b < nblocks; ++b) {
      BlockSum r;
      const NodeRange nodes = block_nodes(n, b);
      if (plain_block_[b]) {
        // Every node free: the per-node code below as loops over the components (the
        // same operations per component), then per node the sums of the squares and dot
        // products in Eigen's order (x + y) + z, the maximum and the work.  The forces and
        // the new velocities are checked as the predictor checks (a sum of x - x).
        const int k0 = 3 * nodes.lo, m = 3 * (nodes.hi - nodes.lo);
        const Real *F = flat(trial_force_.f) + k0, *M = flat(trial_force_.m) + k0;
        const Real *V = flat(state_.v) + k0, *A = flat(a_) + k0, *X = flat(state_.x) + k0;
        const Real *W = flat(state_.w) + k0, *AL = flat(alpha_) + k0, *TX = flat(trial_.x) + k0;
        Real *TV = flat(trial_.v) + k0, *TW = flat(trial_.w) + k0, *A1 = flat(a1) + k0, *AL1 = flat(al1) + k0;
        Real lumped_fm[3 * kNodeBlock], mj[3 * kNodeBlock];  // f / m, m / J
        Real sq[3 * kNodeBlock], sqr[3 * kNodeBlock], sd[3 * kNodeBlock], sdr[3 * kNodeBlock];
        for (int i = nodes.lo, j = 0; i < nodes.hi; ++i, j += 3)
          for (int c = 0; c < 3; ++c) {
            if (!stretch_) lumped_fm[j + c] = F[j + c] * inv_mass_[i];
            mj[j + c] = M[j + c] * inv_inertia_[i];
          }
        const Real* fm = stretch_ ? flat(stretch_fm_) + k0 : lumped_fm;  // M^-1 f (the stretch solve's)
        Real check_force = 0, check_state = 0;
        const corrector::Arrays arr{F, M, V, A, X, W, AL, TX, fm, mj, TV, TW, A1, AL1, sq, sqr, sd, sdr};
        const corrector::Coefficients co{hh, h, h2, damp, psi};
        if (avx4)
          corrector::components_avx(arr, co, m, check_force, check_state);
        else
          corrector::components(arr, co, m, check_force, check_state);
        if (!(check_force == 0 && check_state == 0))
          for (int i = nodes.lo; i < nodes.hi; ++i) {
            if (!finite(trial_force_.f[i]) || !finite(trial_force_.m[i])) bad_force = std::min(bad_force, i);
            if (!finite(trial_.v[i]) || !finite(trial_.w[i])) bad = std::min(bad, i);
          }
        for (int i = nodes.lo; i < nodes.hi; ++i) {
          const int j = 3 * (i - nodes.lo);
          const Real e = std::max(((sq[j] + sq[j + 1]) + sq[j + 2]) * inv_length2_[i], (sqr[j] + sqr[j + 1]) + sqr[j + 2]);
          Real dissipated = 0;
          dissipated += psi * model_.node_mass[i] * Real(0.5) * ((sd[j] + sd[j + 1]) + sd[j + 2]);
          dissipated += psi * model_.node_inertia[i] * Real(0.5) * ((sdr[j] + sdr[j + 1]) + sdr[j + 2]);
          r.add(i, e, dissipated, 0);
        }
        block_[b] = r;
        continue;
      }
      for (int i = nodes.lo; i < nodes.hi; ++i) {
        if (!finite(trial_force_.f[i]) || !finite(trial_force_.m[i])) bad_force = std::min(bad_force, i);
        Real e = 0;
        if (!fixed_x_[i]) {
          const Vec3 fm = stretch_ ? stretch_fm_[i] : Vec3(trial_force_.f[i] * inv_mass_[i]);
          const Vec3 v1 = (state_.v[i] + Real(0.5) * h * (a_[i] + fm)) * damp;
          trial_.v[i] = v1;
          a1[i] = fm - psi * v1;
          e = (a1[i] - a_[i]).squaredNorm() * inv_length2_[i];
        } else {
          a1[i].setZero();
        }
        if (!fixed_r_[i]) {
          const Vec3 mj = trial_force_.m[i] * inv_inertia_[i];
          const Vec3 w1 = (state_.w[i] + Real(0.5) * h * (alpha_[i] + mj)) * damp;
          trial_.w[i] = w1;
          al1[i] = mj - psi * w1;
          e = std::max(e, (al1[i] - alpha_[i]).squaredNorm());
        } else {
          al1[i].setZero();
        }
        if (!finite(trial_.x[i]) || !finite(trial_.v[i]) || !finite(trial_.w[i]) ||
            !std::isfinite(trial_.q[i].w()))
          bad = std::min(bad, i);
        const Vec3 dx = trial_.x[i] - state_.x[i];
        Real dissipated = 0, support = 0;
        if (!fixed_x_[i])
          dissipated += psi * model_.node_mass[i] * Real(0.5) * (state_.v[i] + trial_.v[i]).dot(dx);
        else
          support -= Real(0.5) * (force_.f[i] + trial_force_.f[i]).dot(dx);
        if (!fixed_r_[i]) {
          const Vec3 dth = h * state_.w[i] + h2 * alpha_[i];
          dissipated += psi * model_.node_inertia[i] * Real(0.5) * (state_.w[i] + trial_.w[i]).dot(dth);
        } else {
          const Vec3 dth = quat_log(trial_.q[i] * state_.q[i].conjugate());
          support -= Real(0.5) * (force_.m[i] + trial_force_.m[i]).dot(dth);
        }
        r.add(i, e, dissipated, support);
      }
      block_[b] = r;
    }
    if (bad_force < n) throw_force_error(trial_force_, bad_force, trial_.time);
    Real eta = 0;
    int worst = -1;  // first node with the largest error estimate (step-collapse diagnosis)
    Real dissipated = 0, support = 0;
    for (const BlockSum& r : block_) {
      if (r.eta > eta) {
        eta = r.eta;
        worst = r.worst;
      }
      dissipated += r.dissipated;
      support += r.support;
    }
    if (stretch_ && psi > 0)  // psi mu_e (t_e . mean dv_e)(t_e . ddx_e), at the solve's chords
      for (size_t e = 0; e < model_.elements.size(); ++e) {
        const int a = model_.elements[e].nodes[0], b = model_.elements[e].nodes[1];
        const Vec3& t = stretch_t_[e];
        const Real rate = Real(0.5) * t.dot(state_.v[b] + trial_.v[b] - state_.v[a] - trial_.v[a]);
        const Real stretch = t.dot(trial_.x[b] - state_.x[b] - trial_.x[a] + state_.x[a]);
        dissipated += psi * model_.element_stretch_mass[e] * rate * stretch;
      }
    eta = std::sqrt(eta) * (h * h / (6 * settings_.tolerance));
    if (adaptive && eta > 1 && h > settings_.dt_min) {
      ++rejected_;
      dt_ = h * std::max(Real(0.2), settings_.safety * std::pow(eta, Real(-1) / 3));
      if (dt_ < settings_.dt_min) {
        std::ostringstream os;
        os << "time step collapsed below dt_min = " << settings_.dt_min << " s at t = " << state_.time
           << " s (error estimate " << eta << " x tolerance, largest at node " << worst << ")";
        throw InstabilityError(os.str());
      }
      continue;
    }
    // accept
    if (bad < n) {
      if (!finite(trial_.x[bad]) || !finite(trial_.v[bad]))
        throw InstabilityError(at(bad, "non-finite position/velocity", trial_.time));
      throw InstabilityError(at(bad, "non-finite orientation/angular velocity", trial_.time));
    }
    damping_dissipated_ += dissipated;
    support_work_ += support;
    for (ForceTerm* t : terms_) t->commit();
    if (audit_on_) audit_step(h);
    std::swap(state_.x, trial_.x);
    std::swap(state_.q, trial_.q);
    std::swap(state_.v, trial_.v);
    std::swap(state_.w, trial_.w);
    state_.time = trial_.time;
    std::swap(force_, trial_force_);
    std::swap(element_energies_, trial_energies_);
    std::swap(a_, a1);
    std::swap(alpha_, al1);
    ++steps_;
    if (audit_on_) {
      term_force_.swap(trial_term_force_);
      if (!audit_fresh_) {  // (re)start at this state, whose per-term forces are now known
        audit_restart();
        audit_fresh_ = true;
      }
    }
    if (adaptive && !clipped) {
      const Real grow = eta > 0 ? settings_.safety * std::pow(eta, Real(-1) / 3) : settings_.growth_max;
      dt_ = std::min(h * std::min(settings_.growth_max, grow), cap());
    }
    return h;
  }
}

void Integrator::advance_to(Real t_end) {
  // Land exactly on t_end; steps shorter than 1e-9 of the current step are skipped.
  while (t_end - state_.time > 1e-9 * std::max(dt_, settings_.dt_min)) step(t_end - state_.time);
}

void Integrator::residual(Real& force, Real& moment) const {
  force = moment = 0;
  for (int i = 0; i < model_.num_nodes(); ++i) {
    if (!fixed_x_[i]) force = std::max(force, force_.f[i].norm());
    if (!fixed_r_[i]) moment = std::max(moment, force_.m[i].norm());
  }
}

RelaxResult Integrator::relax(const RelaxSettings& rs) {
  if (!initialized_) initialize();
  RelaxResult r;
  const Real t0 = state_.time;
  for (;;) {
    residual(r.force_residual, r.moment_residual);
    if (r.force_residual <= rs.force_tolerance && r.moment_residual <= rs.moment_tolerance) {
      r.converged = true;
      break;
    }
    if (r.steps >= rs.max_steps || state_.time - t0 >= rs.max_time) break;
    step();
    ++r.steps;
  }
  return r;
}

EnergyTally Integrator::energies() const {
  EnergyTally t;
  add_strain_energies(element_energies_, t);
  Real k = 0;
  for (int i = 0; i < model_.num_nodes(); ++i) {
    if (!fixed_x_[i]) k += model_.node_mass[i] * state_.v[i].squaredNorm();
    if (!fixed_r_[i]) k += model_.node_inertia[i] * state_.w[i].squaredNorm();
  }
  t.kinetic = Real(0.5) * k + (stretch_ ? stretch_kinetic(state_) : 0);
  t.damping_dissipated = damping_dissipated_;
  t.external_work = support_work_;
  for (const ForceTerm* term : terms_) term->add_energies(t);
  return t;
}

// Layout: [version, N, E, initialized, time, dt, dt_stable, steps, rejected, damping, support,
//          per node x3 q4 v3 w3 a3 alpha3 f3 m3, per element stretch bend twist,
//          per term: size, data...]
void Integrator::save_state(std::vector<Real>& out) const {
  const int n = model_.num_nodes(), ne = model_.num_elements();
  out.clear();
  out.insert(out.end(), {1.0, Real(n), Real(ne), Real(initialized_), state_.time, dt_, dt_stable_,
                         Real(steps_), Real(rejected_), damping_dissipated_, support_work_});
  auto put = [&](const Vec3& v) { out.insert(out.end(), {v.x(), v.y(), v.z()}); };
  for (int i = 0; i < n; ++i) {
    put(state_.x[i]);
    out.insert(out.end(), {state_.q[i].w(), state_.q[i].x(), state_.q[i].y(), state_.q[i].z()});
    put(state_.v[i]);
    put(state_.w[i]);
    put(a_[i]);
    put(alpha_[i]);
    put(initialized_ ? force_.f[i] : Vec3::Zero());
    put(initialized_ ? force_.m[i] : Vec3::Zero());
  }
  for (int e = 0; e < ne; ++e) {
    const bool have = initialized_ && static_cast<int>(element_energies_.stretch.size()) == ne;
    out.insert(out.end(), {have ? element_energies_.stretch[e] : 0, have ? element_energies_.bend[e] : 0,
                           have ? element_energies_.twist[e] : 0});
  }
  for (const ForceTerm* t : terms_) {
    std::vector<Real> ts;
    t->save_state(ts);
    out.push_back(Real(ts.size()));
    out.insert(out.end(), ts.begin(), ts.end());
  }
}

void Integrator::load_state(const std::vector<Real>& in) {
  const int n = model_.num_nodes(), ne = model_.num_elements();
  if (in.size() < 11 || in[0] != 1.0 || in[1] != n || in[2] != ne)
    throw InputError("checkpoint does not match this model (version, node or element count)");
  size_t p = 3;
  const bool init = in[p++] != 0;
  state_.time = in[p++];
  dt_ = in[p++];
  dt_stable_ = in[p++];
  steps_ = static_cast<long>(in[p++]);
  rejected_ = static_cast<long>(in[p++]);
  damping_dissipated_ = in[p++];
  support_work_ = in[p++];
  const size_t need = p + size_t(n) * 25 + size_t(ne) * 3;
  if (in.size() < need) throw InputError("checkpoint is truncated");
  auto get = [&]() { Vec3 v(in[p], in[p + 1], in[p + 2]); p += 3; return v; };
  force_.reset(n);
  element_energies_.stretch.resize(ne);
  element_energies_.bend.resize(ne);
  element_energies_.twist.resize(ne);
  for (int i = 0; i < n; ++i) {
    state_.x[i] = get();
    state_.q[i] = Quat(in[p], in[p + 1], in[p + 2], in[p + 3]);
    p += 4;
    state_.v[i] = get();
    state_.w[i] = get();
    a_[i] = get();
    alpha_[i] = get();
    force_.f[i] = get();
    force_.m[i] = get();
  }
  for (int e = 0; e < ne; ++e) {
    element_energies_.stretch[e] = in[p++];
    element_energies_.bend[e] = in[p++];
    element_energies_.twist[e] = in[p++];
  }
  for (ForceTerm* t : terms_) {
    if (p >= in.size()) throw InputError("checkpoint is missing force-term history");
    const size_t m = static_cast<size_t>(in[p++]);
    if (p + m > in.size()) throw InputError("checkpoint is truncated (force-term history)");
    t->load_state(std::vector<Real>(in.begin() + p, in.begin() + p + m));
    p += m;
  }
  initialized_ = init;
  audit_fresh_ = false;  // the audit restarts at the first accepted step
  audit_start_.clear();
}

}  // namespace braid
