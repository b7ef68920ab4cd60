"""Bench tests of a braided stent: the closed-form helical-spring theory and the reader of
the `braid-sim` radial-force output (kind "bench").  Derivation: docs/bench_tests.md.

Theory (Jedwab & Clerc 1993; Wang & Ravi-Chandar 2004), assumptions: every wire is a
helix that keeps its length and number of turns, no wire-wire interaction, no friction,
free ends (zero axial force), linear elastic Kirchhoff wire whose material frame follows
the helix.  beta = angle between wire and stent axis, D = wire-centre diameter.

    sin(beta) = D / D0 sin(beta0)               (constant wire length and turns)
    L = L0 cos(beta) / cos(beta0)               (foreshortening)
    F = -2 dU/dD                                 (total radial force, virtual work)
      = 2 N l (4 sin^3 beta0 / D0^3) [EI (sin beta0 - sin beta) + GJ (cos beta - cos beta0) tan beta]
    p = F / (pi D L)

All SI.
"""
from __future__ import annotations

from dataclasses import dataclass

import h5py
import numpy as np


@dataclass
class BraidTheory:
    n_wires: int
    d0: float          # wire-centre diameter of the stress-free braid [m]
    l0: float          # stress-free length [m]
    beta0: float       # stress-free braid angle [rad]
    ei: float          # bending stiffness [N m^2]
    gj: float          # torsional stiffness [N m^2]

    @classmethod
    def for_wire(cls, n_wires, outer_diameter, length, beta0, wire_diameter, E, G):
        i = np.pi * wire_diameter ** 4 / 64
        return cls(n_wires, outer_diameter - wire_diameter, length, beta0, E * i, G * 2 * i)

    @property
    def wire_length(self) -> float:
        return self.l0 / np.cos(self.beta0)

    def beta(self, d):
        return np.arcsin(np.clip(np.asarray(d) / self.d0 * np.sin(self.beta0), -1, 1))

    def length(self, d):
        """Stent length at wire-centre diameter d [m]."""
        return self.l0 * np.cos(self.beta(d)) / np.cos(self.beta0)

    def radial_force(self, d):
        """Total radial force [N] at wire-centre diameter d [m] (> 0 below d0)."""
        b, b0 = self.beta(d), self.beta0
        c = 2 * self.n_wires * self.wire_length * 4 * np.sin(b0) ** 3 / self.d0 ** 3
        return c * (self.ei * (np.sin(b0) - np.sin(b)) + self.gj * (np.cos(b) - np.cos(b0)) * np.tan(b))

    def pressure(self, d):
        """Radial pressure [Pa] = F / (pi d L)."""
        return self.radial_force(d) / (np.pi * np.asarray(d) * self.length(d))

    def bending_rigidity(self) -> float:
        """Flexural rigidity [N m^2] of N independent helical wires (lower bound,
        docs/bench_tests.md section 5): 2 N cos b / (sin^2 b / GJ + (1 + cos^2 b) / EI)."""
        b = self.beta0
        return 2 * self.n_wires * np.cos(b) / (np.sin(b) ** 2 / self.gj + (1 + np.cos(b) ** 2) / self.ei)

    def energy(self, d):
        """Strain energy of the braid [J] at wire-centre diameter d (for checks)."""
        b, b0 = self.beta(d), self.beta0
        k = 2 * np.sin(b0) / self.d0
        return 0.5 * self.n_wires * self.wire_length * k ** 2 * (
            self.ei * (np.sin(b) - np.sin(b0)) ** 2 + self.gj * (np.cos(b) - np.cos(b0)) ** 2)


def theory_from_attrs(a: dict) -> BraidTheory:
    """The helical-spring theory of the stent a bench file describes (its attributes)."""
    return BraidTheory.for_wire(int(a["n_wires"]), a["stent_outer_diameter"], a["stent_length"],
                                a["braid_angle"], a["wire_diameter"], a["youngs_modulus"], a["shear_modulus"])


@dataclass
class Bench:
    """A radial-force result: per-sample arrays (loading, then unloading) and attributes."""
    phase: np.ndarray
    diameter: np.ndarray
    radial_force: np.ndarray
    pressure: np.ndarray
    length: np.ndarray
    mean_diameter: np.ndarray
    kinetic: np.ndarray
    strain: np.ndarray
    attrs: dict

    def theory(self) -> BraidTheory:
        return theory_from_attrs(self.attrs)

    def at(self, phase: str, d: float, values: np.ndarray) -> float:
        """Linear interpolation of `values` at cylinder diameter d over one phase."""
        m = self.phase == phase
        x, y = self.diameter[m], values[m]
        order = np.argsort(x)
        return float(np.interp(d, x[order], y[order]))


@dataclass
class Flexural:
    """A flexural-rigidity result: end angle, mean curvature and moment per sample."""
    phase: np.ndarray
    curvature: np.ndarray
    moment: np.ndarray
    kinetic: np.ndarray
    strain: np.ndarray
    attrs: dict

    def theory(self) -> BraidTheory:
        return theory_from_attrs(self.attrs)


def _text(v):
    return v.decode() if isinstance(v, bytes) else v


def _read(path):
    """Open a braidsim bench file (kind "bench"); ValueError for any other kind."""
    f = h5py.File(path, "r")
    kind = _text(f.attrs.get("braidsim_kind"))
    if kind != "bench":
        f.close()
        raise ValueError(f"{path}: is a braidsim {kind!r} file, expected a 'bench' file")
    return f


def _contents(f):
    """The per-sample phases, the root attributes (strings decoded) and a float reader."""
    phase = np.array([_text(p) for p in f["phase"][()]])
    attrs = {k: _text(v) for k, v in f.attrs.items()}
    return phase, attrs, lambda k: np.asarray(f[k][()], dtype=float)


def bench_kind(path) -> str:
    """'radial-force' or 'flexural-rigidity' (the scene_kind attribute of a bench file)."""
    with _read(path) as f:
        return str(_text(f.attrs.get("scene_kind", "")))


def load_bench(path) -> Bench:
    with _read(path) as f:
        ph, attrs, g = _contents(f)
        return Bench(ph, g("diameter"), g("radial_force"), g("pressure"), g("length"), g("mean_diameter"),
                     g("kinetic"), g("strain"), attrs)


def load_flexural(path) -> Flexural:
    with _read(path) as f:
        ph, attrs, g = _contents(f)
        if attrs.get("scene_kind") != "flexural-rigidity":
            raise ValueError(f"{path}: scene_kind {attrs.get('scene_kind')!r}, expected 'flexural-rigidity'")
        return Flexural(ph, g("curvature"), g("moment"), g("kinetic"), g("strain"), attrs)
