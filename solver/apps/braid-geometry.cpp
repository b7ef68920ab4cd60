// braid-geometry: the geometry stage.  Reads a stent, artery or user-artery YAML and
// writes the stent HDF5 or the artery HDF5 (+ surface mesh).  docs/geometry.md has the
// geometry and every YAML key; docs/formats.md the file layouts.
//
//   braid-geometry configs/stents/paper.yaml -o results/x/stent.h5
//   braid-geometry configs/arteries/curved.yaml --curvature-per-mm 0.094 -o artery.h5 --mesh artery.stl
//   braid-geometry configs/arteries/user_example.yaml -o user_artery.h5
//
// main(): 1. parse options  2. read and check the YAML (every error names file and key)
//         3. build the geometry  4. write the outputs (atomically; nothing on error).
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "core/artery_geometry.h"
#include "core/braid_geometry.h"
#include "core/centerline.h"
#include "core/mesh_distance.h"
#include "core/triangle_mesh.h"
#include "io/artery_file.h"
#include "io/centerline_file.h"
#include "io/cli.h"
#include "io/config.h"
#include "io/mesh_file.h"
#include "io/stent_file.h"

using namespace braid;

namespace {

constexpr Real kMm = 1e-3;
constexpr Real kPi = 3.14159265358979323846;

const char* kExamples =
    "  braid-geometry configs/stents/paper.yaml -o results/x/stent.h5\n"
    "  braid-geometry configs/stents/quick.yaml -o stent_quick.h5\n"
    "  braid-geometry configs/arteries/curved.yaml --curvature-per-mm 0.094 -o artery.h5 --mesh artery.stl\n"
    "  braid-geometry configs/arteries/user_example.yaml -o user_artery.h5 --mesh user_artery.stl\n";

std::string file_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Path of `target` relative to the directory of `from_file` (for surface_mesh).
std::string relative_to(const std::string& target, const std::string& from_file) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::absolute(fs::path(from_file)).parent_path();
  return fs::absolute(fs::path(target)).lexically_normal().lexically_relative(dir.lexically_normal()).string();
}

// ---- stent ----------------------------------------------------------------------------
StentData read_stent_config(const Config& cfg) {
  BraidParams p;
  p.n_wires = cfg.get<int>("n_wires");
  if (p.n_wires < 2 || p.n_wires % 2) cfg.fail("n_wires", "must be even and >= 2 (two hands of n_wires/2)");
  p.outer_diameter = kMm * cfg.positive("outer_diameter_mm");
  p.length = kMm * cfg.positive("length_mm");
  p.braid_angle = kPi / 180 * cfg.in_range("braid_angle_deg", 1, 89);
  p.wire_diameter = kMm * cfg.positive("wire_diameter_mm");
  if (!(p.outer_diameter > 2 * p.wire_diameter)) cfg.fail("outer_diameter_mm", "must exceed twice wire_diameter_mm");
  if (cfg.has("elements_per_wire") && cfg.has("element_length_mm"))
    cfg.fail("elements_per_wire", "give either elements_per_wire or element_length_mm, not both");
  if (cfg.has("elements_per_wire")) {
    p.elements_per_wire = cfg.get<int>("elements_per_wire");
    if (p.elements_per_wire < 1) cfg.fail("elements_per_wire", "must be >= 1");
  } else {
    p.element_length = kMm * cfg.positive("element_length_mm");
  }
  const std::string pat = cfg.choice_or("pattern", {"one-over-one", "two-over-two"}, "one-over-one");
  p.pattern = pat == "one-over-one" ? BraidPattern::kOneOverOne : BraidPattern::kTwoOverTwo;
  if (p.pattern == BraidPattern::kTwoOverTwo && (p.n_wires / 2) % 2)
    cfg.fail("pattern", "two-over-two needs an even number of wires per hand (n_wires a multiple of 4)");
  p.undulation = kMm * cfg.non_negative_or("undulation_mm", 0.5 * p.wire_diameter / kMm);
  const Real R = 0.5 * (p.outer_diameter - p.wire_diameter);
  if (!(p.undulation < 0.25 * R)) cfg.fail("undulation_mm", "must be below a quarter of the wire-centre radius");
  StentData s;
  const Config mat = cfg.child("material");
  s.youngs_modulus = 1e9 * mat.positive("youngs_modulus_GPa");
  s.shear_modulus = 1e9 * mat.positive("shear_modulus_GPa");
  s.density = mat.positive("density_kg_m3");
  cfg.check_unused();
  s.geometry = braided_stent(p);
  s.n_wires = p.n_wires;
  s.wire_diameter = p.wire_diameter;
  s.outer_diameter = p.outer_diameter;
  s.length = p.length;
  s.braid_angle = p.braid_angle;
  s.undulation = p.undulation;
  s.pattern = to_string(p.pattern);
  s.source_config = file_text(cfg.file());
  return s;
}

// ---- generated artery -----------------------------------------------------------------
ArteryData read_artery_config(const Config& cfg, double curvature_override, int& n_around) {
  ArteryParams p;
  p.curvature = cfg.non_negative("curvature_per_mm") / kMm;
  if (curvature_override >= 0) p.curvature = curvature_override / kMm;
  p.arc_length = kMm * cfg.positive("arc_length_mm");
  p.diameter = kMm * cfg.positive("diameter_mm");
  p.proximal_length = kMm * cfg.non_negative_or("proximal_length_mm", 25);
  p.distal_length = kMm * cfg.non_negative_or("distal_length_mm", 25);
  p.sample_spacing = kMm * cfg.positive_or("sample_spacing_mm", 0.1);
  n_around = cfg.get_or<int>("mesh_segments_around", 64);
  if (n_around < 8) cfg.fail("mesh_segments_around", "must be >= 8");
  cfg.check_unused();
  try {
    validate(p);
  } catch (const InputError& e) {
    throw InputError(cfg.file() + ": " + e.what() + " (keys *_mm / curvature_per_mm)");
  }
  const CenterlineSamples c = artery_centerline(p);
  ArteryData a;
  a.position = c.point;
  a.s = c.s;
  a.tangent = c.tangent;
  a.radius.assign(c.s.size(), 0.5 * p.diameter);
  a.kind = "straight-arc-straight";
  a.curvature = p.curvature;
  a.arc_length = p.arc_length;
  a.diameter = p.diameter;
  a.source_config = file_text(cfg.file());
  if (curvature_override >= 0)
    a.source_config += "\n# command line: --curvature-per-mm " + std::to_string(curvature_override) + "\n";
  return a;
}

// ---- user artery: mesh + centerline polyline ------------------------------------------
ArteryData read_user_artery_config(const Config& cfg, TriangleMesh& mesh, std::string& mesh_path) {
  mesh_path = cfg.path("mesh");
  const std::string cl_path = cfg.path("centerline");
  const bool has_d = cfg.has("diameter_mm");
  const Real diameter = has_d ? kMm * cfg.positive("diameter_mm") : 0;
  const std::string s_zero = cfg.choice_or("s_zero", {"midpoint", "first", "point"}, "midpoint");
  std::vector<double> zero_pt;
  if (s_zero == "point") zero_pt = cfg.numbers("s_zero_point_mm", 3);
  cfg.check_unused();

  try {
    mesh = read_mesh(mesh_path);
  } catch (const InputError& e) {
    throw InputError(cfg.where("mesh") + ": " + e.what());
  }
  try {
    check_closed_manifold(mesh, mesh_path);
    check_no_self_intersection(mesh, mesh_path);
  } catch (const InputError& e) {
    throw InputError(cfg.where("mesh") + ": " + e.what());
  }
  if (signed_volume(mesh) < 0) flip_orientation(mesh);
  CenterlinePolyline pl;
  try {
    pl = read_centerline(cl_path);
  } catch (const InputError& e) {
    throw InputError(cfg.where("centerline") + ": " + e.what());
  }
  const MeshDistance dist(mesh);
  ArteryData a;
  a.kind = "user-mesh";
  a.position = pl.points;
  // s along the polyline, shifted so that s = 0 at the chosen point.
  Centerline c0(pl.points, 0.0);
  Real shift = 0;
  if (s_zero == "midpoint") shift = 0.5 * c0.length();
  if (s_zero == "point") shift = c0.project(kMm * Vec3(zero_pt[0], zero_pt[1], zero_pt[2]), false).s;
  for (Real s : c0.s()) a.s.push_back(s - shift);
  const Centerline c(pl.points, a.s);
  for (Real s : a.s) a.tangent.push_back(c.tangent(s));
  // Every centerline point must lie inside the lumen (mesh SDF > 0); the two end points
  // may lie on the surface (the inlet/outlet caps, within 1 um), their radius is then
  // taken from the neighbouring point.
  const size_t M = pl.points.size();
  std::vector<Real> d(M);
  for (size_t i = 0; i < M; ++i) {
    d[i] = dist.signed_distance(pl.points[i]);
    const bool end = i == 0 || i + 1 == M;
    if (!(d[i] > 0) && !(end && d[i] > -1e-6)) {
      std::ostringstream m;
      m << cfg.where("centerline") << ": centerline point " << i << " at ("
        << pl.points[i].x() / kMm << ", " << pl.points[i].y() / kMm << ", " << pl.points[i].z() / kMm
        << ") mm is not inside the lumen of " << mesh_path << " (signed distance " << d[i] / kMm << " mm)";
      throw InputError(m.str());
    }
  }
  for (size_t i = 0; i < M; ++i) {
    Real r = has_d ? 0.5 * diameter : (pl.radii.empty() ? 0 : pl.radii[i]);
    if (!(r > 0)) {
      // Radius estimate: mean distance to the wall along 16 rays in the plane normal to the
      // tangent (sphere tracing on the mesh SDF), so the end caps do not bias it.
      const size_t j = (d[i] > 1e-6) ? i : (i == 0 ? 1 : M - 2);
      const Vec3 t = a.tangent[j];
      const Vec3 u = t.unitOrthogonal(), v = t.cross(u);
      for (int k = 0; k < 16; ++k) {
        const Vec3 dir = std::cos(kPi * k / 8) * u + std::sin(kPi * k / 8) * v;
        Real rho = 0;
        for (int it = 0; it < 200; ++it) {
          const Real step = dist.signed_distance(pl.points[j] + rho * dir);
          if (step < 1e-8) break;
          rho += step;
        }
        r += rho / 16;
      }
    }
    if (!(r > 0)) throw InputError(cfg.where("centerline") + ": cannot estimate the lumen radius at point " + std::to_string(i));
    a.radius.push_back(r);
  }
  Real rsum = 0;
  for (Real r : a.radius) rsum += r;
  a.diameter = has_d ? diameter : 2 * rsum / a.radius.size();
  a.arc_length = c.length();
  a.curvature = 0;
  a.source_config = file_text(cfg.file());
  return a;
}

}  // namespace

int main(int argc, char** argv) {
  // 1. options
  Cli cli("braid-geometry",
          "Build the stent (kind: stent) or the artery (kind: artery | user-artery) of a case "
          "from its YAML config.",
          kExamples);
  cli.add_io("CONFIG.yaml (kind: stent, artery or user-artery)", "output HDF5 (stent or artery)");
  std::string mesh_out;
  double curvature = -1;
  cli.app.add_option("--mesh", mesh_out, "artery only: also write the surface mesh (.stl or .obj, mm)");
  cli.app.add_option("--curvature-per-mm", curvature, "artery only: override curvature_per_mm [1/mm]")
      ->check(CLI::NonNegativeNumber);
  return cli.run(argc, argv, [&]() -> int {
    if (cli.inputs.size() != 1) throw InputError("expected exactly one CONFIG.yaml");
    // 2. read the config
    const Config cfg = Config::load(cli.inputs[0]);
    const std::string kind = cfg.choice("kind", {"stent", "artery", "user-artery"});
    if (kind != "artery" && curvature >= 0)
      throw InputError("--curvature-per-mm applies to kind: artery only (" + cfg.where("kind") + ")");
    if (kind == "stent" && !mesh_out.empty())
      throw InputError("--mesh applies to arteries only (" + cfg.where("kind") + ")");
    if (!mesh_out.empty()) {
      const std::string e = mesh_extension(mesh_out);
      if (e != "stl" && e != "obj") throw InputError("--mesh " + mesh_out + ": must end in .stl or .obj");
    }

    if (kind == "stent") {
      // 3-4. stent
      const StentData s = read_stent_config(cfg);
      write_stent(cli.output, s);
      if (!cli.quiet)
        std::cout << "braid-geometry: stent " << s.n_wires << " wires x "
                  << s.geometry.wire_node_count[0] - 1 << " elements (l0 = "
                  << s.geometry.rest_length[0] / kMm << " mm), wire length "
                  << s.geometry.wire_length / kMm << " mm, " << s.geometry.crossings.size()
                  << " crossings -> " << cli.output << "\n";
      return 0;
    }

    ArteryData a;
    TriangleMesh mesh;
    std::string input_mesh;
    if (kind == "artery") {
      int n_around = 64;
      a = read_artery_config(cfg, curvature, n_around);
      if (!mesh_out.empty()) mesh = tube_mesh(a.position, a.tangent, a.radius, n_around);
    } else {
      a = read_user_artery_config(cfg, mesh, input_mesh);
    }
    // 4. outputs: the mesh first (so the HDF5 can name it), removed again if the HDF5 fails.
    if (!mesh_out.empty()) {
      write_mesh(mesh_out, mesh);
      a.surface_mesh = relative_to(mesh_out, cli.output);
    } else if (!input_mesh.empty()) {
      a.surface_mesh = relative_to(input_mesh, cli.output);
    }
    try {
      write_artery(cli.output, a);
    } catch (...) {
      if (!mesh_out.empty()) std::remove(mesh_out.c_str());
      throw;
    }
    if (!cli.quiet)
      std::cout << "braid-geometry: artery (" << a.kind << ") " << a.position.size()
                << " centerline samples, s in [" << a.s.front() / kMm << ", " << a.s.back() / kMm
                << "] mm" << (a.surface_mesh.empty() ? "" : ", mesh " + a.surface_mesh) << " -> "
                << cli.output << "\n";
    return 0;
  });
}
