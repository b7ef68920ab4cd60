# New cases through config alone (docs/workflow.md "Adding cases"): no C++ changes, no
# workflow changes.  CI runs this sweep (tests/workflow/run.sh, step 8):
#
#   /usr/bin/python3 -m snakemake -s workflow/Snakefile --configfile configs/examples/new_cases.yaml -c 2
#
# Outputs: results/example/.  Two cases:
#   user_artery  a user's artery (surface mesh + centerline polyline, described by an
#                artery YAML of kind user-artery) with the quick stent;
#   stent16      a new stent design (configs/examples/stent_16wires.yaml) in the
#                generated curved artery at 0.05 1/mm.
sweep: example
bin_dir: build/bin
analysis_dir: analysis
stent: configs/stents/quick.yaml
artery: configs/arteries/curved.yaml
curvatures_per_mm: []            # no curvature sweep here: only the cases below
cases:
  - name: user_artery
    artery: configs/arteries/user_example.yaml   # kind user-artery: mesh + centerline
  - name: stent16
    stent: configs/examples/stent_16wires.yaml
    curvature_per_mm: 0.05
sdf:
  cell_mm: 1.0
  padding_mm: 3.0
  source_generated: tube
  source_user: mesh              # a user artery's wall is its mesh
scene: configs/scenes/deploy_quick.yaml
scene_overrides: {}
post:
  station_spacing_mm: 0.5
  bin_mm: 0.5
