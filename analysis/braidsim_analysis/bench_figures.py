"""Figures and table of the virtual bench tests of a sweep (docs/bench_tests.md):
radial force, pressure and length against the cylinder diameter (loading and unloading,
with the helical-spring theory), moment against curvature, and, for a design study with
several stents, the bench metrics and the deployment flatness side by side.
"""
from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Dict, List, Optional, Sequence, Tuple

import numpy as np

from .bench import Bench, Flexural

MM = 1e3


def _style():
    from .style import colors, figure_style, save_figure
    import matplotlib.pyplot as plt
    return plt, colors(), figure_style, save_figure


def fig_radial_force(items: Sequence[Tuple[str, Bench]], stem) -> List[Path]:
    """Force, pressure and length vs cylinder diameter; solid loading, dashed unloading,
    dotted the helical-spring theory at the wire-centre diameter D - d."""
    plt, pal, figure_style, save_figure = _style()
    with figure_style():
        fig, axes = plt.subplots(1, 3, figsize=(7.6, 2.6))
        fig.subplots_adjust(wspace=0.5)
        for i, (name, b) in enumerate(items):
            c = pal[i % len(pal)]
            th = b.theory()
            d_wire = float(b.attrs["wire_diameter"])
            for phase, ls in (("loading", "-"), ("unloading", "--")):
                m = b.phase == phase
                lab = f"{name} {phase}"
                axes[0].plot(b.diameter[m] * MM, b.radial_force[m], ls=ls, color=c, label=lab)
                axes[1].plot(b.diameter[m] * MM, b.pressure[m] / 1e3, ls=ls, color=c)
                axes[2].plot(b.diameter[m] * MM, b.length[m] * MM, ls=ls, color=c)
            dd = np.linspace(b.diameter.min(), min(b.diameter.max(), th.d0 + d_wire), 60)
            dc = np.minimum(dd - d_wire, th.d0)
            axes[0].plot(dd * MM, th.radial_force(dc), ":", color=c, label=f"{name} theory")
            axes[1].plot(dd * MM, th.pressure(dc) / 1e3, ":", color=c)
            axes[2].plot(dd * MM, th.length(dc) * MM, ":", color=c)
        axes[0].set_ylabel("radial force F [N]")
        axes[1].set_ylabel("radial pressure F/(πDL) [kPa]")
        axes[2].set_ylabel("stent length L [mm]")
        for ax in axes:
            ax.set_xlabel("cylinder diameter D [mm]")
            ax.invert_xaxis()
        axes[0].legend(fontsize=5)
        fig.suptitle("Radial-force bench test (solid loading, dashed unloading, dotted helical-spring theory)")
        return save_figure(fig, stem)


def fig_flexural(items: Sequence[Tuple[str, Flexural]], stem) -> List[Path]:
    """Moment vs mean curvature, loading and unloading, with the theory's slope."""
    plt, pal, figure_style, save_figure = _style()
    with figure_style():
        fig, ax = plt.subplots(figsize=(3.5, 2.6))
        for i, (name, f) in enumerate(items):
            c = pal[i % len(pal)]
            for phase, ls in (("loading", "-"), ("unloading", "--")):
                m = f.phase == phase
                ax.plot(f.curvature[m] / MM, f.moment[m] * MM, ls=ls, color=c, label=f"{name} {phase}")
            k = np.linspace(0, f.curvature.max(), 10)
            ax.plot(k / MM, f.theory().bending_rigidity() * k * MM, ":", color=c, label=f"{name} free helices")
        ax.set_xlabel("mean curvature [1/mm]")
        ax.set_ylabel("bending moment [N mm]")
        ax.legend(fontsize=5)
        ax.set_title("Flexural-rigidity bench test")
        return save_figure(fig, stem)


def bench_row(name: str, rf: Optional[Bench], fx: Optional[Flexural],
              deployments: Dict[str, float]) -> dict:
    """One stent's numbers: design, chronic outward force and radial resistive force at
    the chronic diameter (simulation and theory), foreshortening there, flexural
    rigidity, and max flatness and mid-section diameter of each deployment case with this
    stent (`deployments`: case -> phi_max, or -> (phi_max, mid diameter [mm]))."""
    src = rf if rf is not None else fx
    row = {"stent": name}
    if src is not None:
        a = src.attrs
        row.update(n_wires=int(a["n_wires"]), braid_angle_deg=math.degrees(float(a["braid_angle"])),
                   wire_diameter_mm=float(a["wire_diameter"]) * MM)
    if rf is not None:
        a = rf.attrs
        th = rf.theory()
        dch = float(a["chronic_diameter"])
        dc = min(dch - float(a["wire_diameter"]), th.d0)
        row.update(chronic_diameter_mm=dch * MM,
                   chronic_outward_force_N=float(a["chronic_outward_force"]),
                   radial_resistive_force_N=float(a["radial_resistive_force"]),
                   theory_force_N=float(th.radial_force(dc)),
                   length_at_chronic_mm=rf.at("unloading", dch, rf.length) * MM,
                   theory_length_at_chronic_mm=float(th.length(dc)) * MM,
                   radial_max_kinetic_strain_ratio=float(a.get("max_kinetic_strain_ratio", float("nan"))))
    if fx is not None:
        row.update(flexural_rigidity_Nmm2=float(fx.attrs["flexural_rigidity"]) * MM * MM,
                   theory_flexural_rigidity_Nmm2=float(fx.theory().bending_rigidity()) * MM * MM)
    for case, d in sorted(deployments.items()):
        phi, mid = d if isinstance(d, tuple) else (d, None)
        row[f"phi_max[{case}]"] = phi
        if mid is not None:
            row[f"mid_diameter_mm[{case}]"] = mid
    return row


def fig_design(rows: Sequence[dict], stem) -> List[Path]:
    """Bench metrics and deployment flatness per stent (a design study): one panel per
    metric, stents on the x axis labelled by their design."""
    plt, pal, figure_style, save_figure = _style()
    metrics = [("chronic_outward_force_N", "chronic outward force [N]"),
               ("radial_resistive_force_N", "radial resistive force [N]"),
               ("flexural_rigidity_Nmm2", "flexural rigidity [N mm²]")]
    panels = []  # deployment panels: (key prefix, label)
    for prefix, lab in (("phi_max[", "deployment: max flatness φ_max [–]"),
                        ("mid_diameter_mm[", "deployment: mid-section D [mm]")):
        if any(k.startswith(prefix) for r in rows for k in r):
            panels.append((prefix, lab))
    with figure_style():
        n = len(metrics) + len(panels)
        fig, axes = plt.subplots(1, n, figsize=(2.4 * n, 3.0))
        fig.subplots_adjust(wspace=0.65)
        x = np.arange(len(rows))
        labels = [f"{r['stent']}: {r.get('n_wires', '?')} w, {r.get('braid_angle_deg', float('nan')):.0f}°,"
                  f" {r.get('wire_diameter_mm', float('nan')) * 1e3:.0f} µm" for r in rows]
        for ax, (key, lab) in zip(axes, metrics):
            y = [r.get(key, np.nan) for r in rows]
            ax.bar(x, y, color=pal[0])
            ax.set_ylabel(lab)
        for ax, (prefix, lab) in zip(axes[len(metrics):], panels):
            # each stent's deployment cases side by side within its slot
            for i, r in enumerate(rows):
                ks = sorted(k for k in r if k.startswith(prefix))
                w = 0.8 / max(len(ks), 1)
                for j, k in enumerate(ks):
                    xi = i + (j - (len(ks) - 1) / 2) * w
                    v = np.nan if r[k] is None else r[k]
                    ax.bar(xi, v, w, color=pal[(j + 1) % len(pal)])
                    if len(ks) > 1:
                        ax.annotate(k[len(prefix):-1], (xi, v), fontsize=4, ha="center",
                                    xytext=(0, 1), textcoords="offset points")
            ax.set_ylabel(lab)
        for ax in axes:
            ax.set_xticks(x)
            ax.set_xticklabels(labels, fontsize=5, rotation=60, ha="right")
        fig.suptitle("Design study: bench tests and deployment per stent")
        return save_figure(fig, stem)


def write_table(rows: Sequence[dict], json_path, md_path) -> None:
    with open(json_path, "w") as f:
        json.dump(list(rows), f, indent=1, allow_nan=True)
    keys: List[str] = []
    for r in rows:
        keys += [k for k in r if k not in keys]
    with open(md_path, "w") as f:
        f.write("| " + " | ".join(keys) + " |\n|" + "---|" * len(keys) + "\n")
        for r in rows:
            cells = []
            for k in keys:
                v = r.get(k, "")
                cells.append(f"{v:.4g}" if isinstance(v, float) else str(v))
            f.write("| " + " | ".join(cells) + " |\n")
