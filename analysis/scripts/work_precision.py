#!/usr/bin/python3
"""Tables and plot of a work-precision study (docs/performance.md).

    /usr/bin/python3 analysis/scripts/work_precision.py results/wp_quick --out results/bench
    /usr/bin/python3 analysis/scripts/work_precision.py results/pusher_quick --reference ref_ms1
    /usr/bin/python3 analysis/scripts/work_precision.py results/pusher_paper --reference ms1sdf0p5 --cost steps \
        --floor sdf0p5,sf0p79sdf0p5,sf0p81sdf0p5,tol1e-4sdf0p5

Reads results/<sweep>/cases/<group>_<variant>/summary.json, compares every case with its
group's <group>_ref (or <group>_<REFERENCE>: only the groups that have it), and writes
<out>/work_precision_<sweep>.{csv,md,pdf,png} (..._<sweep>_vs_<REFERENCE>.* with --reference).
--floor names variants that differ only by a perturbation (the default and the same with
stability factors 0.79 / 0.81, say): their largest difference, per group and quantity, is
the floor below which errors do not tell settings apart (a "floor" row, a shaded band).
"""
import argparse
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1]))

from braidsim_analysis.work_precision import load_study, perturbation_floor, plot, write_table  # noqa: E402


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("sweep_dir", help="results/<sweep> of a work-precision sweep")
    ap.add_argument("--out", default="results/bench", help="output folder [results/bench]")
    ap.add_argument("--reference", default="ref", metavar="VARIANT",
                    help="the variant each group is compared with [ref]")
    ap.add_argument("--cost", choices=["total", "wall", "steps"], default="total",
                    help="the plot's cost axis: braid-sim's wall time plus that of the shared crimp "
                         "the run started from (total), without it (wall), or time steps (for a "
                         "study run beside other work, whose wall times vary with the load) [total]")
    ap.add_argument("--floor", default="", metavar="VARIANT,...",
                    help="variants that differ only by a perturbation; their spread is the floor")
    a = ap.parse_args(argv)
    sweep = pathlib.Path(a.sweep_dir)
    try:
        runs = load_study(sweep, a.reference)
        members = [m for m in a.floor.split(",") if m]
        floors = perturbation_floor(runs, members) if members else {}
        unused = sorted(set(members) - {r.variant for r in runs})
        if unused:
            print(f"work_precision: --floor: no compared case of variant {', '.join(unused)}", file=sys.stderr)
    except (OSError, ValueError, KeyError) as e:
        print(f"work_precision: {e}", file=sys.stderr)
        return 1
    out = pathlib.Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    stem = out / (f"work_precision_{sweep.name}" + ("" if a.reference == "ref" else f"_vs_{a.reference}"))
    write_table(runs, stem.with_suffix(".csv"), stem.with_suffix(".md"), floors)
    plot(runs, stem, a.reference, sweep.name, a.cost, floors)
    print(stem.with_suffix(".md").read_text(), end="")
    print(f"wrote {stem}.csv/.md/.pdf/.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
