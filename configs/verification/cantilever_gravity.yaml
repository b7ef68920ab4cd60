# Small-deflection cantilever under its own weight (uniform load q = rho A g): Euler-
# Bernoulli tip deflection q L^4 / (8 EI) and tip rotation q L^3 / (6 EI).  The test
# refines the mesh (elements 2..16) and measures the convergence order of the lumped load.
scene: rods
title: cantilever under uniform load (gravity)
rods:
  - shape: straight
    elements: 4
    length_mm: 100
    section: {EA_N: 1.0e+6, GJ_Nmm2: 1.0e+6, EI_Nmm2: 1.0e+6, mass_per_length_kg_m: 1.0, radius_mm: 1.0}
mass: {sphere_radius_mm: 10}
supports:
  - {node: 0}
gravity_m_s2: [0, -8.0, 0]     # q L^4 / (8 EI) = 1e-4 L
integrator: {psi_per_s: 700}
run: {type: relax, force_tolerance_N: 1.0e-7, moment_tolerance_Nmm: 1.0e-6}
