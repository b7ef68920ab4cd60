"""What the relaxation's end criterion costs and buys (docs/performance.md §26).

A deployment's relaxation ends at the first history row where the real masses' kinetic
energy is below `procedure.relax_real_kinetic_ratio` x the strain energy.  With
`output.frames_at_relax_kinetic_ratio: [r1, r2, ...]` braid-sim also writes a frame
"relax_<r>" at the first row below each larger ratio r: bitwise the final frame of the same
run with r as its criterion (test DeployCli.RelaxationFramesAreTheLooserCriteriasFinalFrames).
One run therefore gives, exactly and without a second run's scatter, the quantities of
interest a looser criterion would have ended with, and the steps it would have saved.

For every case with such frames: the steps each looser criterion would have taken (all
steps from the start, the crimp's included, and those since the frame deploy_100, i.e.
the rest of the withdrawal and the relaxation) and the errors
of its quantities of interest against the run's own final frame (work_precision's
definitions: |Δφ_max|, RMS Δφ(s), the larger end's |ΔD|/D, mid |ΔD|/D, |ΔE|/E of bending
and torsion).  A ratio the run never reached (it ended at relax_max_s above it) has no
frame: its run would have ended at the same final frame, which the "final" row marks as
not converged.
"""
from __future__ import annotations

import csv
import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Dict, List, Sequence

import numpy as np

from .work_precision import QOI_LABELS, QOIS, Run, errors_against

PREFIX = "relax_"


class NoRelaxationFrames(ValueError):
    """No case of the sweep wrote relaxation frames."""


@dataclass
class Snapshot:
    case: str
    label: str                 # frame label: "relax_1e-05" or "final"
    ratio: float               # the real-mass criterion it stands for [-]
    step: int                  # steps from the start at that frame
    relax_steps: int           # steps since the frame deploy_100 (the tip past the stent's proximal end)
    errors: Dict[str, float] = field(default_factory=dict)
    met: bool = True           # the frame met its criterion (a final frame at relax_max_s: not)


def _frame_run(case: str, row: dict, tables: Path) -> Run:
    """A work_precision Run from one frames.csv row and its stations table."""
    def num(k):
        v = row.get(k, "")
        return float(v) if v not in ("", "nan", None) else float("nan")
    qoi = {"phi_max": num("phi_max"), "proximal_diameter_mm": num("proximal_diameter_mm"),
           "distal_diameter_mm": num("distal_diameter_mm"), "mid_diameter_mm": num("mid_diameter_mm"),
           "bend_energy": num("energy_bend_J"), "twist_energy": num("energy_twist_J")}
    st = tables / f"{row['frame']}_{row['label']}_stations.csv"
    if not st.is_file():
        raise FileNotFoundError(f"{st}: no stations table for frame {row['frame']} ({row['label']})")
    data = np.genfromtxt(st, delimiter=",", names=True)
    s, phi = np.atleast_1d(data["s_mm"]), np.atleast_1d(data["phi"])
    return Run(case, row["label"], 0.0, int(float(row["step"])), qoi, s, phi)


def case_snapshots(case_dir) -> List[Snapshot]:
    """The relaxation frames of one case (results/<sweep>/cases/<case>/: summary.json and
    tables/frames.csv), with their errors against the final frame; the final frame itself
    last (errors 0).  Empty when the case has no relaxation frames."""
    d = Path(case_dir)
    with open(d / "summary.json") as f:
        summary = json.load(f)
    relax = summary.get("relaxation") or {}
    final_ratio = relax.get("real_criterion")
    with open(d / "tables" / "frames.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    rel = [r for r in rows if r["label"].startswith(PREFIX)]
    finals = [r for r in rows if r["label"] == "final"]
    if not finals:
        raise ValueError(f"{d}: frames.csv has no frame 'final'")
    deployed = [r for r in rows if r["label"] == "deploy_100"]
    final = finals[-1]
    if not rel:
        return []
    start = int(float(deployed[-1]["step"])) if deployed else 0
    ref = _frame_run(d.name, final, d / "tables")
    out = []
    for r in rel:
        run = _frame_run(d.name, r, d / "tables")
        try:
            ratio = float(r["label"][len(PREFIX):])
        except ValueError as e:
            raise ValueError(f"{d}: frame label {r['label']!r}: expected relax_<ratio>") from e
        out.append(Snapshot(d.name, r["label"], ratio, run.steps, run.steps - start, errors_against(run, ref)))
    out.sort(key=lambda s: -s.ratio)
    out.append(Snapshot(d.name, "final", float(final_ratio) if final_ratio is not None else float("nan"),
                        ref.steps, ref.steps - start, {k: 0.0 for k in QOIS},
                        met=bool(relax.get("converged", True))))
    return out


def load_sweep(sweep_dir) -> List[Snapshot]:
    """Every case of results/<sweep>/cases/* that has relaxation frames."""
    root = Path(sweep_dir) / "cases"
    cases = sorted(p.parent for p in root.glob("*/summary.json"))
    if not cases:
        raise FileNotFoundError(f"{root}: no */summary.json")
    snaps = [s for c in cases for s in case_snapshots(c)]
    if not snaps:
        raise NoRelaxationFrames(f"{root}: no case has relaxation frames (output.frames_at_relax_kinetic_ratio)")
    return snaps


def write_tables(snaps: Sequence[Snapshot], csv_path, md_path) -> None:
    cols = ["case", "label", "real_kinetic_ratio", "met", "steps", "steps_since_deploy_100", "steps_saved_pct"] + \
        [f"err_{k}" for k in QOIS]
    finals = {s.case: s for s in snaps if s.label == "final"}

    def saved(s: Snapshot) -> float:
        f = finals[s.case]
        return 100.0 * (f.step - s.step) / f.step if f.step else float("nan")

    with open(csv_path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(cols)
        for s in snaps:
            w.writerow([s.case, s.label, f"{s.ratio:.3g}", int(s.met), s.step, s.relax_steps,
                        f"{saved(s):.2f}"] + [f"{s.errors[k]:.4g}" for k in QOIS])
    with open(md_path, "w") as f:
        f.write("Relaxation criterion: each looser ratio's quantities of interest against the run's final "
                "frame (the same trajectory, stopped earlier).\n\n")
        f.write("| case | criterion (real-mass kinetic/strain) | steps | steps since deploy_100 | steps saved | "
                + " | ".join(f"err {k}" for k in QOIS) + " |\n")
        f.write("|---" * (5 + len(QOIS)) + "|\n")
        for s in snaps:
            crit = f"{s.ratio:.3g}" + (" (final)" if s.label == "final" else "") + \
                ("" if s.met else ", not met: ended at relax_max_s")
            errs = " | ".join("–" if not math.isfinite(s.errors[k]) else f"{s.errors[k]:.3g}" for k in QOIS)
            f.write(f"| {s.case} | {crit} | {s.step} | {s.relax_steps} | {saved(s):.1f} % | {errs} |\n")


def plot(snaps: Sequence[Snapshot], stem, study: str = "") -> List[Path]:
    """One panel per quantity: error (y) against the criterion (x, log), one line per case;
    the final frame's criterion as the reference (no marker); the 3 % target dotted."""
    from .style import LINESTYLES, colors, figure_style, save_figure
    import matplotlib.pyplot as plt

    cases = sorted({s.case for s in snaps})
    with figure_style():
        fig, axes = plt.subplots(2, 3, figsize=(9.0, 6.0))
        fig.subplots_adjust(wspace=0.45, hspace=0.4, bottom=0.17)
        pal, ls = colors(), LINESTYLES
        floor = 1e-5  # errors below it (0 included) are drawn at it on the log axis
        for ax, k in zip(axes.flat, QOIS):
            for ci, c in enumerate(cases):
                ss = [s for s in snaps if s.case == c and s.label != "final"]
                if not ss:
                    continue
                x = [s.ratio for s in ss]
                y = [max(s.errors[k], floor) if math.isfinite(s.errors[k]) else np.nan for s in ss]
                ax.plot(x, y, marker="o", ms=3, color=pal[ci % len(pal)], ls=ls[ci % len(ls)], label=c)
            ax.set_xscale("log")
            ax.set_yscale("log")
            ax.axhline(0.03, color="0.5", ls=":", lw=0.8)
            ax.set_xlabel("criterion: real kinetic / strain")
            ax.set_ylabel(QOI_LABELS[k].replace("final ", ""))
        handles, labels = axes.flat[0].get_legend_handles_labels()
        fig.legend(handles, labels, loc="lower center", ncol=max(1, min(len(cases), 7)), fontsize=7)
        fig.suptitle("Relaxation criterion: error against each run's own final frame" +
                     (f", {study}" if study else "") + " (dotted: the 3 % target)")
        return save_figure(fig, stem)
