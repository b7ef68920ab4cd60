"""Write results/<sweep>/manifest.json (every case and its files, paths relative to the
repository root; read by the report and the tests; format: docs/workflow.md) and
results/<sweep>/sweep.json (the cases with a curvature, in the format of
braidsim_analysis.sweep: paths relative to the JSON's folder; read by
analysis/scripts/sweep_figures.py).

Run by Snakemake (rule manifest).
"""

import json
import os
import sys


def manifest(sweep, out, cases, stents, post):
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
        post=dict(post),
        cases=rows,
    )


def figure_sweep(m):
    """The cases with a curvature, as braidsim_analysis.sweep.load_sweep reads them."""
    rel = lambda p: os.path.relpath(p, m["out_dir"])
    return dict(
        cases=[
            dict(name=c["id"], curvature_per_mm=c["curvature_per_mm"], post=rel(c["post"]),
                 summary=rel(c["summary"]), sim=rel(c["sim"]))
            for c in m["cases"]
            if c["curvature_per_mm"] is not None
        ]
    )


def main(smk):
    p = smk.params
    out = os.path.dirname(smk.output.json)  # results/<sweep>
    m = manifest(p.sweep, out, dict(p.cases), dict(p.stents), dict(p.post))
    with open(smk.output.json, "w") as f:
        json.dump(m, f, indent=2)
        f.write("\n")
    with open(smk.output.sweep, "w") as f:
        json.dump(figure_sweep(m), f, indent=2)
        f.write("\n")
    with open(smk.log[0], "w") as log:
        print(f"{len(m['cases'])} cases: {', '.join(c['id'] for c in m['cases'])}", file=log)


if __name__ == "__main__" and "snakemake" in globals():
    main(snakemake)  # noqa: F821
elif __name__ == "__main__":
    sys.exit("run by Snakemake (rule manifest)")
