# The quick reproduction sweep: reduced stent and scene, three curvatures.  `make` runs
# it into results/quick/ (132 s on 2 idle cores, build excluded, 2026-12-17; it is also the CI sweep).
# Keys: workflow/schemas/config.schema.json.  Guide: docs/workflow.md.
sweep: quick
bin_dir: build/bin
analysis_dir: analysis
stent: configs/stents/quick.yaml          # reduced stent (fewer wires, coarser elements)
artery: configs/arteries/curved.yaml      # straight-arc-straight, curvature set per case
curvatures_per_mm: [0.0, 0.05, 0.094]     # cases k0, k0.05, k0.094
cases: []
sdf:
  cell_mm: 1.0
  padding_mm: 3.0
  source_generated: tube
  source_user: mesh
scene: configs/scenes/deploy_quick.yaml   # the CI cost is set here (and in scene_overrides)
scene_overrides: {}
bench_tests:                              # virtual bench tests of the stent (docs/bench_tests.md)
  radial_force: configs/bench/radial_force_quick.yaml
  flexural: configs/bench/flexural_quick.yaml
post:
  station_spacing_mm: 0.5
  bin_mm: 0.5
