// Faults and determinism (issue 10) on the tiny deployment scene of test_deploy_cli.cpp:
//   - SIGTERM to a running deployment: exit 1, checkpoint written, no output; --restart
//     then completes;
//   - an unwritable output path is reported (exit 1, naming the path) by every stage;
//   - the same input at the same thread count gives bitwise-identical datasets, and 1 vs
//     2 threads agree (bitwise: the threaded loops are deterministic reductions).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>
#include <filesystem>
#include <thread>

#include "cli_util.h"
#include "io/h5.h"

namespace {

namespace fs = std::filesystem;
const std::string kBin = BRAID_BIN_DIR;

class Faults : public braid_test::ScratchTest {
 protected:
  void make_inputs() {
    write("stent.yaml",
          "kind: stent\nn_wires: 6\nouter_diameter_mm: 5\nlength_mm: 10\nbraid_angle_deg: 45\n"
          "wire_diameter_mm: 0.04\nmaterial:\n  youngs_modulus_GPa: 225\n  shear_modulus_GPa: 98\n"
          "  density_kg_m3: 9130\nelement_length_mm: 1.0\n");
    write("artery.yaml",
          "kind: artery\ncurvature_per_mm: 0\narc_length_mm: 22\ndiameter_mm: 4\n"
          "proximal_length_mm: 15\ndistal_length_mm: 15\n");
    ASSERT_EQ(run(kBin + "/braid-geometry " + at("stent.yaml") + " -o " + at("stent.h5")).code, 0);
    ASSERT_EQ(run(kBin + "/braid-geometry " + at("artery.yaml") + " -o " + at("artery.h5") + " --mesh " +
                  at("artery.stl")).code, 0);
    ASSERT_EQ(run(kBin + "/braid-sdf " + at("artery.h5") + " -o " + at("sdf.h5") + " --cell-mm 0.5").code, 0);
  }
  // A short procedure (durations in s) so that a full run takes about a second.
  std::string scene(double crimp, double deploy) {
    return write("scene.yaml",
                 "scene: deployment\nstent: stent.h5\nartery: artery.h5\nsdf: sdf.h5\n"
                 "catheter: {initial_diameter_mm: 5.0, crimped_diameter_mm: 0.7}\n"
                 "procedure: {crimp_duration_s: " + std::to_string(crimp) +
                     ", bend_duration_s: 0.002, deploy_duration_s: " + std::to_string(deploy) +
                     ", relax_max_s: 0.002}\n"
                     "solver: {mass_scaling: 1000}\noutput: {history_every_steps: 50}\n");
  }
  // Every dataset of two simulation files (frames and history) compared bitwise.
  static void expect_same_datasets(const std::string& a, const std::string& b) {
    braid::H5Reader ra(a), rb(b);
    ASSERT_EQ(ra.members("/frames"), rb.members("/frames"));
    for (const auto& f : ra.members("/frames"))
      for (const auto& d : ra.members("/frames/" + f))
        EXPECT_EQ(ra.doubles("/frames/" + f + "/" + d), rb.doubles("/frames/" + f + "/" + d)) << f << "/" << d;
    ASSERT_EQ(ra.members("/history"), rb.members("/history"));
    for (const auto& d : ra.members("/history"))
      EXPECT_EQ(ra.doubles("/history/" + d), rb.doubles("/history/" + d)) << d;
  }
};

}  // namespace

TEST_F(Faults, SigtermCheckpointsAndRestartCompletes) {
  make_inputs();
  // The signal arrives 0.3 s after the first frame, so the run must last well beyond
  // that: 0.15 s crimp and deployment take 2.1 s here (1.4 s for 0.1 s; at 0.02 s the
  // run ended before the signal once the code got faster).
  const std::string sc = scene(0.15, 0.15), out = at("sim.h5");
  const std::string cmd = "exec " + kBin + "/braid-sim " + sc + " -o " + out + " --threads 1 -q 2> " + at("err.txt");
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  // the handler is installed right after the initial frame is written (the .part exists)
  for (int i = 0; i < 200 && !fs::exists(out + ".part"); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  ASSERT_EQ(kill(pid, SIGTERM), 0);
  int st = 0;
  ASSERT_EQ(waitpid(pid, &st, 0), pid);
  ASSERT_TRUE(WIFEXITED(st)) << "killed by a signal instead of exiting cleanly";
  EXPECT_EQ(WEXITSTATUS(st), 1);
  EXPECT_TRUE(fs::exists(out + ".ckpt"));
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(out + ".part"));
  // the restart continues; shorten nothing: same scene, same command plus --restart
  const auto r = run(kBin + "/braid-sim " + sc + " -o " + out + " --threads 1 -q --restart");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(out));
  EXPECT_FALSE(fs::exists(out + ".ckpt"));
}

TEST_F(Faults, UnwritableOutputIsReportedByEveryStage) {
  make_inputs();
  const std::string bad = "/nonexistent/dir/x.h5";
  const std::string sc = scene(0.004, 0.006);
  const auto good = run(kBin + "/braid-sim " + sc + " -o " + at("good.h5") + " -q --threads 1");
  ASSERT_EQ(good.code, 0) << good.err;
  const std::string cmds[] = {
      kBin + "/braid-geometry " + at("stent.yaml") + " -o " + bad,
      kBin + "/braid-geometry " + at("artery.yaml") + " -o " + bad,
      kBin + "/braid-sdf " + at("artery.h5") + " -o " + bad + " --cell-mm 0.5",
      kBin + "/braid-sim " + sc + " -o " + bad,
      kBin + "/braid-post " + at("good.h5") + " " + at("artery.h5") + " -o " + bad,
      kBin + "/braid-post " + at("good.h5") + " " + at("artery.h5") + " -o " + at("p.h5") + " --summary " +
          "/nonexistent/dir/summary.json",
  };
  for (const auto& c : cmds) {
    const auto r = run(c);
    EXPECT_EQ(r.code, 1) << c << "\n" << r.err;
    EXPECT_NE(r.err.find("/nonexistent/dir"), std::string::npos) << c << "\n" << r.err;
  }
}

TEST_F(Faults, SameThreadsBitwiseAndOneVsTwoThreads) {
  make_inputs();
  const std::string sc = scene(0.004, 0.006);
  for (const char* run_name : {"a2", "b2", "c1"}) {
    const std::string threads = run_name[1] == '2' ? "2" : "1";
    const auto r = run(kBin + "/braid-sim " + sc + " -o " + at(std::string(run_name) + ".h5") + " -q --threads " + threads);
    ASSERT_EQ(r.code, 0) << r.err;
  }
  expect_same_datasets(at("a2.h5"), at("b2.h5"));
  // 1 vs 2 threads: bitwise as well (documented in docs/robustness.md)
  expect_same_datasets(at("a2.h5"), at("c1.h5"));
}

TEST_F(Faults, InstabilityStopsWithDiagnosisCheckpointAndNoResult) {
  make_inputs();
  // an explicit step far above the stability bound, forced: NaN within a few steps
  const std::string sc = scene(0.004, 0.006);
  std::string text;
  {
    std::ifstream in(sc);
    std::stringstream ss;
    ss << in.rdbuf();
    text = ss.str();
  }
  struct Case {
    std::string solver, needle;
  } cases[] = {
      {"solver: {mass_scaling: 1000, integrator: {mode: fixed, dt_s: 2.0e-4, allow_unstable: true}}",
       ""},
      {"solver: {mass_scaling: 1000, energy_bound_factor: 1.0e-9}", "exceeds the bound"},
  };
  for (const auto& c : cases) {
    std::string t = text;
    t.replace(t.find("solver: {mass_scaling: 1000}"), std::string("solver: {mass_scaling: 1000}").size(), c.solver);
    const std::string f = write("unstable.yaml", t), out = at("unstable.h5");
    const auto r = run(kBin + "/braid-sim " + f + " -o " + out + " --threads 1 -q");
    EXPECT_EQ(r.code, 3) << r.err;
    for (const char* n : {"numerical instability", "t = ", "[phase crimp", "checkpointed to", "no result written"})
      EXPECT_NE(r.err.find(n), std::string::npos) << n << " missing in: " << r.err;
    EXPECT_NE(r.err.find(c.needle), std::string::npos) << r.err;
    // names where: a node (non-finite state) or an element (energy bound)
    EXPECT_TRUE(r.err.find("node ") != std::string::npos || r.err.find("element ") != std::string::npos) << r.err;
    EXPECT_TRUE(fs::exists(out + ".ckpt"));
    EXPECT_FALSE(fs::exists(out));
    EXPECT_FALSE(fs::exists(out + ".part"));
    // the checkpoint holds finite numbers only
    braid::H5Reader ck(out + ".ckpt");
    for (double v : ck.doubles("/integrator")) ASSERT_TRUE(std::isfinite(v));
    fs::remove(out + ".ckpt");
  }
}
