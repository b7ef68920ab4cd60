# The kink shares with their gradient (contact.wire_wire.share_gradient: true, docs/model_contact.md;
# docs/performance.md §23, §30.5) in the ensembles of ensemble_default.yaml: the quick stent's
# default scene (mass scaling 100, damping on the real masses) against the real mass, both with
# the pusher, at kappa = 0 and 0.094, six stability factors each (0.775 ... 0.82: perturbations).
# The question (docs/performance.md §34.5): with the default rule the real mass's runs are several
# states (a proximal end that jams in 3 of 10 runs at kappa = 0, a landing position that scatters
# over 7 mm at 0.094, section 29.2), and one of them never relaxed, fed by the rule's
# non-conservative work (section 30.5).  Does a rule whose force is the gradient of its energy
# make the real mass one state, and the default nearer to it?
# Case names <group>_<setting>-<member> (analysis/scripts/ensemble.py).
# Run: make ensemble-share-gradient-study (24 deployments, 111 min on 2 cores beside another study;
# results/ensemble_share_gradient/).  Results: docs/performance.md §34.5 (the real mass relaxes in every run
# with the gradient, but still jams and lands anywhere).
sweep: ensemble_share_gradient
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
sdf:
  cell_mm: 1.0
  padding_mm: 3.0
  source_generated: tube
  source_user: mesh
scene: configs/scenes/deploy_quick.yaml
scene_overrides:
  procedure: {pusher: true}
  contact: {wire_wire: {share_gradient: true}}
post:
  station_spacing_mm: 0.5
  bin_mm: 0.5
