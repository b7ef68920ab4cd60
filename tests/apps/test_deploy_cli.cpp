// braid-sim `scene: deployment` end to end on a tiny stent (6 wires, 1 mm elements, mass
// scaled) in a straight artery: the crimped stent lies inside the catheter, the released
// stent expands towards the wall, stored energy falls during release, a run stopped
// mid-way and restarted from its checkpoint ends bitwise identical to an uninterrupted
// run (and refuses a checkpoint once the scene was edited; --resume sets it aside and
// starts again), a crimp shared by two
// curvatures gives each the run it would have had alone, the damping multiplies the
// masses the scene says (scaled, real or modal; the relaxation's own), a catheter that
// still touches nodes when its withdrawal ends is reported, and bad scenes exit 2 naming
// the key with no output left behind; frames in the relaxation are the states a looser
// relaxation criterion would have ended in; the catheter is pulled on until it lets go.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <hdf5.h>

#include "cli_util.h"
#include "io/h5.h"
#include "io/version.h"

namespace {

const std::string kBin = BRAID_BIN_DIR;

class DeployCli : public braid_test::ScratchTest {
 protected:
  // Stent, straight artery (4 mm) and its SDF in the scratch directory.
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
  // `extra`: more top-level keys; `procedure`: more procedure keys (", key: value");
  // `catheter`: more catheter keys (", key: value").
  std::string scene(const std::string& extra = "", const std::string& procedure = "",
                    const std::string& solver = "mass_scaling: 1000", const std::string& catheter = "") {
    return write("scene.yaml", std::string(
                 "scene: deployment\nstent: stent.h5\nartery: artery.h5\nsdf: sdf.h5\n"
                 "catheter: {initial_diameter_mm: 5.0, crimped_diameter_mm: 0.7" + catheter + "}\n"
                 "procedure: {crimp_duration_s: 0.01, bend_duration_s: 0.002, deploy_duration_s: 0.015, "
                 "relax_max_s: 0.005" + procedure + "}\n"
                 "solver: {" + solver + "}\n") +
                 (extra.find("output:") == std::string::npos ? "output: {history_every_steps: 50}\n" : "") +
                     extra);
  }
  static std::vector<double> radii(const braid::H5Reader& r, const std::string& frame) {
    const auto x = r.doubles("/frames/" + frame + "/position");
    std::vector<double> rho;
    for (size_t i = 0; i + 2 < x.size(); i += 3) rho.push_back(std::hypot(x[i], x[i + 1]));
    return rho;
  }
  static std::string frame_with_label(const braid::H5Reader& r, const std::string& label) {
    for (const auto& f : r.members("/frames"))
      if (r.attr_string("/frames/" + f, "label") == label) return f;
    return "";
  }
  /// The smallest z of a frame's nodes: the proximal end (the straight artery lies along z).
  static double z_min(const braid::H5Reader& r, const std::string& label) {
    const auto x = r.doubles("/frames/" + frame_with_label(r, label) + "/position");
    double z = 1e9;
    for (size_t i = 2; i < x.size(); i += 3) z = std::min(z, x[i]);
    return z;
  }
  /// Two runs that differ by a term of the deployment phase only: the crimped frame and
  /// the history rows before the deployment are bitwise the same, and later rows differ.
  /// Returns the number of those rows.
  static size_t expect_same_before_deployment(const braid::H5Reader& a, const braid::H5Reader& b) {
    EXPECT_EQ(a.doubles("/frames/" + frame_with_label(a, "crimped") + "/position"),
              b.doubles("/frames/" + frame_with_label(b, "crimped") + "/position"));
    const auto phase = b.doubles("/history/phase"), ka = a.doubles("/history/kinetic"), kb = b.doubles("/history/kinetic");
    size_t before = 0;
    while (before < phase.size() && phase[before] < 2) ++before;
    EXPECT_GT(before, 10u);
    EXPECT_GT(ka.size(), before);
    if (ka.size() < before) return before;
    EXPECT_EQ(std::vector<double>(ka.begin(), ka.begin() + before), std::vector<double>(kb.begin(), kb.begin() + before));
    EXPECT_NE(ka, kb);
    return before;
  }
  /// The pusher's and the grip's tests: the scene with a rough catheter (mu 0.3, a test
  /// choice that makes the catheter's drag plain), run free (free.h5) and with `procedure`
  /// (held.h5); scene.yaml is left the held one's.
  struct FreeAndHeld {
    braid_test::CmdResult free, held;
    std::string scene;  ///< the held scene's path
  };
  FreeAndHeld run_free_and_held(const std::string& procedure) {
    FreeAndHeld r;
    r.free = run(kBin + "/braid-sim " + scene(kRoughCatheter) + " -o " + at("free.h5") + " --threads 1");
    EXPECT_EQ(r.free.code, 0) << r.free.err;
    r.scene = scene(kRoughCatheter, procedure);
    r.held = run(kBin + "/braid-sim " + r.scene + " -o " + at("held.h5") + " --threads 1");
    EXPECT_EQ(r.held.code, 0) << r.held.err;
    return r;
  }
  static constexpr const char* kRoughCatheter = "contact: {catheter: {mu_stick: 0.3}}\n";
  /// The scene `sc` stopped after 5000 steps (mid-deployment) and restarted (split.h5)
  /// gives `whole`'s frames and the history `columns`, bitwise.
  void expect_restart_bitwise(const std::string& sc, const braid::H5Reader& whole,
                              const std::vector<std::string>& columns) {
    const auto half = run(kBin + "/braid-sim " + sc + " -o " + at("split.h5") + " --threads 1 --stop-after-steps 5000");
    ASSERT_EQ(half.code, 1) << half.err;
    const auto rest = run(kBin + "/braid-sim " + sc + " -o " + at("split.h5") + " --threads 1 --restart");
    ASSERT_EQ(rest.code, 0) << rest.err;
    braid::H5Reader s(at("split.h5"));
    ASSERT_EQ(s.members("/frames"), whole.members("/frames"));
    for (const auto& k : whole.members("/frames"))
      EXPECT_EQ(whole.doubles("/frames/" + k + "/position"), s.doubles("/frames/" + k + "/position")) << k;
    for (const auto& c : columns) EXPECT_EQ(whole.doubles("/history/" + c), s.doubles("/history/" + c)) << c;
  }
  static double total(const braid::H5Reader& r, const std::string& frame) {
    double e = 0;
    for (const char* k : {"energy_stretch", "energy_bend", "energy_twist"})
      for (double v : r.doubles("/frames/" + frame + "/" + k)) e += v;
    return e;
  }
};

}  // namespace

TEST_F(DeployCli, CrimpsDeploysAndRestartsBitwise) {
  make_inputs();
  const std::string sc = scene();
  const auto full = run(kBin + "/braid-sim " + sc + " -o " + at("full.h5") + " --threads 1");
  ASSERT_EQ(full.code, 0) << full.err;
  braid::H5Reader r(at("full.h5"));
  r.expect_kind("simulation");
  // crimped: every node centre inside the 0.35 mm catheter (minus the wire radius, plus
  // the contact penetration allowance of a few um)
  const std::string crimped = frame_with_label(r, "crimped");
  ASSERT_FALSE(crimped.empty());
  for (double rho : radii(r, crimped)) EXPECT_LT(rho, 0.35e-3 - 0.02e-3 + 5e-6);
  // released: the deployed stent sits inside the 2 mm lumen and has expanded well past
  // the catheter
  const std::string fin = frame_with_label(r, "final");
  ASSERT_FALSE(fin.empty());
  double mean = 0;
  const auto rf = radii(r, fin);
  for (double rho : rf) {
    EXPECT_LT(rho, 2e-3 - 0.02e-3 + 10e-6);
    mean += rho / rf.size();
  }
  EXPECT_GT(mean, 2.5 * 0.35e-3);  // well past the catheter (this short mass-scaled run is not fully relaxed)
  // stored elastic energy falls as the stent is released
  const std::string d0 = frame_with_label(r, "deploy_000"), d50 = frame_with_label(r, "deploy_050"),
                    d100 = frame_with_label(r, "deploy_100");
  EXPECT_GT(total(r, d0), total(r, d50));
  EXPECT_GT(total(r, d50), total(r, d100));

  // stopped mid-deployment: exit 1, checkpoint kept, no output file that looks complete
  const auto half = run(kBin + "/braid-sim " + sc + " -o " + at("split.h5") + " --threads 1 --stop-after-steps 3000");
  ASSERT_EQ(half.code, 1) << half.err;
  EXPECT_FALSE(braid_test::fs::exists(at("split.h5")));
  EXPECT_FALSE(braid_test::fs::exists(at("split.h5.part")));
  ASSERT_TRUE(braid_test::fs::exists(at("split.h5.ckpt")));
  // the scene edited in between: the checkpoint is refused, naming it and the scene
  scene("contact: {catheter: {mu_stick: 0.05}}\n");
  const auto edited = run(kBin + "/braid-sim " + sc + " -o " + at("split.h5") + " --threads 1 --restart");
  EXPECT_EQ(edited.code, 2) << edited.err;
  EXPECT_NE(edited.err.find("split.h5.ckpt: checkpoint written for other inputs; changed since: scene"),
            std::string::npos) << edited.err;
  EXPECT_FALSE(braid_test::fs::exists(at("split.h5")));
  ASSERT_TRUE(braid_test::fs::exists(at("split.h5.ckpt")));
  ASSERT_EQ(scene(), sc);  // restored: the restart below continues bitwise
  const auto rest = run(kBin + "/braid-sim " + sc + " -o " + at("split.h5") + " --threads 1 --restart");
  ASSERT_EQ(rest.code, 0) << rest.err;
  EXPECT_FALSE(braid_test::fs::exists(at("split.h5.ckpt")));
  braid::H5Reader s(at("split.h5"));
  ASSERT_EQ(s.members("/frames"), r.members("/frames"));
  for (const auto& f : r.members("/frames")) {
    EXPECT_EQ(r.doubles("/frames/" + f + "/position"), s.doubles("/frames/" + f + "/position")) << f;
    EXPECT_EQ(r.doubles("/frames/" + f + "/energy_bend"), s.doubles("/frames/" + f + "/energy_bend")) << f;
  }
  EXPECT_EQ(r.doubles("/history/kinetic"), s.doubles("/history/kinetic"));
}

// Every checkpoint and output names the builds (git commits) that computed the run: one
// build's run names it alone, also across a restart; a checkpoint of another build is
// continued (as the workflow does after a rebuild) with a warning naming the file and both
// commits, and the output names both, in order.  A checkpoint from before the record is
// "unrecorded".
TEST_F(DeployCli, CheckpointsAndOutputsNameTheBuildsOfTheRun) {
  make_inputs();
  const std::string sim = kBin + "/braid-sim " + scene() + " --threads 1 ";
  ASSERT_EQ(run(sim + "-o " + at("a.h5") + " --stop-after-steps 2000").code, 1);
  EXPECT_EQ(braid::H5Reader(at("a.h5.ckpt")).attr_string("/", "builds"), BRAID_GIT_COMMIT);
  braid_test::fs::copy_file(at("a.h5.ckpt"), at("b.h5.ckpt"));
  braid_test::fs::copy_file(at("a.h5.ckpt"), at("c.h5.ckpt"));
  const auto same = run(sim + "-o " + at("a.h5") + " --restart");
  ASSERT_EQ(same.code, 0) << same.err;
  EXPECT_EQ(same.err.find("was written by the build"), std::string::npos) << same.err;
  EXPECT_EQ(braid::H5Reader(at("a.h5")).attr_string("/", "builds"), BRAID_GIT_COMMIT);
  // the checkpoint as another build (or none) would have written it
  auto set_builds = [](const std::string& file, const char* value) {
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    ASSERT_GE(H5Adelete(f, "builds"), 0);
    if (value) {
      const hid_t t = H5Tcopy(H5T_C_S1);
      H5Tset_size(t, std::string(value).size());
      const hid_t sp = H5Screate(H5S_SCALAR);
      const hid_t a = H5Acreate2(f, "builds", t, sp, H5P_DEFAULT, H5P_DEFAULT);
      ASSERT_GE(H5Awrite(a, t, value), 0);
      H5Aclose(a);
      H5Sclose(sp);
      H5Tclose(t);
    }
    H5Fclose(f);
  };
  set_builds(at("b.h5.ckpt"), "1111111,2222222");
  const auto other = run(sim + "-o " + at("b.h5") + " --restart");
  ASSERT_EQ(other.code, 0) << other.err;
  EXPECT_NE(other.err.find("b.h5.ckpt was written by the build of commit 2222222; this build (commit " +
                           std::string(BRAID_GIT_COMMIT) + ") continues the run"),
            std::string::npos) << other.err;
  EXPECT_EQ(braid::H5Reader(at("b.h5")).attr_string("/", "builds"),
            std::string("1111111,2222222,") + BRAID_GIT_COMMIT);
  set_builds(at("c.h5.ckpt"), nullptr);
  const auto old = run(sim + "-o " + at("c.h5") + " --restart");
  ASSERT_EQ(old.code, 0) << old.err;
  EXPECT_EQ(braid::H5Reader(at("c.h5")).attr_string("/", "builds"), std::string("unrecorded,") + BRAID_GIT_COMMIT);
  // the same run whichever build continued it
  EXPECT_EQ(braid::H5Reader(at("a.h5")).doubles("/history/kinetic"), braid::H5Reader(at("b.h5")).doubles("/history/kinetic"));
}

// --resume (what the workflow passes): without a checkpoint a run from the start; with a
// checkpoint of the same inputs a restart (bitwise); with one of other inputs (the scene
// edited) the checkpoint is moved to <out>.ckpt.stale with a warning and the run starts
// from the beginning, bitwise a fresh run of the edited scene.
TEST_F(DeployCli, ResumeContinuesItsOwnCheckpointAndSetsAsideAStaleOne) {
  make_inputs();
  const std::string sc = scene();
  auto state = [this](const std::string& file) { return braid::H5Reader(at(file)).doubles("/integrator"); };
  const std::string sim = kBin + "/braid-sim " + sc + " --threads 1 ";
  // reference checkpoints: fresh runs stopped after 2,000 and 4,000 steps
  ASSERT_EQ(run(sim + "-o " + at("ref2.h5") + " --stop-after-steps 2000").code, 1);
  ASSERT_EQ(run(sim + "-o " + at("ref4.h5") + " --stop-after-steps 4000").code, 1);
  // no checkpoint: --resume runs from the start
  const auto fresh = run(sim + "-o " + at("a.h5") + " --resume --stop-after-steps 2000");
  ASSERT_EQ(fresh.code, 1) << fresh.err;
  EXPECT_EQ(fresh.err.find("restarted from"), std::string::npos) << fresh.err;
  EXPECT_EQ(state("a.h5.ckpt"), state("ref2.h5.ckpt"));
  // its own checkpoint: continued
  const auto own = run(sim + "-o " + at("a.h5") + " --resume --stop-after-steps 4000");
  ASSERT_EQ(own.code, 1) << own.err;
  EXPECT_NE(own.err.find("restarted from " + at("a.h5.ckpt")), std::string::npos) << own.err;
  const std::vector<double> at4 = state("a.h5.ckpt");
  EXPECT_EQ(at4, state("ref4.h5.ckpt"));
  EXPECT_FALSE(braid_test::fs::exists(at("a.h5.ckpt.stale")));
  // the scene edited: --restart refuses, --resume sets the checkpoint aside and starts again
  const std::string edited = scene("contact: {catheter: {mu_stick: 0.05}}\n");
  ASSERT_EQ(edited, sc);
  ASSERT_EQ(run(sim + "-o " + at("b.h5") + " --stop-after-steps 2000").code, 1);  // the edited scene, fresh
  EXPECT_EQ(run(sim + "-o " + at("a.h5") + " --restart --stop-after-steps 6000").code, 2);
  const auto stale = run(sim + "-o " + at("a.h5") + " --resume --stop-after-steps 2000");
  ASSERT_EQ(stale.code, 1) << stale.err;
  EXPECT_NE(stale.err.find("warning: " + at("a.h5.ckpt") + " was written for other inputs (changed since: scene"),
            std::string::npos) << stale.err;
  EXPECT_NE(stale.err.find("moved to " + at("a.h5.ckpt.stale") + ", running from the start"), std::string::npos)
      << stale.err;
  ASSERT_TRUE(braid_test::fs::exists(at("a.h5.ckpt.stale")));
  EXPECT_EQ(state("a.h5.ckpt.stale"), at4);  // the old run's checkpoint, kept
  EXPECT_EQ(state("a.h5.ckpt"), state("b.h5.ckpt"));
  EXPECT_NE(state("a.h5.ckpt"), state("ref2.h5.ckpt"));  // the edit matters within 2,000 steps
  // to the end: the output is complete and the checkpoint gone
  const auto end = run(sim + "-o " + at("a.h5") + " --resume");
  ASSERT_EQ(end.code, 0) << end.err;
  EXPECT_TRUE(braid_test::fs::exists(at("a.h5")));
  EXPECT_FALSE(braid_test::fs::exists(at("a.h5.ckpt")));
  // --restart and --resume together: a usage error
  EXPECT_EQ(run(sim + "-o " + at("c.h5") + " --restart --resume").code, 2);
}

// The crimp does not depend on the artery's curvature (the straight catheter is anchored
// at s = 0 with the artery file's tangent there, exact for the generated family): one
// crimp file serves both curvatures, and each run from it is bitwise the whole run.
TEST_F(DeployCli, SharedCrimpGivesEachCurvatureItsWholeRunBitwise) {
  make_inputs();
  write("bent.yaml",
        "kind: artery\ncurvature_per_mm: 0.08\narc_length_mm: 22\ndiameter_mm: 4\n"
        "proximal_length_mm: 15\ndistal_length_mm: 15\n");
  write("wide.yaml",
        "kind: artery\ncurvature_per_mm: 0.08\narc_length_mm: 22\ndiameter_mm: 6\n"
        "proximal_length_mm: 15\ndistal_length_mm: 15\n");
  for (const char* a : {"bent", "wide"}) {
    const std::string n(a);
    ASSERT_EQ(run(kBin + "/braid-geometry " + at(n + ".yaml") + " -o " + at(n + ".h5")).code, 0);
    ASSERT_EQ(run(kBin + "/braid-sdf " + at(n + ".h5") + " -o " + at(n + "_sdf.h5") + " --cell-mm 0.5").code, 0);
  }
  const std::string sc = scene();
  const std::string bent = " --artery " + at("bent.h5") + " --sdf " + at("bent_sdf.h5");
  // the crimp alone, in the straight artery's catheter: a crimp file, nothing else
  const auto cr = run(kBin + "/braid-sim " + sc + " -o " + at("crimp.h5") + " --threads 1 --crimp-only");
  ASSERT_EQ(cr.code, 0) << cr.err;
  braid::H5Reader c(at("crimp.h5"));
  c.expect_kind("crimp");
  EXPECT_FALSE(braid_test::fs::exists(at("crimp.h5.ckpt")));
  for (const std::string& extra : {std::string(""), bent}) {
    const std::string tag = extra.empty() ? "straight" : "bent";
    const auto whole = run(kBin + "/braid-sim " + sc + " -o " + at(tag + "_whole.h5") + " --threads 1" + extra);
    ASSERT_EQ(whole.code, 0) << whole.err;
    const auto shared = run(kBin + "/braid-sim " + sc + " -o " + at(tag + "_shared.h5") + " --threads 1" + extra +
                            " --from-crimp " + at("crimp.h5"));
    ASSERT_EQ(shared.code, 0) << shared.err;
    braid::H5Reader w(at(tag + "_whole.h5")), s(at(tag + "_shared.h5"));
    ASSERT_EQ(s.members("/frames"), w.members("/frames")) << tag;
    for (const auto& f : w.members("/frames")) {
      EXPECT_EQ(w.doubles("/frames/" + f + "/position"), s.doubles("/frames/" + f + "/position")) << tag << f;
      EXPECT_EQ(w.doubles("/frames/" + f + "/triad"), s.doubles("/frames/" + f + "/triad")) << tag << f;
    }
    EXPECT_EQ(w.doubles("/history/kinetic"), s.doubles("/history/kinetic")) << tag;
    EXPECT_EQ(s.attr_string("/", "crimp_file"), at("crimp.h5"));
    EXPECT_EQ(w.attr_string("/", "crimp_file"), "");
  }
  // the two curvatures did deploy differently (the test would pass trivially otherwise)
  braid::H5Reader a(at("straight_whole.h5")), b(at("bent_whole.h5"));
  EXPECT_NE(a.doubles("/frames/" + frame_with_label(a, "final") + "/position"),
            b.doubles("/frames/" + frame_with_label(b, "final") + "/position"));
  EXPECT_EQ(a.doubles("/frames/" + frame_with_label(a, "crimped") + "/position"),
            b.doubles("/frames/" + frame_with_label(b, "crimped") + "/position"));

  // refused, exit 2, no output: another scene text, and an artery whose lumen changes the
  // catheter's opening radius
  scene("contact: {catheter: {mu_stick: 0.05}}\n");
  const auto edited = run(kBin + "/braid-sim " + sc + " -o " + at("x.h5") + " --from-crimp " + at("crimp.h5"));
  EXPECT_EQ(edited.code, 2) << edited.err;
  EXPECT_NE(edited.err.find("crimp.h5: crimp file written for another crimp; differs: scene"), std::string::npos)
      << edited.err;
  ASSERT_EQ(scene(), sc);
  const auto wide = run(kBin + "/braid-sim " + sc + " -o " + at("x.h5") + " --from-crimp " + at("crimp.h5") +
                        " --artery " + at("wide.h5") + " --sdf " + at("wide_sdf.h5"));
  EXPECT_EQ(wide.code, 2) << wide.err;
  EXPECT_NE(wide.err.find("differs: catheter"), std::string::npos) << wide.err;
  EXPECT_NE(wide.err.find("wide.h5"), std::string::npos) << wide.err;
  EXPECT_FALSE(braid_test::fs::exists(at("x.h5")));
  EXPECT_FALSE(braid_test::fs::exists(at("x.h5.part")));
  // a simulation file is not a crimp file
  const auto kind = run(kBin + "/braid-sim " + sc + " -o " + at("x.h5") + " --from-crimp " + at("bent_whole.h5"));
  EXPECT_EQ(kind.code, 2) << kind.err;
  EXPECT_NE(kind.err.find("crimp"), std::string::npos) << kind.err;
}

// The catheter is pulled until it lets go of the stent (catheter.withdrawal_extension_max_mm):
// a very rough catheter (mu 1.0) at mass scaling 1000 still touches 3 of the 90 nodes at
// the planned end of the withdrawal (measured); the withdrawal goes on at the same speed
// until none does (0.6 mm farther, measured), everything before the planned end bitwise
// the run without the extension, and a run stopped inside the extension continues bitwise.
TEST_F(DeployCli, WithdrawalGoesOnUntilTheCatheterLetsGo) {
  make_inputs();
  const std::string rough = "contact: {catheter: {mu_stick: 1.0}}\n";
  std::string sc = scene(rough, "", "mass_scaling: 1000", ", withdrawal_extension_max_mm: 0");
  const auto fixed = run(kBin + "/braid-sim " + sc + " -o " + at("fixed.h5") + " --threads 1");
  ASSERT_EQ(fixed.code, 0) << fixed.err;
  EXPECT_NE(fixed.err.find("nodes still touch the catheter at the end of its withdrawal"), std::string::npos)
      << fixed.err;
  sc = scene(rough);
  const auto pulled = run(kBin + "/braid-sim " + sc + " -o " + at("pulled.h5") + " --threads 1");
  ASSERT_EQ(pulled.code, 0) << pulled.err;
  EXPECT_NE(pulled.err.find("mm farther than planned"), std::string::npos) << pulled.err;
  EXPECT_EQ(pulled.err.find("still touch the catheter"), std::string::npos) << pulled.err;
  braid::H5Reader f(at("fixed.h5")), p(at("pulled.h5"));
  EXPECT_GT(f.attr_double("/", "nodes_touching_catheter_at_withdrawal_end"), 0);
  EXPECT_EQ(f.attr_double("/", "catheter_withdrawal_extension"), 0);
  EXPECT_EQ(p.attr_double("/", "nodes_touching_catheter_at_withdrawal_end"), 0);
  const double ext = p.attr_double("/", "catheter_withdrawal_extension");
  EXPECT_GT(ext, 0.05e-3);
  EXPECT_LT(ext, 2e-3);
  // the rows up to the planned end (0.027 s) are the same; the extended run's deployment
  // phase lasts ext / speed longer (speed = the pull-back's, from the planned tip travel)
  const auto tf = f.doubles("/history/time"), tp = p.doubles("/history/time"), ph = p.doubles("/history/phase");
  const auto kf = f.doubles("/history/kinetic"), kp = p.doubles("/history/kinetic");
  size_t planned = 0;
  while (planned < tf.size() && tf[planned] <= 0.027 + 1e-12) ++planned;
  ASSERT_GT(planned, 10u);
  ASSERT_GT(tp.size(), planned);
  EXPECT_EQ(std::vector<double>(kf.begin(), kf.begin() + planned),
            std::vector<double>(kp.begin(), kp.begin() + planned));
  double deploy_end = 0;
  for (size_t k = 0; k < ph.size(); ++k)
    if (ph[k] == 2) deploy_end = tp[k];
  EXPECT_GT(deploy_end, 0.027 + 1e-6);
  EXPECT_NEAR(p.attr_double("/", "relax_time"), tp.back() - deploy_end, 1e-9);  // the relaxation starts there
  // stopped inside the extension and restarted: bitwise the whole run.  The stop is at
  // the extension's last row before its end, the end of one of its 0.1 mm steps, where the
  // restarted run counts the touching nodes before any force evaluation has set the wall
  // (it counted 0 there, on a wall never updated, before that was fixed)
  const auto steps = p.doubles("/history/steps");
  long inside = 0;
  for (size_t k = 0; k < ph.size(); ++k)
    if (ph[k] == 2 && tp[k] > 0.027 + 1e-6 && tp[k] < deploy_end - 1e-6) inside = static_cast<long>(steps[k]);
  ASSERT_GT(inside, 0);
  const auto part = run(kBin + "/braid-sim " + sc + " -o " + at("split.h5") + " --threads 1 --stop-after-steps " +
                        std::to_string(inside));
  ASSERT_EQ(part.code, 1) << part.err;
  const auto rest = run(kBin + "/braid-sim " + sc + " -o " + at("split.h5") + " --threads 1 --restart");
  ASSERT_EQ(rest.code, 0) << rest.err;
  braid::H5Reader s(at("split.h5"));
  EXPECT_EQ(s.doubles("/history/kinetic"), kp);
  EXPECT_EQ(s.doubles("/frames/" + frame_with_label(s, "final") + "/position"),
            p.doubles("/frames/" + frame_with_label(p, "final") + "/position"));
  EXPECT_EQ(s.attr_double("/", "catheter_withdrawal_extension"), ext);
}

// procedure.pusher: a disc held behind the proximal end during the pull-back.  With a
// rough catheter (mu 0.3, a test choice that makes the drag plain) the free stent's
// proximal end is dragged proximally; with the pusher it stays where the deployment found
// it.  The pusher does not act before the deployment, and a run stopped mid-deployment
// restarts bitwise (the pusher is placed again from the checkpoint).
TEST_F(DeployCli, PusherHoldsTheProximalEndDuringPullBack) {
  make_inputs();
  const std::string rough = kRoughCatheter;
  const FreeAndHeld runs = run_free_and_held(", pusher: true");
  ASSERT_FALSE(HasFailure());
  const auto &free_run = runs.free, &held_run = runs.held;
  std::string sc = runs.scene;
  EXPECT_NE(held_run.err.find("pusher held behind the proximal end"), std::string::npos) << held_run.err;
  braid::H5Reader f(at("free.h5")), h(at("held.h5"));
  const double z0 = z_min(h, "deploy_000");
  ASSERT_NEAR(z0, -7.0e-3, 0.05e-3);  // the crimped 10 mm stent is 14 mm long, centred at 0
  // nothing changes before the deployment: the crimped frame and the crimp and bend rows
  expect_same_before_deployment(f, h);
  const auto phase = h.doubles("/history/phase");
  // free: dragged by more than 0.1 mm; held: within 10 um (the contact's penetration)
  EXPECT_LT(z_min(f, "deploy_100"), z0 - 0.1e-3);
  for (const char* l : {"deploy_025", "deploy_050", "deploy_075", "deploy_100"}) EXPECT_GT(z_min(h, l), z0 - 10e-6) << l;
  // When the withdrawal ends the catheter touches no node of either stent (the free one's
  // dragged end has left the tip), and no warning
  EXPECT_EQ(f.attr_double("/", "nodes_touching_catheter_at_withdrawal_end"), 0);
  EXPECT_EQ(h.attr_double("/", "nodes_touching_catheter_at_withdrawal_end"), 0);
  EXPECT_EQ(free_run.err.find("still touch the catheter"), std::string::npos) << free_run.err;
  EXPECT_EQ(held_run.err.find("still touch the catheter"), std::string::npos) << held_run.err;

  // the contact forces of the history (means over the interval since the previous row):
  // the catheter's in every deployment, the pusher's only with it, and only in the
  // deployment phase
  EXPECT_TRUE(f.has("/history/catheter_force"));
  EXPECT_FALSE(f.has("/history/pusher_force"));
  const auto fc = h.doubles("/history/catheter_force"), fp = h.doubles("/history/pusher_force");
  ASSERT_EQ(fc.size(), phase.size());
  ASSERT_EQ(fp.size(), phase.size());
  double crimp_max = 0, mean_c = 0, mean_p = 0;
  int n_deploy = 0, pushing = 0;
  for (size_t i = 0; i < phase.size(); ++i) {
    ASSERT_TRUE(std::isfinite(fc[i]) && std::isfinite(fp[i])) << i;
    EXPECT_GE(fc[i], 0) << i;
    EXPECT_GE(fp[i], 0) << i;
    if (phase[i] == 0) crimp_max = std::max(crimp_max, fc[i]);
    if (phase[i] != 2) {
      EXPECT_EQ(fp[i], 0) << "row " << i << ", phase " << phase[i];
    }
    if (phase[i] >= 3) {
      EXPECT_EQ(fc[i], 0) << "row " << i << ", phase " << phase[i];
    }
    if (phase[i] == 2) {
      ++n_deploy;
      mean_c += fc[i];
      mean_p += fp[i];
      pushing += fp[i] > 0;
    }
  }
  EXPECT_GT(crimp_max, 0.1);  // the catheter squeezes the stent to 0.7 mm: measured 0.48 N
  ASSERT_GT(n_deploy, 20);
  EXPECT_GT(pushing, 5);
  // Axial balance of the held stent: the pusher carries at most the catheter's sliding
  // friction (mu_slip 0.27 times its normal force; the artery's friction takes the rest),
  // averaged over the rows of a contact that comes and goes (measured 0.60).
  EXPECT_GT(mean_p, 0.1 * 0.27 * mean_c);
  EXPECT_LT(mean_p, 1.5 * 0.27 * mean_c);

  expect_restart_bitwise(sc, h, {"kinetic", "catheter_force", "pusher_force"});
  // At mass scaling 100 the rough catheter carries the free stent's proximal part along:
  // when the withdrawal ends, extended by its full 2 mm, it still touches 21 of the 90
  // nodes (measured; 16 at the planned end): counted and warned about, and the count
  // survives a checkpoint in the relaxation
  sc = scene(rough, "", "mass_scaling: 100");
  const auto carried = run(kBin + "/braid-sim " + sc + " -o " + at("carried.h5") + " --threads 1");
  ASSERT_EQ(carried.code, 0) << carried.err;
  EXPECT_NE(carried.err.find("nodes still touch the catheter at the end of its withdrawal"), std::string::npos)
      << carried.err;
  braid::H5Reader c1(at("carried.h5"));
  const double touching = c1.attr_double("/", "nodes_touching_catheter_at_withdrawal_end");
  EXPECT_GE(touching, 5);
  EXPECT_LT(touching, 90);
  EXPECT_NEAR(c1.attr_double("/", "catheter_withdrawal_extension"), 2e-3, 1e-12);
  const auto cphase = c1.doubles("/history/phase"), csteps = c1.doubles("/history/steps");
  size_t relax_row = 0;
  while (relax_row < cphase.size() && cphase[relax_row] < 3) ++relax_row;
  ASSERT_LT(relax_row + 2, cphase.size());
  const long stop = static_cast<long>(csteps[relax_row + 1]);  // a step in the relaxation
  const auto part = run(kBin + "/braid-sim " + sc + " -o " + at("carried2.h5") + " --threads 1 --stop-after-steps " +
                        std::to_string(stop));
  ASSERT_EQ(part.code, 1) << part.err;
  EXPECT_NE(part.err.find("still touch the catheter"), std::string::npos) << part.err;
  const auto resumed = run(kBin + "/braid-sim " + sc + " -o " + at("carried2.h5") + " --threads 1 --restart");
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_EQ(resumed.err.find("still touch the catheter"), std::string::npos) << resumed.err;  // said once
  braid::H5Reader c2(at("carried2.h5"));
  EXPECT_EQ(c2.doubles("/history/kinetic"), c1.doubles("/history/kinetic"));
  EXPECT_EQ(c2.attr_double("/", "nodes_touching_catheter_at_withdrawal_end"), touching);

  // the pusher's contact keys without the pusher: exit 2, naming the key
  scene("contact: {pusher: {mu_stick: 0.1}}\n");
  const auto orphan = run(kBin + "/braid-sim " + at("scene.yaml") + " -o " + at("x.h5"));
  EXPECT_EQ(orphan.code, 2) << orphan.err;
  EXPECT_NE(orphan.err.find("contact.pusher"), std::string::npos) << orphan.err;
  EXPECT_FALSE(braid_test::fs::exists(at("x.h5")));
}

// procedure.hold_proximal_mm: the delivery wire's axial grip on the stent's proximal end
// until the tip passes it (100 % deployed).  With the rough catheter of the pusher's test
// the held end stays where the deployment found it (either way: the grip is two-sided),
// the crimp and bend are bitwise the free stent's, the delivery system's force column is
// the grip's and is zero once it has let go, and a run stopped mid-deployment restarts
// bitwise (the grip's anchors are in the checkpoint).
TEST_F(DeployCli, HoldGripsTheProximalEndUntilTheTipPassesIt) {
  make_inputs();
  const FreeAndHeld runs = run_free_and_held(", hold_proximal_mm: 0.5");
  ASSERT_FALSE(HasFailure());
  const auto& held_run = runs.held;
  EXPECT_NE(held_run.err.find("proximal end held axially over 0.0005"), std::string::npos) << held_run.err;
  EXPECT_NE(held_run.err.find("the proximal end is held: "), std::string::npos) << held_run.err;
  braid::H5Reader f(at("free.h5")), h(at("held.h5"));
  expect_same_before_deployment(f, h);
  const auto phase = h.doubles("/history/phase"), time = h.doubles("/history/time");
  const double z0 = z_min(h, "deploy_000");
  ASSERT_NEAR(z0, -7.0e-3, 0.05e-3);
  EXPECT_LT(z_min(f, "deploy_075"), z0 - 0.1e-3);  // the free stent is dragged
  for (const char* l : {"deploy_025", "deploy_050", "deploy_075", "deploy_100"})
    EXPECT_NEAR(z_min(h, l), z0, 10e-6) << l;  // the grip's spring under the drag: 4.4 um measured
  // the grip's force: in the deployment only, distal on the dragged stent, none once released
  ASSERT_TRUE(h.has("/history/pusher_force"));
  const auto fp = h.doubles("/history/pusher_force");
  ASSERT_EQ(fp.size(), phase.size());
  const double t_release = h.attr_double("/frames/" + frame_with_label(h, "deploy_100"), "time");
  double mean = 0;
  int held_rows = 0, after = 0;
  for (size_t i = 1; i < phase.size(); ++i) {
    if (phase[i] != 2) {
      EXPECT_EQ(fp[i], 0) << "row " << i << ", phase " << phase[i];
    } else if (time[i - 1] >= t_release) {
      EXPECT_EQ(fp[i], 0) << "row " << i << " after the release";
      ++after;
    } else if (time[i] <= t_release) {
      mean += fp[i];
      ++held_rows;
    }
  }
  ASSERT_GT(held_rows, 20);
  EXPECT_GT(after, 0);
  EXPECT_GT(mean / held_rows, 1e-3);  // [N]

  // the restart's checkpoint (step 5000) lies where the grip holds
  const auto steps = h.doubles("/history/steps");
  long first_deploy = -1, last_held = -1;
  for (size_t i = 0; i < phase.size(); ++i) {
    if (phase[i] == 2 && first_deploy < 0) first_deploy = static_cast<long>(steps[i]);
    if (phase[i] == 2 && time[i] < t_release) last_held = static_cast<long>(steps[i]);
  }
  ASSERT_LT(first_deploy, 5000);
  ASSERT_GT(last_held, 5000);
  expect_restart_bitwise(runs.scene, h, {"kinetic", "pusher_force", "external_work"});

  // a negative length: exit 2, naming the key
  const std::string sc = scene("", ", hold_proximal_mm: -1");
  const auto bad = run(kBin + "/braid-sim " + sc + " -o " + at("x.h5"));
  EXPECT_EQ(bad.code, 2) << bad.err;
  EXPECT_NE(bad.err.find("hold_proximal_mm"), std::string::npos) << bad.err;
  EXPECT_FALSE(braid_test::fs::exists(at("x.h5")));
}

// The relaxation ends when the real masses' kinetic energy (the scaled one / mass_scaling)
// is below relax_real_kinetic_ratio x strain, checked at every history row, or at
// relax_max_s.  The result says which, from the final row.  The scene's mass scaling is
// 1000, so the criteria on the recorded (scaled-mass) ratio are 1e-12 and 0.5.
TEST_F(DeployCli, RecordsWhetherTheRelaxationConverged) {
  make_inputs();
  struct Case {
    std::string procedure;
    bool converged;
  } cases[] = {{", relax_real_kinetic_ratio: 1.0e-15", false}, {", relax_real_kinetic_ratio: 5.0e-4", true}};
  for (const auto& c : cases) {
    const std::string sc = scene("", c.procedure);
    const auto res = run(kBin + "/braid-sim " + sc + " -o " + at("relax.h5") + " --threads 1");
    ASSERT_EQ(res.code, 0) << res.err;
    braid::H5Reader r(at("relax.h5"));
    EXPECT_EQ(r.attr_double("/", "relax_converged"), c.converged ? 1.0 : 0.0) << c.procedure;
    const double real_criterion = c.converged ? 5e-4 : 1e-15, criterion = 1000 * real_criterion;
    EXPECT_EQ(r.attr_double("/", "relax_real_kinetic_ratio"), real_criterion);
    EXPECT_DOUBLE_EQ(r.attr_double("/", "relax_kinetic_ratio"), criterion);
    // the final ratio is the last history row's
    const auto kin = r.doubles("/history/kinetic"), st = r.doubles("/history/stretch"),
               be = r.doubles("/history/bend"), tw = r.doubles("/history/twist"), t = r.doubles("/history/time"),
               phase = r.doubles("/history/phase");
    ASSERT_FALSE(kin.empty());
    const size_t n = kin.size() - 1;
    const double ratio = r.attr_double("/", "final_kinetic_strain_ratio");
    EXPECT_DOUBLE_EQ(ratio, kin[n] / (st[n] + be[n] + tw[n]));
    EXPECT_EQ(ratio < criterion, c.converged);
    // the relaxation starts at the end of the deployment (0.01 + 0.002 + 0.015 s)
    const double relax_time = r.attr_double("/", "relax_time");
    EXPECT_NEAR(relax_time, t[n] - 0.027, 1e-9);
    EXPECT_EQ(phase[n], 3);
    if (c.converged) {
      EXPECT_LT(relax_time, 0.005 - 1e-6);  // stopped by the criterion, before relax_max_s
      EXPECT_EQ(res.err.find("not relaxed"), std::string::npos) << res.err;
    } else {
      EXPECT_NEAR(relax_time, 0.005, 1e-9);  // ran to relax_max_s
      EXPECT_NE(res.err.find("not relaxed: final kinetic/strain"), std::string::npos) << res.err;
      EXPECT_NE(res.err.find("relax_real_kinetic_ratio 1e-15 x mass scaling 1e+03"), std::string::npos) << res.err;
    }
  }
  // the former criterion on the scaled masses' ratio is refused, naming its replacement
  const auto old = run(kBin + "/braid-sim " + scene("", ", relax_kinetic_ratio: 1.0e-4") + " -o " + at("old.h5"));
  EXPECT_EQ(old.code, 2) << old.err;
  EXPECT_NE(old.err.find("procedure.relax_kinetic_ratio"), std::string::npos) << old.err;
  EXPECT_NE(old.err.find("relax_real_kinetic_ratio"), std::string::npos) << old.err;
  EXPECT_FALSE(braid_test::fs::exists(at("old.h5")));
}

// solver.integrator.damping_mass: psi on the real masses is psi / mass_scaling on the
// scaled ones (the same run, bitwise, as that psi given directly), modal is
// psi / sqrt(mass_scaling); the scene's description and the result say which.  And
// procedure.relax_damping_mass, the relaxation's own.
TEST_F(DeployCli, DampingMassChoosesTheMassesPsiMultiplies) {
  make_inputs();
  auto history = [&](const std::string& solver, const std::string& out, std::string* err = nullptr,
                     const std::string& procedure = "") {
    const auto r = run(kBin + "/braid-sim " + scene("", procedure, solver) + " -o " + at(out) + " --threads 1");
    EXPECT_EQ(r.code, 0) << r.err;
    if (err) *err = r.err;
    braid::H5Reader h(at(out));
    return std::make_pair(h.doubles("/history/kinetic"), h.attr_double("/", "psi_on_scaled_masses"));
  };
  std::string err_real, err_modal;
  const auto real = history("mass_scaling: 1000, integrator: {damping_mass: real}", "real.h5", &err_real);
  const auto direct = history("mass_scaling: 1000, integrator: {psi_per_s: 0.1}", "direct.h5");
  const auto scaled = history("mass_scaling: 1000", "scaled.h5");
  const auto modal = history("mass_scaling: 1000, integrator: {damping_mass: modal}", "modal.h5", &err_modal);
  EXPECT_EQ(real.first, direct.first);
  EXPECT_EQ(real.second, 0.1);
  EXPECT_EQ(scaled.second, 100);
  EXPECT_NE(real.first, scaled.first);
  EXPECT_NEAR(modal.second, 100 / std::sqrt(1000.0), 1e-12);
  EXPECT_NE(modal.first, scaled.first);
  EXPECT_NE(err_real.find("psi 100 1/s on the real masses (0.1 1/s on the masses scaled by 1000)"), std::string::npos)
      << err_real;
  EXPECT_NE(err_modal.find("psi 100 1/s as the real masses' modal damping ratios (3.16228 1/s"), std::string::npos)
      << err_modal;
  // procedure.relax_damping_mass: the relaxation's own (here the scaled masses'): every row
  // before the relaxation as the all-real run, the relaxation's rows not; a restart in the
  // relaxation damps as the run it continues (bitwise)
  std::string err_rs;
  const std::string real_rs = "mass_scaling: 1000, integrator: {damping_mass: real}";
  const auto rs = history(real_rs, "rs.h5", &err_rs, ", relax_damping_mass: scaled");
  EXPECT_EQ(rs.second, 0.1);
  const auto phase = braid::H5Reader(at("rs.h5")).doubles("/history/phase");
  ASSERT_EQ(phase.size(), rs.first.size());
  ASSERT_EQ(phase.size(), real.first.size());
  size_t first_relax = 0;
  while (first_relax < phase.size() && phase[first_relax] < 3) ++first_relax;
  ASSERT_GT(first_relax, 10u);
  ASSERT_LT(first_relax + 5, phase.size());
  EXPECT_EQ(std::vector<double>(rs.first.begin(), rs.first.begin() + first_relax),
            std::vector<double>(real.first.begin(), real.first.begin() + first_relax));
  EXPECT_NE(rs.first.back(), real.first.back());
  EXPECT_EQ(braid::H5Reader(at("rs.h5")).attr_double("/", "psi_on_scaled_masses_relax"), 100);
  EXPECT_EQ(braid::H5Reader(at("real.h5")).attr_double("/", "psi_on_scaled_masses_relax"), 0.1);
  EXPECT_NE(err_rs.find("relaxation damping on the scaled masses"), std::string::npos) << err_rs;
  ASSERT_LT(braid::H5Reader(at("rs.h5")).doubles("/history/steps")[first_relax], 8500);  // the stop below is in it
  const std::string sc = scene("", ", relax_damping_mass: scaled", real_rs);
  ASSERT_EQ(run(kBin + "/braid-sim " + sc + " -o " + at("rs2.h5") + " --threads 1 --stop-after-steps 8500").code, 1);
  ASSERT_EQ(run(kBin + "/braid-sim " + sc + " -o " + at("rs2.h5") + " --threads 1 --restart").code, 0);
  EXPECT_EQ(braid::H5Reader(at("rs2.h5")).doubles("/history/kinetic"), rs.first);

  const auto bad = run(kBin + "/braid-sim " + scene("", "", "integrator: {damping_mass: lumped}") + " -o " + at("bad.h5"));
  EXPECT_EQ(bad.code, 2) << bad.err;
  EXPECT_NE(bad.err.find("damping_mass"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("scaled"), std::string::npos) << bad.err;
  EXPECT_FALSE(braid_test::fs::exists(at("bad.h5")));
}

// output.frames_at_relax_kinetic_ratio: a frame at the first relaxation row below each
// ratio, which is bitwise the final frame of the run with that ratio as its criterion;
// the frames change nothing else, and a restart between them writes each once.
TEST_F(DeployCli, RelaxationFramesAreTheLooserCriteriasFinalFrames) {
  make_inputs();
  // the tiny stent is nearly undamped with psi on its real masses: its ratio rises after
  // the release and falls again, so the thresholds below are crossed at later rows
  const std::string solver = "mass_scaling: 1000, integrator: {damping_mass: real}";
  auto sc = [&](const std::string& criterion, const std::string& frames) {
    return write("relax.yaml", "scene: deployment\nstent: stent.h5\nartery: artery.h5\nsdf: sdf.h5\n"
                               "catheter: {initial_diameter_mm: 5.0, crimped_diameter_mm: 0.7}\n"
                               "procedure: {crimp_duration_s: 0.01, bend_duration_s: 0.002, deploy_duration_s: 0.015, "
                               "relax_max_s: 0.03, relax_real_kinetic_ratio: " + criterion + "}\n"
                               "solver: {" + solver + "}\noutput: {history_every_steps: 50" + frames + "}\n");
  };
  ASSERT_EQ(run(kBin + "/braid-sim " + sc("1.0e-15", "") + " -o " + at("a0.h5") + " --threads 1").code, 0);
  braid::H5Reader a0(at("a0.h5"));
  const auto kin = a0.doubles("/history/kinetic"), st = a0.doubles("/history/stretch"),
             be = a0.doubles("/history/bend"), tw = a0.doubles("/history/twist"),
             phase = a0.doubles("/history/phase"), steps = a0.doubles("/history/steps");
  std::vector<double> ratio, row_step;  // the relaxation's rows, real masses' kinetic / strain
  for (size_t k = 0; k < kin.size(); ++k)
    if (phase[k] == 3) ratio.push_back(kin[k] / 1000 / (st[k] + be[k] + tw[k])), row_step.push_back(steps[k]);
  ASSERT_GT(ratio.size(), 20u);
  // two thresholds (3 digits, as the labels print them), each first crossed after the
  // previous one's row; `first_below` is the relax loop's test
  auto three_digits = [](double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.3g", v);
    return std::string(b);
  };
  auto first_below = [&](double r) {
    for (size_t k = 0; k < ratio.size(); ++k)
      if (ratio[k] < r) return k;
    return ratio.size();
  };
  std::vector<std::string> r_text;
  size_t from = 5;
  for (int i = 0; i < 2; ++i) {
    const double lo = *std::min_element(ratio.begin(), ratio.begin() + from);
    r_text.push_back(three_digits(0.99 * lo));
    from = first_below(std::stod(r_text.back())) + 1;  // the crossing row included: the next one is later
    ASSERT_LT(from, ratio.size()) << "threshold " << r_text.back() << " never crossed";
  }
  const size_t row1 = first_below(std::stod(r_text[0])), row2 = first_below(std::stod(r_text[1]));
  ASSERT_GE(row1, 5u);
  ASSERT_GT(row2, row1);

  const std::string frames = ", frames_at_relax_kinetic_ratio: [" + r_text[1] + ", " + r_text[0] + "]";
  const auto ra = run(kBin + "/braid-sim " + sc("1.0e-15", frames) + " -o " + at("a.h5") + " --threads 1");
  ASSERT_EQ(ra.code, 0) << ra.err;
  EXPECT_NE(ra.err.find("in the relaxation at real-mass kinetic/strain " + r_text[0] + " " + r_text[1]),
            std::string::npos) << ra.err;
  braid::H5Reader a(at("a.h5"));
  EXPECT_EQ(a.doubles("/history/kinetic"), kin);  // the frames change nothing else
  EXPECT_EQ(a.members("/frames").size(), a0.members("/frames").size() + 2);
  for (int i = 0; i < 2; ++i) {
    const std::string f = frame_with_label(a, "relax_" + r_text[i]);
    ASSERT_FALSE(f.empty()) << r_text[i];
    EXPECT_EQ(a.attr_int("/frames/" + f, "step"), int64_t(row_step[i == 0 ? row1 : row2]));
    // the run that stops at this ratio ends in this state
    const std::string out = "b" + std::to_string(i) + ".h5";
    ASSERT_EQ(run(kBin + "/braid-sim " + sc(r_text[i], "") + " -o " + at(out) + " --threads 1").code, 0);
    braid::H5Reader b(at(out));
    const std::string fb = frame_with_label(b, "final");
    ASSERT_FALSE(fb.empty());
    EXPECT_EQ(b.attr_double("/", "relax_converged"), 1.0);
    EXPECT_EQ(b.attr_int("/frames/" + fb, "step"), a.attr_int("/frames/" + f, "step"));
    for (const char* d : {"position", "triad", "energy_bend", "energy_twist", "energy_stretch"})
      EXPECT_EQ(b.doubles("/frames/" + fb + "/" + d), a.doubles("/frames/" + f + "/" + d)) << d;
  }
  // stopped between the two frames and restarted: each frame once, the same run
  const long stop = long(0.5 * (row_step[row1] + row_step[row2]));
  const std::string s2 = sc("1.0e-15", frames);
  ASSERT_EQ(run(kBin + "/braid-sim " + s2 + " -o " + at("c.h5") + " --threads 1 --stop-after-steps " +
                std::to_string(stop)).code, 1);
  ASSERT_EQ(run(kBin + "/braid-sim " + s2 + " -o " + at("c.h5") + " --threads 1 --restart").code, 0);
  braid::H5Reader c(at("c.h5"));
  ASSERT_EQ(c.members("/frames"), a.members("/frames"));
  for (const auto& f : a.members("/frames")) {
    EXPECT_EQ(c.attr_string("/frames/" + f, "label"), a.attr_string("/frames/" + f, "label"));
    EXPECT_EQ(c.doubles("/frames/" + f + "/position"), a.doubles("/frames/" + f + "/position")) << f;
  }
}

TEST_F(DeployCli, BadSceneExits2NamingTheKey) {
  make_inputs();
  struct Case {
    std::string extra, key, catheter = "";
  } cases[] = {{"typo_key: 1\n", "typo_key"},
               {"", "withdrawal_extension_max_mm", ", withdrawal_extension_max_mm: -1"},
               {"contact: {wire_wire: {mu_stick: -1}}\n", "mu_stick"},
               {"contact: {artery: {restitution: 2}}\n", "restitution"},
               {"output: {frames_at_deployment_percent: [0, 150]}\n", "frames_at_deployment_percent"},
               // below the relaxation's criterion (default 1e-6): never reached
               {"output: {frames_at_relax_kinetic_ratio: [1.0e-5, 1.0e-7]}\n", "frames_at_relax_kinetic_ratio"},
               // two ratios whose labels would be the same
               {"output: {frames_at_relax_kinetic_ratio: [1.0e-5, 1.0001e-5]}\n", "first three significant digits"}};
  for (const auto& c : cases) {
    const std::string sc = scene(c.extra, "", "mass_scaling: 1000", c.catheter);
    const auto r = run(kBin + "/braid-sim " + sc + " -o " + at("bad.h5"));
    EXPECT_EQ(r.code, 2) << c.extra << c.catheter << r.err;
    EXPECT_NE(r.err.find(c.key), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("scene.yaml"), std::string::npos) << r.err;
    EXPECT_FALSE(braid_test::fs::exists(at("bad.h5")));
    EXPECT_FALSE(braid_test::fs::exists(at("bad.h5.part")));
  }
  // a missing input file names the key
  write("s2.yaml", "scene: deployment\nstent: nope.h5\nartery: artery.h5\nsdf: sdf.h5\ncatheter: {}\n"
                   "procedure: {crimp_duration_s: 0.01, bend_duration_s: 0.01, deploy_duration_s: 0.01}\n");
  const auto m = run(kBin + "/braid-sim " + at("s2.yaml") + " -o " + at("bad.h5"));
  EXPECT_EQ(m.code, 2);
  EXPECT_NE(m.err.find("'stent'"), std::string::npos) << m.err;
  // an SDF file given as the stent is refused by kind
  const auto k = run(kBin + "/braid-sim " + scene() + " -o " + at("bad.h5") + " --stent " + at("sdf.h5"));
  EXPECT_EQ(k.code, 2);
  EXPECT_NE(k.err.find("stent"), std::string::npos) << k.err;
}
