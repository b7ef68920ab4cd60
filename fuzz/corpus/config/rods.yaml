# The 45-degree bend (Bathe & Bolourchi 1979): a cantilever on a 45 deg arc of radius 100
# in the x-y plane, tip load 600 along z, E = 1e7, A = 1, I = 1/12, J = 1/6, G = E/2,
# 8 elements.  Units: inches read as mm and lbf as N (the problem is scale-free).
# Published tip position for P = 600: (47.23, 15.79, 53.37) (Simo & Vu-Quoc 1986);
# Bathe & Bolourchi (47.2, 15.9, 53.4); Crisfield 1990 (47.04, 15.55, 53.50).
scene: rods
title: 45 degree bend, out-of-plane tip load 600
rods:
  - shape: arc
    elements: 8
    center_mm: [0, 100, 0]
    axis: [0, 0, 1]
    start_direction: [0, -1, 0]
    radius_mm: 100
    angle_deg: 45
    section: {EA_N: 1.0e+7, GJ_Nmm2: 833333.3333333334, EI_Nmm2: 833333.3333333334, mass_per_length_kg_m: 1.0, radius_mm: 0.5}
mass: {sphere_radius_mm: 5}
supports:
  - {node: 0}
loads:
  - {node: -1, force_N: [0, 0, 600], ramp_s: [0, 0.05]}
integrator: {psi_per_s: 600}
run: {type: relax, force_tolerance_N: 1.0e-4, moment_tolerance_Nmm: 1.0e-3}
output: {history_every: 200}
