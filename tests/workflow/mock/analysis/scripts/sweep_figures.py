"""Stand-in for analysis/scripts/sweep_figures.py (workflow tests only), same command
line (--sweep SWEEP.json -o DIR): checks every listed file exists, draws one small PNG."""

import argparse
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

p = argparse.ArgumentParser()
p.add_argument("--sweep", required=True)
p.add_argument("-o", "--outdir", required=True)
a = p.parse_args()
with open(a.sweep) as f:
    cases = json.load(f)["cases"]
base = os.path.dirname(a.sweep)
os.makedirs(a.outdir, exist_ok=True)
fig, ax = plt.subplots(figsize=(3, 2))
for c in cases:
    for key in ("post", "summary", "sim"):
        if not os.path.exists(os.path.join(base, c[key])):
            sys.exit(f"missing {c[key]} (relative to {base})")
    with open(os.path.join(base, c["summary"])) as f:
        s = json.load(f)
    ax.plot(s["final_s_mm"], [float("nan") if v is None else v for v in s["final_phi"]],
            label=f"{c['name']} ({c['curvature_per_mm']:g}/mm)")
ax.set_xlabel("s [mm]")
ax.set_ylabel("flatness")
ax.legend()
fig.savefig(os.path.join(a.outdir, "fig2_flatness.png"), dpi=50, metadata={"Software": None})
fig.savefig(os.path.join(a.outdir, "fig2_flatness.pdf"), metadata={"CreationDate": None})
print(os.path.join(a.outdir, "fig2_flatness.png"))
