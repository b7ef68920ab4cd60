"""One publication style for every braidsim figure, and byte-identical saving.

- Agg backend, colour-blind-safe palette (matplotlib's "tableau-colorblind10"),
  TrueType fonts in PDFs (pdf.fonttype 42), labelled axes with units (the callers).
- `save_figure(fig, stem)` writes stem.pdf (vector) and stem.png (300 dpi) with the
  time stamps and software tags removed, so reruns give identical bytes (ECOSYSTEM.md).
"""
from __future__ import annotations

import contextlib
from pathlib import Path
from typing import List

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

PALETTE_STYLE = "tableau-colorblind10"
#: line styles cycled together with the colours, so curves also differ in print.
LINESTYLES = ["-", "--", "-.", ":", (0, (5, 1)), (0, (3, 1, 1, 1, 1, 1)), (0, (1, 1))]

RC = {
    "pdf.fonttype": 42,
    "ps.fonttype": 42,
    "svg.hashsalt": "braidsim",
    "font.size": 8,
    "axes.labelsize": 8,
    "axes.titlesize": 8,
    "legend.fontsize": 7,
    "xtick.labelsize": 7,
    "ytick.labelsize": 7,
    "lines.linewidth": 1.2,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "grid.linewidth": 0.5,
    "figure.dpi": 100,
    "savefig.dpi": 300,
    "savefig.bbox": "tight",
    "legend.frameon": False,
}

#: single-column and double-column widths [inch]
WIDTH_1COL = 3.5
WIDTH_2COL = 7.2


@contextlib.contextmanager
def figure_style():
    """Context in which figures get the braidsim style."""
    with plt.style.context(PALETTE_STYLE), matplotlib.rc_context(RC):
        yield


def colors() -> List[str]:
    """The palette's colours (call inside figure_style())."""
    return plt.rcParams["axes.prop_cycle"].by_key()["color"]


def save_figure(fig, stem, tight: bool = True) -> List[Path]:
    """Write stem.pdf and stem.png (byte-identical on rerun); close the figure.
    `tight=False` keeps the figure's own layout (saves a second draw: 3-D figures)."""
    stem = Path(stem)
    stem.parent.mkdir(parents=True, exist_ok=True)
    # not with_suffix: a stem like "fig6_k0.025" has no suffix to replace
    pdf, png = stem.parent / (stem.name + ".pdf"), stem.parent / (stem.name + ".png")
    bbox = "tight" if tight else None
    fig.savefig(pdf, metadata={"CreationDate": None, "Creator": None, "Producer": None}, bbox_inches=bbox)
    fig.savefig(png, metadata={"Software": None}, bbox_inches=bbox)
    plt.close(fig)
    return [pdf, png]
