#!/usr/bin/python3
"""Instructions and cache misses per time step, counted by cachegrind (docs/performance.md §30.2).

    /usr/bin/python3 analysis/scripts/count_step.py CKPT --steps 300 600 -- \\
        scene.yaml --stent stent.h5 --artery artery.h5 --sdf sdf.h5

Runs braid-sim (one thread) under `valgrind --tool=cachegrind` twice from the checkpoint
CKPT (a `<out>.ckpt` of the same scene and inputs), once for each step count, and prints
the difference of the two runs divided by the difference of their steps: the cost of one
step without the start-up (reading the inputs, loading the checkpoint) and the exit
(writing the checkpoint).  Per function, most instructions first: instructions (Ir),
missed lines of the last-level cache (DLmr + DLmw, `--LL`, default the 1 MiB L2 of the
machine's cores) and the function's share.  Counts are exact for a given binary and
checkpoint (one thread: no scheduling in them), which the wall clock of a shared VM is
not; they do not see latencies or mispredicted branches (add `--branch-sim`).

`--save DIR` keeps the two cachegrind files (`cachegrind.<steps>`) for cg_annotate;
`--against DIR` prints the per-step change against an earlier `--save`d pair instead.
"""
import argparse
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile

EVENTS_MISS = ("DLmr", "DLmw")


def read_cachegrind(path):
    """Per-function event totals of a cachegrind output file: ({fn: {event: count}}, events)."""
    events = None
    totals = {}
    fn = None
    fl = "?"
    with open(path, encoding="utf-8", errors="replace") as f:
        for raw in f:
            line = raw.rstrip("\n")
            if line.startswith("events:"):
                events = line.split()[1:]
            elif line.startswith("fl="):
                fl = line[3:]
            elif line.startswith("fn="):
                fn = line[3:]
            elif line and line[0].isdigit():
                if events is None or fn is None:
                    raise ValueError(f"{path}: a count line before the events: or fn= line")
                parts = line.split()
                counts = totals.setdefault(fn if fn != "???" else f"??? ({fl})", [0] * len(events))
                for i, c in enumerate(parts[1:]):
                    counts[i] += int(c)
    if events is None:
        raise ValueError(f"{path}: not a cachegrind output file (no events: line)")
    return {k: dict(zip(events, v)) for k, v in totals.items()}, events


def per_step(short, long_, steps):
    """(long - short) / steps per function and event; functions in either run."""
    out = {}
    for fn in set(short) | set(long_):
        a, b = short.get(fn, {}), long_.get(fn, {})
        out[fn] = {e: (b.get(e, 0) - a.get(e, 0)) / steps for e in set(a) | set(b)}
    return out


def misses(ev):
    return sum(ev.get(e, 0) for e in EVENTS_MISS)


def table(rows, top, against=None):
    """Markdown table of the `top` functions by instructions a step (and the total)."""
    total_ir = sum(r.get("Ir", 0) for r in rows.values())
    total_miss = sum(misses(r) for r in rows.values())
    order = sorted(rows, key=lambda fn: -rows[fn].get("Ir", 0))[:top]
    lines = []
    if against is None:
        lines.append("| function | instructions a step | share | missed lines a step |")
        lines.append("|---|---|---|---|")
        for fn in order:
            r = rows[fn]
            share = r.get("Ir", 0) / total_ir if total_ir else 0
            lines.append(f"| `{fn[:90]}` | {r.get('Ir', 0):,.0f} | {100 * share:.1f} % | {misses(r):,.0f} |")
        lines.append(f"| **total** | **{total_ir:,.0f}** | 100 % | **{total_miss:,.0f}** |")
    else:
        base_ir = sum(r.get("Ir", 0) for r in against.values())
        base_miss = sum(misses(r) for r in against.values())
        keys = sorted(set(rows) | set(against),
                      key=lambda fn: -abs(rows.get(fn, {}).get("Ir", 0) - against.get(fn, {}).get("Ir", 0)))[:top]
        lines.append("| function | before | after | change a step |")
        lines.append("|---|---|---|---|")
        for fn in keys:
            a, b = against.get(fn, {}).get("Ir", 0), rows.get(fn, {}).get("Ir", 0)
            lines.append(f"| `{fn[:90]}` | {a:,.0f} | {b:,.0f} | {b - a:+,.0f} |")
        rel = (total_ir - base_ir) / base_ir if base_ir else 0
        lines.append(f"| **total** | **{base_ir:,.0f}** | **{total_ir:,.0f}** | **{total_ir - base_ir:+,.0f}** "
                     f"({100 * rel:+.1f} %) |")
        lines.append(f"| missed lines | {base_miss:,.0f} | {total_miss:,.0f} | {total_miss - base_miss:+,.0f} |")
    return "\n".join(lines)


def checkpoint_step(ckpt):
    import h5py  # Debian's python3-h5py (run under /usr/bin/python3)
    with h5py.File(ckpt, "r") as f:
        if "integrator" not in f:
            raise ValueError(f"{ckpt}: not a braid-sim checkpoint (no /integrator)")
        return int(round(float(f["integrator"][7])))


def run_counted(binary, ckpt, start, steps, sim_args, workdir, ll, branch_sim):
    work = pathlib.Path(workdir) / f"run{steps}"
    work.mkdir(parents=True, exist_ok=True)
    out = work / "out.h5"
    shutil.copyfile(ckpt, str(out) + ".ckpt")
    cg = work / f"cachegrind.{steps}"
    cmd = ["valgrind", "--tool=cachegrind", "--cache-sim=yes", f"--LL={ll}", f"--cachegrind-out-file={cg}"]
    if branch_sim:
        cmd.append("--branch-sim=yes")
    cmd += [binary, *sim_args, "-o", str(out), "--threads", "1", "--quiet", "--restart",
            "--stop-after-steps", str(start + steps)]
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    # --stop-after-steps checkpoints, says so and exits 1; a run that ended (exit 0) or
    # failed before its step count would count something else
    if p.returncode != 1 or "interrupted by --stop-after-steps" not in p.stderr or not cg.exists():
        sys.stderr.write(p.stderr[-4000:])
        raise RuntimeError(f"{binary}: the counted run did not stop after its {steps} steps (exit {p.returncode}; "
                           "a scene that ends sooner needs smaller --steps)")
    return cg


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("checkpoint", help="braid-sim checkpoint (<out>.ckpt) of the scene to count from")
    ap.add_argument("sim_args", nargs="+", help="after --: the scene YAML and braid-sim's input options")
    ap.add_argument("--bin", default="build/bin/braid-sim", help="braid-sim executable (default: %(default)s)")
    ap.add_argument("--steps", type=int, nargs=2, default=[300, 600], metavar=("SHORT", "LONG"),
                    help="step counts of the two runs (default: %(default)s)")
    ap.add_argument("--top", type=int, default=25, help="functions listed (default: %(default)s)")
    ap.add_argument("--LL", dest="ll", default="1048576,16,64",
                    help="last-level cache as size,ways,line bytes (default: %(default)s)")
    ap.add_argument("--branch-sim", action="store_true", help="also simulate the branch predictor")
    ap.add_argument("--save", help="keep the two cachegrind files in this directory")
    ap.add_argument("--against", help="a directory of an earlier --save: print the change against it")
    a = ap.parse_args(argv)
    short, long_ = a.steps
    if not (0 < short < long_):
        ap.error(f"--steps: expected 0 < SHORT < LONG, got {short} {long_}")
    if shutil.which("valgrind") is None:
        ap.error("valgrind not found (Debian package valgrind)")
    if not (pathlib.Path(a.bin).is_file() and os.access(a.bin, os.X_OK)):
        ap.error(f"--bin {a.bin}: not an executable (build it: make build)")
    try:
        start = checkpoint_step(a.checkpoint)
    except (OSError, ValueError, KeyError, IndexError) as e:
        ap.error(f"{a.checkpoint}: not a braid-sim checkpoint with an /integrator state ({e})")
    with tempfile.TemporaryDirectory(prefix="count_step.") as tmp:
        files = [run_counted(a.bin, a.checkpoint, start, n, a.sim_args, tmp, a.ll, a.branch_sim) for n in (short, long_)]
        runs = [read_cachegrind(f)[0] for f in files]
        if a.save:
            save = pathlib.Path(a.save)
            save.mkdir(parents=True, exist_ok=True)
            for f in files:
                shutil.copyfile(f, save / f.name)
    rows = per_step(runs[0], runs[1], long_ - short)
    against = None
    if a.against:
        d = pathlib.Path(a.against)
        found = sorted(d.glob("cachegrind.*"), key=lambda p: int(p.suffix[1:]))
        if len(found) != 2:
            ap.error(f"--against {d}: expected two cachegrind.<steps> files, found {len(found)}")
        n0, n1 = (int(p.suffix[1:]) for p in found)
        against = per_step(read_cachegrind(found[0])[0], read_cachegrind(found[1])[0], n1 - n0)
    print(f"per step, steps {start + short}..{start + long_} from {a.checkpoint} ({a.bin})\n")
    print(table(rows, a.top, against))
    return 0


if __name__ == "__main__":
    sys.exit(main())
