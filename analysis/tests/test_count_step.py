"""count_step.py: per-step counts from two cachegrind files, and one counted run of braid-sim."""
import importlib.util
import pathlib
import shutil
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
_spec = importlib.util.spec_from_file_location("count_step_script", ROOT / "analysis" / "scripts" / "count_step.py")
script = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(script)

EVENTS = "Ir I1mr ILmr Dr D1mr DLmr Dw D1mw DLmw"


def _write(path, fns):
    """A cachegrind file: fns = {name: [(line, [counts...]), ...]} in one source file."""
    lines = ["version: 1", "creator: synthetic", "cmd: x", f"events: {EVENTS}", "fl=/src/a.cpp"]
    for fn, rows in fns.items():
        lines.append(f"fn={fn}")
        lines += [f"{ln} " + " ".join(str(c) for c in counts) for ln, counts in rows]
    lines.append("summary: 0")
    path.write_text("\n".join(lines) + "\n")


def test_per_step_is_the_difference_over_the_extra_steps(tmp_path):
    # start-up 1000 instructions in main; `step` 70 a step over two lines, 3 + 1 missed lines
    _write(tmp_path / "a", {"main": [(1, [1000])], "step": [(5, [30, 0, 0, 0, 0, 2]), (6, [40, 0, 0, 0, 0, 0, 0, 0, 1])]})
    a, events = script.read_cachegrind(tmp_path / "a")
    assert events == EVENTS.split() and a["step"]["Ir"] == 70 and a["main"]["DLmr"] == 0
    # the longer run: 3 more steps of `step`, and a function only it calls (short counts omitted)
    _write(tmp_path / "b", {"main": [(1, [1000])], "step": [(5, [120, 0, 0, 0, 0, 8]), (6, [160, 0, 0, 0, 0, 0, 0, 0, 4])],
                            "late": [(9, [30])]})
    b, _ = script.read_cachegrind(tmp_path / "b")
    rows = script.per_step(a, b, 3)
    assert rows["step"]["Ir"] == pytest.approx(70) and script.misses(rows["step"]) == pytest.approx(3)
    assert rows["main"]["Ir"] == 0 and rows["late"]["Ir"] == pytest.approx(10)
    t = script.table(rows, top=2)
    assert "| `step` | 70 | 87.5 % | 3 |" in t and "**80**" in t and "`main`" not in t
    # against itself every change is 0; against `a` alone (one step) the change is the difference
    assert "**+0** (+0.0 %)" in script.table(rows, 5, against=rows)


def test_a_file_that_is_not_cachegrind_is_refused(tmp_path):
    (tmp_path / "x").write_text("fn=main\n1 2\n")
    with pytest.raises(ValueError, match="before the events"):
        script.read_cachegrind(tmp_path / "x")
    (tmp_path / "y").write_text("hello\n")
    with pytest.raises(ValueError, match="not a cachegrind output"):
        script.read_cachegrind(tmp_path / "y")


def _bin(name):
    exe = ROOT / "build" / "bin" / name
    return exe if exe.is_file() else None


def _tiny_deployment(d):
    """The tiny deployment of test_deploy_cli (6 wires, 1 mm elements, a straight 4 mm artery)."""
    d.mkdir(exist_ok=True)
    (d / "stent.yaml").write_text(
        "kind: stent\nn_wires: 6\nouter_diameter_mm: 5\nlength_mm: 10\nbraid_angle_deg: 45\n"
        "wire_diameter_mm: 0.04\nmaterial: {youngs_modulus_GPa: 225, shear_modulus_GPa: 98, density_kg_m3: 9130}\n"
        "element_length_mm: 1.0\n")
    (d / "artery.yaml").write_text("kind: artery\ncurvature_per_mm: 0\narc_length_mm: 22\ndiameter_mm: 4\n"
                                   "proximal_length_mm: 15\ndistal_length_mm: 15\n")
    geo, sdf = str(_bin("braid-geometry")), str(_bin("braid-sdf"))
    subprocess.run([geo, str(d / "stent.yaml"), "-o", str(d / "stent.h5")], check=True, capture_output=True)
    subprocess.run([geo, str(d / "artery.yaml"), "-o", str(d / "artery.h5"), "--mesh", str(d / "artery.stl")],
                   check=True, capture_output=True)
    subprocess.run([sdf, str(d / "artery.h5"), "-o", str(d / "sdf.h5"), "--cell-mm", "0.5"], check=True,
                   capture_output=True)
    scene = d / "scene.yaml"
    scene.write_text(
        "scene: deployment\nstent: stent.h5\nartery: artery.h5\nsdf: sdf.h5\n"
        "catheter: {initial_diameter_mm: 5.0, crimped_diameter_mm: 0.7}\n"
        "procedure: {crimp_duration_s: 0.01, bend_duration_s: 0.002, deploy_duration_s: 0.015, relax_max_s: 0.005}\n"
        "solver: {mass_scaling: 1000}\noutput: {history_every_steps: 50}\n")
    return scene


@pytest.mark.skipif(shutil.which("valgrind") is None or None in (_bin("braid-sim"), _bin("braid-geometry"),
                                                                  _bin("braid-sdf")),
                    reason="needs valgrind and the built executables (build/bin)")
def test_counted_run_from_a_checkpoint(tmp_path, capsys):
    exe = _bin("braid-sim")
    scene = _tiny_deployment(tmp_path / "in")
    out = tmp_path / "d.h5"
    p = subprocess.run([str(exe), str(scene), "-o", str(out), "--threads", "1", "-q", "--stop-after-steps", "40"],
                       capture_output=True, text=True)
    assert p.returncode == 1 and (tmp_path / "d.h5.ckpt").exists(), p.stderr
    assert script.checkpoint_step(tmp_path / "d.h5.ckpt") == 40
    save = tmp_path / "cg"
    assert script.main([str(tmp_path / "d.h5.ckpt"), "--bin", str(exe), "--steps", "20", "60", "--top", "60",
                        "--save", str(save), "--", str(scene)]) == 0
    text = capsys.readouterr().out
    assert "steps 60..100" in text
    assert sorted(f.name for f in save.iterdir()) == ["cachegrind.20", "cachegrind.60"]
    # 6 wires of 10 elements in the crimp: thousands to a million instructions a step, in the
    # rods' forces and the catheter contact among others
    total = int(text.split("| **total** | **")[1].split("**")[0].replace(",", ""))
    assert 10_000 < total < 1_000_000
    assert "series_kernel" in text and "WallContact::accumulate" in text
    # the same binary against its own saved pair: the same counts but what follows the wall
    # clock (the progress lines' timing under valgrind), well within 2 %
    assert script.main([str(tmp_path / "d.h5.ckpt"), "--bin", str(exe), "--steps", "20", "60",
                        "--against", str(save), "--", str(scene)]) == 0
    again = capsys.readouterr().out
    change = again.split("| **total** |")[1].split("\n")[0]
    assert abs(float(change.split("(")[1].split(" %")[0])) < 2


def test_bad_step_counts_are_refused(tmp_path):
    with pytest.raises(SystemExit):
        script.main([str(tmp_path / "c.ckpt"), "--steps", "60", "20", "--", "scene.yaml"])


@pytest.mark.skipif(shutil.which("valgrind") is None or _bin("braid-sim") is None,
                    reason="needs valgrind and a built braid-sim (build/bin)")
def test_bad_binary_and_checkpoint_are_named(tmp_path, capsys):
    (tmp_path / "c.ckpt").write_text("not hdf5")
    with pytest.raises(SystemExit) as e:
        script.main([str(tmp_path / "c.ckpt"), "--bin", str(tmp_path / "nope"), "--", "scene.yaml"])
    assert e.value.code == 2 and "nope: not an executable" in capsys.readouterr().err
    with pytest.raises(SystemExit) as e:
        script.main([str(tmp_path / "c.ckpt"), "--bin", str(_bin("braid-sim")), "--", "scene.yaml"])
    assert e.value.code == 2 and "c.ckpt: not a braid-sim checkpoint" in capsys.readouterr().err
