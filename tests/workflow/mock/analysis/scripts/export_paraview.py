"""Stand-in for the analysis package's ParaView export (workflow tests only)."""

import argparse
import os

p = argparse.ArgumentParser()
p.add_argument("sim")
p.add_argument("--post", required=True)
p.add_argument("--artery", required=True)
p.add_argument("--mesh", required=True)
p.add_argument("-o", "--output", required=True)
a = p.parse_args()
os.makedirs(a.output, exist_ok=True)
with open(os.path.join(a.output, "frames.pvd"), "w") as f:
    f.write('<?xml version="1.0"?>\n<VTKFile type="Collection"><Collection/></VTKFile>\n')
