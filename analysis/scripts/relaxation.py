#!/usr/bin/python3
"""Tables and plot of the relaxation criterion's errors (docs/performance.md §26).

    /usr/bin/python3 analysis/scripts/relaxation.py results/quick --out results/quick
    /usr/bin/python3 analysis/scripts/relaxation.py results/relax_quick

Reads results/<sweep>/cases/*/{summary.json,tables/} and, for every case whose scene
wrote relaxation frames (output.frames_at_relax_kinetic_ratio), compares each of them
with the case's final frame: <out>/relaxation_<sweep>.{csv,md,pdf,png}.  Without such a
case: exit 1, or with --none-ok only the .md, saying so (the workflow's rule).
"""
import argparse
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1]))

from braidsim_analysis.relaxation import NoRelaxationFrames, load_sweep, plot, write_tables  # noqa: E402


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("sweep_dir", help="results/<sweep>")
    ap.add_argument("--out", default=None, help="output folder [the sweep folder]")
    ap.add_argument("--none-ok", action="store_true",
                    help="no case with relaxation frames is not an error: write a note instead (the workflow)")
    a = ap.parse_args(argv)
    sweep = pathlib.Path(a.sweep_dir)
    out = pathlib.Path(a.out) if a.out else sweep
    stem = out / f"relaxation_{sweep.name}"
    try:
        snaps = load_sweep(sweep)
    except NoRelaxationFrames as e:
        if not a.none_ok:
            print(f"relaxation: {e}", file=sys.stderr)
            return 1
        out.mkdir(parents=True, exist_ok=True)
        stem.with_suffix(".md").write_text(f"No relaxation frames: {e}.\n")
        print(f"relaxation: {e}; wrote {stem}.md")
        return 0
    except (OSError, ValueError, KeyError) as e:
        print(f"relaxation: {e}", file=sys.stderr)
        return 1
    out.mkdir(parents=True, exist_ok=True)
    write_tables(snaps, stem.with_suffix(".csv"), stem.with_suffix(".md"))
    plot(snaps, stem, sweep.name)
    print(stem.with_suffix(".md").read_text(), end="")
    print(f"wrote {stem}.csv/.md/.pdf/.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
