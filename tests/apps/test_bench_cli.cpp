// braid-sim `scene: radial-force` end to end on a tiny stent (12 wires, 10 mm, 1 mm
// elements, mass scaling 1000; a 6-wire braid has too few crossings to hold together:
// its free ends curl inwards): the bench HDF5 and CSV are written, the radial force is never negative
// and rises as the cylinder shrinks, the stent lengthens as it is crimped as the
// constant-wire-length kinematics of a braid predict, and bad scenes exit 2 naming the key
// with no output left behind.  `scene: flexural-rigidity` on the same stent: the two end
// moments balance, the moment grows with the curvature, and the work of the end moments
// equals the strain energy stored.  Both scenes, stopped by --stop-after-steps (twice) or
// by SIGTERM (the radial force also killed by SIGKILL after a periodic checkpoint) and
// restarted from their checkpoint, end bitwise identical to an uninterrupted run, and the
// checkpoint is removed at the end; an instability leaves a checkpoint of the last
// accepted state.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <thread>

#include "cli_util.h"
#include "io/h5.h"

namespace {

namespace fs = braid_test::fs;

const std::string kBin = BRAID_BIN_DIR;

class BenchCli : public braid_test::ScratchTest {
 protected:
  void make_stent() {
    write("stent.yaml",
          "kind: stent\nn_wires: 12\nouter_diameter_mm: 5\nlength_mm: 10\nbraid_angle_deg: 45\n"
          "wire_diameter_mm: 0.04\nmaterial:\n  youngs_modulus_GPa: 225\n  shear_modulus_GPa: 98\n"
          "  density_kg_m3: 9130\nelement_length_mm: 1.0\n");
    ASSERT_EQ(run(kBin + "/braid-geometry " + at("stent.yaml") + " -o " + at("stent.h5")).code, 0);
  }
  std::string scene(const std::string& extra = "", const std::string& cylinder = "minimum_diameter_mm: 3.0") {
    return write("scene.yaml",
                 "scene: radial-force\nstent: stent.h5\n"
                 "cylinder: {initial_diameter_mm: 5.2, " + cylinder + ", chronic_diameter_mm: 4.0}\n"
                 "procedure: {settle_duration_s: 0.005, loading_duration_s: 0.05, hold_duration_s: 0.005, "
                 "unloading_duration_s: 0.05, samples_per_phase: 21}\n"
                 "solver: {mass_scaling: 1000}\n" + extra);
  }
  // Shorter procedures (under a second per run) for the checkpoint tests, which run each
  // scene three times.  run_sigterm signals 0.1 s after the output was opened, so a run
  // must last several times that (flexural 0.025 s ramps, radial force 0.02 s ramps).
  std::string short_radial(const std::string& name = "short_rf.yaml", const std::string& extra = "") {
    return write(name,
                 "scene: radial-force\nstent: stent.h5\n"
                 "cylinder: {initial_diameter_mm: 5.2, minimum_diameter_mm: 3.0, chronic_diameter_mm: 4.0}\n"
                 "procedure: {settle_duration_s: 0.002, loading_duration_s: 0.02, hold_duration_s: 0.002, "
                 "unloading_duration_s: 0.02, samples_per_phase: 8}\n"
                 "solver: {mass_scaling: 1000}\n" + extra);
  }
  std::string short_flexural() {
    return write("short_flex.yaml",
                 "scene: flexural-rigidity\nstent: stent.h5\nbending: {end_angle_deg: 10, clamp_length_mm: 0.5}\n"
                 "procedure: {settle_duration_s: 0.002, loading_duration_s: 0.025, hold_duration_s: 0.002, "
                 "unloading_duration_s: 0.025, samples_per_phase: 6}\nsolver: {mass_scaling: 1000}\n");
  }
  static std::string csv_of(const std::string& h5) { return h5.substr(0, h5.size() - 3) + ".csv"; }
  // An interrupted run: exit 1 naming the checkpoint, which exists; no result, no .part.
  void expect_stopped(const braid_test::CmdResult& r, const std::string& out, bool csv) {
    EXPECT_EQ(r.code, 1) << r.err;
    EXPECT_NE(r.err.find("checkpoint written to " + out + ".ckpt"), std::string::npos) << r.err;
    EXPECT_TRUE(fs::exists(out + ".ckpt"));
    EXPECT_FALSE(fs::exists(out));
    EXPECT_FALSE(fs::exists(out + ".part"));
    if (csv) {
      EXPECT_FALSE(fs::exists(csv_of(out)));
    }
  }
  // The uninterrupted reference run into full.h5: it finishes without a checkpoint left
  // and is long enough to be stopped twice.
  void run_full(const std::string& sc, long& steps) {
    const auto full = run(kBin + "/braid-sim " + sc + " -o " + at("full.h5") + " --threads 1 -q");
    ASSERT_EQ(full.code, 0) << full.err;
    EXPECT_FALSE(fs::exists(at("full.h5.ckpt")));
    steps = braid::H5Reader(at("full.h5")).attr_int("/", "steps");
    ASSERT_GT(steps, 1000);
  }
  // The scene `sc` run to `out` in legs: stopped after each of `stops` steps, then
  // restarted to the end.
  void run_split(const std::string& sc, const std::string& out, const std::vector<long>& stops, bool csv) {
    const std::string cmd = kBin + "/braid-sim " + sc + " -o " + out + " --threads 1 -q";
    for (size_t k = 0; k < stops.size(); ++k) {
      SCOPED_TRACE("leg " + std::to_string(k));
      expect_stopped(run(cmd + (k ? " --restart" : "") + " --stop-after-steps " + std::to_string(stops[k])), out, csv);
    }
    const auto r = run(cmd + " --restart");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_FALSE(fs::exists(out + ".ckpt"));
  }
  // braid-sim on `sc` to `out` in the background (stderr to err.txt); `path` is waited
  // for (at most 10 s), then 0.1 s more.
  void start_and_wait(const std::string& sc, const std::string& out, const std::string& path, pid_t& pid) {
    const std::string cmd = "exec " + kBin + "/braid-sim " + sc + " -o " + out + " --threads 1 -q 2> " + at("err.txt");
    pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
    for (int i = 0; i < 1000 && !fs::exists(path); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  // The scene `sc` to `out`, SIGTERM a little after its output was opened (the handler is
  // installed by then), then restarted to the end.
  void run_sigterm(const std::string& sc, const std::string& out, bool csv) {
    pid_t pid = 0;
    start_and_wait(sc, out, out + ".part", pid);
    ASSERT_EQ(kill(pid, SIGTERM), 0);
    int st = 0;
    ASSERT_EQ(waitpid(pid, &st, 0), pid);
    ASSERT_TRUE(WIFEXITED(st)) << "killed by the signal instead of exiting cleanly";
    std::ifstream in(at("err.txt"));
    std::stringstream err;
    err << in.rdbuf();
    expect_stopped({WEXITSTATUS(st), err.str()}, out, csv);
    EXPECT_NE(err.str().find("signal 15"), std::string::npos) << err.str();
    const auto r = run(kBin + "/braid-sim " + sc + " -o " + out + " --threads 1 -q --restart");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_FALSE(fs::exists(out + ".ckpt"));
  }
  // The scene `sc` (with frequent periodic checkpoints) to `out`, SIGKILL after its first
  // checkpoint, then restarted from the last one to the end.
  void run_killed(const std::string& sc, const std::string& out) {
    pid_t pid = 0;
    start_and_wait(sc, out, out + ".ckpt", pid);
    ASSERT_EQ(kill(pid, SIGKILL), 0);
    int st = 0;
    ASSERT_EQ(waitpid(pid, &st, 0), pid);
    ASSERT_TRUE(WIFSIGNALED(st)) << "finished before it was killed";
    ASSERT_TRUE(fs::exists(out + ".ckpt"));
    EXPECT_FALSE(fs::exists(out));
    const auto r = run(kBin + "/braid-sim " + sc + " -o " + out + " --threads 1 -q --restart");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_FALSE(fs::exists(out + ".ckpt"));
    EXPECT_FALSE(fs::exists(out + ".part"));
  }
  static bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
  // Every dataset (frames included) and the named root attributes of two bench files,
  // bitwise; wall_time is not compared.
  static void expect_same_bench(const std::string& a, const std::string& b, const std::vector<std::string>& attrs) {
    braid::H5Reader ra(a), rb(b);
    ASSERT_EQ(ra.members("/"), rb.members("/"));
    for (const auto& d : ra.members("/")) {
      if (d == "frames") {
        ASSERT_EQ(ra.members("/frames"), rb.members("/frames"));
        for (const auto& f : ra.members("/frames")) {
          const std::string g = "/frames/" + f;
          EXPECT_EQ(ra.doubles(g + "/position"), rb.doubles(g + "/position")) << g;
          EXPECT_TRUE(same_bits(ra.attr_double(g, "time"), rb.attr_double(g, "time"))) << g;
        }
      } else if (d == "phase") {
        EXPECT_EQ(ra.strings("/phase"), rb.strings("/phase"));
      } else if (d == "contacts") {
        EXPECT_EQ(ra.ints("/contacts"), rb.ints("/contacts"));
      } else {
        EXPECT_EQ(ra.doubles("/" + d), rb.doubles("/" + d)) << d;
      }
    }
    EXPECT_EQ(ra.attr_int("/", "steps"), rb.attr_int("/", "steps"));
    for (const auto& n : attrs)
      EXPECT_TRUE(same_bits(ra.attr_double("/", n), rb.attr_double("/", n)))
          << n << ": " << ra.attr_double("/", n) << " vs " << rb.attr_double("/", n);
  }
  static std::string text(const std::string& path) {
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }
};

}  // namespace

TEST_F(BenchCli, RadialForceRisesAndStentLengthensAsCrimped) {
  make_stent();
  const auto r = run(kBin + "/braid-sim " + scene() + " -o " + at("bench.h5") + " --threads 1");
  ASSERT_EQ(r.code, 0) << r.err;
  ASSERT_TRUE(braid_test::fs::exists(at("bench.csv")));
  braid::H5Reader h(at("bench.h5"));
  h.expect_kind("bench");
  const auto D = h.doubles("/diameter"), F = h.doubles("/radial_force"), L = h.doubles("/length"),
             Dm = h.doubles("/mean_diameter"), p = h.doubles("/pressure");
  const auto phase = h.strings("/phase");
  ASSERT_EQ(D.size(), 42u);
  ASSERT_EQ(phase.size(), 42u);
  EXPECT_EQ(phase.front(), "loading");
  EXPECT_EQ(phase.back(), "unloading");
  for (size_t k = 0; k < F.size(); ++k) {
    EXPECT_GE(F[k], 0) << k;
    EXPECT_GE(p[k], 0) << k;
  }
  // loading: no force above the stent, a force that grows as the diameter shrinks
  EXPECT_EQ(F[0], 0);
  // sample k of a phase sits at D = 5.2 -/+ 0.11 k mm; contact starts near 4.98 mm
  const size_t atmin = 20;
  EXPECT_NEAR(D[atmin], 3.0e-3, 1e-9);
  double early = 0, late = 0;
  for (size_t k = 3; k < 8; ++k) early += F[k] / 5;      // D = 4.87 ... 4.43 mm
  for (size_t k = 13; k < 21; ++k) late += F[k] / 8;     // D = 3.77 ... 3.00 mm
  EXPECT_GT(early, 1e-3);                                // tens of mN for twelve 40 um wires
  EXPECT_GT(late, 1.1 * early);                          // measured: 19.8 vs 16.1 mN
  // least-squares slope dF/dD over the loading samples in contact is negative
  double sd = 0, sf = 0, sdd = 0, sdf = 0;
  const int nfit = 18;
  for (size_t k = 3; k < 21; ++k) {
    sd += D[k];
    sf += F[k];
    sdd += D[k] * D[k];
    sdf += D[k] * F[k];
  }
  EXPECT_LT((nfit * sdf - sd * sf) / (nfit * sdd - sd * sd), 0);
  EXPECT_GT(F[21], 0);  // the force held at the minimum (first unloading sample)
  // foreshortening: with constant wire length and turns, D ~ sin(beta), L ~ cos(beta);
  // measured wire-centre diameter and length at the minimum vs the settled state
  const double L0 = h.attr_double("/", "settled_length"), D0 = h.attr_double("/", "settled_mean_diameter");
  const double b0 = h.attr_double("/", "braid_angle");
  const double sb = Dm[atmin] / D0 * std::sin(b0);
  const double L_theory = L0 * std::sqrt(1 - sb * sb) / std::cos(b0);
  EXPECT_GT(L[atmin], L0 * 1.05);                 // crimping lengthens the braid
  EXPECT_NEAR(L[atmin] / L_theory, 1.0, 0.06);    // within 6 % of the kinematics (measured: see docs/bench_tests.md)
  // the chronic outward force at 4 mm is reported and is below the loading force there
  const double cof = h.attr_double("/", "chronic_outward_force"), rrf = h.attr_double("/", "radial_resistive_force");
  EXPECT_GE(cof, 0);
  EXPECT_GT(rrf, 0);
  EXPECT_LE(cof, rrf * 1.05);
}

TEST_F(BenchCli, BadSceneExits2NamingTheKey) {
  make_stent();
  struct Case {
    std::string extra, cylinder, key;
  } cases[] = {{"typo_key: 1\n", "minimum_diameter_mm: 3.0", "typo_key"},
               {"", "minimum_diameter_mm: 6.0", "minimum_diameter_mm"},
               {"", "minimum_diameter_mm: 3.0, final_diameter_mm: 2.0", "final_diameter_mm"},
               {"contact: {cylinder: {mu_stick: -1}}\n", "minimum_diameter_mm: 3.0", "mu_stick"},
               {"", "minimum_diameter_mm: 3.0, wall_mm: 1", "wall_mm"},
               {"output: {checkpoint_every_s: 10}\n", "minimum_diameter_mm: 3.0", "checkpoint_every_s"},
               {"output: {checkpoint_every_wall_s: 0}\n", "minimum_diameter_mm: 3.0", "checkpoint_every_wall_s"}};
  for (const auto& c : cases) {
    const auto r = run(kBin + "/braid-sim " + scene(c.extra, c.cylinder) + " -o " + at("bad.h5"));
    EXPECT_EQ(r.code, 2) << c.extra << c.cylinder << r.err;
    EXPECT_NE(r.err.find(c.key), std::string::npos) << r.err;
    EXPECT_FALSE(braid_test::fs::exists(at("bad.h5")));
    EXPECT_FALSE(braid_test::fs::exists(at("bad.h5.part")));
    EXPECT_FALSE(braid_test::fs::exists(at("bad.csv")));
  }
  const auto a = run(kBin + "/braid-sim " + scene() + " -o " + at("bad.h5") + " --sdf x.h5");
  EXPECT_EQ(a.code, 2) << a.err;
}

TEST_F(BenchCli, FlexuralMomentsBalanceAndDoTheStoredWork) {
  make_stent();
  write("flex.yaml",
        "scene: flexural-rigidity\nstent: stent.h5\nbending: {end_angle_deg: 10, clamp_length_mm: 0.5}\n"
        "procedure: {settle_duration_s: 0.002, loading_duration_s: 0.03, hold_duration_s: 0.002, "
        "unloading_duration_s: 0.03, samples_per_phase: 11}\nsolver: {mass_scaling: 1000}\n");
  const auto r = run(kBin + "/braid-sim " + at("flex.yaml") + " -o " + at("flex.h5") + " --threads 1");
  ASSERT_EQ(r.code, 0) << r.err;
  braid::H5Reader h(at("flex.h5"));
  h.expect_kind("bench");
  EXPECT_EQ(h.attr_string("/", "scene_kind"), "flexural-rigidity");
  const auto k = h.doubles("/curvature"), M = h.doubles("/moment"), mp = h.doubles("/moment_proximal"),
             md = h.doubles("/moment_distal"), U = h.doubles("/strain");
  ASSERT_EQ(k.size(), 22u);
  for (size_t i = 1; i < 11; ++i) {
    EXPECT_NEAR(md[i], -mp[i], 0.01 * std::abs(md[i])) << i;  // the ends balance
    EXPECT_GT(M[i], M[i - 1]) << i;                          // moment grows with curvature
  }
  // work of the two end moments, trapezoidal in the end angle phi = kappa L0 / 2, against
  // the strain energy stored: at least that, and the rest (friction, damping, kinetic) is
  // a small part (measured 1.13)
  const double L0 = h.attr_double("/", "clamp_distance");
  double work = 0;
  for (size_t i = 1; i < 11; ++i) work += 0.5 * (M[i] + M[i - 1]) * (k[i] - k[i - 1]) * L0;  // 2 ends x dphi
  EXPECT_GT(work / (U[10] - U[0]), 1.0) << work << " vs " << U[10] - U[0];
  EXPECT_LT(work / (U[10] - U[0]), 1.25) << work << " vs " << U[10] - U[0];
  const double ei = h.attr_double("/", "flexural_rigidity");
  EXPECT_GT(ei, 1e-7);   // measured 1.6e-6 N m^2
  EXPECT_LT(ei, 1e-5);
  // a bad key exits 2
  write("bad.yaml", "scene: flexural-rigidity\nstent: stent.h5\nbending: {end_angle_deg: 90}\n"
                    "procedure: {loading_duration_s: 0.01, unloading_duration_s: 0.01}\n");
  const auto b = run(kBin + "/braid-sim " + at("bad.yaml") + " -o " + at("bad.h5"));
  EXPECT_EQ(b.code, 2);
  EXPECT_NE(b.err.find("end_angle_deg"), std::string::npos) << b.err;
  write("bad_output.yaml", "scene: flexural-rigidity\nstent: stent.h5\nbending: {end_angle_deg: 10}\n"
                           "procedure: {loading_duration_s: 0.01, unloading_duration_s: 0.01}\n"
                           "output: {checkpoint_every_wall_s: -1}\n");
  const auto o = run(kBin + "/braid-sim " + at("bad_output.yaml") + " -o " + at("bad.h5"));
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("checkpoint_every_wall_s"), std::string::npos) << o.err;
}

TEST_F(BenchCli, RadialForceStopsAndRestartsBitwise) {
  make_stent();
  const std::string sc = short_radial();
  long steps = 0;
  run_full(sc, steps);
  if (HasFatalFailure()) return;
  const std::vector<std::string> attrs = {"settled_length",        "settled_mean_diameter",    "chronic_outward_force",
                                          "radial_resistive_force", "max_kinetic_strain_ratio"};
  // stopped twice (the second leg restarts from a restarted run), then to the end
  run_split(sc, at("split.h5"), {steps / 3, 2 * steps / 3}, true);
  expect_same_bench(at("full.h5"), at("split.h5"), attrs);
  EXPECT_TRUE(text(at("full.csv")) == text(at("split.csv"))) << "the CSV files differ";
  // interrupted by SIGTERM wherever it happens to be
  run_sigterm(sc, at("term.h5"), true);
  expect_same_bench(at("full.h5"), at("term.h5"), attrs);
  EXPECT_TRUE(text(at("full.csv")) == text(at("term.csv"))) << "the CSV files differ";
  // killed outright: the restart continues from the last periodic checkpoint
  run_killed(short_radial("periodic.yaml", "output: {checkpoint_every_wall_s: 0.05}\n"), at("killed.h5"));
  expect_same_bench(at("full.h5"), at("killed.h5"), attrs);
  EXPECT_TRUE(text(at("full.csv")) == text(at("killed.csv"))) << "the CSV files differ";
  // no checkpoint to restart from: exit 2 naming it
  const auto none = run(kBin + "/braid-sim " + sc + " -o " + at("none.h5") + " -q --restart");
  EXPECT_EQ(none.code, 2) << none.err;
  EXPECT_NE(none.err.find("none.h5.ckpt"), std::string::npos) << none.err;
  EXPECT_FALSE(fs::exists(at("none.h5")));
}

// A checkpoint belongs to the inputs that wrote it: after the scene was edited, or the
// stent regenerated, a restart exits 2 naming the checkpoint and what changed, writes no
// output and keeps the checkpoint; with the inputs restored it continues.  --resume sets
// such a checkpoint aside and runs from the start.
TEST_F(BenchCli, RestartRefusesACheckpointOfOtherInputs) {
  make_stent();
  const std::string sc = short_radial();
  const auto stop = run(kBin + "/braid-sim " + sc + " -o " + at("r.h5") + " -q --threads 1 --stop-after-steps 200");
  ASSERT_EQ(stop.code, 1) << stop.err;
  ASSERT_TRUE(fs::exists(at("r.h5.ckpt")));
  const std::string original = text(sc);
  write("short_rf.yaml", original + "contact: {cylinder: {mu_stick: 0.2}}\n");
  const auto edited = run(kBin + "/braid-sim " + sc + " -o " + at("r.h5") + " -q --threads 1 --restart");
  EXPECT_EQ(edited.code, 2) << edited.err;
  EXPECT_NE(edited.err.find("r.h5.ckpt"), std::string::npos) << edited.err;
  EXPECT_NE(edited.err.find("checkpoint written for other inputs; changed since: scene."), std::string::npos)
      << edited.err;
  EXPECT_FALSE(fs::exists(at("r.h5")));
  EXPECT_TRUE(fs::exists(at("r.h5.ckpt")));
  // the scene restored, the stent regenerated with other elements: the stent is named
  write("short_rf.yaml", original);
  const std::string stent_yaml = text(at("stent.yaml"));
  write("stent.yaml", std::string(stent_yaml).replace(stent_yaml.find("element_length_mm: 1.0"), 22,
                                                      "element_length_mm: 0.9"));
  ASSERT_EQ(run(kBin + "/braid-geometry " + at("stent.yaml") + " -o " + at("stent.h5")).code, 0);
  const auto regenerated = run(kBin + "/braid-sim " + sc + " -o " + at("r.h5") + " -q --threads 1 --restart");
  EXPECT_EQ(regenerated.code, 2) << regenerated.err;
  EXPECT_NE(regenerated.err.find("changed since: stent (" + at("stent.h5") + ")."), std::string::npos)
      << regenerated.err;
  EXPECT_FALSE(fs::exists(at("r.h5")));
  // both restored: the restart goes through
  write("stent.yaml", stent_yaml);
  ASSERT_EQ(run(kBin + "/braid-geometry " + at("stent.yaml") + " -o " + at("stent.h5")).code, 0);
  const auto restored = run(kBin + "/braid-sim " + sc + " -o " + at("r.h5") + " -q --threads 1 --restart");
  EXPECT_EQ(restored.code, 0) << restored.err;
  EXPECT_TRUE(fs::exists(at("r.h5")));
  // --resume (the workflow's): a checkpoint of the edited scene's predecessor is moved to
  // <out>.ckpt.stale with a warning (even with -q) and the test runs from the start, to
  // the same file as a fresh run of the edited scene
  ASSERT_EQ(run(kBin + "/braid-sim " + sc + " -o " + at("s.h5") + " -q --threads 1 --stop-after-steps 200").code, 1);
  write("short_rf.yaml", original + "contact: {cylinder: {mu_stick: 0.2}}\n");
  const auto resumed = run(kBin + "/braid-sim " + sc + " -o " + at("s.h5") + " -q --threads 1 --resume");
  EXPECT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("s.h5.ckpt was written for other inputs (changed since: scene); moved to"),
            std::string::npos) << resumed.err;
  EXPECT_TRUE(fs::exists(at("s.h5.ckpt.stale")));
  EXPECT_FALSE(fs::exists(at("s.h5.ckpt")));
  ASSERT_EQ(run(kBin + "/braid-sim " + sc + " -o " + at("t.h5") + " -q --threads 1").code, 0);
  expect_same_bench(at("t.h5"), at("s.h5"), {"settled_length", "settled_mean_diameter"});
}

TEST_F(BenchCli, FlexuralStopsAndRestartsBitwise) {
  make_stent();
  const std::string sc = short_flexural();
  long steps = 0;
  run_full(sc, steps);
  if (HasFatalFailure()) return;
  const std::vector<std::string> attrs = {"flexural_rigidity", "flexural_rigidity_secant", "clamp_distance"};
  run_split(sc, at("split.h5"), {steps / 3, 2 * steps / 3}, false);
  expect_same_bench(at("full.h5"), at("split.h5"), attrs);
  run_sigterm(sc, at("term.h5"), false);
  expect_same_bench(at("full.h5"), at("term.h5"), attrs);
  // a flexural checkpoint given to the radial-force scene is refused by its scene kind
  const auto f = run(kBin + "/braid-sim " + sc + " -o " + at("f.h5") + " -q --stop-after-steps 100");
  expect_stopped(f, at("f.h5"), false);
  fs::copy_file(at("f.h5.ckpt"), at("rf.h5.ckpt"));
  const auto other = run(kBin + "/braid-sim " + short_radial() + " -o " + at("rf.h5") + " -q --restart");
  EXPECT_EQ(other.code, 2) << other.err;
  EXPECT_NE(other.err.find("flexural-rigidity"), std::string::npos) << other.err;
  EXPECT_FALSE(fs::exists(at("rf.h5")));
}

TEST_F(BenchCli, InstabilityCheckpointsTheLastAcceptedState) {
  make_stent();
  // an explicit step far above the stability bound, forced: NaN within a few steps
  for (const std::string& sc : {short_radial(), short_flexural()}) {
    SCOPED_TRACE(sc);
    std::string t = text(sc);
    const std::string solver = "solver: {mass_scaling: 1000}";
    t.replace(t.find(solver), solver.size(),
              "solver: {mass_scaling: 1000, integrator: {mode: fixed, dt_s: 2.0e-4, allow_unstable: true}}");
    const std::string out = at("unstable.h5");
    const auto r = run(kBin + "/braid-sim " + write("unstable.yaml", t) + " -o " + out + " --threads 1 -q");
    EXPECT_EQ(r.code, 3) << r.err;
    for (const char* n : {"numerical instability", "before sample time", "checkpointed to", "no result written"})
      EXPECT_NE(r.err.find(n), std::string::npos) << n << " missing in: " << r.err;
    EXPECT_FALSE(fs::exists(out));
    EXPECT_FALSE(fs::exists(out + ".part"));
    ASSERT_TRUE(fs::exists(out + ".ckpt"));
    // the state is finite (x, q, v, w of every node: the integrator accepts no other);
    // the energy tallies of that last step may have overflowed
    braid::H5Reader ck(out + ".ckpt");
    const std::vector<double> st = ck.doubles("/integrator");
    ASSERT_GT(st.size(), 11u);
    const size_t nodes = static_cast<size_t>(st[1]);
    ASSERT_GE(st.size(), 11 + 25 * nodes);
    for (size_t i = 0; i < nodes; ++i)
      for (size_t j = 0; j < 13; ++j) ASSERT_TRUE(std::isfinite(st[11 + 25 * i + j])) << "node " << i << " value " << j;
    fs::remove(out + ".ckpt");
  }
}
