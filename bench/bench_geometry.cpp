// Wall queries per wire node, each against its straightforward baseline in the same run:
//  * the artery wall: trilinear SDF grid value + normal (what a node near the wall pays;
//    farther than its radius only the value) against the
//    exact signed distance to the centerline tube it was filled from (TubeDistance);
//  * the catheter centerline: the per-node hinted descent (Centerline::project_from,
//    what CatheterWall::sample_node pays) against the strided scan project_near and the
//    full scan project;
//  * the catheter wall in the deployment, the tip halfway along the stent: sample_node
//    with the release bounds (catheter.h) against the same without them.
// Scene: the artery of kappa = 0.094/mm (720 centerline samples of 0.1 mm) and 5,160
// query points on a 24 x 214 braid of radius 1.8 mm around it (the deployed stent),
// moved by 1 um between calls as in a step.
//
//   build/bench/bench_geometry
// Counter ns_per_node = cost per node query.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "core/artery_geometry.h"
#include "core/centerline.h"
#include "core/sdf_fill.h"
#include "core/sdf_grid.h"
#include "core/walls.h"
#include "sim/catheter.h"

using namespace braid;

namespace {

struct Scene {
  CenterlineSamples c;
  std::vector<Vec3> x;
};

const Scene& scene() {
  static const Scene s = [] {
    Scene sc;
    ArteryParams p;
    p.curvature = 94;  // 1/m
    sc.c = artery_centerline(p);
    const int wires = 24, nodes = 215;
    for (int w = 0; w < wires; ++w) {
      for (int i = 0; i < nodes; ++i) {
        const Real sv = -11.35e-3 + 22.7e-3 * i / (nodes - 1);
        const Vec3 t = artery_tangent(p, sv);
        const Vec3 n1 = t.unitOrthogonal(), n2 = t.cross(n1);
        const Real phi = (w < 12 ? 1 : -1) * sv / 22.7e-3 * 2 * M_PI + 2 * M_PI * (w % 12) / 12;
        sc.x.push_back(artery_point(p, sv) + 1.8e-3 * (std::cos(phi) * n1 + std::sin(phi) * n2));
      }
    }
    return sc;
  }();
  return s;
}

void counters(benchmark::State& st, size_t n) {
  st.counters["ns_per_node"] =
      benchmark::Counter(double(st.iterations()) * n, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_SdfGridQuery(benchmark::State& st) {
  const Scene& sc = scene();
  const Real h = st.range(0) * 1e-4;  // cell [m]
  TubeDistance tube(sc.c.point, std::vector<Real>(sc.c.point.size(), 2e-3), 10e-3);
  Vec3 lo = sc.x[0], hi = sc.x[0];
  for (const Vec3& x : sc.x) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  SdfGrid g = sdf_grid_box(lo, hi, h, 3e-3);
  fill_sdf(g, tube);
  const bool value_only = st.range(1) == 1;
  Real acc = 0, shift = 0;
  for (auto _ : st) {
    shift = shift > 0 ? 0 : 1e-6;
    for (const Vec3& x : sc.x) {
      if (value_only) {
        acc += g.value(x + Vec3(shift, 0, 0));
      } else {
        Vec3 n;
        acc += g.value_and_normal(x + Vec3(shift, 0, 0), n) + n.x();
      }
    }
  }
  benchmark::DoNotOptimize(acc);
  char label[80];
  std::snprintf(label, sizeof label, "SdfGrid::%s, cell %.1f mm", value_only ? "value (far from the wall)" : "value_and_normal",
                st.range(0) / 10.0);
  st.SetLabel(label);
  counters(st, sc.x.size());
}
BENCHMARK(BM_SdfGridQuery)->Args({10, 0})->Args({5, 0})->Args({10, 1})->Unit(benchmark::kMicrosecond);

// What a wire node of radius 20 um costs the artery wall per step: SdfWall::sample_node
// unbound (the grid value for every node) against bound nodes (the Lipschitz bound of the
// node's last lookup skips the grid while the node stays out of reach).
void BM_SdfWallNode(benchmark::State& st) {
  const Scene& sc = scene();
  TubeDistance tube(sc.c.point, std::vector<Real>(sc.c.point.size(), 2e-3), 10e-3);
  Vec3 lo = sc.x[0], hi = sc.x[0];
  for (const Vec3& x : sc.x) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  auto g = std::make_shared<SdfGrid>(sdf_grid_box(lo, hi, 1e-3, 3e-3));
  fill_sdf(*g, tube);
  SdfWall wall(g);
  const bool bound = st.range(0) == 1;
  const int n = static_cast<int>(sc.x.size());
  if (bound) wall.bind_nodes(n);
  Real acc = 0, shift = 0;
  WallSample ws;
  for (auto _ : st) {
    shift = shift > 0 ? 0 : 1e-6;
    for (int i = 0; i < n; ++i) {
      wall.sample_node(bound ? i : -1, sc.x[i] + Vec3(shift, 0, 0), 0, 20e-6, ws);
      acc += ws.distance;
    }
  }
  benchmark::DoNotOptimize(acc);
  st.SetLabel(bound ? "SdfWall::sample_node, bound nodes (Lipschitz skip)" : "SdfWall::sample_node, unbound (grid value)");
  counters(st, sc.x.size());
}
BENCHMARK(BM_SdfWallNode)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_ExactTubeDistance(benchmark::State& st) {
  const Scene& sc = scene();
  TubeDistance tube(sc.c.point, std::vector<Real>(sc.c.point.size(), 2e-3), 10e-3);
  const bool hinted = st.range(0) == 1;
  std::vector<int> hint(sc.x.size(), -1);
  Real acc = 0, shift = 0;
  for (auto _ : st) {
    shift = shift > 0 ? 0 : 1e-6;
    for (size_t i = 0; i < sc.x.size(); ++i) {
      int h = hinted ? hint[i] : -1;
      acc += tube.signed_distance(sc.x[i] + Vec3(shift, 0, 0), h);
      hint[i] = h;
    }
  }
  benchmark::DoNotOptimize(acc);
  st.SetLabel(hinted ? "baseline: exact tube distance, hinted" : "baseline: exact tube distance");
  counters(st, sc.x.size());
}
BENCHMARK(BM_ExactTubeDistance)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// 0: Centerline::project (full scan), 1: project_near (strided), 2: project_from (hinted)
void BM_CatheterProjection(benchmark::State& st) {
  const Scene& sc = scene();
  const Centerline c(sc.c.point, sc.c.s);
  const int mode = static_cast<int>(st.range(0));
  std::vector<int> hint(sc.x.size(), -1);
  Real acc = 0, shift = 0;
  for (auto _ : st) {
    shift = shift > 0 ? 0 : 1e-6;
    for (size_t i = 0; i < sc.x.size(); ++i) {
      const Vec3 x = sc.x[i] + Vec3(shift, 0, 0);
      Centerline::Projection p;
      if (mode == 0) p = c.project(x);
      else if (mode == 1) p = c.project_near(x);
      else p = c.project_from(x, hint[i]);
      hint[i] = p.segment;
      acc += p.distance;
    }
  }
  benchmark::DoNotOptimize(acc);
  st.SetLabel(mode == 0 ? "baseline: full scan" : mode == 1 ? "strided scan (project_near)" : "hinted descent (project_from)");
  counters(st, sc.x.size());
}
BENCHMARK(BM_CatheterProjection)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);

// The deployment's catheter at the final bend with its tip withdrawn over range(1) % of
// the stent (50: half the nodes released, 100: the relaxation).  range(0) = 0: no release
// bounds (every node projected), 1: with them.
void BM_CatheterWallDeploy(benchmark::State& st) {
  const Scene& sc = scene();
  const Centerline artery(sc.c.point, sc.c.s);
  CatheterSchedule cs;
  cs.crimp_end = 1;
  cs.bend_end = 2;
  cs.deploy_end = 3;
  cs.r_crimped = 0.35e-3;
  cs.tip_start = 11.6e-3;
  cs.tip_end = -11.6e-3;
  CatheterWall w(CatheterPath(artery, 0), cs);
  const int n = static_cast<int>(sc.x.size());
  w.bind_nodes(n);
  w.set_release_bounds(st.range(0) == 1);
  const Real t = 2 + st.range(1) / 100.0;
  w.update(t);
  Real acc = 0, shift = 0;
  for (auto _ : st) {
    shift = shift > 0 ? 0 : 1e-6;
    for (int i = 0; i < n; ++i) {
      WallSample ws;
      if (w.sample_node(i, sc.x[i] + Vec3(shift, 0, 0), t, 20e-6, ws)) acc += ws.distance;
    }
  }
  benchmark::DoNotOptimize(acc);
  st.counters["bounded_nodes"] = w.released_bounds();
  st.SetLabel(st.range(0) == 1 ? "CatheterWall::sample_node, release bounds" : "baseline: CatheterWall::sample_node, no release bounds");
  counters(st, sc.x.size());
}
BENCHMARK(BM_CatheterWallDeploy)->Args({0, 50})->Args({1, 50})->Args({0, 100})->Args({1, 100})->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
