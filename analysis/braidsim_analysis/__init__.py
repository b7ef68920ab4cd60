"""braidsim analysis: figures and ParaView export for braidsim results.

Run under Debian's interpreter, /usr/bin/python3 (it has numpy, h5py, matplotlib, meshio).

Modules:
    files      load_post, load_summary, Sim — readers of braid-post / braid-sim files
    sweep      Case, load_sweep, representative_cases — a sweep = a list of cases
    figures    the six sweep figures; sweep_figures(cases, outdir) draws them all
    paraview   export_paraview(sim, outdir, post) — VTU per frame + .pvd series
    style      the shared publication style and byte-identical saving
    synthetic  tiny synthetic results with known answers (tests, demos)

Definitions and file layouts: docs/postprocessing.md.
"""

__version__ = "0.1.0"
