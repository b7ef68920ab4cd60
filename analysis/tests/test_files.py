"""Loaders on braid-post output of synthetic cases whose shapes are known exactly."""
import json

import h5py
import numpy as np
import pytest

from braidsim_analysis import synthetic
from braidsim_analysis.files import Sim, load_post, load_summary
from braidsim_analysis.sweep import as_cases, load_sweep, representative_cases, straight_case


def test_flatness_and_diameter_match_the_synthetic_shape(sweep):
    for c in sweep:
        post = c.load_post()
        for f in post.frames:
            a, b = synthetic.shape(post.station_s, f.deployment, c.curvature_per_mm)
            # Every wire crosses every interior station, and there the shape is exact.  The
            # planes at the two ends may cut only some wires (or none): whether a plane at the
            # stent's end catches a wire end depends on rounding, so those two stations may be
            # absent, but no other; and a station cut by only some wires is never reported
            # (braid-post --min-wire-fraction 1).
            ok = np.isfinite(f.station_phi)
            assert set(np.nonzero(~ok)[0]) <= {0, len(ok) - 1}
            assert np.all(f.station_count[ok] == synthetic.WIRES)
            assert np.allclose(f.station_phi[ok], ((a - b) / (a + b))[ok], atol=1e-9)
            assert np.allclose(f.station_diameter[ok], (a + b)[ok], rtol=1e-9)


def test_energy_bins_sum_to_the_totals(sweep):
    post = sweep[-1].load_post()
    sim = Sim(sweep[-1].sim)
    for f in post.frames:
        e = sim.energies(f.name)
        for k in ("stretch", "bend", "twist"):
            bins = getattr(f, "bin_" + k)
            assert bins.sum() == pytest.approx(e[k].sum(), rel=1e-12)
            assert f.attrs["energy_" + k] == pytest.approx(e[k].sum(), rel=1e-12)
    assert np.allclose(np.diff(post.bin_edges), 0.5e-3)


def test_summary_keys_units_and_nulls(sweep):
    s = load_summary(sweep[-1].summary)
    assert s["curvature_per_mm"] == pytest.approx(0.094)
    assert s["mesh"]["wires"] == synthetic.WIRES
    assert s["mesh"]["element_length_mm"] == pytest.approx(synthetic.DU * np.sqrt(2) * 1e3)
    assert s["steps"] == 5000 and s["wall_time_s"] == 12.5
    assert s["max_kinetic_strain_ratio"] == pytest.approx(1e-3)
    assert len(s["final_phi"]) == len(s["final_s_mm"]) == len(s["final_diameter_mm"])
    assert s["final_phi"][0] is None                      # NaN -> null, never guessed
    assert s["final_phi_max"] == pytest.approx(2 * 0.094, rel=1e-6)
    assert 0.5 < s["fish_mouth"]["proximal_ratio"] < 1
    assert s["energy_source"] == "history"
    assert s["energy_final_J"]["friction_dissipated"] is None   # column absent
    assert s["final_frame"]["label"] == "final"


def test_frame_selection_and_energy_series(sweep):
    post = sweep[0].load_post()
    assert post.frame_at(75).label == "deploy_075"
    assert post.frame_at(100).label == "final"
    assert post.frame_at(60) is None
    d, es, eb, et = post.elastic_energy_vs_deployment()
    assert d.min() >= 0 and len(d) == 21                 # the history, deployment phase only
    post.history = {}
    d, es, eb, et = post.elastic_energy_vs_deployment()  # fallback: the frames
    assert list(d) == [0, 25, 50, 75, 100]


def test_wrong_kind_is_refused(sweep, tmp_path):
    with pytest.raises(ValueError, match="expected a 'post' file"):
        load_post(sweep[0].sim)
    with pytest.raises(ValueError, match="expected a 'simulation' file"):
        Sim(sweep[0].post)
    p = tmp_path / "x.json"
    p.write_text("{}")
    with pytest.raises(ValueError):
        load_summary(p)


def test_sweep_json_and_representative_cases(sweep, tmp_path):
    items = [{"curvature_per_mm": c.curvature_per_mm, "post": str(c.post), "summary": str(c.summary),
              "sim": str(c.sim)} for c in reversed(sweep)]
    items.append({"curvature_per_mm": 0.05, "post": "rel/post.h5"})
    p = tmp_path / "sweep.json"
    p.write_text(json.dumps({"cases": items}))
    cases = load_sweep(p)
    assert [c.curvature_per_mm for c in cases] == [0.0, 0.025, 0.05, 0.094]
    assert cases[2].post == tmp_path / "rel/post.h5"
    assert [c.curvature_per_mm for c in representative_cases(cases)] == [0.0, 0.025, 0.094]
    assert straight_case(cases).curvature_per_mm == 0.0
    dicts = as_cases([{"curvature_per_mm": 0.1, "post": "p.h5"}, {"curvature_per_mm": 0.0, "post": "q.h5"}])
    assert [c.name for c in dicts] == ["k0", "k0.1"] and dicts[0].sim is None


def test_post_layout_matches_docs(sweep):
    """The datasets docs/postprocessing.md promises are there."""
    with h5py.File(sweep[0].post) as f:
        assert f.attrs["braidsim_kind"] in (b"post", "post")
        for name in ("stations/s", "stations/point", "stations/tangent", "stations/search_radius",
                     "bins/edges", "topology/elements", "frame_table/deployment", "history/bend"):
            assert name in f, name
        g = f["frames/000004"]
        for name in ("node_s", "element_s", "station_a", "station_b", "station_phi",
                     "station_diameter", "station_count", "station_centroid",
                     "bin_stretch", "bin_bend", "bin_twist"):
            assert name in g, name
        for a in ("time", "deployment", "label", "proximal_ratio", "distal_ratio", "phi_max"):
            assert a in g.attrs, a


def test_without_history_energies_come_from_the_frames(braid_post, tmp_path):
    case = synthetic.run_braid_post(synthetic.write_case(tmp_path, 0.05, with_history=False), exe=braid_post)
    s = load_summary(case["summary"])
    assert s["energy_source"] == "frames"
    e = Sim(case["sim"]).energies("000000")
    assert s["energy_initial_J"]["bend"] == pytest.approx(e["bend"].sum(), rel=1e-10)
    assert s["energy_initial_J"]["kinetic"] is None
    post = load_post(case["post"])
    assert post.history == {}
    d, *_ = post.elastic_energy_vs_deployment()
    assert list(d) == [0, 25, 50, 75, 100]
