// braid-post end to end on a tiny synthetic case: good input writes post.h5, the CSV
// tables and summary.json; bad input exits 2 naming the file and dataset and leaves no
// output behind; usage errors exit 2.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <sys/wait.h>
#include <unistd.h>

#include "core/end_contacts.h"
#include "io/artery_file.h"
#include "io/h5.h"
#include "io/stent_file.h"
#include "sim/postprocess.h"

using namespace braid;
namespace fs = std::filesystem;

namespace {

constexpr double kPi = 3.14159265358979323846;
const std::string kBin = BRAID_BIN_DIR "/braid-post";

constexpr int kWires = 24, kWireNodes = 81;

/// Node positions of frame f (0, 1) of write_sim: 24 helical wires (12 of each hand) of
/// radius 0.35 mm (frame 0) or 2 mm (frame 1) on z ∈ [−5, 5] mm, numbered from low z.
std::vector<Vec3> sim_positions(int f) {
  const double radius[2] = {0.35e-3, 2e-3};
  std::vector<Vec3> x;
  for (int wi = 0; wi < kWires; ++wi) {
    const int hand = wi < kWires / 2 ? 1 : -1;
    for (int i = 0; i < kWireNodes; ++i) {
      const double z = 1e-3 * (-5.0 + 0.125 * i);
      const double th = 2 * kPi * (wi % 12) / 12 + hand * z / 2e-3;
      x.emplace_back(radius[f] * std::cos(th), radius[f] * std::sin(th), z);
    }
  }
  return x;
}

/// Two frames of sim_positions; `skip` omits a dataset.
void write_sim(const std::string& path, const std::string& skip = "") {
  const int W = kWires, n = kWireNodes;
  H5Writer w(path, "simulation");
  std::vector<int64_t> el, ew, nw;
  std::vector<double> rest;
  for (int wi = 0; wi < W; ++wi)
    for (int i = 0; i < n; ++i) {
      nw.push_back(wi);
      if (i) {
        el.insert(el.end(), {wi * n + i - 1, wi * n + i});
        ew.push_back(wi);
        rest.push_back(0.125e-3);
      }
    }
  const size_t E = ew.size(), N = nw.size();
  w.write("/topology/elements", el, {E, 2});
  w.write("/topology/element_wire", ew);
  w.write("/topology/node_wire", nw);
  w.write("/topology/rest_length", rest);
  const char* labels[2] = {"deploy_000", "final"};
  for (int f = 0; f < 2; ++f) {
    const std::string g = std::string("/frames/00000") + char('0' + f);
    std::vector<double> pos, tri;
    for (const Vec3& p : sim_positions(f)) {
      pos.insert(pos.end(), {p.x(), p.y(), p.z()});
      for (int k = 0; k < 9; ++k) tri.push_back(k % 4 == 0 ? 1.0 : 0.0);
    }
    w.write(g + "/position", pos, {N, 3});
    w.write(g + "/triad", tri, {N, 3, 3});
    w.write(g + "/energy_stretch", std::vector<double>(E, 1e-9));
    if (!(f == 1 && skip == "energy_bend")) w.write(g + "/energy_bend", std::vector<double>(E, 2e-9));
    w.write(g + "/energy_twist", std::vector<double>(E, 3e-9));
    w.attr(g, "time", 0.1 * f);
    w.attr(g, "deployment", 100.0 * f);
    w.attr(g, "step", static_cast<int64_t>(10 * f));
    w.attr(g, "label", labels[f]);
  }
  w.write("/history/time", std::vector<double>{0, 0.05, 0.1});
  w.write("/history/deployment", std::vector<double>{0, 50, 100});
  w.write("/history/stretch", std::vector<double>{1, 2, 3});
  w.write("/history/bend", std::vector<double>{4, 5, 6});
  w.write("/history/twist", std::vector<double>{7, 8, 9});
  w.write("/history/kinetic", std::vector<double>{0, 0.01, 0});
  if (skip == "+balance") {  // every energy column: the balance is computed
    w.write("/history/contact", std::vector<double>{2, 1, 0.5});
    w.write("/history/friction_dissipated", std::vector<double>{0, 1, 2});
    w.write("/history/contact_damping_dissipated", std::vector<double>{0, 0.5, 1});
    w.write("/history/damping_dissipated", std::vector<double>{0, 0.25, 0.5});
    w.write("/history/external_work", std::vector<double>{0, 5, 10});
    // braid-sim's energy audit (output.energy_audit): some sources, in another order
    w.attr("/", "energy_audit_elastic_residual", -0.25);
    w.attr("/", "energy_audit_wire-wire_residual", -1.5);
    w.attr("/", "energy_audit_dynamics_residual", -0.25);
    w.attr("/", "energy_audit_wire-wire_work", 3.0);
    w.attr("/", "energy_audit_wire-wire_nonconservative_work", -0.5);
    w.attr("/", "energy_audit_elastic_nonconservative_work", 0.0);  // zero: left out
    w.attr("/", "energy_audit_steps", 20.0);
  }
  if (skip != "forces") {  // a deployment's contact forces; the pusher's first row is outside phase 2
    w.write("/history/phase", std::vector<double>{0, 2, 2});
    w.write("/history/catheter_force", std::vector<double>{0.8, 0.1, 0});
    w.write("/history/pusher_force", std::vector<double>{0.5, 0.02, 0.04});
    w.attr("/", "relax_converged", 0.0);  // a deployment's relaxation, stopped at relax_max_s
    w.attr("/", "relax_time", 0.02);
    w.attr("/", "relax_kinetic_ratio", 1e-4);
    w.attr("/", "relax_real_kinetic_ratio", 1e-6);
    w.attr("/", "final_kinetic_strain_ratio", 4.5e-4);
  }
  w.attr("/", "steps", static_cast<int64_t>(20));
  w.attr("/", "wall_time", 1.5);
  w.attr("/", "max_kinetic_strain_ratio", 0.002);
  w.attr("/", "crimp_wall_time", 0.75);
  w.finish();
}

/// The stent file of write_sim's braid (wire diameter `diameter`); `wires` < 24 writes a
/// stent that does not match the simulation.
StentData sim_stent(double diameter, int wires = kWires) {
  StentData s;
  BraidGeometry& g = s.geometry;
  const std::vector<Vec3> x = sim_positions(0);
  for (int wi = 0; wi < wires; ++wi) {
    g.wire_first_node.push_back(static_cast<int>(g.position.size()));
    g.wire_node_count.push_back(kWireNodes);
    g.wire_first_element.push_back(static_cast<int>(g.element_nodes.size()));
    g.wire_hand.push_back(wi < kWires / 2 ? 1 : -1);
    for (int i = 0; i < kWireNodes; ++i) {
      const int node = wi * kWireNodes + i;
      g.position.push_back(x[node]);
      g.ref_position.push_back(x[node]);
      g.triad.push_back(Mat3::Identity());
      g.ref_triad.push_back(Mat3::Identity());
      g.node_wire.push_back(wi);
      if (i) {
        g.element_nodes.push_back({node - 1, node});
        g.element_wire.push_back(wi);
        g.rest_length.push_back(0.125e-3);
        g.kappa0.push_back(Vec3::Zero());
      }
    }
  }
  BraidCrossing c;
  c.element_b = kWireNodes - 1;  // any crossing: the post does not read them
  c.wire_b = 1;
  g.crossings.push_back(c);
  s.n_wires = wires;
  s.wire_diameter = diameter;
  s.youngs_modulus = 1e11;
  s.shear_modulus = 4e10;
  s.density = 6450;
  s.outer_diameter = 0.7e-3 + diameter;
  s.length = 10e-3;
  s.braid_angle = 0.5;
  s.pattern = "1-over-1";
  return s;
}

void write_art(const std::string& path) {
  ArteryData a;
  for (int i = 0; i <= 20; ++i) {
    a.position.emplace_back(0, 0, 1e-3 * (i - 10));
    a.s.push_back(1e-3 * (i - 10));
    a.tangent.emplace_back(0, 0, 1);
    a.radius.push_back(2e-3);
  }
  a.diameter = 4e-3;
  write_artery(path, a);
}

int run(const std::string& args, std::string* err = nullptr) {
  // per-process capture file: the tests of this binary run in parallel under ctest -j
  const std::string errf = "cli_post_stderr_" + std::to_string(::getpid()) + ".txt";
  const std::string cmd = kBin + " " + args + " 2> " + errf;
  const int st = std::system(cmd.c_str());
  if (err) {
    std::ifstream in(errf);
    std::stringstream ss;
    ss << in.rdbuf();
    *err = ss.str();
  }
  std::remove(errf.c_str());
  return WEXITSTATUS(st);
}

std::string slurp(const std::string& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct TmpDir {
  fs::path p;
  TmpDir() : p(fs::temp_directory_path() / ("braid_post_cli_" + std::to_string(::getpid()))) {
    fs::remove_all(p);
    fs::create_directories(p);
  }
  ~TmpDir() { fs::remove_all(p); }
  std::string operator/(const std::string& s) const { return (p / s).string(); }
};

}  // namespace

TEST(BraidPostCli, GoodInputWritesAllOutputs) {
  TmpDir d;
  write_sim(d / "sim.h5");
  write_art(d / "artery.h5");
  std::string err;
  ASSERT_EQ(run(d / "sim.h5" + " " + d / "artery.h5" + " -o " + d / "post.h5" + " --summary " +
                d / "summary.json" + " --csv-dir " + d / "tables" + " -q", &err), 0) << err;
  H5Reader r(d / "post.h5");
  r.expect_kind("post");
  const auto s = r.doubles("/stations/s");
  EXPECT_EQ(s.size(), 21u);
  const auto dia = r.doubles("/frames/000001/station_diameter");
  EXPECT_NEAR(dia[10], 4e-3, 1e-15);
  EXPECT_EQ(r.attr_string("/", "final_frame"), "000001");
  EXPECT_EQ(r.strings("/frame_table/label")[0], "deploy_000");
  const std::string js = slurp(d / "summary.json");
  for (const char* key : {"\"curvature_per_mm\"", "\"mesh\"", "\"wires\": 24", "\"steps\": 20",
                          "\"wall_time_s\": 1.5", "\"final_phi\"", "\"final_phi_max\"",
                          "\"final_diameter_mm\"", "\"fish_mouth\"",
                          // the end sections' off-grid samples cut the wires' chords (0.0625 rad
                          // apart on the circle), the grid stations pass through nodes
                          "\"proximal_ratio\": 0.99968", "\"proximal_end_s_mm\": -5,",
                          "\"end_anchor\": \"wire-ends\", \"end_samples\": 5",
                          "\"energy_initial_J\"", "\"energy_final_J\"", "\"bend\": 6",
                          "\"contact\": null", "\"max_kinetic_strain_ratio\": 0.002",
                          "\"crimp_wall_time_s\": 0.75",
                          "\"contact_forces_N\": {\"catheter_max\": 0.8, \"pusher_max\": 0.04, \"pusher_mean_deploy\": 0.03}",
                          "\"relaxation\": {\"converged\": false, \"duration_s\": 0.02, "
                          "\"final_kinetic_strain_ratio\": 0.00045, \"criterion\": 0.0001, \"real_criterion\": 1e-06}"})
    EXPECT_NE(js.find(key), std::string::npos) << key << "\n" << js;
  // the former end sections, anchored at the outermost valid stations (through nodes here)
  ASSERT_EQ(run(d / "sim.h5" + " " + d / "artery.h5" + " -o " + d / "post_st.h5" + " --summary " +
                d / "summary_st.json" + " --end-anchor stations -q", &err), 0) << err;
  const std::string sst = slurp(d / "summary_st.json");
  EXPECT_NE(sst.find("\"proximal_ratio\": 1,"), std::string::npos) << sst;
  EXPECT_NE(sst.find("\"proximal_end_s_mm\": null"), std::string::npos) << sst;
  EXPECT_NE(sst.find("\"end_anchor\": \"stations\""), std::string::npos) << sst;
  EXPECT_EQ(H5Reader(d / "post_st.h5").attr_string("/", "end_anchor"), "stations");
  // without the force columns and the relaxation attributes (a rod scene, or a deployment
  // before they existed): null
  write_sim(d / "sim_nf.h5", "forces");
  ASSERT_EQ(run(d / "sim_nf.h5" + " " + d / "artery.h5" + " -o " + d / "post_nf.h5" + " --summary " +
                d / "summary_nf.json" + " -q", &err), 0) << err;
  const std::string nf = slurp(d / "summary_nf.json");
  EXPECT_NE(nf.find("\"contact_forces_N\": {\"catheter_max\": null, \"pusher_max\": null, \"pusher_mean_deploy\": null}"),
            std::string::npos) << nf;
  EXPECT_NE(nf.find("\"relaxation\": {\"converged\": null, \"duration_s\": null, "
                    "\"final_kinetic_strain_ratio\": null, \"criterion\": null, \"real_criterion\": null}"),
            std::string::npos) << nf;
  // The energy balance needs every energy column: null without the contact and
  // dissipation columns; with them, stored 14 -> 18.5 J, external work 10 J, dissipated
  // 3.5 J: residual 4.5 - 10 + 3.5 = -2 J, relative to the 24 J that came in.
  EXPECT_NE(js.find("\"energy_balance\": null"), std::string::npos) << js;
  write_sim(d / "sim_eb.h5", "+balance");
  ASSERT_EQ(run(d / "sim_eb.h5" + " " + d / "artery.h5" + " -o " + d / "post_eb.h5" + " --summary " +
                d / "summary_eb.json" + " -q", &err), 0) << err;
  const std::string eb = slurp(d / "summary_eb.json");
  EXPECT_NE(eb.find("\"energy_balance\": {\"residual_J\": -2, \"relative\": -0.08333"), std::string::npos) << eb;
  // the audit's residuals by source, in braid-sim's order, and the non-zero weight work;
  // null without them
  EXPECT_NE(eb.find("\"energy_audit\": {\"steps\": 20, \"residual_J\": {\"wire-wire\": -1.5, \"elastic\": -0.25, "
                    "\"dynamics\": -0.25}, \"nonconservative_work_J\": {\"wire-wire\": -0.5}}"),
            std::string::npos) << eb;
  EXPECT_NE(js.find("\"energy_audit\": null"), std::string::npos) << js;
  EXPECT_TRUE(fs::exists(d / "tables/frames.csv"));
  const std::string st = slurp(d / "tables/000001_final_stations.csv");
  EXPECT_EQ(st.substr(0, st.find('\n')), "s_mm,a_mm,b_mm,phi,diameter_mm,n_points");
  EXPECT_NE(st.find("\n0,2,2,"), std::string::npos) << st;
  // Stations through the wire ends are absent (no wire spans them), at both ends alike.
  EXPECT_NE(st.find("\n-5,nan,nan,nan,nan,0\n"), std::string::npos) << st;
  EXPECT_NE(st.find("\n5,nan,nan,nan,nan,0\n"), std::string::npos) << st;
  EXPECT_NE(st.find("\n-4.5,2,2,"), std::string::npos) << st;
  EXPECT_TRUE(fs::exists(d / "tables/000000_deploy_000_energy.csv"));
  // Reruns are byte-identical.
  ASSERT_EQ(run(d / "sim.h5" + " " + d / "artery.h5" + " -o " + d / "post2.h5" + " --summary " +
                d / "summary2.json" + " -q"), 0);
  EXPECT_TRUE(slurp(d / "post.h5") == slurp(d / "post2.h5"));
  EXPECT_EQ(slurp(d / "summary.json"), slurp(d / "summary2.json"));
}

TEST(BraidPostCli, BadInputExits2NamingTheDatasetAndLeavesNoOutput) {
  TmpDir d;
  write_sim(d / "bad.h5", "energy_bend");
  write_art(d / "artery.h5");
  std::string err;
  EXPECT_EQ(run(d / "bad.h5" + " " + d / "artery.h5" + " -o " + d / "post.h5" + " --summary " +
                d / "summary.json" + " --csv-dir " + d / "tables", &err), 2);
  EXPECT_NE(err.find("/frames/000001/energy_bend"), std::string::npos) << err;
  EXPECT_NE(err.find("bad.h5"), std::string::npos) << err;
  for (const char* f : {"post.h5", "post.h5.part", "summary.json", "tables"})
    EXPECT_FALSE(fs::exists(d / f)) << f;
  // The artery file where the simulation is expected: wrong kind.
  EXPECT_EQ(run(d / "artery.h5" + " " + d / "artery.h5" + " -o " + d / "post.h5", &err), 2);
  EXPECT_NE(err.find("expected a simulation file"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(d / "post.h5"));
  // An artery file without its radius dataset.
  {
    H5Writer w(d / "bad_artery.h5", "artery");
    w.write("/centerline/position", std::vector<double>{0, 0, 0, 0, 0, 1e-3}, {2, 3});
    w.write("/centerline/s", std::vector<double>{0, 1e-3});
    w.write("/centerline/tangent", std::vector<double>{0, 0, 1, 0, 0, 1}, {2, 3});
    w.attr("/", "kind", "user-mesh");
    w.finish();
  }
  write_sim(d / "sim.h5");
  EXPECT_EQ(run(d / "sim.h5" + " " + d / "bad_artery.h5" + " -o " + d / "post.h5", &err), 2);
  EXPECT_NE(err.find("/centerline/radius"), std::string::npos) << err;
  EXPECT_NE(err.find("bad_artery.h5"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(d / "post.h5"));
  // A missing file.
  EXPECT_EQ(run(d / "nope.h5" + " " + d / "artery.h5" + " -o " + d / "post.h5", &err), 2);
  EXPECT_NE(err.find("nope.h5"), std::string::npos) << err;
}

TEST(BraidPostCli, UsageErrorsExit2AndHelpShowsExamples) {
  std::string err;
  EXPECT_EQ(run("only_one.h5 -o x.h5", &err), 2);
  EXPECT_NE(err.find("two inputs"), std::string::npos) << err;
  EXPECT_EQ(run("a.h5 b.h5 -o x.h5 --station-spacing-mm -1", &err), 2);
  EXPECT_EQ(run("--bogus", &err), 2);
  EXPECT_EQ(run("a.h5 b.h5 -o x.h5 --end-anchor middle", &err), 2);
  EXPECT_NE(err.find("--end-anchor"), std::string::npos) << err;
  const std::string helpf = "cli_post_help_" + std::to_string(::getpid()) + ".txt";
  const std::string cmd = kBin + " --help > " + helpf;
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const std::string help = slurp(helpf);
  std::remove(helpf.c_str());
  EXPECT_NE(help.find("--summary"), std::string::npos);
  EXPECT_NE(help.find("Examples:"), std::string::npos);
}

TEST(BraidPostCli, WithTheStentFileCountsTheEndContactsOfEveryFrame) {
  TmpDir d;
  write_sim(d / "sim.h5");
  write_art(d / "artery.h5");
  // 0.2 mm wires: in frame 0 (radius 0.35 mm) neighbours of one hand are 0.18 mm apart,
  // so they touch; in frame 1 (2 mm) only the crossing wires of the two hands touch.
  const StentData stent = sim_stent(0.2e-3);
  write_stent(d / "stent.h5", stent);
  std::string err;
  ASSERT_EQ(run(d / "sim.h5" + " " + d / "artery.h5" + " -o " + d / "post.h5" + " --summary " +
                d / "summary.json" + " --csv-dir " + d / "tables" + " --stent " + d / "stent.h5" +
                " --contact-end-mm 0.5 -q", &err), 0) << err;
  // The counts are the kernel's (core/end_contacts, tested on its own) for the same
  // positions, stent data and end length.
  const SimTopology topo = SimReader(d / "sim.h5").topology();
  const EndContactSet set = end_contact_set(stent, topo, 0.5e-3, d / "stent.h5", d / "sim.h5");
  const EndContacts c0 = count_end_contacts(sim_positions(0), set);
  const EndContacts c1 = count_end_contacts(sim_positions(1), set);
  EXPECT_GT(c0.proximal_same_hand, 0);
  EXPECT_GT(c1.proximal, 0);
  EXPECT_EQ(c1.proximal_same_hand, 0);
  EXPECT_EQ(c1.distal_same_hand, 0);
  H5Reader r(d / "post.h5");
  EXPECT_EQ(r.ints("/frame_table/same_hand_proximal"), (std::vector<int64_t>{c0.proximal_same_hand, 0}));
  EXPECT_EQ(r.ints("/frame_table/contacts_distal"), (std::vector<int64_t>{c0.distal, c1.distal}));
  EXPECT_EQ(r.attr_int("/frames/000000", "contacts_proximal"), c0.proximal);
  EXPECT_EQ(r.attr_double("/", "contact_end_length"), 0.5e-3);
  const std::string js = slurp(d / "summary.json");
  const std::string want = "\"final_end_contacts\": {\"proximal\": " + std::to_string(c1.proximal) +
                           ", \"proximal_same_hand\": 0, \"distal\": " + std::to_string(c1.distal) +
                           ", \"distal_same_hand\": 0}";
  EXPECT_NE(js.find(want), std::string::npos) << want << "\n" << js;
  EXPECT_NE(js.find("\"contact_end_mm\": 0.5"), std::string::npos) << js;
  EXPECT_NE(js.find("\"stent_file\": \"" + d / "stent.h5" + "\""), std::string::npos) << js;
  const std::string fr = slurp(d / "tables/frames.csv");
  EXPECT_NE(fr.find(",contacts_proximal,same_hand_proximal,contacts_distal,same_hand_distal,end_s_proximal_mm,"
                    "end_s_distal_mm\n"), std::string::npos) << fr;
  EXPECT_NE(fr.find("," + std::to_string(c0.proximal) + "," + std::to_string(c0.proximal_same_hand) + "," +
                    std::to_string(c0.distal) + "," + std::to_string(c0.distal_same_hand) + ",-5,5\n"),
            std::string::npos) << fr;
  // Without the stent file: -1 in the tables, null in the summary.
  ASSERT_EQ(run(d / "sim.h5" + " " + d / "artery.h5" + " -o " + d / "post_ns.h5" + " --summary " +
                d / "summary_ns.json -q", &err), 0) << err;
  EXPECT_EQ(H5Reader(d / "post_ns.h5").ints("/frame_table/contacts_proximal"), (std::vector<int64_t>{-1, -1}));
  const std::string ns = slurp(d / "summary_ns.json");
  EXPECT_NE(ns.find("\"final_end_contacts\": null"), std::string::npos) << ns;
  EXPECT_NE(ns.find("\"stent_file\": null"), std::string::npos) << ns;
  // A stent that is not the simulation's, or a bad end length: exit 2, no output.
  write_stent(d / "other.h5", sim_stent(0.2e-3, 12));
  EXPECT_EQ(run(d / "sim.h5" + " " + d / "artery.h5" + " -o " + d / "post_bad.h5" + " --summary " +
                d / "summary_bad.json --stent " + d / "other.h5", &err), 2);
  EXPECT_NE(err.find("other.h5"), std::string::npos) << err;
  EXPECT_NE(err.find("does not match the simulation"), std::string::npos) << err;
  EXPECT_EQ(run(d / "sim.h5" + " " + d / "artery.h5" + " -o " + d / "post_bad.h5" + " --stent " +
                d / "stent.h5 --contact-end-mm 0", &err), 2);
  EXPECT_NE(err.find("--contact-end-mm"), std::string::npos) << err;
  EXPECT_EQ(run(d / "sim.h5" + " " + d / "artery.h5" + " -o " + d / "post_bad.h5" + " --stent " +
                d / "sim.h5", &err), 2);
  EXPECT_NE(err.find("expected a stent file"), std::string::npos) << err;
  for (const char* f : {"post_bad.h5", "post_bad.h5.part", "summary_bad.json"}) EXPECT_FALSE(fs::exists(d / f)) << f;
}
