"""Stand-in for analysis/scripts/bench_figures.py (workflow tests only): the stand-in
braid-sim writes valid bench files (theory curves) and braid-post a valid summary.json,
so this runs the real script on them."""

import runpy
import sys
from pathlib import Path

real = Path(__file__).resolve().parents[5] / "analysis" / "scripts" / "bench_figures.py"
sys.argv[0] = str(real)
runpy.run_path(str(real), run_name="__main__")
