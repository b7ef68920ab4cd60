# Step sensitivity of the quick stent (docs/performance.md section 6): how far the
# quantities of interest move when only the time step changes.  Every case is the
# default scene (configs/scenes/deploy_quick.yaml) with another stability factor: 0.81
# moves every step by 1.25 % (a perturbation, not a change of the physics), 0.9 and 0.95
# are candidate defaults.  <k>_ref is the default itself (stability factor 0.8), so the
# work-precision analysis reports the SPREAD against the default, not an error against a
# converged solution: the spread of sf0p81 is the floor below which no setting's
# difference means anything.
# Run: make step-sensitivity (6 + 2 deployments; results/step_sens_quick/).
sweep: step_sens_quick
bin_dir: build/bin
analysis_dir: analysis
stent: configs/stents/quick.yaml
artery: configs/arteries/curved.yaml
curvatures_per_mm: []
cases:
- {name: k0_ref, curvature_per_mm: 0.0}
- {name: k0_sf0p81, curvature_per_mm: 0.0, scene_overrides: {solver: {integrator: {stability_factor: 0.81}}}}
- {name: k0_sf0p9, curvature_per_mm: 0.0, scene_overrides: {solver: {integrator: {stability_factor: 0.9}}}}
- {name: k0_sf0p95, curvature_per_mm: 0.0, scene_overrides: {solver: {integrator: {stability_factor: 0.95}}}}
- {name: k0p094_ref, curvature_per_mm: 0.094}
- {name: k0p094_sf0p81, curvature_per_mm: 0.094, scene_overrides: {solver: {integrator: {stability_factor: 0.81}}}}
- {name: k0p094_sf0p9, curvature_per_mm: 0.094, scene_overrides: {solver: {integrator: {stability_factor: 0.9}}}}
- {name: k0p094_sf0p95, curvature_per_mm: 0.094, scene_overrides: {solver: {integrator: {stability_factor: 0.95}}}}
sdf:
  cell_mm: 1.0
  padding_mm: 3.0
  source_generated: tube
  source_user: mesh
scene: configs/scenes/deploy_quick.yaml
scene_overrides: {}
post:
  station_spacing_mm: 0.5
  bin_mm: 0.5
