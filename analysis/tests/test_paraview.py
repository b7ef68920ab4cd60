"""ParaView export: VTUs read back with meshio (point/cell counts, arrays, moving
points), the .pvd lists every frame with increasing times, and real ParaView loads the
series (pvpython smoke test, skipped with the reason when pvpython is absent)."""
import shutil
import subprocess
import sys
import textwrap
import xml.etree.ElementTree as ET
from pathlib import Path

import meshio
import numpy as np
import pytest

from braidsim_analysis.files import Sim
from braidsim_analysis.paraview import element_phi, export_paraview

SCRIPTS = Path(__file__).resolve().parents[1] / "scripts"


@pytest.fixture(scope="module")
def exported(sweep, tmp_path_factory):
    c = sweep[-1]
    out = tmp_path_factory.mktemp("pv")
    return c, export_paraview(c.sim, out, post=c.post)


def test_vtu_files_read_back_with_right_counts(exported):
    c, pvd = exported
    sim = Sim(c.sim)
    root = ET.parse(pvd).getroot()
    sets = root.find("Collection").findall("DataSet")
    assert len(sets) == len(sim.frames) == 5
    times = [float(d.get("timestep")) for d in sets]
    assert times == sorted(times) and len(set(times)) == len(times)
    first = last = None
    for d, fi in zip(sets, sim.frames):
        m = meshio.read(pvd.parent / d.get("file"))
        assert m.points.shape == (len(sim.node_wire), 3)
        assert len(m.cells) == 1 and m.cells[0].type == "line"
        assert len(m.cells[0].data) == len(sim.elements)
        assert np.array_equal(m.cells[0].data, sim.elements)
        assert set(m.point_data) >= {"wire", "s"}
        assert set(m.cell_data) >= {"wire", "energy_stretch", "energy_bend", "energy_twist", "phi", "s"}
        assert np.allclose(m.cell_data["energy_bend"][0], sim.energies(fi.name)["bend"])
        first = m if first is None else first
        last = m
    assert not np.allclose(first.points, last.points)    # the nodes move between frames


def test_element_phi_is_the_nearest_station():
    st = np.array([-1.0, -0.5, 0.0, 0.5])
    phi = np.array([np.nan, 0.1, 0.2, 0.3])
    assert np.allclose(element_phi(st, phi, np.array([-0.4, 0.2, 0.3, 9.0])), [0.1, 0.2, 0.3, 0.3])
    assert np.isnan(element_phi(st, phi, np.array([-1.2]))[0])


def test_export_script(sweep, tmp_path):
    c = sweep[0]
    r = subprocess.run([sys.executable, str(SCRIPTS / "export_paraview.py"), str(c.sim), "--post",
                        str(c.post), "-o", str(tmp_path / "pv")], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert Path(r.stdout.strip()).name == "frames.pvd"
    assert len(list((tmp_path / "pv").glob("frames_*.vtu"))) == 5


PVPYTHON = shutil.which("pvpython")


@pytest.mark.skipif(PVPYTHON is None, reason="pvpython not found (Debian packages paraview + python3-paraview)")
def test_paraview_loads_the_series(exported, tmp_path):
    c, pvd = exported
    script = tmp_path / "smoke.py"
    script.write_text(textwrap.dedent(f"""
        from paraview.simple import PVDReader, UpdatePipeline
        r = PVDReader(FileName={str(pvd)!r})
        ts = list(r.TimestepValues)
        print("frames", len(ts))
        bounds = []
        for t in (ts[0], ts[-1]):
            r.UpdatePipeline(t)
            info = r.GetDataInformation()
            print("points", info.GetNumberOfPoints(), "cells", info.GetNumberOfCells())
            bounds.append(info.GetBounds())
        print("pointarrays", ",".join(sorted(r.PointData.keys())))
        print("cellarrays", ",".join(sorted(r.CellData.keys())))
        print("moved", bounds[0] != bounds[1])
    """))
    r = subprocess.run([PVPYTHON, "--force-offscreen-rendering", str(script)], capture_output=True,
                       text=True, timeout=300)
    assert r.returncode == 0, r.stdout + r.stderr
    out = dict(line.split(" ", 1) for line in r.stdout.splitlines() if " " in line)
    sim = Sim(c.sim)
    assert int(out["frames"]) == 5
    assert out["points"].startswith(f"{len(sim.node_wire)} cells {len(sim.elements)}")
    assert {"s", "wire"} <= set(out["pointarrays"].split(","))
    assert {"energy_bend", "energy_twist", "energy_stretch", "phi", "wire"} <= set(out["cellarrays"].split(","))
    assert out["moved"] == "True"
