#!/usr/bin/python3
"""Draw the six sweep figures (SPEC.md "Figures") into a folder.

    /usr/bin/python3 analysis/scripts/sweep_figures.py --sweep results/sweep.json -o results/figures
    /usr/bin/python3 analysis/scripts/sweep_figures.py -o figs \
        --case 0     results/k0/post.h5     results/k0/summary.json     results/k0/sim.h5 \
        --case 0.094 results/k0.094/post.h5 results/k0.094/summary.json results/k0.094/sim.h5

The sweep JSON is a list of {"curvature_per_mm", "post", "summary", "sim", "name"}
(braidsim_analysis.sweep).  Prints the written files, one per line.
"""
import argparse
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1]))

from braidsim_analysis.figures import sweep_figures  # noqa: E402
from braidsim_analysis.sweep import Case, load_sweep  # noqa: E402


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sweep", help="sweep description (JSON)")
    ap.add_argument("--case", nargs=4, action="append", default=[],
                    metavar=("KAPPA_PER_MM", "POST", "SUMMARY", "SIM"), help="one case (repeatable)")
    ap.add_argument("-o", "--outdir", required=True, help="folder for the figures")
    a = ap.parse_args(argv)
    cases = load_sweep(a.sweep) if a.sweep else []
    cases += [Case(float(k), p, s, m) for k, p, s, m in a.case]
    if not cases:
        ap.error("give --sweep or at least one --case")
    for p in sweep_figures(cases, a.outdir):
        print(p)
    return 0


if __name__ == "__main__":
    sys.exit(main())
