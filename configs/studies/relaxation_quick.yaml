# The relaxation criterion of the quick stent (docs/performance.md section 26): how far the
# quantities of interest move between the relaxation's end at a looser criterion and at
# a stricter one.  Every case is the default scene (configs/scenes/deploy_quick.yaml)
# relaxed on to a 10x stricter criterion, 1e-7 (relax_max_s 0.4 s as the bound), with a
# frame at the first history row below each of the looser ratios 1e-5, 3e-6 and 1e-6 (the
# default): each such frame is bitwise the final frame of the run with that criterion, so
# one run per curvature gives every criterion's answer on one trajectory, with no
# perturbation floor between them.  The analysis compares each frame with the run's final
# one: analysis/scripts/relaxation.py results/relax_quick.
# Run: make relaxation-study (4 deployments, ~4 min on 2 cores; results/relax_quick/).
sweep: relax_quick
bin_dir: build/bin
analysis_dir: analysis
stent: configs/stents/quick.yaml
artery: configs/arteries/curved.yaml
curvatures_per_mm: [0.0, 0.05, 0.094]
cases:
# the flattened case relaxed on to 1e-8: how far 1e-7 itself is (the end-diameter jump this study first
# showed between 1e-6 and 1e-7 was the former end-section definition's, docs/performance.md §26.2)
- {name: k0p094_to1e-8, curvature_per_mm: 0.094, scene_overrides: {procedure: {relax_real_kinetic_ratio: 1.0e-8},
   output: {frames_at_relax_kinetic_ratio: [1.0e-5, 3.0e-6, 1.0e-6, 1.0e-7]}}}
scene_overrides:
  procedure: {relax_real_kinetic_ratio: 1.0e-7, relax_max_s: 0.4}
  output: {frames_at_relax_kinetic_ratio: [1.0e-5, 3.0e-6, 1.0e-6]}
sdf:
  cell_mm: 1.0
  padding_mm: 3.0
  source_generated: tube
  source_user: mesh
scene: configs/scenes/deploy_quick.yaml
post:
  station_spacing_mm: 0.5
  bin_mm: 0.5
