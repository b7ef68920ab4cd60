# Work-precision study of the quick stent (issue: fast and accurate; docs/performance.md).
# A sweep like configs/quick.yaml whose cases each change one knob of the default
# (configs/scenes/deploy_quick.yaml) that trades run time for accuracy; <k>_ref is the
# converged reference (mass scaling 10, phases twice as long, tolerance 1e-4, SDF cell
# 0.5 mm).  Case names: k0p094_<variant>, k0_<variant> ('p' for the decimal point).
# Run: make bench (or snakemake -s workflow/Snakefile --configfile this -c2); the
# analysis (analysis/scripts/work_precision.py) writes results/bench/work_precision_*.
sweep: wp_quick
bin_dir: build/bin
analysis_dir: analysis
stent: configs/stents/quick.yaml
artery: configs/arteries/curved.yaml
curvatures_per_mm: []
cases:
- {name: k0p094_default, curvature_per_mm: 0.094}
- name: k0p094_ref
  curvature_per_mm: 0.094
  sdf_cell_mm: 0.5
  scene_overrides:
    solver:
      mass_scaling: 10
      integrator: {tolerance: 0.0001}
    procedure: {crimp_duration_s: 0.08, bend_duration_s: 0.06, deploy_duration_s: 0.1}
- name: k0p094_ms25
  curvature_per_mm: 0.094
  scene_overrides:
    solver: {mass_scaling: 25}
- name: k0p094_ms400
  curvature_per_mm: 0.094
  scene_overrides:
    solver: {mass_scaling: 400}
- name: k0p094_dur0p5
  curvature_per_mm: 0.094
  scene_overrides:
    procedure: {crimp_duration_s: 0.02, bend_duration_s: 0.015, deploy_duration_s: 0.025}
- name: k0p094_dur2
  curvature_per_mm: 0.094
  scene_overrides:
    procedure: {crimp_duration_s: 0.08, bend_duration_s: 0.06, deploy_duration_s: 0.1}
- name: k0p094_psi50
  curvature_per_mm: 0.094
  scene_overrides:
    solver:
      integrator: {psi_per_s: 50}
- name: k0p094_psi200
  curvature_per_mm: 0.094
  scene_overrides:
    solver:
      integrator: {psi_per_s: 200}
- name: k0p094_tol1e-2
  curvature_per_mm: 0.094
  scene_overrides:
    solver:
      integrator: {tolerance: 0.01}
- name: k0p094_sphere_l2
  curvature_per_mm: 0.094
  scene_overrides:
    solver: {sphere_radius_mm: 0.2}
- {name: k0p094_el0p3, curvature_per_mm: 0.094, stent: configs/bench/work_precision/quick_el03.yaml}
- {name: k0p094_el0p6, curvature_per_mm: 0.094, stent: configs/bench/work_precision/quick_el06.yaml}
- {name: k0p094_sdf0p5, curvature_per_mm: 0.094, sdf_cell_mm: 0.5}
- {name: k0p094_sdf2, curvature_per_mm: 0.094, sdf_cell_mm: 2.0}
- name: k0p094_kn0p005
  curvature_per_mm: 0.094
  scene_overrides:
    contact:
      wire_wire: {stiffness_fraction: 0.005}
      artery: {stiffness_fraction: 0.005}
      catheter: {stiffness_fraction: 0.005}
- name: k0p094_kn0p02
  curvature_per_mm: 0.094
  scene_overrides:
    contact:
      wire_wire: {stiffness_fraction: 0.02}
      artery: {stiffness_fraction: 0.02}
      catheter: {stiffness_fraction: 0.02}
- {name: k0_default, curvature_per_mm: 0.0}
- name: k0_ref
  curvature_per_mm: 0.0
  sdf_cell_mm: 0.5
  scene_overrides:
    solver:
      mass_scaling: 10
      integrator: {tolerance: 0.0001}
    procedure: {crimp_duration_s: 0.08, bend_duration_s: 0.06, deploy_duration_s: 0.1}
- name: k0_ms400
  curvature_per_mm: 0.0
  scene_overrides:
    solver: {mass_scaling: 400}
- name: k0_dur0p5
  curvature_per_mm: 0.0
  scene_overrides:
    procedure: {crimp_duration_s: 0.02, bend_duration_s: 0.015, deploy_duration_s: 0.025}
- name: k0_sphere_l2
  curvature_per_mm: 0.0
  scene_overrides:
    solver: {sphere_radius_mm: 0.2}
sdf: {cell_mm: 1.0, padding_mm: 3.0, source_generated: tube, source_user: mesh}
scene: configs/scenes/deploy_quick.yaml
scene_overrides:                 # the study was run with the wire-radius sphere as its default
  solver: {sphere_radius_mm: 0}
post: {station_spacing_mm: 0.5, bin_mm: 0.5}
