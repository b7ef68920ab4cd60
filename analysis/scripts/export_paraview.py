#!/usr/bin/python3
"""Export every frame of a simulation to ParaView: one VTU per frame plus a .pvd series.

    /usr/bin/python3 analysis/scripts/export_paraview.py results/k0.094/sim.h5 \
        --post results/k0.094/post.h5 -o results/k0.094/paraview
    paraview results/k0.094/paraview/frames.pvd

Point data: wire, s; cell data: wire, stretch/bend/twist energy (and per length), φ, s.
Prints the .pvd path.
"""
import argparse
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1]))

from braidsim_analysis.paraview import export_paraview  # noqa: E402


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("sim", help="simulation HDF5 (braid-sim)")
    ap.add_argument("--post", help="post HDF5 of the same run (adds s and φ)")
    ap.add_argument("-o", "--outdir", required=True, help="output folder")
    ap.add_argument("--name", default="frames", help="file stem (default: frames)")
    a = ap.parse_args(argv)
    print(export_paraview(a.sim, a.outdir, post=a.post, name=a.name))
    return 0


if __name__ == "__main__":
    sys.exit(main())
