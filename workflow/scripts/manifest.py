"""Write results/<sweep>/manifest.json: the sweep's cases and their files, the input of
the figure script (analysis/scripts/sweep_figures.py).  Format: docs/workflow.md.

Run by Snakemake (rule manifest).
"""

import json
import os
import sys


def manifest(sweep, out, cases, stents, figures, post):
    rows = []
    for cid, case in cases.items():
        d = f"{out}/cases/{cid}"
        rows.append(
            dict(
                id=cid,
                kind=case["kind"],
                curvature_per_mm=case["curvature_per_mm"],
                artery_config=case["artery"],
                stent_config=case["stent"],
                dir=d,
                artery=f"{d}/artery.h5",
                mesh=f"{d}/artery.stl",
                sim=f"{d}/sim.h5",
                post=f"{d}/post.h5",
                summary=f"{d}/summary.json",
                tables=f"{d}/tables",
                paraview=f"{d}/paraview",
            )
        )
    return dict(
        sweep=sweep,
        out_dir=out,
        stents={name: f"{out}/stents/{name}/stent.h5" for name in stents},
        energy_cases=list(figures["energy_cases"]),
        snapshot_cases=list(figures["snapshot_cases"]),
        post=dict(post),
        cases=rows,
    )


def main(smk):
    p = smk.params
    out = os.path.dirname(smk.output.json)  # results/<sweep>
    m = manifest(p.sweep, out, dict(p.cases), dict(p.stents), dict(p.figures), dict(p.post))
    with open(smk.output.json, "w") as f:
        json.dump(m, f, indent=2)
        f.write("\n")
    with open(smk.log[0], "w") as log:
        print(f"{len(m['cases'])} cases: {', '.join(c['id'] for c in m['cases'])}", file=log)


if __name__ == "__main__" and "snakemake" in globals():
    main(snakemake)  # noqa: F821
elif __name__ == "__main__":
    sys.exit("run by Snakemake (rule manifest)")
