# braidsim: the user's entry point.  See README.md.
#   make          set up, build, run the quick reproduction sweep (results/quick/)
#   make paper    the full-resolution paper sweep (results/paper/)
#   make test     every test tier (C++ unit/verification, ASan+UBSan unit, Python, workflow)
#   make bench    the benchmarks: micro, the two work-precision studies and the ensembles below (results/bench/)
#   make design   the design study of braid angle, wires and friction (results/design_quick/)
#   make flattening  why the stent stays flat in the 0.094/mm bend (results/flat_quick/)
#   make step-sensitivity  how far the results move with the time step alone (results/step_sens_quick/)
#   make pusher-study      work-precision with the stent held by a pusher (results/pusher_quick/)
#   make pusher-paper-study  the same for the paper stent, 40 deployments (results/pusher_paper/)
#   make wp-free-study     the first work-precision study, free ends (results/wp_quick/)
#   make ensemble-study    five-run ensembles per mass scaling, their means compared (results/ensemble_quick/)
#   make ensemble-default-study  the current default against the real mass, ten runs each (results/ensemble_default/)
#   make ensemble-share-gradient-study  the same with the kink shares' gradient, six runs each (results/ensemble_share_gradient/)
#   make reference-slow-study  the real mass with every phase twice as slow against the default, four runs each (results/reference_slow/)
#   make ensemble-hold-study  the default against the real mass with the proximal end gripped until the tip passes it (results/ensemble_hold/)
#   make relaxation-study  the relaxation criterion: each looser one's QoIs on the same trajectory (results/relax_{quick,paper}/)
#   make bench-tests  the radial-force bench test of the quick stent (results/bench_tests/)
#   make stress   the stress suite (configs/stress/, results/stress/; docs/robustness.md)
#   make fuzz     libFuzzer on the YAML, mesh and HDF5 readers (FUZZ_SECONDS each, build-fuzz/)
# Python always runs under Debian's interpreter (/usr/bin/python3), never `python3` on PATH.

PY      ?= /usr/bin/python3
JOBS    ?= $(shell nproc)
CORES   ?= $(JOBS)
BUILD   ?= build
ASAN    ?= build-asan
SNAKE   := $(PY) -m snakemake
# OpenMP threads sleep instead of spinning while they wait: the tests run side by side
# (ctest -j) on shared cores, where spinning slows a run many times over
# (docs/model_rods.md).  The workflow's braid-sim jobs set their own policy (config
# omp_wait_policy, libgomp's default unless set: docs/workflow.md).
export OMP_WAIT_POLICY ?= passive

.PHONY: all setup build build-asan quick paper test test-cpp test-asan test-python test-workflow bench design flattening step-sensitivity pusher-study pusher-paper-study wp-free-study ensemble-study ensemble-default-study ensemble-share-gradient-study reference-slow-study ensemble-hold-study relaxation-study bench-tests stress fuzz clean

all: quick

setup:
	@scripts/setup.sh

$(BUILD)/CMakeCache.txt:
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release

build: setup $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS)

build-asan: setup
	cmake -S . -B $(ASAN) -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g" -DBRAID_SANITIZE=ON -DBRAID_BUILD_BENCH=OFF
	cmake --build $(ASAN) -j $(JOBS) --target test_core test_io

# Independent cases one thread each, side by side: on 2 shared cores two 1-thread jobs
# beat one 2-thread job (docs/performance.md, bench_rods).  Empty it to give every
# simulation all cores (e.g. a single case: make quick ONE_PER_CORE=).
ONE_PER_CORE ?= --set-threads sim=1 crimp=1 sdf=1 bench_test=1

quick: build
	@if [ -f workflow/Snakefile ]; then \
	  $(SNAKE) -s workflow/Snakefile --configfile configs/quick.yaml -c $(CORES) --keep-going $(ONE_PER_CORE); \
	else echo "workflow not implemented yet: built the executables in $(BUILD)/bin"; fi

paper: build
	$(SNAKE) -s workflow/Snakefile --configfile configs/paper.yaml -c $(CORES) $(ONE_PER_CORE)

test: test-cpp test-asan test-python test-workflow

test-cpp: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS) --timeout 900

test-asan: build-asan
	cd $(ASAN) && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
	  ctest --output-on-failure -j $(JOBS) -L 'core|io' --timeout 900

test-python: setup
	$(PY) -m pytest -q analysis/tests

test-workflow: build
	@if [ -x tests/workflow/run.sh ]; then tests/workflow/run.sh; \
	else echo "workflow tests: workflow not implemented yet"; fi

# The benchmark suite (docs/performance.md): micro benchmarks (ns per node / element /
# step, each against its baseline), then the work-precision studies of the quick and the
# paper stent with the pusher, the quick stent's ensembles (five per setting, and the current
# default against the real mass, ten each, with the kink shares' gradient, six each, and against
# the real mass twice as slow, four each, and with the proximal end gripped, six each) and the relaxation criterion (≈ 20 h on 2 cores; their
# tables and plots are copied to results/bench/).
bench: build
	@mkdir -p results/bench
	@for b in $(BUILD)/bench/*; do [ -x "$$b" ] && { "$$b" --benchmark_out=results/bench/$$(basename $$b).json \
	    --benchmark_out_format=json | tee results/bench/$$(basename $$b).txt; }; done; true
	$(MAKE) pusher-study pusher-paper-study ensemble-study ensemble-default-study ensemble-share-gradient-study \
	    reference-slow-study ensemble-hold-study relaxation-study
	cp results/pusher_quick/work_precision_pusher_quick*.* results/pusher_paper/work_precision_pusher_paper*.* \
	    results/ensemble_quick/ensemble_ensemble_quick*.* results/ensemble_default/ensemble_ensemble_default*.* \
	    results/ensemble_share_gradient/ensemble_ensemble_share_gradient*.* \
	    results/reference_slow/ensemble_reference_slow*.* \
	    results/ensemble_hold/ensemble_ensemble_hold*.* \
	    results/relax_quick/relaxation_relax_quick.* \
	    results/relax_paper/relaxation_relax_paper.* results/bench/

# The first work-precision study (docs/performance.md section 4): the paper's free ends,
# against a reference at mass scaling 10 that is not converged (section 12.1).
wp-free-study: build
	$(SNAKE) -s workflow/Snakefile --configfile configs/bench/work_precision_quick.yaml -c $(CORES) \
	    --set-threads sim=1 crimp=1 sdf=1 --keep-going summaries
	$(PY) analysis/scripts/work_precision.py results/wp_quick --out results/wp_quick

# The design study (braid angle, wire count and diameter, friction): deployment at
# 0.094/mm and the bench tests per stent, figures in results/design_quick/report.html.
design: build
	$(SNAKE) -s workflow/Snakefile --configfile configs/design/braid_quick.yaml -c $(CORES) --set-threads sim=1 crimp=1 sdf=1 bench_test=1

# The flattening diagnosis (docs/deployment.md): six quick deployments, then the
# wire-wire interpenetration / crossing-order check of every frame.
FLAT_CASES := k0_default k0p094_default k0p094_mu0 k0p094_relax0p1 k0p094_relax0p3 k0p094_cath1p2
flattening: build
	$(SNAKE) -s workflow/Snakefile --configfile configs/studies/flattening_quick.yaml -c $(CORES) --set-threads sim=1 crimp=1 sdf=1
	$(PY) analysis/scripts/contact_check.py $(foreach c,$(FLAT_CASES),results/flat_quick/cases/$(c)/sim.h5 results/flat_quick/stents/quick/stent.h5) \
		--out results/flat_quick/contact_check.md

# The step sensitivity of the quick stent (docs/performance.md section 6): 12 deployments
# that change only the stability factor, and their spread against the default.
step-sensitivity: build
	$(SNAKE) -s workflow/Snakefile --configfile configs/studies/step_sensitivity_quick.yaml -c $(CORES) \
	    --set-threads sim=1 crimp=1 sdf=1 --keep-going summaries
	$(PY) analysis/scripts/work_precision.py results/step_sens_quick --out results/step_sens_quick

# The quick stent's work-precision with the pusher (docs/performance.md sections 12, 15, 16):
# 26 deployments whose stent is held at its proximal end during the pull-back, compared
# with each group's <k>_ref and with its real-mass run <k>_ref_ms1.
pusher-study: build
	$(SNAKE) -s workflow/Snakefile --configfile configs/studies/pusher_quick.yaml -c $(CORES) \
	    --set-threads sim=1 crimp=1 sdf=1 --keep-going summaries
	$(PY) analysis/scripts/work_precision.py results/pusher_quick --out results/pusher_quick
	$(PY) analysis/scripts/work_precision.py results/pusher_quick --out results/pusher_quick --reference ref_ms1

# The paper stent's work-precision with the pusher (docs/performance.md sections 13-19): 40
# deployments (the knobs of section 14 on the 0.5 mm cell, the stability-factor
# perturbations of section 15, mass scaling 4 at κ = 0 of section 16, the real mass's
# perturbations of section 17, the halved wire-wire friction of section 18.3, the stretch
# inertia and mass scaling 10 at that friction of section 19), compared
# with the default, with its 0.5 mm cell variant (the knobs' base), with mass scaling 25,
# 10 and 4 and with the real mass (4 and 1: κ = 0 only; all on the 0.5 mm cell), with the
# real-mass run whose proximal end opened (ms1sf0p79, §17.2) and with the real mass at the
# halved friction (ms1mu0p4, §18.3); the floor: the base's spread under the perturbations.
# Cost axis: steps (the cases run from shared crimps; wall times leave those out).  The
# real-mass reference (~5.5 M steps), mass scaling 4 (~3 M) and one real-mass perturbation
# run first with every core, then the real mass's two other perturbations (§17) side by
# side, then the two halved-friction real-mass runs side by side, then the rest, one
# thread per case.
pusher-paper-study: build
	$(SNAKE) -s workflow/Snakefile --configfile configs/studies/pusher_paper.yaml -c $(CORES) \
	    results/pusher_paper/cases/k0_ms1sdf0p5/summary.json results/pusher_paper/cases/k0_ms4sdf0p5/summary.json \
	    results/pusher_paper/cases/k0_ms1sf0p805sdf0p5/summary.json
	$(SNAKE) -s workflow/Snakefile --configfile configs/studies/pusher_paper.yaml -c $(CORES) \
	    results/pusher_paper/cases/k0_ms1sf0p79sdf0p5/summary.json results/pusher_paper/cases/k0_ms1sf0p81sdf0p5/summary.json \
	    --set-threads sim=1 crimp=1 sdf=1
	$(SNAKE) -s workflow/Snakefile --configfile configs/studies/pusher_paper.yaml -c $(CORES) \
	    results/pusher_paper/cases/k0_ms1mu0p4sdf0p5/summary.json results/pusher_paper/cases/k0_ms1sf0p81mu0p4sdf0p5/summary.json \
	    --set-threads sim=1 crimp=1 sdf=1
	$(SNAKE) -s workflow/Snakefile --configfile configs/studies/pusher_paper.yaml -c $(CORES) \
	    --set-threads sim=1 crimp=1 sdf=1 --keep-going summaries
	for ref in default sdf0p5 ms25sdf0p5 ms10sdf0p5 ms4sdf0p5 ms1sdf0p5 ms1sf0p79sdf0p5 ms1mu0p4sdf0p5; do \
	    $(PY) analysis/scripts/work_precision.py results/pusher_paper --out results/pusher_paper \
	        --reference $$ref --cost steps --floor sdf0p5,sf0p79sdf0p5,sf0p81sdf0p5,tol1e-4sdf0p5 \
	        || exit 1; done

# An ensemble study (docs/performance.md §24): the sweep of configs/studies/$(1).yaml (whose
# results go to results/$(1)/), one thread per case, then its ensembles' means against
# setting $(2) (analysis/scripts/ensemble.py).
define ensemble_study
	$(SNAKE) -s workflow/Snakefile --configfile configs/studies/$(1).yaml -c $(CORES) \
	    --set-threads sim=1 crimp=1 sdf=1 --keep-going summaries
	$(PY) analysis/scripts/ensemble.py results/$(1) --reference $(2)
endef

# Ensembles of the quick stent held by the pusher (docs/performance.md §24): every setting (mass scaling 100 =
# the default, 10, 1 = the real mass) run five times with stability factors 0.78 ... 0.82,
# and the settings' means compared with the real mass's, with their standard errors.
ensemble-study: build
	$(call ensemble_study,ensemble_quick,ms1)

# The current default (the quick scene: mass scaling 100, damping on the real masses) against
# the real mass, both with the pusher, ten stability factors each, and at κ = 0 mass scaling
# 10 (docs/performance.md §29; 50 deployments, ≈ 95 min on 2 cores).
ensemble-default-study: build
	$(call ensemble_study,ensemble_default,ms1)

# The same two settings with contact.wire_wire.share_gradient: true (docs/performance.md §34.5;
# 24 deployments, six stability factors each, 111 min on 2 cores beside reference-slow-study).
ensemble-share-gradient-study: build
	$(call ensemble_study,ensemble_share_gradient,ms1)

# Is the real-mass reference quasi-static?  The real mass with every phase twice as slow
# against the default at kappa = 0 (docs/performance.md §34.4; 8 deployments, 72 min on 2 cores
# beside ensemble-share-gradient-study).
reference-slow-study: build
	$(call ensemble_study,reference_slow,ms1slow)

# The delivery wire's grip on the proximal end (procedure.hold_proximal_mm) in the ensembles:
# the default against the real mass at kappa 0 and 0.094, and at kappa 0 against the real mass
# twice as slow, and mass scaling 10 (docs/performance.md §35; 40 deployments, ≈ 70 min on 2 cores).
ensemble-hold-study: build
	$(call ensemble_study,ensemble_hold,ms1)
	$(PY) analysis/scripts/ensemble.py results/ensemble_hold --reference ms1slow --groups k0

# The relaxation criterion (docs/performance.md §26): the default scenes relaxed on to 1e-7
# with frames at 1e-5, 3e-6 and 1e-6 (each bitwise the final frame of the run with that
# criterion), compared with the final frame: the quick stent at three curvatures (and
# κ = 0.094 on to 1e-8), the paper stent at κ = 0.094 (~25 min on one core).
relaxation-study: build
	$(SNAKE) -s workflow/Snakefile --configfile configs/studies/relaxation_quick.yaml -c $(CORES) \
	    --set-threads sim=1 crimp=1 sdf=1 --keep-going summaries
	$(PY) analysis/scripts/relaxation.py results/relax_quick
	$(SNAKE) -s workflow/Snakefile --configfile configs/studies/relaxation_paper.yaml -c $(CORES) \
	    --set-threads sim=1 crimp=1 sdf=1 --keep-going summaries
	$(PY) analysis/scripts/relaxation.py results/relax_paper

bench-tests: build
	@mkdir -p results/bench_tests
	$(BUILD)/bin/braid-geometry configs/stents/quick.yaml -o results/bench_tests/stent_quick.h5
	$(BUILD)/bin/braid-sim configs/bench/radial_force_quick.yaml -o results/bench_tests/rf_quick.h5 \
	    --stent results/bench_tests/stent_quick.h5 --threads 1
	$(PY) analysis/scripts/bench_compare.py results/bench_tests/rf_quick.h5 --figure results/bench_tests/rf_quick.png

stress: build
	scripts/stress.sh $(BUILD)/bin results/stress

FUZZ_SECONDS ?= 60
fuzz:
	JOBS=$(JOBS) scripts/fuzz.sh build-fuzz $(FUZZ_SECONDS)

clean:
	rm -rf $(BUILD) $(ASAN)
