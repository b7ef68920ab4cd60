// Bad inputs to every stage (issue 10): each ends with a clear error naming the file (and
// the key, for configs), exit code 2, and nothing half-written (no output, no .part).
//   geometry  malformed YAML, unknown/missing keys, wrong types, zero/negative sizes,
//             a user centerline outside the lumen, a self-intersecting user mesh
//   sdf       an open mesh, a self-intersecting mesh, truncated / wrong-kind artery HDF5
//   sim       an SDF grid that does not contain the artery path, truncated / wrong-kind
//             stent, artery, SDF and checkpoint files, a step floor above the cap
//   post      truncated / wrong-kind simulation and artery files
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "cli_util.h"

namespace {

namespace fs = std::filesystem;
const std::string kBin = BRAID_BIN_DIR;
const std::string kSrc = BRAID_SOURCE_DIR;

const char* kStent =
    "kind: stent\nn_wires: 6\nouter_diameter_mm: 5\nlength_mm: 10\nbraid_angle_deg: 45\n"
    "wire_diameter_mm: 0.04\nmaterial:\n  youngs_modulus_GPa: 225\n  shear_modulus_GPa: 98\n"
    "  density_kg_m3: 9130\nelement_length_mm: 1.0\n";
const char* kArtery =
    "kind: artery\ncurvature_per_mm: 0\narc_length_mm: 22\ndiameter_mm: 4\n"
    "proximal_length_mm: 15\ndistal_length_mm: 15\n";

// An ASCII STL of one tetrahedron (outward normals) shifted by (dx, dy, dz) mm, optionally
// without its last face (then not closed).
std::string tetra(double dx, bool open = false, double dy = 0, double dz = 0) {
  const double v[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const int f[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  std::string s;
  for (int k = 0; k < (open ? 3 : 4); ++k) {
    s += "facet normal 0 0 0\nouter loop\n";
    for (int j = 0; j < 3; ++j)
      s += "vertex " + std::to_string(v[f[k][j]][0] + dx) + " " + std::to_string(v[f[k][j]][1] + dy) + " " +
           std::to_string(v[f[k][j]][2] + dz) + "\n";
    s += "endloop\nendfacet\n";
  }
  return s;
}

class BadInputs : public braid_test::ScratchTest {
 protected:
  // Expect exit 2, every `needles` in stderr, and neither `out` nor `out`.part left.
  void expect_refused(const std::string& cmd, const std::string& out, std::vector<std::string> needles) {
    const auto r = run(cmd);
    EXPECT_EQ(r.code, 2) << cmd << "\n" << r.err;
    for (const auto& n : needles) EXPECT_NE(r.err.find(n), std::string::npos) << "missing '" << n << "' in: " << r.err;
    EXPECT_FALSE(fs::exists(out)) << out;
    EXPECT_FALSE(fs::exists(out + ".part")) << out;
  }
  void make_case() {
    write("stent.yaml", kStent);
    write("artery.yaml", kArtery);
    ASSERT_EQ(run(kBin + "/braid-geometry " + at("stent.yaml") + " -o " + at("stent.h5")).code, 0);
    ASSERT_EQ(run(kBin + "/braid-geometry " + at("artery.yaml") + " -o " + at("artery.h5")).code, 0);
    ASSERT_EQ(run(kBin + "/braid-sdf " + at("artery.h5") + " -o " + at("sdf.h5") + " --cell-mm 0.5").code, 0);
    write("scene.yaml",
          "scene: deployment\nstent: stent.h5\nartery: artery.h5\nsdf: sdf.h5\n"
          "catheter: {initial_diameter_mm: 5.0, crimped_diameter_mm: 0.7}\n"
          "procedure: {crimp_duration_s: 0.01, bend_duration_s: 0.002, deploy_duration_s: 0.015}\n"
          "solver: {mass_scaling: 1000}\n");
  }
  // A copy of `src` cut to half its size.
  std::string truncated(const std::string& src, const std::string& name) {
    const auto n = fs::file_size(src);
    fs::copy_file(src, at(name), fs::copy_options::overwrite_existing);
    fs::resize_file(at(name), n / 2);
    return at(name);
  }
};

}  // namespace

TEST_F(BadInputs, GeometryConfigs) {
  const std::string out = at("out.h5");
  struct Case {
    std::string name, text, key;
  } cases[] = {
      {"malformed", "kind: stent\nn_wires: [6\n", "line"},
      {"unknown", std::string(kStent) + "n_wirez: 6\n", "n_wirez"},
      {"missing", "kind: stent\nouter_diameter_mm: 5\n", "n_wires"},
      {"type", std::string(kArtery).replace(std::string(kArtery).find("4\n"), 2, "four\n"), "diameter_mm"},
      {"zero", std::string(kStent).replace(std::string(kStent).find("length_mm: 10"), 13, "length_mm: 0"),
       "length_mm"},
      {"negative", std::string(kArtery).replace(std::string(kArtery).find("arc_length_mm: 22"), 17,
                                                "arc_length_mm: -22"),
       "arc_length_mm"},
      {"duplicate", std::string(kStent) + "n_wires: 8\n", "n_wires"},
  };
  for (const auto& c : cases) {
    const std::string f = write(c.name + ".yaml", c.text);
    SCOPED_TRACE(c.name);
    expect_refused(kBin + "/braid-geometry " + f + " -o " + out, out, {c.key, c.name + ".yaml"});
  }
}

TEST_F(BadInputs, Meshes) {
  const std::string out = at("sdf.h5");
  write("open.stl", "solid open\n" + tetra(0, true) + "endsolid open\n");
  expect_refused(kBin + "/braid-sdf " + at("open.stl") + " -o " + out + " --cell-mm 0.5", out,
                 {"open.stl", "not closed"});
  // two closed tetrahedra, the second's corner inside the first: closed and manifold, but
  // crossing (a generic shift: no shared planes or edges)
  write("self.stl", "solid self\n" + tetra(0) + tetra(0.3, false, 0.2, 0.1) + "endsolid self\n");
  expect_refused(kBin + "/braid-sdf " + at("self.stl") + " -o " + out + " --cell-mm 0.5", out,
                 {"self.stl", "intersects itself"});
  write("garbage.stl", "solid x\nfacet normal 0 0 0\nouter loop\nvertex 1 2\n");
  expect_refused(kBin + "/braid-sdf " + at("garbage.stl") + " -o " + out + " --cell-mm 0.5", out, {"garbage.stl"});
  // the same self-intersecting mesh as a user artery
  write("cl.csv", "0,0,0\n0.2,0.2,0.2\n");
  write("user.yaml", "kind: user-artery\nmesh: self.stl\ncenterline: cl.csv\ns_zero: midpoint\n");
  expect_refused(kBin + "/braid-geometry " + at("user.yaml") + " -o " + at("u.h5"), at("u.h5"),
                 {"user.yaml", "intersects itself"});
}

TEST_F(BadInputs, CenterlineOutsideTheLumen) {
  fs::copy_file(kSrc + "/configs/arteries/user_example/vessel.stl", at("vessel.stl"));
  write("cl.csv", "100,0,0\n101,0,0\n102,0,0\n");
  write("user.yaml", "kind: user-artery\nmesh: vessel.stl\ncenterline: cl.csv\ns_zero: midpoint\n");
  expect_refused(kBin + "/braid-geometry " + at("user.yaml") + " -o " + at("u.h5"), at("u.h5"),
                 {"user.yaml", "centerline"});
}

TEST_F(BadInputs, SdfGridMissesTheArteryPath) {
  make_case();
  // a grid around a 1 mm tetrahedron: far too small for the 52 mm artery
  write("small.stl", "solid s\n" + tetra(0) + "endsolid s\n");
  ASSERT_EQ(run(kBin + "/braid-sdf " + at("small.stl") + " -o " + at("small_sdf.h5") + " --cell-mm 0.5").code, 0);
  expect_refused(kBin + "/braid-sim " + at("scene.yaml") + " -o " + at("sim.h5") + " --sdf " + at("small_sdf.h5"),
                 at("sim.h5"), {"small_sdf.h5", "does not contain"});
}

TEST_F(BadInputs, TruncatedAndWrongKindHdf5) {
  make_case();
  const std::string sim = at("sim.h5"), post = at("post.h5"), sdf = at("out_sdf.h5");
  const std::string scene = kBin + "/braid-sim " + at("scene.yaml") + " -o " + sim;
  for (const char* k : {"stent", "artery", "sdf"}) {
    SCOPED_TRACE(k);
    const std::string t = truncated(at(std::string(k) + ".h5"), std::string("cut_") + k + ".h5");
    expect_refused(scene + " --" + k + " " + t, sim, {t});
  }
  // wrong kinds: the SDF as the stent, the stent as the artery, the artery as the SDF
  expect_refused(scene + " --stent " + at("sdf.h5"), sim, {"sdf.h5", "stent"});
  expect_refused(scene + " --artery " + at("stent.h5"), sim, {"stent.h5", "artery"});
  expect_refused(scene + " --sdf " + at("artery.h5"), sim, {"artery.h5", "sdf"});
  // braid-sdf: truncated / wrong-kind artery
  const std::string ta = truncated(at("artery.h5"), "cut_artery2.h5");
  expect_refused(kBin + "/braid-sdf " + ta + " -o " + sdf + " --cell-mm 0.5", sdf, {ta});
  expect_refused(kBin + "/braid-sdf " + at("stent.h5") + " -o " + sdf + " --cell-mm 0.5", sdf, {"stent.h5"});
  // braid-post: a truncated simulation file (any truncated HDF5 is refused when opened,
  // by the same H5Reader), a wrong kind
  expect_refused(kBin + "/braid-post " + ta + " " + at("artery.h5") + " -o " + post, post, {ta});
  expect_refused(kBin + "/braid-post " + at("sdf.h5") + " " + at("artery.h5") + " -o " + post, post,
                 {"sdf.h5", "simulation"});
  // not HDF5 at all
  write("text.h5", "this is not an HDF5 file\n");
  expect_refused(scene + " --stent " + at("text.h5"), sim, {"text.h5"});
  // the checkpoint reader (--restart): truncated, and of the wrong kind
  ASSERT_EQ(run(scene + " --stop-after-steps 100 -q").code, 1);
  ASSERT_TRUE(fs::exists(sim + ".ckpt"));
  fs::resize_file(sim + ".ckpt", fs::file_size(sim + ".ckpt") / 2);
  expect_refused(scene + " --restart -q", sim, {"sim.h5.ckpt"});
  fs::copy_file(at("stent.h5"), sim + ".ckpt", fs::copy_options::overwrite_existing);
  expect_refused(scene + " --restart -q", sim, {"sim.h5.ckpt", "checkpoint"});
}

TEST_F(BadInputs, StepFloorAboveTheStabilityCap) {
  make_case();
  std::string t = "scene: deployment\nstent: stent.h5\nartery: artery.h5\nsdf: sdf.h5\n"
                  "catheter: {initial_diameter_mm: 5.0, crimped_diameter_mm: 0.7}\n"
                  "procedure: {crimp_duration_s: 0.01, bend_duration_s: 0.002, deploy_duration_s: 0.015}\n"
                  "solver: {mass_scaling: 1000, integrator: {dt_min_s: 1.0e-5, dt_max_s: 1.0e-3}}\n";
  expect_refused(kBin + "/braid-sim " + write("floor.yaml", t) + " -o " + at("sim.h5"), at("sim.h5"),
                 {"dt_min_s", "stability bound"});
}

// The broad phase's second-level skin must be below the skin: named by file and key, both
// when the skin is given and when it is the default (known only once the stent is read).
TEST_F(BadInputs, InnerSkinNotBelowTheSkin) {
  make_case();
  const std::string head =
      "scene: deployment\nstent: stent.h5\nartery: artery.h5\nsdf: sdf.h5\n"
      "catheter: {initial_diameter_mm: 5.0, crimped_diameter_mm: 0.7}\n"
      "procedure: {crimp_duration_s: 0.01, bend_duration_s: 0.002, deploy_duration_s: 0.015}\n"
      "solver: {mass_scaling: 1000}\n";
  const std::string given = write("inner1.yaml", head + "contact: {wire_wire: {skin_mm: 0.04, inner_skin_mm: 0.04}}\n");
  expect_refused(kBin + "/braid-sim " + given + " -o " + at("sim.h5"), at("sim.h5"),
                 {"inner1.yaml", "inner_skin_mm", "must be < skin_mm"});
  const std::string dflt = write("inner2.yaml", head + "contact: {wire_wire: {inner_skin_mm: 0.5}}\n");
  expect_refused(kBin + "/braid-sim " + dflt + " -o " + at("sim.h5"), at("sim.h5"),
                 {"inner2.yaml", "contact.wire_wire.inner_skin_mm", "must be < the skin (0.040000 mm, the default"});
}
