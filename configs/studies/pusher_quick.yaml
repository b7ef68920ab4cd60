# Work-precision of the quick stent with the pusher (docs/performance.md section 12;
# docs/deployment.md "The pusher"): every case holds the stent's proximal end during the
# pull-back (procedure.pusher: true), so the catheter cannot drag the stent and the
# mass-proportional damping is no longer what keeps it in place.  <k>_ref is the converged
# reference of configs/bench/work_precision_quick.yaml (mass scaling 10, phases twice as
# long, tolerance 1e-4, SDF cell 0.5 mm), with the pusher.  k0_sf0p79 / k0_sf0p81 sample
# the step-sensitivity floor (docs/performance.md section 6.4) in this procedure, and
# k0_ref_sf0p79 / k0_ref_ms2p5_sf0p79 the floor of the reference settings;
# <k>_free is the default without the pusher (the paper's free ends), k0_ref_free the
# reference without it, for contrast.
# Run: make pusher-study (26 deployments, ~1 h on 2 cores; results/pusher_quick/).
sweep: pusher_quick
bin_dir: build/bin
analysis_dir: analysis
stent: configs/stents/quick.yaml
artery: configs/arteries/curved.yaml
curvatures_per_mm: []
cases:
- name: k0_ref
  curvature_per_mm: 0.0
  sdf_cell_mm: 0.5
  scene_overrides:
    solver:
      mass_scaling: 10
      integrator: {tolerance: 0.0001}
    procedure: {crimp_duration_s: 0.08, bend_duration_s: 0.06, deploy_duration_s: 0.1}
- name: k0p094_ref
  curvature_per_mm: 0.094
  sdf_cell_mm: 0.5
  scene_overrides:
    solver:
      mass_scaling: 10
      integrator: {tolerance: 0.0001}
    procedure: {crimp_duration_s: 0.08, bend_duration_s: 0.06, deploy_duration_s: 0.1}
# the reference's settings with lower mass scalings, down to the real mass (1): whether
# the reference itself has converged
- name: k0_ref_ms2p5
  curvature_per_mm: 0.0
  sdf_cell_mm: 0.5
  scene_overrides:
    solver:
      mass_scaling: 2.5
      integrator: {tolerance: 0.0001}
    procedure: {crimp_duration_s: 0.08, bend_duration_s: 0.06, deploy_duration_s: 0.1}
- name: k0_ref_ms1
  curvature_per_mm: 0.0
  sdf_cell_mm: 0.5
  scene_overrides:
    solver:
      mass_scaling: 1
      integrator: {tolerance: 0.0001}
    procedure: {crimp_duration_s: 0.08, bend_duration_s: 0.06, deploy_duration_s: 0.1}
# the step-sensitivity floor of the reference settings themselves (stability factor 0.79)
- name: k0_ref_sf0p79
  curvature_per_mm: 0.0
  sdf_cell_mm: 0.5
  scene_overrides:
    solver:
      mass_scaling: 10
      integrator: {tolerance: 0.0001, stability_factor: 0.79}
    procedure: {crimp_duration_s: 0.08, bend_duration_s: 0.06, deploy_duration_s: 0.1}
- name: k0_ref_ms2p5_sf0p79
  curvature_per_mm: 0.0
  sdf_cell_mm: 0.5
  scene_overrides:
    solver:
      mass_scaling: 2.5
      integrator: {tolerance: 0.0001, stability_factor: 0.79}
    procedure: {crimp_duration_s: 0.08, bend_duration_s: 0.06, deploy_duration_s: 0.1}
- name: k0_ref_free
  curvature_per_mm: 0.0
  sdf_cell_mm: 0.5
  scene_overrides:
    solver:
      mass_scaling: 10
      integrator: {tolerance: 0.0001}
    procedure: {crimp_duration_s: 0.08, bend_duration_s: 0.06, deploy_duration_s: 0.1, pusher: false}
- {name: k0_default, curvature_per_mm: 0.0}
- {name: k0_ms10, curvature_per_mm: 0.0, scene_overrides: {solver: {mass_scaling: 10}}}
- {name: k0_sdf0p5, curvature_per_mm: 0.0, sdf_cell_mm: 0.5}
- {name: k0_sdf0p25, curvature_per_mm: 0.0, sdf_cell_mm: 0.25}
- name: k0_sdf0p5_sf0p79
  curvature_per_mm: 0.0
  sdf_cell_mm: 0.5
  scene_overrides: {solver: {integrator: {stability_factor: 0.79}}}
- {name: k0_ms25, curvature_per_mm: 0.0, scene_overrides: {solver: {mass_scaling: 25}}}
- {name: k0_ms400, curvature_per_mm: 0.0, scene_overrides: {solver: {mass_scaling: 400}}}
- name: k0_dur0p5
  curvature_per_mm: 0.0
  scene_overrides:
    procedure: {crimp_duration_s: 0.02, bend_duration_s: 0.015, deploy_duration_s: 0.025}
- name: k0_dur2
  curvature_per_mm: 0.0
  scene_overrides:
    procedure: {crimp_duration_s: 0.08, bend_duration_s: 0.06, deploy_duration_s: 0.1}
- {name: k0_sf0p79, curvature_per_mm: 0.0, scene_overrides: {solver: {integrator: {stability_factor: 0.79}}}}
- {name: k0_sf0p81, curvature_per_mm: 0.0, scene_overrides: {solver: {integrator: {stability_factor: 0.81}}}}
- {name: k0_free, curvature_per_mm: 0.0, scene_overrides: {procedure: {pusher: false}}}
- name: k0p094_ref_ms2p5
  curvature_per_mm: 0.094
  sdf_cell_mm: 0.5
  scene_overrides:
    solver:
      mass_scaling: 2.5
      integrator: {tolerance: 0.0001}
    procedure: {crimp_duration_s: 0.08, bend_duration_s: 0.06, deploy_duration_s: 0.1}
- name: k0p094_ref_ms1
  curvature_per_mm: 0.094
  sdf_cell_mm: 0.5
  scene_overrides:
    solver:
      mass_scaling: 1
      integrator: {tolerance: 0.0001}
    procedure: {crimp_duration_s: 0.08, bend_duration_s: 0.06, deploy_duration_s: 0.1}
- {name: k0p094_default, curvature_per_mm: 0.094}
- {name: k0p094_sdf0p5, curvature_per_mm: 0.094, sdf_cell_mm: 0.5}
- {name: k0p094_ms25, curvature_per_mm: 0.094, scene_overrides: {solver: {mass_scaling: 25}}}
- {name: k0p094_sf0p81, curvature_per_mm: 0.094, scene_overrides: {solver: {integrator: {stability_factor: 0.81}}}}
- {name: k0p094_free, curvature_per_mm: 0.094, scene_overrides: {procedure: {pusher: false}}}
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
