# A stress-free helix (the paper's wire: d = 0.04 mm, Co-Cr, 45 deg helix of radius
# 2.5 mm) stays at rest with zero energy; no supports, no loads.
scene: rods
title: stress-free helix at rest
rods:
  - shape: helix
    elements: 100
    radius_mm: 2.5
    pitch_mm: 15.707963267948966     # 45 deg: pitch = 2 pi r
    turns: 1
    material: {youngs_modulus_GPa: 225, shear_modulus_GPa: 98, density_kg_m3: 9130, diameter_mm: 0.04}
run: {type: dynamic, duration_s: 2.0e-5}
output: {frames: 3}
