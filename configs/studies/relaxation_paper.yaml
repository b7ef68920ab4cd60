# The relaxation criterion of the paper stent at the flattening curvature (docs/performance.md
# section 26): the default scene (configs/scenes/deploy_paper.yaml) relaxed on to 1e-7
# (relax_max_s 0.4 s as the bound) with a frame at the first history row below each of
# 1e-5, 3e-6 and 1e-6 (see configs/studies/relaxation_quick.yaml: each frame is bitwise
# the final frame of the run with that criterion).
# Run: make relaxation-study (with the quick study; this case ~20-30 min on one core;
# results/relax_paper/).
sweep: relax_paper
bin_dir: build/bin
analysis_dir: analysis
stent: configs/stents/paper.yaml
artery: configs/arteries/curved.yaml
curvatures_per_mm: [0.094]
cases: []
sdf:
  cell_mm: 1.0
  padding_mm: 3.0
  source_generated: tube
  source_user: mesh
scene: configs/scenes/deploy_paper.yaml
scene_overrides:
  procedure: {relax_real_kinetic_ratio: 1.0e-7, relax_max_s: 0.4}
  output: {frames_at_relax_kinetic_ratio: [1.0e-5, 3.0e-6, 1.0e-6]}
post:
  station_spacing_mm: 0.5
  bin_mm: 0.5
