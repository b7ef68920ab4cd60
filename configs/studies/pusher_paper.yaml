# Work-precision of the paper stent (24 wires x 214 elements) with the pusher
# (docs/performance.md section 13; docs/deployment.md "The pusher").  The quick-stent
# study (pusher_quick.yaml, section 12) found the default numerical settings within 3 %
# of a real-mass reference at kappa = 0 once the SDF cell is 0.5 mm; this study asks how
# far that carries to the paper's resolution.  A real-mass run of the paper stent would
# take about 10 M steps (hours on this machine), so the lowest mass scaling here is 10
# (kappa = 0) and 25 (kappa = 0.094): the cases measure the spread of the paper stent's
# answer under the knobs that mattered for the quick stent, not the distance to a
# converged reference.
# <k>_free is the paper sweep's own case (free ends, SDF cell 1 mm).
# Run: make pusher-paper-study (9 deployments, ~2 h on 2 cores; results/pusher_paper/).
sweep: pusher_paper
bin_dir: build/bin
analysis_dir: analysis
stent: configs/stents/paper.yaml
artery: configs/arteries/curved.yaml
curvatures_per_mm: []
cases:
- {name: k0_free, curvature_per_mm: 0.0, scene_overrides: {procedure: {pusher: false}}}
- {name: k0_default, curvature_per_mm: 0.0}
- {name: k0_sdf0p5, curvature_per_mm: 0.0, sdf_cell_mm: 0.5}
- {name: k0_ms25sdf0p5, curvature_per_mm: 0.0, sdf_cell_mm: 0.5, scene_overrides: {solver: {mass_scaling: 25}}}
- {name: k0_ms10sdf0p5, curvature_per_mm: 0.0, sdf_cell_mm: 0.5, scene_overrides: {solver: {mass_scaling: 10}}}
- {name: k0p094_free, curvature_per_mm: 0.094, scene_overrides: {procedure: {pusher: false}}}
- {name: k0p094_default, curvature_per_mm: 0.094}
- {name: k0p094_sdf0p5, curvature_per_mm: 0.094, sdf_cell_mm: 0.5}
- {name: k0p094_ms25sdf0p5, curvature_per_mm: 0.094, sdf_cell_mm: 0.5, scene_overrides: {solver: {mass_scaling: 25}}}
sdf:
  cell_mm: 1.0
  padding_mm: 3.0
  source_generated: tube
  source_user: mesh
scene: configs/scenes/deploy_paper.yaml
scene_overrides:
  procedure: {pusher: true}
post:
  station_spacing_mm: 0.5
  bin_mm: 0.5
