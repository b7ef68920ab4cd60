"""Unit tests of the workflow's helper scripts (run by tests/workflow/run.sh, step 0):
    /usr/bin/python3 -m pytest -q tests/workflow/test_scripts.py
"""

import copy
import json
import math
import sys
from pathlib import Path

import pytest

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parents[1] / "workflow" / "scripts"))
sys.path.insert(0, str(HERE))

import case_scene  # noqa: E402
import check_summary  # noqa: E402
import lint_check  # noqa: E402
import manifest  # noqa: E402
import report  # noqa: E402


def test_deep_merge_merges_mappings_and_replaces_the_rest():
    base = {"procedure": {"crimp_duration_s": 0.01, "deploy_duration_s": 0.05}, "output": {"frames": [0, 100]}}
    keep = copy.deepcopy(base)
    out = case_scene.deep_merge(base, {"procedure": {"deploy_duration_s": 0.02}, "output": {"frames": [50]}})
    assert out == {"procedure": {"crimp_duration_s": 0.01, "deploy_duration_s": 0.02}, "output": {"frames": [50]}}
    assert base == keep  # the template is not modified


def test_case_scene_paths_are_relative_to_the_scene_file(tmp_path):
    scene_path = tmp_path / "results/q/cases/k0/scene.yaml"
    files = dict(stent=str(tmp_path / "results/q/stents/quick/stent.h5"),
                 artery=str(tmp_path / "results/q/cases/k0/artery.h5"),
                 sdf=str(tmp_path / "results/q/cases/k0/sdf.h5"))
    scene = case_scene.case_scene({"scene": "deployment", "stent": "x.h5"}, {}, files, str(scene_path))
    assert scene["stent"] == "../../stents/quick/stent.h5"
    assert scene["artery"] == "artery.h5" and scene["sdf"] == "sdf.h5"


def test_case_scene_main_merges_the_case_overrides_after_the_sweep_ones(tmp_path):
    from types import SimpleNamespace
    tpl = tmp_path / "tpl.yaml"
    tpl.write_text("scene: deployment\nsolver: {mass_scaling: 100, integrator: {tolerance: 0.001}}\n"
                   "procedure: {crimp_duration_s: 0.04}\n")
    out = tmp_path / "cases/c/scene.yaml"
    out.parent.mkdir(parents=True)
    smk = SimpleNamespace(
        input=SimpleNamespace(template=str(tpl)), output=SimpleNamespace(scene=str(out)), log=[str(tmp_path / "log")],
        params=SimpleNamespace(stent=str(tmp_path / "s.h5"), artery=str(tmp_path / "a.h5"), sdf=str(tmp_path / "d.h5"),
                               overrides={"solver": {"mass_scaling": 25}, "procedure": {"crimp_duration_s": 0.02}},
                               case_overrides={"solver": {"mass_scaling": 400}}))
    case_scene.main(smk)
    import yaml
    scene = yaml.safe_load(out.read_text())
    assert scene["solver"] == {"mass_scaling": 400, "integrator": {"tolerance": 0.001}}  # the case wins
    assert scene["procedure"] == {"crimp_duration_s": 0.02}                            # the sweep's stays
    assert scene["stent"] == "../../s.h5"


def test_case_scene_refuses_a_rods_scene():
    with pytest.raises(ValueError, match="deployment"):
        case_scene.case_scene({"scene": "rods"}, {}, {}, "scene.yaml")


CASES = {
    "k0.05": dict(kind="curvature", artery="a.yaml", curvature_per_mm=0.05, stent="s.yaml", sdf_source="tube"),
    "vessel": dict(kind="user", artery="u.yaml", curvature_per_mm=None, stent="s.yaml", sdf_source="mesh"),
}


def test_figure_sweep_has_the_curvature_cases_with_paths_relative_to_it():
    m = manifest.manifest("q", "results/q", CASES, {"s": "s.yaml"}, {"bin_mm": 0.5})
    assert [c["id"] for c in m["cases"]] == ["k0.05", "vessel"]
    sweep = manifest.figure_sweep(m)
    assert sweep["cases"] == [dict(name="k0.05", curvature_per_mm=0.05, post="cases/k0.05/post.h5",
                                   summary="cases/k0.05/summary.json", sim="cases/k0.05/sim.h5")]


def good_summary():
    phi = [None, 0.05, 0.1, 0.05]
    return {
        "curvature_per_mm": 0.05,
        "mesh": {"wires": 12, "elements": 960, "element_length_mm": 0.4},
        "steps": 1000, "wall_time_s": 3.0, "max_kinetic_strain_ratio": 0.01,
        "final_s_mm": [-1.5, -0.5, 0.5, 1.5], "final_phi": phi,
        "final_diameter_mm": [None, 3.8, 3.7, 3.8], "final_phi_max": 0.1,
        "final_stent_s_range_mm": [-11.0, 11.0],
        "fish_mouth": {"proximal_diameter_mm": 3.4, "distal_diameter_mm": 3.5, "mid_diameter_mm": 3.9,
                       "proximal_ratio": 3.4 / 3.9, "distal_ratio": 3.5 / 3.9},
        "energy_initial_J": {"stretch": 0.0, "bend": 0.0, "twist": 0.0, "kinetic": 0.0},
        "energy_final_J": {"stretch": 1e-9, "bend": 1e-6, "twist": 1e-7, "kinetic": 1e-12,
                           "friction_dissipated": None},
    }


def test_check_summary_accepts_a_sane_summary():
    assert check_summary.check_summary(good_summary(), 0.05) == []


@pytest.mark.parametrize("path, value, words", [
    (("final_phi", 2), 1.2, "final_phi[2]"),
    (("final_diameter_mm", 1), 12.0, "final_diameter_mm[1]"),
    (("fish_mouth", "distal_ratio"), None, "distal_ratio"),
    (("fish_mouth", "proximal_ratio"), 0.5, "proximal_ratio"),
    (("energy_final_J", "bend"), -1e-6, "energy_final_J.bend"),
    (("steps",), 0, "steps"),
    (("curvature_per_mm",), 0.094, "curvature_per_mm"),
    (("max_kinetic_strain_ratio",), math.nan, "max_kinetic_strain_ratio"),
])
def test_check_summary_names_what_is_out_of_range(path, value, words):
    s = good_summary()
    node = s
    for key in path[:-1]:
        node = node[key]
    node[path[-1]] = value
    bad = check_summary.check_summary(s, 0.05)
    assert any(words in msg for msg in bad), bad


def test_report_flatten_lists_and_nested_keys():
    flat = report.flatten({"a": {"b": 1}, "phi": [None, 0.2, 0.1], "frames": [{"x": 1}]})
    assert flat == {"a.b": 1, "phi (max)": 0.2, "phi (min)": 0.1, "phi (n)": 2, "frames (n)": 1}


def test_report_relaxation_section_shows_the_table_or_the_note(tmp_path):
    assert report.relaxation_html(None, str(tmp_path)) == ""
    d = tmp_path / "relaxation"
    d.mkdir()
    (d / "relaxation_quick.md").write_text("No relaxation frames: results/quick/cases: none.\n")
    html = report.relaxation_html(str(d), str(tmp_path))
    assert "<h2>Relaxation criterion</h2>" in html and "No relaxation frames" in html and "<table>" not in html
    (d / "relaxation_quick.csv").write_text("case,label,err_phi_max\nk0,relax_1e-05,0.002\n")
    html = report.relaxation_html(str(d), str(tmp_path))
    assert "<th>err_phi_max</th>" in html and "<td>relax_1e-05</td>" in html
    assert "No PNG figures" in html  # the figure is shown when there is one


def test_lint_check_allows_only_the_conda_advice(tmp_path):
    conda = {"title": lint_check.ALLOWED[0]}
    other = {"title": "No log directive defined"}
    path = tmp_path / "lint.json"
    path.write_text(json.dumps({"snakefiles": [], "rules": [{"for": {"rule": "a"}, "lints": [conda]}]}))
    assert lint_check.main(str(path)) == 0
    path.write_text(json.dumps({"snakefiles": [], "rules": [{"for": {"rule": "a"}, "lints": [conda, other]}]}))
    assert lint_check.main(str(path)) == 1
    path.write_text("Traceback ...")
    assert lint_check.main(str(path)) == 1
