#!/usr/bin/python3
"""Wire-wire interpenetration and crossing-order check of braid-sim outputs, per frame.

    /usr/bin/python3 analysis/scripts/contact_check.py SIM.h5 STENT.h5 [SIM.h5 STENT.h5 ...] [--out table.md]

Prints (and with --out writes) one markdown table per simulation: crossings whose
over/under order changed since the first frame, the smallest crossing gap and the number
of element pairs closer than 0.9 / 0.5 / 0.1 wire diameters (contact is at 1.0), and the
contacts within --end-mm of each stent end, with those between wires of the same hand (a
jammed end).  See analysis/braidsim_analysis/contact_check.py.  Exit 1 if a file cannot
be read, 2 on bad arguments.
"""
import argparse
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1]))

from braidsim_analysis.contact_check import check, markdown  # noqa: E402


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("files", nargs="+", help="pairs SIM.h5 STENT.h5")
    ap.add_argument("--out", help="markdown file to write")
    ap.add_argument("--window", type=int, default=4, help="elements searched around each crossing [4]")
    ap.add_argument("--end-mm", type=float, default=1.0,
                    help="arc length from each wire end counted for the end columns [1.0 mm]")
    a = ap.parse_args(argv)
    if len(a.files) % 2:
        print("contact_check: give SIM.h5 STENT.h5 pairs", file=sys.stderr)
        return 2
    if not a.end_mm > 0:
        print(f"contact_check: --end-mm must be > 0 (a length in mm), got {a.end_mm}", file=sys.stderr)
        return 2
    text = []
    for sim, stent in zip(a.files[::2], a.files[1::2]):
        try:
            rows = check(sim, stent, a.window, a.end_mm)
        except (OSError, ValueError, KeyError) as e:
            print(f"contact_check: {e}", file=sys.stderr)
            return 1
        text.append(markdown(rows, title=sim))
    out = "\n".join(text)
    print(out, end="")
    if a.out:
        pathlib.Path(a.out).write_text(out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
