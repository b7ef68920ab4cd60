"""The analysis stack is Debian's: these imports fail under a foreign interpreter."""
import h5py
import matplotlib
import meshio
import numpy as np

import braidsim_analysis


def test_stack_imports_and_roundtrip(tmp_path):
    p = tmp_path / "a.h5"
    with h5py.File(p, "w") as f:
        f["x"] = np.arange(6.0).reshape(2, 3)
    with h5py.File(p) as f:
        assert f["x"].shape == (2, 3)
        assert f["x"][1, 2] == 5.0
    assert braidsim_analysis.__version__
    assert matplotlib.get_backend() is not None
    assert hasattr(meshio, "write")
