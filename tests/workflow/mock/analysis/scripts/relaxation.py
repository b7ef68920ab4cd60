"""Stand-in for analysis/scripts/relaxation.py (workflow tests only), same command line
(SWEEP_DIR --out DIR [--none-ok]): checks every case has its summary.json and tables,
writes the note the real script writes for a sweep without relaxation frames."""

import argparse
import os
import sys
from pathlib import Path

p = argparse.ArgumentParser()
p.add_argument("sweep_dir")
p.add_argument("--out", required=True)
p.add_argument("--none-ok", action="store_true")
a = p.parse_args()
cases = sorted((Path(a.sweep_dir) / "cases").glob("*/summary.json"))
if not cases:
    sys.exit(f"{a.sweep_dir}: no */summary.json")
for s in cases:
    if not (s.parent / "tables").is_dir():
        sys.exit(f"missing {s.parent / 'tables'}")
os.makedirs(a.out, exist_ok=True)
name = Path(a.sweep_dir).name
(Path(a.out) / f"relaxation_{name}.md").write_text("No relaxation frames: mock sweep.\n")
print(f"wrote {a.out}/relaxation_{name}.md")
