#include "sim/bench_scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>

#include "core/rod_builder.h"
#include "core/wall.h"
#include "core/wall_contact.h"
#include "io/config.h"
#include "io/h5.h"
#include "io/stent_file.h"
#include "io/version.h"
#include "sim/checkpoint.h"
#include "sim/interval_means.h"
#include "sim/progress.h"
#include "sim/rod_scene.h"

namespace braid {

namespace {

constexpr Real kMm = 1e-3;
constexpr Real kPi = 3.14159265358979323846;


/// Diameter schedule of the test cylinder (header sketch), radii [m].  Each ramp is a C1
/// smoothstep 3u^2 - 2u^3: the wall starts and stops without a velocity jump (a jump makes
/// the mass-scaled stent bounce off the wall at first contact and at the reversal).
struct CylinderSchedule {
  Real r0 = 0, r_min = 0, r_end = 0;
  Real t_settle = 0, t_load = 0, t_hold = 0, t_unload = 0;  // phase end times [s]
  static Real ramp(Real u) { return u * u * (3 - 2 * u); }
  static Real ramp_rate(Real u) { return 6 * u * (1 - u); }
  Real radius(Real t) const {
    if (t <= t_settle) return r0;
    if (t <= t_load) return r0 + (r_min - r0) * ramp((t - t_settle) / (t_load - t_settle));
    if (t <= t_hold) return r_min;
    if (t <= t_unload) return r_min + (r_end - r_min) * ramp((t - t_hold) / (t_unload - t_hold));
    return r_end;
  }
  Real rate(Real t) const {
    if (t > t_settle && t < t_load)
      return (r_min - r0) * ramp_rate((t - t_settle) / (t_load - t_settle)) / (t_load - t_settle);
    if (t > t_hold && t < t_unload)
      return (r_end - r_min) * ramp_rate((t - t_hold) / (t_unload - t_hold)) / (t_unload - t_hold);
    return 0;
  }
};

/// The inside of a cylinder about the z axis with radius r(t); the wall material moves
/// radially at dr/dt.
class TestCylinder : public Wall {
 public:
  explicit TestCylinder(const CylinderSchedule& s) : s_(s) {}
  bool sample(const Vec3& x, Real t, WallSample& out) const override {
    // sqrt, not hypot (4 % of a radial-force step): node coordinates in metres cannot
    // overflow the squares
    const Real rho = std::sqrt(x.x() * x.x() + x.y() * x.y());
    const Real inv = rho > 0 ? 1 / rho : 0;
    const Vec3 er = rho > 0 ? Vec3(x.x() * inv, x.y() * inv, 0) : Vec3::UnitX();
    out.distance = s_.radius(t) - rho;
    out.normal = -er;
    out.velocity = s_.rate(t) * er;
    return true;
  }

 private:
  CylinderSchedule s_;
};

struct Sample {
  Real time = 0, diameter = 0, force = 0, pressure = 0, length = 0, mean_diameter = 0;
  Real contact_length = 0, kinetic = 0, strain = 0, friction = 0, damping = 0, external = 0;
  int contacts = 0, phase = 0;  // 0 loading, 1 unloading
};

/// Linear interpolation of y at x over the samples of one phase (NaN outside the range).
Real interpolate(const std::vector<Sample>& rows, int phase, Real x, Real Sample::*y) {
  const Sample* prev = nullptr;
  for (const Sample& r : rows) {
    if (r.phase != phase) continue;
    if (prev && (prev->diameter - x) * (r.diameter - x) <= 0 && prev->diameter != r.diameter) {
      const Real u = (x - prev->diameter) / (r.diameter - prev->diameter);
      return prev->*y + u * (r.*y - prev->*y);
    }
    prev = &r;
  }
  return std::numeric_limits<Real>::quiet_NaN();
}

// A sample as a checkpoint row, and back: its real fields in this order, then the two
// integers.
constexpr Real Sample::*kSampleReals[] = {
    &Sample::time,           &Sample::diameter, &Sample::force,    &Sample::pressure,
    &Sample::length,         &Sample::mean_diameter, &Sample::contact_length, &Sample::kinetic,
    &Sample::strain,         &Sample::friction, &Sample::damping,  &Sample::external};
constexpr size_t kSampleReal = sizeof kSampleReals / sizeof kSampleReals[0];
constexpr size_t kSampleWidth = kSampleReal + 2;
std::vector<double> pack_sample(const Sample& r) {
  std::vector<double> v;
  v.reserve(kSampleWidth);
  for (Real Sample::*m : kSampleReals) v.push_back(r.*m);
  v.push_back(double(r.contacts));
  v.push_back(double(r.phase));
  return v;
}
Sample unpack_sample(const double* v) {
  Sample r;
  for (size_t k = 0; k < kSampleReal; ++k) r.*kSampleReals[k] = v[k];
  r.contacts = static_cast<int>(v[kSampleReal]);
  r.phase = static_cast<int>(v[kSampleReal + 1]);
  return r;
}

void read_wire_wire(const Config& c, bool& enabled, WireContactParams& wp) {
  const Config w = c.child("wire_wire");
  enabled = w.get_or<bool>("enabled", true);
  read_wire_contact_params(w, wp);
}

std::string file_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string stent_path(const Config& cfg, const std::string& override_path) {
  if (override_path.empty()) {
    const std::string p = cfg.path("stent");
    if (!std::ifstream(p)) cfg.fail("stent", "file not found: " + p);
    return p;
  }
  if (cfg.has("stent")) cfg.get<std::string>("stent");  // the command line wins
  if (!std::ifstream(override_path)) throw InputError("--stent: file not found: " + override_path);
  return override_path;
}

/// The root attributes both bench outputs carry: the stent's design and material (for
/// the theory), the run's cost and provenance.
void write_common_attrs(H5Writer& h5, const StentData& stent, Real mass_scaling, long steps, Real wall,
                        const std::string& scene_text, const char* kind, const std::string& stent_file,
                        const std::string& builds) {
  h5.attr("/", "n_wires", int64_t(stent.n_wires));
  h5.attr("/", "wire_diameter", stent.wire_diameter);
  h5.attr("/", "braid_angle", stent.braid_angle);
  h5.attr("/", "stent_outer_diameter", stent.outer_diameter);
  h5.attr("/", "stent_length", stent.length);
  h5.attr("/", "youngs_modulus", stent.youngs_modulus);
  h5.attr("/", "shear_modulus", stent.shear_modulus);
  h5.attr("/", "mass_scaling", mass_scaling);
  h5.attr("/", "steps", int64_t(steps));
  h5.attr("/", "wall_time", wall);
  h5.attr("/", "scene", scene_text);
  h5.attr("/", "scene_kind", kind);
  h5.attr("/", "stent_file", stent_file);
  h5.attr("/", "version", BRAID_VERSION);
  h5.attr("/", "commit", BRAID_GIT_COMMIT);
  h5.attr("/", "builds", builds);
}

/// The stent of a stent file as a rod model (axis z as in the file); `rho_max` = largest
/// node distance from the axis [m].
RodModel stent_model(const StentData& stent, Real mass_scaling, Real sphere_radius, Real stretch_inertia_factor,
                     RodState& state, Real& rho_max) {
  const BraidGeometry& g = stent.geometry;
  std::vector<WireInput> wires(g.wire_first_node.size());
  rho_max = 0;
  for (size_t w = 0; w < wires.size(); ++w) {
    WireInput& in = wires[w];
    in.hand = g.wire_hand[w];
    for (int i = g.wire_first_node[w]; i < g.wire_first_node[w] + g.wire_node_count[w]; ++i) {
      rho_max = std::max(rho_max, std::hypot(g.position[i].x(), g.position[i].y()));
      in.current.x.push_back(g.position[i]);
      in.current.R.push_back(g.triad[i]);
      in.reference.x.push_back(g.ref_position[i]);
      in.reference.R.push_back(g.ref_triad[i]);
    }
  }
  const Section sec = circular_section(stent.wire_diameter, stent.youngs_modulus, stent.shear_modulus, stent.density);
  MassOptions mass;
  mass.mass_scaling = mass_scaling;
  mass.sphere_radius = sphere_radius;
  mass.stretch_inertia_factor = stretch_inertia_factor;
  return rod_model({sec}, wires, mass, state);
}

std::string csv_path_for(const std::string& output) {
  const size_t dot = output.rfind('.'), slash = output.rfind('/');
  if (dot != std::string::npos && (slash == std::string::npos || dot > slash)) return output.substr(0, dot) + ".csv";
  return output + ".csv";
}

/// The keys both bench scenes share, into either settings struct (the struct's own
/// values are the defaults): the header (scene kind, stent), procedure, solver.
template <class S>
void read_bench_header(const Config& cfg, const char* kind, const std::string& stent_override, S& s) {
  s.scene_text = file_text(cfg.file());
  cfg.choice("scene", {kind});
  s.stent_file = stent_path(cfg, stent_override);
}

template <class S>
void read_bench_procedure(const Config& cfg, S& s) {
  const Config proc = cfg.child("procedure");
  s.settle_duration = proc.non_negative_or("settle_duration_s", s.settle_duration);
  s.load_duration = proc.positive("loading_duration_s");
  s.hold_duration = proc.non_negative_or("hold_duration_s", s.hold_duration);
  s.unload_duration = proc.positive("unloading_duration_s");
  s.samples_per_phase = proc.get_or<int>("samples_per_phase", s.samples_per_phase);
  if (s.samples_per_phase < 2 || s.samples_per_phase > 100000) proc.fail("samples_per_phase", "must be in [2, 100000]");
}

template <class S>
void read_bench_solver(const Config& cfg, S& s) {
  if (!cfg.has("solver")) return;
  const Config sol = cfg.child("solver");
  s.mass_scaling = sol.positive_or("mass_scaling", 1.0);
  s.sphere_radius = kMm * sol.non_negative_or("sphere_radius_mm", 0.0);
  s.stretch_inertia_factor = sol.non_negative_or("stretch_inertia_factor", 0.0);
  if (sol.has("integrator")) read_integrator_settings(sol.child("integrator"), s.integrator);
}

template <class S>
void read_bench_output(const Config& cfg, S& s) {
  if (!cfg.has("output")) return;
  const Config o = cfg.child("output");
  s.checkpoint_every_wall_s = o.positive_or("checkpoint_every_wall_s", s.checkpoint_every_wall_s);
  s.energy_audit = o.get_or<bool>("energy_audit", false);
}

/// The energy audit at the end of a bench run (output.energy_audit): a log line and the
/// root attributes energy_audit_<source>_residual / _work, as the deployment writes them.
void report_audit(const Integrator& integ, H5Writer& h5, bool quiet) {
  if (!integ.energy_audit_on()) return;
  const EnergyAudit a = integ.energy_audit();
  for (const auto& [name, value] : a.attributes()) h5.attr("/", name, value);
  if (!quiet) std::cerr << "braid-sim: energy audit (" << a.steps << " steps), " << a.describe() << "\n";
}

/// The march both bench scenes share, with checkpoints: through a list of sample times,
/// each followed by what the scene records there.  A checkpoint holds the integrator
/// (with every contact history), the index of the next sample time, the wall time so far
/// and what the scene adds through `save` (its per-step tallies, the samples and frames
/// so far); --restart rebuilds the scene from its inputs, loads the checkpoint (`load`
/// replays the frames into the new output) and continues where it was taken, bitwise as
/// an uninterrupted run at the same thread count.
class BenchRun {
 public:
  struct Target {
    Real time;                     ///< march to this time [s]
    std::function<void()> record;  ///< then take the sample or write the frame
  };
  BenchRun(const char* kind, Integrator& integ, const RodState& state, const RunOptions& opt,
           double checkpoint_every_wall_s)
      : kind_(kind), integ_(integ), state_(state), opt_(opt), control_(opt, checkpoint_every_wall_s) {}

  std::vector<Target> targets;
  std::function<void(Real)> after_step;           ///< after every accepted step (its size [s])
  std::function<void(H5Writer&)> save;            ///< the scene's part of a checkpoint
  std::function<void(const H5Reader&)> load;      ///< ... and back
  RunInputs inputs;                               ///< what the run reads (checked on restart)

  /// Catch SIGINT/SIGTERM; with --restart (or --resume and a checkpoint of these
  /// inputs), load the checkpoint.  Call once the scene, its targets and its output are
  /// set up.
  void start();
  /// March through the targets not reached yet; false if stopped by a signal or
  /// --stop-after-steps (checkpoint written, message printed).  An instability is
  /// rethrown with the step and a checkpoint of the last accepted state.
  bool march();
  /// The result is written: the checkpoint is no longer needed.
  void finish() const { std::remove(control_.checkpoint().c_str()); }
  double wall() const { return control_.wall(); }
  const std::string& builds() const { return control_.builds(); }

 private:
  bool pause();
  void save_checkpoint();
  std::string kind_;
  Integrator& integ_;
  const RodState& state_;
  const RunOptions& opt_;
  RunControl control_;
  size_t next_ = 0;  // targets recorded (checkpointed)
};

void BenchRun::save_checkpoint() {
  H5Writer w(control_.checkpoint(), "checkpoint");
  write_checkpoint_scene(w, kind_);
  write_checkpoint_inputs(w, inputs);
  write_checkpoint_builds(w, control_);
  std::vector<Real> st;
  integ_.save_state(st);
  w.write("/integrator", st);
  w.write("/run", std::vector<double>{double(next_), double(targets.size()), control_.wall()});
  if (save) save(w);
  w.finish();
  control_.checkpointed();
}

void BenchRun::start() {
  catch_stop_signals();
  if (!control_.resume_from_checkpoint(inputs)) return;
  control_.require_checkpoint();
  H5Reader r(control_.checkpoint());
  r.expect_kind("checkpoint");
  expect_checkpoint_scene(r, kind_);
  expect_checkpoint_inputs(r, inputs);
  control_.continue_builds(r);
  integ_.load_state(r.doubles("/integrator"));
  const std::vector<double> run = r.doubles("/run", std::vector<long>{3});
  if (run[1] != double(targets.size()) || !(run[0] >= 0 && run[0] <= run[1]))
    throw InputError(r.path() + ": checkpoint of a scene with " + std::to_string(long(run[1])) +
                     " sample times, this one has " + std::to_string(targets.size()) +
                     " (restart with the scene that wrote it)");
  next_ = static_cast<size_t>(run[0]);
  control_.wall_before = run[2];
  if (load) load(r);
  if (!opt_.quiet)
    std::cerr << "braid-sim: restarted from " << control_.checkpoint() << " at t = " << state_.time << " s\n";
}

// The radial-force sample reads the per-node wall forces of the last force evaluation,
// which a checkpoint does not hold; so pause() is only called where a step still follows
// before the next sample: after a restart that step recomputes them.
bool BenchRun::pause() {
  const std::string why = control_.stop_reason(integ_.steps());
  if (!why.empty()) {
    save_checkpoint();
    control_.report_stop(why, state_.time);
    return true;
  }
  if (control_.checkpoint_due()) save_checkpoint();
  return false;
}

bool BenchRun::march() {
  try {
    while (next_ < targets.size()) {
      const Real t_end = targets[next_].time;
      while (state_.time < t_end) {
        const Real h = integ_.step(t_end - state_.time);
        if (after_step) after_step(h);
        if (state_.time < t_end && pause()) return false;
      }
      targets[next_].record();
      ++next_;
      if (next_ < targets.size() && targets[next_].time > state_.time && pause()) return false;
    }
    return true;
  } catch (const InstabilityError& e) {
    std::ostringstream os;
    os << e.what() << " [before sample time " << next_ + 1 << " of " << targets.size() << ", step "
       << integ_.steps() << "]";
    // The integrator never accepts a non-finite step, so the state is the last accepted one.
    try {
      save_checkpoint();
      os << "; last accepted state (t = " << state_.time << " s) checkpointed to " << control_.checkpoint();
    } catch (const std::exception& ce) {
      os << "; the checkpoint could not be written: " << ce.what();
    }
    os << "; no result written";
    throw InstabilityError(os.str());
  }
}

/// Samples as the rows of an (n x width) checkpoint dataset, and back.
template <class T, class Pack>
void write_rows(H5Writer& w, const std::string& name, const std::vector<T>& rows, size_t width, Pack pack) {
  std::vector<double> v;
  for (const T& r : rows) {
    const std::vector<double> p = pack(r);
    v.insert(v.end(), p.begin(), p.end());
  }
  w.write(name, v, {rows.size(), width});
}

template <class T, class Unpack>
std::vector<T> read_rows(const H5Reader& r, const std::string& name, size_t width, Unpack unpack) {
  const std::vector<double> v = r.doubles(name, std::vector<long>{-1, long(width)});
  std::vector<T> rows;
  for (size_t k = 0; k + width <= v.size(); k += width) rows.push_back(unpack(&v[k]));
  return rows;
}

}  // namespace

RadialForceSettings read_radial_force_settings(const Config& cfg, const std::string& stent_override) {
  RadialForceSettings s;
  read_bench_header(cfg, "radial-force", stent_override, s);

  const Config cyl = cfg.child("cylinder");
  s.initial_diameter = kMm * cyl.non_negative_or("initial_diameter_mm", 0.0);
  s.minimum_diameter = kMm * cyl.positive("minimum_diameter_mm");
  s.final_diameter = kMm * cyl.non_negative_or("final_diameter_mm", 0.0);
  s.chronic_diameter = kMm * cyl.positive_or("chronic_diameter_mm", 4.0);
  if (s.initial_diameter > 0 && s.minimum_diameter >= s.initial_diameter)
    cyl.fail("minimum_diameter_mm", "must be smaller than initial_diameter_mm");
  if (s.final_diameter > 0 && s.final_diameter <= s.minimum_diameter)
    cyl.fail("final_diameter_mm", "must be larger than minimum_diameter_mm");

  read_bench_procedure(cfg, s);

  s.wall_contact.mu_stick = 0;  // frictionless unless set
  if (cfg.has("contact")) {
    const Config c = cfg.child("contact");
    if (c.has("wire_wire")) read_wire_wire(c, s.wire_wire, s.wire_contact);
    if (c.has("cylinder")) read_contact_params(c.child("cylinder"), s.wall_contact);
  }
  read_bench_solver(cfg, s);
  read_bench_output(cfg, s);
  cfg.check_unused();
  return s;
}

std::string describe(const RadialForceSettings& s) {
  std::ostringstream os;
  os << "radial-force scene (SI units)\n  stent " << s.stent_file << "\n"
     << "  cylinder: diameter " << (s.initial_diameter > 0 ? std::to_string(s.initial_diameter) : "envelope+1e-4")
     << " -> " << s.minimum_diameter << " -> "
     << (s.final_diameter > 0 ? std::to_string(s.final_diameter) : "initial") << " m; chronic outward force at "
     << s.chronic_diameter << " m\n"
     << "  procedure: settle " << s.settle_duration << " s, load " << s.load_duration << " s, hold "
     << s.hold_duration << " s, unload " << s.unload_duration << " s, " << s.samples_per_phase
     << " samples per phase\n"
     << "  wire-wire contact: " << (s.wire_wire ? "on" : "off") << ", mu_stick " << s.wire_contact.contact.mu_stick
     << ", e " << s.wire_contact.contact.restitution << "\n"
     << "  cylinder contact: mu_stick " << s.wall_contact.mu_stick << ", e " << s.wall_contact.restitution << "\n"
     << "  mass scaling " << s.mass_scaling << ", stretch inertia factor " << s.stretch_inertia_factor << ", "
     << describe_damping(s.integrator, s.mass_scaling) << ", tolerance " << s.integrator.tolerance << ", term velocity "
     << term_velocity_name(s.integrator.term_velocity) << "\n  checkpoint every " << s.checkpoint_every_wall_s << " s wall\n";
  return os.str();
}

int run_radial_force(const RadialForceSettings& s, const RunOptions& opt) {
  const bool quiet = opt.quiet;
  // 1. the stent, axis z as in the file
  const StentData stent = read_stent(s.stent_file);
  const Real rw = 0.5 * stent.wire_diameter;
  RodState state;
  Real rho_max = 0;
  const RodModel model = stent_model(stent, s.mass_scaling, s.sphere_radius, s.stretch_inertia_factor, state, rho_max);
  const int n = model.num_nodes();

  // 2. the cylinder: starts clear of the stent (no initial impulse)
  CylinderSchedule sched;
  sched.r0 = std::max(0.5 * s.initial_diameter, rho_max + rw + 0.05e-3);
  sched.r_min = 0.5 * s.minimum_diameter;
  sched.r_end = s.final_diameter > 0 ? 0.5 * s.final_diameter : sched.r0;
  if (sched.r_min >= sched.r0)
    throw InputError("cylinder.minimum_diameter_mm: must be below the stent's outer envelope " +
                     std::to_string(2e3 * sched.r0) + " mm");
  if (sched.r_min <= 2 * rw) throw InputError("cylinder.minimum_diameter_mm: smaller than two wire diameters");
  sched.t_settle = s.settle_duration;
  sched.t_load = sched.t_settle + s.load_duration;
  sched.t_hold = sched.t_load + s.hold_duration;
  sched.t_unload = sched.t_hold + s.unload_duration;

  // 3. force terms and integrator
  Integrator integ(model, state, s.integrator.for_mass_scaling(s.mass_scaling));
  std::unique_ptr<WireContact> wire;
  if (s.wire_wire) {
    wire = std::make_unique<WireContact>(model, s.wire_contact);
    integ.add_term(wire.get(), "wire-wire");
  }
  WallContact walls(model);
  walls.add_wall(std::make_shared<TestCylinder>(sched), s.wall_contact, "cylinder");
  integ.add_term(&walls, "cylinder");
  integ.set_energy_audit(s.energy_audit);
  integ.initialize();
  if (!quiet)
    std::cerr << describe(s) << "  model: " << model.wires.size() << " wires, " << n << " nodes; cylinder "
              << 2e3 * sched.r0 << " -> " << 2e3 * sched.r_min << " -> " << 2e3 * sched.r_end
              << " mm; element stability bound " << integ.stable_dt() << " s\n";

  // 4. march, sampling at equally spaced diameters of the load and unload phases
  Progress progress(2.0, quiet);
  BenchRun run("radial-force", integ, state, opt, s.checkpoint_every_wall_s);
  run.inputs.add_text("scene", s.scene_text);
  run.inputs.add_file("stent", s.stent_file);
  H5Writer h5(opt.output, "bench");
  struct Frame {
    std::string label;
    std::vector<double> x;
    Real time, diameter;
  };
  std::vector<Frame> frames;
  auto put_frame = [&](Frame f) {
    h5.write("/frames/" + f.label + "/position", f.x, {size_t(n), 3});
    h5.attr("/frames/" + f.label, "time", f.time);
    h5.attr("/frames/" + f.label, "diameter", f.diameter);
    frames.push_back(std::move(f));
  };
  auto frame = [&](const std::string& label) {
    Frame f{label, {}, state.time, 2 * sched.radius(state.time)};
    for (const Vec3& p : state.x) f.x.insert(f.x.end(), {p.x(), p.y(), p.z()});
    put_frame(std::move(f));
  };
  // The wall force is averaged over the interval since the previous sample.
  IntervalMeans<1> wall_force(state.time);
  run.after_step = [&](Real h) {
    wall_force.add(0, h, walls.total_normal_force(0));
    if (!state.x[0].allFinite())
      throw InstabilityError("node 0 position is not finite at t = " + std::to_string(state.time) + " s");
    char buf[160];
    std::snprintf(buf, sizeof buf, "t %.4g s | D %.4g mm | dt %.3g s | steps %ld", state.time,
                  2e3 * sched.radius(state.time), integ.next_dt(), integ.steps());
    progress.update(state.time / sched.t_unload, buf);
  };
  auto measure = [&](int phase) {
    Sample r;
    r.time = state.time;
    r.phase = phase;
    r.diameter = 2 * sched.radius(state.time);
    const std::vector<Real>& fn = walls.normal_forces(0);
    r.force = wall_force.elapsed(state.time) ? wall_force.mean(0, state.time) : walls.total_normal_force(0);
    wall_force.restart(state.time);
    Real zlo = 1e9, zhi = -1e9, clo = 1e9, chi = -1e9, rho = 0;
    for (int i = 0; i < n; ++i) {
      const Vec3& x = state.x[i];
      zlo = std::min(zlo, x.z());
      zhi = std::max(zhi, x.z());
      rho += std::hypot(x.x(), x.y()) / n;
      if (fn[i] > 0) {
        ++r.contacts;
        clo = std::min(clo, x.z());
        chi = std::max(chi, x.z());
      }
    }
    r.length = zhi - zlo;
    r.mean_diameter = 2 * rho;
    r.contact_length = r.contacts > 0 ? chi - clo : 0;
    // Over the stent length, not the contact band: with discrete node contacts the band is
    // ill-defined (a single ring of contacts has extent ~0); contact_length is recorded.
    r.pressure = r.force / (kPi * r.diameter * r.length);
    const EnergyTally e = integ.energies();
    r.kinetic = e.kinetic;
    r.strain = e.strain();
    r.friction = e.friction_dissipated;
    r.damping = e.damping_dissipated + e.contact_damping_dissipated;
    r.external = e.external_work;
    if (!std::isfinite(r.force) || !std::isfinite(r.strain))
      throw InstabilityError("force or energy is not finite at t = " + std::to_string(state.time) + " s");
    return r;
  };

  Sample settled;
  std::vector<Sample> rows;
  const int m = s.samples_per_phase;
  // time at which a smoothstep ramp has covered the fraction f (Newton on 3u^2 - 2u^3 = f)
  auto ramp_time = [](Real f) {
    Real u = f;
    for (int it = 0; it < 60; ++it) {
      const Real d = CylinderSchedule::ramp_rate(u);
      if (d <= 0) break;
      u = std::clamp(u - (CylinderSchedule::ramp(u) - f) / d, Real(0), Real(1));
    }
    return u;
  };
  run.targets.push_back({state.time, [&] { frame("initial"); }});
  run.targets.push_back({sched.t_settle, [&] {
                           settled = measure(0);
                           frame("settled");
                         }});
  for (int k = 0; k < m; ++k)
    run.targets.push_back({sched.t_settle + (sched.t_load - sched.t_settle) * ramp_time(Real(k) / (m - 1)),
                           [&] { rows.push_back(measure(0)); }});
  run.targets.push_back({sched.t_hold, [&] { frame("minimum"); }});
  for (int k = 0; k < m; ++k)
    run.targets.push_back({sched.t_hold + (sched.t_unload - sched.t_hold) * ramp_time(Real(k) / (m - 1)),
                           [&] { rows.push_back(measure(1)); }});
  run.targets.push_back({run.targets.back().time, [&] { frame("final"); }});

  run.save = [&](H5Writer& w) {
    w.write("/scene/tallies", wall_force.save());
    write_rows(w, "/scene/settled", std::vector<Sample>{settled}, kSampleWidth, pack_sample);
    write_rows(w, "/scene/samples", rows, kSampleWidth, pack_sample);
    for (size_t k = 0; k < frames.size(); ++k) {
      const std::string g = "/frames/" + std::to_string(k);
      w.write(g + "/position", frames[k].x, {size_t(n), 3});
      w.attr(g, "label", frames[k].label);
      w.attr(g, "time", frames[k].time);
      w.attr(g, "diameter", frames[k].diameter);
    }
  };
  run.load = [&](const H5Reader& r) {
    wall_force.load(r.doubles("/scene/tallies", std::vector<long>{2}), r.path() + ": /scene/tallies");
    const std::vector<Sample> one = read_rows<Sample>(r, "/scene/settled", kSampleWidth, unpack_sample);
    if (one.size() != 1) throw InputError(r.path() + ": dataset /scene/settled must hold one sample");
    settled = one[0];
    rows = read_rows<Sample>(r, "/scene/samples", kSampleWidth, unpack_sample);
    for (size_t k = 0; r.has("/frames/" + std::to_string(k)); ++k) {
      const std::string g = "/frames/" + std::to_string(k);
      put_frame({r.attr_string(g, "label"), r.doubles(g + "/position", std::vector<long>{n, 3}),
                 r.attr_double(g, "time"), r.attr_double(g, "diameter")});
    }
  };
  run.start();
  if (!run.march()) return kExitRuntime;

  // 5. derived numbers, then write the HDF5 and the CSV
  // quasi-static check over the samples that carry load (strain > 1 % of its peak)
  Real max_ratio = 0, peak_strain = 0;
  for (const Sample& r : rows) peak_strain = std::max(peak_strain, r.strain);
  for (const Sample& r : rows)
    if (r.strain > 0.01 * peak_strain) max_ratio = std::max(max_ratio, r.kinetic / r.strain);
  const Real cof = interpolate(rows, 1, s.chronic_diameter, &Sample::force);
  const Real rrf = interpolate(rows, 0, s.chronic_diameter, &Sample::force);
  const Real cof_p = interpolate(rows, 1, s.chronic_diameter, &Sample::pressure);
  const Real rrf_p = interpolate(rows, 0, s.chronic_diameter, &Sample::pressure);
  auto column = [&](const char* name, Real Sample::*f) {
    std::vector<double> v;
    for (const Sample& r : rows) v.push_back(r.*f);
    h5.write(std::string("/") + name, v);
  };
  column("time", &Sample::time);
  column("diameter", &Sample::diameter);
  column("radial_force", &Sample::force);
  column("pressure", &Sample::pressure);
  column("length", &Sample::length);
  column("mean_diameter", &Sample::mean_diameter);
  column("contact_length", &Sample::contact_length);
  column("kinetic", &Sample::kinetic);
  column("strain", &Sample::strain);
  column("friction_dissipated", &Sample::friction);
  column("damping_dissipated", &Sample::damping);
  column("external_work", &Sample::external);
  std::vector<double> fs;
  std::vector<int64_t> contacts;
  std::vector<std::string> phase;
  for (const Sample& r : rows) {
    fs.push_back(1 - r.length / settled.length);
    contacts.push_back(r.contacts);
    phase.push_back(r.phase == 0 ? "loading" : "unloading");
  }
  h5.write("/foreshortening", fs);
  h5.write("/contacts", contacts);
  h5.write_strings("/phase", phase);
  h5.attr("/", "settled_length", settled.length);
  h5.attr("/", "settled_mean_diameter", settled.mean_diameter);
  h5.attr("/", "chronic_diameter", s.chronic_diameter);
  h5.attr("/", "chronic_outward_force", cof);
  h5.attr("/", "chronic_outward_pressure", cof_p);
  h5.attr("/", "radial_resistive_force", rrf);
  h5.attr("/", "radial_resistive_pressure", rrf_p);
  h5.attr("/", "max_kinetic_strain_ratio", max_ratio);
  write_common_attrs(h5, stent, s.mass_scaling, integ.steps(), run.wall(), s.scene_text, "radial-force",
                     s.stent_file, run.builds());
  report_audit(integ, h5, quiet);

  const std::string csv = s.csv_file.empty() ? csv_path_for(opt.output) : s.csv_file;
  {
    std::ofstream out(csv + ".part");
    out << "phase,time_s,diameter_mm,radial_force_N,pressure_Pa,length_mm,foreshortening,mean_diameter_mm,"
           "contact_length_mm,contacts,kinetic_J,strain_J,friction_dissipated_J\n";
    char line[400];
    for (size_t k = 0; k < rows.size(); ++k) {
      const Sample& r = rows[k];
      std::snprintf(line, sizeof line, "%s,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%d,%.9g,%.9g,%.9g\n",
                    phase[k].c_str(), r.time, 1e3 * r.diameter, r.force, r.pressure, 1e3 * r.length, fs[k],
                    1e3 * r.mean_diameter, 1e3 * r.contact_length, r.contacts, r.kinetic, r.strain, r.friction);
      out << line;
    }
    if (!out) throw RuntimeError(csv + ": cannot write");
  }
  h5.finish();
  if (std::rename((csv + ".part").c_str(), csv.c_str()) != 0) throw RuntimeError(csv + ": cannot rename");
  run.finish();

  char buf[320];
  std::snprintf(buf, sizeof buf,
                "done: %ld steps, settled length %.4g mm; at D = %.3g mm: loading %.4g N, unloading (COF) %.4g N "
                "(%.4g Pa); max kinetic/strain %.3g",
                integ.steps(), 1e3 * settled.length, 1e3 * s.chronic_diameter, rrf, cof, cof_p, max_ratio);
  progress.done(buf);
  if (max_ratio > 0.05 && !quiet)
    std::cerr << "braid-sim: warning: kinetic/strain energy ratio reached " << max_ratio
              << ": not quasi-static; slow the cylinder or raise the damping\n";
  return kExitOk;
}

// ------------------------------------------------------------------ flexural rigidity

namespace {

/// Clamps: the end nodes rotate rigidly about y through their end centre (sign -1
/// proximal, +1 distal) by sign * phi(t).
class EndRotation : public Kinematics {
 public:
  EndRotation(std::vector<int> nodes, std::vector<int> sign, std::vector<Vec3> centre, const RodState& s0,
              std::function<Real(Real)> phi, std::function<Real(Real)> rate)
      : nodes_(std::move(nodes)), sign_(std::move(sign)), c_(std::move(centre)), phi_(std::move(phi)),
        rate_(std::move(rate)) {
    for (int i : nodes_) {
      x0_.push_back(s0.x[i]);
      q0_.push_back(s0.q[i]);
    }
  }
  const std::vector<int>& translated_nodes() const override { return nodes_; }
  const std::vector<int>& rotated_nodes() const override { return nodes_; }
  void apply(Real t, RodState& s) const override {
    const Real phi = phi_(t), w = rate_(t);
    for (size_t k = 0; k < nodes_.size(); ++k) {
      const int i = nodes_[k];
      const Quat r(Eigen::AngleAxis<Real>(sign_[k] * phi, Vec3::UnitY()));
      s.x[i] = c_[k] + r * (x0_[k] - c_[k]);
      s.q[i] = (r * q0_[k]).normalized();
      const Vec3 omega = sign_[k] * w * Vec3::UnitY();
      s.w[i] = omega;
      s.v[i] = omega.cross(s.x[i] - c_[k]);
    }
  }

 private:
  std::vector<int> nodes_, sign_;
  std::vector<Vec3> c_, x0_;
  std::vector<Quat> q0_;
  std::function<Real(Real)> phi_, rate_;
};

}  // namespace

FlexuralSettings read_flexural_settings(const Config& cfg, const std::string& stent_override) {
  FlexuralSettings s;
  read_bench_header(cfg, "flexural-rigidity", stent_override, s);
  const Config b = cfg.child("bending");
  s.end_angle = kPi / 180 * b.in_range("end_angle_deg", 1e-6, 45.0);
  s.clamp_length = kMm * b.positive_or("clamp_length_mm", 0.5);
  read_bench_procedure(cfg, s);
  if (cfg.has("contact")) {
    const Config c = cfg.child("contact");
    if (c.has("wire_wire")) read_wire_wire(c, s.wire_wire, s.wire_contact);
  }
  read_bench_solver(cfg, s);
  read_bench_output(cfg, s);
  cfg.check_unused();
  return s;
}

int run_flexural(const FlexuralSettings& s, const RunOptions& opt) {
  const bool quiet = opt.quiet;
  // 1. the stent and its clamps
  const StentData stent = read_stent(s.stent_file);
  RodState state;
  Real rho_max = 0;
  const RodModel model = stent_model(stent, s.mass_scaling, s.sphere_radius, s.stretch_inertia_factor, state, rho_max);
  const int n = model.num_nodes();
  Real zlo = 1e9, zhi = -1e9;
  for (const Vec3& x : state.x) {
    zlo = std::min(zlo, x.z());
    zhi = std::max(zhi, x.z());
  }
  const Vec3 c_prox(0, 0, zlo + 0.5 * s.clamp_length), c_dist(0, 0, zhi - 0.5 * s.clamp_length);
  const Real L0 = c_dist.z() - c_prox.z();
  std::vector<int> nodes, sign;
  std::vector<Vec3> centre;
  for (int i = 0; i < n; ++i) {
    if (state.x[i].z() <= zlo + s.clamp_length) {
      nodes.push_back(i);
      sign.push_back(-1);
      centre.push_back(c_prox);
    } else if (state.x[i].z() >= zhi - s.clamp_length) {
      nodes.push_back(i);
      sign.push_back(+1);
      centre.push_back(c_dist);
    }
  }
  if (L0 <= 0 || nodes.empty()) throw InputError("bending.clamp_length_mm: clamps cover the whole stent or nothing");
  const Real t1 = s.settle_duration, t2 = t1 + s.load_duration, t3 = t2 + s.hold_duration,
             t4 = t3 + s.unload_duration;
  auto ramp = [](Real u) { return u * u * (3 - 2 * u); };
  auto phi = [=](Real t) {
    if (t <= t1) return Real(0);
    if (t <= t2) return s.end_angle * ramp((t - t1) / (t2 - t1));
    if (t <= t3) return s.end_angle;
    if (t <= t4) return s.end_angle * (1 - ramp((t - t3) / (t4 - t3)));
    return Real(0);
  };
  auto rate = [=](Real t) {
    if (t > t1 && t < t2) { const Real u = (t - t1) / (t2 - t1); return s.end_angle * 6 * u * (1 - u) / (t2 - t1); }
    if (t > t3 && t < t4) { const Real u = (t - t3) / (t4 - t3); return -s.end_angle * 6 * u * (1 - u) / (t4 - t3); }
    return Real(0);
  };
  EndRotation clamps(nodes, sign, centre, state, phi, rate);

  // 2. integrator (wire-wire contact only)
  Integrator integ(model, state, s.integrator.for_mass_scaling(s.mass_scaling));
  std::unique_ptr<WireContact> wire;
  if (s.wire_wire) {
    wire = std::make_unique<WireContact>(model, s.wire_contact);
    integ.add_term(wire.get(), "wire-wire");
  }
  integ.set_kinematics(&clamps);
  integ.set_energy_audit(s.energy_audit);
  integ.initialize();
  if (!quiet)
    std::cerr << "flexural-rigidity scene (SI units)\n  stent " << s.stent_file << "\n  end angle " << s.end_angle
              << " rad, clamp length " << s.clamp_length << " m, " << nodes.size() << " clamped nodes, L0 " << L0
              << " m\n  mass scaling " << s.mass_scaling << ", stretch inertia factor " << s.stretch_inertia_factor
              << ", " << describe_damping(s.integrator, s.mass_scaling) << "; checkpoint every "
              << s.checkpoint_every_wall_s << " s wall\n";

  // 3. march and sample at equally spaced angles
  Progress progress(2.0, quiet);
  BenchRun run("flexural-rigidity", integ, state, opt, s.checkpoint_every_wall_s);
  run.inputs.add_text("scene", s.scene_text);
  run.inputs.add_file("stent", s.stent_file);
  H5Writer h5(opt.output, "bench");
  // End moments averaged over the interval since the previous sample (0 proximal, 1 distal).
  IntervalMeans<2> end_moments(state.time);
  auto moment = [&](int which) {  // y-moment of the clamp reactions about the end centre
    const NodalForces& f = integ.forces();
    Real m = 0;
    for (size_t k = 0; k < nodes.size(); ++k) {
      if (sign[k] != which) continue;
      const int i = nodes[k];
      m -= ((state.x[i] - centre[k]).cross(f.f[i]) + f.m[i]).y();
    }
    return m;
  };
  run.after_step = [&](Real h) {
    end_moments.add(0, h, moment(-1));
    end_moments.add(1, h, moment(+1));
    char buf[120];
    std::snprintf(buf, sizeof buf, "t %.4g s | phi %.4g rad | steps %ld", state.time, phi(state.time), integ.steps());
    progress.update(state.time / t4, buf);
  };
  auto ramp_inverse = [&](Real fr) {
    Real u = fr;
    for (int it = 0; it < 60; ++it) {
      const Real d = 6 * u * (1 - u);
      if (d <= 0) break;
      u = std::clamp(u - (ramp(u) - fr) / d, Real(0), Real(1));
    }
    return u;
  };
  std::vector<double> time, angle, curvature, m_prox, m_dist, m_mean, kinetic, strain;
  std::vector<std::string> phase;
  auto sample = [&](const char* ph) {
    const EnergyTally e = integ.energies();
    const bool have_interval = end_moments.elapsed(state.time);
    const Real a = phi(state.time), mp = have_interval ? end_moments.mean(0, state.time) : moment(-1),
               md = have_interval ? end_moments.mean(1, state.time) : moment(+1);
    end_moments.restart(state.time);
    time.push_back(state.time);
    angle.push_back(a);
    curvature.push_back(2 * a / L0);
    m_prox.push_back(mp);
    m_dist.push_back(md);
    m_mean.push_back(0.5 * (md - mp));
    kinetic.push_back(e.kinetic);
    strain.push_back(e.strain());
    phase.push_back(ph);
    if (!std::isfinite(md) || !std::isfinite(e.strain())) throw InstabilityError("moment or energy is not finite");
  };
  const int m = s.samples_per_phase;
  run.targets.push_back({t1, [&] { end_moments.restart(state.time); }});
  for (int k = 0; k < m; ++k)
    run.targets.push_back({t1 + (t2 - t1) * ramp_inverse(Real(k) / (m - 1)), [&] { sample("loading"); }});
  for (int k = 0; k < m; ++k)
    run.targets.push_back({t3 + (t4 - t3) * ramp_inverse(Real(k) / (m - 1)), [&] { sample("unloading"); }});
  // the samples so far, in the checkpoint under their output names
  const std::vector<std::pair<const char*, std::vector<double>*>> columns = {
      {"time", &time}, {"end_angle", &angle}, {"curvature", &curvature}, {"moment_proximal", &m_prox},
      {"moment_distal", &m_dist}, {"moment", &m_mean}, {"kinetic", &kinetic}, {"strain", &strain}};
  run.save = [&](H5Writer& w) {
    w.write("/scene/tallies", end_moments.save());
    for (const auto& c : columns) w.write(std::string("/scene/") + c.first, *c.second);
    w.write_strings("/scene/phase", phase);
  };
  run.load = [&](const H5Reader& r) {
    end_moments.load(r.doubles("/scene/tallies", std::vector<long>{3}), r.path() + ": /scene/tallies");
    phase = r.strings("/scene/phase");
    for (const auto& c : columns)
      *c.second = r.doubles(std::string("/scene/") + c.first, std::vector<long>{long(phase.size())});
  };
  run.start();
  if (!run.march()) return kExitRuntime;
  // flexural rigidity: secant at the largest angle, and the least-squares slope through 0
  // of the loading samples
  Real sxx = 0, sxy = 0;
  for (int k = 0; k < m; ++k) {
    sxx += curvature[k] * curvature[k];
    sxy += curvature[k] * m_mean[k];
  }
  const Real ei_fit = sxx > 0 ? sxy / sxx : 0;
  const Real ei_secant = curvature[m - 1] > 0 ? m_mean[m - 1] / curvature[m - 1] : 0;

  // 4. write
  h5.write("/time", time);
  h5.write("/end_angle", angle);
  h5.write("/curvature", curvature);
  h5.write("/moment", m_mean);
  h5.write("/moment_proximal", m_prox);
  h5.write("/moment_distal", m_dist);
  h5.write("/kinetic", kinetic);
  h5.write("/strain", strain);
  h5.write_strings("/phase", phase);
  h5.attr("/", "flexural_rigidity", ei_fit);
  h5.attr("/", "flexural_rigidity_secant", ei_secant);
  h5.attr("/", "clamp_distance", L0);
  write_common_attrs(h5, stent, s.mass_scaling, integ.steps(), run.wall(), s.scene_text,
                     "flexural-rigidity", s.stent_file, run.builds());
  report_audit(integ, h5, quiet);
  h5.finish();
  run.finish();
  char buf[200];
  std::snprintf(buf, sizeof buf, "done: %ld steps; flexural rigidity %.4g N m^2 (fit), %.4g N m^2 (secant at %.3g 1/m)",
                integ.steps(), ei_fit, ei_secant, curvature[m - 1]);
  progress.done(buf);
  return kExitOk;
}

}  // namespace braid
