# End-moment cantilever: a moment M about z (fixed direction) at the tip of a straight
# cantilever bends it into a circular arc of curvature M/EI; M = 2 pi EI / L closes a full
# circle (the tip returns to the clamp).  Check: tip within 0.1 % of L of the exact arc
# point with 20 elements (tests/sim/test_rod_verification.cpp).
scene: rods
title: end-moment cantilever, full circle
rods:
  - shape: straight
    elements: 20
    start_mm: [0, 0, 0]
    direction: [1, 0, 0]
    length_mm: 100
    section: {EA_N: 1.0e+6, GJ_Nmm2: 1.0e+6, EI_Nmm2: 1.0e+6, mass_per_length_kg_m: 1.0, radius_mm: 1.0}
mass: {sphere_radius_mm: 2.5}
supports:
  - {node: 0, fix: all}
loads:
  - {node: -1, moment_Nmm: [0, 0, 62831.85307179586], ramp_s: [0, 0.002]}   # 2 pi EI / L
integrator: {psi_per_s: 500}
run: {type: relax, force_tolerance_N: 1.0e-6, moment_tolerance_Nmm: 1.0e-6, max_steps: 2000000}
output: {history_every: 50}
