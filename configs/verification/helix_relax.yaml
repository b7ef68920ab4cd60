# A straight wire whose stress-free shape is a helix (natural curvature and twist of a
# 45 deg helix, radius 2.5 mm) is released and relaxes into that helix (free-free, damped).
scene: rods
title: straight wire relaxes into its natural helix
rods:
  - shape: straight
    elements: 40
    length_mm: 22.21441469079183      # the helix's arc length: sqrt(2) * 2 pi * 2.5
    direction: [0, 0, 1]
    normal: [1, 0, 0]
    reference: {shape: helix, radius_mm: 2.5, pitch_mm: 15.707963267948966, turns: 1}
    material: {youngs_modulus_GPa: 225, shear_modulus_GPa: 98, density_kg_m3: 9130, diameter_mm: 0.04}
mass: {sphere_radius_mm: 0.25}
integrator: {psi_per_s: 3000}
run: {type: relax, force_tolerance_N: 1.0e-9, moment_tolerance_Nmm: 1.0e-9, max_steps: 3000000}
output: {history_every: 1000}
