"""Write results/<sweep>/report.html: one self-contained page with the sweep's figures
(PNG embedded, PDF linked), a table of every case's summary.json, the ParaView files and
the provenance (effective config, executable versions, Snakemake, Python packages, git
commit).  Run by Snakemake (rule report); Snakemake's own --report needs the internet.
"""

import base64
import csv
import datetime
import html
import importlib.metadata
import json
import math
import os
import platform
import socket
import subprocess
import sys
from pathlib import Path

import yaml

# Python distribution -> Debian package.  Debian's own version is the reliable one
# (Debian's meshio 7.0 calls itself 5.0.0; h5py has no distribution metadata).
PACKAGES = {
    "snakemake": "snakemake",
    "numpy": "python3-numpy",
    "h5py": "python3-h5py",
    "matplotlib": "python3-matplotlib",
    "meshio": "python3-meshio",
    "PyYAML": "python3-yaml",
    "jsonschema": "python3-jsonschema",
}

STYLE = """
body { font-family: sans-serif; max-width: 80em; margin: 2em auto; color: #222; }
h1, h2 { border-bottom: 1px solid #ccc; }
table { border-collapse: collapse; font-size: 90%; }
td, th { border: 1px solid #ccc; padding: 0.2em 0.5em; text-align: right; }
th { background: #f0f0f0; } td.key, th.key { text-align: left; }
td.bad { background: #fbb; }
figure { display: inline-block; margin: 1em; vertical-align: top; }
figure img { max-width: 38em; }
pre { background: #f6f6f6; padding: 0.5em; overflow-x: auto; font-size: 85%; }
"""


def esc(x):
    return html.escape(str(x))


def flatten(data, prefix=""):
    """Scalars of a summary.json as {dotted.key: value}; a list of numbers becomes its
    maximum, minimum and length (e.g. the flatness profile phi(s); null entries, which
    braid-post writes for stations without a value, are left out)."""
    out = {}
    for key, value in data.items():
        name = f"{prefix}{key}"
        if isinstance(value, dict):
            out.update(flatten(value, name + "."))
        elif isinstance(value, list):
            nums = [v for v in value if isinstance(v, (int, float)) and not isinstance(v, bool)]
            if nums and len(nums) + value.count(None) == len(value):
                out[name + " (max)"] = max(nums)
                out[name + " (min)"] = min(nums)
                out[name + " (n)"] = len(nums)
            else:
                out[name + " (n)"] = len(value)
        else:
            out[name] = value
    return out


def fmt(value):
    if isinstance(value, float):
        return f"{value:.4g}"
    return str(value)


# The headline quantities of summary.json (docs/postprocessing.md), shown first.
KEY_QUANTITIES = (
    ("curvature_per_mm", "curvature [1/mm]"),
    ("final_phi_max", "max flatness phi after deployment"),
    ("final_phi_max_s_mm", "s of max phi [mm]"),
    ("fish_mouth.mid_diameter_mm", "mid-section diameter [mm]"),
    ("fish_mouth.proximal_ratio", "fish-mouth ratio, proximal end"),
    ("fish_mouth.distal_ratio", "fish-mouth ratio, distal end"),
    ("final_end_contacts.proximal_same_hand", "same-hand wire contacts at the proximal end (bunched end)"),
    ("final_end_contacts.distal_same_hand", "same-hand wire contacts at the distal end"),
    ("mesh.wires", "wires"),
    ("mesh.elements", "elements"),
    ("steps", "steps"),
    ("wall_time_s", "wall time [s]"),
    ("crimp_wall_time_s", "shared crimp wall time [s] (once per group)"),
    ("max_kinetic_strain_ratio", "max kinetic/strain energy"),
    ("relaxation.converged", "relaxed (final kinetic/strain below the criterion)"),
    ("relaxation.final_kinetic_strain_ratio", "final kinetic/strain energy"),
    ("nodes_touching_catheter_at_withdrawal_end", "nodes still in the catheter when it is withdrawn (0: deployed)"),
    ("catheter_withdrawal_extension_mm", "catheter withdrawn beyond its planned end to let go of the stent [mm]"),
)


def load_flat(cases):
    rows = []
    for case in cases:
        try:
            with open(case["summary"]) as f:
                rows.append((case["id"], flatten(json.load(f))))
        except (OSError, ValueError) as err:
            rows.append((case["id"], {"error": str(err)}))
    return rows


def cell(v):
    bad = isinstance(v, float) and not math.isfinite(v)
    return f'<td{" class=bad" if bad else ""}>{esc(fmt(v))}</td>'


def key_table(rows):
    head = "".join(f"<th>{esc(cid)}</th>" for cid, _ in rows)
    body = "".join(
        f'<tr><td class="key">{esc(label)}</td>{"".join(cell(flat.get(k, "")) for _, flat in rows)}</tr>'
        for k, label in KEY_QUANTITIES
    )
    return f'<table><tr><th class="key">quantity</th>{head}</tr>{body}</table>'


def summary_table(cases):
    rows, keys = load_flat(cases), []
    for _, flat in rows:
        for k in flat:
            if k not in keys:
                keys.append(k)
    # transposed: one row per quantity, one column per case (cases are few, keys many)
    head = "".join(f"<th>{esc(cid)}</th>" for cid, _ in rows)
    body = []
    for k in keys:
        cells = [cell(flat.get(k, "")) for _, flat in rows]
        body.append(f'<tr><td class="key">{esc(k)}</td>{"".join(cells)}</tr>')
    return f'<table><tr><th class="key">quantity</th>{head}</tr>{"".join(body)}</table>'


def benchmark_table(cases, bench_files):
    by_case = {Path(p).stem: p for p in bench_files}
    rows = []
    for case in cases:
        path = by_case.get(case["id"])
        if not path or not os.path.exists(path):
            continue
        with open(path) as f:
            rec = next(csv.DictReader(f, delimiter="\t"), {})
        rows.append(
            f'<tr><td class="key">{esc(case["id"])}</td><td>{esc(rec.get("s", ""))}</td>'
            f'<td>{esc(rec.get("max_rss", ""))}</td></tr>'
        )
    return (
        '<table><tr><th class="key">case</th><th>sim wall time [s]</th>'
        f'<th>max RSS [MB]</th></tr>{"".join(rows)}</table>'
    )


def figures_html(fig_dir, out_dir):
    parts = []
    files = sorted(Path(fig_dir).rglob("*")) if os.path.isdir(fig_dir) else []
    for p in files:
        if p.suffix.lower() == ".png":
            data = base64.b64encode(p.read_bytes()).decode()
            pdf = p.with_suffix(".pdf")
            link = (
                f' (<a href="{esc(os.path.relpath(pdf, out_dir))}">PDF</a>)' if pdf.exists() else ""
            )
            parts.append(
                f'<figure><img src="data:image/png;base64,{data}" alt="{esc(p.stem)}">'
                f"<figcaption>{esc(p.relative_to(fig_dir))}{link}</figcaption></figure>"
            )
    if not parts:
        parts.append(f"<p>No PNG figures in {esc(fig_dir)}.</p>")
    return "\n".join(parts)


def bench_html(bench_dir, out_dir):
    """The bench-test figures and the per-stent table (bench_table.json), or nothing."""
    if not bench_dir:
        return ""
    rows = []
    table = Path(bench_dir) / "bench_table.json"
    if table.exists():
        with open(table) as f:
            rows = json.load(f)
    keys = []
    for r in rows:
        keys += [k for k in r if k not in keys]
    head = "".join(f"<th>{esc(k)}</th>" for k in keys)
    body = "".join("<tr>" + "".join(f"<td>{esc('' if r.get(k) is None else fmt(r.get(k)))}</td>" for k in keys) + "</tr>" for r in rows)
    return (
        "<h2>Bench tests</h2>\n<p>Radial force and foreshortening (crimp/expand in a cylinder) and"
        " flexural rigidity of each stent, against the helical-spring theory"
        " (docs/bench_tests.md).</p>\n"
        f"{figures_html(bench_dir, out_dir)}\n<table><tr>{head}</tr>{body}</table>"
    )


def relaxation_html(relax_dir, out_dir):
    """The relaxation criterion's errors (analysis/scripts/relaxation.py): its figure and
    table, or its note when no case wrote relaxation frames."""
    if not relax_dir:
        return ""
    d = Path(relax_dir)
    tables = sorted(d.glob("relaxation_*.csv"))
    notes = sorted(d.glob("relaxation_*.md"))
    intro = (
        "<h2>Relaxation criterion</h2>\n<p>Each case's frames at looser relaxation criteria (the states"
        " those criteria would have ended in, on the same trajectory) against its final frame"
        " (docs/performance.md §26).</p>\n"
    )
    if not tables:
        text = notes[0].read_text() if notes else "no output"
        return intro + f"<p>{esc(text.strip())}</p>"
    with open(tables[0], newline="") as f:
        rows = list(csv.reader(f))
    head = "".join(f"<th>{esc(k)}</th>" for k in rows[0])
    body = "".join("<tr>" + "".join(f"<td>{esc(v)}</td>" for v in r) + "</tr>" for r in rows[1:])
    return intro + f"{figures_html(relax_dir, out_dir)}\n<table><tr>{head}</tr>{body}</table>"


def paraview_html(cases, out_dir):
    items = []
    for case in cases:
        pvds = sorted(Path(case["paraview"]).rglob("*.pvd")) + sorted(
            Path(case["paraview"]).rglob("*.xdmf")
        )
        links = ", ".join(
            f'<a href="{esc(os.path.relpath(p, out_dir))}">{esc(p.name)}</a>' for p in pvds
        )
        items.append(f"<li>{esc(case['id'])}: {links or esc(case['paraview'])}</li>")
    return f"<ul>{''.join(items)}</ul>"


def command_output(cmd, cwd=None):
    try:
        r = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=60)
        return (r.stdout.strip() or r.stderr.strip()) if r.returncode == 0 else f"unavailable (exit {r.returncode})"
    except (OSError, subprocess.SubprocessError) as err:
        return f"unavailable ({err})"


def provenance(exes, repo):
    versions = {Path(e).name: command_output([e, "--version"]) for e in exes}
    packages = {}
    for name, deb in PACKAGES.items():
        try:
            own = importlib.metadata.version(name)
        except importlib.metadata.PackageNotFoundError:
            own = "no metadata"
        debian = command_output(["dpkg-query", "-W", "-f=${Version}", deb])
        packages[name] = f"{own} (Debian {deb} {debian})"
    commit = command_output(["git", "rev-parse", "HEAD"], cwd=repo)
    dirty = command_output(["git", "status", "--porcelain", "--untracked-files=no"], cwd=repo)
    if not commit.startswith("unavailable"):
        commit += " (uncommitted changes)" if dirty else " (clean)"
    return dict(
        executables=versions,
        python=f"{sys.executable} {platform.python_version()}",
        packages=packages,
        git_commit=commit,
        host=f"{socket.gethostname()} ({platform.platform()})",
        written=datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
    )


def kv_table(d):
    rows = "".join(
        f'<tr><td class="key">{esc(k)}</td><td class="key">{esc(v)}</td></tr>' for k, v in d.items()
    )
    return f"<table>{rows}</table>"


def report(manifest, fig_dir, bench_files, exes, config, configfiles, repo, bench_dir=None, relax_dir=None):
    out_dir = manifest["out_dir"]
    cases = manifest["cases"]
    prov = provenance(exes, repo)
    case_rows = "".join(
        f'<tr><td class="key">{esc(c["id"])}</td><td class="key">{esc(c["kind"])}</td>'
        f'<td>{esc("" if c["curvature_per_mm"] is None else c["curvature_per_mm"])}</td>'
        f'<td class="key">{esc(c["artery_config"])}</td><td class="key">{esc(c["stent_config"])}</td></tr>'
        for c in cases
    )
    return f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8">
<title>braidsim sweep {esc(manifest['sweep'])}</title><style>{STYLE}</style></head><body>
<h1>braidsim sweep <code>{esc(manifest['sweep'])}</code></h1>
<p>Written {esc(prov['written'])} from commit <code>{esc(prov['git_commit'])}</code>.
Outputs in <code>{esc(out_dir)}/</code>.</p>
<h2>Cases</h2>
<table><tr><th class="key">case</th><th class="key">kind</th><th>curvature [1/mm]</th>
<th class="key">artery config</th><th class="key">stent config</th></tr>{case_rows}</table>
<h2>Figures</h2>
{figures_html(fig_dir, out_dir)}
{bench_html(bench_dir, out_dir)}
{relaxation_html(relax_dir, out_dir)}
<h2>Results</h2>
{key_table(load_flat(cases))}
<h2>Summary (summary.json of each case)</h2>
<details><summary>Every value of summary.json (lists shown by their maximum, minimum
and length; null entries left out; non-finite values red)</summary>
{summary_table(cases)}
</details>
<h2>Cost</h2>
{benchmark_table(cases, bench_files)}
<h2>ParaView files</h2>
{paraview_html(cases, out_dir)}
<h2>Provenance</h2>
<h3>Executables</h3>{kv_table(prov['executables'])}
<h3>Python</h3>{kv_table({'interpreter': prov['python'], **prov['packages']})}
<h3>Machine</h3><p>{esc(prov['host'])}</p>
<h3>Config</h3><p>Files: {esc(', '.join(configfiles) or '(none)')}; effective values after the
schema defaults:</p>
<pre>{esc(yaml.safe_dump(config, sort_keys=False))}</pre>
</body></html>
"""


def main(smk):
    with open(smk.input.manifest) as f:
        manifest = json.load(f)
    page = report(
        manifest,
        smk.input.figures,
        list(smk.input.benchmarks),
        list(smk.input.exes),
        json.loads(json.dumps(dict(smk.params.config))),
        [str(c) for c in smk.params.configfiles],
        smk.params.repo,
        bench_dir=smk.input.bench_figures[0] if len(smk.input.bench_figures) else None,
        relax_dir=smk.input.relaxation,
    )
    with open(smk.output.html, "w") as f:
        f.write(page)
    with open(smk.log[0], "w") as log:
        print(f"wrote {smk.output.html} ({len(page)} bytes, {len(manifest['cases'])} cases)", file=log)


if __name__ == "__main__" and "snakemake" in globals():
    main(snakemake)  # noqa: F821
elif __name__ == "__main__":
    sys.exit("run by Snakemake (rule report)")
