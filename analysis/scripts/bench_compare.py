#!/usr/bin/python3
"""Compare a radial-force bench result with the helical-spring theory (docs/bench_tests.md).

    /usr/bin/python3 analysis/scripts/bench_compare.py results/bench/radial_force_quick.h5
    /usr/bin/python3 analysis/scripts/bench_compare.py bench.h5 --diameters-mm 4.5 4 3.5 3 --figure rf.png

Prints a Markdown table: at each cylinder diameter D, the simulated loading/unloading
force, pressure and length, and the theory at the wire-centre diameter D - d.
"""
import argparse
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1]))

import numpy as np  # noqa: E402

from braidsim_analysis.bench import load_bench  # noqa: E402


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("bench", help="braid-sim radial-force output (HDF5, kind bench)")
    ap.add_argument("--diameters-mm", type=float, nargs="+", default=[4.5, 4.0, 3.5, 3.0, 2.5])
    ap.add_argument("--figure", help="also draw force and length vs diameter into this file")
    a = ap.parse_args(argv)
    b = load_bench(a.bench)
    t = b.theory()
    d = float(b.attrs["wire_diameter"])
    L0 = float(b.attrs["settled_length"])
    print(f"{a.bench}: settled length {L0 * 1e3:.3f} mm (theory L0 {t.l0 * 1e3:.3f} mm), "
          f"max kinetic/strain {float(b.attrs['max_kinetic_strain_ratio']):.3g}, "
          f"COF at {float(b.attrs['chronic_diameter']) * 1e3:.2f} mm: {float(b.attrs['chronic_outward_force']) * 1e3:.2f} mN")
    print()
    print("| D cyl [mm] | F load [mN] | F unload [mN] | F theory [mN] | p load [Pa] | p theory [Pa] "
          "| L load [mm] | L/L0 sim | L/L0 theory |")
    print("|---|---|---|---|---|---|---|---|---|")
    for dm in a.diameters_mm:
        D = dm * 1e-3
        if D < b.diameter.min() - 1e-12:
            continue
        fl, fu = b.at("loading", D, b.radial_force), b.at("unloading", D, b.radial_force)
        pl, ll = b.at("loading", D, b.pressure), b.at("loading", D, b.length)
        dc = D - d
        print(f"| {dm:.2f} | {fl * 1e3:.2f} | {fu * 1e3:.2f} | {t.radial_force(dc) * 1e3:.2f} | {pl:.0f} | "
              f"{t.pressure(dc):.0f} | {ll * 1e3:.2f} | {ll / L0:.3f} | {t.length(dc) / t.l0:.3f} |")
    if a.figure:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(1, 2, figsize=(9, 3.6))
        for ph, st in (("loading", "-"), ("unloading", "--")):
            m = b.phase == ph
            ax[0].plot(b.diameter[m] * 1e3, b.radial_force[m] * 1e3, st, label=f"simulated, {ph}")
            ax[1].plot(b.diameter[m] * 1e3, b.length[m] / L0, st, label=f"simulated, {ph}")
        x = np.linspace(b.diameter.min(), t.d0 + d, 100)
        ax[0].plot(x * 1e3, t.radial_force(x - d) * 1e3, "k:", label="helical-spring theory")
        ax[1].plot(x * 1e3, t.length(x - d) / t.l0, "k:", label="constant wire length")
        ax[0].set(xlabel="cylinder diameter [mm]", ylabel="radial force [mN]")
        ax[1].set(xlabel="cylinder diameter [mm]", ylabel="length / settled length")
        for x_ in ax:
            x_.legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(a.figure, dpi=150)
        print(f"\nfigure: {a.figure}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
