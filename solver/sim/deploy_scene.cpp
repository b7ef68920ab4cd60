#include "sim/deploy_scene.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>

#include "core/catheter_path.h"
#include "core/internal_forces.h"
#include "core/rod_builder.h"
#include "core/wall_contact.h"
#include "core/walls.h"
#include "io/artery_file.h"
#include "io/config.h"
#include "io/h5.h"
#include "io/sdf_file.h"
#include "io/stent_file.h"
#include "sim/catheter.h"
#include "sim/checkpoint.h"
#include "sim/interval_means.h"
#include "sim/progress.h"
#include "sim/rod_scene.h"
#include "sim/sim_writer.h"

namespace braid {

namespace {

constexpr Real kMm = 1e-3;
/// The catheter's withdrawal beyond its planned end goes in steps of this length [m]
/// (DeploySettings::withdrawal_extension_max): half the paper stent's element length.
constexpr Real kWithdrawalExtensionStep = 0.1e-3;

// ------------------------------------------------------------------ config


// A force term that can be switched off for whole phases and that prepares a moving wall
// before the node queries of every force evaluation.
class PhaseTerm : public ForceTerm {
 public:
  PhaseTerm(std::unique_ptr<ForceTerm> inner, CatheterWall* wall) : inner_(std::move(inner)), wall_(wall) {}
  std::string name() const override { return inner_->name(); }
  void accumulate(const RodModel& m, const RodState& s, Real dt, NodalForces& out) override {
    if (!enabled) return;
    if (wall_) wall_->update(s.time);
    inner_->accumulate(m, s, dt, out);
  }
  void commit() override {
    if (enabled) inner_->commit();
  }
  void add_energies(EnergyTally& t) const override { inner_->add_energies(t); }
  void save_state(std::vector<Real>& out) const override { inner_->save_state(out); }
  void load_state(const std::vector<Real>& in) override { inner_->load_state(in); }
  bool enabled = true;

 private:
  std::unique_ptr<ForceTerm> inner_;
  CatheterWall* wall_;
};

struct FrameRecord {
  RodState state;
  ElementEnergies energies;
  int64_t step = 0;
  Real deployment = -1;
  std::string label;
};

const char* kPhaseNames[] = {"crimp", "bend", "deploy", "relax", "done"};

}  // namespace

DeploySettings read_deploy_settings(const Config& cfg, const std::string& stent_override,
                                    const std::string& artery_override, const std::string& sdf_override) {
  DeploySettings s;
  std::ifstream in(cfg.file());
  std::stringstream ss;
  ss << in.rdbuf();
  s.scene_text = ss.str();
  cfg.choice("scene", {"deployment"});
  auto file = [&](const std::string& key, const std::string& override_path) {
    std::string p = override_path.empty() ? cfg.path(key) : override_path;
    if (override_path.empty() && !std::ifstream(p)) cfg.fail(key, "file not found: " + p);
    if (!override_path.empty()) {
      if (cfg.has(key)) cfg.get<std::string>(key);  // the command line wins
      if (!std::ifstream(p)) throw InputError("--" + key + ": file not found: " + p);
    }
    return p;
  };
  s.stent_file = file("stent", stent_override);
  s.artery_file = file("artery", artery_override);
  s.sdf_file = file("sdf", sdf_override);

  const Config cat = cfg.child("catheter");
  s.initial_diameter = kMm * cat.positive_or("initial_diameter_mm", 5.0);
  s.crimped_diameter = kMm * cat.positive_or("crimped_diameter_mm", 0.7);
  s.tip_flare_length = kMm * cat.positive_or("tip_flare_length_mm", 1.0);
  s.tip_margin = kMm * cat.non_negative_or("tip_margin_mm", 0.2);
  s.withdrawal_extension_max = kMm * cat.non_negative_or("withdrawal_extension_max_mm", 2.0);
  if (s.crimped_diameter >= s.initial_diameter)
    cat.fail("crimped_diameter_mm", "must be smaller than initial_diameter_mm");

  const Config proc = cfg.child("procedure");
  s.crimp_duration = proc.positive("crimp_duration_s");
  s.bend_duration = proc.positive("bend_duration_s");
  s.deploy_duration = proc.positive("deploy_duration_s");
  s.relax_max = proc.non_negative_or("relax_max_s", 0.0);
  if (proc.has("relax_kinetic_ratio"))
    proc.fail("relax_kinetic_ratio",
              "replaced by relax_real_kinetic_ratio, the ratio of the kinetic energy at the real masses "
              "(old value / solver.mass_scaling: 1.0e-6 for the old 1.0e-4 at mass scaling 100)");
  s.relax_real_kinetic_ratio = proc.positive_or("relax_real_kinetic_ratio", s.relax_real_kinetic_ratio);
  s.pusher = proc.get_or<bool>("pusher", false);
  s.hold_proximal = kMm * proc.non_negative_or("hold_proximal_mm", 0.0);
  if (proc.has("relax_damping_mass"))
    s.relax_damping_mass = read_damping_mass(proc, "relax_damping_mass", s.integrator.damping_mass);

  if (cfg.has("contact")) {
    const Config c = cfg.child("contact");
    if (c.has("wire_wire")) {
      const Config w = c.child("wire_wire");
      s.wire_wire = w.get_or<bool>("enabled", true);
      read_wire_contact_params(w, s.wire_contact);
    }
    if (c.has("artery")) {
      const Config a = c.child("artery");
      read_contact_params(a, s.artery_contact);
      s.artery_normal = a.choice_or("normal", {"interpolated", "gradient"}, "interpolated") == "gradient"
                            ? SdfGrid::Normal::kGradient
                            : SdfGrid::Normal::kInterpolated;
    }
    if (c.has("catheter")) read_contact_params(c.child("catheter"), s.catheter_contact);
    s.pusher_contact = s.catheter_contact;
    if (c.has("pusher")) {
      if (!s.pusher && !(s.hold_proximal > 0))
        c.child("pusher").fail("", "contact.pusher is set but procedure.pusher is not true and procedure.hold_proximal_mm "
                                   "is not > 0 (the pusher's and the grip's contact law)");
      read_contact_params(c.child("pusher"), s.pusher_contact);
    }
  }

  if (cfg.has("solver")) {
    const Config sol = cfg.child("solver");
    s.mass_scaling = sol.positive_or("mass_scaling", 1.0);
    s.sphere_radius = kMm * sol.non_negative_or("sphere_radius_mm", 0.0);
    s.stretch_inertia_factor = sol.non_negative_or("stretch_inertia_factor", 0.0);
    s.kinetic_ratio_warning = sol.positive_or("kinetic_ratio_warning", s.kinetic_ratio_warning);
    s.energy_bound_factor = sol.positive_or("energy_bound_factor", s.energy_bound_factor);
    if (sol.has("integrator")) read_integrator_settings(sol.child("integrator"), s.integrator);
  }

  if (cfg.has("output")) {
    const Config o = cfg.child("output");
    if (o.has("frames_at_deployment_percent")) {
      s.frame_percent = o.numbers("frames_at_deployment_percent");
      for (Real p : s.frame_percent)
        if (!(p >= 0 && p <= 100)) o.fail("frames_at_deployment_percent", "values must lie in [0, 100]");
      std::sort(s.frame_percent.begin(), s.frame_percent.end());
    }
    if (o.has("frames_at_relax_kinetic_ratio")) {
      s.relax_frame_ratios = o.numbers("frames_at_relax_kinetic_ratio");
      for (Real r : s.relax_frame_ratios)
        if (!(r > s.relax_real_kinetic_ratio) || !std::isfinite(r)) {
          std::ostringstream m;
          m << "values must be larger than procedure.relax_real_kinetic_ratio (" << s.relax_real_kinetic_ratio
            << "): the relaxation ends before a smaller one is reached; got " << r;
          o.fail("frames_at_relax_kinetic_ratio", m.str());
        }
      std::sort(s.relax_frame_ratios.begin(), s.relax_frame_ratios.end(), std::greater<Real>());
      s.relax_frame_ratios.erase(std::unique(s.relax_frame_ratios.begin(), s.relax_frame_ratios.end()),
                                 s.relax_frame_ratios.end());
      // the frames are told apart (and found again after a restart) by their labels
      for (size_t k = 1; k < s.relax_frame_ratios.size(); ++k)
        if (relax_frame_label(s.relax_frame_ratios[k]) == relax_frame_label(s.relax_frame_ratios[k - 1]))
          o.fail("frames_at_relax_kinetic_ratio", "values must differ in their first three significant digits; got " +
                                                      relax_frame_label(s.relax_frame_ratios[k]) + " twice");
    }
    s.frame_every_steps = o.get_or<int>("frame_every_steps", 0);
    s.history_every_steps = o.get_or<int>("history_every_steps", 200);
    s.checkpoint_every_wall_s = o.positive_or("checkpoint_every_wall_s", 300.0);
    s.energy_audit = o.get_or<bool>("energy_audit", false);
    if (s.frame_every_steps < 0) o.fail("frame_every_steps", "must be >= 0");
    if (s.history_every_steps < 1) o.fail("history_every_steps", "must be >= 1");
  }
  cfg.check_unused();
  return s;
}

std::string relax_frame_label(Real real_ratio) {
  char lab[32];
  std::snprintf(lab, sizeof lab, "relax_%.3g", real_ratio);
  return lab;
}

std::string describe(const DeploySettings& s) {
  std::ostringstream os;
  os << "deployment scene (SI units)\n"
     << "  stent " << s.stent_file << "\n  artery " << s.artery_file << "\n  sdf " << s.sdf_file << "\n"
     << "  catheter: diameter " << s.initial_diameter << " -> " << s.crimped_diameter << " m, tip flare "
     << s.tip_flare_length << " m, tip margin " << s.tip_margin << " m, withdrawal extension <= "
     << s.withdrawal_extension_max << " m\n"
     << "  procedure: crimp " << s.crimp_duration << " s, bend " << s.bend_duration << " s, deploy "
     << s.deploy_duration << " s, relax <= " << s.relax_max << " s (until real-mass kinetic/strain < "
     << s.relax_real_kinetic_ratio << ", scaled-mass " << s.relax_kinetic_ratio() << ")"
     << (s.pusher ? ", pusher held behind the proximal end during deployment" : "")
     << (s.hold_proximal > 0 ? ", proximal end held axially over " + std::to_string(s.hold_proximal) +
                                   " m until the tip passes it"
                             : std::string())
     << (s.relax_damping_mass ? std::string(", relaxation damping on the ") + damping_mass_name(*s.relax_damping_mass) +
                                   " masses (psi " + std::to_string(s.relax_psi()) + " 1/s on the scaled)"
                             : std::string())
     << "\n"
     << "  wire-wire contact: " << (s.wire_wire ? "on" : "off") << ", mu_stick " << s.wire_contact.contact.mu_stick
     << ", e " << s.wire_contact.contact.restitution << ", k_n "
     << (s.wire_contact.contact.k_n > 0 ? std::to_string(s.wire_contact.contact.k_n) + " N/m"
                                        : std::to_string(s.wire_contact.contact.stiffness_fraction) + " EA/l_e")
     << (s.wire_contact.share_gradient ? ", kink shares with their gradient" : "") << "\n  artery contact: mu_stick " << s.artery_contact.mu_stick << ", e " << s.artery_contact.restitution
     << ", normal " << (s.artery_normal == SdfGrid::Normal::kGradient ? "gradient" : "interpolated")
     << "\n  catheter contact: mu_stick " << s.catheter_contact.mu_stick << ", e " << s.catheter_contact.restitution
     << (s.pusher || s.hold_proximal > 0 ? "\n  pusher contact: mu_stick " + std::to_string(s.pusher_contact.mu_stick) + ", e " +
                        std::to_string(s.pusher_contact.restitution)
                  : std::string())
     << "\n  mass scaling " << s.mass_scaling << ", sphere radius "
     << (s.sphere_radius > 0 ? std::to_string(s.sphere_radius) + " m" : std::string("= wire radius"))
     << ", stretch inertia factor " << s.stretch_inertia_factor << "\n"
     << "  integrator " << (s.integrator.mode == IntegratorSettings::Mode::kFixed ? "fixed" : "adaptive")
     << ": tolerance " << s.integrator.tolerance << ", " << describe_damping(s.integrator, s.mass_scaling) << ", dt_max "
     << s.integrator.dt_max << " s, stability factor " << s.integrator.stability_factor << ", term velocity "
     << term_velocity_name(s.integrator.term_velocity) << "\n"
     << "  output: frames at deployment %";
  for (Real p : s.frame_percent) os << " " << p;
  if (!s.relax_frame_ratios.empty()) {
    os << ", in the relaxation at real-mass kinetic/strain";
    for (Real r : s.relax_frame_ratios) os << " " << r;
  }
  os << ", history every " << s.history_every_steps << " steps, checkpoint every " << s.checkpoint_every_wall_s
     << " s wall" << (s.energy_audit ? ", energy audit" : "") << "\n";
  return os.str();
}

// ------------------------------------------------------------------ the run

namespace {

class Deployment {
 public:
  Deployment(const DeploySettings& s, const RunOptions& o) : s_(s), o_(o) {}
  int run();
  /// run(), turning an InstabilityError into a diagnosis with the phase, the deployment
  /// and a checkpoint of the last accepted (finite) state.
  int run_guarded();

 private:
  void build();
  void record_history();
  void write_frame(Real deployment, const std::string& label);
  void save_checkpoint() { save_state(control_->checkpoint(), "checkpoint"); }
  /// The run's state as a checkpoint (kind "checkpoint") or, at the end of the crimp, as
  /// a crimp file (kind "crimp", with the crimp's inputs).
  void save_state(const std::string& path, const std::string& kind);
  /// Continue from a checkpoint of this run, or start from a crimp file (its crimp inputs
  /// must equal this run's: InputError naming what differs otherwise).
  void load_state(const std::string& path, const std::string& kind);
  /// What the crimp depends on, by content: the scene text, the stent, and the catheter
  /// the crimp runs in (its straight path from the artery's anchor, radii and tip).  The
  /// artery and SDF enter only from the bend on.
  RunInputs crimp_inputs() const;
  Real deployment_percent(Real tip) const;
  /// The withdrawal's planned end: tip_margin behind the stent's proximal end as it lay on
  /// the bent catheter path at the end of the bend [m].
  Real planned_tip_end() const { return s_proximal_ - s_.tip_margin; }
  /// How much farther than planned the catheter has been withdrawn [m].
  Real withdrawal_extension() const { return planned_tip_end() - sched_.tip_end; }
  /// The catheter's path, anchored at the artery's s = 0 with the file's tangent there.
  CatheterPath catheter_path() const {
    return CatheterPath(artery_.centerline(), 0.0, artery_.tangent_at(0.0));
  }
  /// Enter `phase`; `ended` = the previous phase just ended (its energy audit is logged),
  /// false when a checkpoint or crimp file sets the phase.
  void set_phase(int phase, bool ended = true);
  /// The energy audit since the run (or its restart) started, at the end of `phase`.
  void log_audit(int phase) const;
  /// The relaxation's end criterion: kinetic (scaled masses) < relax_real_kinetic_ratio x
  /// mass_scaling x strain energy, i.e. the real masses' kinetic energy below
  /// relax_real_kinetic_ratio x strain.
  bool relaxed(const EnergyTally& e) const { return relaxed_to(e, s_.relax_real_kinetic_ratio); }
  /// The same test for another real-mass ratio (the relaxation frames').
  bool relaxed_to(const EnergyTally& e, Real real_ratio) const {
    return e.strain() > 0 && e.kinetic < real_ratio * s_.mass_scaling * e.strain();
  }
  void monitor();
  void status();
  bool interrupted();

  const DeploySettings& s_;
  const RunOptions& o_;
  RodModel model_;
  RodState state_;
  std::unique_ptr<Integrator> integ_;
  std::unique_ptr<CatheterWall> catheter_;
  std::unique_ptr<WireContact> wire_;
  std::unique_ptr<PhaseTerm> catheter_term_, artery_term_;
  std::unique_ptr<PusherWall> pusher_;      // only with procedure.pusher
  std::unique_ptr<PhaseTerm> pusher_term_;  // acts in the deployment phase only
  ProximalHold* holder_ = nullptr;          // only with procedure.hold_proximal_mm > 0; inside holder_term_
  std::unique_ptr<PhaseTerm> holder_term_;  // acts in the deployment phase only
  const WallContact* catheter_contact_ = nullptr;  // inside catheter_term_ / pusher_term_:
  const WallContact* pusher_contact_ = nullptr;    // their forces for the history rows
  // The catheter's total normal force (0) and the delivery system's axial force on the
  // stent (1: the pusher's normal force plus the grip's axial force, distal > 0), averaged
  // over the interval since the last history row, as the bench's radial force.
  IntervalMeans<2> forces_{0};
  /// After an accepted step of length h: add its impulses (forces of the step's evaluation).
  void tally_forces(Real h) {
    if (phase_ <= 2) forces_.add(0, h, catheter_contact_->total_normal_force(0));
    if (phase_ != 2 || !(pusher_contact_ || holder_)) return;
    Real f = pusher_contact_ ? pusher_contact_->total_normal_force(0) : 0;
    if (holder_) f += holder_->axial_force();
    forces_.add(1, h, f);
  }
  Real wire_radius_ = 0;                    // [m]
  /// Put the pusher's face one wire radius behind the stent's proximal end on the bent
  /// catheter path (s_proximal_), across the crimped lumen.
  void place_pusher();
  /// Grip the nodes within s_.hold_proximal of the stent's proximal end (at deployment
  /// start, on the bent path) until the tip reaches s_proximal_.
  void place_holder();
  /// The tip's withdrawal speed [m/s], the planned one (also once the withdrawal is extended).
  Real tip_speed() const { return (sched_.tip_start - planned_tip_end()) / s_.deploy_duration; }
  /// The time at which the withdrawing tip is at arc length `tip` (deployment phase).
  Real time_of_tip(Real tip) const { return sched_.bend_end + (sched_.tip_start - tip) / tip_speed(); }
  std::unique_ptr<SimWriter> writer_;
  std::unique_ptr<Progress> progress_;
  std::unique_ptr<RunControl> control_;  // checkpoint path, interruption, wall time (checkpointed)
  RunInputs inputs_;                      // what the run reads, by content (in every checkpoint)
  std::string crimp_file_;                // the crimp file this run started from ("" if none)
  double crimp_wall_ = 0;                 // its wall time [s] (shared by every run started from it)
  ArteryData artery_;
  CatheterSchedule sched_;
  // scene progress (checkpointed)
  int phase_ = 0;
  Real s_distal_ = 0, s_proximal_ = 0;  // stent ends on the bent path at deployment start
  size_t next_frame_ = 0;
  long last_history_step_ = -1, last_frame_step_ = 0;
  Real max_ratio_phase_ = 0;
  std::array<Real, 4> max_ratio_{{0, 0, 0, 0}};  // per phase, from the history rows
  int touching_at_withdrawal_end_ = -1;  // nodes the catheter touches at deploy_end (-1: not yet there)
  std::vector<HistoryRow> rows_;
  std::vector<FrameRecord> frames_;
  bool warned_ = false;
  Real energy_bound_ = 0;  // [J], see DeploySettings::energy_bound_factor
};

void Deployment::build() {
  // 1. the stent, placed with its axis on the catheter's straight initial path
  const StentData stent = read_stent(s_.stent_file);
  artery_ = read_artery(s_.artery_file);
  const Centerline artery_line = artery_.centerline();
  const CatheterPath path = catheter_path();
  const Quat rot = Quat::FromTwoVectors(Vec3::UnitZ(), path.anchor_tangent());
  const Vec3 shift = path.anchor_point();
  const BraidGeometry& g = stent.geometry;
  std::vector<WireInput> wires(g.wire_first_node.size());
  Real rho_max = 0;
  for (size_t w = 0; w < wires.size(); ++w) {
    const int first = g.wire_first_node[w], n = g.wire_node_count[w];
    WireInput& in = wires[w];
    in.hand = g.wire_hand[w];
    for (int i = first; i < first + n; ++i) {
      rho_max = std::max(rho_max, std::hypot(g.position[i].x(), g.position[i].y()));
      in.current.x.push_back(rot * g.position[i] + shift);
      in.current.R.push_back(rot.toRotationMatrix() * g.triad[i]);
      in.reference.x.push_back(rot * g.ref_position[i] + shift);
      in.reference.R.push_back(rot.toRotationMatrix() * g.ref_triad[i]);
    }
  }
  const Section sec = circular_section(stent.wire_diameter, stent.youngs_modulus, stent.shear_modulus, stent.density);
  MassOptions mass;
  mass.mass_scaling = s_.mass_scaling;
  mass.sphere_radius = s_.sphere_radius;
  mass.stretch_inertia_factor = s_.stretch_inertia_factor;
  model_ = rod_model({sec}, wires, mass, state_);

  // 2. the SDF must cover the artery part the stent can reach
  auto grid = std::make_shared<SdfGrid>(read_sdf(s_.sdf_file));
  for (Real sq = -0.5 * artery_.arc_length; sq <= 0.5 * artery_.arc_length; sq += 0.5e-3) {
    const Vec3 c = artery_line.point(sq);
    if (!grid->contains(c))
      throw InputError(s_.sdf_file + ": the SDF grid does not contain the artery centerline at s = " +
                       std::to_string(sq * 1e3) + " mm (point " + std::to_string(c.x() * 1e3) + ", " +
                       std::to_string(c.y() * 1e3) + ", " + std::to_string(c.z() * 1e3) + " mm)");
  }

  // 3. the catheter
  const Real rw = 0.5 * stent.wire_diameter;
  wire_radius_ = rw;
  sched_.crimp_end = s_.crimp_duration;
  sched_.bend_end = s_.crimp_duration + s_.bend_duration;
  sched_.deploy_end = sched_.bend_end + s_.deploy_duration;
  sched_.r_initial = std::max(0.5 * s_.initial_diameter, rho_max + rw);  // no initial impulse
  sched_.r_crimped = 0.5 * s_.crimped_diameter;
  Real r_artery = 0;
  for (Real r : artery_.radius) r_artery = std::max(r_artery, r);
  sched_.r_open = std::max(sched_.r_initial, r_artery + 2 * rw);
  sched_.flare = s_.tip_flare_length;
  sched_.tip_start = sched_.tip_end = artery_line.s_end() + 1.0;  // closed over the whole stent
  if (sched_.r_crimped <= 2 * rw) throw InputError("catheter.crimped_diameter_mm: smaller than two wire diameters");
  catheter_ = std::make_unique<CatheterWall>(path, sched_);
  Real e_ref = 0;
  for (const Element& e : model_.elements)
    e_ref += model_.sections[e.section].EI * e.rest_length / (sched_.r_crimped * sched_.r_crimped);
  energy_bound_ = s_.energy_bound_factor * e_ref;

  // 4. force terms
  integ_ = std::make_unique<Integrator>(model_, state_, s_.integrator.for_mass_scaling(s_.mass_scaling));
  if (s_.wire_wire) {
    wire_ = std::make_unique<WireContact>(model_, s_.wire_contact);
    integ_->add_term(wire_.get(), "wire-wire");
  }
  auto cat = std::make_unique<WallContact>(model_);
  std::shared_ptr<const Wall> cat_wall(catheter_.get(), [](const Wall*) {});
  cat->add_wall(cat_wall, s_.catheter_contact, "catheter");
  catheter_contact_ = cat.get();
  catheter_term_ = std::make_unique<PhaseTerm>(std::move(cat), catheter_.get());
  integ_->add_term(catheter_term_.get(), "catheter");
  auto art = std::make_unique<WallContact>(model_);
  art->add_wall(std::make_shared<SdfWall>(grid, s_.artery_normal), s_.artery_contact, "artery");
  artery_term_ = std::make_unique<PhaseTerm>(std::move(art), nullptr);
  integ_->add_term(artery_term_.get(), "artery");
  if (s_.pusher) {
    pusher_ = std::make_unique<PusherWall>();
    auto push = std::make_unique<WallContact>(model_);
    push->add_wall(std::shared_ptr<const Wall>(pusher_.get(), [](const Wall*) {}), s_.pusher_contact, "pusher");
    pusher_contact_ = push.get();
    pusher_term_ = std::make_unique<PhaseTerm>(std::move(push), nullptr);
    integ_->add_term(pusher_term_.get(), "pusher");
  }
  if (s_.hold_proximal > 0) {
    auto hold = std::make_unique<ProximalHold>();
    holder_ = hold.get();
    holder_term_ = std::make_unique<PhaseTerm>(std::move(hold), nullptr);
    integ_->add_term(holder_term_.get(), "holder");
  }
  set_phase(0);
  integ_->set_energy_audit(s_.energy_audit);
  integ_->initialize();
  // what the run read, by content: a restart refuses a checkpoint of other inputs
  inputs_ = RunInputs();
  inputs_.add_text("scene", s_.scene_text);
  inputs_.add_file("stent", s_.stent_file);
  inputs_.add_file("artery", s_.artery_file);
  inputs_.add_file("sdf", s_.sdf_file);
}

void Deployment::set_phase(int phase, bool ended) {
  if (ended && phase > 0 && integ_ && integ_->energy_audit_on()) log_audit(phase - 1);
  phase_ = phase;
  // Catheter while any wire is inside it; artery once wires are released (inside the
  // crimped catheter the wires are > 1.5 mm from the artery wall and cannot reach it).
  catheter_term_->enabled = phase <= 2;
  artery_term_->enabled = phase >= 2;
  if (pusher_term_) pusher_term_->enabled = phase == 2;
  if (holder_term_) holder_term_->enabled = phase == 2;
  // the relaxation's damping (procedure.relax_damping_mass), also on a restart in it
  if (integ_ && phase >= 3 && s_.relax_damping_mass) {
    IntegratorSettings is = integ_->settings();
    is.psi = s_.relax_psi();
    integ_->set_settings(is);
  }
  max_ratio_phase_ = 0;
  warned_ = false;
}

void Deployment::log_audit(int phase) const {
  if (o_.quiet) return;
  const EnergyAudit a = integ_->energy_audit();
  std::ostringstream os;
  os << "braid-sim: energy audit at the end of the " << kPhaseNames[phase] << " (" << a.steps
     << " steps since it started), " << a.describe() << "\n";
  std::cerr << os.str();
}

void Deployment::place_pusher() {
  if (!pusher_) return;
  // The bent path (bend 1), as the catheter has it from the deployment on.  The face is
  // as wide as the crimped lumen and 1 mm deep: a node behind it by more has passed the
  // pusher's side, which the pusher does not stop.
  const Centerline c = catheter_path().at(1.0);
  const Real s_face = s_proximal_ - wire_radius_;
  pusher_->place(c.point(s_face), c.tangent(s_face), sched_.r_crimped, 1e-3);
}

void Deployment::place_holder() {
  if (!holder_) return;
  const Centerline& c = catheter_->centerline();
  const Real s_held = s_proximal_ + s_.hold_proximal;
  const std::vector<Real> ka = node_axial_stiffness(model_);
  const ContactParams& p = s_.pusher_contact;
  const Real zeta = damping_ratio_for_restitution(p.restitution);
  std::vector<ProximalHold::Node> nodes;
  for (int i = 0; i < model_.num_nodes(); ++i) {
    if (c.project_near(state_.x[i]).s > s_held) continue;
    ProximalHold::Node n;
    n.index = i;
    n.x0 = state_.x[i];
    n.k = p.k_n > 0 ? p.k_n : p.stiffness_fraction * ka[i];
    n.eta = contact_coefficients(p, n.k, model_.node_mass[i], zeta).eta_n;
    nodes.push_back(n);
  }
  holder_->place(std::move(nodes), c.tangent(s_proximal_), time_of_tip(s_proximal_));
  if (!o_.quiet)
    std::cerr << "braid-sim: the proximal end is held: " << holder_->held_count() << " nodes within " << s_.hold_proximal * 1e3
              << " mm of it, until t = " << holder_->release_time() << " s\n";
}

Real Deployment::deployment_percent(Real tip) const {
  if (phase_ < 2) return -1;
  const Real p = 100 * (s_distal_ - tip) / (s_distal_ - s_proximal_);
  return std::clamp(p, Real(0), Real(100));
}

void Deployment::record_history() {
  if (integ_->steps() == last_history_step_) return;
  last_history_step_ = integ_->steps();
  HistoryRow r;
  r.time = state_.time;
  r.deployment = phase_ == 2 ? deployment_percent(catheter_->tip(state_.time)) : (phase_ > 2 ? 100 : -1);
  r.phase = phase_;
  r.dt = integ_->next_dt();
  r.energy = integ_->energies();
  r.steps = integ_->steps();
  // Mean normal forces since the previous row (the first row: 0, nothing has acted yet).
  const bool elapsed = forces_.elapsed(state_.time);
  r.catheter_force = elapsed ? forces_.mean(0, state_.time) : 0;
  r.pusher_force = elapsed ? forces_.mean(1, state_.time) : 0;
  forces_.restart(state_.time);
  rows_.push_back(r);
  if (writer_) writer_->history(r);
  monitor();
}

void Deployment::monitor() {
  const EnergyTally& e = rows_.back().energy;
  const Real strain = e.strain();
  for (int i = 0; i < static_cast<int>(state_.x.size()); ++i)
    if (!state_.x[i].allFinite())
      throw InstabilityError("node " + std::to_string(i) + " position is not finite at t = " +
                             std::to_string(state_.time) + " s (phase " + kPhaseNames[phase_] + ")");
  if (!std::isfinite(strain) || !std::isfinite(e.kinetic) || !std::isfinite(e.contact))
    throw InstabilityError("energy is not finite at t = " + std::to_string(state_.time) + " s");
  const Real stored = strain + e.kinetic + e.contact;
  if (stored > energy_bound_) {
    // the element holding the most strain energy points at where it went wrong
    const ElementEnergies& ee = integ_->element_energies();
    int worst = 0;
    Real worst_e = -1;
    for (size_t k = 0; k < ee.stretch.size(); ++k) {
      const Real ek = ee.stretch[k] + ee.bend[k] + ee.twist[k];
      if (ek > worst_e) worst_e = ek, worst = static_cast<int>(k);
    }
    std::ostringstream os;
    os << "stored energy " << stored << " J (strain " << strain << ", kinetic " << e.kinetic << ", contact "
       << e.contact << ") exceeds the bound " << energy_bound_ << " J (solver.energy_bound_factor "
       << s_.energy_bound_factor << " x the crimp bending energy) at t = " << state_.time
       << " s; largest strain energy in element " << worst << " (" << worst_e << " J)";
    throw InstabilityError(os.str());
  }
  if (strain <= 0) return;
  const Real ratio = e.kinetic / strain;
  max_ratio_phase_ = std::max(max_ratio_phase_, ratio);
  if (phase_ < 4) max_ratio_[phase_] = std::max(max_ratio_[phase_], ratio);
  if (ratio > s_.kinetic_ratio_warning && !warned_ && phase_ <= 2) {
    warned_ = true;
    std::cerr << "braid-sim: warning: kinetic/strain energy ratio " << ratio << " > "
              << s_.kinetic_ratio_warning << " at t = " << state_.time << " s (phase " << kPhaseNames[phase_]
              << "): not quasi-static; slow the procedure or raise the damping\n";
  }
}

void Deployment::write_frame(Real deployment, const std::string& label) {
  FrameRecord f;
  f.state = state_;
  f.energies = integ_->element_energies();
  f.step = integ_->steps();
  f.deployment = deployment;
  f.label = label;
  if (writer_) writer_->frame(f.state, f.energies, f.step, f.deployment, f.label);
  frames_.push_back(std::move(f));
  last_frame_step_ = integ_->steps();
}

void Deployment::status() {
  if (!progress_) return;
  const Real total = o_.crimp_only ? sched_.crimp_end : sched_.deploy_end + s_.relax_max;
  char buf[160];
  const Real dep = phase_ == 2 ? deployment_percent(catheter_->tip(state_.time)) : (phase_ > 2 ? 100 : 0);
  std::snprintf(buf, sizeof buf, "%s | deployment %5.1f %% | t %.4g s | dt %.3g s | steps %ld",
                kPhaseNames[phase_], dep, state_.time, integ_->next_dt(), integ_->steps());
  progress_->update(std::min(state_.time / total, Real(1)), buf);
}

bool Deployment::interrupted() {
  const std::string why = control_->stop_reason(integ_->steps());
  if (why.empty()) return false;
  save_checkpoint();
  control_->report_stop(why, state_.time);
  return true;
}

// Checkpoint: integrator state (with every term's history), scene progress, the history
// rows and the frames written so far; restart replays rows and frames into a new file.
RunInputs Deployment::crimp_inputs() const {
  RunInputs in;
  in.add_text("scene", s_.scene_text);
  in.add_file("stent", s_.stent_file);
  // the catheter of the crimp, as the numbers the run uses (bitwise)
  std::vector<Real> c;
  const Centerline straight = catheter_path().at(0);
  for (const Vec3& p : straight.points()) c.insert(c.end(), {p.x(), p.y(), p.z()});
  c.insert(c.end(), straight.s().begin(), straight.s().end());
  c.insert(c.end(), {sched_.crimp_end, sched_.r_initial, sched_.r_crimped, sched_.r_open, sched_.flare,
                     sched_.tip_start});
  in.add_text("catheter", std::string(reinterpret_cast<const char*>(c.data()), c.size() * sizeof(Real)),
              "straight path, radii or tip from " + s_.artery_file);
  return in;
}

void Deployment::save_state(const std::string& path, const std::string& kind) {
  H5Writer w(path, kind);
  write_checkpoint_scene(w, "deployment");
  write_checkpoint_inputs(w, inputs_);
  write_checkpoint_builds(w, *control_);
  if (kind == "crimp") w.attr("/", "crimp_inputs", crimp_inputs().fingerprint());
  if (!crimp_file_.empty()) {
    w.attr("/", "crimp_file", crimp_file_);
    w.attr("/", "crimp_wall_time", crimp_wall_);
  }
  std::vector<Real> st;
  integ_->save_state(st);
  w.write("/integrator", st);
  w.write("/scene", std::vector<double>{double(phase_), s_distal_, s_proximal_, double(next_frame_),
                                        double(last_history_step_), double(last_frame_step_),
                                        control_->wall(), max_ratio_phase_,
                                        sched_.tip_start, sched_.tip_end});
  std::vector<double> rows;
  for (const auto& r : rows_) {
    const EnergyTally& e = r.energy;
    rows.insert(rows.end(), {r.time, r.deployment, double(r.phase), r.dt, e.stretch, e.bend, e.twist, e.kinetic,
                             e.contact, e.friction_dissipated, e.contact_damping_dissipated,
                             e.damping_dissipated, e.external_work, double(r.steps)});
  }
  w.write("/history", rows, {rows_.size(), 14});
  std::vector<double> forces;
  for (const auto& r : rows_) forces.insert(forces.end(), {r.catheter_force, r.pusher_force});
  w.write("/history_forces", forces, {rows_.size(), 2});
  w.write("/history_forces_tally", forces_.save());
  w.attr("/", "nodes_touching_catheter_at_withdrawal_end", int64_t(touching_at_withdrawal_end_));
  w.attr("/", "deploy_end", sched_.deploy_end);  // later than planned once the withdrawal was extended
  for (size_t k = 0; k < frames_.size(); ++k) {
    const FrameRecord& f = frames_[k];
    const std::string g = "/frames/" + std::to_string(k);
    std::vector<double> x, q, v, wv;
    for (size_t i = 0; i < f.state.x.size(); ++i) {
      x.insert(x.end(), {f.state.x[i].x(), f.state.x[i].y(), f.state.x[i].z()});
      q.insert(q.end(), {f.state.q[i].w(), f.state.q[i].x(), f.state.q[i].y(), f.state.q[i].z()});
    }
    w.write(g + "/x", x, {f.state.x.size(), 3});
    w.write(g + "/q", q, {f.state.q.size(), 4});
    w.write(g + "/stretch", f.energies.stretch);
    w.write(g + "/bend", f.energies.bend);
    w.write(g + "/twist", f.energies.twist);
    w.attr(g, "time", f.state.time);
    w.attr(g, "deployment", f.deployment);
    w.attr(g, "step", int64_t(f.step));
    w.attr(g, "label", f.label);
  }
  w.finish();
  if (kind == "checkpoint") control_->checkpointed();
}

void Deployment::load_state(const std::string& path, const std::string& kind) {
  H5Reader r(path);
  r.expect_kind(kind);
  const std::vector<double> sc = r.doubles("/scene", std::vector<long>{10});
  if (kind == "crimp") {
    expect_checkpoint_scene(r, "deployment");
    const RunInputs crimp = crimp_inputs();
    const std::vector<std::string> changed = crimp.changed_since(r.attr_string("/", "crimp_inputs"));
    if (!changed.empty()) {
      throw InputError(path + ": crimp file written for another crimp; differs: " + crimp.describe(changed) +
                       ".  A crimp is shared only by runs of the same scene text and stent whose arteries "
                       "give the same straight catheter (docs/deployment.md, \"Shared crimp\")");
    }
    if (static_cast<int>(sc[0]) != 1)
      throw InputError(path + ": not a state at the end of the crimp (phase " + std::to_string(int(sc[0])) + ")");
  } else {
    expect_checkpoint_scene(r, "deployment", true);
    expect_checkpoint_inputs(r, inputs_);
  }
  control_->continue_builds(r);
  integ_->load_state(r.doubles("/integrator"));
  set_phase(static_cast<int>(sc[0]), false);
  s_distal_ = sc[1];
  s_proximal_ = sc[2];
  next_frame_ = static_cast<size_t>(sc[3]);
  last_history_step_ = static_cast<long>(sc[4]);
  last_frame_step_ = static_cast<long>(sc[5]);
  if (kind == "crimp") {
    // this run's wall time is its own; the crimp's is reported beside it
    crimp_file_ = path;
    crimp_wall_ = sc[6];
  } else {
    control_->wall_before = sc[6];
    if (r.has_attr("/", "crimp_file")) {
      crimp_file_ = r.attr_string("/", "crimp_file");
      crimp_wall_ = r.attr_double("/", "crimp_wall_time");
    }
  }
  max_ratio_phase_ = sc[7];
  // absent from the checkpoints of older binaries (then measured again if still ahead)
  touching_at_withdrawal_end_ = r.has_attr("/", "nodes_touching_catheter_at_withdrawal_end")
                                  ? static_cast<int>(r.attr_int("/", "nodes_touching_catheter_at_withdrawal_end"))
                                  : -1;
  sched_.tip_start = sc[8];
  sched_.tip_end = sc[9];
  if (r.has_attr("/", "deploy_end")) sched_.deploy_end = r.attr_double("/", "deploy_end");  // else as planned
  catheter_->reset(catheter_path(), sched_);
  if (phase_ == 2) place_pusher();
  const std::vector<double> rows = r.doubles("/history", std::vector<long>{-1, 14});
  // catheter and pusher force per row; absent from the checkpoints of older binaries
  const std::vector<double> forces =
      r.has("/history_forces") ? r.doubles("/history_forces", std::vector<long>{long(rows.size() / 14), 2})
                               : std::vector<double>();
  for (size_t k = 0; k + 14 <= rows.size(); k += 14) {
    HistoryRow h;
    h.time = rows[k];
    h.deployment = rows[k + 1];
    h.phase = static_cast<int>(rows[k + 2]);
    h.dt = rows[k + 3];
    EnergyTally& e = h.energy;
    e.stretch = rows[k + 4];
    e.bend = rows[k + 5];
    e.twist = rows[k + 6];
    e.kinetic = rows[k + 7];
    e.contact = rows[k + 8];
    e.friction_dissipated = rows[k + 9];
    e.contact_damping_dissipated = rows[k + 10];
    e.damping_dissipated = rows[k + 11];
    e.external_work = rows[k + 12];
    h.steps = static_cast<int64_t>(rows[k + 13]);
    if (!forces.empty()) {
      h.catheter_force = forces[2 * (k / 14)];
      h.pusher_force = forces[2 * (k / 14) + 1];
    }
    rows_.push_back(h);
    forces_.restart(h.time);
    if (writer_) writer_->history(h);
    if (h.phase < 4 && e.strain() > 0)
      max_ratio_[h.phase] = std::max(max_ratio_[h.phase], e.kinetic / e.strain());
  }
  // the impulses since the last row (absent in checkpoints older than the force columns:
  // the interval then starts at the last row, with nothing tallied)
  if (r.has("/history_forces_tally"))
    forces_.load(r.doubles("/history_forces_tally", std::vector<long>{3}), r.path() + ": /history_forces_tally");
  const int n = static_cast<int>(state_.x.size());
  for (size_t k = 0; r.has("/frames/" + std::to_string(k)); ++k) {
    const std::string g = "/frames/" + std::to_string(k);
    FrameRecord f;
    f.state = state_;
    const auto x = r.doubles(g + "/x", std::vector<long>{n, 3});
    const auto q = r.doubles(g + "/q", std::vector<long>{n, 4});
    for (int i = 0; i < n; ++i) {
      f.state.x[i] = Vec3(x[3 * i], x[3 * i + 1], x[3 * i + 2]);
      f.state.q[i] = Quat(q[4 * i], q[4 * i + 1], q[4 * i + 2], q[4 * i + 3]);
    }
    f.state.time = r.attr_double(g, "time");
    f.energies.stretch = r.doubles(g + "/stretch");
    f.energies.bend = r.doubles(g + "/bend");
    f.energies.twist = r.doubles(g + "/twist");
    f.deployment = r.attr_double(g, "deployment");
    f.step = r.attr_int(g, "step");
    f.label = r.attr_string(g, "label");
    if (writer_) writer_->frame(f.state, f.energies, f.step, f.deployment, f.label);
    frames_.push_back(std::move(f));
  }
}

int Deployment::run() {
  // 1. build the scene
  build();
  progress_ = std::make_unique<Progress>(2.0, o_.quiet);
  control_ = std::make_unique<RunControl>(o_, s_.checkpoint_every_wall_s);
  // a crimp-only run writes its crimp file at the end of the crimp, no simulation file
  if (!o_.crimp_only) {
    writer_ = std::make_unique<SimWriter>(o_.output, model_);
    writer_->force_columns(true, s_.pusher || holder_);
  }
  if (!o_.quiet) {
    std::cerr << describe(s_) << "  model: " << model_.wires.size() << " wires, " << model_.num_nodes()
              << " nodes, " << model_.num_elements() << " elements; element stability bound "
              << integ_->stable_dt() << " s\n";
  }
  if (control_->resume_from_checkpoint(inputs_)) {
    control_->require_checkpoint();
    load_state(control_->checkpoint(), "checkpoint");
    if (!o_.quiet)
      std::cerr << "braid-sim: restarted from " << control_->checkpoint() << " at t = " << state_.time << " s\n";
  } else if (!o_.from_crimp.empty()) {
    load_state(o_.from_crimp, "crimp");
    if (!o_.quiet)
      std::cerr << "braid-sim: crimped stent from " << o_.from_crimp << " (t = " << state_.time << " s, "
                << integ_->steps() << " steps)\n";
  } else {
    record_history();
    write_frame(-1, "initial");
  }
  catch_stop_signals();

  // 2. march through the phases
  auto periodic = [&]() {
    if (integ_->steps() - last_history_step_ >= s_.history_every_steps) record_history();
    if (s_.frame_every_steps > 0 && integ_->steps() - last_frame_step_ >= s_.frame_every_steps) {
      char lab[32];
      std::snprintf(lab, sizeof lab, "step_%09ld", integ_->steps());
      write_frame(phase_ == 2 ? deployment_percent(catheter_->tip(state_.time)) : -1, lab);
    }
    if (control_->checkpoint_due()) save_checkpoint();
    status();
  };
  auto march_to = [&](Real t_end) -> bool {
    while (state_.time < t_end) {
      tally_forces(integ_->step(t_end - state_.time));
      periodic();
      if (interrupted()) return false;
    }
    return true;
  };

  if (phase_ == 0) {
    if (!march_to(sched_.crimp_end)) return kExitRuntime;
    record_history();
    write_frame(-1, "crimped");
    set_phase(1);
    if (o_.crimp_only) {
      save_state(o_.output, "crimp");
      std::remove(control_->checkpoint().c_str());
      if (progress_) {
        char buf[160];
        std::snprintf(buf, sizeof buf, "crimped: %ld steps, t = %.4g s; crimp file %s", integ_->steps(),
                      state_.time, o_.output.c_str());
        progress_->done(buf);
      }
      return kExitOk;
    }
  }
  if (o_.crimp_only)
    throw InputError(control_->checkpoint() + ": --crimp-only, but the checkpoint is past the crimp (phase " +
                     std::string(kPhaseNames[phase_]) + ")");
  if (phase_ == 1) {
    if (!march_to(sched_.bend_end)) return kExitRuntime;
    record_history();
    // Stent ends on the bent catheter path, and the withdrawal range of the tip.
    const Centerline& c = catheter_->centerline();
    s_distal_ = -1e9;
    s_proximal_ = 1e9;
    for (const Vec3& x : state_.x) {
      const Real sq = c.project_near(x).s;
      s_distal_ = std::max(s_distal_, sq);
      s_proximal_ = std::min(s_proximal_, sq);
    }
    sched_.tip_start = s_distal_ + s_.tip_margin + s_.tip_flare_length;
    sched_.tip_end = planned_tip_end();
    if (sched_.tip_end < c.s_begin())
      throw InputError(s_.artery_file + ": the centerline's proximal part is too short for the catheter: it needs "
                       "to reach s = " + std::to_string(sched_.tip_end * 1e3) + " mm");
    catheter_->reset(catheter_path(), sched_);
    catheter_->update(state_.time);
    set_phase(2);
    place_pusher();
    place_holder();
  }
  if (phase_ == 2) {
    // frames when the tip passes the requested deployment percentages
    const Real speed = tip_speed();
    for (; next_frame_ < s_.frame_percent.size(); ++next_frame_) {
      const Real p = s_.frame_percent[next_frame_];
      const Real tip = s_distal_ - p / 100 * (s_distal_ - s_proximal_);
      const Real t_frame = time_of_tip(tip);
      if (!march_to(t_frame)) return kExitRuntime;
      record_history();
      char lab[32];
      std::snprintf(lab, sizeof lab, "deploy_%03d", static_cast<int>(std::lround(p)));
      write_frame(p, lab);
    }
    if (!march_to(sched_.deploy_end)) return kExitRuntime;
    record_history();
    // The catheter is pulled until it has let go of the stent: while nodes still touch it
    // (the stent's proximal end dragged proximally by its friction), the withdrawal goes
    // on at the same speed, kWithdrawalExtensionStep at a time, up to
    // catheter.withdrawal_extension_max_mm (or the centerline's start).  A restart inside
    // it continues from the saved tip_end and deploy_end.
    const Real extension_max =
        std::min(s_.withdrawal_extension_max, planned_tip_end() - catheter_->centerline().s_begin());
    // the wall at this time (after a restart at this very step no force evaluation has set it)
    auto touching_now = [&] {
      catheter_->update(state_.time);
      return catheter_->count_touching(state_.x, model_.node_radius);
    };
    int touching = touching_now();
    while (touching > 0 && withdrawal_extension() < extension_max * (1 - 1e-12)) {
      const Real ds = std::min(kWithdrawalExtensionStep, extension_max - withdrawal_extension());
      sched_.tip_end -= ds;
      sched_.deploy_end += ds / speed;
      catheter_->reset(catheter_path(), sched_);
      if (!march_to(sched_.deploy_end)) return kExitRuntime;
      record_history();
      touching = touching_now();
    }
    if (withdrawal_extension() > 0 && !o_.quiet)
      std::cerr << "braid-sim: the catheter was withdrawn " << withdrawal_extension() * 1e3
                << " mm farther than planned, until t = " << sched_.deploy_end << " s, to let go of the stent\n";
    // A stent carried along by the catheter (a free stent at a small mass scaling, or its
    // dragged proximal end, docs/deployment.md "The pusher") still touches it now; the
    // relaxation, without the catheter, would release it at once, and the result would
    // look like a deployment.
    touching_at_withdrawal_end_ = touching;
    if (touching_at_withdrawal_end_ > 0)
      std::cerr << "braid-sim: warning: " << touching_at_withdrawal_end_ << " of " << state_.x.size()
                << " nodes still touch the catheter at the end of its withdrawal (t = " << state_.time
                << " s, extended by " << withdrawal_extension() * 1e3
                << " mm): it carried them along and they are released only by its removal; a larger "
                   "catheter.withdrawal_extension_max_mm or procedure.pusher avoids it (docs/deployment.md \"The "
                   "pusher\")\n";
    set_phase(3);
  }
  if (phase_ == 3) {
    const Real t_end = sched_.deploy_end + s_.relax_max;
    // the relaxation frames written before a restart
    size_t next_relax_frame = 0;
    while (next_relax_frame < s_.relax_frame_ratios.size() &&
           std::any_of(frames_.begin(), frames_.end(), [&](const FrameRecord& f) {
             return f.label == relax_frame_label(s_.relax_frame_ratios[next_relax_frame]);
           }))
      ++next_relax_frame;
    while (state_.time < t_end) {
      tally_forces(integ_->step(t_end - state_.time));
      periodic();
      if (interrupted()) return kExitRuntime;
      if (integ_->steps() != last_history_step_) continue;
      // the state a run with relax_real_kinetic_ratio = r would have ended in
      for (; next_relax_frame < s_.relax_frame_ratios.size() &&
             relaxed_to(rows_.back().energy, s_.relax_frame_ratios[next_relax_frame]);
           ++next_relax_frame)
        write_frame(100, relax_frame_label(s_.relax_frame_ratios[next_relax_frame]));
      if (relaxed(rows_.back().energy)) break;
    }
    record_history();
    write_frame(100, "final");
    set_phase(4);
  }

  // 3. finish: attributes, rename; the checkpoint is no longer needed
  Real fres = 0, mres = 0;
  integ_->residual(fres, mres);
  const double wall = control_->wall();
  // Did the relaxation reach its criterion, or stop at relax_max_s?  Judged on the final
  // history row (the final state), as the relax loop judges every row.
  const EnergyTally& e_final = rows_.back().energy;
  const Real final_ratio = e_final.strain() > 0 ? e_final.kinetic / e_final.strain()
                                                : std::numeric_limits<Real>::quiet_NaN();
  const bool relaxed_at_end = relaxed(e_final);  // the relax loop's test, not final_ratio < criterion
  std::map<std::string, double> numbers{{"wall_time", wall},
                   {"stable_dt", integ_->stable_dt()},
                   {"rejected_steps", double(integ_->rejected_steps())},
                   {"final_force_residual", fres},
                   {"final_moment_residual", mres},
                   {"mass_scaling", s_.mass_scaling},
                   {"psi_on_scaled_masses", s_.integrator.psi_for(s_.mass_scaling)},
                   {"psi_on_scaled_masses_relax", s_.relax_psi()},
                   {"stretch_inertia_factor", s_.stretch_inertia_factor},
                   {"s_distal_start", s_distal_},
                   {"s_proximal_start", s_proximal_},
                   {"max_kinetic_strain_ratio_crimp", max_ratio_[0]},
                   {"max_kinetic_strain_ratio_bend", max_ratio_[1]},
                   {"max_kinetic_strain_ratio_deploy", max_ratio_[2]},
                   {"max_kinetic_strain_ratio_relax", max_ratio_[3]},
                   {"final_kinetic_strain_ratio", final_ratio},
                   {"relax_kinetic_ratio", s_.relax_kinetic_ratio()},
                   {"relax_real_kinetic_ratio", s_.relax_real_kinetic_ratio},
                   {"relax_time", state_.time - sched_.deploy_end},
                   {"relax_converged", relaxed_at_end ? 1.0 : 0.0},
                   {"nodes_touching_catheter_at_withdrawal_end", double(touching_at_withdrawal_end_)},
                   {"catheter_withdrawal_extension", withdrawal_extension()},
                   {"crimp_wall_time", crimp_wall_}};
  if (integ_->energy_audit_on())  // the audit since the run (or its restart) started
    for (const auto& [name, value] : integ_->energy_audit().attributes()) numbers[name] = value;
  writer_->finish(numbers,
                  {{"scene", s_.scene_text},
                   {"scene_kind", "deployment"},
                   {"stent_file", s_.stent_file},
                   {"artery_file", s_.artery_file},
                   {"sdf_file", s_.sdf_file},
                   {"crimp_file", crimp_file_},
                   {"builds", control_->builds()}});
  std::remove(control_->checkpoint().c_str());
  if (progress_) {
    char buf[400];
    int n = std::snprintf(buf, sizeof buf, "done: %ld steps (%ld rejected), t = %.4g s, max kinetic/strain %.3g",
                          integ_->steps(), integ_->rejected_steps(), state_.time, writer_->max_kinetic_strain_ratio());
    if (!relaxed_at_end && n > 0 && n < static_cast<int>(sizeof buf))
      std::snprintf(buf + n, sizeof buf - n,
                    "; not relaxed: final kinetic/strain %.3g >= %.3g (relax_real_kinetic_ratio %.3g x mass scaling %.3g) "
                    "at relax_max_s = %.4g s",
                    final_ratio, s_.relax_kinetic_ratio(), s_.relax_real_kinetic_ratio, s_.mass_scaling,
                    s_.relax_max);
    progress_->done(buf);
  }
  return kExitOk;
}

}  // namespace

int Deployment::run_guarded() {
  try {
    return run();
  } catch (const InstabilityError& e) {
    if (!control_ || !integ_) throw;  // before the first step: nothing to checkpoint
    std::ostringstream os;
    os << e.what() << " [phase " << kPhaseNames[phase_];
    if (phase_ == 2) os << ", deployment " << deployment_percent(catheter_->tip(state_.time)) << " %";
    os << ", step " << integ_->steps() << "]";
    // The integrator never accepts a non-finite step, so state_ is the last accepted one.
    try {
      save_checkpoint();
      os << "; last accepted state (t = " << state_.time << " s) checkpointed to " << control_->checkpoint();
    } catch (const std::exception& ce) {
      os << "; the checkpoint could not be written: " << ce.what();
    }
    os << "; no result written";
    throw InstabilityError(os.str());
  }
}

int run_deployment(const DeploySettings& s, const RunOptions& opt) {
  Deployment d(s, opt);
  return d.run_guarded();
}

}  // namespace braid
