"""ParaView export: one VTU per frame (meshio, `line` cells) plus a hand-written .pvd
collection listing the frames with their times.

Not meshio's XDMF TimeSeriesWriter: with meshio 7.0 it writes polyline topology that
ParaView 5.11 rejects, stores the geometry once (no moving nodes) and puts its .h5 in
the current directory (ECOSYSTEM.md).

Per VTU (coordinates in metres, as in the simulation file):
    point data  wire (int32), s [m] (with a post file)
    cell data   wire (int32), energy_stretch, energy_bend, energy_twist [J],
                energy_bend_per_length, energy_twist_per_length [J/m],
                phi [-] (flatness of the station nearest to the element's s; NaN where
                that station had too few crossings), s [m] (element midpoint)
    field data  time [s], deployment [%]

    export_paraview("results/k0.094/sim.h5", "results/k0.094/paraview",
                    post="results/k0.094/post.h5")   # -> .../paraview/frames.pvd
"""
from __future__ import annotations

from pathlib import Path
from typing import Optional
from xml.sax.saxutils import quoteattr

import meshio
import numpy as np

from .files import Sim, load_post


def element_phi(station_s: np.ndarray, station_phi: np.ndarray, element_s: np.ndarray) -> np.ndarray:
    """φ of the station nearest to each element's s (stations equally spaced)."""
    if len(station_s) == 0:
        return np.full(len(element_s), np.nan)
    if len(station_s) == 1:
        return np.full(len(element_s), station_phi[0])
    ds = station_s[1] - station_s[0]
    k = np.clip(np.rint((element_s - station_s[0]) / ds).astype(np.int64), 0, len(station_s) - 1)
    return station_phi[k]


def export_paraview(sim_path, outdir, post: Optional[str] = None, name: str = "frames") -> Path:
    """Write `<outdir>/<name>_<frame>.vtu` for every frame and `<outdir>/<name>.pvd`;
    returns the .pvd path.  `post` (post.h5 of the same run) adds s and φ."""
    sim = Sim(sim_path)
    outdir = Path(outdir)
    outdir.mkdir(parents=True, exist_ok=True)
    pf = None
    if post is not None:
        p = load_post(post)
        pf = {f.name: f for f in p.frames}
        if len(p.topology["node_wire"]) != len(sim.node_wire):
            raise ValueError(f"{post}: node count differs from {sim_path}")
    cells = [("line", sim.elements.astype(np.int64))]
    entries = []
    times = [fi.time for fi in sim.frames]
    monotone = all(b > a for a, b in zip(times, times[1:]))
    for idx, fi in enumerate(sim.frames):
        x = sim.position(fi.name)
        e = sim.energies(fi.name)
        point_data = {"wire": sim.node_wire.astype(np.int32)}
        cell_data = {
            "wire": [sim.element_wire.astype(np.int32)],
            "energy_stretch": [e["stretch"]],
            "energy_bend": [e["bend"]],
            "energy_twist": [e["twist"]],
            "energy_bend_per_length": [e["bend"] / sim.rest_length],
            "energy_twist_per_length": [e["twist"] / sim.rest_length],
        }
        if pf is not None and fi.name in pf:
            f = pf[fi.name]
            point_data["s"] = f.node_s
            cell_data["s"] = [f.element_s]
            cell_data["phi"] = [element_phi(p.station_s, f.station_phi, f.element_s)]
        mesh = meshio.Mesh(x, cells, point_data=point_data, cell_data=cell_data,
                           field_data={"time": np.array([fi.time]),
                                       "deployment": np.array([fi.deployment])})
        fname = f"{name}_{fi.name}.vtu"
        meshio.write(outdir / fname, mesh, file_format="vtu")
        # ParaView needs increasing timesteps; fall back to the frame index otherwise.
        entries.append((fi.time if monotone else float(idx), fname, fi.label, fi.deployment))
    pvd = outdir / f"{name}.pvd"
    lines = ['<?xml version="1.0"?>',
             '<VTKFile type="Collection" version="0.1" byte_order="LittleEndian">',
             "  <Collection>"]
    for t, fname, label, dep in entries:
        lines.append(f'    <DataSet timestep="{t:.12g}" group="" part="0" file={quoteattr(fname)}/>'
                     f"  <!-- {label.replace('--', '- -')}, deployment {dep:g} % -->")
    lines += ["  </Collection>", "</VTKFile>", ""]
    tmp = pvd.with_suffix(".pvd.part")
    tmp.write_text("\n".join(lines))
    tmp.replace(pvd)
    return pvd
