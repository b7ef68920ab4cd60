// Wire-wire contact cost on a crimped-like braid, cell-list broad phase against brute
// force, in one run.
//
// Scene: 24 wires (12 per hand) x 200 elements of 0.15 mm, Ø 0.04 mm, helices at 45 deg
// on a 0.35 mm-radius cylinder (the crimped stent).  The two hands sit 0.95 wire radii
// outside / inside the cylinder, so that every crossing penetrates by 0.1 r.
//
//   build/bench/bench_contact                       # all
//   build/bench/bench_contact --benchmark_filter=Step
//
// BM_WallContactQuietNodes: the artery term with and without the quiet balls (nodes far
// from a static wall skip its query), in one run.
//
// BM_IntegratorStepAudit: the cost of the energy audit (Integrator::set_energy_audit) on
// full integrator steps of the same braid built as a rod model, with the wire-wire
// contacts and optionally a catheter-like cylinder around it (1 or 2 force terms), audit
// off (the baseline) and on, in one run.
//
// Counters: ns_per_element = cost per element and per step (or per build); pairs =
// candidates; contacts = active contacts; rebuild_every = steps between broad-phase
// rebuilds for the moving variant.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cmath>

#include "core/broad_phase.h"
#include "core/integrator.h"
#include "core/rod_builder.h"
#include "core/sdf_fill.h"
#include "core/segment_distance.h"
#include "core/wall_contact.h"
#include "core/walls.h"
#include "core/wire_contact.h"

using namespace braid;

namespace {

struct Braid {
  RodModel model;
  RodState state;
};

Braid crimped_braid(int wires_per_hand = 12, int elements = 200) {
  const Real R = 0.35e-3, r = 0.02e-3, l = 0.15e-3, angle = M_PI / 4;
  const Real d = 0.04e-3, E = 225e9, G = 98e9, rho = 9130;
  Braid b;
  Section s;
  s.EA = E * M_PI * d * d / 4;
  s.EI = E * M_PI * std::pow(d, 4) / 64;
  s.GJ = 2 * G * M_PI * std::pow(d, 4) / 64;
  s.rho_A = rho * M_PI * d * d / 4;
  s.radius = r;
  b.model.sections.push_back(s);
  for (int hand : {+1, -1}) {
    const Real Rh = R + hand * 0.95 * r;
    for (int k = 0; k < wires_per_hand; ++k) {
      Wire w;
      w.first_node = b.model.num_nodes();
      w.node_count = elements + 1;
      w.first_element = b.model.num_elements();
      w.hand = hand;
      const int wi = static_cast<int>(b.model.wires.size());
      b.model.wires.push_back(w);
      const Real phi0 = 2 * M_PI * k / wires_per_hand;
      // Arc length ds along a 45-degree helix: d(phi) = ds sin(angle) / Rh, dz = ds cos(angle).
      for (int i = 0; i <= elements; ++i) {
        const Real sarc = i * l;
        const Real phi = phi0 + hand * sarc * std::sin(angle) / Rh;
        b.state.x.emplace_back(Rh * std::cos(phi), Rh * std::sin(phi), sarc * std::cos(angle));
        b.state.v.push_back(Vec3::Zero());
        b.state.q.push_back(Quat::Identity());
        b.state.w.push_back(Vec3::Zero());
        b.model.node_wire.push_back(wi);
        b.model.node_mass.push_back(s.rho_A * l * (i == 0 || i == elements ? 0.5 : 1.0));
        b.model.node_inertia.push_back(1e-20);
        b.model.node_radius.push_back(r);
      }
      for (int i = 0; i < elements; ++i) {
        Element e;
        e.nodes = {{w.first_node + i, w.first_node + i + 1}};
        e.wire = wi;
        e.rest_length = l;
        b.model.elements.push_back(e);
      }
    }
  }
  return b;
}

const Real kSkin = 0.04e-3;  // 2 wire radii (the WireContact default)

void BM_BroadPhaseBuildCellList(benchmark::State& st) {
  Braid b = crimped_braid();
  BroadPhase bp(b.model, BroadPhaseParams{kSkin, 1});
  for (auto _ : st) {
    bp.build(b.state.x);
    benchmark::DoNotOptimize(bp.pairs().data());
  }
  st.counters["pairs"] = bp.pairs().size();
  st.counters["cells"] = bp.cells();
  st.counters["ns_per_element"] =
      benchmark::Counter(double(st.iterations()) * b.model.num_elements(), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_BroadPhaseBuildCellList)->Unit(benchmark::kMillisecond);

void BM_BroadPhaseBruteForce(benchmark::State& st) {
  Braid b = crimped_braid();
  std::vector<ElementPair> pairs;
  for (auto _ : st) {
    pairs = brute_force_pairs(b.model, b.state.x, BroadPhaseParams{kSkin, 1});
    benchmark::DoNotOptimize(pairs.data());
  }
  st.counters["pairs"] = pairs.size();
  st.counters["ns_per_element"] =
      benchmark::Counter(double(st.iterations()) * b.model.num_elements(), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_BroadPhaseBruteForce)->Unit(benchmark::kMillisecond)->Iterations(2);

// One contact evaluation per step on the candidate list (no rebuild: static braid).
// Arg: 1 = the kink shares' gradient in the force (share_gradient), 0 = without it (the default).
void BM_WireContactStep(benchmark::State& st) {
  Braid b = crimped_braid();
  WireContactParams wp;
  wp.share_gradient = st.range(0) != 0;
  WireContact wc(b.model, wp);
  NodalForces f;
  f.reset(b.model.num_nodes());
  for (auto _ : st) {
    wc.accumulate(b.model, b.state, 2e-8, f);
    wc.commit();
  }
  wc.record_contacts(true);  // once more, for the contact count (not timed)
  wc.accumulate(b.model, b.state, 2e-8, f);
  st.counters["pairs"] = wc.broad_phase().pairs().size();
  st.counters["contacts"] = wc.contacts().size();
  st.counters["ns_per_element"] =
      benchmark::Counter(double(st.iterations()) * b.model.num_elements(), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_WireContactStep)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// Brute-force narrow phase: every non-excluded element pair tested every step.
void BM_BruteForceNarrowStep(benchmark::State& st) {
  Braid b = crimped_braid();
  BroadPhase excl(b.model, BroadPhaseParams{kSkin, 1});
  const int E = b.model.num_elements();
  long contacts = 0;
  for (auto _ : st) {
    contacts = 0;
    for (int a = 0; a < E; ++a)
      for (int c = a + 1; c < E; ++c) {
        if (excl.excluded(a, c)) continue;
        const auto& ea = b.model.elements[a].nodes;
        const auto& ec = b.model.elements[c].nodes;
        const SegmentClosest sc = segment_closest(b.state.x[ea[0]], b.state.x[ea[1]], b.state.x[ec[0]], b.state.x[ec[1]]);
        contacts += sc.distance < 2 * 0.02e-3;
      }
    benchmark::DoNotOptimize(contacts);
  }
  st.counters["contacts"] = contacts;
  st.counters["ns_per_element"] = benchmark::Counter(double(st.iterations()) * E, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_BruteForceNarrowStep)->Unit(benchmark::kMillisecond)->Iterations(2);

// A braid expanding radially at 0.5 m/s with dt = 2e-8 s (1e-8 m per step, far faster
// than a quasi-static deployment): the rebuild frequency (expected every
// (skin/2) / (vr dt) = 2001 steps) and its amortised cost.  Arg: 1 = skip the pairs the
// broad phase shows apart (the default), 0 = evaluate every candidate (the baseline).
void BM_WireContactStepExpanding(benchmark::State& st) {
  Braid b = crimped_braid();
  WireContactParams wp;
  wp.skip_far_pairs = st.range(0) != 0;
  WireContact wc(b.model, wp);
  NodalForces f;
  f.reset(b.model.num_nodes());
  const Real dt = 2e-8, vr = 0.5;
  std::vector<Vec3> er(b.model.num_nodes());
  for (int i = 0; i < b.model.num_nodes(); ++i) {
    er[i] = Vec3(b.state.x[i].x(), b.state.x[i].y(), 0).normalized();
    b.state.v[i] = vr * er[i];
  }
  long steps = 0, skipped = 0, candidates = 0;
  for (auto _ : st) {
    wc.accumulate(b.model, b.state, dt, f);
    skipped += wc.skipped_pairs();
    candidates += static_cast<long>(wc.broad_phase().pairs().size());
    wc.commit();
    for (int i = 0; i < b.model.num_nodes(); ++i) b.state.x[i] += dt * b.state.v[i];
    ++steps;
  }
  const long builds = wc.broad_phase().builds();
  st.counters["rebuilds"] = builds;
  st.counters["skipped_share"] = candidates > 0 ? double(skipped) / candidates : 0;
  st.counters["rebuild_every"] = builds > 1 ? double(steps) / (builds - 1) : double(steps);
  st.counters["ns_per_element"] =
      benchmark::Counter(double(st.iterations()) * b.model.num_elements(), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_WireContactStepExpanding)->Arg(1)->Arg(0)->Unit(benchmark::kMicrosecond)->Iterations(8005);

// The artery term of a step where no node is near the wall (the crimped braid in a grid
// SDF of a 1 mm-radius lumen, every node moving 1 um back and forth): WallContact with
// the quiet balls (the default: a node inside its ball skips the wall's query) against
// querying every node (SdfWall::sample_node and its own Lipschitz skip), in one run.
// Arg: 1 = quiet balls, 0 = the baseline.
void BM_WallContactQuietNodes(benchmark::State& st) {
  Braid b = crimped_braid();
  Vec3 lo = b.state.x[0], hi = lo;
  for (const Vec3& x : b.state.x) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  auto g = std::make_shared<SdfGrid>(sdf_grid_box(lo, hi, 0.25e-3, 1e-3));
  fill_sdf(*g, [](const Vec3& p, int&) { return 1e-3 - std::hypot(p.x(), p.y()); });
  WallContact wc(b.model);
  wc.add_wall(std::make_shared<SdfWall>(g), default_artery_contact());
  wc.skip_quiet_nodes(st.range(0) != 0);
  NodalForces f;
  f.reset(b.model.num_nodes());
  const std::vector<Vec3> x0 = b.state.x;
  long k = 0;
  for (auto _ : st) {
    const Real shift = (k++ % 2) * 1e-6;
    for (size_t i = 0; i < x0.size(); ++i) b.state.x[i] = x0[i] + Vec3(shift, 0, 0);
    wc.accumulate(b.model, b.state, 2e-8, f);
    wc.commit();
  }
  st.counters["quiet_share"] = double(wc.quiet_nodes(0)) / b.model.num_nodes();
  st.SetLabel(st.range(0) ? "quiet balls" : "every node queried");
  st.counters["ns_per_node"] =
      benchmark::Counter(double(st.iterations()) * b.model.num_nodes(), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_WallContactQuietNodes)->Arg(1)->Arg(0)->Unit(benchmark::kMicrosecond);

// Catheter tube sampling per node: 200-segment centerline, pruned projection vs the
// plain Centerline::project.
Centerline bench_centerline() {
  std::vector<Vec3> pts;
  for (int i = 0; i <= 200; ++i) pts.emplace_back(0.02 * (1 - std::cos(i * 0.002)), 0, 0.02 * std::sin(i * 0.002));
  return Centerline(pts, 0.0);
}

void BM_TubeWallSample(benchmark::State& st) {
  Braid b = crimped_braid();
  TubeMotion m;
  m.radius = [](Real) { return 0.4e-3; };
  m.s_lo = [](Real) { return -1.0; };
  m.s_hi = [](Real) { return 1.0; };
  TubeWall w(bench_centerline(), m);
  const bool plain = st.range(0) == 1;
  Real acc = 0;
  for (auto _ : st) {
    for (const Vec3& x : b.state.x) {
      if (plain) {
        acc += w.centerline().project(x, true).distance;
      } else {
        WallSample s;
        w.sample(x, 0, s);
        acc += s.distance;
      }
    }
  }
  benchmark::DoNotOptimize(acc);
  st.SetLabel(plain ? "Centerline::project" : "TubeWall::sample");
  st.counters["ns_per_node"] =
      benchmark::Counter(double(st.iterations()) * b.state.x.size(), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_TubeWallSample)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// Full integrator steps (fixed 1e-8 s, one thread) on the crimped braid as a rod model
// (the paper wire, rod_model masses): wire-wire contacts, plus with st.range(1) == 2 an
// inside cylinder 1.9 wire radii outside the mid-surface that the outer hand presses
// into.  st.range(0) = 1 turns the energy audit on.  A fixed number of steps, so both
// variants follow the same trajectory (the audit changes no force: bitwise the same run).
void BM_IntegratorStepAudit(benchmark::State& st) {
  omp_set_num_threads(1);
  const bool audit = st.range(0) == 1;
  const int terms = int(st.range(1));
  const Real R = 0.35e-3, r = 0.02e-3, l = 0.15e-3;
  std::vector<WireInput> wires;
  for (int hand : {+1, -1}) {
    const Real Rh = R + hand * 0.95 * r, pitch = 2 * M_PI * Rh;  // 45 deg
    const Real turns = 200 * l / (std::sqrt(2.0) * pitch);
    for (int k = 0; k < 12; ++k) {
      WireInput w;
      w.reference = helix_wire(Vec3::Zero(), Rh, hand * pitch, turns, 200, 2 * M_PI * k / 12);
      w.current = w.reference;
      w.hand = hand;
      wires.push_back(w);
    }
  }
  RodState state;
  const RodModel model = rod_model({circular_section(2 * r, 225e9, 98e9, 9130)}, wires, {}, state);
  WireContact ww(model, WireContactParams());
  WallContact wall(model);
  wall.add_wall(std::make_shared<CylinderWall>(Vec3::Zero(), Vec3::UnitZ(), R + 1.9 * r, CylinderWall::Side::kInside),
                default_catheter_contact(), "cylinder");
  IntegratorSettings set;
  set.mode = IntegratorSettings::Mode::kFixed;
  set.dt = 1e-8;
  Integrator integ(model, state, set);
  integ.add_term(&ww);
  if (terms == 2) integ.add_term(&wall);
  integ.set_energy_audit(audit);
  integ.initialize();
  for (auto _ : st) integ.step();
  if (audit) st.counters["audit_total_J"] = integ.energy_audit().total();
  st.SetLabel(audit ? "audit on" : "audit off");
  st.counters["ns_per_element"] =
      benchmark::Counter(double(st.iterations()) * model.num_elements(), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_IntegratorStepAudit)
    ->ArgsProduct({{0, 1}, {1, 2}})
    ->ArgNames({"audit", "terms"})
    ->Unit(benchmark::kMicrosecond)
    ->Iterations(3000);

}  // namespace

BENCHMARK_MAIN();
