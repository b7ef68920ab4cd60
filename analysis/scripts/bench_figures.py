#!/usr/bin/python3
"""Bench-test figures and table of a sweep (rule bench_figures; docs/bench_tests.md).

    /usr/bin/python3 analysis/scripts/bench_figures.py -o results/quick/bench/figures \
        --radial quick=results/quick/bench/quick/radial_force.h5 \
        --flexural quick=results/quick/bench/quick/flexural.h5 \
        --deployment k0.094:quick=results/quick/cases/k0.094/summary.json

Writes radial_force, flexural and (with two stents or more) design figures as PDF and
PNG, and bench_table.json / bench_table.md (one row per stent).
"""
import argparse
import json
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1]))

from braidsim_analysis.bench import load_bench, load_flexural  # noqa: E402
from braidsim_analysis.bench_figures import (bench_row, fig_design, fig_flexural,  # noqa: E402
                                             fig_radial_force, write_table)


def pairs(items, sep="="):
    out = []
    for it in items or []:
        if sep not in it:
            raise ValueError(f"expected NAME{sep}PATH, got {it!r}")
        out.append(tuple(it.split(sep, 1)))
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("-o", "--out", required=True, help="output folder")
    ap.add_argument("--radial", action="append", metavar="STENT=H5", help="radial-force result of a stent")
    ap.add_argument("--flexural", action="append", metavar="STENT=H5", help="flexural-rigidity result of a stent")
    ap.add_argument("--deployment", action="append", metavar="CASE:STENT=JSON",
                    help="summary.json of a deployment case and the stent it used")
    a = ap.parse_args(argv)
    try:
        radial = {n: load_bench(p) for n, p in pairs(a.radial)}
        flex = {n: load_flexural(p) for n, p in pairs(a.flexural)}
        deploy = {}
        for key, path in pairs(a.deployment):
            case, _, stent = key.partition(":")
            with open(path) as f:
                s = json.load(f)
            deploy.setdefault(stent, {})[case] = (s.get("final_phi_max"), s.get("fish_mouth", {}).get("mid_diameter_mm"))
    except (OSError, ValueError, KeyError) as e:
        print(f"bench_figures: {e}", file=sys.stderr)
        return 1
    out = pathlib.Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    stents = sorted(set(radial) | set(flex))
    if radial:
        fig_radial_force(sorted(radial.items()), out / "radial_force")
    if flex:
        fig_flexural(sorted(flex.items()), out / "flexural")
    rows = [bench_row(s, radial.get(s), flex.get(s), deploy.get(s, {})) for s in stents]
    if len(rows) > 1:
        fig_design(rows, out / "design")
    write_table(rows, out / "bench_table.json", out / "bench_table.md")
    print((out / "bench_table.md").read_text(), end="")
    return 0


if __name__ == "__main__":
    sys.exit(main())
