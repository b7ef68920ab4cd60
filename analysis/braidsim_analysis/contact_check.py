"""Wire-wire contact check of a simulation: interpenetration and crossing order per frame.

A braid can only re-expand the way it was built if its wires never passed through each
other.  For every frame of a braid-sim output this module reports

- ``close_pairs_*``  element pairs (different wires, or elements of one wire more than
  two apart) whose centre lines are closer than 0.9 / 0.5 / 0.1 wire diameters (contact
  is at 1.0; a healthy run stays near it: the penalty allows a few per cent);
- ``min_gap``        the smallest such distance, in wire diameters;
- ``flips``          crossings whose over/under order differs from the first frame.  The
  order of a crossing of elements a (wire 1) and b (wire 2) is the sign of
  (c_a - c_b) . (t_a x t_b), with c the closest points and t the element directions,
  evaluated at the closest pair of elements within ``window`` elements of the crossing's
  elements on either wire (crossings slide along the wires as the braid deforms).  The
  sign cannot change without the wires touching through each other or turning parallel,
  so a flip means a pass-through or a crossing that slid out of the window;
- ``parallel``       crossings whose two wires are now within asin(0.05) = 3° of parallel (order
  undefined: not counted as flips), as where a flattened braid's layers lie on each other;
- ``contacts_proximal`` / ``contacts_distal``  element pairs in contact (centre lines closer
  than one wire diameter) with both elements within ``end_mm`` of arc length of the
  stent's proximal / distal end, and ``same_hand_*`` those of them whose two wires have
  the same hand (a wire touching itself counts too).  Wires of one hand run parallel in a
  braid and meet only where its ends are bunched: a count that stays high after the end
  left the catheter is a jammed end (docs/performance.md section 17).  Proximal is the end at negative stent z, where
  braid-sim places the stent's proximal end (docs/formats.md: s < 0 is proximal).  The
  columns need the stent file's wire hands and node positions; without them they are -1.

Inputs are the stent file of braid-geometry (elements, crossings, wire diameter) and the
simulation file of braid-sim (frames/*/position); docs/formats.md.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import List, Optional, Sequence, Tuple

import numpy as np

THRESHOLDS = (0.9, 0.5, 0.1)


def segment_closest(p1, q1, p2, q2) -> Tuple[np.ndarray, np.ndarray]:
    """Closest points of segment pairs [p1, q1] and [p2, q2] (arrays (..., 3))."""
    d1, d2, r = q1 - p1, q2 - p2, p1 - p2
    a = np.einsum("...i,...i", d1, d1)
    e = np.einsum("...i,...i", d2, d2)
    b = np.einsum("...i,...i", d1, d2)
    c = np.einsum("...i,...i", d1, r)
    f = np.einsum("...i,...i", d2, r)
    den = a * e - b * b
    with np.errstate(divide="ignore", invalid="ignore"):
        s = np.where(den > 1e-14 * a * e, np.clip((b * f - c * e) / den, 0.0, 1.0), 0.0)
        t = (b * s + f) / e
        s = np.where(t < 0, np.clip(-c / a, 0.0, 1.0), np.where(t > 1, np.clip((b - c) / a, 0.0, 1.0), s))
    t = np.clip((b * s + f) / e, 0.0, 1.0)
    return p1 + d1 * s[..., None], p2 + d2 * t[..., None]


@dataclass
class Braid:
    nodes: np.ndarray      # (E, 2) node indices of every element
    wire: np.ndarray       # (E,) wire of every element
    crossings: np.ndarray  # (C, 2) element pairs of the crossings
    diameter: float        # wire diameter [m]
    hand: Optional[np.ndarray] = None      # (W,) hand (+1 / -1) of every wire
    proximal: Optional[np.ndarray] = None  # (E,) bool: element near the proximal end
    distal: Optional[np.ndarray] = None    # (E,) bool: element near the distal end


def end_masks(nodes: np.ndarray, wire: np.ndarray, z: np.ndarray, rest_length: np.ndarray,
              end_len: float) -> Tuple[np.ndarray, np.ndarray]:
    """Elements whose arc-length distance from their wire's low-z end (proximal) or high-z
    end (distal) is below end_len.  An element is "near" an end if any part of it is.
    Elements of a wire are taken in index order (braid-geometry writes them so)."""
    low = np.zeros(len(nodes), bool)
    high = np.zeros(len(nodes), bool)
    for w in np.unique(wire):
        ids = np.nonzero(wire == w)[0]
        start = np.concatenate([[0.0], np.cumsum(rest_length[ids])[:-1]])
        to_end = start[-1] + rest_length[ids[-1]] - start - rest_length[ids]
        near_first, near_last = start < end_len, to_end < end_len
        if z[nodes[ids[0], 0]] <= z[nodes[ids[-1], 1]]:
            low[ids], high[ids] = near_first, near_last
        else:
            low[ids], high[ids] = near_last, near_first
    return low, high


def crossing_order(x: np.ndarray, braid: Braid, window: int = 4,
                   min_sin: float = 0.05) -> Tuple[np.ndarray, np.ndarray]:
    """Over/under sign (+1/-1; 0 where the two wires are within asin(min_sin) of
    parallel) and centre-line distance of every crossing at positions x."""
    E = len(braid.nodes)
    offs = np.arange(-window, window + 1)
    signs = np.zeros(len(braid.crossings))
    dists = np.full(len(braid.crossings), np.inf)
    for k, (ea, eb) in enumerate(braid.crossings):
        ca = ea + offs
        cb = eb + offs
        ca = ca[(ca >= 0) & (ca < E)]
        cb = cb[(cb >= 0) & (cb < E)]
        ca = ca[braid.wire[ca] == braid.wire[ea]]
        cb = cb[braid.wire[cb] == braid.wire[eb]]
        A, B = np.meshgrid(ca, cb, indexing="ij")
        A, B = A.ravel(), B.ravel()
        pa, qa = x[braid.nodes[A, 0]], x[braid.nodes[A, 1]]
        pb, qb = x[braid.nodes[B, 0]], x[braid.nodes[B, 1]]
        c1, c2 = segment_closest(pa, qa, pb, qb)
        d = np.linalg.norm(c1 - c2, axis=1)
        j = int(np.argmin(d))
        ta, tb = qa[j] - pa[j], qb[j] - pb[j]
        n = np.cross(ta, tb)
        sin = np.linalg.norm(n) / (np.linalg.norm(ta) * np.linalg.norm(tb))
        # wires turned (nearly) parallel: the order is undefined there, not flipped
        signs[k] = np.sign(np.dot(c1[j] - c2[j], n)) if sin >= min_sin else 0.0
        dists[k] = d[j]
    return signs, dists


def close_pairs(x: np.ndarray, braid: Braid, block: int = 256) -> np.ndarray:
    """Centre-line distances of all element pairs that could be in contact (different
    wires, or more than two elements apart on one wire) and are within 1.5 diameters."""
    return close_pair_indices(x, braid, block)[2]


def close_pair_indices(x: np.ndarray, braid: Braid, block: int = 256) -> Tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The pairs of close_pairs as element indices I < J and their distances d."""
    P, Q = x[braid.nodes[:, 0]], x[braid.nodes[:, 1]]
    mid = 0.5 * (P + Q)
    half = 0.5 * np.linalg.norm(Q - P, axis=1)
    reach = 1.5 * braid.diameter
    idx = np.arange(len(mid))
    out: List[Tuple[np.ndarray, np.ndarray, np.ndarray]] = []
    for lo in range(0, len(mid), block):
        rows = idx[lo:lo + block]
        dm = np.linalg.norm(mid[rows, None, :] - mid[None, :, :], axis=2)
        ok = dm <= half[rows, None] + half[None, :] + reach
        ok &= rows[:, None] < idx[None, :]
        same = braid.wire[rows, None] == braid.wire[None, :]
        ok &= ~same | (np.abs(rows[:, None] - idx[None, :]) > 2)
        I, J = np.nonzero(ok)
        if len(I) == 0:
            continue
        I = rows[I]
        c1, c2 = segment_closest(P[I], Q[I], P[J], Q[J])
        d = np.linalg.norm(c1 - c2, axis=1)
        keep = d <= reach
        out.append((I[keep], J[keep], d[keep]))
    if not out:
        return np.zeros(0, np.int64), np.zeros(0, np.int64), np.zeros(0)
    return tuple(np.concatenate([o[k] for o in out]) for k in range(3))


def end_contacts(I: np.ndarray, J: np.ndarray, d: np.ndarray, braid: Braid) -> dict:
    """contacts_* and same_hand_* of the module docstring from close_pair_indices."""
    row = {}
    touching = d < braid.diameter
    same = None if braid.hand is None else braid.hand[braid.wire[I]] == braid.hand[braid.wire[J]]
    for name in ("proximal", "distal"):
        mask = getattr(braid, name)
        if mask is None or same is None:
            row[f"contacts_{name}"] = row[f"same_hand_{name}"] = -1
            continue
        at_end = touching & mask[I] & mask[J]
        row[f"contacts_{name}"] = int(np.sum(at_end))
        row[f"same_hand_{name}"] = int(np.sum(at_end & same))
    return row


def frame_row(label: str, x: np.ndarray, braid: Braid, ref_signs: np.ndarray, window: int = 4) -> dict:
    signs, cd = crossing_order(x, braid, window)
    I, J, dist = close_pair_indices(x, braid)
    d = dist / braid.diameter
    row = {
        "frame": label,
        "crossings": int(len(signs)),
        "flips": int(np.sum((signs != ref_signs) & (signs != 0) & (ref_signs != 0))),
        "parallel": int(np.sum(signs == 0)),
        "crossing_gap_min": float(np.min(cd) / braid.diameter) if len(cd) else float("nan"),
        "min_gap": float(np.min(d)) if len(d) else float("nan"),
    }
    for t in THRESHOLDS:
        row[f"close_pairs_{t:g}"] = int(np.sum(d < t))
    row.update(end_contacts(I, J, dist, braid))
    return row, signs


def load_braid(stent_h5, end_mm: float = 1.0) -> Braid:
    """The braid of a braid-geometry stent file; elements within end_mm of either end are
    marked for the end columns (if the file has wire hands, node positions and rest
    lengths)."""
    import h5py
    if not end_mm > 0:
        raise ValueError(f"end_mm must be > 0, got {end_mm}")
    with h5py.File(stent_h5, "r") as f:
        if "crossings/elements" not in f or "elements/nodes" not in f:
            raise ValueError(f"{stent_h5}: not a braid-geometry stent file (needs /elements/nodes and /crossings/elements)")
        braid = Braid(nodes=f["elements/nodes"][()].astype(np.int64), wire=f["elements/wire"][()],
                      crossings=f["crossings/elements"][()].astype(np.int64),
                      diameter=float(f.attrs["wire_diameter"]))
        if all(k in f for k in ("wires/hand", "nodes/position", "elements/rest_length")):
            braid.hand = f["wires/hand"][()]
            braid.proximal, braid.distal = end_masks(braid.nodes, braid.wire, f["nodes/position"][()][:, 2],
                                                     f["elements/rest_length"][()], end_mm * 1e-3)
        return braid


def check(sim_h5, stent_h5, window: int = 4, end_mm: float = 1.0) -> List[dict]:
    """One row per frame of sim_h5 (see the module docstring)."""
    import h5py
    braid = load_braid(stent_h5, end_mm)
    rows: List[dict] = []
    with h5py.File(sim_h5, "r") as f:
        if "frames" not in f or len(f["frames"]) == 0:
            raise ValueError(f"{sim_h5}: no /frames (not a braid-sim output, or an unfinished .part)")
        ref = None
        for name in sorted(f["frames"]):
            g = f["frames"][name]
            x = g["position"][()]
            if x.shape[0] <= int(braid.nodes.max()):
                raise ValueError(f"{sim_h5}: frame {name} has {x.shape[0]} nodes, the stent {stent_h5} needs {braid.nodes.max() + 1}")
            label = g.attrs.get("label", name)
            label = label.decode() if isinstance(label, bytes) else str(label)
            if ref is None:
                ref, _ = crossing_order(x, braid, window)
            row, _ = frame_row(label, x, braid, ref, window)
            rows.append(row)
    return rows


COLUMNS = (("frame", "crossings", "flips", "parallel", "crossing_gap_min", "min_gap")
           + tuple(f"close_pairs_{t:g}" for t in THRESHOLDS)
           + ("contacts_proximal", "same_hand_proximal", "contacts_distal", "same_hand_distal"))


def markdown(rows: Sequence[dict], title: str = "") -> str:
    head = "| " + " | ".join(COLUMNS) + " |"
    sep = "|" + "---|" * len(COLUMNS)
    lines = [f"**{title}**", ""] if title else []
    lines += [head, sep]
    for r in rows:
        cells = [f"{r[c]:.2f}" if isinstance(r[c], float) else str(r[c]) for c in COLUMNS]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"
