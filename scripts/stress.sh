#!/bin/sh
# The stress suite (issue 10, docs/robustness.md): deployment scenes in configs/stress/
# that push the solver (extreme curvature, aggressive step control, very stiff and very
# soft contact, crimping to 0.5 mm, near-parallel contacts, wires on SDF grid nodes, a
# long run).  Each case must either complete (exit 0: the energy stayed below the
# instability bound) or stop with exit 3 and a diagnosis; anything else fails the suite.
#   scripts/stress.sh [BIN_DIR] [OUT_DIR] [SIZE] [CASE...]     (make stress)
#   SIZE: quick (default, the 12-wire quick stent) or tiny (6 wires, seconds; ctest)
# Writes OUT_DIR/<case>/{sim.h5, log.txt} and OUT_DIR/summary.tsv (one line per case).
set -eu
BIN=${1:-build/bin}
OUT=${2:-results/stress}
SIZE=${3:-quick}
shift 3 2>/dev/null || shift $#
CASES=${*:-"curvature_015 aggressive_tolerance stiff_contact soft_contact crimp_05 near_parallel grid_aligned long_run"}
HERE=$(cd "$(dirname "$0")/.." && pwd)
CFG="$HERE/configs/stress"
PY=/usr/bin/python3
mkdir -p "$OUT/inputs"
printf 'case\texit\twall_s\tsteps\trejected\tmax_stored_J\tfinal_strain_J\tmax_kinetic_strain\tmessage\n' > "$OUT/summary.tsv"
failed=0
for c in $CASES; do
  stent=stent_$SIZE
  [ "$c" = near_parallel ] && stent=stent_${SIZE}_parallel
  kappa=0
  [ "$c" = curvature_015 ] && kappa=0.15
  S="$OUT/inputs/$stent.h5"; A="$OUT/inputs/artery_$kappa.h5"; D="$OUT/inputs/sdf_$kappa.h5"
  [ -f "$S" ] || "$BIN/braid-geometry" "$CFG/$stent.yaml" -o "$S" -q
  [ -f "$A" ] || "$BIN/braid-geometry" "$HERE/configs/arteries/curved.yaml" --curvature-per-mm $kappa -o "$A" -q
  [ -f "$D" ] || "$BIN/braid-sdf" "$A" -o "$D" --cell-mm 0.5 -q
  mkdir -p "$OUT/$c"
  rm -f "$OUT/$c/sim.h5" "$OUT/$c/sim.h5.ckpt"
  t0=$(date +%s.%N)
  rc=0
  "$BIN/braid-sim" "$CFG/$c.yaml" -o "$OUT/$c/sim.h5" --stent "$S" --artery "$A" --sdf "$D" \
      --threads "${THREADS:-1}" -q 2> "$OUT/$c/log.txt" || rc=$?
  wall=$(echo "$(date +%s.%N) - $t0" | bc)
  msg=$(grep -E "instability|error|warning" "$OUT/$c/log.txt" | head -1 | tr '\t' ' ' | cut -c1-400)
  if [ $rc -eq 0 ]; then
    stats=$($PY - "$OUT/$c/sim.h5" <<'PYEOF'
import sys, h5py, numpy as np
f = h5py.File(sys.argv[1], "r")
h = f["history"]
stored = h["stretch"][:] + h["bend"][:] + h["twist"][:] + h["kinetic"][:] + h["contact"][:]
strain = h["stretch"][:] + h["bend"][:] + h["twist"][:]
ok = np.isfinite(stored).all() and all(np.isfinite(f["frames"][k]["position"][:]).all() for k in f["frames"])
print("%d\t%d\t%.4g\t%.4g\t%.3g%s" % (f.attrs["steps"], f.attrs["rejected_steps"], stored.max(), strain[-1],
      f.attrs["max_kinetic_strain_ratio"], "" if ok else "\tNON-FINITE"))
PYEOF
)
    case "$stats" in *NON-FINITE*) failed=1 ;; esac
  else
    stats="-\t-\t-\t-\t-"
    [ $rc -eq 3 ] || failed=1
  fi
  printf '%s\t%s\t%.1f\t%b\t%s\n' "$c" "$rc" "$wall" "$stats" "$msg" >> "$OUT/summary.tsv"
  echo "stress $c: exit $rc ($(printf '%.1f' "$wall") s)"
done
column -t -s "$(printf '\t')" "$OUT/summary.tsv" | cut -c1-200
exit $failed
