"""Stand-in for analysis/scripts/export_paraview.py (workflow tests only), same command
line (SIM.h5 --post POST.h5 -o DIR): writes an empty .pvd series."""

import argparse
import os

p = argparse.ArgumentParser()
p.add_argument("sim")
p.add_argument("--post")
p.add_argument("-o", "--outdir", required=True)
a = p.parse_args()
for f in (a.sim, a.post):
    assert f is None or os.path.exists(f), f
os.makedirs(a.outdir, exist_ok=True)
path = os.path.join(a.outdir, "frames.pvd")
with open(path, "w") as f:
    f.write('<?xml version="1.0"?>\n<VTKFile type="Collection"><Collection/></VTKFile>\n')
print(path)
