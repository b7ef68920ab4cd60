"""Bench figures and table on synthetic bench files (theory curves with a known offset)."""
import json

import pytest

from braidsim_analysis.bench import bench_kind, load_bench, load_flexural
from braidsim_analysis.synthetic import write_bench

import importlib.util
import pathlib

_spec = importlib.util.spec_from_file_location(
    "bench_figures_script", pathlib.Path(__file__).resolve().parents[1] / "scripts" / "bench_figures.py")
script = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(script)


def test_bench_figures_and_table(tmp_path):
    rf = {n: write_bench(tmp_path / f"rf_{n}.h5", "radial-force", braid_angle_deg=b) for n, b in (("a45", 45), ("a60", 60))}
    fx = {n: write_bench(tmp_path / f"fx_{n}.h5", "flexural-rigidity", braid_angle_deg=b) for n, b in (("a45", 45), ("a60", 60))}
    assert bench_kind(rf["a45"]) == "radial-force" and bench_kind(fx["a45"]) == "flexural-rigidity"
    summ = tmp_path / "s.json"
    summ.write_text(json.dumps({"final_phi_max": 0.25}))
    out = tmp_path / "fig"
    argv = ["-o", str(out)] + sum((["--radial", f"{n}={p}"] for n, p in rf.items()), []) \
        + sum((["--flexural", f"{n}={p}"] for n, p in fx.items()), []) + ["--deployment", f"k0.094:a60={summ}"]
    assert script.main(argv) == 0
    for stem in ("radial_force", "flexural", "design"):
        assert (out / f"{stem}.png").stat().st_size > 0 and (out / f"{stem}.pdf").stat().st_size > 0
    rows = {r["stent"]: r for r in json.loads((out / "bench_table.json").read_text())}
    assert rows["a60"]["braid_angle_deg"] == pytest.approx(60)
    assert rows["a60"]["phi_max[k0.094]"] == 0.25 and "phi_max[k0.094]" not in rows["a45"]
    # the synthetic unloading curve is 0.8 x theory: the chronic outward force says so
    r = rows["a45"]
    assert r["chronic_outward_force_N"] == pytest.approx(0.8 * r["theory_force_N"], rel=0.02)
    assert r["flexural_rigidity_Nmm2"] == pytest.approx(1.1 * r["theory_flexural_rigidity_Nmm2"])
    # a higher braid angle is stiffer radially (theory)
    assert rows["a60"]["theory_force_N"] > rows["a45"]["theory_force_N"]


def test_wrong_kind_is_an_error(tmp_path):
    p = write_bench(tmp_path / "rf.h5", "radial-force")
    with pytest.raises(ValueError, match="flexural"):
        load_flexural(p)
    assert script.main(["-o", str(tmp_path / "o"), "--flexural", f"x={p}"]) == 1
    assert script.main(["-o", str(tmp_path / "o"), "--radial", "no-equals-sign"]) == 1
    assert load_bench(p).theory().n_wires == 12
