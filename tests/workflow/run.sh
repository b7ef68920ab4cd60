#!/usr/bin/env bash
# The workflow test tier (make test-workflow).  From the repository root or anywhere:
#
#   tests/workflow/run.sh
#
#  0. unit tests of the helper scripts (scene merge, manifest, summary checks, report).
#  1. lint: `snakemake --lint json` of every config is clean except the advice to give
#     each rule a conda environment or container (no conda here: docs/workflow.md).
#  2. dry run of configs/paper.yaml: the seven curvature cases are all scheduled; dry runs
#     of the studies' configs, and of the Makefile's study targets as written.
#  3. plumbing: the quick sweep end to end with stand-in stages (tests/workflow/mock),
#     then reruns: nothing to do when nothing changed; a post setting reruns only post
#     and what follows; an added curvature adds only that case.
#  4. the SLURM profile, with stand-in sbatch/sacct (tests/workflow/mock/slurm) that run
#     the jobs on this machine: one node per job, 16 threads for sim, local rules local.
#  5. the real braid-geometry and braid-sdf through the workflow (stent, artery and SDF
#     files of the quick sweep and of the example); SKIP while they are stubs.
#  6. the quick sweep with every real stage and script except braid-sim, whose stand-in
#     writes the synthetic deployment of braidsim_analysis.synthetic (known phi).
#  7. the quick sweep for real (build/bin stages), summary.json values checked; SKIP
#     when build/bin/braid-sim does not run deployment scenes yet (or BRAID_WORKFLOW_REAL=0,
#     for development only: CI runs it).
#  8. the new-case example configs/examples/new_cases.yaml: with stand-in stages always, real run
#     with the real stages (set BRAID_WORKFLOW_EXAMPLE_REAL=0 to skip the real run).
#
# Every run happens in a temporary copy of workflow/ and configs/ (results/ of the
# checkout are never touched).  Where a config file of another stage is not in the
# checkout yet, the dry runs use a placeholder from tests/workflow/mock/configs and say
# so; the real runs never do.  CORES (default 2) sets -c.
set -euo pipefail

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
HERE="$ROOT/tests/workflow"
PY=/usr/bin/python3
CORES=${CORES:-2}
MOCK="$HERE/mock"
TMP=$(mktemp -d "${TMPDIR:-/tmp}/braid-workflow-test.XXXXXX")
trap 'rm -rf "$TMP"' EXIT
failures=0

say() { printf '== %s\n' "$*"; }
fail() { printf 'FAIL: %s\n' "$*"; failures=$((failures + 1)); }
ok() { printf 'ok: %s\n' "$*"; }
now() { date +%s.%N; }
since() { awk -v a="$1" -v b="$(now)" 'BEGIN { printf "%.1f s", b - a }'; }

# sandbox NAME [placeholders]: a copy of workflow/ and configs/ in $TMP/NAME; with
# "placeholders", missing stage configs are filled from the mock and listed.
sandbox() {
  local dir="$TMP/$1"
  mkdir -p "$dir"
  cp -r "$ROOT/workflow" "$ROOT/configs" "$dir/"
  if [ "${2:-}" = placeholders ]; then
    local filled=""
    for f in $(cd "$MOCK/configs" && find . -type f | sort); do
      if [ ! -e "$dir/configs/$f" ]; then
        mkdir -p "$(dirname "$dir/configs/$f")"
        cp "$MOCK/configs/$f" "$dir/configs/$f"
        filled="$filled ${f#./}"
      fi
    done
    [ -z "$filled" ] || echo "   ($1: placeholders for configs not in the checkout yet:$filled)" >&2
  fi
  echo "$dir"
}

snake() { "$PY" -m snakemake -s workflow/Snakefile -c "$CORES" "$@"; }
MOCK_CONFIG=(bin_dir="$MOCK/bin" analysis_dir="$MOCK/analysis")

# ---- 0. the helper scripts ------------------------------------------------------------------
say "0. unit tests of the workflow scripts (tests/workflow/test_scripts.py)"
if "$PY" -m pytest -q -p no:cacheprovider "$HERE/test_scripts.py" >"$TMP/pytest.txt" 2>&1; then
  ok "$(tail -1 "$TMP/pytest.txt")"
else
  tail -30 "$TMP/pytest.txt"; fail "workflow script unit tests"
fi

# ---- 1. lint ---------------------------------------------------------------------------
say "1. lint (--lint json; only the conda/container advice allowed)"
for cfg in "$ROOT"/configs/quick.yaml "$ROOT"/configs/paper.yaml "$ROOT"/configs/examples/*.yaml; do
  [ -f "$cfg" ] || continue
  grep -q '^sweep:' "$cfg" || continue  # a stent/artery YAML of an example, not a sweep config
  rel=${cfg#"$ROOT"/}
  start=$(now)
  # --lint exits 1 whenever a rule lacks a conda env: the JSON decides, not the exit code.
  (cd "$ROOT" && snake --configfile "$rel" --lint json >"$TMP/lint.json" 2>"$TMP/lint.err") || true
  if "$PY" "$HERE/lint_check.py" "$TMP/lint.json"; then
    ok "lint $rel ($(since "$start"))"
  else
    tail -5 "$TMP/lint.err"; fail "lint $rel"
  fi
done

# ---- 2. dry run of the paper sweep -------------------------------------------------------
say "2. dry run of configs/paper.yaml lists the seven cases"
dir=$(sandbox dry-paper placeholders)
start=$(now)
if (cd "$dir" && snake --configfile configs/paper.yaml --config "${MOCK_CONFIG[@]}" -n >"$TMP/dry.txt" 2>&1); then
  missing=""
  for c in k0 k0.025 k0.05 k0.063 k0.076 k0.087 k0.094; do
    for r in artery sdf sim post paraview; do
      grep -q "results/paper/cases/$c/$( case $r in artery) echo artery.h5;; sdf) echo sdf.h5;; sim) echo sim.h5;; post) echo summary.json;; paraview) echo paraview;; esac)" "$TMP/dry.txt" \
        || missing="$missing $c/$r"
    done
  done
  ncases=$(grep -o 'case=k[0-9.]*' "$TMP/dry.txt" | sort -u | wc -l || true)
  if [ -z "$missing" ] && [ "$ncases" -eq 7 ]; then
    ok "paper dry run: 7 cases ($(grep -o 'case=k[0-9.]*' "$TMP/dry.txt" | sort -u | cut -d= -f2 | tr '\n' ' ')) in $(since "$start")"
  else
    fail "paper dry run: $ncases distinct cases, missing jobs:$missing"
  fi
else
  tail -20 "$TMP/dry.txt"; fail "paper dry run"
fi
# the same against the checkout itself, to say what is still missing for `make paper`
if (cd "$ROOT" && snake --configfile configs/paper.yaml -n -q >"$TMP/dry-repo.txt" 2>&1); then
  ok "paper dry run in the checkout itself (every input present)"
else
  echo "   note: in the checkout itself the paper dry run does not start yet (first missing inputs):"
  sed -n '/affected files/,/^$/p' "$TMP/dry-repo.txt" | grep -v 'affected files' | sort -u | head -12 | sed 's/^ */   | missing: /'
fi

# the studies: per-case SDF cells, stents and scene overrides reach the commands.
# study_dry LABEL CONFIG TARGET RULE COUNT [CHECK...]: dry-run CONFIG for TARGET ("" = the
# default target) in $dir with the stand-in stages; RULE must have COUNT jobs, and each
# CHECK holds: "count:RULE2:N" (RULE2 has N jobs) or a text the printed commands contain.
study_dry() {
  local label=$1 cfg=$2 target=$3 rule=$4 want=$5 out="$TMP/dry-$1.txt" n c r k
  shift 5
  if ! (cd "$dir" && snake --configfile "$cfg" --config "${MOCK_CONFIG[@]}" -n -p $target >"$out" 2>&1); then
    tail -20 "$out"; fail "$label dry run"; return 0
  fi
  n=$(grep -c "rule $rule:" "$out" || true)
  if [ "$n" -ne "$want" ]; then fail "$label dry run: $n $rule jobs, expected $want"; return 0; fi
  for c in "$@"; do
    if [[ $c == count:* ]]; then
      r=${c#count:}; r=${r%%:*}; k=$(grep -c "rule $r:" "$out" || true)
      if [ "$k" -ne "${c##*:}" ]; then fail "$label dry run: $k $r jobs, expected ${c##*:}"; return 0; fi
    elif ! grep -qF -- "$c" "$out"; then
      fail "$label dry run: no command contains '$c'"; return 0
    fi
  done
  ok "$label dry run: $n $rule jobs, $# more checks"
}
study_dry work-precision configs/bench/work_precision_quick.yaml summaries sim 21 \
  'k0p094_sdf2/sdf.h5 --cell-mm 2.0' 'k0p094_ref/sdf.h5 --cell-mm 0.5' 'k0p094_default/sdf.h5 --cell-mm 1.0'
study_dry design-study configs/design/braid_quick.yaml "" bench_test 12 \
  '--resume > '   # 6 stents x 2; a killed job's checkpoint is continued or set aside (--resume)
study_dry flattening-study configs/studies/flattening_quick.yaml "" sim 6
study_dry step-sensitivity configs/studies/step_sensitivity_quick.yaml summaries sim 12
study_dry pusher-study configs/studies/pusher_quick.yaml summaries sim 26 'k0_ref_ms1/sdf.h5 --cell-mm 0.5' \
  'k0p094_sdf0p5/sdf.h5 --cell-mm 0.5'
# 40 deployments, 11 shared crimps: k0p094_ms10sdf0p5 (share_crimp: false), k0_ms10sdf0p5,
# k0_ms4sdf0p5, the six real-mass cases, the two mu 0.4 cases at mass scaling 100 / 25 and
# the four of section 19 (stretch inertia, ms10 at mu 0.4) crimp alone
study_dry pusher-paper-study configs/studies/pusher_paper.yaml summaries sim 40 count:crimp:11 \
  'k0_ms10sdf0p5/sdf.h5 --cell-mm 0.5' 'k0_ms1sdf0p5/sdf.h5 --cell-mm 0.5' 'k0p094_sf0p81sdf0p5/sdf.h5 --cell-mm 0.5' \
  'k0_ms1sf0p79sdf0p5/sdf.h5 --cell-mm 0.5' 'k0_ms1sf0p81mu0p4sdf0p5/sdf.h5 --cell-mm 0.5' \
  '--stent results/pusher_paper/stents/paper/stent.h5 --contact-end-mm 1.0' \
  'stents/paper_el02/stent.h5' '--resume $crimp > ' '--crimp-only'
# 50 deployments (two curvatures x mass scaling 100 / 1, and kappa 0 at 10, x ten stability factors), no shared crimp
study_dry ensemble-default-study configs/studies/ensemble_default.yaml summaries sim 50 count:crimp:0 \
  'k0p094_ms1-sf0p775/sdf.h5' 'k0_ms100-sf0p82/sdf.h5' 'k0_ms10-sf0p775/sdf.h5'

# The Makefile's study targets as written: every snakemake command line of each one parses
# and builds its DAG (dry, with the stand-in stages; PY=true skips the analysis commands).
# A target whose words snakemake misreads (e.g. targets after --set-threads, which takes
# every following word as RULE=THREADS) fails here, not after hours of the study.
make_dry() {
  local target=$1 out="$TMP/make-dry-$1.txt"
  if (cd "$dir" && make -s -f "$ROOT/Makefile" -o build "$target" PY=true \
        SNAKE="$PY -m snakemake -n -q --config ${MOCK_CONFIG[*]}" >"$out" 2>&1); then
    ok "make $target: its snakemake commands dry-run"
  else
    tail -8 "$out"; fail "make $target: a snakemake command does not dry-run"
  fi
}
for t in wp-free-study design flattening step-sensitivity pusher-study pusher-paper-study ensemble-study \
    ensemble-default-study relaxation-study; do
  make_dry "$t"
done

# ---- 3. plumbing with stand-in stages -------------------------------------------------------
say "3. quick sweep end to end with stand-in stages, then reruns"
dir=$(sandbox mock-quick placeholders)
start=$(now)
if (cd "$dir" && snake --configfile configs/quick.yaml --config "${MOCK_CONFIG[@]}" -q >"$TMP/mock.txt" 2>&1); then
  ok "mock quick sweep ran ($(since "$start"))"
  for f in report.html manifest.json figures; do
    [ -e "$dir/results/quick/$f" ] || fail "mock: results/quick/$f missing"
  done
  for c in k0 k0.05 k0.094; do
    for f in artery.h5 artery.stl sdf.h5 scene.yaml sim.h5 post.h5 summary.json tables paraview; do
      [ -e "$dir/results/quick/cases/$c/$f" ] || fail "mock: cases/$c/$f missing"
    done
    for r in artery sdf scene sim post paraview; do
      [ -e "$dir/results/quick/logs/$r/$c.log" ] || fail "mock: logs/$r/$c.log missing"
    done
  done
  grep -q 'summary.json of each case' "$dir/results/quick/report.html" || fail "mock: report has no summary table"
  grep -q 'data:image/png;base64' "$dir/results/quick/report.html" || fail "mock: report has no figure"
  for f in quick/radial_force.h5 quick/flexural.h5 figures/radial_force.png figures/flexural.png figures/bench_table.json; do
    [ -s "$dir/results/quick/bench/$f" ] || fail "mock: bench/$f missing"
  done
  grep -q '<h2>Bench tests</h2>' "$dir/results/quick/report.html" || fail "mock: report has no bench-test section"
  (cd "$dir" && "$PY" "$HERE/check_summary.py" results/quick/manifest.json) || fail "mock: summary check"
  # rerun with nothing changed
  (cd "$dir" && snake --configfile configs/quick.yaml --config "${MOCK_CONFIG[@]}" -n >"$TMP/re0.txt" 2>&1) || true
  grep -q 'Nothing to be done' "$TMP/re0.txt" && ok "rerun: nothing to be done" || { tail -20 "$TMP/re0.txt"; fail "rerun after a complete run is not empty"; }
  # a post setting changed: post and what follows, no geometry/sdf/sim
  printf 'post:\n  bin_mm: 1.0\n' >"$TMP/post.yaml"
  (cd "$dir" && snake --configfile configs/quick.yaml "$TMP/post.yaml" --config "${MOCK_CONFIG[@]}" -n >"$TMP/re1.txt" 2>&1) || true
  jobs=$(awk '/^job +count/{f=1;next} f&&/^total/{f=0} f&&NF==4{print $1}' "$TMP/re1.txt" | grep -v -- '---' | sort -u | tr '\n' ' ' || true)
  [ "$jobs" = "all bench_figures figures manifest paraview post relaxation report " ] && ok "rerun after a post setting: $jobs" || fail "rerun after a post setting ran: $jobs"
  # one more curvature: only that case (and the sweep-level rules)
  printf 'curvatures_per_mm: [0.0, 0.05, 0.094, 0.07]\n' >"$TMP/k.yaml"
  (cd "$dir" && snake --configfile configs/quick.yaml "$TMP/k.yaml" --config "${MOCK_CONFIG[@]}" -n >"$TMP/re2.txt" 2>&1) || true
  cases=$(grep -o 'case=k[0-9.]*' "$TMP/re2.txt" | sort -u | tr '\n' ' ' || true)
  [ "$cases" = "case=k0.07 " ] && ok "added curvature: only $cases" || fail "added curvature reran: $cases"
else
  tail -30 "$TMP/mock.txt"; fail "mock quick sweep"
fi

# ---- 4. the SLURM profile, with stand-in sbatch/sacct that run the jobs here ------------------
say "4. SLURM profile (workflow/profiles/slurm) with stand-in sbatch/sacct, one case"
dir=$(sandbox mock-slurm placeholders)
printf 'curvatures_per_mm: [0.05]\n' >"$TMP/one.yaml"
start=$(now)
if (cd "$dir" && FAKE_SLURM_DIR="$TMP/slurm" PATH="$MOCK/slurm:$PATH" "$PY" -m snakemake -s workflow/Snakefile \
      --configfile configs/quick.yaml "$TMP/one.yaml" --config "${MOCK_CONFIG[@]}" \
      --profile workflow/profiles/slurm -q >"$TMP/slurm.txt" 2>&1); then
  calls="$TMP/slurm/sbatch_calls"
  [ -s "$dir/results/quick/report.html" ] || fail "slurm: no report.html"
  grep -q -- '--job-name=braid-sim-case=k0.05' "$calls" || fail "slurm: no sim job submitted"
  grep -- '--job-name=braid-sim-' "$calls" | grep -q -- '--nodes=1 --ntasks=1 --cpus-per-task=16' \
    || fail "slurm: the sim job is not one node with 16 threads"
  grep -q -- '--job-name=braid-report' "$calls" && fail "slurm: report went to the cluster (a local rule)"
  ok "slurm profile: $(grep -c . "$calls") jobs submitted, sim on one node with 16 threads ($(since "$start"))"
else
  tail -20 "$TMP/slurm.txt"; fail "slurm profile run"
fi

# ---- 5. the real geometry and SDF stages, as far as they go without braid-sim ------------------
say "5. real braid-geometry and braid-sdf for the quick sweep and the new-case example"
REAL_CONFIG=(bin_dir="$ROOT/build/bin" analysis_dir="$ROOT/analysis")
# One thread per simulation and two simulations side by side, as `make quick` runs them
# (Makefile ONE_PER_CORE): on two cores this is the faster schedule, and it keeps the CI
# run well inside its time budget.  Threaded runs are covered by the C++ tests (1 vs 2
# threads bitwise) and by the SLURM-profile test above.
ONE_PER_CORE=(--set-threads sim=1 crimp=1 sdf=1 bench_test=1)
stub() { ! "$ROOT/build/bin/$1" --help >/dev/null 2>&1 || "$ROOT/build/bin/$1" --help 2>&1 | grep -q 'not implemented'; }
if stub braid-geometry || stub braid-sdf; then
  echo "SKIP: real geometry/SDF: build/bin/braid-geometry or braid-sdf not built, or still a stub"
else
  dir=$(sandbox real-geometry)
  start=$(now)
  quick=(results/quick/stents/quick/stent.h5)
  for c in k0 k0.05 k0.094; do quick+=("results/quick/cases/$c/sdf.h5"); done
  example=(results/example/stents/stent_16wires/stent.h5
           results/example/cases/user_artery/sdf.h5 results/example/cases/stent16/sdf.h5)
  if (cd "$dir" && snake "${quick[@]}" --configfile configs/quick.yaml \
        --config "${REAL_CONFIG[@]}" -q >"$TMP/geo.txt" 2>&1 \
      && snake "${example[@]}" --configfile configs/examples/new_cases.yaml \
        --config "${REAL_CONFIG[@]}" -q >>"$TMP/geo.txt" 2>&1); then
    ok "real stent, artery and SDF files: quick k0 k0.05 k0.094, example user_artery stent16 ($(since "$start"))"
  else
    tail -20 "$TMP/geo.txt"; cat "$dir"/results/*/logs/{stent,artery,sdf}/*.log 2>/dev/null | tail -20
    fail "real geometry/SDF stages through the workflow"
  fi
fi

# ---- 6. everything real except braid-sim ---------------------------------------------------------
say "6. quick sweep: real geometry, SDF, post, figures, ParaView, report; synthetic braid-sim"
if stub braid-geometry || stub braid-sdf || stub braid-post || [ ! -f "$ROOT/analysis/scripts/sweep_figures.py" ]; then
  echo "SKIP: real stages other than braid-sim not all there yet"
else
  mkdir -p "$TMP/bin-synthetic"
  for x in braid-geometry braid-sdf braid-post; do ln -sf "$ROOT/build/bin/$x" "$TMP/bin-synthetic/$x"; done
  ln -sf "$MOCK/synthetic/braid-sim" "$TMP/bin-synthetic/braid-sim"
  dir=$(sandbox synthetic-quick placeholders)
  start=$(now)
  # the synthetic braid is not the stent file's braid: no end contacts (braid-post --stent)
  printf 'post:\n  end_contacts: false\n' > "$TMP/no_end_contacts.yaml"
  if (cd "$dir" && snake --configfile configs/quick.yaml "$TMP/no_end_contacts.yaml" \
        --config bin_dir="$TMP/bin-synthetic" analysis_dir="$ROOT/analysis" -q >"$TMP/syn.txt" 2>&1); then
    ok "quick sweep with synthetic frames ($(since "$start")): $(ls "$dir/results/quick/figures" | grep -c png) PNG figures"
    (cd "$dir" && "$PY" "$HERE/check_summary.py" results/quick/manifest.json) || fail "synthetic quick: summary.json values"
    for c in k0 k0.05 k0.094; do
      [ -s "$dir/results/quick/cases/$c/paraview/frames.pvd" ] || fail "synthetic quick: no ParaView series for $c"
    done
    grep -q 'data:image/png;base64' "$dir/results/quick/report.html" || fail "synthetic quick: report without figures"
  else
    tail -20 "$TMP/syn.txt"
    for l in "$dir"/results/quick/logs/*/*.log "$dir"/results/quick/logs/*.log; do
      [ -s "$l" ] && { echo "--- $l"; tail -5 "$l"; }; done 2>/dev/null | tail -40
    fail "quick sweep with synthetic frames"
  fi
fi

# ---- 7. the quick sweep for real ---------------------------------------------------------------
say "7. quick sweep with the real stages"
real=0
if [ "${BRAID_WORKFLOW_REAL:-1}" = 0 ]; then
  echo "SKIP: real quick sweep (BRAID_WORKFLOW_REAL=0)"
elif "$ROOT/build/bin/braid-sim" --help 2>/dev/null | grep -qi deployment \
   && [ -f "$ROOT/configs/scenes/deploy_quick.yaml" ]; then
  real=1
  # a build whose --help names deployment scenes but refuses them is not ready either
  probe=$("$ROOT/build/bin/braid-sim" "$ROOT/configs/scenes/deploy_quick.yaml" -o "$TMP/probe.h5" \
            --stent "$TMP/no-such-stent.h5" 2>&1 || true)
  if echo "$probe" | grep -qi 'not available'; then real=0; fi
fi
if [ "$real" = 1 ]; then
  dir=$(sandbox real-quick)
  start=$(now)
  if (cd "$dir" && timeout 1800 "$PY" -m snakemake -s workflow/Snakefile -c "$CORES" \
        --configfile configs/quick.yaml --config "${REAL_CONFIG[@]}" "${ONE_PER_CORE[@]}" -q >"$TMP/real.txt" 2>&1); then
    ok "real quick sweep ($(since "$start"))"
    (cd "$dir" && "$PY" "$HERE/check_summary.py" results/quick/manifest.json) || fail "real quick: summary.json values"
    [ -s "$dir/results/quick/report.html" ] || fail "real quick: no report.html"
    # the bench tests on the quick stent: their figures in the report, numbers in the table
    grep -q '<h2>Bench tests</h2>' "$dir/results/quick/report.html" || fail "real quick: report has no bench tests"
    "$PY" - "$dir/results/quick/bench/figures/bench_table.json" <<'PYEOF' || fail "real quick: bench table"
import json, math, sys
(row,) = json.load(open(sys.argv[1]))
for k in ("chronic_outward_force_N", "radial_resistive_force_N", "flexural_rigidity_Nmm2"):
    v = row.get(k)
    assert isinstance(v, float) and math.isfinite(v) and v > 0, f"{k} = {v!r}"
assert row["radial_resistive_force_N"] >= row["chronic_outward_force_N"], "friction hysteresis reversed"
print(f"ok: bench table: COF {row['chronic_outward_force_N']:.4g} N, RRF {row['radial_resistive_force_N']:.4g} N,"
      f" EI {row['flexural_rigidity_Nmm2']:.4g} N mm^2")
PYEOF
    # braid-post's end contacts (C++) against contact_check's (Python), every frame
    (cd "$dir" && PYTHONPATH="$ROOT/analysis" "$PY" - <<'PYEOF') || fail "real quick: end contacts of braid-post and contact_check differ"
import h5py, json
from braidsim_analysis.contact_check import check
KEYS = ("contacts_proximal", "same_hand_proximal", "contacts_distal", "same_hand_distal")
for c in ("k0", "k0.05", "k0.094"):
    case = f"results/quick/cases/{c}"
    rows = check(f"{case}/sim.h5", "results/quick/stents/quick/stent.h5")
    with h5py.File(f"{case}/post.h5", "r") as f:
        post = [[int(v) for v in f[f"frame_table/{k}"][()]] for k in KEYS]
    py = [[r[k] for r in rows] for k in KEYS]
    assert post == py, f"{c}: braid-post {post} != contact_check {py}"
    fin = json.load(open(f"{case}/summary.json"))["final_end_contacts"]
    assert fin["proximal_same_hand"] == py[1][-1], (c, fin)
    print(f"ok: {c}: end contacts of {len(rows)} frames agree; final {[col[-1] for col in py]}")
PYEOF
    # the relaxation frames of the quick scene (output.frames_at_relax_kinetic_ratio): every
    # case's looser criteria stop earlier, on the same trajectory, with finite errors
    grep -q '<h2>Relaxation criterion</h2>' "$dir/results/quick/report.html" || fail "real quick: report has no relaxation section"
    "$PY" - "$dir/results/quick/relaxation/relaxation_quick.csv" <<'PYEOF' || fail "real quick: relaxation table"
import csv, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
for c in ("k0", "k0.05", "k0.094"):
    rs = [r for r in rows if r["case"] == c]
    assert len(rs) >= 2 and rs[-1]["label"] == "final", (c, rs)
    steps = [int(r["steps"]) for r in rs]
    assert steps == sorted(steps), (c, steps)
    for r in rs[:-1]:
        assert all(math.isfinite(float(r[k])) for k in r if k.startswith("err_")), r
print(f"ok: relaxation table: {len(rows)} rows; {', '.join(r['case'] + ' ' + r['label'] + ' ' + r['steps'] for r in rows)}")
PYEOF
  else
    tail -30 "$TMP/real.txt"
    for l in "$dir"/results/quick/logs/*/*.log; do [ -s "$l" ] && { echo "--- $l"; tail -5 "$l"; }; done 2>/dev/null | tail -40
    fail "real quick sweep"
  fi
else
  echo "SKIP: real quick sweep: build/bin/braid-sim does not run deployment scenes yet, or configs/scenes/deploy_quick.yaml is missing"
fi

# ---- 8. the new-case example -------------------------------------------------------------------
say "8. new-case example configs/examples/new_cases.yaml"
dir=$(sandbox dry-example placeholders)
if (cd "$dir" && snake --configfile configs/examples/new_cases.yaml --config "${MOCK_CONFIG[@]}" -q >"$TMP/ex.txt" 2>&1); then
  (cd "$dir" && "$PY" "$HERE/check_summary.py" results/example/manifest.json) >/dev/null || fail "example (mock): summary check"
  ok "example through config alone, stand-in stages: $(ls "$dir/results/example/cases" | tr '\n' ' ')"
else
  tail -20 "$TMP/ex.txt"; fail "example with stand-in stages"
fi
if [ "$real" = 1 ] && [ "${BRAID_WORKFLOW_EXAMPLE_REAL:-1}" != 0 ]; then
  dir=$(sandbox real-example)
  start=$(now)
  if (cd "$dir" && timeout 1800 "$PY" -m snakemake -s workflow/Snakefile -c "$CORES" \
        --configfile configs/examples/new_cases.yaml --config "${REAL_CONFIG[@]}" "${ONE_PER_CORE[@]}" -q >"$TMP/exr.txt" 2>&1); then
    ok "real example sweep ($(since "$start"))"
    (cd "$dir" && "$PY" "$HERE/check_summary.py" results/example/manifest.json) || fail "real example: summary.json values"
  else
    tail -30 "$TMP/exr.txt"; fail "real example sweep"
  fi
else
  echo "SKIP: real example sweep (real stages not available, or BRAID_WORKFLOW_EXAMPLE_REAL=0)"
fi

if [ "$failures" -gt 0 ]; then
  echo "workflow tests: $failures FAILED"
  exit 1
fi
echo "workflow tests: all passed"
