"""Contact check: a pass-through is a flip, an overlap is counted, parallel wires are not flips."""
import h5py
import numpy as np
import pytest

from braidsim_analysis.contact_check import Braid, check, close_pairs, crossing_order, segment_closest

D = 0.04e-3      # wire diameter [m]
N_EL = 11        # elements per wire: the crossing at x = 0 lies inside element 5, not on a node


def _two_wires(gap, angle=np.pi / 2):
    """Wire 0 along x, wire 1 in the plane z = gap through the origin at `angle` to it."""
    s = np.linspace(-1e-3, 1e-3, N_EL + 1)
    a = np.stack([s, 0 * s, 0 * s], axis=1)
    b = np.stack([s * np.cos(angle), s * np.sin(angle), 0 * s + gap], axis=1)
    x = np.vstack([a, b])
    nodes = np.array([[i, i + 1] for i in range(N_EL)] + [[N_EL + 1 + i, N_EL + 2 + i] for i in range(N_EL)])
    wire = np.array([0] * N_EL + [1] * N_EL)
    braid = Braid(nodes=nodes, wire=wire, crossings=np.array([[5, N_EL + 5]]), diameter=D)
    return x, braid


def test_segment_closest_matches_brute_force():
    rng = np.random.default_rng(3)
    p1, q1, p2, q2 = (rng.normal(size=(50, 3)) for _ in range(4))
    c1, c2 = segment_closest(p1, q1, p2, q2)
    t = np.linspace(0, 1, 401)
    for k in range(50):
        a = p1[k] + np.outer(t, q1[k] - p1[k])
        b = p2[k] + np.outer(t, q2[k] - p2[k])
        brute = np.min(np.linalg.norm(a[:, None] - b[None], axis=2))
        assert np.linalg.norm(c1[k] - c2[k]) <= brute + 1e-12
        assert np.linalg.norm(c1[k] - c2[k]) >= brute - 1e-2 * np.linalg.norm(q1[k] - p1[k])


def test_order_flip_overlap_and_parallel():
    x0, braid = _two_wires(+D)
    s0, d0 = crossing_order(x0, braid)
    assert s0[0] != 0 and d0[0] == pytest.approx(D, rel=1e-12)
    x1, _ = _two_wires(-0.3 * D)          # wire 1 went through wire 0
    s1, d1 = crossing_order(x1, braid)
    assert s1[0] == -s0[0] and d1[0] == pytest.approx(0.3 * D, rel=1e-12)
    dist = close_pairs(x1, braid) / D
    assert np.sum(dist < 0.5) == 1 and np.sum(dist < 0.1) == 0   # only the crossing pair
    assert len(close_pairs(_two_wires(+3 * D)[0], braid)) == 0     # out of reach
    xp, _ = _two_wires(+D, angle=0.01)    # nearly parallel: order undefined
    assert crossing_order(xp, braid)[0][0] == 0


def test_check_reads_files(tmp_path):
    x0, braid = _two_wires(+D)
    x1, _ = _two_wires(-0.3 * D)
    st, sim = tmp_path / "stent.h5", tmp_path / "sim.h5"
    with h5py.File(st, "w") as f:
        f["elements/nodes"] = braid.nodes
        f["elements/wire"] = braid.wire
        f["crossings/elements"] = braid.crossings
        f.attrs["wire_diameter"] = D
    with h5py.File(sim, "w") as f:
        for i, (x, label) in enumerate([(x0, "initial"), (x1, "final")]):
            g = f.create_group(f"frames/{i:06d}")
            g["position"] = x
            g.attrs["label"] = np.bytes_(label)
    rows = check(sim, st)
    assert [r["frame"] for r in rows] == ["initial", "final"]
    assert rows[0]["flips"] == 0 and rows[1]["flips"] == 1
    assert rows[0]["close_pairs_0.9"] == 0 and rows[1]["close_pairs_0.5"] == 1
    assert rows[1]["min_gap"] == pytest.approx(0.3, rel=1e-9)
    with pytest.raises(ValueError, match="stent"):
        check(sim, sim)
