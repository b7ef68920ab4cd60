"""Tiny synthetic braidsim results with known answers, for tests and demos.

`write_case(dir, curvature_per_mm)` writes an artery file and a simulation file that
follow docs/formats.md exactly: a straight–arc–straight centerline (arc 22 mm, arc
midpoint at the origin, bending towards +x) and a 12-wire braid (6 + 6 hands) whose
wires lie on an elliptic tube around the centerline:

    x(u, θ) = c(u) + a(u) cos θ n(u) + b(u) sin θ e_y,   θ = θ_w ± u / R_open

with u the centerline coordinate.  Frames at 0/25/50/75 % ("deploy_NNN") and 100 %
("final"): the catheter releases the braid from the distal end, so the tube radius
goes from 0.35 mm (crimped) to 2 mm (open) behind a front that moves proximally; the
open ends are 15 % narrower (a fish-mouth), and the open tube is flattened by
φ = 2 κ[1/mm] exp(−(u/4 mm)²) (so a and b, hence φ, are known at every s).
Element energies are smooth functions of the local radius.

`run_braid_post(...)` runs the braid-post executable (found through $BRAIDSIM_BIN_DIR,
else <repo>/build/bin) on such a case.
"""
from __future__ import annotations

import os
import shutil
import subprocess
from pathlib import Path
from typing import Dict, Optional

import h5py
import numpy as np

ARC = 22e-3          #: arc length [m]
LEG = 15e-3          #: straight leg on either side [m]
R_LUMEN = 2e-3       #: lumen radius [m]
R_OPEN, R_CRIMP = 2e-3, 0.35e-3  #: tube radius open / crimped [m]
STENT = 12e-3        #: stent length along s [m]
WIRES = 12
DU = 0.125e-3        #: node spacing along s [m]
EI, GJ = 2.827e-8, 2.463e-8
FRAMES = [("deploy_000", 0.0), ("deploy_025", 25.0), ("deploy_050", 50.0),
          ("deploy_075", 75.0), ("final", 100.0)]


def _s(text: str) -> np.bytes_:
    """A fixed-length ASCII string attribute.  h5py's default (variable-length UTF-8)
    is not read by braidsim's C++ H5Reader::attr_string (HDF5 1.10 will not convert
    the character set)."""
    return np.bytes_(text.encode("ascii"))


def centerline(s, kappa):
    """Points, unit tangents and in-plane normals at coordinates s [m] (arrays)."""
    s = np.asarray(s, dtype=float)
    h = ARC / 2
    sc = np.clip(s, -h, h)
    al = kappa * sc
    if kappa == 0:
        p = np.stack([0 * sc, 0 * sc, sc], -1)
    else:
        p = np.stack([2 * np.sin(al / 2) ** 2 / kappa, 0 * sc, np.sin(al) / kappa], -1)
    t = np.stack([np.sin(al), 0 * al, np.cos(al)], -1)
    n = np.stack([np.cos(al), 0 * al, -np.sin(al)], -1)
    p = p + (s - sc)[..., None] * t
    return p, t, n


def shape(u, deployment, kappa_per_mm):
    """Semi-axes (a, b) [m] of the tube at coordinate u for a deployment %."""
    u = np.asarray(u, dtype=float)
    lo, hi = -STENT / 2, STENT / 2
    front = hi - deployment / 100.0 * STENT
    open_frac = 1.0 / (1.0 + np.exp(-(u - front) / 0.4e-3))
    end = np.minimum(u - lo, hi - u)
    r_open = R_OPEN * (1 - 0.15 * np.exp(-end / 1e-3))
    r = R_CRIMP + (r_open - R_CRIMP) * open_frac
    phi = 2 * kappa_per_mm * np.exp(-(u / 4e-3) ** 2) * open_frac
    return r * (1 + phi), r * (1 - phi)


def _write_artery(path: Path, kappa: float) -> None:
    s = np.linspace(-ARC / 2 - LEG, ARC / 2 + LEG, 209)
    p, t, _ = centerline(s, kappa)
    with h5py.File(path, "w") as f:
        f.attrs["braidsim_kind"] = _s("artery")
        f.attrs["braidsim_format"] = np.int64(1)
        f["centerline/position"] = p
        f["centerline/s"] = s
        f["centerline/tangent"] = t
        f["centerline/radius"] = np.full(len(s), R_LUMEN)
        f.attrs["kind"] = _s("straight-arc-straight")
        f.attrs["curvature"] = kappa
        f.attrs["arc_length"] = ARC
        f.attrs["diameter"] = 2 * R_LUMEN
        f.attrs["surface_mesh"] = _s("")
        f.attrs["source_config"] = _s("synthetic")


def write_case(outdir, curvature_per_mm: float, with_history: bool = True) -> Dict[str, Path]:
    """Write artery.h5 and sim.h5 into `outdir`; returns their paths."""
    outdir = Path(outdir)
    outdir.mkdir(parents=True, exist_ok=True)
    kappa = curvature_per_mm * 1e3
    art, simp = outdir / "artery.h5", outdir / "sim.h5"
    _write_artery(art, kappa)
    n = int(round(STENT / DU)) + 1
    u = -STENT / 2 + DU * np.arange(n)
    c, t, nrm = centerline(u, kappa)
    ey = np.array([0.0, 1.0, 0.0])
    N, E = WIRES * n, WIRES * (n - 1)
    node_wire = np.repeat(np.arange(WIRES), n)
    elements = np.array([[w * n + i, w * n + i + 1] for w in range(WIRES) for i in range(n - 1)], dtype=np.int64)
    rest = np.full(E, DU * np.sqrt(2.0))
    totals = []
    with h5py.File(simp, "w") as f:
        f.attrs["braidsim_kind"] = _s("simulation")
        f.attrs["braidsim_format"] = np.int64(1)
        f["topology/elements"] = elements
        f["topology/element_wire"] = np.repeat(np.arange(WIRES), n - 1).astype(np.int64)
        f["topology/node_wire"] = node_wire.astype(np.int64)
        f["topology/rest_length"] = rest
        for k, (label, dep) in enumerate(FRAMES):
            a, b = shape(u, dep, curvature_per_mm)
            pos = np.empty((N, 3))
            for w in range(WIRES):
                hand = 1 if w < WIRES // 2 else -1
                th = 2 * np.pi * (w % (WIRES // 2)) / (WIRES // 2) + (0.3 if hand < 0 else 0) + hand * u / R_OPEN
                pos[w * n:(w + 1) * n] = (c + (a * np.cos(th))[:, None] * nrm + (b * np.sin(th))[:, None] * ey)
            r_el = 0.5 * (a + b)
            r_el = 0.5 * (r_el[:-1] + r_el[1:])
            ph = (a - b) / (a + b)
            ph = 0.5 * (ph[:-1] + ph[1:])
            bend = np.tile(0.5 * EI * (0.5 / r_el) ** 2 * rest[0], WIRES)
            twist = np.tile(0.5 * GJ * (0.5 / r_el) ** 2 * rest[0] * (0.2 + 5 * ph), WIRES)
            stretch = 1e-3 * bend
            g = f.create_group(f"frames/{k:06d}")
            g["position"] = pos
            g["triad"] = np.tile(np.eye(3), (N, 1, 1))
            g["energy_stretch"] = stretch
            g["energy_bend"] = bend
            g["energy_twist"] = twist
            g.attrs["time"] = 0.1 + 0.01 * dep
            g.attrs["deployment"] = dep
            g.attrs["step"] = np.int64(1000 * (k + 1))
            g.attrs["label"] = _s(label)
            totals.append((dep, stretch.sum(), bend.sum(), twist.sum()))
        if with_history:
            d = np.linspace(0, 100, 21)
            tot = np.array(totals)
            cols = {"deployment": np.concatenate([[-1.0], d]),
                    "time": np.concatenate([[0.0], 0.1 + 0.01 * d])}
            for j, name in enumerate(("stretch", "bend", "twist"), start=1):
                cols[name] = np.concatenate([[0.0], np.interp(d, tot[:, 0], tot[:, j])])
            cols["kinetic"] = 1e-3 * cols["bend"]
            cols["contact"] = 0 * cols["bend"]
            cols["phase"] = np.concatenate([[0.0], np.full(len(d), 2.0)])
            cols["steps"] = np.arange(len(d) + 1, dtype=float) * 250
            for k, v in cols.items():
                f[f"history/{k}"] = v
        f.attrs["scene"] = _s("synthetic")
        f.attrs["artery_file"] = _s("artery.h5")
        f.attrs["wall_time"] = 12.5
        f.attrs["steps"] = np.int64(5000)
        f.attrs["max_kinetic_strain_ratio"] = 1e-3
        f.attrs["version"] = _s("synthetic")
    return {"artery": art, "sim": simp}


def find_braid_post() -> Optional[Path]:
    """The braid-post executable: $BRAIDSIM_BIN_DIR/braid-post, <repo>/build/bin/braid-post
    or braid-post on PATH; None if there is none."""
    cands = []
    if os.environ.get("BRAIDSIM_BIN_DIR"):
        cands.append(Path(os.environ["BRAIDSIM_BIN_DIR"]) / "braid-post")
    cands.append(Path(__file__).resolve().parents[2] / "build" / "bin" / "braid-post")
    for c in cands:
        if c.is_file() and os.access(c, os.X_OK):
            return c
    w = shutil.which("braid-post")
    return Path(w) if w else None


def run_braid_post(case: Dict[str, Path], outdir=None, exe=None) -> Dict[str, Path]:
    """Run braid-post on a written case; adds post, summary and tables to the dict."""
    exe = exe or find_braid_post()
    if exe is None:
        raise FileNotFoundError("braid-post not found (build it, or set BRAIDSIM_BIN_DIR)")
    outdir = Path(outdir or case["sim"].parent)
    out = dict(case, post=outdir / "post.h5", summary=outdir / "summary.json", tables=outdir / "tables")
    subprocess.run([str(exe), str(case["sim"]), str(case["artery"]), "-o", str(out["post"]),
                    "--summary", str(out["summary"]), "--csv-dir", str(out["tables"]), "-q"],
                   check=True, capture_output=True, text=True)
    return out


def bench_scene_kind(scene_path) -> str:
    """'radial-force' or 'flexural-rigidity' when the scene YAML at scene_path is a bench
    test, else '' (for the workflow tests' stand-in braid-sim, which must answer a bench
    scene with a bench file)."""
    import yaml

    with open(scene_path) as f:
        kind = (yaml.safe_load(f) or {}).get("scene", "")
    return kind if kind in ("radial-force", "flexural-rigidity") else ""


def write_bench(path, scene_kind: str, n_wires: int = 12, braid_angle_deg: float = 45.0) -> Path:
    """A bench-test file (kind "bench") whose curves are the helical-spring theory of the
    given stent (paper stent dimensions): for the workflow tests of the bench rules and
    figures, never for results.  scene_kind: 'radial-force' or 'flexural-rigidity'."""
    from .bench import BraidTheory

    od, length, wd, E, G = 5e-3, 22.7e-3, 4e-5, 225e9, 98e9
    beta = np.radians(braid_angle_deg)
    th = BraidTheory.for_wire(n_wires, od, length, beta, wd, E, G)
    attrs = dict(n_wires=np.int64(n_wires), stent_outer_diameter=od, stent_length=length, braid_angle=beta,
                 wire_diameter=wd, youngs_modulus=E, shear_modulus=G, mass_scaling=100.0, steps=np.int64(1000),
                 wall_time=1.0, scene_kind=_s(scene_kind), version=_s("synthetic"), braidsim_format=np.int64(1),
                 braidsim_kind=_s("bench"))
    m = 21
    with h5py.File(path, "w") as f:
        if scene_kind == "radial-force":
            d = np.concatenate([np.linspace(5.2e-3, 3e-3, m), np.linspace(3e-3, 5.2e-3, m)])
            dc = np.minimum(d - wd, th.d0)
            force = th.radial_force(dc) * np.concatenate([np.full(m, 1.2), np.full(m, 0.8)])
            cols = dict(time=np.linspace(0, 0.2, 2 * m), diameter=d, radial_force=force,
                        pressure=force / (np.pi * d * th.length(dc)), length=th.length(dc),
                        foreshortening=1 - th.length(dc) / length, mean_diameter=dc,
                        contact_length=np.full(2 * m, 1e-2), kinetic=np.full(2 * m, 1e-9),
                        strain=th.energy(dc) + 1e-8, friction_dissipated=np.linspace(0, 1e-6, 2 * m),
                        damping_dissipated=np.zeros(2 * m), external_work=np.zeros(2 * m))
            for k, v in cols.items():
                f[k] = v
            f["contacts"] = np.full(2 * m, 10, dtype=np.int64)
            attrs.update(settled_length=length, settled_mean_diameter=th.d0, chronic_diameter=4e-3,
                         chronic_outward_force=float(np.interp(4e-3, d[m:], force[m:])),
                         chronic_outward_pressure=1.0, radial_resistive_force=float(np.interp(4e-3, d[:m][::-1], force[:m][::-1])),
                         radial_resistive_pressure=1.0, max_kinetic_strain_ratio=0.01)
        elif scene_kind == "flexural-rigidity":
            k = np.concatenate([np.linspace(0, 15.0, m), np.linspace(15.0, 0, m)])  # [1/m]
            ei = th.bending_rigidity()
            f["curvature"] = k
            f["moment"] = ei * k * np.concatenate([np.full(m, 1.1), np.full(m, 0.9)])
            f["end_angle"] = k * length / 2
            f["time"] = np.linspace(0, 0.06, 2 * m)
            f["kinetic"] = np.full(2 * m, 1e-10)
            f["strain"] = 0.5 * ei * k ** 2 * length + 1e-9
            attrs.update(flexural_rigidity=1.1 * ei, flexural_rigidity_secant=1.1 * ei, clamp_distance=length)
        else:
            raise ValueError(f"write_bench: unknown scene kind {scene_kind!r}")
        f["phase"] = np.array([_s("loading")] * m + [_s("unloading")] * m)
        for key, v in attrs.items():
            f.attrs[key] = v
    return Path(path)
