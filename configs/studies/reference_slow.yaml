# Is the real-mass reference quasi-static?  The procedure is quasi-static in the paper
# (SPEC.md), and inertia enters a run as (mass scaling) / (duration)^2: the default (mass
# scaling 100, crimp/bend/deploy 0.04/0.03/0.05 s) against the real mass with every phase
# twice as slow (0.08/0.06/0.10 s: four times less inertia than the real-mass reference of
# ensemble_default.yaml), the quick stent with the pusher at kappa = 0, four stability
# factors each (perturbations).  If the real mass's jammed ends and its landing 8 mm distal
# of the default's (docs/performance.md §29.2) are inertia, they move here.
# Case names <group>_<setting>-<member> (analysis/scripts/ensemble.py).
# Run: make reference-slow-study (8 deployments, 72 min on 2 cores beside another study;
# results/reference_slow/).  Results: docs/performance.md §34.4.
sweep: reference_slow
bin_dir: build/bin
analysis_dir: analysis
stent: configs/stents/quick.yaml
artery: configs/arteries/curved.yaml
curvatures_per_mm: []
share_crimp: false
cases:
- {name: k0_ms1slow-sf0p78, curvature_per_mm: 0.0, scene_overrides: {procedure: {crimp_duration_s: 0.08, bend_duration_s: 0.06, deploy_duration_s: 0.10}, solver: {mass_scaling: 1, integrator: {stability_factor: 0.78}}}}
- {name: k0_ms1slow-sf0p79, curvature_per_mm: 0.0, scene_overrides: {procedure: {crimp_duration_s: 0.08, bend_duration_s: 0.06, deploy_duration_s: 0.10}, solver: {mass_scaling: 1, integrator: {stability_factor: 0.79}}}}
- {name: k0_ms1slow-sf0p8, curvature_per_mm: 0.0, scene_overrides: {procedure: {crimp_duration_s: 0.08, bend_duration_s: 0.06, deploy_duration_s: 0.10}, solver: {mass_scaling: 1, integrator: {stability_factor: 0.8}}}}
- {name: k0_ms1slow-sf0p81, curvature_per_mm: 0.0, scene_overrides: {procedure: {crimp_duration_s: 0.08, bend_duration_s: 0.06, deploy_duration_s: 0.10}, solver: {mass_scaling: 1, integrator: {stability_factor: 0.81}}}}
- {name: k0_ms100-sf0p78, curvature_per_mm: 0.0, scene_overrides: {solver: {integrator: {stability_factor: 0.78}}}}
- {name: k0_ms100-sf0p79, curvature_per_mm: 0.0, scene_overrides: {solver: {integrator: {stability_factor: 0.79}}}}
- {name: k0_ms100-sf0p8, curvature_per_mm: 0.0, scene_overrides: {solver: {integrator: {stability_factor: 0.8}}}}
- {name: k0_ms100-sf0p81, curvature_per_mm: 0.0, scene_overrides: {solver: {integrator: {stability_factor: 0.81}}}}
sdf:
  cell_mm: 1.0
  padding_mm: 3.0
  source_generated: tube
  source_user: mesh
scene: configs/scenes/deploy_quick.yaml
scene_overrides:
  procedure: {pusher: true}
post:
  station_spacing_mm: 0.5
  bin_mm: 0.5
