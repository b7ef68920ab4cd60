# The paper's sweep: 24-wire stent at the paper's resolution, the seven curvatures of
# the paper, SDF cell 1 mm.  `make paper` runs it into results/paper/.
# Keys: workflow/schemas/config.schema.json.  Guide: docs/workflow.md.
sweep: paper
bin_dir: build/bin
analysis_dir: analysis
stent: configs/stents/paper.yaml
artery: configs/arteries/curved.yaml
curvatures_per_mm: [0.0, 0.025, 0.05, 0.063, 0.076, 0.087, 0.094]
cases: []
sdf:
  cell_mm: 1.0
  padding_mm: 3.0
  source_generated: tube
  source_user: mesh
scene: configs/scenes/deploy_paper.yaml
scene_overrides: {}
bench_tests:                              # virtual bench tests of the stent (docs/bench_tests.md)
  radial_force: configs/bench/radial_force_paper.yaml
  flexural: configs/bench/flexural_paper.yaml
post:
  station_spacing_mm: 0.5
  bin_mm: 0.5
