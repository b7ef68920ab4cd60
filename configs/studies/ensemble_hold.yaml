# The delivery wire's grip on the stent's proximal end (procedure.hold_proximal_mm: 1.0,
# docs/deployment.md "The grip"; docs/performance.md §35) in the ensembles of
# ensemble_default.yaml: the quick stent's default scene (mass scaling 100, damping on the real
# masses) against the real mass, both with the pusher and the grip, at kappa = 0 and 0.094, six
# stability factors each (0.775 ... 0.82: perturbations), and at kappa = 0 the real mass with
# every phase twice as slow (0.08 / 0.06 / 0.10 s), four stability factors, as in
# reference_slow.yaml, and mass scaling 10 between the two (six each).  The question: with the pusher alone the landing has no quasi-static
# limit (the real-mass stent slides out of the flared tip, farther the slower it goes, §34.4);
# does a grip that holds the proximal end until the tip passes it define the landing by the
# procedure, so that the default's end diameters have a converged reference?
# Case names <group>_<setting>-<member> (analysis/scripts/ensemble.py).
# Run: make ensemble-hold-study (40 deployments; results/ensemble_hold/).
sweep: ensemble_hold
bin_dir: build/bin
analysis_dir: analysis
stent: configs/stents/quick.yaml
artery: configs/arteries/curved.yaml
curvatures_per_mm: []
share_crimp: false
cases:
- {name: k0p094_ms1-sf0p775, curvature_per_mm: 0.094, scene_overrides: {solver: {mass_scaling: 1, integrator: {stability_factor: 0.775}}}}
- {name: k0p094_ms1-sf0p785, curvature_per_mm: 0.094, scene_overrides: {solver: {mass_scaling: 1, integrator: {stability_factor: 0.785}}}}
- {name: k0p094_ms1-sf0p795, curvature_per_mm: 0.094, scene_overrides: {solver: {mass_scaling: 1, integrator: {stability_factor: 0.795}}}}
- {name: k0p094_ms1-sf0p805, curvature_per_mm: 0.094, scene_overrides: {solver: {mass_scaling: 1, integrator: {stability_factor: 0.805}}}}
- {name: k0p094_ms1-sf0p815, curvature_per_mm: 0.094, scene_overrides: {solver: {mass_scaling: 1, integrator: {stability_factor: 0.815}}}}
- {name: k0p094_ms1-sf0p82, curvature_per_mm: 0.094, scene_overrides: {solver: {mass_scaling: 1, integrator: {stability_factor: 0.82}}}}
- {name: k0_ms1-sf0p775, curvature_per_mm: 0.0, scene_overrides: {solver: {mass_scaling: 1, integrator: {stability_factor: 0.775}}}}
- {name: k0_ms1-sf0p785, curvature_per_mm: 0.0, scene_overrides: {solver: {mass_scaling: 1, integrator: {stability_factor: 0.785}}}}
- {name: k0_ms1-sf0p795, curvature_per_mm: 0.0, scene_overrides: {solver: {mass_scaling: 1, integrator: {stability_factor: 0.795}}}}
- {name: k0_ms1-sf0p805, curvature_per_mm: 0.0, scene_overrides: {solver: {mass_scaling: 1, integrator: {stability_factor: 0.805}}}}
- {name: k0_ms1-sf0p815, curvature_per_mm: 0.0, scene_overrides: {solver: {mass_scaling: 1, integrator: {stability_factor: 0.815}}}}
- {name: k0_ms1-sf0p82, curvature_per_mm: 0.0, scene_overrides: {solver: {mass_scaling: 1, integrator: {stability_factor: 0.82}}}}
- {name: k0p094_ms100-sf0p775, curvature_per_mm: 0.094, scene_overrides: {solver: {integrator: {stability_factor: 0.775}}}}
- {name: k0p094_ms100-sf0p785, curvature_per_mm: 0.094, scene_overrides: {solver: {integrator: {stability_factor: 0.785}}}}
- {name: k0p094_ms100-sf0p795, curvature_per_mm: 0.094, scene_overrides: {solver: {integrator: {stability_factor: 0.795}}}}
- {name: k0p094_ms100-sf0p805, curvature_per_mm: 0.094, scene_overrides: {solver: {integrator: {stability_factor: 0.805}}}}
- {name: k0p094_ms100-sf0p815, curvature_per_mm: 0.094, scene_overrides: {solver: {integrator: {stability_factor: 0.815}}}}
- {name: k0p094_ms100-sf0p82, curvature_per_mm: 0.094, scene_overrides: {solver: {integrator: {stability_factor: 0.82}}}}
- {name: k0_ms100-sf0p775, curvature_per_mm: 0.0, scene_overrides: {solver: {integrator: {stability_factor: 0.775}}}}
- {name: k0_ms100-sf0p785, curvature_per_mm: 0.0, scene_overrides: {solver: {integrator: {stability_factor: 0.785}}}}
- {name: k0_ms100-sf0p795, curvature_per_mm: 0.0, scene_overrides: {solver: {integrator: {stability_factor: 0.795}}}}
- {name: k0_ms100-sf0p805, curvature_per_mm: 0.0, scene_overrides: {solver: {integrator: {stability_factor: 0.805}}}}
- {name: k0_ms100-sf0p815, curvature_per_mm: 0.0, scene_overrides: {solver: {integrator: {stability_factor: 0.815}}}}
- {name: k0_ms100-sf0p82, curvature_per_mm: 0.0, scene_overrides: {solver: {integrator: {stability_factor: 0.82}}}}
- {name: k0_ms1slow-sf0p78, curvature_per_mm: 0.0, scene_overrides: {procedure: {crimp_duration_s: 0.08, bend_duration_s: 0.06, deploy_duration_s: 0.10}, solver: {mass_scaling: 1, integrator: {stability_factor: 0.78}}}}
- {name: k0_ms1slow-sf0p79, curvature_per_mm: 0.0, scene_overrides: {procedure: {crimp_duration_s: 0.08, bend_duration_s: 0.06, deploy_duration_s: 0.10}, solver: {mass_scaling: 1, integrator: {stability_factor: 0.79}}}}
- {name: k0_ms1slow-sf0p8, curvature_per_mm: 0.0, scene_overrides: {procedure: {crimp_duration_s: 0.08, bend_duration_s: 0.06, deploy_duration_s: 0.10}, solver: {mass_scaling: 1, integrator: {stability_factor: 0.8}}}}
- {name: k0_ms1slow-sf0p81, curvature_per_mm: 0.0, scene_overrides: {procedure: {crimp_duration_s: 0.08, bend_duration_s: 0.06, deploy_duration_s: 0.10}, solver: {mass_scaling: 1, integrator: {stability_factor: 0.81}}}}
- {name: k0p094_ms10-sf0p775, curvature_per_mm: 0.094, scene_overrides: {solver: {mass_scaling: 10, integrator: {stability_factor: 0.775}}}}
- {name: k0p094_ms10-sf0p785, curvature_per_mm: 0.094, scene_overrides: {solver: {mass_scaling: 10, integrator: {stability_factor: 0.785}}}}
- {name: k0p094_ms10-sf0p795, curvature_per_mm: 0.094, scene_overrides: {solver: {mass_scaling: 10, integrator: {stability_factor: 0.795}}}}
- {name: k0p094_ms10-sf0p805, curvature_per_mm: 0.094, scene_overrides: {solver: {mass_scaling: 10, integrator: {stability_factor: 0.805}}}}
- {name: k0p094_ms10-sf0p815, curvature_per_mm: 0.094, scene_overrides: {solver: {mass_scaling: 10, integrator: {stability_factor: 0.815}}}}
- {name: k0p094_ms10-sf0p82, curvature_per_mm: 0.094, scene_overrides: {solver: {mass_scaling: 10, integrator: {stability_factor: 0.82}}}}
- {name: k0_ms10-sf0p775, curvature_per_mm: 0.0, scene_overrides: {solver: {mass_scaling: 10, integrator: {stability_factor: 0.775}}}}
- {name: k0_ms10-sf0p785, curvature_per_mm: 0.0, scene_overrides: {solver: {mass_scaling: 10, integrator: {stability_factor: 0.785}}}}
- {name: k0_ms10-sf0p795, curvature_per_mm: 0.0, scene_overrides: {solver: {mass_scaling: 10, integrator: {stability_factor: 0.795}}}}
- {name: k0_ms10-sf0p805, curvature_per_mm: 0.0, scene_overrides: {solver: {mass_scaling: 10, integrator: {stability_factor: 0.805}}}}
- {name: k0_ms10-sf0p815, curvature_per_mm: 0.0, scene_overrides: {solver: {mass_scaling: 10, integrator: {stability_factor: 0.815}}}}
- {name: k0_ms10-sf0p82, curvature_per_mm: 0.0, scene_overrides: {solver: {mass_scaling: 10, integrator: {stability_factor: 0.82}}}}
sdf:
  cell_mm: 1.0
  padding_mm: 3.0
  source_generated: tube
  source_user: mesh
scene: configs/scenes/deploy_quick.yaml
scene_overrides:
  procedure: {pusher: true, hold_proximal_mm: 1.0}
post:
  station_spacing_mm: 0.5
  bin_mm: 0.5
