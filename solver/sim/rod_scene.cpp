#include "sim/rod_scene.h"

#include "core/contact_law.h"
#include "core/wire_contact.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/rod_builder.h"
#include "io/config.h"
#include "sim/progress.h"
#include "sim/sim_writer.h"

namespace braid {
namespace {

constexpr Real kMm = 1e-3;
constexpr Real kDeg = M_PI / 180;

Vec3 vec3(const Config& c, const std::string& key, Real scale = 1) {
  const auto v = c.numbers(key, 3);
  return scale * Vec3(v[0], v[1], v[2]);
}
Vec3 vec3_or(const Config& c, const std::string& key, const Vec3& fallback, Real scale = 1) {
  return c.has(key) ? vec3(c, key, scale) : fallback;
}
Vec3 unit(const Config& c, const std::string& key, const Vec3& fallback) {
  const Vec3 v = vec3_or(c, key, fallback);
  if (!(v.norm() > 0)) c.fail(key, "must be a non-zero vector");
  return v.normalized();
}

// One wire shape: `shape` and its keys (see docs/model_rods.md).
WireShape read_shape(const Config& c, int elements) {
  const std::string shape = c.choice("shape", {"straight", "arc", "helix", "polyline"});
  if (shape == "straight")
    return straight_wire(vec3_or(c, "start_mm", Vec3::Zero(), kMm), unit(c, "direction", Vec3::UnitX()),
                         kMm * c.positive("length_mm"), elements, unit(c, "normal", Vec3::UnitY()));
  if (shape == "arc") {
    const Vec3 axis = unit(c, "axis", Vec3::UnitZ());
    const Vec3 start = unit(c, "start_direction", Vec3::UnitX());
    if (std::abs(axis.dot(start)) > 1 - 1e-9) c.fail("start_direction", "must not be parallel to axis");
    return arc_wire(vec3_or(c, "center_mm", Vec3::Zero(), kMm), axis, start, kMm * c.positive("radius_mm"),
                    kDeg * c.get<double>("angle_deg"), elements);
  }
  if (shape == "helix")
    return helix_wire(vec3_or(c, "origin_mm", Vec3::Zero(), kMm), kMm * c.positive("radius_mm"),
                      kMm * c.get<double>("pitch_mm"), c.positive("turns"), elements,
                      kDeg * c.get_or<double>("phase_deg", 0.0));
  const auto p = c.numbers("points_mm");
  if (p.size() % 3 != 0 || p.size() < 6)
    c.fail("points_mm", "expected a flat list x0, y0, z0, x1, y1, z1, ... of at least 2 points");
  std::vector<Vec3> pts;
  for (size_t i = 0; i < p.size(); i += 3) pts.push_back(kMm * Vec3(p[i], p[i + 1], p[i + 2]));
  for (size_t i = 1; i < pts.size(); ++i)
    if (!((pts[i] - pts[i - 1]).norm() > 0)) c.fail("points_mm", "coincident consecutive points");
  return polyline_wire(pts, unit(c, "normal", Vec3::UnitY()));
}

Section read_section(const Config& rod) {
  const bool m = rod.has("material"), s = rod.has("section");
  if (m == s) rod.fail("", "give exactly one of 'material' (E, G, rho, diameter) or 'section' (constants)");
  if (m) {
    const Config c = rod.child("material");
    return circular_section(kMm * c.positive("diameter_mm"), 1e9 * c.positive("youngs_modulus_GPa"),
                            1e9 * c.positive("shear_modulus_GPa"), c.positive("density_kg_m3"));
  }
  const Config c = rod.child("section");
  Section sec;
  sec.EA = c.positive("EA_N");
  sec.GJ = 1e-6 * c.positive("GJ_Nmm2");
  sec.EI = 1e-6 * c.positive("EI_Nmm2");
  sec.rho_A = c.positive("mass_per_length_kg_m");
  sec.radius = kMm * c.positive("radius_mm");
  return sec;
}

Ramp read_ramp(const Config& c) {
  Ramp r;
  if (c.has("ramp_s")) {
    const auto v = c.numbers("ramp_s", 2);
    if (!(v[0] >= 0) || !(v[1] >= v[0])) c.fail("ramp_s", "expected [t0, t1] with 0 <= t0 <= t1");
    r.t0 = v[0];
    r.t1 = v[1];
  }
  return r;
}


}  // namespace

void read_contact_params(const Config& c, ContactParams& p) {
  p.mu_stick = c.non_negative_or("mu_stick", p.mu_stick);
  p.slip_ratio = c.in_range_or("slip_ratio", 0.0, 1.0, p.slip_ratio);
  p.restitution = c.in_range_or("restitution", 1e-6, 1.0, p.restitution);
  p.stiffness_fraction = c.positive_or("stiffness_fraction", p.stiffness_fraction);
  p.k_n = c.positive_or("stiffness_N_per_m", 0.0);
  p.tangential_stiffness_ratio = c.non_negative_or("tangential_stiffness_ratio", p.tangential_stiffness_ratio);
  p.tangential_damping_ratio = c.non_negative_or("tangential_damping_ratio", p.tangential_damping_ratio);
  p.eps_t = c.positive_or("eps_t_m_per_s", p.eps_t);
  try {
    p.validate();
  } catch (const InputError& e) {
    c.fail("", e.what());
  }
}

const char* term_velocity_name(IntegratorSettings::TermVelocity v) {
  return v == IntegratorSettings::TermVelocity::kMidpoint ? "midpoint" : "predictor";
}

void read_integrator_settings(const Config& c, IntegratorSettings& s) {
  s.mode = c.choice_or("mode", {"adaptive", "fixed"}, "adaptive") == "fixed" ? IntegratorSettings::Mode::kFixed
                                                                           : IntegratorSettings::Mode::kAdaptive;
  s.dt = c.positive_or("dt_s", s.dt);
  s.dt_min = c.positive_or("dt_min_s", s.dt_min);
  s.dt_max = c.positive_or("dt_max_s", s.dt_max);
  s.tolerance = c.positive_or("tolerance", s.tolerance);
  s.safety = c.in_range_or("safety", 0.1, 1.0, s.safety);
  s.growth_max = c.in_range_or("growth_max", 1.0, 10.0, s.growth_max);
  s.stability_factor = c.in_range_or("stability_factor", 0.01, 10.0, s.stability_factor);
  s.psi = c.non_negative_or("psi_per_s", s.psi);
  s.damping_mass = read_damping_mass(c, "damping_mass", s.damping_mass);
  s.allow_unstable = c.get_or<bool>("allow_unstable", false);
  s.term_velocity = c.choice_or("term_velocity", {"predictor", "midpoint"}, term_velocity_name(s.term_velocity)) ==
                            "midpoint"
                        ? IntegratorSettings::TermVelocity::kMidpoint
                        : IntegratorSettings::TermVelocity::kPredictor;
  if (s.dt_min > s.dt_max) c.fail("dt_min_s", "must not exceed dt_max_s");
}

std::string describe_damping(const IntegratorSettings& s, Real mass_scaling) {
  std::ostringstream os;
  os << "psi " << s.psi << " 1/s";
  if (s.damping_mass == IntegratorSettings::DampingMass::kScaled) {
    os << " on the " << (mass_scaling != 1 ? "scaled " : "") << "masses";
  } else {
    os << (s.damping_mass == IntegratorSettings::DampingMass::kReal ? " on the real masses"
                                                                     : " as the real masses' modal damping ratios")
       << " (" << s.psi_for(mass_scaling) << " 1/s on the masses scaled by " << mass_scaling << ")";
  }
  return os.str();
}

IntegratorSettings::DampingMass read_damping_mass(const Config& c, const std::string& key,
                                                  IntegratorSettings::DampingMass fallback) {
  using DM = IntegratorSettings::DampingMass;
  const std::string name = c.choice_or(key, {"scaled", "real", "modal"}, damping_mass_name(fallback));
  for (DM d : {DM::kScaled, DM::kReal, DM::kModal})
    if (name == damping_mass_name(d)) return d;
  return fallback;  // not reached: choice_or accepts only the three names
}

const char* damping_mass_name(IntegratorSettings::DampingMass d) {
  switch (d) {
    case IntegratorSettings::DampingMass::kReal: return "real";
    case IntegratorSettings::DampingMass::kModal: return "modal";
    default: return "scaled";
  }
}

int RodScene::node_index(int rod, int node) const {
  if (rod < 0 || rod >= static_cast<int>(model.wires.size())) return -1;
  const Wire& w = model.wires[rod];
  const int k = node < 0 ? w.node_count + node : node;
  if (k < 0 || k >= w.node_count) return -1;
  return w.first_node + k;
}

void read_wire_contact_params(const Config& c, WireContactParams& p) {
  read_contact_params(c, p.contact);
  p.skin = kMm * c.non_negative_or("skin_mm", 0.0);
  if (c.has("inner_skin_mm")) {
    p.inner_skin = kMm * c.non_negative_or("inner_skin_mm", 0.0);
    if (p.skin > 0 && !(p.inner_skin < p.skin)) c.fail("inner_skin_mm", "must be < skin_mm (0 = off)");
    p.inner_skin_source = c.where("inner_skin_mm");
  }
  p.exclude_neighbours = c.get_or<int>("exclude_neighbours", p.exclude_neighbours);
  if (p.exclude_neighbours < 1) c.fail("exclude_neighbours", "must be >= 1");
  p.share_gradient = c.get_or<bool>("share_gradient", p.share_gradient);
}

RodScene read_rod_scene(const Config& cfg) {
  RodScene sc;
  if (cfg.choice("scene", {"rods"}) != "rods") cfg.fail("scene", "expected 'rods'");
  sc.title = cfg.get_or<std::string>("title", "");
  // 1. rods
  std::vector<Section> sections;
  std::vector<WireInput> wires;
  for (const Config& r : cfg.items("rods")) {
    const int n = r.get<int>("elements");
    if (n < 1 || n > 10000000) r.fail("elements", "must be between 1 and 1e7");
    WireInput w;
    w.current = read_shape(r, n);
    if (r.has("reference")) w.reference = read_shape(r.child("reference"), n);
    sections.push_back(read_section(r));
    w.section = static_cast<int>(sections.size()) - 1;
    wires.push_back(std::move(w));
  }
  if (wires.empty()) cfg.fail("rods", "needs at least one rod");
  if (cfg.has("mass")) {
    const Config m = cfg.child("mass");
    sc.mass.sphere_radius = kMm * m.non_negative_or("sphere_radius_mm", 0.0);
    sc.mass.mass_scaling = m.positive_or("scaling", 1.0);
    sc.mass.stretch_inertia_factor = m.non_negative_or("stretch_inertia_factor", 0.0);
  }
  sc.model = rod_model(sections, wires, sc.mass, sc.state);
  sc.initial = sc.state;
  auto node_of = [&](const Config& c) {
    const int rod = c.get_or<int>("rod", 0);
    const int k = sc.node_index(rod, c.get<int>("node"));
    if (k < 0) c.fail("node", "no such node (rod " + std::to_string(rod) + "; negative counts from the end)");
    return k;
  };
  // 2. supports (clamps, drivers)
  if (cfg.has("supports"))
    for (const Config& s : cfg.items("supports")) {
      NodeDriver d;
      d.node = node_of(s);
      const std::string fix = s.choice_or("fix", {"all", "translation", "rotation"}, "all");
      d.translation = fix != "rotation";
      d.rotation_fixed = fix != "translation";
      d.displacement = vec3_or(s, "displacement_mm", Vec3::Zero(), kMm);
      d.rotation = vec3_or(s, "rotation_deg", Vec3::Zero(), kDeg);
      if (!d.translation && d.displacement.norm() > 0) s.fail("displacement_mm", "needs fix: all or translation");
      if (!d.rotation_fixed && d.rotation.norm() > 0) s.fail("rotation_deg", "needs fix: all or rotation");
      d.ramp = read_ramp(s);
      for (const NodeDriver& o : sc.drivers)
        if (o.node == d.node) s.fail("node", "node already has a support");
      sc.drivers.push_back(d);
    }
  // 3. loads and gravity
  if (cfg.has("loads"))
    for (const Config& l : cfg.items("loads")) {
      NodalLoad ld;
      ld.node = node_of(l);
      ld.force = vec3_or(l, "force_N", Vec3::Zero());
      ld.moment = vec3_or(l, "moment_Nmm", Vec3::Zero(), kMm);
      ld.follower = l.get_or<bool>("follower", false);
      ld.ramp = read_ramp(l);
      sc.loads.push_back(ld);
    }
  sc.gravity = vec3_or(cfg, "gravity_m_s2", Vec3::Zero());
  // 4. integrator and run
  if (cfg.has("integrator")) read_integrator_settings(cfg.child("integrator"), sc.integrator);
  const Config run = cfg.child("run");
  sc.run = run.choice("type", {"dynamic", "relax"}) == "relax" ? RodScene::Run::kRelax : RodScene::Run::kDynamic;
  Real ramp_end = 0;
  for (const NodeDriver& d : sc.drivers) ramp_end = std::max(ramp_end, d.ramp.t1);
  for (const NodalLoad& l : sc.loads) ramp_end = std::max(ramp_end, l.ramp.t1);
  if (sc.run == RodScene::Run::kDynamic) {
    sc.duration = run.positive("duration_s");
  } else {
    sc.duration = run.non_negative_or("load_duration_s", ramp_end);
    if (sc.duration < ramp_end) run.fail("load_duration_s", "must cover the end of every ramp");
    sc.relax.force_tolerance = run.positive("force_tolerance_N");
    sc.relax.moment_tolerance = kMm * run.positive("moment_tolerance_Nmm");
    sc.relax.max_steps = static_cast<long>(run.positive_or("max_steps", 1e7));
    sc.relax.max_time = run.positive_or("max_time_s", std::numeric_limits<double>::infinity());
  }
  if (cfg.has("output")) {
    const Config o = cfg.child("output");
    sc.frames = o.get_or<int>("frames", 2);
    sc.history_every = o.get_or<int>("history_every", 100);
    if (sc.frames < 2) o.fail("frames", "must be >= 2 (initial and final)");
    if (sc.history_every < 1) o.fail("history_every", "must be >= 1");
  }
  cfg.check_unused();
  return sc;
}

std::string describe(const RodScene& sc) {
  std::ostringstream os;
  os.precision(4);
  os << "scene: rods" << (sc.title.empty() ? "" : " (" + sc.title + ")") << "\n";
  os << "  rods " << sc.model.wires.size() << ", nodes " << sc.model.num_nodes() << ", elements "
     << sc.model.num_elements() << "\n";
  for (size_t i = 0; i < sc.model.sections.size(); ++i) {
    const Section& s = sc.model.sections[i];
    os << "  section " << i << ": EA " << s.EA << " N, GJ " << s.GJ << " N m^2, EI " << s.EI
       << " N m^2, rho A " << s.rho_A << " kg/m, radius " << s.radius << " m\n";
  }
  Real mass = 0;
  for (Real m : sc.model.node_mass) mass += m;
  os << "  total mass " << mass << " kg (mass scaling " << sc.mass.mass_scaling << ", sphere radius "
     << (sc.mass.sphere_radius > 0 ? std::to_string(sc.mass.sphere_radius) + " m" : "= wire radius")
     << ", stretch inertia factor " << sc.mass.stretch_inertia_factor << ")\n";
  os << "  supports " << sc.drivers.size() << ", loads " << sc.loads.size() << ", gravity ["
     << sc.gravity.transpose() << "] m/s^2\n";
  const IntegratorSettings& s = sc.integrator;
  os << "  integrator " << (s.mode == IntegratorSettings::Mode::kFixed ? "fixed" : "adaptive") << ": dt "
     << s.dt << " s, dt_min " << s.dt_min << ", dt_max " << s.dt_max << ", tolerance " << s.tolerance
     << ", stability factor " << s.stability_factor << ", " << describe_damping(s, sc.mass.mass_scaling) << ", term velocity "
     << term_velocity_name(s.term_velocity) << "\n";
  if (sc.run == RodScene::Run::kDynamic)
    os << "  run dynamic for " << sc.duration << " s, " << sc.frames << " frames\n";
  else
    os << "  run relax: load phase " << sc.duration << " s, then to |f| <= " << sc.relax.force_tolerance
       << " N, |m| <= " << sc.relax.moment_tolerance << " N m (max " << sc.relax.max_steps << " steps)\n";
  return os.str();
}

RodRunResult run_rod_scene(RodScene& sc, SimWriter* writer, Progress* progress) {
  PrescribedMotion kin(sc.initial, sc.drivers);
  NodalLoads loads(sc.initial, sc.loads);
  Gravity gravity(sc.initial, sc.gravity);
  Integrator integ(sc.model, sc.state, sc.integrator.for_mass_scaling(sc.mass.mass_scaling));
  if (!sc.drivers.empty()) integ.set_kinematics(&kin);
  if (!sc.loads.empty()) integ.add_term(&loads);
  if (sc.gravity.norm() > 0) integ.add_term(&gravity);

  auto row = [&] {
    if (writer) writer->history({sc.state.time, -1, 0, integ.next_dt(), integ.energies(), integ.steps()});
  };
  auto frame = [&](const std::string& label) {
    if (writer) writer->frame(sc.state, integ.element_energies(), integ.steps(), -1, label);
  };
  auto label = [&] {
    char b[32];
    std::snprintf(b, sizeof b, "step_%06ld", integ.steps());
    return std::string(b);
  };
  // one accepted step with bookkeeping
  auto step = [&](Real limit) {
    integ.step(limit);
    if (integ.steps() % sc.history_every == 0) row();
  };

  integ.initialize();
  RodRunResult r;
  row();
  frame(label());
  const Real t_start = sc.state.time;
  const int nf = sc.run == RodScene::Run::kDynamic ? sc.frames : 2;
  // Dynamic run (or the loading phase of a relax run): frames evenly spaced in time.
  if (sc.duration > 0) {
    const int segments = sc.run == RodScene::Run::kDynamic ? nf - 1 : 1;
    for (int k = 1; k <= segments; ++k) {
      const Real t_end = t_start + sc.duration * k / segments;
      while (t_end - sc.state.time > 1e-12 * sc.duration) {
        step(t_end - sc.state.time);
        if (progress)
          progress->update((sc.state.time - t_start) / sc.duration,
                           "t = " + std::to_string(sc.state.time) + " s, dt = " + std::to_string(integ.next_dt()) +
                               " s, steps " + std::to_string(integ.steps()));
      }
      if (sc.run == RodScene::Run::kDynamic || k < segments) {
        row();
        frame(k == segments ? "final" : label());
      }
    }
  }
  if (sc.run == RodScene::Run::kRelax) {
    Real f0 = -1;
    long n = 0;
    for (;;) {
      integ.residual(r.force_residual, r.moment_residual);
      const Real ratio = std::max(r.force_residual / sc.relax.force_tolerance,
                                  r.moment_residual / sc.relax.moment_tolerance);
      if (f0 < 0) f0 = std::max(ratio, Real(1.0000001));
      if (ratio <= 1) break;
      if (n >= sc.relax.max_steps || sc.state.time - t_start >= sc.relax.max_time) {
        r.converged = false;
        break;
      }
      step(std::numeric_limits<Real>::infinity());
      ++n;
      if (progress)
        progress->update(std::clamp(std::log(f0 / ratio) / std::log(f0), 0.0, 1.0),
                         "residual " + std::to_string(ratio) + " x tolerance, steps " + std::to_string(integ.steps()));
    }
    row();
    frame("final");
  }
  r.steps = integ.steps();
  r.rejected = integ.rejected_steps();
  r.stable_dt = integ.stable_dt();
  r.energy = integ.energies();
  if (sc.run == RodScene::Run::kDynamic) integ.residual(r.force_residual, r.moment_residual);
  return r;
}

}  // namespace braid
