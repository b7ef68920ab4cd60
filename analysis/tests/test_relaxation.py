"""Relaxation-criterion errors: exact on constructed frame tables; the table and plot are written."""
import csv
import json
import subprocess
import sys
from pathlib import Path

import pytest

from braidsim_analysis.relaxation import case_snapshots, load_sweep, plot, write_tables

COLS = ["frame", "label", "time_s", "deployment_pct", "step", "energy_stretch_J", "energy_bend_J",
        "energy_twist_J", "s_min_mm", "s_max_mm", "phi_max", "phi_max_s_mm", "proximal_diameter_mm",
        "distal_diameter_mm", "mid_diameter_mm"]


def _case(root, name, frames, converged=True, real_criterion=1e-6):
    """frames: (label, step, phi_max, (D prox, dist, mid), (bend, twist), phi at 3 stations)."""
    d = root / "cases" / name
    t = d / "tables"
    t.mkdir(parents=True)
    (d / "summary.json").write_text(json.dumps(
        {"relaxation": {"converged": converged, "criterion": 100 * real_criterion, "real_criterion": real_criterion}}))
    with open(t / "frames.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(COLS)
        for i, (label, step, phi_max, (dp, dd, dm), (eb, et), phi) in enumerate(frames):
            fr = f"{i:06d}"
            w.writerow([fr, label, 0.1 * i, 100, step, 1e-9, eb, et, -5, 5, phi_max, 0, dp, dd, dm])
            with open(t / f"{fr}_{label}_stations.csv", "w") as g:
                g.write("s_mm,a_mm,b_mm,phi,diameter_mm,n_points\n")
                for s, p in zip((-1.0, 0.0, 1.0), phi):
                    g.write(f"{s},1,1,{p},3,12\n")
    return d


FINAL = ("final", 1000, 0.5, (2.0, 1.0, 0.5), (100e-6, 40e-6), (0.3, 0.5, 0.3))


def test_each_looser_criterion_against_the_final_frame(tmp_path):
    d = _case(tmp_path, "k0.094", [
        ("crimped", 100, 0.1, (0.7, 0.7, 0.7), (50e-6, 5e-6), (0.1, 0.1, 0.1)),
        ("deploy_100", 600, 0.6, (2.2, 1.1, 0.5), (110e-6, 30e-6), (0.4, 0.6, 0.4)),
        ("relax_1e-05", 700, 0.52, (2.1, 0.98, 0.51), (102e-6, 41.6e-6), (0.35, 0.55, 0.35)),
        ("relax_3e-06", 850, 0.5, (2.0, 1.01, 0.5), (100.5e-6, 40e-6), (0.3, 0.5, 0.3)),
        FINAL])
    snaps = case_snapshots(d)
    assert [s.label for s in snaps] == ["relax_1e-05", "relax_3e-06", "final"]
    s1, s3, fin = snaps
    assert s1.ratio == pytest.approx(1e-5) and s3.ratio == pytest.approx(3e-6) and fin.ratio == 1e-6
    assert (s1.step, s1.relax_steps) == (700, 100)       # from the frame deploy_100
    assert (fin.step, fin.relax_steps) == (1000, 400)
    assert s1.errors["phi_max"] == pytest.approx(0.02)
    assert s1.errors["end_diameter"] == pytest.approx(0.05)   # proximal 2.1 vs 2.0 beats distal 0.98 vs 1.0
    assert s1.errors["mid_diameter"] == pytest.approx(0.02)
    assert s1.errors["bend_energy"] == pytest.approx(0.02)
    assert s1.errors["twist_energy"] == pytest.approx(0.04)
    assert s1.errors["phi_profile"] == pytest.approx(0.05)    # every station off by 0.05
    assert s3.errors["end_diameter"] == pytest.approx(0.01)
    assert s3.errors["phi_profile"] == 0
    assert all(v == 0 for v in fin.errors.values())
    write_tables(snaps, tmp_path / "r.csv", tmp_path / "r.md")
    rows = list(csv.DictReader(open(tmp_path / "r.csv")))
    assert [r["steps_saved_pct"] for r in rows] == ["30.00", "15.00", "0.00"]
    assert rows[0]["met"] == "1"
    md = (tmp_path / "r.md").read_text()
    assert "| k0.094 | 1e-05 | 700 | 100 | 30.0 % |" in md
    assert "1e-06 (final)" in md


def test_cases_without_relaxation_frames_are_skipped_and_an_unmet_final_is_marked(tmp_path):
    _case(tmp_path, "k0", [FINAL])
    assert case_snapshots(tmp_path / "cases" / "k0") == []
    with pytest.raises(ValueError, match="no case has relaxation frames"):
        load_sweep(tmp_path)
    _case(tmp_path, "k0.05", [("relax_1e-05", 900, 0.5, (2.0, 1.0, 0.5), (100e-6, 40e-6), (0.3, 0.5, 0.3)), FINAL],
          converged=False)
    snaps = load_sweep(tmp_path)
    assert [s.case for s in snaps] == ["k0.05", "k0.05"]
    assert not snaps[-1].met
    write_tables(snaps, tmp_path / "r.csv", tmp_path / "r.md")
    assert "not met: ended at relax_max_s" in (tmp_path / "r.md").read_text()
    assert [p.suffix for p in plot(snaps, tmp_path / "r")] == [".pdf", ".png"]


def test_relaxation_script_writes_tables_and_plot(tmp_path):
    _case(tmp_path / "relax_x", "k0", [("relax_3e-06", 900, 0.5, (2.0, 1.0, 0.5), (99e-6, 40e-6), (0.3, 0.5, 0.3)),
                                       FINAL])
    script = Path(__file__).resolve().parents[1] / "scripts" / "relaxation.py"
    r = subprocess.run([sys.executable, str(script), str(tmp_path / "relax_x"), "--out", str(tmp_path / "o")],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    for ext in ("csv", "md", "pdf", "png"):
        assert (tmp_path / "o" / f"relaxation_relax_x.{ext}").is_file()
    assert "| k0 | 3e-06 | 900 |" in r.stdout
    bad = subprocess.run([sys.executable, str(script), str(tmp_path / "nothing")], capture_output=True, text=True)
    assert bad.returncode == 1 and "no */summary.json" in bad.stderr
    _case(tmp_path / "plain", "k0", [FINAL])  # no relaxation frames: an error, or a note with --none-ok
    r = subprocess.run([sys.executable, str(script), str(tmp_path / "plain")], capture_output=True, text=True)
    assert r.returncode == 1 and "no case has relaxation frames" in r.stderr
    r = subprocess.run([sys.executable, str(script), str(tmp_path / "plain"), "--none-ok"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "plain" / "relaxation_plain.md").read_text().startswith("No relaxation frames")
    assert not (tmp_path / "plain" / "relaxation_plain.png").exists()
