"""Work-precision study: run time against the error of the quantities of interest.

A study is a sweep (configs/bench/work_precision_*.yaml) whose cases are named
``<group>_<variant>``: every group (one curvature) has a ``ref`` case, the converged
reference, and variants that each change one knob of the default.  Another variant may
serve as the reference (``reference=``, e.g. a finer run that checks the reference
itself).  For each case this module reads ``summary.json`` (braid-post) and computes,
against its group's reference:

- ``phi_max``      |phi_max - phi_max_ref|            (flatness is already a ratio in [0, 1])
- ``phi_profile``  RMS over s of phi(s) - phi_ref(s)  (final frame, stations both define)
- ``end_diameter`` max over the two ends of |D - D_ref| / D_ref
- ``mid_diameter`` |D - D_ref| / D_ref of the mid-section diameter
- ``bend_energy``, ``twist_energy``  |E - E_ref| / E_ref of the final strain energies

and the cost: wall time (with and without the shared crimp a run started from) and steps
of braid-sim.  The flatness errors are absolute (a
straight vessel has phi ~ 0, where a relative error means nothing); the others relative.

The tables also show, where summary.json has them (braid-post --stent), the final
frame's wire-wire contacts between wires of one hand at each stent end
(``final_end_contacts``, docs/postprocessing.md): where the vessel is straight a count
above zero is an end that stayed bunched (jammed), so the table says which state each
run ended in (docs/performance.md section 17).
"""
from __future__ import annotations

import csv
import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Dict, List, Optional, Sequence, Tuple

import numpy as np

QOIS = ("phi_max", "phi_profile", "end_diameter", "mid_diameter", "bend_energy", "twist_energy")
QOI_LABELS = {
    "phi_max": "max flatness error |Δφ_max|",
    "phi_profile": "flatness profile error, RMS Δφ(s)",
    "end_diameter": "end diameter error |ΔD|/D",
    "mid_diameter": "mid-section diameter error |ΔD|/D",
    "bend_energy": "final bending energy error |ΔE|/E",
    "twist_energy": "final torsion energy error |ΔE|/E",
}


@dataclass
class Run:
    group: str
    variant: str
    wall_time_s: float
    steps: int
    qoi: Dict[str, float]
    profile_s: np.ndarray = field(repr=False)
    profile_phi: np.ndarray = field(repr=False)
    errors: Dict[str, float] = field(default_factory=dict)
    # the wall time of the shared crimp the run started from (0 when it crimped itself)
    crimp_wall_time_s: float = 0.0
    # same-hand wire-wire contacts at the (proximal, distal) end in the final frame; None
    # if summary.json has no end contacts (braid-post without --stent)
    end_same_hand: Optional[Tuple[int, int]] = None
    # summary.json's energy_balance.relative: the run's energy residual against the energy
    # that came in (NaN when braid-post could not compute it)
    energy_balance: float = float("nan")

    @property
    def total_wall_s(self) -> float:
        """What the case costs run on its own: its wall time plus its shared crimp's."""
        return self.wall_time_s + self.crimp_wall_time_s


def _num(v) -> float:
    return float("nan") if v is None else float(v)


def run_from_summary(name: str, summary: dict) -> Run:
    if "_" not in name:
        raise ValueError(f"case {name!r}: expected <group>_<variant>")
    group, variant = name.split("_", 1)
    fm = summary.get("fish_mouth", {})
    e = summary.get("energy_final_J", {})
    qoi = {
        "phi_max": _num(summary.get("final_phi_max")),
        "proximal_diameter_mm": _num(fm.get("proximal_diameter_mm")),
        "distal_diameter_mm": _num(fm.get("distal_diameter_mm")),
        "mid_diameter_mm": _num(fm.get("mid_diameter_mm")),
        "bend_energy": _num(e.get("bend")),
        "twist_energy": _num(e.get("twist")),
    }
    rng = summary.get("final_stent_s_range_mm") or [None, None]
    # where the deployed stent ended up along the vessel (it can be dragged by the
    # catheter's friction): the midpoint of its s-range [mm]
    qoi["stent_center_mm"] = 0.5 * (_num(rng[0]) + _num(rng[1]))
    s = np.asarray(summary.get("final_s_mm", []), dtype=float)
    phi = np.array([np.nan if v is None else v for v in summary.get("final_phi", [])], dtype=float)
    if s.shape != phi.shape:
        raise ValueError(f"case {name!r}: final_s_mm and final_phi differ in length")
    ends = summary.get("final_end_contacts")
    end_same_hand = None
    if ends:
        end_same_hand = (int(ends["proximal_same_hand"]), int(ends["distal_same_hand"]))
    balance = summary.get("energy_balance") or {}
    return Run(group, variant, float(summary["wall_time_s"]), int(summary["steps"]), qoi, s, phi,
               crimp_wall_time_s=float(summary.get("crimp_wall_time_s") or 0.0),
               end_same_hand=end_same_hand, energy_balance=_num(balance.get("relative")))


def _rel(a: float, b: float) -> float:
    return abs(a - b) / abs(b) if b != 0 and math.isfinite(b) else float("nan")


def profile_rms(s: np.ndarray, phi: np.ndarray, s_ref: np.ndarray, phi_ref: np.ndarray) -> float:
    """RMS of phi - phi_ref over the reference stations where both are defined (phi
    interpolated linearly in s; stations outside the run's defined range are skipped)."""
    ok = np.isfinite(phi)
    if ok.sum() < 2:
        return float("nan")
    s_ok, p_ok = s[ok], phi[ok]
    inside = np.isfinite(phi_ref) & (s_ref >= s_ok.min()) & (s_ref <= s_ok.max())
    if not inside.any():
        return float("nan")
    d = np.interp(s_ref[inside], s_ok, p_ok) - phi_ref[inside]
    return float(np.sqrt(np.mean(d * d)))


def compute_errors(runs: Sequence[Run], reference: str = "ref") -> List[Run]:
    """Errors of every run against its group's <group>_<reference> case.  Groups without
    that case are dropped when another reference than "ref" is asked for (e.g. only one
    curvature has the finer run); with "ref", a group without it is an error."""
    refs = {r.group: r for r in runs if r.variant == reference}
    if reference != "ref":
        if not refs:
            raise ValueError(f"no <group>_{reference} case")
        runs = [r for r in runs if r.group in refs]
    for r in runs:
        ref = refs.get(r.group)
        if ref is None:
            raise ValueError(f"group {r.group!r} has no <group>_{reference} case")
        r.errors = errors_against(r, ref)
    return list(runs)


def errors_against(r: Run, ref: Run) -> Dict[str, float]:
    """The errors of run `r` against run `ref` (the module docstring's definitions)."""
    q, qr = r.qoi, ref.qoi
    return {
        "phi_max": abs(q["phi_max"] - qr["phi_max"]),
        "phi_profile": profile_rms(r.profile_s, r.profile_phi, ref.profile_s, ref.profile_phi),
        "end_diameter": max(_rel(q["proximal_diameter_mm"], qr["proximal_diameter_mm"]),
                            _rel(q["distal_diameter_mm"], qr["distal_diameter_mm"])),
        "mid_diameter": _rel(q["mid_diameter_mm"], qr["mid_diameter_mm"]),
        "bend_energy": _rel(q["bend_energy"], qr["bend_energy"]),
        "twist_energy": _rel(q["twist_energy"], qr["twist_energy"]),
    }


def perturbation_floor(runs: Sequence[Run], members: Sequence[str]) -> Dict[str, Dict[str, float]]:
    """Per group, the spread of a set of runs that differ only by a perturbation (e.g. the
    default and the same with stability factors 0.79 / 0.81, docs/performance.md 6.4):
    for each quantity the largest error of one member against another, in the errors'
    own measure.  Differences from the reference below it do not tell settings apart.
    Groups with fewer than two of the members get no floor; each floor lists the members
    it was taken over ("members"), so that a misspelt name shows."""
    floors = {}
    for g in sorted({r.group for r in runs}):
        rs = [r for r in runs if r.group == g and r.variant in members]
        if len(rs) < 2:
            continue
        pairs = [errors_against(a, b) for a in rs for b in rs if a is not b]
        floors[g] = {k: float(np.nanmax([e[k] for e in pairs])) if any(math.isfinite(e[k]) for e in pairs)
                     else float("nan") for k in QOIS}
        floors[g]["members"] = [r.variant for r in rs]
    return floors


def load_study(sweep_dir, reference: Optional[str] = "ref") -> List[Run]:
    """Every case of results/<sweep>/cases/*/summary.json, with its errors against the
    group's <group>_<reference> case (reference None: no errors, e.g. for ensembles)."""
    root = Path(sweep_dir) / "cases"
    runs = []
    for p in sorted(root.glob("*/summary.json")):
        with open(p) as f:
            runs.append(run_from_summary(p.parent.name, json.load(f)))
    if not runs:
        raise FileNotFoundError(f"{root}: no */summary.json")
    return runs if reference is None else compute_errors(runs, reference)


def write_table(runs: Sequence[Run], csv_path, md_path, floors: Optional[Dict[str, dict]] = None) -> None:
    """The cases' costs and errors; with `floors` (perturbation_floor) one more row per
    group, variant "floor", whose cost columns are empty."""
    floors = floors or {}
    cols = (["group", "variant", "wall_time_s", "steps", "phi_max", "stent_center_mm"] + [f"err_{k}" for k in QOIS] +
            ["crimp_wall_time_s", "same_hand_proximal", "same_hand_distal", "energy_balance_relative"])

    def ends(r: Run) -> List[str]:
        return ["", ""] if r.end_same_hand is None else [str(v) for v in r.end_same_hand]

    with open(csv_path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(cols)
        for r in runs:
            w.writerow([r.group, r.variant, f"{r.wall_time_s:.1f}", r.steps, f"{r.qoi['phi_max']:.4f}",
                        f"{r.qoi['stent_center_mm']:.2f}"] +
                       [f"{r.errors[k]:.4g}" for k in QOIS] + [f"{r.crimp_wall_time_s:.1f}"] + ends(r) +
                       ["" if not math.isfinite(r.energy_balance) else f"{r.energy_balance:.3g}"])
        for g, fl in floors.items():
            w.writerow([g, "floor", "", "", "", ""] + [f"{fl[k]:.4g}" for k in QOIS] + ["", "", "", ""])
    with open(md_path, "w") as f:
        f.write("| case | wall [s] | steps | φ_max | stent centre s [mm] | same-hand end contacts prox. / dist. | "
                + " | ".join(f"err {k}" for k in QOIS) + " | energy balance |\n")
        f.write("|---" * (7 + len(QOIS)) + "|\n")
        for r in runs:
            errs = " | ".join("–" if not math.isfinite(r.errors[k]) else f"{r.errors[k]:.3g}" for k in QOIS)
            sh = "–" if r.end_same_hand is None else f"{r.end_same_hand[0]} / {r.end_same_hand[1]}"
            eb = "–" if not math.isfinite(r.energy_balance) else f"{r.energy_balance:.2g}"
            f.write(f"| {r.group}_{r.variant} | {r.wall_time_s:.0f} | {r.steps} | {r.qoi['phi_max']:.3f} | "
                    f"{r.qoi['stent_center_mm']:.1f} | {sh} | {errs} | {eb} |\n")
        for g, fl in floors.items():
            vals = " | ".join("–" if not math.isfinite(fl[k]) else f"{fl[k]:.3g}" for k in QOIS)
            f.write(f"| {g} floor ({', '.join(fl['members'])}) | | | | | | {vals} | |\n")


COSTS = {
    "wall": ("wall_time_s", "braid-sim wall time [s]"),
    # the run and the shared crimp it started from: the case's cost on its own
    "total": ("total_wall_s", "wall time with its crimp [s]"),
    # steps count from the start, a shared crimp's included; the wall time of a run from a
    # shared crimp does not include it, and it varies with the machine's load
    "steps": ("steps", "time steps"),
}


def plot(runs: Sequence[Run], stem, reference: str = "ref", study: str = "", cost: str = "total",
         floors: Optional[Dict[str, dict]] = None) -> List[Path]:
    """One panel per quantity of interest: the cost (y; `cost` "total": braid-sim's wall
    time plus that of the shared crimp the run started from, "wall": without it, "steps":
    time steps) against error (x), one marker per case, labelled by its variant; the
    reference's own cost as a dashed line; with `floors` (perturbation_floor) each group's
    floor as a shaded band from the left edge.  `study` (e.g. the sweep's name) goes into
    the title."""
    floors = floors or {}
    if cost not in COSTS:
        raise ValueError(f"cost {cost!r}: expected one of {', '.join(COSTS)}")
    attr, ylabel = COSTS[cost]
    from .style import colors, figure_style, save_figure
    import matplotlib.pyplot as plt

    groups = sorted({r.group for r in runs})
    markers = ["o", "s", "^", "D", "v"]
    with figure_style():
        fig, axes = plt.subplots(2, 3, figsize=(9.0, 6.0))
        fig.subplots_adjust(wspace=0.45, hspace=0.4)
        pal = colors()
        for ax, k in zip(axes.flat, QOIS):
            for gi, g in enumerate(groups):
                rs = [r for r in runs if r.group == g and r.variant != reference]
                x = np.array([r.errors[k] for r in rs])
                y = np.array([float(getattr(r, attr)) for r in rs])
                x_min = 1e-6  # errors below it (0 included) are drawn at it on the log axis
                xs = np.where(np.isfinite(x), np.maximum(x, x_min), np.nan)
                ax.scatter(xs, y, s=14, marker=markers[gi % len(markers)], color=pal[gi % len(pal)], label=g)
                for r, xi, yi in zip(rs, xs, y):
                    if np.isfinite(xi):
                        ax.annotate(r.variant, (xi, yi), fontsize=5, xytext=(2, 2), textcoords="offset points")
                ref = next(r for r in runs if r.group == g and r.variant == reference)
                ax.axhline(float(getattr(ref, attr)), color=pal[gi % len(pal)], ls="--", lw=0.7)
                fl = floors.get(g, {}).get(k, float("nan"))
                if math.isfinite(fl) and fl > x_min:
                    ax.axvspan(x_min, fl, color=pal[gi % len(pal)], alpha=0.12, lw=0)
            ax.set_xscale("log")
            ax.set_yscale("log")
            ax.axvline(0.03, color="0.5", ls=":", lw=0.8)
            ax.set_xlabel(QOI_LABELS[k])
            ax.set_ylabel(ylabel)
        handles, labels = axes.flat[0].get_legend_handles_labels()
        fig.legend(handles, labels, title="group (dashed: its reference's cost)", loc="lower center",
                   ncol=max(1, len(groups)), fontsize=7, title_fontsize=7)
        fig.subplots_adjust(bottom=0.17)
        fig.suptitle("Work-precision" + (f", {study}" if study else "") + " (dotted: the 3 % target" +
                     ("; shaded: perturbation floor)" if floors else ")") +
                     ("" if reference == "ref" else f"; reference <group>_{reference}"))
        return save_figure(fig, stem)


# --- ensembles -------------------------------------------------------------------------
# Where one run's answer scatters under a rounding-level perturbation by more than the
# 3 % target (the flattened stent's ends and torsion, docs/performance.md §16.4), the
# comparison that means something is between the settings' ensembles: several runs of one
# setting that differ only by a perturbation (the stability factor), named
# <group>_<setting>-<member>.

#: the quantities an ensemble summarises: name, how its difference is measured
#: ("abs": absolute, as φ_max is already a ratio; "rel": relative to the reference's mean)
ENSEMBLE_QOIS = (
    ("phi_max", "abs"),
    ("proximal_diameter_mm", "rel"),
    ("mid_diameter_mm", "rel"),
    ("distal_diameter_mm", "rel"),
    ("bend_energy", "rel"),
    ("twist_energy", "rel"),
)

#: the target the verdicts judge against (the issue's 3 %)
ENSEMBLE_TARGET = 0.03


@dataclass
class Ensemble:
    group: str
    setting: str
    members: List[str]
    mean_steps: float
    mean_wall_s: float
    mean: Dict[str, float]
    std: Dict[str, float]  # the sample standard deviation (n - 1); NaN for one member
    values: Dict[str, List[float]] = field(default_factory=dict, repr=False)

    @property
    def n(self) -> int:
        return len(self.members)

    def sem(self, k: str) -> float:
        """The standard error of the mean of quantity k."""
        return self.std[k] / math.sqrt(self.n) if self.n > 1 else float("nan")


def ensembles(runs: Sequence[Run]) -> Dict[Tuple[str, str], Ensemble]:
    """The runs whose variant is <setting>-<member>, gathered by (group, setting).  Runs
    without "-" in the variant are not ensemble members and are left out."""
    by = {}
    for r in runs:
        if "-" not in r.variant:
            continue
        setting, member = r.variant.split("-", 1)
        if not setting or not member:
            raise ValueError(f"case {r.group}_{r.variant}: expected <group>_<setting>-<member>")
        by.setdefault((r.group, setting), []).append((member, r))
    out = {}
    for key, mr in sorted(by.items()):
        mr.sort(key=lambda x: x[0])
        values = {k: [float(r.qoi[k]) for _, r in mr] for k, _ in ENSEMBLE_QOIS}
        mean, std = {}, {}
        for k, v in values.items():
            a = np.array(v, dtype=float)
            if not np.all(np.isfinite(a)):
                mean[k] = std[k] = float("nan")
                continue
            mean[k] = float(a.mean())
            std[k] = float(a.std(ddof=1)) if len(a) > 1 else float("nan")
        out[key] = Ensemble(key[0], key[1], [m for m, _ in mr],
                            float(np.mean([r.steps for _, r in mr])), float(np.mean([r.wall_time_s for _, r in mr])),
                            mean, std, values)
    return out


def compare_ensembles(ens: Dict[Tuple[str, str], Ensemble], reference: str) -> List[dict]:
    """One row per (group, setting, quantity): the setting's mean, its scatter, and the
    difference of its mean from the reference setting's mean in the same group, with that
    difference's standard error √(se² + se_ref²).  Differences are absolute for φ_max and
    relative to the reference's mean otherwise (ENSEMBLE_QOIS).  The verdict against the
    3 % target, at two standard errors: "met" when |d| + 2 se_d ≤ 3 %, "not met" when
    |d| − 2 se_d > 3 %, else "unresolved" (the ensembles are too small to tell).  The
    reference's own rows have d = 0 and judge its resolution: 2 se ≤ 3 % or not."""
    groups = sorted({g for g, _ in ens})
    rows = []
    for g in groups:
        ref = ens.get((g, reference))
        if ref is None:
            raise ValueError(f"group {g!r} has no {g}_{reference}-<member> cases")
        for (gg, setting), e in ens.items():
            if gg != g:
                continue
            for k, how in ENSEMBLE_QOIS:
                scale = 1.0 if how == "abs" else abs(ref.mean[k])
                if not (math.isfinite(scale) and scale > 0):
                    scale = float("nan")
                d = (e.mean[k] - ref.mean[k]) / scale
                if e is ref:
                    se_d = ref.sem(k) / scale
                else:
                    se_d = math.sqrt(e.sem(k) ** 2 + ref.sem(k) ** 2) / scale
                spread = e.std[k] / (1.0 if how == "abs" else abs(e.mean[k]) if e.mean[k] else float("nan"))
                if not (math.isfinite(d) and math.isfinite(se_d)):
                    verdict = "unresolved"
                elif abs(d) + 2 * se_d <= ENSEMBLE_TARGET:
                    verdict = "met"
                elif abs(d) - 2 * se_d > ENSEMBLE_TARGET:
                    verdict = "not met"
                else:
                    verdict = "unresolved"
                rows.append({"group": g, "setting": setting, "n": e.n, "quantity": k, "measure": how,
                             "mean": e.mean[k], "std": e.std[k], "spread": spread, "diff": d, "se_diff": se_d,
                             "verdict": verdict, "mean_steps": e.mean_steps, "mean_wall_s": e.mean_wall_s})
    return rows


def write_ensemble_table(rows: Sequence[dict], csv_path, md_path, reference: str) -> None:
    cols = ["group", "setting", "n", "quantity", "measure", "mean", "std", "spread", "diff", "se_diff",
            "verdict", "mean_steps", "mean_wall_s"]
    with open(csv_path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(cols)
        for r in rows:
            w.writerow([r[c] if isinstance(r[c], (str, int)) else f"{r[c]:.6g}" for c in cols])

    def pct(v, how):
        if not math.isfinite(v):
            return "–"
        return f"{v:.3f}" if how == "abs" else f"{100 * v:+.1f} %"

    with open(md_path, "w") as f:
        f.write(f"Means of each setting's ensemble against the reference setting `{reference}` "
                f"(difference ± one standard error; φ_max absolute, the rest relative to the reference's "
                f"mean); spread: one run's scatter (standard deviation, relative).  Verdict at two "
                f"standard errors against {100 * ENSEMBLE_TARGET:.0f} %.\n\n")
        f.write("| group | setting | n | mean steps | quantity | mean | spread | difference ± se | verdict |\n")
        f.write("|---|---|---|---|---|---|---|---|---|\n")
        for r in rows:
            how = r["measure"]
            spread = "–" if not math.isfinite(r["spread"]) else (f"{r['spread']:.3f}" if how == "abs"
                                                                   else f"{100 * r['spread']:.1f} %")
            se = "–" if not math.isfinite(r["se_diff"]) else (f"{r['se_diff']:.3f}" if how == "abs"
                                                              else f"{100 * r['se_diff']:.1f} %")
            f.write(f"| {r['group']} | {r['setting']} | {r['n']} | {r['mean_steps']:.0f} | {r['quantity']} | "
                    f"{r['mean']:.4g} | {spread} | {pct(r['diff'], how)} ± {se} | {r['verdict']} |\n")


def plot_ensembles(ens: Dict[Tuple[str, str], Ensemble], reference: str, stem, study: str = "") -> List[Path]:
    """One panel per quantity: every member (small markers) and each setting's mean ± two
    standard errors (bars), relative to the reference setting's mean (φ_max: absolute
    difference), one colour per group; the shaded band is the 3 % target around 0."""
    from .style import colors, figure_style, save_figure
    import matplotlib.pyplot as plt

    groups = sorted({g for g, _ in ens})
    settings = sorted({s for _, s in ens}, key=lambda s: (s != reference, s))
    with figure_style():
        fig, axes = plt.subplots(2, 3, figsize=(9.0, 5.6))
        fig.subplots_adjust(wspace=0.4, hspace=0.45)
        pal = colors()
        for ax, (k, how) in zip(axes.flat, ENSEMBLE_QOIS):
            ax.axhspan(-ENSEMBLE_TARGET, ENSEMBLE_TARGET, color="0.85", lw=0)
            ax.axhline(0.0, color="0.5", lw=0.6)
            for gi, g in enumerate(groups):
                ref = ens.get((g, reference))
                if ref is None:
                    continue
                scale = 1.0 if how == "abs" else abs(ref.mean[k])
                for si, s in enumerate(settings):
                    e = ens.get((g, s))
                    if e is None or not (math.isfinite(scale) and scale > 0):
                        continue
                    x = si + (gi - (len(groups) - 1) / 2) * 0.18
                    v = (np.array(e.values[k]) - ref.mean[k]) / scale
                    ax.scatter(np.full(v.shape, x + 0.06), v, s=5, color=pal[gi % len(pal)], alpha=0.5, lw=0)
                    m = (e.mean[k] - ref.mean[k]) / scale
                    err = 2 * e.sem(k) / scale
                    ax.errorbar([x], [m], yerr=[[err], [err]] if math.isfinite(err) else None, fmt="o", ms=3,
                                color=pal[gi % len(pal)], capsize=2, lw=0.9, label=g if si == 0 else None)
            ax.set_xticks(range(len(settings)))
            ax.set_xticklabels(settings)
            ax.set_xlim(-0.6, len(settings) - 0.4)
            ax.set_xlabel("setting")
            name = k.replace("_mm", "").replace("_", " ")
            ax.set_ylabel(f"Δ {name}" if how == "abs" else f"relative Δ {name}")
        handles, labels = axes.flat[0].get_legend_handles_labels()
        fig.legend(handles, labels, title="group: mean ± 2 se (dots: members)", loc="lower center",
                   ncol=max(1, len(groups)), fontsize=7, title_fontsize=7)
        fig.subplots_adjust(bottom=0.16)
        fig.suptitle(f"Ensembles{', ' + study if study else ''}: against the {reference} mean "
                     f"(shaded: the {100 * ENSEMBLE_TARGET:.0f} % target)")
        return save_figure(fig, stem)
