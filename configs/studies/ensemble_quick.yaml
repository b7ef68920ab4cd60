# Ensembles of the quick stent (docs/performance.md section 24): at kappa = 0.094 the
# flattened stent's ends and torsion settle into one of several states, and a 1 % change
# of every time step picks which (the perturbation floor, sections 6.4 and 16.4).  One run
# against one reference then says nothing at the 3 % level.  Here each setting is run
# five times, with stability factors 0.78 ... 0.82 (every step scaled by at most 2.5 %,
# a perturbation, not a change of the physics), and the settings' MEANS are compared,
# with their standard errors: `analysis/scripts/ensemble.py`.
# Case names <group>_<setting>-<member>: the setting is the mass scaling (ms100, ms10;
# ms1 = the real mass, the reference) with psi on the scaled masses (damping_mass:
# scaled, set below for every case: the default scene's until session 23, which now damps
# the real masses), the member the stability factor (sf0p80 = the default's own).
# Every case holds the stent with the pusher (procedure.pusher: true, docs/deployment.md
# "The pusher"): with the paper's free ends the real mass's stent is carried away by the
# catheter (26 mm at kappa = 0, section 24.4): only the mass-proportional damping, an
# anchor that grows with the mass scaling, holds a free stent, so a free-end run has no
# mass-scaling limit to converge to.
# Settings ms100psi1 and ms100psi10 (docs/performance.md §25): mass scaling 100 with
# psi_per_s 1 and 10 on the scaled masses, i.e. solver.integrator.damping_mass: real and
# modal (psi 100 / 100 and 100 / sqrt(100): the same numbers, the same runs bitwise, measured);
# ms100realrs: damping_mass: real with the relaxation's on the scaled masses
# (procedure.relax_damping_mass: scaled); ms10real: mass scaling 10 with damping_mass: real.
# Run: make ensemble-study (60 deployments, ~1.6 h on 2 cores; results/ensemble_quick/).
sweep: ensemble_quick
bin_dir: build/bin
analysis_dir: analysis
stent: configs/stents/quick.yaml
artery: configs/arteries/curved.yaml
curvatures_per_mm: []
share_crimp: false
cases:
- {name: k0p094_ms100-sf0p78, curvature_per_mm: 0.094, scene_overrides: {solver: {integrator: {stability_factor: 0.78}}}}
- {name: k0p094_ms100-sf0p79, curvature_per_mm: 0.094, scene_overrides: {solver: {integrator: {stability_factor: 0.79}}}}
- {name: k0p094_ms100-sf0p80, curvature_per_mm: 0.094}
- {name: k0p094_ms100-sf0p81, curvature_per_mm: 0.094, scene_overrides: {solver: {integrator: {stability_factor: 0.81}}}}
- {name: k0p094_ms100-sf0p82, curvature_per_mm: 0.094, scene_overrides: {solver: {integrator: {stability_factor: 0.82}}}}
- {name: k0p094_ms10-sf0p78, curvature_per_mm: 0.094, scene_overrides: {solver: {mass_scaling: 10, integrator: {stability_factor: 0.78}}}}
- {name: k0p094_ms10-sf0p79, curvature_per_mm: 0.094, scene_overrides: {solver: {mass_scaling: 10, integrator: {stability_factor: 0.79}}}}
- {name: k0p094_ms10-sf0p80, curvature_per_mm: 0.094, scene_overrides: {solver: {mass_scaling: 10}}}
- {name: k0p094_ms10-sf0p81, curvature_per_mm: 0.094, scene_overrides: {solver: {mass_scaling: 10, integrator: {stability_factor: 0.81}}}}
- {name: k0p094_ms10-sf0p82, curvature_per_mm: 0.094, scene_overrides: {solver: {mass_scaling: 10, integrator: {stability_factor: 0.82}}}}
- {name: k0p094_ms1-sf0p78, curvature_per_mm: 0.094, scene_overrides: {solver: {mass_scaling: 1, integrator: {stability_factor: 0.78}}}}
- {name: k0p094_ms1-sf0p79, curvature_per_mm: 0.094, scene_overrides: {solver: {mass_scaling: 1, integrator: {stability_factor: 0.79}}}}
- {name: k0p094_ms1-sf0p80, curvature_per_mm: 0.094, scene_overrides: {solver: {mass_scaling: 1}}}
- {name: k0p094_ms1-sf0p81, curvature_per_mm: 0.094, scene_overrides: {solver: {mass_scaling: 1, integrator: {stability_factor: 0.81}}}}
- {name: k0p094_ms1-sf0p82, curvature_per_mm: 0.094, scene_overrides: {solver: {mass_scaling: 1, integrator: {stability_factor: 0.82}}}}
- {name: k0_ms100-sf0p78, curvature_per_mm: 0.0, scene_overrides: {solver: {integrator: {stability_factor: 0.78}}}}
- {name: k0_ms100-sf0p79, curvature_per_mm: 0.0, scene_overrides: {solver: {integrator: {stability_factor: 0.79}}}}
- {name: k0_ms100-sf0p80, curvature_per_mm: 0.0}
- {name: k0_ms100-sf0p81, curvature_per_mm: 0.0, scene_overrides: {solver: {integrator: {stability_factor: 0.81}}}}
- {name: k0_ms100-sf0p82, curvature_per_mm: 0.0, scene_overrides: {solver: {integrator: {stability_factor: 0.82}}}}
- {name: k0_ms1-sf0p78, curvature_per_mm: 0.0, scene_overrides: {solver: {mass_scaling: 1, integrator: {stability_factor: 0.78}}}}
- {name: k0_ms1-sf0p79, curvature_per_mm: 0.0, scene_overrides: {solver: {mass_scaling: 1, integrator: {stability_factor: 0.79}}}}
- {name: k0_ms1-sf0p80, curvature_per_mm: 0.0, scene_overrides: {solver: {mass_scaling: 1}}}
- {name: k0_ms1-sf0p81, curvature_per_mm: 0.0, scene_overrides: {solver: {mass_scaling: 1, integrator: {stability_factor: 0.81}}}}
- {name: k0_ms1-sf0p82, curvature_per_mm: 0.0, scene_overrides: {solver: {mass_scaling: 1, integrator: {stability_factor: 0.82}}}}
- {name: k0p094_ms100psi1-sf0p78, curvature_per_mm: 0.094, scene_overrides: {solver: {integrator: {psi_per_s: 1, stability_factor: 0.78}}}}
- {name: k0p094_ms100psi1-sf0p79, curvature_per_mm: 0.094, scene_overrides: {solver: {integrator: {psi_per_s: 1, stability_factor: 0.79}}}}
- {name: k0p094_ms100psi1-sf0p80, curvature_per_mm: 0.094, scene_overrides: {solver: {integrator: {psi_per_s: 1}}}}
- {name: k0p094_ms100psi1-sf0p81, curvature_per_mm: 0.094, scene_overrides: {solver: {integrator: {psi_per_s: 1, stability_factor: 0.81}}}}
- {name: k0p094_ms100psi1-sf0p82, curvature_per_mm: 0.094, scene_overrides: {solver: {integrator: {psi_per_s: 1, stability_factor: 0.82}}}}
- {name: k0p094_ms100psi10-sf0p78, curvature_per_mm: 0.094, scene_overrides: {solver: {integrator: {psi_per_s: 10, stability_factor: 0.78}}}}
- {name: k0p094_ms100psi10-sf0p79, curvature_per_mm: 0.094, scene_overrides: {solver: {integrator: {psi_per_s: 10, stability_factor: 0.79}}}}
- {name: k0p094_ms100psi10-sf0p80, curvature_per_mm: 0.094, scene_overrides: {solver: {integrator: {psi_per_s: 10}}}}
- {name: k0p094_ms100psi10-sf0p81, curvature_per_mm: 0.094, scene_overrides: {solver: {integrator: {psi_per_s: 10, stability_factor: 0.81}}}}
- {name: k0p094_ms100psi10-sf0p82, curvature_per_mm: 0.094, scene_overrides: {solver: {integrator: {psi_per_s: 10, stability_factor: 0.82}}}}
- {name: k0_ms100psi1-sf0p78, curvature_per_mm: 0.0, scene_overrides: {solver: {integrator: {psi_per_s: 1, stability_factor: 0.78}}}}
- {name: k0_ms100psi1-sf0p79, curvature_per_mm: 0.0, scene_overrides: {solver: {integrator: {psi_per_s: 1, stability_factor: 0.79}}}}
- {name: k0_ms100psi1-sf0p80, curvature_per_mm: 0.0, scene_overrides: {solver: {integrator: {psi_per_s: 1}}}}
- {name: k0_ms100psi1-sf0p81, curvature_per_mm: 0.0, scene_overrides: {solver: {integrator: {psi_per_s: 1, stability_factor: 0.81}}}}
- {name: k0_ms100psi1-sf0p82, curvature_per_mm: 0.0, scene_overrides: {solver: {integrator: {psi_per_s: 1, stability_factor: 0.82}}}}
- {name: k0_ms100psi10-sf0p78, curvature_per_mm: 0.0, scene_overrides: {solver: {integrator: {psi_per_s: 10, stability_factor: 0.78}}}}
- {name: k0_ms100psi10-sf0p79, curvature_per_mm: 0.0, scene_overrides: {solver: {integrator: {psi_per_s: 10, stability_factor: 0.79}}}}
- {name: k0_ms100psi10-sf0p80, curvature_per_mm: 0.0, scene_overrides: {solver: {integrator: {psi_per_s: 10}}}}
- {name: k0_ms100psi10-sf0p81, curvature_per_mm: 0.0, scene_overrides: {solver: {integrator: {psi_per_s: 10, stability_factor: 0.81}}}}
- {name: k0_ms100psi10-sf0p82, curvature_per_mm: 0.0, scene_overrides: {solver: {integrator: {psi_per_s: 10, stability_factor: 0.82}}}}
- {name: k0p094_ms10real-sf0p78, curvature_per_mm: 0.094, scene_overrides: {solver: {mass_scaling: 10, integrator: {damping_mass: real, stability_factor: 0.78}}}}
- {name: k0p094_ms10real-sf0p79, curvature_per_mm: 0.094, scene_overrides: {solver: {mass_scaling: 10, integrator: {damping_mass: real, stability_factor: 0.79}}}}
- {name: k0p094_ms10real-sf0p80, curvature_per_mm: 0.094, scene_overrides: {solver: {mass_scaling: 10, integrator: {damping_mass: real}}}}
- {name: k0p094_ms10real-sf0p81, curvature_per_mm: 0.094, scene_overrides: {solver: {mass_scaling: 10, integrator: {damping_mass: real, stability_factor: 0.81}}}}
- {name: k0p094_ms10real-sf0p82, curvature_per_mm: 0.094, scene_overrides: {solver: {mass_scaling: 10, integrator: {damping_mass: real, stability_factor: 0.82}}}}
- {name: k0p094_ms100realrs-sf0p78, curvature_per_mm: 0.094, scene_overrides: {solver: {integrator: {damping_mass: real, stability_factor: 0.78}}, procedure: {relax_damping_mass: scaled}}}
- {name: k0p094_ms100realrs-sf0p79, curvature_per_mm: 0.094, scene_overrides: {solver: {integrator: {damping_mass: real, stability_factor: 0.79}}, procedure: {relax_damping_mass: scaled}}}
- {name: k0p094_ms100realrs-sf0p80, curvature_per_mm: 0.094, scene_overrides: {solver: {integrator: {damping_mass: real}}, procedure: {relax_damping_mass: scaled}}}
- {name: k0p094_ms100realrs-sf0p81, curvature_per_mm: 0.094, scene_overrides: {solver: {integrator: {damping_mass: real, stability_factor: 0.81}}, procedure: {relax_damping_mass: scaled}}}
- {name: k0p094_ms100realrs-sf0p82, curvature_per_mm: 0.094, scene_overrides: {solver: {integrator: {damping_mass: real, stability_factor: 0.82}}, procedure: {relax_damping_mass: scaled}}}
- {name: k0_ms100realrs-sf0p78, curvature_per_mm: 0.0, scene_overrides: {solver: {integrator: {damping_mass: real, stability_factor: 0.78}}, procedure: {relax_damping_mass: scaled}}}
- {name: k0_ms100realrs-sf0p79, curvature_per_mm: 0.0, scene_overrides: {solver: {integrator: {damping_mass: real, stability_factor: 0.79}}, procedure: {relax_damping_mass: scaled}}}
- {name: k0_ms100realrs-sf0p80, curvature_per_mm: 0.0, scene_overrides: {solver: {integrator: {damping_mass: real}}, procedure: {relax_damping_mass: scaled}}}
- {name: k0_ms100realrs-sf0p81, curvature_per_mm: 0.0, scene_overrides: {solver: {integrator: {damping_mass: real, stability_factor: 0.81}}, procedure: {relax_damping_mass: scaled}}}
- {name: k0_ms100realrs-sf0p82, curvature_per_mm: 0.0, scene_overrides: {solver: {integrator: {damping_mass: real, stability_factor: 0.82}}, procedure: {relax_damping_mass: scaled}}}
sdf:
  cell_mm: 1.0
  padding_mm: 3.0
  source_generated: tube
  source_user: mesh
scene: configs/scenes/deploy_quick.yaml
scene_overrides:
  procedure: {pusher: true, relax_max_s: 0.1}   # 0.1: the scene's bound when these ran (now 0.2)
  solver: {integrator: {damping_mass: scaled}}   # the scene's default until session 23 (§25): ms100 = that default
post:
  station_spacing_mm: 0.5
  bin_mm: 0.5
