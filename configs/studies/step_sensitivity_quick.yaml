# Step sensitivity of the quick stent (docs/performance.md section 6): how far the
# quantities of interest move when only the time step changes.  Every case is the
# default scene (configs/scenes/deploy_quick.yaml) with another stability factor:
# 0.79-0.815 move every step by at most 1.9 % (perturbations, not changes of the physics;
# five samples of the floor at k = 0, one at 0.094/mm), 0.9 and 0.95 are candidate
# defaults.  <k>_ref is the default itself (stability factor 0.8), so the work-precision
# analysis reports the SPREAD against the default, not an error against a converged
# solution: the spread of the perturbations is the floor below which no setting's
# difference means anything.
# Run: make step-sensitivity (12 deployments, ~8 min on 2 cores; results/step_sens_quick/).
sweep: step_sens_quick
bin_dir: build/bin
analysis_dir: analysis
stent: configs/stents/quick.yaml
artery: configs/arteries/curved.yaml
curvatures_per_mm: []
cases:
- {name: k0_ref, curvature_per_mm: 0.0}
- {name: k0_sf0p79, curvature_per_mm: 0.0, scene_overrides: {solver: {integrator: {stability_factor: 0.79}}}}
- {name: k0_sf0p795, curvature_per_mm: 0.0, scene_overrides: {solver: {integrator: {stability_factor: 0.795}}}}
- {name: k0_sf0p805, curvature_per_mm: 0.0, scene_overrides: {solver: {integrator: {stability_factor: 0.805}}}}
- {name: k0_sf0p81, curvature_per_mm: 0.0, scene_overrides: {solver: {integrator: {stability_factor: 0.81}}}}
- {name: k0_sf0p815, curvature_per_mm: 0.0, scene_overrides: {solver: {integrator: {stability_factor: 0.815}}}}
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
