import pathlib
import sys

import pytest

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1]))

from braidsim_analysis import synthetic  # noqa: E402
from braidsim_analysis.sweep import Case  # noqa: E402

#: the tiny synthetic sweep: straight, a low and the highest curvature [1/mm]
CURVATURES = (0.0, 0.025, 0.094)


@pytest.fixture(scope="session")
def braid_post():
    exe = synthetic.find_braid_post()
    if exe is None:
        pytest.skip("braid-post executable not found: build it first "
                    "(cmake --build build) or set BRAIDSIM_BIN_DIR")
    return exe


@pytest.fixture(scope="session")
def sweep(tmp_path_factory, braid_post):
    """Three synthetic cases run through braid-post: a list of Case."""
    root = tmp_path_factory.mktemp("sweep")
    cases = []
    for k in CURVATURES:
        files = synthetic.run_braid_post(synthetic.write_case(root / f"k{k:g}", k), exe=braid_post)
        cases.append(Case(k, files["post"], files["summary"], files["sim"]))
    return cases
