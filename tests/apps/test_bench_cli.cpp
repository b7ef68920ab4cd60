// braid-sim `scene: radial-force` end to end on a tiny stent (12 wires, 10 mm, 1 mm
// elements, mass scaling 1000; a 6-wire braid has too few crossings to hold together:
// its free ends curl inwards): the bench HDF5 and CSV are written, the radial force is never negative
// and rises as the cylinder shrinks, the stent lengthens as it is crimped as the
// constant-wire-length kinematics of a braid predict, and bad scenes exit 2 naming the key
// with no output left behind.  `scene: flexural-rigidity` on the same stent: the two end
// moments balance, the moment grows with the curvature, and the work of the end moments
// equals the strain energy stored.
#include <gtest/gtest.h>

#include <cmath>

#include "cli_util.h"
#include "io/h5.h"

namespace {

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
               {"", "minimum_diameter_mm: 3.0, wall_mm: 1", "wall_mm"}};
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
}
