// Postprocessing of synthetic simulation files written to docs/formats.md:
// a braid on a straight (elliptic) cylinder, whose stations pass through nodes so that
// a, b, φ and the fish-mouth ratio are known exactly (the end sections' off-grid samples
// cut the wires' chords, whose radius is known too), staggered wire ends, a conical end
// whose diameter must not jump when one wire end crosses a station, and a braid on a
// strongly curved torus, where the search radius must keep far wires out of a station.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <numeric>

#include "io/h5.h"
#include "sim/postprocess.h"

using namespace braid;

namespace {

constexpr double kPi = 3.14159265358979323846;

struct FrameSpec {
  std::string label;
  double deployment;
  double time;
  /// Node position of wire w (hand ±1, phase θ0) at its i-th node.
  std::function<Vec3(int w, int hand, double th0, int i)> node;
};

/// 24 wires (12 + 12 hands) of n nodes each; energies: stretch 1e-9·(1 + e%3),
/// bend 2e-9, twist 5e-10 per element.
void write_sim(const std::string& path, int n, const std::vector<FrameSpec>& frames) {
  const int W = 24;
  H5Writer w(path, "simulation");
  std::vector<int64_t> el, ew, nw;
  std::vector<double> rest;
  for (int wi = 0; wi < W; ++wi)
    for (int i = 0; i < n; ++i) {
      nw.push_back(wi);
      if (i) {
        el.insert(el.end(), {wi * n + i - 1, wi * n + i});
        ew.push_back(wi);
        rest.push_back(0.15e-3);
      }
    }
  const size_t E = ew.size(), N = nw.size();
  w.write("/topology/elements", el, {E, 2});
  w.write("/topology/element_wire", ew);
  w.write("/topology/node_wire", nw);
  w.write("/topology/rest_length", rest);
  for (size_t f = 0; f < frames.size(); ++f) {
    char g[32];
    std::snprintf(g, sizeof g, "/frames/%06zu", f);
    std::vector<double> pos, tri, es(E), eb(E, 2e-9), et(E, 5e-10);
    for (int wi = 0; wi < W; ++wi) {
      const int hand = wi < W / 2 ? 1 : -1;
      const double th0 = 2 * kPi * (wi % (W / 2)) / (W / 2) + (hand < 0 ? 0.1 : 0.0);
      for (int i = 0; i < n; ++i) {
        const Vec3 p = frames[f].node(wi, hand, th0, i);
        pos.insert(pos.end(), {p.x(), p.y(), p.z()});
        for (int k = 0; k < 9; ++k) tri.push_back(k % 4 == 0 ? 1.0 : 0.0);
      }
    }
    for (size_t e = 0; e < E; ++e) es[e] = 1e-9 * (1 + e % 3);
    w.write(std::string(g) + "/position", pos, {N, 3});
    w.write(std::string(g) + "/triad", tri, {N, 3, 3});
    w.write(std::string(g) + "/energy_stretch", es);
    w.write(std::string(g) + "/energy_bend", eb);
    w.write(std::string(g) + "/energy_twist", et);
    w.attr(g, "time", frames[f].time);
    w.attr(g, "deployment", frames[f].deployment);
    w.attr(g, "step", static_cast<int64_t>(100 * f));
    w.attr(g, "label", frames[f].label);
  }
  w.attr("/", "steps", static_cast<int64_t>(1234));
  w.attr("/", "wall_time", 5.5);
  w.finish();
}

ArteryData straight_artery() {
  ArteryData a;
  for (int i = 0; i <= 40; ++i) {
    a.position.emplace_back(0, 0, 1e-3 * (i - 20));
    a.s.push_back(1e-3 * (i - 20));
    a.tangent.emplace_back(0, 0, 1);
    a.radius.push_back(2e-3);
  }
  a.diameter = 4e-3;
  return a;
}

// Straight braid: z from −10 to 10 mm every 0.125 mm (161 nodes), so every 0.5 mm
// station passes through a node of every wire.
constexpr int kN = 161;
constexpr double kDz = 0.125e-3;
double zi(int i) { return 1e-3 * (-10.0 + 0.125 * i); }

}  // namespace

TEST(Postprocess, StraightBraidGivesExactShapesBinsAndFishMouth) {
  const double R = 2e-3, a = 2.2e-3, b = 1.8e-3;
  auto ellipse = [&](double A, double B, bool narrow_ends) {
    return [=](int, int hand, double th0, int i) {
      const double z = zi(i);
      const double th = th0 + hand * z / R;
      const double f = (narrow_ends && std::abs(z) > 8.9e-3) ? 0.8 : 1.0;
      return Vec3(f * A * std::cos(th), f * B * std::sin(th), z);
    };
  };
  write_sim("test_post_straight.h5", kN,
            {{"deploy_000", 0, 0.0, ellipse(0.35e-3, 0.35e-3, false)},
             {"deploy_050", 50, 0.5, ellipse(R, R, false)},
             {"final", 100, 1.0, ellipse(a, b, true)}});
  const SimReader sim("test_post_straight.h5");
  ASSERT_EQ(sim.frames().size(), 3u);
  const PostResult r = postprocess(sim, straight_artery(), PostSettings{});
  std::remove("test_post_straight.h5");

  // Stations every 0.5 mm over [−10, 10] mm, with s = 0 among them.
  ASSERT_EQ(r.station_s.size(), 41u);
  EXPECT_NEAR(r.station_s.front(), -10e-3, 1e-15);
  EXPECT_NEAR(r.station_s[20], 0.0, 1e-18);
  ASSERT_EQ(r.final_frame, 2u);
  for (int fi : {0, 1, 2}) {
    const FramePost& f = r.frames[fi];
    const double A = fi == 0 ? 0.35e-3 : fi == 1 ? R : a, B = fi == 0 ? 0.35e-3 : fi == 1 ? R : b;
    for (size_t k = 1; k + 1 < r.station_s.size(); ++k) {
      const auto& st = f.stations[k];
      const double fac = (fi == 2 && std::abs(r.station_s[k]) > 8.9e-3) ? 0.8 : 1.0;
      ASSERT_EQ(st.count, 24) << fi << " " << k;
      EXPECT_NEAR(st.a, fac * A, 1e-12) << fi << " " << k;
      EXPECT_NEAR(st.b, fac * B, 1e-12);
      EXPECT_NEAR(st.phi, (A - B) / (A + B), 1e-9);
    }
    // Energy bins sum to the totals.
    const double t = f.total_stretch + f.total_bend + f.total_twist;
    double sum = 0;
    for (size_t j = 0; j < f.bin_bend.size(); ++j) sum += f.bin_stretch[j] + f.bin_bend[j] + f.bin_twist[j];
    EXPECT_NEAR(sum, t, 1e-12 * t);
    EXPECT_NEAR(f.total_bend, 24 * (kN - 1) * 2e-9, 1e-18);
    EXPECT_NEAR(f.s_min, -10e-3, 1e-15);
    EXPECT_NEAR(f.s_max, 10e-3, 1e-15);
    ASSERT_EQ(f.node_s.size(), 24u * kN);
    EXPECT_NEAR(f.node_s[5], zi(5), 1e-15);
  }
  // Fish-mouth: the last 1.1 mm at each end is 0.8 of the mid-section.  The end sections
  // start where every wire has begun (here the extreme nodes, ±10 mm) and are sampled at
  // the midpoints of five 0.2 mm parts (9.9, 9.7, ... 9.1 mm from the centre), which cut
  // each wire's chord between two nodes at the fraction t of its 0.125 mm: radius
  // r sqrt(1 - 2 t (1 - t)(1 - cos dθ)), dθ = 0.125 mm / R on the circular frame.
  const FishMouth& m = r.frames[2].fish_mouth;
  EXPECT_NEAR(r.frames[2].end_s_proximal, -10e-3, 1e-15);
  EXPECT_NEAR(r.frames[2].end_s_distal, 10e-3, 1e-15);
  EXPECT_NEAR(m.mid_diameter, a + b, 1e-12);
  double chord = 0;
  for (double t : {0.8, 0.4, 0.0, 0.6, 0.2}) chord += std::sqrt(1 - 2 * t * (1 - t) * (1 - std::cos(kDz / R))) / 5;
  EXPECT_NEAR(r.frames[1].fish_mouth.proximal_ratio, chord, 1e-9);
  EXPECT_NEAR(r.frames[1].fish_mouth.distal_ratio, chord, 1e-9);
  EXPECT_NEAR(m.proximal_ratio, 0.8, 1e-3);  // the ellipse's chords: within 1e-3
  EXPECT_NEAR(m.distal_ratio, 0.8, 1e-3);
  // the former anchor, the outermost valid stations (through nodes): exactly 0.8
  PostSettings grid;
  grid.end_anchor = PostSettings::EndAnchor::kStations;
  const PostResult rg = [&] {
    write_sim("test_post_straight.h5", kN, {{"final", 100, 1.0, ellipse(a, b, true)}});
    const PostResult out = postprocess(SimReader("test_post_straight.h5"), straight_artery(), grid);
    std::remove("test_post_straight.h5");
    return out;
  }();
  EXPECT_NEAR(rg.frames[0].fish_mouth.proximal_ratio, 0.8, 1e-9);
  EXPECT_NEAR(rg.frames[0].fish_mouth.distal_ratio, 0.8, 1e-9);
  EXPECT_TRUE(std::isnan(rg.frames[0].end_s_proximal));
  EXPECT_NEAR(r.frames[2].phi_max, (a - b) / (a + b), 1e-9);
  EXPECT_EQ(r.steps.value_or(-1), 1234);
  EXPECT_FALSE(r.max_kinetic_strain_ratio.has_value());
}

// Staggered wire ends (as at the ends of a deployed braid): half of the wires end at
// |z| = 9.2 mm, the others at 10 mm.  The station at |s| = 9.5 mm cuts only 12 of the 24
// wires; an ellipse through those is not the section, so by default it is absent
// (before: present, from 12 points), while |s| = 9 mm, which every wire spans, is kept.
TEST(Postprocess, StationsPastSomeWireEndsAreAbsent) {
  const double R = 2e-3;
  write_sim("test_post_stagger.h5", kN,
            {{"final", 100, 1.0, [=](int w, int hand, double th0, int i) {
                const double z = zi(i) * (w % 2 ? 0.92 : 1.0);
                const double th = th0 + hand * z / R;
                return Vec3(R * std::cos(th), R * std::sin(th), z);
              }}});
  const SimReader sim("test_post_stagger.h5");
  const PostResult all = postprocess(sim, straight_artery(), PostSettings{});
  PostSettings half;
  half.min_wire_fraction = 0.5;
  const PostResult some = postprocess(sim, straight_artery(), half);
  ASSERT_EQ(all.station_s.size(), 41u);
  for (int k : {1, 39}) {  // s = -9.5 and 9.5 mm
    EXPECT_NEAR(std::abs(all.station_s[k]), 9.5e-3, 1e-15);
    EXPECT_FALSE(all.frames[0].stations[k].valid()) << k;
    EXPECT_TRUE(std::isnan(all.frames[0].stations[k].phi)) << k;
    EXPECT_EQ(all.frames[0].stations[k].count, 12) << k;
    ASSERT_TRUE(some.frames[0].stations[k].valid()) << k;
    EXPECT_EQ(some.frames[0].stations[k].count, 12) << k;
  }
  for (int k : {2, 20, 38}) {  // s = -9, 0, 9 mm: every wire
    ASSERT_TRUE(all.frames[0].stations[k].valid()) << k;
    EXPECT_EQ(all.frames[0].stations[k].count, 24) << k;
  }
  // the end sections start where every wire spans (9.2 mm), not at the extreme node (10 mm)
  EXPECT_NEAR(all.frames[0].end_s_proximal, -9.2e-3, 1e-15);
  EXPECT_NEAR(all.frames[0].end_s_distal, 9.2e-3, 1e-15);
  EXPECT_NEAR(all.frames[0].fish_mouth.distal_diameter, 2 * R, 1e-3 * R);  // on the circle, up to chords
  EXPECT_NEAR(all.frames[0].fish_mouth.proximal_diameter, 2 * R, 1e-3 * R);
  // with min_wire_fraction 0.5, from where 12 wires span: the extreme nodes
  EXPECT_NEAR(some.frames[0].end_s_proximal, -10e-3, 1e-15);
  EXPECT_NEAR(some.frames[0].end_s_distal, 10e-3, 1e-15);
  // the former anchor: the first and last millimetre of the stations every wire spans
  // (8.5 and 9 mm distally)
  PostSettings grid;
  grid.end_anchor = PostSettings::EndAnchor::kStations;
  const PostResult g = postprocess(SimReader("test_post_stagger.h5"), straight_artery(), grid);
  std::remove("test_post_stagger.h5");
  const auto& st = g.frames[0].stations;
  EXPECT_NEAR(g.frames[0].fish_mouth.distal_diameter, 0.5 * (st[37].diameter + st[38].diameter), 1e-15);
  EXPECT_NEAR(g.frames[0].fish_mouth.proximal_diameter, 0.5 * (st[2].diameter + st[3].diameter), 1e-15);
  PostSettings bad;
  bad.min_wire_fraction = 1.5;
  EXPECT_THROW(bad.check(), InputError);
  bad = PostSettings{};
  bad.end_samples = 0;
  EXPECT_THROW(bad.check(), InputError);
}

// A conical end (the radius falls by 10 % per mm beyond |z| = 7 mm, as at a flattened
// stent's closing end) with one wire ending 0.01 mm short of, then 0.01 mm beyond, the
// station at -9.5 mm.  The former anchor (the outermost valid station) then moves by one
// station and the proximal diameter jumps by the cone's change over 0.5 mm (6 %); anchored
// at the wires' ends it moves with the wire end, by 0.02 mm x the slope (0.3 %).
TEST(Postprocess, EndDiameterIsContinuousWhenAWireEndCrossesAStation) {
  const double R = 2e-3;
  auto cone = [=](double end_mm) {
    return [=](int w, int hand, double th0, int i) {
      const double z = zi(i) * (w == 0 && zi(i) < 0 ? end_mm / 10.0 : 1.0);
      const double r = R * (1 - 0.1 * std::max(0.0, std::abs(z) * 1e3 - 7.0));
      const double th = th0 + hand * z / R;
      return Vec3(r * std::cos(th), r * std::sin(th), z);
    };
  };
  write_sim("test_post_cone.h5", kN, {{"short", 100, 1.0, cone(9.49)}, {"final", 100, 2.0, cone(9.51)}});
  const SimReader sim("test_post_cone.h5");
  PostSettings grid;
  grid.end_anchor = PostSettings::EndAnchor::kStations;
  const PostResult ends = postprocess(sim, straight_artery(), PostSettings{});
  const PostResult old = postprocess(sim, straight_artery(), grid);
  std::remove("test_post_cone.h5");
  ASSERT_EQ(ends.frames.size(), 2u);
  const double d0 = ends.frames[0].fish_mouth.proximal_diameter, d1 = ends.frames[1].fish_mouth.proximal_diameter;
  EXPECT_NEAR(ends.frames[0].end_s_proximal, -9.49e-3, 1e-12);
  EXPECT_NEAR(ends.frames[1].end_s_proximal, -9.51e-3, 1e-12);
  EXPECT_LT(std::abs(d1 / d0 - 1), 0.005) << d0 << " " << d1;
  EXPECT_GT(d0, d1);  // the window moved 0.02 mm towards the narrow tip
  const double g0 = old.frames[0].fish_mouth.proximal_diameter, g1 = old.frames[1].fish_mouth.proximal_diameter;
  EXPECT_GT(std::abs(g1 / g0 - 1), 0.05) << g0 << " " << g1;
  // the distal end, where every wire reaches 10 mm: the same in both frames
  EXPECT_NEAR(ends.frames[0].fish_mouth.distal_diameter, ends.frames[1].fish_mouth.distal_diameter, 1e-15);
}

TEST(Postprocess, CurvedVesselStationsIgnoreFarWires) {
  // A torus segment: centerline arc of radius 6 mm over 240° in the x–z plane, tube
  // radius 2 mm.  A station plane contains the torus axis and so also cuts the tube on
  // the far side (12 mm away); only the near circle may count.
  const double Rc = 6e-3, R = 2e-3, span = 240.0 * kPi / 180.0;
  auto center = [&](double al) { return Vec3(Rc * (1 - std::cos(al)), 0, Rc * std::sin(al)); };
  auto tangent = [&](double al) { return Vec3(std::sin(al), 0, std::cos(al)); };
  ArteryData art;
  const int M = 481;
  for (int i = 0; i < M; ++i) {
    const double al = -0.5 * span + span * i / (M - 1);
    art.position.push_back(center(al));
    art.tangent.push_back(tangent(al));
    art.s.push_back(Rc * al);
    art.radius.push_back(R);
  }
  art.curvature = 1 / Rc;
  const int n = 801;
  auto node = [&](int, int hand, double th0, int i) {
    const double al = -0.45 * span + 0.9 * span * i / (n - 1);
    const double th = th0 + hand * Rc * al / R;
    const Vec3 nrm(std::cos(al), 0, -std::sin(al));  // towards the arc centre... any ⟂ unit
    return Vec3(center(al) + R * (std::cos(th) * nrm + std::sin(th) * Vec3::UnitY()));
  };
  write_sim("test_post_torus.h5", n, {{"final", 100, 1.0, node}});
  const SimReader sim("test_post_torus.h5");
  const PostResult r = postprocess(sim, art, PostSettings{});
  std::remove("test_post_torus.h5");
  const FramePost& f = r.frames[0];
  int checked = 0;
  for (size_t k = 0; k < r.station_s.size(); ++k) {
    if (std::abs(r.station_s[k]) > 0.4 * span * Rc) continue;  // interior stations
    ASSERT_EQ(f.stations[k].count, 24) << "s = " << r.station_s[k];
    EXPECT_NEAR(f.stations[k].diameter, 2 * R, 0.01 * R) << r.station_s[k];
    EXPECT_LT(f.stations[k].phi, 0.01);
    ++checked;
  }
  EXPECT_GT(checked, 40);
  // Without the search radius the far side is picked up and the section is nonsense.
  PostSettings wide;
  wide.search_radius_factor = 10;
  write_sim("test_post_torus.h5", n, {{"final", 100, 1.0, node}});
  const SimReader sim2("test_post_torus.h5");
  const PostResult r2 = postprocess(sim2, art, wide);
  std::remove("test_post_torus.h5");
  // The station at s = −8.5 mm (α ≈ −81°) has the far side at α + π ≈ 99°, inside the
  // braid's ±108°.
  size_t k0 = 0;
  while (k0 < r2.station_s.size() && std::abs(r2.station_s[k0] + 8.5e-3) > 1e-9) ++k0;
  ASSERT_LT(k0, r2.station_s.size());
  EXPECT_EQ(r.frames[0].stations[k0].count, 24);
  EXPECT_EQ(r2.frames[0].stations[k0].count, 48);
}

TEST(Postprocess, MissingDatasetIsAnInputErrorNamingIt) {
  {
    H5Writer w("test_post_bad.h5", "simulation");
    w.write("/topology/elements", std::vector<int64_t>{0, 1}, {1, 2});
    w.write("/topology/element_wire", std::vector<int64_t>{0});
    w.write("/topology/node_wire", std::vector<int64_t>{0, 0});
    w.write("/topology/rest_length", std::vector<double>{1e-4});
    w.write("/frames/000000/position", std::vector<double>(6, 0.0), {2, 3});
    w.attr("/frames/000000", "time", 0.0);
    w.attr("/frames/000000", "deployment", 0.0);
    w.finish();
  }
  const SimReader sim("test_post_bad.h5");
  try {
    sim.read_frame(0);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/frames/000000/energy_stretch"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("test_post_bad.h5"), std::string::npos);
  }
  std::remove("test_post_bad.h5");
}
