# Pure torsion: a torque T about the axis of a straight cantilever twists the tip by
# T L / GJ (here 0.5 rad).
scene: rods
title: pure torsion
rods:
  - shape: straight
    elements: 10
    length_mm: 100
    section: {EA_N: 1.0e+6, GJ_Nmm2: 1.0e+6, EI_Nmm2: 1.3e+6, mass_per_length_kg_m: 1.0, radius_mm: 1.0}
mass: {sphere_radius_mm: 5}
supports:
  - {node: 0}
loads:
  - {node: -1, moment_Nmm: [5000, 0, 0], ramp_s: [0, 0.001]}
integrator: {psi_per_s: 30000}
run: {type: relax, force_tolerance_N: 1.0e-6, moment_tolerance_Nmm: 1.0e-5}
