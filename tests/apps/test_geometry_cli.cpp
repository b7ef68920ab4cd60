// End-to-end runs of braid-geometry and braid-sdf (the executables in BRAID_BIN_DIR):
// good inputs give files the readers accept; bad inputs exit 2 with a message naming the
// file and key and leave no output behind.
#include <gtest/gtest.h>

#include "cli_util.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/artery_file.h"
#include "io/sdf_file.h"
#include "io/stent_file.h"

using namespace braid;
namespace fs = std::filesystem;

namespace {

const std::string kBin = BRAID_BIN_DIR;
const std::string kSrc = BRAID_SOURCE_DIR;

using braid_test::CmdResult;

class GeometryCli : public braid_test::ScratchTest {};

const char* kStent =
    "kind: stent\nn_wires: 12\nouter_diameter_mm: 5\nlength_mm: 22.7\nbraid_angle_deg: 45\n"
    "wire_diameter_mm: 0.04\nmaterial:\n  youngs_modulus_GPa: 225\n  shear_modulus_GPa: 98\n"
    "  density_kg_m3: 9130\nelement_length_mm: 0.5\n";

}  // namespace

TEST_F(GeometryCli, StentQuickConfig) {
  const CmdResult r = run(kBin + "/braid-geometry " + kSrc + "/configs/stents/quick.yaml -o " + at("stent.h5"));
  ASSERT_EQ(r.code, 0) << r.err;
  const StentData s = read_stent(at("stent.h5"));
  EXPECT_EQ(s.n_wires, 12);
  EXPECT_EQ(s.geometry.crossings.size(), 102u);
  // the file's geometry matches quick.yaml: OD 5 mm, length 22.7 mm, 45 deg, d 0.04 mm
  EXPECT_DOUBLE_EQ(s.outer_diameter, 5e-3);
  EXPECT_DOUBLE_EQ(s.wire_diameter, 0.04e-3);
  EXPECT_NEAR(s.braid_angle, M_PI / 4, 1e-15);
  Real rmax = 0, zmin = 1, zmax = -1;
  for (const auto& x : s.geometry.ref_position) {
    rmax = std::max(rmax, x.head<2>().norm());
    zmin = std::min(zmin, x.z());
    zmax = std::max(zmax, x.z());
  }
  EXPECT_NEAR(2 * (rmax + 0.5 * s.wire_diameter), 5e-3, 1e-12);
  EXPECT_NEAR(zmax - zmin, 22.7e-3, 1e-12);
  EXPECT_EQ(s.geometry.wire_node_count[0], 81);  // 32.1 mm / 0.4 mm
}

TEST_F(GeometryCli, PaperConfigs) {
  CmdResult r = run(kBin + "/braid-geometry " + kSrc + "/configs/stents/paper.yaml -o " + at("stent.h5"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(read_stent(at("stent.h5")).geometry.wire_node_count[0], 215);
  r = run(kBin + "/braid-geometry " + kSrc + "/configs/arteries/curved.yaml --curvature-per-mm 0.094 -o " +
          at("artery.h5") + " --mesh " + at("artery.stl"));
  ASSERT_EQ(r.code, 0) << r.err;
  const ArteryData a = read_artery(at("artery.h5"));
  EXPECT_NEAR(a.curvature, 94, 1e-9);
  EXPECT_EQ(a.surface_mesh, "artery.stl");
  r = run(kBin + "/braid-sdf " + at("artery.h5") + " -o " + at("sdf.h5") + " --cell-mm 1.0");
  ASSERT_EQ(r.code, 0) << r.err;
  SdfProvenance p;
  const SdfGrid g = read_sdf(at("sdf.h5"), &p);
  EXPECT_EQ(p.source, "analytic-tube");
  EXPECT_EQ(p.input_sha256.size(), 64u);
  EXPECT_NEAR(g.value(Vec3::Zero()), 2e-3, 1e-5);  // trilinear across the axis kink, h = 1 mm
  r = run(kBin + "/braid-sdf " + at("artery.h5") + " -o " + at("sdf_mesh.h5") + " --cell-mm 1.0 --source mesh");
  ASSERT_EQ(r.code, 0) << r.err;
  const SdfGrid gm = read_sdf(at("sdf_mesh.h5"));
  EXPECT_NEAR(gm.value(Vec3::Zero()), 2e-3, 2e-5);  // 64-gon + trilinear
}

TEST_F(GeometryCli, UserExampleRunsThroughGeometryAndSdf) {
  CmdResult r = run(kBin + "/braid-geometry " + kSrc + "/configs/arteries/user_example.yaml -o " + at("user.h5") +
              " --mesh " + at("user.stl"));
  ASSERT_EQ(r.code, 0) << r.err;
  const ArteryData a = read_artery(at("user.h5"));
  EXPECT_EQ(a.kind, "user-mesh");
  EXPECT_NEAR(a.s.front(), -a.s.back(), 1e-12);  // s = 0 at the midpoint
  EXPECT_NEAR(a.radius.front(), 1.75e-3, 0.01e-3);
  r = run(kBin + "/braid-sdf " + at("user.h5") + " --source mesh -o " + at("sdf.h5") + " --cell-mm 0.5");
  ASSERT_EQ(r.code, 0) << r.err;
  const SdfGrid g = read_sdf(at("sdf.h5"));
  for (size_t i = 10; i + 10 < a.position.size(); i += 10) EXPECT_GT(g.value(a.position[i]), 1e-3);  // ends on the caps
}

TEST_F(GeometryCli, BadStentInputsExit2NamingTheKey) {
  struct Case {
    std::string yaml, key;
  };
  std::string s = kStent;
  const std::vector<Case> cases = {
      {std::string(kStent) + "n_wire: 3\n", "n_wire"},                       // unknown key
      {std::string(kStent).replace(s.find("n_wires: 12"), 11, "n_wires: 13"), "n_wires"},
      {std::string(kStent).replace(s.find("braid_angle_deg: 45"), 19, "braid_angle_deg: 95"), "braid_angle_deg"},
      {std::string(kStent).replace(s.find("  density_kg_m3: 9130\n"), 22, ""), "material.density_kg_m3"},
      {std::string(kStent) + "pattern: three-over-one\n", "pattern"},
      {std::string(kStent) + "elements_per_wire: 100\n", "elements_per_wire"},
  };
  for (size_t i = 0; i < cases.size(); ++i) {
    const std::string cfg = write("bad" + std::to_string(i) + ".yaml", cases[i].yaml);
    const CmdResult r = run(kBin + "/braid-geometry " + cfg + " -o " + at("out.h5"));
    EXPECT_EQ(r.code, 2) << cases[i].key << ": " << r.err;
    EXPECT_NE(r.err.find(cases[i].key), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("bad" + std::to_string(i) + ".yaml"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(at("out.h5")));
    EXPECT_FALSE(fs::exists(at("out.h5.part")));
  }
}

TEST_F(GeometryCli, BadArteryAndMeshInputsExit2) {
  const std::string art = write("a.yaml", "kind: artery\ncurvature_per_mm: -0.1\narc_length_mm: 22\ndiameter_mm: 4\n");
  CmdResult r = run(kBin + "/braid-geometry " + art + " -o " + at("a.h5") + " --mesh " + at("a.stl"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("curvature_per_mm"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(at("a.h5")));
  EXPECT_FALSE(fs::exists(at("a.stl")));
  // open mesh: a single triangle
  write("open.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  r = run(kBin + "/braid-sdf " + at("open.obj") + " -o " + at("sdf.h5") + " --cell-mm 0.5");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("not closed"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(at("sdf.h5")));
  // user artery whose centerline leaves the lumen
  write("cl.csv", "0,0,0\n0,0,10\n30,0,20\n");
  const std::string ua = write("u.yaml", "kind: user-artery\nmesh: " + kSrc +
                                             "/configs/arteries/user_example/vessel.stl\ncenterline: cl.csv\n");
  r = run(kBin + "/braid-geometry " + ua + " -o " + at("u.h5"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("'centerline'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("not inside the lumen"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(at("u.h5")));
  // missing input, wrong kind
  r = run(kBin + "/braid-sdf " + at("nothing.h5") + " -o " + at("sdf.h5") + " --cell-mm 0.5");
  EXPECT_EQ(r.code, 2);
  r = run(kBin + "/braid-geometry " + kSrc + "/configs/stents/quick.yaml -o " + at("stent.h5"));
  ASSERT_EQ(r.code, 0);
  r = run(kBin + "/braid-sdf " + at("stent.h5") + " -o " + at("sdf.h5") + " --cell-mm 0.5");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("stent.h5"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(at("sdf.h5")));
  r = run(kBin + "/braid-geometry --help");
  EXPECT_EQ(r.code, 0);
}
