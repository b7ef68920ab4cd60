// braid-sim on rod scenes, end to end: runs verification configs through the executable,
// checks exit codes, the simulation HDF5 layout (docs/formats.md) and the physics of the
// written frames; strict config errors name the key and line.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/errors.h"
#include "core/rotation.h"
#include "io/config.h"
#include "io/h5.h"
#include "sim/rod_scene.h"

using namespace braid;

namespace {

std::string tmp(const std::string& name) { return std::string(BRAID_BIN_DIR) + "/../test_rod_cli_" + name; }

int run_sim(const std::string& args, std::string* err = nullptr) {
  const std::string errfile = tmp("stderr.txt");
  const std::string cmd = std::string(BRAID_BIN_DIR) + "/braid-sim " + args + " -q > /dev/null 2> " + errfile;
  const int status = std::system(cmd.c_str());
  if (err) {
    std::ifstream in(errfile);
    std::stringstream ss;
    ss << in.rdbuf();
    *err = ss.str();
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string config(const std::string& name) {
  return std::string(BRAID_SOURCE_DIR) + "/configs/verification/" + name;
}

}  // namespace

TEST(RodCli, TorsionRunWritesFramesAndHistory) {
  const std::string out = tmp("torsion.h5");
  ASSERT_EQ(run_sim(config("torsion.yaml") + " -o " + out), 0);
  H5Reader h(out);
  h.expect_kind("simulation");
  const auto frames = h.members("/frames");
  ASSERT_GE(frames.size(), 2u);
  std::vector<size_t> shape;
  const auto x = h.doubles("/frames/" + frames.back() + "/position", &shape);
  ASSERT_EQ(shape.size(), 2u);
  EXPECT_EQ(shape[1], 3u);
  const size_t n = shape[0];
  EXPECT_EQ(n, 11u);
  const auto R = h.doubles("/frames/" + frames.back() + "/triad", std::vector<long>{long(n), 3, 3});
  Mat3 tipR;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) tipR(r, c) = R[9 * (n - 1) + 3 * r + c];
  EXPECT_NEAR(rotation_log(tipR).x(), 0.5, 1e-6);  // T L / GJ
  const auto twist = h.doubles("/frames/" + frames.back() + "/energy_twist", std::vector<long>{10});
  Real sum = 0;
  for (Real t : twist) sum += t;
  EXPECT_NEAR(sum, 0.5 * 5.0 * 0.5, 1e-6);  // ½ T phi
  const size_t rows = h.doubles("/history/time").size();
  EXPECT_GE(rows, 2u);
  for (const char* c : {"deployment", "phase", "dt", "stretch", "bend", "twist", "kinetic", "contact",
                        "friction_dissipated", "contact_damping_dissipated", "damping_dissipated",
                        "external_work", "steps"})
    EXPECT_EQ(h.doubles(std::string("/history/") + c).size(), rows) << c;
  EXPECT_GT(h.attr_int("/", "steps"), 0);
  EXPECT_NE(h.attr_string("/", "scene").find("pure torsion"), std::string::npos);
  EXPECT_EQ(h.attr_string("/frames/" + frames.back(), "label"), "final");
}

TEST(RodCli, RigidRotationRunHasZeroEnergy) {
  const std::string out = tmp("rigid.h5");
  ASSERT_EQ(run_sim(config("rigid_rotation.yaml") + " -o " + out), 0);
  H5Reader h(out);
  for (const std::string& f : h.members("/frames"))
    for (const char* e : {"energy_stretch", "energy_bend", "energy_twist"})
      for (Real v : h.doubles("/frames/" + f + "/" + e)) EXPECT_LT(v, 1e-26);
}

TEST(RodCli, StrictConfigErrorsNameKeyAndLine) {
  const std::string bad = tmp("bad.yaml");
  {
    std::ofstream o(bad);
    o << "scene: rods\nrods:\n  - shape: straight\n    elements: 4\n    length_mm: 10\n"
         "    lenght_mm: 10\n"
         "    section: {EA_N: 1, GJ_Nmm2: 1, EI_Nmm2: 1, mass_per_length_kg_m: 1, radius_mm: 1}\n"
         "run: {type: dynamic, duration_s: 1.0e-6}\n";
  }
  std::string err;
  EXPECT_EQ(run_sim(bad + " -o " + tmp("bad.h5"), &err), 2);
  EXPECT_NE(err.find("lenght_mm"), std::string::npos) << err;
  EXPECT_NE(err.find("line 6"), std::string::npos) << err;
  // a deployment scene is dispatched but not available in this build; no output file
  {
    std::ofstream o(bad);
    o << "scene: deployment\n";
  }
  EXPECT_EQ(run_sim(bad + " -o " + tmp("bad.h5"), &err), 2);
  EXPECT_EQ(run_sim(std::string("--help")), 0);
}

TEST(RodScene, RejectsBadValues) {
  const std::string base =
      "scene: rods\nrods:\n  - shape: straight\n    elements: 4\n    length_mm: 10\n"
      "    section: {EA_N: 1, GJ_Nmm2: 1, EI_Nmm2: 1, mass_per_length_kg_m: 1, radius_mm: 1}\n";
  auto fails = [&](const std::string& extra, const std::string& needle) {
    try {
      read_rod_scene(Config::parse(base + extra, "t.yaml"));
      ADD_FAILURE() << "accepted: " << extra;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  fails("run: {type: dynamic}\n", "duration_s");
  fails("run: {type: dynamic, duration_s: -1}\n", "duration_s");
  fails("supports: [{node: 7}]\nrun: {type: dynamic, duration_s: 1}\n", "node");
  fails("loads: [{node: -1, force: [1, 0, 0]}]\nrun: {type: dynamic, duration_s: 1}\n", "force");
  fails("integrator: {mode: implicit}\nrun: {type: dynamic, duration_s: 1}\n", "mode");
  fails("run: {type: relax, force_tolerance_N: 1}\n", "moment_tolerance_Nmm");
  // a valid one
  const RodScene s = read_rod_scene(Config::parse(base + "run: {type: dynamic, duration_s: 1.0e-6}\n", "t.yaml"));
  EXPECT_EQ(s.model.num_elements(), 4);
}
