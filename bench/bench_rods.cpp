// Rod mechanics cost: the element force kernel, the assembled internal forces and one
// full integrator step, on a stent-sized set of 24 helical wires x 200 elements (the
// paper's wire, 0.15 mm elements), at 1 and 2 OpenMP threads; the step also for 2 to 48
// wires (400 to 9,600 elements: cost against size, and where threads start to pay), and
// with the stretch inertia against the lumped masses, and with the node-by-node predictor
// and corrector against the component loops.  Reported as
// ns_per_element (per element evaluation, or per element-step for the integrator).
// The "naive" kernel forms the explicit 12x7 B matrix and multiplies (baseline); the
// "pair" kernel is the one internal_forces uses, two elements per call.
//
//   build/bench/bench_rods --benchmark_min_time=0.5
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cmath>
#include <random>

#include "core/beam_element.h"
#include "core/integrator.h"
#include "core/internal_forces.h"
#include "core/rod_builder.h"
#include "core/rotation.h"

using namespace braid;

namespace {

struct Stent {
  RodModel model;
  RodState state;
};

// 24 wires (12 per hand) on a 45 deg helix of radius 2.5 mm, 200 elements of ~0.15 mm,
// deformed a little (random) so every element has non-zero forces.
// `wires` (even) of `elements` elements each: the cost-vs-size scaling.
Stent stent(int n_wires = 24, int elements = 200, Real stretch_inertia_factor = 0) {
  Stent s;
  std::vector<WireInput> wires;
  const Real r = 2.5e-3, pitch = 2 * M_PI * r;  // 45 deg
  const Real turns = elements * 0.15e-3 / (std::sqrt(2.0) * 2 * M_PI * r);
  const int half = n_wires / 2;
  for (int k = 0; k < n_wires; ++k) {
    WireInput w;
    const Real hand = k < half ? 1 : -1;
    w.reference = helix_wire(Vec3::Zero(), r, hand * pitch, turns, elements, 2 * M_PI * (k % half) / half);
    w.current = w.reference;
    w.hand = int(hand);
    wires.push_back(w);
  }
  MassOptions mass;
  mass.stretch_inertia_factor = stretch_inertia_factor;
  s.model = rod_model({circular_section(40e-6, 225e9, 98e9, 9130)}, wires, mass, s.state);
  std::mt19937 rng(1);
  std::normal_distribution<Real> n01;
  for (int i = 0; i < s.model.num_nodes(); ++i) {
    s.state.x[i] += 1e-6 * Vec3(n01(rng), n01(rng), n01(rng));
    s.state.q[i] = rotate_spatial(s.state.q[i], 1e-2 * Vec3(n01(rng), n01(rng), n01(rng)));
  }
  return s;
}

void per_element(benchmark::State& st, int elements) {
  st.counters["ns_per_element"] = benchmark::Counter(
      double(st.iterations()) * elements * 1e-9,
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_ElementKernel(benchmark::State& st) {
  Stent s = stent();
  std::vector<ElementForces> out(s.model.num_elements());
  for (auto _ : st) {
    for (int e = 0; e < s.model.num_elements(); ++e) {
      const Element& E = s.model.elements[e];
      beam_forces(s.model.sections[0], E, s.state.x[E.nodes[0]], s.state.x[E.nodes[1]],
                  s.state.q[E.nodes[0]], s.state.q[E.nodes[1]], out[e]);
    }
    benchmark::DoNotOptimize(out.data());
  }
  per_element(st, s.model.num_elements());
}
BENCHMARK(BM_ElementKernel)->Unit(benchmark::kMicrosecond);

// The kernel's inputs for every element of `s`, with the nodes' rotation matrices made
// once, as internal_forces prepares them; `R` owns the matrices the inputs point to.
struct KernelInputs {
  std::vector<Mat3> R;
  std::vector<BeamPairInput> in;
  explicit KernelInputs(const Stent& s) : R(s.model.num_nodes()) {
    for (int i = 0; i < s.model.num_nodes(); ++i) R[i] = s.state.q[i].toRotationMatrix();
    for (const Element& E : s.model.elements)
      in.push_back(BeamPairInput{&s.model.sections[0], &E, &s.state.x[E.nodes[0]], &s.state.x[E.nodes[1]],
                                 &R[E.nodes[0]], &R[E.nodes[1]]});
  }
  KernelInputs(const KernelInputs&) = delete;
  KernelInputs& operator=(const KernelInputs&) = delete;
};

// The same kernel two elements per call (the lanes of a vector register), as
// internal_forces calls it without AVX.
void BM_ElementKernelPair(benchmark::State& st) {
  Stent s = stent();
  const int ne = s.model.num_elements();
  const KernelInputs k(s);
  std::vector<ElementForces> out(ne);
  for (auto _ : st) {
    for (int e = 0; e + 1 < ne; e += 2) beam_forces_pair(k.in[e], k.in[e + 1], out[e], out[e + 1]);
    benchmark::DoNotOptimize(out.data());
  }
  per_element(st, ne - ne % 2);
}
BENCHMARK(BM_ElementKernelPair)->Unit(benchmark::kMicrosecond);

// Four elements per call (AVX lanes; two pairs where the CPU has no AVX), as
// internal_forces calls it on this machine.
void BM_ElementKernelQuad(benchmark::State& st) {
  Stent s = stent();
  const int ne = s.model.num_elements();
  const KernelInputs k(s);
  std::vector<ElementForces> out(ne);
  for (auto _ : st) {
    for (int e = 0; e + 3 < ne; e += 4) {
      const BeamPairInput* pin[4] = {&k.in[e], &k.in[e + 1], &k.in[e + 2], &k.in[e + 3]};
      ElementForces* pout[4] = {&out[e], &out[e + 1], &out[e + 2], &out[e + 3]};
      beam_forces_quad(pin, pout);
    }
    benchmark::DoNotOptimize(out.data());
  }
  per_element(st, ne - ne % 4);
  st.SetLabel(beam_forces_quad_vectorized() ? "avx" : "no avx: two pairs");
}
BENCHMARK(BM_ElementKernelQuad)->Unit(benchmark::kMicrosecond);

void BM_ElementKernelNaiveB(benchmark::State& st) {
  Stent s = stent();
  std::vector<Eigen::Matrix<Real, 12, 1>> out(s.model.num_elements());
  for (auto _ : st) {
    for (int e = 0; e < s.model.num_elements(); ++e) {
      const Element& E = s.model.elements[e];
      const Mat3 Ra = s.state.q[E.nodes[0]].toRotationMatrix(), Rb = s.state.q[E.nodes[1]].toRotationMatrix();
      const Vec3& xa = s.state.x[E.nodes[0]];
      const Vec3& xb = s.state.x[E.nodes[1]];
      const auto loc = local_deformations(E, xa, xb, Ra, Rb);
      out[e] = -(transformation_matrix(E, xa, xb, Ra, Rb) * local_forces(s.model.sections[0], E.rest_length, loc));
    }
    benchmark::DoNotOptimize(out.data());
  }
  per_element(st, s.model.num_elements());
}
BENCHMARK(BM_ElementKernelNaiveB)->Unit(benchmark::kMicrosecond);

// Args: threads, chain path (1, the default for the builders' wires; 0 = the gather path,
// the baseline: matrices per node, an element buffer and lists; bitwise the same forces).
void BM_InternalForces(benchmark::State& st) {
  omp_set_num_threads(int(st.range(0)));
  Stent s = stent();
  NodalForces f;
  ElementEnergies en;
  InternalForceWorkspace ws;
  ws.chain_path = st.range(1) != 0;
  for (auto _ : st) {
    internal_forces(s.model, s.state, f, &en, &ws);
    benchmark::DoNotOptimize(f.f.data());
  }
  per_element(st, s.model.num_elements());
}
BENCHMARK(BM_InternalForces)
    ->ArgsProduct({{1, 2}, {0, 1}})
    ->ArgNames({"threads", "chain"})
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();

// Fixed steps of 1e-8 s on `s` with st.range(0) threads (node-by-node predictor and
// corrector when `component_loops` is false: the baseline of BM_IntegratorStepNodeLoops).
void time_steps(benchmark::State& st, Stent s, bool component_loops = true) {
  omp_set_num_threads(int(st.range(0)));
  IntegratorSettings set;
  set.mode = IntegratorSettings::Mode::kFixed;
  set.dt = 1e-8;
  Integrator integ(s.model, s.state, set);
  integ.set_component_loops(component_loops);
  integ.initialize();
  for (auto _ : st) integ.step();
  per_element(st, s.model.num_elements());
}

// Args: threads, wires (elements per wire 200): cost against threads and model size.
void BM_IntegratorStep(benchmark::State& st) { time_steps(st, stent(int(st.range(1)))); }
BENCHMARK(BM_IntegratorStep)
    ->ArgsProduct({{1, 2}, {2, 6, 12, 24, 48}})
    ->ArgNames({"threads", "wires"})
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();

// Args: threads, stretch inertia factor (0 = the lumped baseline, the same run): the cost
// of the stretch-inertia solve (one tridiagonal sweep per wire and step) on 24 wires.
void BM_IntegratorStepStretchInertia(benchmark::State& st) { time_steps(st, stent(24, 200, Real(st.range(1)))); }
BENCHMARK(BM_IntegratorStepStretchInertia)
    ->ArgsProduct({{1, 2}, {0, 4}})
    ->ArgNames({"threads", "beta"})
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();

// Args: threads, component loops (1, the default; 0 = node by node, the baseline, bitwise
// the same steps): the predictor and corrector as loops over the vector components, 24 wires.
void BM_IntegratorStepNodeLoops(benchmark::State& st) { time_steps(st, stent(), st.range(1) != 0); }
BENCHMARK(BM_IntegratorStepNodeLoops)
    ->ArgsProduct({{1, 2}, {0, 1}})
    ->ArgNames({"threads", "component_loops"})
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
