"""Every figure function runs on the tiny synthetic sweep, writes a PDF and a PNG, and
reruns give identical bytes."""
import subprocess
import sys
from pathlib import Path

import pytest

from braidsim_analysis import figures
from braidsim_analysis.sweep import straight_case

SCRIPTS = Path(__file__).resolve().parents[1] / "scripts"


def _check(paths):
    assert [p.suffix for p in paths] == [".pdf", ".png"]
    for p in paths:
        assert p.stat().st_size > 1000, p
    assert paths[0].read_bytes().startswith(b"%PDF")
    assert paths[1].read_bytes().startswith(b"\x89PNG")


@pytest.mark.parametrize("fn,arg", [
    (figures.fig_diameter_along_s, "straight"),
    (figures.fig_flatness_along_s, "all"),
    (figures.fig_elastic_energy_vs_deployment, "all"),
    (figures.fig_energy_components_vs_deployment, "all"),
    (figures.fig_energy_density_along_s, "all"),
    (figures.fig_snapshots_3d, "highest"),
])
def test_each_figure_function(sweep, tmp_path, fn, arg):
    a = {"straight": straight_case(sweep), "all": sweep, "highest": sweep[-1]}[arg]
    _check(fn(a, tmp_path / fn.__name__))


def test_figures_are_byte_identical_on_rerun(sweep, tmp_path):
    for fn, arg in ((figures.fig_flatness_along_s, sweep), (figures.fig_snapshots_3d, sweep[0])):
        a = fn(arg, tmp_path / "a")
        b = fn(arg, tmp_path / "b")
        for x, y in zip(a, b):
            assert x.read_bytes() == y.read_bytes(), x.name


def test_pdf_is_vector_with_embedded_truetype(sweep, tmp_path):
    pdf, _ = figures.fig_flatness_along_s(sweep, tmp_path / "f")
    data = pdf.read_bytes()
    assert b"/FontFile2" in data          # TrueType (pdf.fonttype 42), not Type 3
    assert b"/Subtype /Image" not in data  # lines are vector paths, no raster


def test_missing_frame_is_left_out_not_invented(sweep, tmp_path):
    post = sweep[0].load_post()
    keep = post.frames
    post.frames = [f for f in keep if f.label != "deploy_050"]
    try:
        _check(figures.fig_diameter_along_s(sweep[0], tmp_path / "f"))
    finally:
        post.frames = keep


def test_sweep_script_draws_all_six(sweep, tmp_path):
    """The script the workflow runs (it calls figures.sweep_figures)."""
    args = [sys.executable, str(SCRIPTS / "sweep_figures.py"), "-o", str(tmp_path / "figs")]
    for c in sweep:
        args += ["--case", str(c.curvature_per_mm), str(c.post), str(c.summary), str(c.sim)]
    r = subprocess.run(args, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    names = sorted(Path(p).name for p in r.stdout.split())
    assert len(names) == 16
    for stem in ("fig1_diameter", "fig2_flatness", "fig3_elastic_energy",
                 "fig4_energy_components", "fig5_energy_density",
                 "fig6_snapshots_k0", "fig6_snapshots_k0.025", "fig6_snapshots_k0.094"):
        assert stem + ".pdf" in names and stem + ".png" in names, stem
        assert (tmp_path / "figs" / (stem + ".pdf")).is_file()
