# The current default against the real mass, as ensembles of ten (docs/performance.md §29).
# The quick stent's default scene (configs/scenes/deploy_quick.yaml: mass scaling 100,
# damping_mass: real, relax_max_s 0.2) with the stent held by the pusher, as in the
# ensembles of ensemble_quick.yaml (with the paper's free ends the real mass's stent is
# carried away by the catheter, so a free-end run has no mass-scaling limit to converge to:
# section 24.4), against the same scene at the real mass (mass scaling 1), each run with
# ten stability factors 0.775 ... 0.82 (every step scaled by at most 3.1 %: a perturbation,
# not a change of the physics; sf0p80 is the default's own).  ensemble_quick.yaml ran five
# of them (0.78 ... 0.82) as its ms1 and ms100psi1 settings, before the catheter's extended
# withdrawal (section 28.4) and the continuous end sections (section 26.2); this study
# re-runs those and adds five more.  At kappa = 0 also mass scaling 10 (the scene's damping on
# the real masses), a step between the two (section 29.3).
# Case names <group>_<setting>-<member> (analysis/scripts/ensemble.py).
# Run: make ensemble-default-study (50 deployments, ~95 min on 2 cores;
# results/ensemble_default/).
sweep: ensemble_default
bin_dir: build/bin
analysis_dir: analysis
stent: configs/stents/quick.yaml
artery: configs/arteries/curved.yaml
curvatures_per_mm: []
share_crimp: false
cases:
- {name: k0p094_ms1-sf0p775, curvature_per_mm: 0.094, scene_overrides: {solver: {mass_scaling: 1, integrator: {stability_factor: 0.775}}}}
- {name: k0p094_ms1-sf0p78, curvature_per_mm: 0.094, scene_overrides: {solver: {mass_scaling: 1, integrator: {stability_factor: 0.78}}}}
- {name: k0p094_ms1-sf0p785, curvature_per_mm: 0.094, scene_overrides: {solver: {mass_scaling: 1, integrator: {stability_factor: 0.785}}}}
- {name: k0p094_ms1-sf0p79, curvature_per_mm: 0.094, scene_overrides: {solver: {mass_scaling: 1, integrator: {stability_factor: 0.79}}}}
- {name: k0p094_ms1-sf0p795, curvature_per_mm: 0.094, scene_overrides: {solver: {mass_scaling: 1, integrator: {stability_factor: 0.795}}}}
- {name: k0p094_ms1-sf0p80, curvature_per_mm: 0.094, scene_overrides: {solver: {mass_scaling: 1}}}
- {name: k0p094_ms1-sf0p805, curvature_per_mm: 0.094, scene_overrides: {solver: {mass_scaling: 1, integrator: {stability_factor: 0.805}}}}
- {name: k0p094_ms1-sf0p81, curvature_per_mm: 0.094, scene_overrides: {solver: {mass_scaling: 1, integrator: {stability_factor: 0.81}}}}
- {name: k0p094_ms1-sf0p815, curvature_per_mm: 0.094, scene_overrides: {solver: {mass_scaling: 1, integrator: {stability_factor: 0.815}}}}
- {name: k0p094_ms1-sf0p82, curvature_per_mm: 0.094, scene_overrides: {solver: {mass_scaling: 1, integrator: {stability_factor: 0.82}}}}
- {name: k0_ms1-sf0p775, curvature_per_mm: 0.0, scene_overrides: {solver: {mass_scaling: 1, integrator: {stability_factor: 0.775}}}}
- {name: k0_ms1-sf0p78, curvature_per_mm: 0.0, scene_overrides: {solver: {mass_scaling: 1, integrator: {stability_factor: 0.78}}}}
- {name: k0_ms1-sf0p785, curvature_per_mm: 0.0, scene_overrides: {solver: {mass_scaling: 1, integrator: {stability_factor: 0.785}}}}
- {name: k0_ms1-sf0p79, curvature_per_mm: 0.0, scene_overrides: {solver: {mass_scaling: 1, integrator: {stability_factor: 0.79}}}}
- {name: k0_ms1-sf0p795, curvature_per_mm: 0.0, scene_overrides: {solver: {mass_scaling: 1, integrator: {stability_factor: 0.795}}}}
- {name: k0_ms1-sf0p80, curvature_per_mm: 0.0, scene_overrides: {solver: {mass_scaling: 1}}}
- {name: k0_ms1-sf0p805, curvature_per_mm: 0.0, scene_overrides: {solver: {mass_scaling: 1, integrator: {stability_factor: 0.805}}}}
- {name: k0_ms1-sf0p81, curvature_per_mm: 0.0, scene_overrides: {solver: {mass_scaling: 1, integrator: {stability_factor: 0.81}}}}
- {name: k0_ms1-sf0p815, curvature_per_mm: 0.0, scene_overrides: {solver: {mass_scaling: 1, integrator: {stability_factor: 0.815}}}}
- {name: k0_ms1-sf0p82, curvature_per_mm: 0.0, scene_overrides: {solver: {mass_scaling: 1, integrator: {stability_factor: 0.82}}}}
- {name: k0p094_ms100-sf0p775, curvature_per_mm: 0.094, scene_overrides: {solver: {integrator: {stability_factor: 0.775}}}}
- {name: k0p094_ms100-sf0p78, curvature_per_mm: 0.094, scene_overrides: {solver: {integrator: {stability_factor: 0.78}}}}
- {name: k0p094_ms100-sf0p785, curvature_per_mm: 0.094, scene_overrides: {solver: {integrator: {stability_factor: 0.785}}}}
- {name: k0p094_ms100-sf0p79, curvature_per_mm: 0.094, scene_overrides: {solver: {integrator: {stability_factor: 0.79}}}}
- {name: k0p094_ms100-sf0p795, curvature_per_mm: 0.094, scene_overrides: {solver: {integrator: {stability_factor: 0.795}}}}
- {name: k0p094_ms100-sf0p80, curvature_per_mm: 0.094}
- {name: k0p094_ms100-sf0p805, curvature_per_mm: 0.094, scene_overrides: {solver: {integrator: {stability_factor: 0.805}}}}
- {name: k0p094_ms100-sf0p81, curvature_per_mm: 0.094, scene_overrides: {solver: {integrator: {stability_factor: 0.81}}}}
- {name: k0p094_ms100-sf0p815, curvature_per_mm: 0.094, scene_overrides: {solver: {integrator: {stability_factor: 0.815}}}}
- {name: k0p094_ms100-sf0p82, curvature_per_mm: 0.094, scene_overrides: {solver: {integrator: {stability_factor: 0.82}}}}
- {name: k0_ms100-sf0p775, curvature_per_mm: 0.0, scene_overrides: {solver: {integrator: {stability_factor: 0.775}}}}
- {name: k0_ms100-sf0p78, curvature_per_mm: 0.0, scene_overrides: {solver: {integrator: {stability_factor: 0.78}}}}
- {name: k0_ms100-sf0p785, curvature_per_mm: 0.0, scene_overrides: {solver: {integrator: {stability_factor: 0.785}}}}
- {name: k0_ms100-sf0p79, curvature_per_mm: 0.0, scene_overrides: {solver: {integrator: {stability_factor: 0.79}}}}
- {name: k0_ms100-sf0p795, curvature_per_mm: 0.0, scene_overrides: {solver: {integrator: {stability_factor: 0.795}}}}
- {name: k0_ms100-sf0p80, curvature_per_mm: 0.0}
- {name: k0_ms100-sf0p805, curvature_per_mm: 0.0, scene_overrides: {solver: {integrator: {stability_factor: 0.805}}}}
- {name: k0_ms100-sf0p81, curvature_per_mm: 0.0, scene_overrides: {solver: {integrator: {stability_factor: 0.81}}}}
- {name: k0_ms100-sf0p815, curvature_per_mm: 0.0, scene_overrides: {solver: {integrator: {stability_factor: 0.815}}}}
- {name: k0_ms100-sf0p82, curvature_per_mm: 0.0, scene_overrides: {solver: {integrator: {stability_factor: 0.82}}}}
- {name: k0_ms10-sf0p775, curvature_per_mm: 0.0, scene_overrides: {solver: {mass_scaling: 10, integrator: {stability_factor: 0.775}}}}
- {name: k0_ms10-sf0p78, curvature_per_mm: 0.0, scene_overrides: {solver: {mass_scaling: 10, integrator: {stability_factor: 0.78}}}}
- {name: k0_ms10-sf0p785, curvature_per_mm: 0.0, scene_overrides: {solver: {mass_scaling: 10, integrator: {stability_factor: 0.785}}}}
- {name: k0_ms10-sf0p79, curvature_per_mm: 0.0, scene_overrides: {solver: {mass_scaling: 10, integrator: {stability_factor: 0.79}}}}
- {name: k0_ms10-sf0p795, curvature_per_mm: 0.0, scene_overrides: {solver: {mass_scaling: 10, integrator: {stability_factor: 0.795}}}}
- {name: k0_ms10-sf0p80, curvature_per_mm: 0.0, scene_overrides: {solver: {mass_scaling: 10}}}
- {name: k0_ms10-sf0p805, curvature_per_mm: 0.0, scene_overrides: {solver: {mass_scaling: 10, integrator: {stability_factor: 0.805}}}}
- {name: k0_ms10-sf0p81, curvature_per_mm: 0.0, scene_overrides: {solver: {mass_scaling: 10, integrator: {stability_factor: 0.81}}}}
- {name: k0_ms10-sf0p815, curvature_per_mm: 0.0, scene_overrides: {solver: {mass_scaling: 10, integrator: {stability_factor: 0.815}}}}
- {name: k0_ms10-sf0p82, curvature_per_mm: 0.0, scene_overrides: {solver: {mass_scaling: 10, integrator: {stability_factor: 0.82}}}}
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
