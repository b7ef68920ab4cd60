#!/usr/bin/python3
"""Tables and plot of an ensemble study (docs/performance.md §24).

    /usr/bin/python3 analysis/scripts/ensemble.py results/ensemble_quick --reference ms1 --out results/ensemble_quick

Reads results/<sweep>/cases/<group>_<setting>-<member>/summary.json, gathers the runs of
each (group, setting) into an ensemble (members that differ only by a perturbation, e.g.
the stability factor), and compares each setting's mean with the reference setting's mean
in the same group (or in the groups of --groups only), with the standard errors of both.  Writes
<out>/ensemble_<sweep>_vs_<REFERENCE>.{csv,md,pdf,png}.
"""
import argparse
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1]))

from braidsim_analysis.work_precision import (compare_ensembles, ensembles, load_study,  # noqa: E402
                                              plot_ensembles, write_ensemble_table)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("sweep_dir", help="results/<sweep> of an ensemble study")
    ap.add_argument("--reference", required=True, metavar="SETTING",
                    help="the setting every other setting of a group is compared with (e.g. ms1)")
    ap.add_argument("--groups", default=None, metavar="G1,G2",
                    help="compare only these groups (e.g. k0, where only it has the reference setting) [all]")
    ap.add_argument("--out", default=None, help="output folder [the sweep folder]")
    a = ap.parse_args(argv)
    sweep = pathlib.Path(a.sweep_dir)
    try:
        # errors against a single run are not used here; "ref" would require a <group>_ref case
        runs = load_study(sweep, reference=None)
        ens = ensembles(runs)
        if not ens:
            raise ValueError(f"{sweep}/cases: no <group>_<setting>-<member> case")
        if a.groups:
            wanted = [g for g in a.groups.split(",") if g]
            missing = [g for g in wanted if not any(gg == g for gg, _ in ens)]
            if missing:
                raise ValueError(f"--groups: no {', '.join(missing)}_<setting>-<member> case in {sweep}/cases")
            ens = {k: e for k, e in ens.items() if k[0] in wanted}
        rows = compare_ensembles(ens, a.reference)
    except (OSError, ValueError, KeyError) as e:
        print(f"ensemble: {e}", file=sys.stderr)
        return 1
    out = pathlib.Path(a.out) if a.out else sweep
    out.mkdir(parents=True, exist_ok=True)
    stem = out / f"ensemble_{sweep.name}_vs_{a.reference}"
    write_ensemble_table(rows, stem.with_suffix(".csv"), stem.with_suffix(".md"), a.reference)
    plot_ensembles(ens, a.reference, stem, sweep.name)
    print(stem.with_suffix(".md").read_text(), end="")
    print(f"wrote {stem}.csv/.md/.pdf/.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
