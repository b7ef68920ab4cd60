"""Loaders for braidsim files: post HDF5 (braid-post), summary.json, simulation HDF5.

Layouts: docs/formats.md (simulation, artery) and docs/postprocessing.md (post, summary).
Everything returned is SI (m, J, s) exactly as stored; figures convert to mm/mJ at the
edge.  A file of the wrong kind raises ValueError naming the file.

    post = load_post("results/k0.094/post.h5")
    f = post.final                      # PostFrame after deployment
    f.station_phi                       # #K, NaN where a station had < min_points crossings
    post.frame_at(75.0)                 # frame at 75 % deployment (or None)
"""
from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Dict, List, Optional

import h5py
import numpy as np


def _check_kind(f: h5py.File, kind: str, path) -> None:
    got = f.attrs.get("braidsim_kind")
    if isinstance(got, bytes):
        got = got.decode()
    if got != kind:
        raise ValueError(f"{path}: is a braidsim {got!r} file, expected a {kind!r} file")


def _attr_str(v) -> str:
    return v.decode() if isinstance(v, bytes) else str(v)


@dataclass
class PostFrame:
    """One frame of a post file.  Arrays: #N node_s, #E element_s, #K station_*, #B bin_*."""

    name: str
    label: str
    time: float            #: [s]
    deployment: float      #: [%], -1 outside the deployment phase
    node_s: np.ndarray     #: [m]
    element_s: np.ndarray  #: [m]
    station_a: np.ndarray  #: major semi-axis [m]
    station_b: np.ndarray  #: minor semi-axis [m]
    station_phi: np.ndarray       #: flatness [-]
    station_diameter: np.ndarray  #: a + b [m]
    station_count: np.ndarray     #: crossing points per station
    bin_stretch: np.ndarray  #: energy per bin [J]
    bin_bend: np.ndarray     #: [J]
    bin_twist: np.ndarray    #: [J]
    attrs: Dict[str, object] = field(default_factory=dict)

    @property
    def energy_total(self) -> float:
        """Stretch + bend + twist of the frame [J]."""
        return float(self.attrs["energy_stretch"] + self.attrs["energy_bend"] + self.attrs["energy_twist"])


@dataclass
class Post:
    path: Path
    station_s: np.ndarray   #: #K [m]
    bin_edges: np.ndarray   #: #B+1 [m]
    search_radius: np.ndarray  #: #K [m]
    frames: List[PostFrame]
    history: Dict[str, np.ndarray]
    topology: Dict[str, np.ndarray]
    attrs: Dict[str, object]

    @property
    def bin_width(self) -> float:
        return float(self.attrs["bin_width"])

    @property
    def bin_centers(self) -> np.ndarray:
        return 0.5 * (self.bin_edges[1:] + self.bin_edges[:-1])

    @property
    def final(self) -> PostFrame:
        """The frame labelled "final", else the last frame (as braid-post)."""
        name = self.attrs.get("final_frame")
        for f in self.frames:
            if f.name == name:
                return f
        return self.frames[-1]

    @property
    def lumen_diameter(self) -> np.ndarray:
        """Lumen diameter at the stations [m] (from the search radius)."""
        return 2.0 * self.search_radius / float(self.attrs["search_radius_factor"])

    def frame_at(self, deployment: float, tol: float = 0.5) -> Optional[PostFrame]:
        """The last frame whose deployment is within `tol` % of `deployment`; for 100 %
        the frame labelled "final" is preferred.  None if there is none."""
        hits = [f for f in self.frames if abs(f.deployment - deployment) <= tol]
        if not hits:
            return None
        if deployment >= 100 - tol:
            finals = [f for f in hits if f.label == "final"]
            if finals:
                return finals[-1]
        return hits[-1]

    def elastic_energy_vs_deployment(self):
        """(deployment %, stretch, bend, twist [J]) over the deployment phase: from the
        history when it has the columns, else from the frames."""
        h = self.history
        if all(k in h for k in ("deployment", "stretch", "bend", "twist")) and len(h["deployment"]):
            m = h["deployment"] >= 0
            if m.any():
                return h["deployment"][m], h["stretch"][m], h["bend"][m], h["twist"][m]
        fr = [f for f in self.frames if f.deployment >= 0]
        fr.sort(key=lambda f: (f.deployment, f.time))
        a = lambda k: np.array([f.attrs[k] for f in fr], dtype=float)
        return (np.array([f.deployment for f in fr], dtype=float), a("energy_stretch"),
                a("energy_bend"), a("energy_twist"))


def load_post(path) -> Post:
    """Read a post HDF5 file written by braid-post (all frames; it is small)."""
    path = Path(path)
    with h5py.File(path, "r") as f:
        _check_kind(f, "post", path)
        frames = []
        for name in sorted(f["frames"].keys()):
            g = f["frames"][name]
            at = {k: (_attr_str(v) if isinstance(v, (bytes, str)) else float(v)) for k, v in g.attrs.items()}
            frames.append(PostFrame(
                name=name, label=str(at.get("label", name)), time=float(at["time"]),
                deployment=float(at["deployment"]),
                node_s=g["node_s"][()], element_s=g["element_s"][()],
                station_a=g["station_a"][()], station_b=g["station_b"][()],
                station_phi=g["station_phi"][()], station_diameter=g["station_diameter"][()],
                station_count=g["station_count"][()],
                bin_stretch=g["bin_stretch"][()], bin_bend=g["bin_bend"][()],
                bin_twist=g["bin_twist"][()], attrs=at))
        hist = {k: f["history"][k][()] for k in f["history"].keys()} if "history" in f else {}
        topo = {k: f["topology"][k][()] for k in f["topology"].keys()}
        attrs = {k: (_attr_str(v) if isinstance(v, (bytes, str)) else v) for k, v in f.attrs.items()}
        return Post(path=path, station_s=f["stations/s"][()], bin_edges=f["bins/edges"][()],
                    search_radius=f["stations/search_radius"][()], frames=frames,
                    history=hist, topology=topo, attrs=attrs)


def load_summary(path) -> dict:
    """Read summary.json (keys: docs/postprocessing.md); JSON null stays None."""
    path = Path(path)
    with open(path) as fh:
        d = json.load(fh)
    if d.get("braidsim_kind") != "summary":
        raise ValueError(f"{path}: not a braidsim summary.json (braidsim_kind != 'summary')")
    return d


@dataclass
class SimFrameInfo:
    name: str
    label: str
    time: float        #: [s]
    deployment: float  #: [%]
    step: int


class Sim:
    """Lazy reader of a simulation HDF5 file (docs/formats.md): topology and frame list
    on construction, positions/energies per frame on demand."""

    def __init__(self, path):
        self.path = Path(path)
        with h5py.File(self.path, "r") as f:
            _check_kind(f, "simulation", self.path)
            t = f["topology"]
            self.elements = t["elements"][()].astype(np.int64)      #: E×2
            self.element_wire = t["element_wire"][()].astype(np.int64)
            self.node_wire = t["node_wire"][()].astype(np.int64)
            self.rest_length = t["rest_length"][()]                 #: [m]
            self.frames: List[SimFrameInfo] = []
            for name in sorted(f["frames"].keys()):
                a = f["frames"][name].attrs
                self.frames.append(SimFrameInfo(
                    name=name, label=_attr_str(a.get("label", "frame_" + name)),
                    time=float(a["time"]), deployment=float(a["deployment"]),
                    step=int(a.get("step", 0))))
            self.attrs = {k: (_attr_str(v) if isinstance(v, (bytes, str)) else v) for k, v in f.attrs.items()}

    def position(self, name: str) -> np.ndarray:
        """N×3 node positions of frame `name` [m]."""
        with h5py.File(self.path, "r") as f:
            return f["frames"][name]["position"][()]

    def energies(self, name: str) -> Dict[str, np.ndarray]:
        """Per-element energies {stretch, bend, twist} of frame `name` [J]."""
        with h5py.File(self.path, "r") as f:
            g = f["frames"][name]
            return {k: g["energy_" + k][()] for k in ("stretch", "bend", "twist")}

    def history(self) -> Dict[str, np.ndarray]:
        with h5py.File(self.path, "r") as f:
            return {k: f["history"][k][()] for k in f["history"].keys()} if "history" in f else {}
