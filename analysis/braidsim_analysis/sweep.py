"""A sweep = a list of cases, each a curvature and the paths of its result files.

The workflow describes a sweep in JSON (a list, or {"cases": [...]}):

    [{"curvature_per_mm": 0.0,   "post": "results/k0/post.h5",
      "summary": "results/k0/summary.json", "sim": "results/k0/sim.h5", "name": "k0"},
     ...]

Relative paths are resolved against the JSON file's folder.  `name` is optional.
"""
from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import List, Optional, Sequence

from .files import Post, Sim, load_post, load_summary


@dataclass
class Case:
    curvature_per_mm: float   #: arc curvature [1/mm]
    post: Path                #: post.h5 from braid-post
    summary: Optional[Path] = None  #: summary.json from braid-post
    sim: Optional[Path] = None      #: sim.h5 from braid-sim (needed by the 3-D snapshots)
    name: str = ""

    def __post_init__(self):
        self.post = Path(self.post)
        self.summary = Path(self.summary) if self.summary else None
        self.sim = Path(self.sim) if self.sim else None
        if not self.name:
            self.name = f"k{self.curvature_per_mm:g}"
        self._post: Optional[Post] = None

    @property
    def label(self) -> str:
        """Legend text, e.g. "κ = 0.025 mm⁻¹"."""
        return f"κ = {self.curvature_per_mm:g} mm⁻¹"

    def load_post(self) -> Post:
        if self._post is None:
            self._post = load_post(self.post)
        return self._post

    def load_summary(self) -> dict:
        if self.summary is None:
            raise ValueError(f"case {self.name}: no summary.json given")
        return load_summary(self.summary)

    def load_sim(self) -> Sim:
        if self.sim is None:
            raise ValueError(f"case {self.name}: no sim.h5 given (needed for 3-D snapshots)")
        return Sim(self.sim)


def load_sweep(path) -> List[Case]:
    """Read a sweep description (JSON, above); cases sorted by curvature."""
    path = Path(path)
    with open(path) as fh:
        d = json.load(fh)
    items = d["cases"] if isinstance(d, dict) else d
    base = path.parent
    cases = []
    for i, c in enumerate(items):
        if "curvature_per_mm" not in c or "post" not in c:
            raise ValueError(f"{path}: case {i} needs 'curvature_per_mm' and 'post'")
        res = lambda p: None if p is None else (Path(p) if Path(p).is_absolute() else base / p)
        cases.append(Case(float(c["curvature_per_mm"]), res(c["post"]), res(c.get("summary")),
                          res(c.get("sim")), c.get("name", "")))
    return sorted(cases, key=lambda c: c.curvature_per_mm)


def as_cases(items) -> List[Case]:
    """Cases from Case objects or dicts with the JSON keys (curvature_per_mm, post,
    summary, sim, name), sorted by curvature."""
    out = [c if isinstance(c, Case) else Case(float(c["curvature_per_mm"]), c["post"], c.get("summary"),
                                               c.get("sim"), c.get("name", "")) for c in items]
    return sorted(out, key=lambda c: c.curvature_per_mm)


def representative_cases(cases: Sequence[Case]) -> List[Case]:
    """κ = 0 (the smallest curvature), a low one (the smallest non-zero) and the highest
    curvature, without repeats: the three cases of figures 4-6 (SPEC.md)."""
    cs = sorted(cases, key=lambda c: c.curvature_per_mm)
    if not cs:
        return []
    picks = [cs[0]]
    low = [c for c in cs[1:] if c.curvature_per_mm > cs[0].curvature_per_mm]
    if low:
        picks.append(low[0])
    if cs[-1] not in picks:
        picks.append(cs[-1])
    return picks


def straight_case(cases: Sequence[Case]) -> Case:
    """The case of smallest |κ| (the straight artery of figure 1)."""
    return min(cases, key=lambda c: abs(c.curvature_per_mm))
