"""Contact check: a pass-through is a flip, an overlap is counted, parallel wires are not flips,
and contacts at a bunched end are counted per end and hand."""
import h5py
import numpy as np
import pytest

from braidsim_analysis.contact_check import Braid, check, close_pairs, crossing_order, end_masks, segment_closest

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
    assert rows[1]["contacts_proximal"] == -1    # no wire hands in this stent file
    with pytest.raises(ValueError, match="stent"):
        check(sim, sim)


L_W = 1e-3       # wire length [m] of the end-contact braid
N_END = 10       # its elements per wire


def _bunched_ends():
    """Three wires along z in [0, L_W].  Wire 1 (the hand of wire 0) lies 0.9 D beside
    wire 0 up to z = 0.3 L_W and leaves it after z = 0.4 L_W; wire 2 (the other hand)
    lies 0.9 D on wire 0's other side from z = 0.7 L_W on (1.2 D before: close, not in
    contact).  Wire 1 is numbered from its high-z end."""
    z = np.linspace(0.0, L_W, N_END + 1)
    x0 = np.stack([0 * z, 0 * z, z], axis=1)
    x1 = np.stack([np.where(z <= 0.3 * L_W + 1e-12, 0.9 * D, 3 * D), 0 * z, z], axis=1)[::-1]
    x2 = np.stack([np.where(z >= 0.7 * L_W - 1e-12, -0.9 * D, -1.2 * D), 0 * z, z], axis=1)
    x = np.vstack([x0, x1, x2])
    n = N_END + 1
    nodes = np.array([[w * n + i, w * n + i + 1] for w in range(3) for i in range(N_END)])
    wire = np.repeat(np.arange(3), N_END)
    return x, nodes, wire, np.array([1, 1, -1])


def test_end_masks_follow_each_wires_orientation():
    x, nodes, wire, _ = _bunched_ends()
    h = L_W / N_END
    low, high = end_masks(nodes, wire, x[:, 2], np.full(len(nodes), h), 2 * h)
    # two elements at each end of every wire; wire 1 runs from high z to low z
    assert list(np.nonzero(low)[0]) == [0, 1, 18, 19, 20, 21]
    assert list(np.nonzero(high)[0]) == [8, 9, 10, 11, 28, 29]
    low, high = end_masks(nodes, wire, x[:, 2], np.full(len(nodes), h), 0.5 * h)
    assert low.sum() == 3 and high.sum() == 3       # the end elements only


def test_end_contacts_count_pairs_by_end_and_hand(tmp_path):
    x, nodes, wire, hand = _bunched_ends()
    st, sim = tmp_path / "stent.h5", tmp_path / "sim.h5"
    with h5py.File(st, "w") as f:
        f["elements/nodes"] = nodes
        f["elements/wire"] = wire
        f["elements/rest_length"] = np.full(len(nodes), L_W / N_END)
        f["crossings/elements"] = np.array([[5, 15]])
        f["nodes/position"] = x
        f["wires/hand"] = hand
        f.attrs["wire_diameter"] = D
    with h5py.File(sim, "w") as f:
        g = f.create_group("frames/000000")
        g["position"] = x
        g.attrs["label"] = np.bytes_("initial")
    # 0.2 mm = two elements at each end: wire 0's first two touch wire 1's last two
    # (2 x 2 pairs, same hand); at the high end wire 0 and wire 2 (other hand), 2 x 2
    row = check(sim, st, end_mm=0.2)[0]
    assert (row["contacts_proximal"], row["same_hand_proximal"]) == (4, 4)
    assert (row["contacts_distal"], row["same_hand_distal"]) == (4, 0)
    row = check(sim, st, end_mm=0.05)[0]           # the end elements only
    assert (row["contacts_proximal"], row["contacts_distal"]) == (1, 1)
    with pytest.raises(ValueError, match="end_mm"):
        check(sim, st, end_mm=0.0)
