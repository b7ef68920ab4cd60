# Helpers shared by the rules: the case table built from the validated config, paths
# of every output, and the input functions.  No rules here.
#
# A case is one deployment: a stent, an artery, an SDF of its wall, a simulation and
# its postprocessing.  Case ids: k<curvature> for the curvature sweep (k0, k0.05,
# k0.094), the given name for the extra cases of config["cases"].

import hashlib
import json
import re
import sys
from pathlib import Path

import yaml

REPO = Path(workflow.basedir).parent
SWEEP = config["sweep"]
OUT = f"results/{SWEEP}"
LOGS = f"{OUT}/logs"
BIN = config["bin_dir"].rstrip("/")
ANALYSIS = config["analysis_dir"].rstrip("/")
# The interpreter running Snakemake is Debian's (/usr/bin/python3: the one with numpy,
# h5py, meshio); `python3` on PATH may not be.  Rules call scripts with it.
PY = sys.executable


def exe(name):
    """Path of a braidsim executable, e.g. exe("braid-sim") -> build/bin/braid-sim."""
    return f"{BIN}/{name}"


def analysis_script(name):
    return f"{ANALYSIS}/scripts/{name}"


def curvature_id(k):
    """Case id of a curvature [1/mm]: 0 -> k0, 0.05 -> k0.05, 0.094 -> k0.094."""
    return f"k{float(k):g}"


def yaml_kind(path):
    """Top-level `kind` of a stent/artery YAML ('' when the file is not there yet)."""
    p = REPO / path
    if not p.exists():
        return ""
    with open(p) as f:
        data = yaml.safe_load(f) or {}
    return str(data.get("kind", "")) if isinstance(data, dict) else ""


def referenced_files(path):
    """The YAML file plus every file its string values name (a user artery's surface
    mesh and centerline, relative to the YAML's folder or to the repository root), so
    that editing a mesh reruns its case."""
    files = [path]
    p = REPO / path
    if not p.exists():
        return files

    def walk(node):
        if isinstance(node, dict):
            for v in node.values():
                yield from walk(v)
        elif isinstance(node, list):
            for v in node:
                yield from walk(v)
        elif isinstance(node, str):
            yield node

    with open(p) as f:
        data = yaml.safe_load(f)
    for value in walk(data):
        for base in (p.parent, REPO):
            candidate = (base / value).resolve()
            if candidate.is_file():
                try:
                    rel = candidate.relative_to(REPO.resolve())
                except ValueError:
                    rel = candidate  # outside the repository: keep it absolute
                files.append(str(rel))
                break
    return sorted(set(files), key=files.index)


def stent_name(path):
    return Path(path).stem


def build_cases():
    cases = {}
    sdf = config["sdf"]
    for k in config["curvatures_per_mm"]:
        cases[curvature_id(k)] = dict(
            kind="curvature",
            artery=config["artery"],
            curvature_per_mm=float(k),
            stent=config["stent"],
            sdf_source=sdf["source_generated"],
            scene_overrides={},
            sdf_cell_mm=sdf["cell_mm"],
            share_crimp=True,
        )
    for c in config["cases"]:
        name = c["name"]
        if name in cases or re.fullmatch(r"k[0-9.eE+-]+", name):
            raise ValueError(f"config cases: name {name!r} clashes with a curvature id")
        artery = c.get("artery", config["artery"])
        user = yaml_kind(artery) == "user-artery"
        if user and "curvature_per_mm" in c:
            raise ValueError(f"config cases: {name}: curvature_per_mm is for generated arteries only")
        cases[name] = dict(
            kind="user" if user else "generated",
            artery=artery,
            curvature_per_mm=c.get("curvature_per_mm"),
            stent=c.get("stent", config["stent"]),
            sdf_source=c.get("sdf_source", sdf["source_user"] if user else sdf["source_generated"]),
            scene_overrides=c.get("scene_overrides", {}),
            sdf_cell_mm=c.get("sdf_cell_mm", sdf["cell_mm"]),
            share_crimp=c.get("share_crimp", True),
        )
    if not cases:
        raise ValueError("config: no cases (curvatures_per_mm and cases are both empty)")
    return cases


def build_stents():
    stents = {}
    for case in CASES.values():
        name = stent_name(case["stent"])
        if stents.setdefault(name, case["stent"]) != case["stent"]:
            raise ValueError(
                f"config: stents {stents[name]} and {case['stent']} share the name {name!r}; rename one"
            )
    return stents


CASES = build_cases()
STENTS = build_stents()


def build_crimp_groups():
    """Cases that crimp the same stent in the same catheter: generated arteries of one
    artery YAML (the curvature changes only the bend; the straight catheter is anchored
    at the exact tangent of s = 0), one stent, the same scene_overrides.  Groups of two
    or more share one crimp file; braid-sim checks that the crimp is really the same
    (scene text, stent, catheter) and refuses otherwise.  A case with share_crimp: false
    crimps on its own."""
    if not config.get("share_crimp", True):
        return {}
    groups = {}
    for name, c in CASES.items():
        if c["kind"] == "user" or not c["share_crimp"]:
            continue
        key = json.dumps([c["stent"], c["artery"], c["scene_overrides"]], sort_keys=True)
        groups.setdefault(key, []).append(name)
    out = {}
    for key, members in groups.items():
        if len(members) >= 2:
            gid = f"{stent_name(CASES[members[0]]['stent'])}-{hashlib.sha256(key.encode()).hexdigest()[:8]}"
            out[gid] = sorted(members)  # the crimp runs with the first: independent of config order
    return out


CRIMP_GROUPS = build_crimp_groups()
CRIMP_OF = {case: gid for gid, members in CRIMP_GROUPS.items() for case in members}


def one_of(names):
    return "|".join(re.escape(n) for n in names)


wildcard_constraints:
    case=one_of(CASES),
    stent=one_of(STENTS),
    crimp=one_of(CRIMP_GROUPS) if CRIMP_GROUPS else "(?!)",


# ---- paths ---------------------------------------------------------------------------
def case_dir(case):
    return f"{OUT}/cases/{case}"


def stent_h5(stent):
    return f"{OUT}/stents/{stent}/stent.h5"


def crimp_file(group):
    return f"{OUT}/crimps/{group}/crimp.h5"


def case_crimp(wildcards):
    """The shared crimp file of a case ([] if it crimps on its own)."""
    group = CRIMP_OF.get(wildcards.case)
    return [crimp_file(group)] if group else []


def crimp_case(wildcards):
    """The case whose scene, artery and SDF the shared crimp runs with (the first)."""
    return CRIMP_GROUPS[wildcards.crimp][0]


def case_stent_h5(wildcards):
    return stent_h5(stent_name(CASES[wildcards.case]["stent"]))


def case_artery_inputs(wildcards):
    return referenced_files(CASES[wildcards.case]["artery"])


def stent_inputs(wildcards):
    return referenced_files(STENTS[wildcards.stent])


def curvature_option(wildcards):
    k = CASES[wildcards.case]["curvature_per_mm"]
    return "" if k is None else f"--curvature-per-mm {k:g}"


def case_scene_overrides(wildcards):
    return CASES[wildcards.case]["scene_overrides"]


def case_sdf_cell(wildcards):
    return CASES[wildcards.case]["sdf_cell_mm"]


def sdf_source(wildcards):
    return CASES[wildcards.case]["sdf_source"]


def case_files(name):
    """Every per-case output path, one name per file (used by figures and the report)."""
    return [f"{case_dir(c)}/{name}" for c in CASES]


# OpenMP waiting of the simulation jobs (config `omp_wait_policy`, docs/workflow.md):
# "default" leaves libgomp's own policy (spin briefly, then sleep; it spins less when a job
# has more threads than cores), "passive" sleeps at once, "active" never sleeps.  On two
# cores the default ran a two-thread deployment 1.5-1.9x faster than passive
# (docs/performance.md section 10.3); with one thread per job the policy does not matter.
# (the schema, workflow/schemas/config.schema.json, rejects any other value)
OMP_WAIT = config.get("omp_wait_policy", "default")
OMP_ENV = "env -u OMP_WAIT_POLICY" if OMP_WAIT == "default" else f"env OMP_WAIT_POLICY={OMP_WAIT}"


def max_threads():
    """Threads of one simulation: every core given with -c (a case stays on one node);
    lower it per rule with --set-threads sim=N to run cases side by side."""
    return max(1, workflow.cores if isinstance(workflow.cores, int) else 1)


# ---- bench tests (rules/bench.smk) --------------------------------------------------------
BENCH = config.get("bench_tests", {})
BENCH_TESTS = {k: v for k, v in (("radial_force", BENCH.get("radial_force")), ("flexural", BENCH.get("flexural"))) if v}


def bench_file(stent, test):
    return f"{OUT}/bench/{stent}/{test}.h5"


def bench_outputs():
    return [bench_file(s, t) for s in STENTS for t in BENCH_TESTS]


def bench_figure_args(wildcards, input):
    """Command-line arguments of analysis/scripts/bench_figures.py."""
    args = []
    for s in STENTS:
        if "radial_force" in BENCH_TESTS:
            args.append(f"--radial {s}={bench_file(s, 'radial_force')}")
        if "flexural" in BENCH_TESTS:
            args.append(f"--flexural {s}={bench_file(s, 'flexural')}")
    for c, case in CASES.items():
        args.append(f"--deployment {c}:{stent_name(case['stent'])}={case_dir(c)}/summary.json")
    return " ".join(args)


def post_end_contacts(wildcards, input):
    """braid-post's end-contact options: the stent file the case ran (config post.end_contacts)."""
    if not config["post"]["end_contacts"]:
        return ""
    return f"--stent {input.stent} --contact-end-mm {config['post']['end_contact_mm']}"
