# Why the quick stent stays flat after release in the 0.094/mm bend (docs/deployment.md,
# "The flattened state at 0.094/mm"): the default deployment against one change each
# that would undo an artefact if it were one — no wire-wire friction (a friction lock),
# a 5x and 15x longer relaxation (slow re-expansion), a wider crimp (the 0.7 mm catheter) — and
# the straight case.  `make flattening` runs it and checks wire-wire interpenetration and
# crossing order in every frame (analysis/scripts/contact_check.py).
# Keys: workflow/schemas/config.schema.json.
sweep: flat_quick
bin_dir: build/bin
analysis_dir: analysis
stent: configs/stents/quick.yaml
artery: configs/arteries/curved.yaml
curvatures_per_mm: []
cases:
- {name: k0_default, curvature_per_mm: 0.0}
- {name: k0p094_default, curvature_per_mm: 0.094}
- name: k0p094_mu0
  curvature_per_mm: 0.094
  scene_overrides:
    contact:
      wire_wire: {mu_stick: 0.0}
- name: k0p094_relax0p1                    # relaxation 0.1 s instead of <= 0.02 s
  curvature_per_mm: 0.094
  scene_overrides:
    procedure: {relax_max_s: 0.1, relax_real_kinetic_ratio: 1.0e-14}   # the full time: no early stop
- name: k0p094_relax0p3
  curvature_per_mm: 0.094
  scene_overrides:
    procedure: {relax_max_s: 0.3, relax_real_kinetic_ratio: 1.0e-14}
- name: k0p094_cath1p2
  curvature_per_mm: 0.094
  scene_overrides:
    catheter: {crimped_diameter_mm: 1.2}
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
