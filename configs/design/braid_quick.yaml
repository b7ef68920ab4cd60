# Design study (docs/bench_tests.md "Design study"): does a higher braid angle, more
# wires or a thicker wire avoid flattening?  Every stent of configs/design/stents/ (the
# quick stent with one design parameter changed) is deployed into the artery of
# curvature 0.094/mm and put through the radial-force and flexural bench tests; one
# case changes the wire-wire friction instead.  The report's design figure sets the
# deployment flatness beside the bench numbers.  Cost: ~6 x 5 min on 2 cores.
#   make design        (= snakemake -s workflow/Snakefile --configfile configs/design/braid_quick.yaml -c2)
sweep: design_quick
bin_dir: build/bin
analysis_dir: analysis
stent: configs/design/stents/b45.yaml
artery: configs/arteries/curved.yaml
curvatures_per_mm: []
cases:
  - {name: b35, stent: configs/design/stents/b35.yaml, curvature_per_mm: 0.094}
  - {name: b45, stent: configs/design/stents/b45.yaml, curvature_per_mm: 0.094}
  - {name: b55, stent: configs/design/stents/b55.yaml, curvature_per_mm: 0.094}
  - {name: b65, stent: configs/design/stents/b65.yaml, curvature_per_mm: 0.094}
  - {name: w16, stent: configs/design/stents/w16.yaml, curvature_per_mm: 0.094}
  - {name: d50, stent: configs/design/stents/d50.yaml, curvature_per_mm: 0.094}
  - name: b45_mu0p4               # wire-wire friction halved (paper: 0.8)
    stent: configs/design/stents/b45.yaml
    curvature_per_mm: 0.094
    scene_overrides: {contact: {wire_wire: {mu_stick: 0.4}}}
sdf:
  cell_mm: 1.0
  padding_mm: 3.0
  source_generated: tube
  source_user: mesh
scene: configs/scenes/deploy_quick.yaml
scene_overrides: {}
bench_tests:
  radial_force: configs/bench/radial_force_quick.yaml
  flexural: configs/bench/flexural_quick.yaml
post:
  station_spacing_mm: 0.5
  bin_mm: 0.5
