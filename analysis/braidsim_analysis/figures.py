"""The six figures of a curvature sweep (SPEC.md "Figures"), one function each.

Each function takes the case(s), writes `<stem>.pdf` and `<stem>.png` and returns the
paths.  `sweep_figures(cases, outdir)` draws all six (figure 6 for each of the three
representative cases) and is what the workflow calls.

    1 fig_diameter_along_s           diameter vs s at 0/50/75/100 %, straight artery
    2 fig_flatness_along_s           φ vs s after deployment, every curvature
    3 fig_elastic_energy_vs_deployment  stretch+bend+twist vs deployment %, every curvature
    4 fig_energy_components_vs_deployment  stretch/bend/twist, κ = 0, low, highest
    5 fig_energy_density_along_s     bending/torsion energy per mm along s, 0/75/100 %
    6 fig_snapshots_3d               wires coloured by bending / torsion energy, 0/50/75/100 %

Units on the axes: s and diameters in mm, energies in mJ, densities in µJ/mm; element
colours in the snapshots are energy per rest length [µJ/mm] (axes hidden, with a
scale bar).  Missing frames (e.g. no
75 % frame) are left out of a plot and named in a text note, never interpolated.
"""
from __future__ import annotations

from pathlib import Path
from typing import List, Sequence

import numpy as np

from .style import LINESTYLES, WIDTH_1COL, WIDTH_2COL, colors, figure_style, save_figure
from .sweep import Case, as_cases, representative_cases, straight_case

import matplotlib.pyplot as plt  # noqa: E402  (Agg selected in .style)
from matplotlib.colors import Normalize  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Line3DCollection  # noqa: E402

MM = 1e3      # m -> mm
MJ = 1e3      # J -> mJ


def _note_missing(ax, missing: List[str]) -> None:
    if missing:
        ax.text(0.02, 0.02, "no frame at " + ", ".join(missing), transform=ax.transAxes,
                fontsize=6, color="0.4", va="bottom")


def fig_diameter_along_s(case: Case, stem, deployments=(0, 50, 75, 100)) -> List[Path]:
    """Figure 1: stent diameter a + b along s at the given deployment %."""
    post = case.load_post()
    with figure_style():
        fig, ax = plt.subplots(figsize=(WIDTH_1COL, 2.4))
        missing = []
        for i, d in enumerate(deployments):
            f = post.frame_at(d)
            if f is None:
                missing.append(f"{d:g} %")
                continue
            ax.plot(post.station_s * MM, f.station_diameter * MM, color=colors()[i % 10],
                    ls=LINESTYLES[i % len(LINESTYLES)], label=f"{d:g} %")
        ax.plot(post.station_s * MM, post.lumen_diameter * MM, color="0.5", lw=0.8, ls=":",
                label="lumen")
        _note_missing(ax, missing)
        ax.set_xlabel("centerline coordinate s [mm]")
        ax.set_ylabel("stent diameter a + b [mm]")
        ax.set_title(f"Diameter during deployment, {case.label}")
        ax.legend(title="deployment", ncol=2)
        return save_figure(fig, stem)


def fig_flatness_along_s(cases: Sequence[Case], stem) -> List[Path]:
    """Figure 2: flatness ratio φ along s after deployment (final frame), every curvature."""
    with figure_style():
        fig, ax = plt.subplots(figsize=(WIDTH_1COL, 2.4))
        for i, c in enumerate(sorted(cases, key=lambda c: c.curvature_per_mm)):
            post = c.load_post()
            ax.plot(post.station_s * MM, post.final.station_phi, color=colors()[i % 10],
                    ls=LINESTYLES[i % len(LINESTYLES)], label=c.label)
        ax.set_xlabel("centerline coordinate s [mm]")
        ax.set_ylabel("flatness ratio φ = |a − b|/(a + b) [–]")
        ax.set_ylim(bottom=0)
        ax.set_title("Flatness after deployment")
        ax.legend(fontsize=6)
        return save_figure(fig, stem)


def fig_elastic_energy_vs_deployment(cases: Sequence[Case], stem) -> List[Path]:
    """Figure 3: total elastic energy (stretch + bend + twist) vs deployment %."""
    with figure_style():
        fig, ax = plt.subplots(figsize=(WIDTH_1COL, 2.4))
        for i, c in enumerate(sorted(cases, key=lambda c: c.curvature_per_mm)):
            d, es, eb, et = c.load_post().elastic_energy_vs_deployment()
            ax.plot(d, (es + eb + et) * MJ, color=colors()[i % 10],
                    ls=LINESTYLES[i % len(LINESTYLES)], label=c.label)
        ax.set_xlabel("deployment [%]")
        ax.set_ylabel("elastic energy [mJ]")
        ax.set_xlim(0, 100)
        ax.set_title("Total elastic energy")
        ax.legend(fontsize=6)
        return save_figure(fig, stem)


def fig_energy_components_vs_deployment(cases: Sequence[Case], stem) -> List[Path]:
    """Figure 4: stretch, bend, twist energy vs deployment % for κ = 0, a low and the
    highest curvature (one panel each, shared y axis)."""
    picks = representative_cases(cases)
    with figure_style():
        fig, axes = plt.subplots(1, len(picks), figsize=(WIDTH_2COL, 2.3), sharey=True, squeeze=False)
        for ax, c in zip(axes[0], picks):
            d, es, eb, et = c.load_post().elastic_energy_vs_deployment()
            for j, (e, name) in enumerate(((es, "stretch"), (eb, "bend"), (et, "twist"))):
                ax.plot(d, e * MJ, color=colors()[j], ls=LINESTYLES[j], label=name)
            ax.set_title(c.label)
            ax.set_xlabel("deployment [%]")
            ax.set_xlim(0, 100)
        axes[0][0].set_ylabel("energy [mJ]")
        axes[0][0].legend()
        return save_figure(fig, stem)


def fig_energy_density_along_s(cases: Sequence[Case], stem, deployments=(0, 75, 100)) -> List[Path]:
    """Figure 5: bending (top) and torsion (bottom) energy per mm along s, at the given
    deployment %, for the three representative cases (columns)."""
    picks = representative_cases(cases)
    with figure_style():
        fig, axes = plt.subplots(2, len(picks), figsize=(WIDTH_2COL, 3.8), sharex=True,
                                 sharey="row", squeeze=False)
        for col, c in enumerate(picks):
            post = c.load_post()
            w_mm = post.bin_width * MM
            missing = []
            for i, d in enumerate(deployments):
                f = post.frame_at(d)
                if f is None:
                    missing.append(f"{d:g} %")
                    continue
                for row, e in enumerate((f.bin_bend, f.bin_twist)):
                    # J per bin -> µJ/mm, drawn as steps over the bins
                    axes[row][col].stairs(e * 1e6 / w_mm, post.bin_edges * MM, baseline=None, color=colors()[i],
                                          ls=LINESTYLES[i], label=f"{d:g} %")
            _note_missing(axes[1][col], missing)
            axes[0][col].set_title(c.label)
            axes[1][col].set_xlabel("centerline coordinate s [mm]")
        axes[0][0].set_ylabel("bending energy [µJ/mm]")
        axes[1][0].set_ylabel("torsion energy [µJ/mm]")
        axes[0][0].legend(title="deployment")
        return save_figure(fig, stem)


def fig_snapshots_3d(case: Case, stem, deployments=(0, 50, 75, 100)) -> List[Path]:
    """Figure 6: 3-D wire snapshots at the given deployment %, coloured by bending
    energy (top row) and torsion energy (bottom row) per rest length [µJ/mm].  One
    colour scale per row (shared by the snapshots) so they compare directly."""
    sim = case.load_sim()
    picks = []
    for d in deployments:
        hits = [fi for fi in sim.frames if abs(fi.deployment - d) <= 0.5]
        if d >= 99.5:
            hits = [fi for fi in hits if fi.label == "final"] or hits
        picks.append(hits[-1] if hits else None)
    data = []
    for fi in picks:
        if fi is None:
            data.append(None)
            continue
        x = sim.position(fi.name) * MM
        e = sim.energies(fi.name)
        seg = x[sim.elements]  # E×2×3
        data.append((seg, e["bend"] / sim.rest_length * 1e6 / MM, e["twist"] / sim.rest_length * 1e6 / MM))
    valid = [d for d in data if d is not None]
    lo = np.min([d[0].reshape(-1, 3).min(0) for d in valid], axis=0) if valid else np.zeros(3)
    hi = np.max([d[0].reshape(-1, 3).max(0) for d in valid], axis=0) if valid else np.ones(3)
    centre, half = 0.5 * (lo + hi), 0.5 * max(float(np.max(hi - lo)), 1e-9)
    with figure_style():
        fig = plt.figure(figsize=(WIDTH_2COL, 4.2))
        for row, (name, k) in enumerate((("bending", 1), ("torsion", 2))):
            vmax = max([float(np.max(d[k])) for d in valid] + [1e-30])
            norm = Normalize(0.0, vmax)
            for col, (d, dep) in enumerate(zip(data, deployments)):
                ax = fig.add_subplot(2, len(deployments), row * len(deployments) + col + 1, projection="3d")
                ax.set_title(f"{dep:g} %" if row == 0 else "")
                if d is None:
                    ax.text2D(0.5, 0.5, "no frame", transform=ax.transAxes, ha="center")
                else:
                    lc = Line3DCollection(d[0], cmap="viridis", norm=norm, linewidths=0.6)
                    lc.set_array(d[k])
                    ax.add_collection3d(lc)
                for setlim, c0 in zip((ax.set_xlim, ax.set_ylim, ax.set_zlim), centre):
                    setlim(c0 - half, c0 + half)
                ax.set_box_aspect((1, 1, 1))
                ax.view_init(elev=15, azim=-60)
                ax.set_proj_type("ortho")  # so the scale bar holds everywhere
                ax.set_axis_off()
                # scale bar along z at the cube's corner (axes are off: less clutter)
                bar = _scale_bar_mm(2 * half)
                x0, y0, z0 = centre - half
                ax.plot([x0, x0], [y0, y0], [z0, z0 + bar], color="k", lw=1.5)
                ax.text(x0, y0, z0 + 0.5 * bar, f" {bar:g} mm", fontsize=6, va="center")
            sm = plt.cm.ScalarMappable(norm=norm, cmap="viridis")
            cax = fig.add_axes([0.92, 0.55 - 0.45 * row, 0.012, 0.33])
            cax.grid(False)
            fig.colorbar(sm, cax=cax, label=f"{name} energy [µJ/mm]")
        fig.suptitle(f"Deployment snapshots, {case.label}")
        fig.subplots_adjust(left=0.02, right=0.9, bottom=0.03, top=0.9, wspace=0.05, hspace=0.1)
        return save_figure(fig, stem, tight=False)


def _scale_bar_mm(extent_mm: float) -> float:
    """A round scale-bar length, about a fifth of the extent [mm]."""
    for b in (0.5, 1, 2, 5, 10, 20, 50):
        if b >= 0.2 * extent_mm:
            return b
    return 100.0


def sweep_figures(cases: Sequence[Case], outdir) -> List[Path]:
    """All six figures of a sweep into `outdir`: fig1_diameter, fig2_flatness,
    fig3_elastic_energy, fig4_energy_components, fig5_energy_density and
    fig6_snapshots_<case name> for each representative case that has a sim file.
    `cases`: Case objects or dicts with the sweep-JSON keys."""
    cases = as_cases(cases)
    outdir = Path(outdir)
    out = []
    out += fig_diameter_along_s(straight_case(cases), outdir / "fig1_diameter")
    out += fig_flatness_along_s(cases, outdir / "fig2_flatness")
    out += fig_elastic_energy_vs_deployment(cases, outdir / "fig3_elastic_energy")
    out += fig_energy_components_vs_deployment(cases, outdir / "fig4_energy_components")
    out += fig_energy_density_along_s(cases, outdir / "fig5_energy_density")
    for c in representative_cases(cases):
        if c.sim is not None:
            out += fig_snapshots_3d(c, outdir / f"fig6_snapshots_{c.name}")
    return out
