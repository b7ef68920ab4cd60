"""Stand-in for the analysis package's figure script (workflow tests only): reads the
manifest, checks every listed file exists, draws one small PNG per figure name."""

import argparse
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

p = argparse.ArgumentParser()
p.add_argument("manifest")
p.add_argument("-o", "--output", required=True)
a = p.parse_args()
with open(a.manifest) as f:
    m = json.load(f)
os.makedirs(a.output, exist_ok=True)
for c in m["cases"]:
    for key in ("artery", "sim", "post", "summary"):
        if not os.path.exists(c[key]):
            sys.exit(f"missing {c[key]}")
fig, ax = plt.subplots(figsize=(3, 2))
for c in m["cases"]:
    with open(c["summary"]) as f:
        s = json.load(f)
    ax.plot(s["final_s_mm"], [float("nan") if v is None else v for v in s["final_phi"]], label=c["id"])
ax.set_xlabel("s [mm]")
ax.set_ylabel("flatness")
ax.legend()
fig.savefig(os.path.join(a.output, "fig2_flatness.png"), dpi=50, metadata={"Software": None})
fig.savefig(os.path.join(a.output, "fig2_flatness.pdf"), metadata={"CreationDate": None})
