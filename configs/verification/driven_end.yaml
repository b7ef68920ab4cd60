# Driven end: node 0 clamped, the last node driven by a linear ramp to a 0.1 mm axial
# displacement and a 30 deg twist about the axis (rotation vector in degrees).  At rest the
# strain energy is ½ EA d^2/L + ½ GJ phi^2/L and the supports' work equals strain energy
# plus damping dissipation.
scene: rods
title: driven end (stretch and twist)
rods:
  - shape: straight
    elements: 10
    length_mm: 100
    section: {EA_N: 1.0e+4, GJ_Nmm2: 1.0e+6, EI_Nmm2: 1.0e+6, mass_per_length_kg_m: 1.0, radius_mm: 1.0}
mass: {sphere_radius_mm: 5}
supports:
  - {node: 0}
  - {node: -1, displacement_mm: [0.1, 0, 0], rotation_deg: [30, 0, 0], ramp_s: [0, 0.01]}
integrator: {psi_per_s: 3000}
run: {type: relax, force_tolerance_N: 1.0e-7, moment_tolerance_Nmm: 1.0e-6}
