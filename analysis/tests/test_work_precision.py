"""Work-precision errors: exact on constructed summaries; the table and plot are written."""
import json
import math

import numpy as np
import pytest

from braidsim_analysis.work_precision import load_study, perturbation_floor, plot, profile_rms, write_table


def _summary(phi_max, dp, dd, bend, twist, phi, wall=10.0, steps=100, dm=None):
    s = [-1.0, -0.5, 0.0, 0.5, 1.0]
    return {"final_phi_max": phi_max, "wall_time_s": wall, "steps": steps,
            "fish_mouth": {"proximal_diameter_mm": dp, "distal_diameter_mm": dd, "mid_diameter_mm": dm},
            "energy_final_J": {"bend": bend, "twist": twist},
            "final_s_mm": s, "final_phi": phi, "final_stent_s_range_mm": [-12.0, 10.0]}


def _write(tmp_path, name, summary):
    d = tmp_path / "cases" / name
    d.mkdir(parents=True)
    (d / "summary.json").write_text(json.dumps(summary))


def test_errors_against_group_reference(tmp_path):
    _write(tmp_path, "k0p094_ref", _summary(0.5, 4.0, 3.0, 2.0, 1.0, [None, 0.1, 0.5, 0.1, None], wall=100))
    _write(tmp_path, "k0p094_ms400", _summary(0.53, 4.2, 2.97, 2.2, 0.9, [0.3, 0.2, 0.6, 0.2, None]))
    _write(tmp_path, "k0_ref", _summary(0.01, 4.0, 4.0, 1.0, 1.0, [0, 0, 0, 0, 0]))
    _write(tmp_path, "k0_ms400", _summary(0.02, 4.0, 4.0, 1.0, 1.0, [0, 0, 0, 0, 0]))
    runs = {f"{r.group}_{r.variant}": r for r in load_study(tmp_path)}
    e = runs["k0p094_ms400"].errors
    assert e["phi_max"] == pytest.approx(0.03)
    assert e["end_diameter"] == pytest.approx(0.05)          # proximal 4.2 vs 4.0 dominates 2.97 vs 3.0
    assert e["bend_energy"] == pytest.approx(0.1)
    assert e["twist_energy"] == pytest.approx(0.1)
    assert e["phi_profile"] == pytest.approx(0.1)            # three common stations, each off by 0.1
    assert runs["k0p094_ref"].errors["phi_max"] == 0         # against itself
    assert runs["k0p094_ref"].qoi["stent_center_mm"] == -1.0
    assert runs["k0_ms400"].errors["phi_max"] == pytest.approx(0.01)  # by group, not across groups
    write_table(list(runs.values()), tmp_path / "t.csv", tmp_path / "t.md")
    assert "k0p094_ms400" in (tmp_path / "t.md").read_text()
    paths = plot(list(runs.values()), tmp_path / "wp")
    assert all(p.stat().st_size > 0 for p in paths)


def test_profile_rms_interpolates_and_skips_undefined():
    s_ref = np.array([0.0, 1.0, 2.0])
    phi_ref = np.array([0.0, np.nan, 1.0])
    s = np.array([0.0, 2.0])
    phi = np.array([0.5, 1.5])
    assert profile_rms(s, phi, s_ref, phi_ref) == pytest.approx(0.5)
    assert math.isnan(profile_rms(s, np.array([np.nan, 1.0]), s_ref, phi_ref))


def test_missing_reference_is_an_error(tmp_path):
    _write(tmp_path, "k0_ms400", _summary(0.02, 4.0, 4.0, 1.0, 1.0, [0, 0, 0, 0, 0]))
    with pytest.raises(ValueError, match="k0.*ref"):
        load_study(tmp_path)


def test_another_variant_as_the_reference(tmp_path):
    # only k0 has the finer run: k0p094 is left out, k0_ref is compared with it like any case
    _write(tmp_path, "k0_ref", _summary(0.01, 4.0, 3.0, 1.0, 1.0, [0, 0, 0, 0, 0], dm=3.6))
    _write(tmp_path, "k0_ref_ms1", _summary(0.03, 4.0, 3.3, 1.25, 1.0, [0, 0, 0, 0, 0], dm=3.8, wall=300))
    _write(tmp_path, "k0p094_ref", _summary(0.5, 4.0, 3.0, 2.0, 1.0, [0, 0, 0, 0, 0]))
    runs = {f"{r.group}_{r.variant}": r for r in load_study(tmp_path, "ref_ms1")}
    assert sorted(runs) == ["k0_ref", "k0_ref_ms1"]
    e = runs["k0_ref"].errors
    assert e["phi_max"] == pytest.approx(0.02)
    assert e["end_diameter"] == pytest.approx(0.3 / 3.3)
    assert e["mid_diameter"] == pytest.approx(0.2 / 3.8)
    assert e["bend_energy"] == pytest.approx(0.2)
    assert runs["k0_ref_ms1"].errors["bend_energy"] == 0
    paths = plot(list(runs.values()), tmp_path / "wp", "ref_ms1")
    assert all(p.stat().st_size > 0 for p in paths)
    with pytest.raises(ValueError, match="ref_ms2"):
        load_study(tmp_path, "ref_ms2")


def test_cost_axis_steps_or_wall(tmp_path, monkeypatch):
    # the plotted cost is the wall time with the shared crimp's by default, without it with
    # cost="wall", the steps with cost="steps"
    _write(tmp_path, "k0_ref", _summary(0.01, 4.0, 3.0, 1.0, 1.0, [0, 0, 0, 0, 0], wall=50.0, steps=4000))
    cheap = _summary(0.02, 4.0, 3.0, 1.1, 1.0, [0, 0, 0, 0, 0], wall=7.0, steps=1000)
    cheap["crimp_wall_time_s"] = 3.0
    _write(tmp_path, "k0_cheap", cheap)
    runs = load_study(tmp_path)
    import braidsim_analysis.style as style
    seen = []

    def keep(fig, stem):
        ax = fig.axes[0]
        seen.append((ax.collections[0].get_offsets()[:, 1].tolist(), ax.get_ylabel(), ax.lines[0].get_ydata()[0]))
        return []

    monkeypatch.setattr(style, "save_figure", keep)
    plot(runs, tmp_path / "wp")
    plot(runs, tmp_path / "wp", cost="wall")
    plot(runs, tmp_path / "wp", cost="steps")
    assert seen[0] == ([10.0], "wall time with its crimp [s]", 50.0)  # the case; the reference's cost dashed
    assert seen[1] == ([7.0], "braid-sim wall time [s]", 50.0)
    assert seen[2] == ([1000.0], "time steps", 4000.0)
    write_table(runs, tmp_path / "t.csv", tmp_path / "t.md")
    rows = (tmp_path / "t.csv").read_text().splitlines()
    # k0_cheap sorts first; no end contacts in these summaries: empty columns
    assert rows[0].endswith(",crimp_wall_time_s,same_hand_proximal,same_hand_distal,energy_balance_relative")
    assert rows[1].endswith(",3.0,,,")
    with pytest.raises(ValueError, match="cost 'cpu'"):
        plot(runs, tmp_path / "wp", cost="cpu")


def test_perturbation_floor_is_the_members_largest_spread(tmp_path, monkeypatch):
    # k0: three perturbed runs of one setting; their floor is the largest pairwise error,
    # in the errors' own measure (phi absolute, the rest relative to the other member)
    _write(tmp_path, "k0_ref", _summary(0.01, 4.0, 3.0, 1.0, 1.0, [0, 0, 0, 0, 0]))
    _write(tmp_path, "k0_base", _summary(0.02, 4.0, 3.0, 1.00, 2.0, [0, 0, 0, 0, 0]))
    _write(tmp_path, "k0_sfa", _summary(0.05, 4.4, 3.0, 1.02, 2.0, [0.1, 0.1, 0.1, 0.1, 0.1]))
    _write(tmp_path, "k0_sfb", _summary(0.03, 4.0, 3.0, 0.98, 2.5, [0, 0, 0, 0, 0]))
    _write(tmp_path, "k0p094_ref", _summary(0.5, 4.0, 3.0, 2.0, 1.0, [0, 0, 0, 0, 0]))
    _write(tmp_path, "k0p094_base", _summary(0.6, 4.0, 3.0, 2.0, 1.0, [0, 0, 0, 0, 0]))
    runs = load_study(tmp_path)
    floors = perturbation_floor(runs, ["base", "sfa", "sfb", "nosuch"])
    assert sorted(floors) == ["k0"]                          # k0p094 has one member only
    f = floors["k0"]
    assert f["members"] == ["base", "sfa", "sfb"]
    assert f["phi_max"] == pytest.approx(0.03)               # 0.05 vs 0.02
    assert f["end_diameter"] == pytest.approx(0.1)           # 4.4 vs 4.0, against 4.0
    assert f["bend_energy"] == pytest.approx(0.04 / 0.98)    # 1.02 against 0.98
    assert f["twist_energy"] == pytest.approx(0.25)          # 2.5 against 2.0
    assert f["phi_profile"] == pytest.approx(0.1)
    write_table(runs, tmp_path / "t.csv", tmp_path / "t.md", floors)
    assert "| k0 floor (base, sfa, sfb) |" in (tmp_path / "t.md").read_text()
    rows = [l.split(",") for l in (tmp_path / "t.csv").read_text().splitlines()]
    assert [r[:4] for r in rows if r[1] == "floor"] == [["k0", "floor", "", ""]]
    import braidsim_analysis.style as style
    spans = []
    monkeypatch.setattr(style, "save_figure", lambda fig, stem: spans.append(
        [p.get_xy()[:, 0].max() for p in fig.axes[0].patches]) or [])
    plot(runs, tmp_path / "wp", floors=floors)
    assert spans == [[pytest.approx(0.03)]]                 # one band, k0's, in the phi_max panel


def test_tables_show_each_runs_same_hand_end_contacts(tmp_path):
    # braid-post --stent writes final_end_contacts; the tables carry the same-hand counts
    # (a jammed end in a straight vessel) of every run, and "–" / empty where absent
    jammed = _summary(0.04, 0.5, 3.5, 1.0, 1.0, [0, 0, 0, 0, 0])
    jammed["final_end_contacts"] = {"proximal": 48, "proximal_same_hand": 15, "distal": 3, "distal_same_hand": 0}
    _write(tmp_path, "k0_ref", jammed)
    _write(tmp_path, "k0_old", _summary(0.02, 3.2, 3.5, 1.0, 1.0, [0, 0, 0, 0, 0]))
    runs = {f"{r.group}_{r.variant}": r for r in load_study(tmp_path)}
    assert runs["k0_ref"].end_same_hand == (15, 0)
    assert runs["k0_old"].end_same_hand is None
    write_table(list(runs.values()), tmp_path / "t.csv", tmp_path / "t.md")
    rows = {r[1]: r for r in (l.split(",") for l in (tmp_path / "t.csv").read_text().splitlines())}
    assert rows["ref"][-3:-1] == ["15", "0"] and rows["old"][-3:-1] == ["", ""]
    md = (tmp_path / "t.md").read_text().splitlines()
    assert md[0].count("|") == md[1].count("|")              # header and separator agree
    col = [c.strip() for c in md[0].split("|")].index("same-hand end contacts prox. / dist.")
    cell = {l.split("|")[1].strip(): l.split("|")[col].strip() for l in md[2:]}
    assert cell == {"k0_ref": "15 / 0", "k0_old": "–"}
    assert all(l.count("|") == md[0].count("|") for l in md[2:])


def test_tables_show_each_runs_energy_balance(tmp_path):
    # braid-post's energy_balance.relative (the run's energy residual against the energy that
    # came in) is the last column; empty / "–" for a summary without it or with null
    good = _summary(0.04, 3.5, 3.5, 1.0, 1.0, [0, 0, 0, 0, 0])
    good["energy_balance"] = {"residual_J": 8.2e-6, "relative": 0.0379}
    null = _summary(0.04, 3.5, 3.5, 1.0, 1.0, [0, 0, 0, 0, 0])
    null["energy_balance"] = None
    _write(tmp_path, "k0_ref", good)
    _write(tmp_path, "k0_null", null)
    _write(tmp_path, "k0_old", _summary(0.02, 3.2, 3.5, 1.0, 1.0, [0, 0, 0, 0, 0]))
    runs = {f"{r.group}_{r.variant}": r for r in load_study(tmp_path)}
    assert runs["k0_ref"].energy_balance == pytest.approx(0.0379)
    write_table(list(runs.values()), tmp_path / "t.csv", tmp_path / "t.md")
    rows = {r[1]: r for r in (l.split(",") for l in (tmp_path / "t.csv").read_text().splitlines())}
    assert rows["variant"][-1] == "energy_balance_relative"
    assert (rows["ref"][-1], rows["null"][-1], rows["old"][-1]) == ("0.0379", "", "")
    md = (tmp_path / "t.md").read_text().splitlines()
    assert md[0].count("|") == md[1].count("|") == md[2].count("|")
    col = [c.strip() for c in md[0].split("|")].index("energy balance")
    cell = {l.split("|")[1].strip(): l.split("|")[col].strip() for l in md[2:]}
    assert cell == {"k0_ref": "0.038", "k0_null": "–", "k0_old": "–"}


def test_ensembles_compare_means_with_standard_errors(tmp_path):
    # k1: the reference ms1 has members 1.0, 1.1, 0.9 in the proximal diameter (mean 1.0,
    # std 0.1, se 0.1/sqrt(3)); ms100's members 1.2, 1.3, 1.1 (mean 1.2): 20 % above it,
    # with se_d = sqrt(2) 0.1/sqrt(3) = 8.2 %: "not met" (20 - 16.3 > 3).  The mid diameter
    # is 2.0 in every run: 0 ± 0, "met".  The distal one scatters 1 ... 3 in ms100: its mean
    # equals the reference's but the difference's two se exceed 3 %: "unresolved".
    # A case without "-" is no ensemble member.
    from braidsim_analysis.work_precision import compare_ensembles, ensembles
    for setting, prox, dist, phi in (("ms1", (1.0, 1.1, 0.9), (2.0, 2.0, 2.0), (0.50, 0.52, 0.54)),
                                     ("ms100", (1.2, 1.3, 1.1), (1.0, 2.0, 3.0), (0.60, 0.60, 0.60))):
        for i in range(3):
            _write(tmp_path, f"k1_{setting}-sf{i}",
                   _summary(phi[i], prox[i], dist[i], 3.0, 4.0, [0, 0, 0, 0, 0], steps=10 * (i + 1), dm=2.0))
    _write(tmp_path, "k1_single", _summary(0.9, 9.0, 9.0, 9.0, 9.0, [0, 0, 0, 0, 0], dm=9.0))
    runs = load_study(tmp_path, reference=None)
    assert all(not r.errors for r in runs)                  # no single-run reference needed
    ens = ensembles(runs)
    assert sorted(ens) == [("k1", "ms1"), ("k1", "ms100")]
    e = ens[("k1", "ms100")]
    assert e.members == ["sf0", "sf1", "sf2"] and e.n == 3 and e.mean_steps == pytest.approx(20.0)
    assert e.mean["proximal_diameter_mm"] == pytest.approx(1.2)
    assert e.std["proximal_diameter_mm"] == pytest.approx(0.1)
    rows = {(r["setting"], r["quantity"]): r for r in compare_ensembles(ens, "ms1")}
    p = rows[("ms100", "proximal_diameter_mm")]
    assert p["diff"] == pytest.approx(0.2)
    assert p["se_diff"] == pytest.approx(math.sqrt(2) * 0.1 / math.sqrt(3))
    assert p["spread"] == pytest.approx(0.1 / 1.2)
    assert p["verdict"] == "not met"
    assert rows[("ms100", "mid_diameter_mm")]["verdict"] == "met"
    assert rows[("ms100", "distal_diameter_mm")]["diff"] == pytest.approx(0.0)
    assert rows[("ms100", "distal_diameter_mm")]["verdict"] == "unresolved"
    # phi_max is compared absolutely: 0.60 - 0.52
    assert rows[("ms100", "phi_max")]["diff"] == pytest.approx(0.08)
    assert rows[("ms100", "phi_max")]["measure"] == "abs"
    # the reference against itself: difference 0, its own standard error
    r = rows[("ms1", "proximal_diameter_mm")]
    assert r["diff"] == 0 and r["se_diff"] == pytest.approx(0.1 / math.sqrt(3))
    with pytest.raises(ValueError, match="no k1_ms10-<member>"):
        compare_ensembles(ens, "ms10")


def test_ensemble_script_writes_tables_and_plot(tmp_path):
    import subprocess
    import sys
    from pathlib import Path
    sweep = tmp_path / "ens"
    for setting in ("ms1", "ms100"):
        for i in range(2):
            _write(sweep, f"k0_{setting}-sf{i}", _summary(0.01 * (i + 1), 3.0 + i, 3.0, 1.0, 1.0, [0, 0, 0, 0, 0], dm=3.5))
    script = Path(__file__).resolve().parents[1] / "scripts" / "ensemble.py"
    p = subprocess.run([sys.executable, str(script), str(sweep), "--reference", "ms1"], capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    for ext in ("csv", "md", "pdf", "png"):
        assert (sweep / f"ensemble_ens_vs_ms1.{ext}").stat().st_size > 0
    assert "| k0 | ms100 | 2 |" in (sweep / "ensemble_ens_vs_ms1.md").read_text()
    bad = subprocess.run([sys.executable, str(script), str(sweep), "--reference", "ms4"], capture_output=True, text=True)
    assert bad.returncode == 1 and "group 'k0' has no k0_ms4-<member> cases" in bad.stderr
    # --groups: a reference only one group has (k0's ms1slow) is compared there alone
    for i in range(2):
        _write(sweep, f"k1_ms1-sf{i}", _summary(0.02, 2.0, 2.0, 1.0, 1.0, [0, 0, 0, 0, 0], dm=2.5))
        _write(sweep, f"k0_ms1slow-sf{i}", _summary(0.01, 3.0, 3.0, 1.0, 1.0, [0, 0, 0, 0, 0], dm=3.5))
    whole = subprocess.run([sys.executable, str(script), str(sweep), "--reference", "ms1slow"], capture_output=True, text=True)
    assert whole.returncode == 1 and "group 'k1' has no k1_ms1slow-<member> cases" in whole.stderr
    only = subprocess.run([sys.executable, str(script), str(sweep), "--reference", "ms1slow", "--groups", "k0"],
                          capture_output=True, text=True)
    assert only.returncode == 0, only.stderr
    table = (sweep / "ensemble_ens_vs_ms1slow.md").read_text()
    assert "| k0 | ms100 | 2 |" in table and "| k1 |" not in table
    none = subprocess.run([sys.executable, str(script), str(sweep), "--reference", "ms1", "--groups", "k0,k7"],
                          capture_output=True, text=True)
    assert none.returncode == 1 and "--groups: no k7_<setting>-<member> case" in none.stderr
