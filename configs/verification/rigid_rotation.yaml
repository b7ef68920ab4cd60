# A curved rod (90 deg arc) whose initial configuration is its stress-free arc turned
# rigidly by 170 deg about the skew axis (1, -2, 0.5)/|.| and translated: no force, no
# energy, no motion.  The rotated arc's axis, centre and start direction below are R e_z,
# R c + t and R e_x for that rotation R (computed to 16 digits).
scene: rods
title: rigidly rotated arc
rods:
  - shape: arc
    elements: 20
    center_mm: [0, 0, 0]
    axis: [0.037456753915477314, -0.4538448975689776, -0.8902930981068651]
    start_direction: [-0.6067491333908352, -0.7182241002689437, 0.3406018657058957]
    radius_mm: 10
    angle_deg: 90
    reference: {shape: arc, center_mm: [5, 5, 5], axis: [0, 0, 1], start_direction: [1, 0, 0], radius_mm: 10, angle_deg: 90}
    material: {youngs_modulus_GPa: 225, shear_modulus_GPa: 98, density_kg_m3: 9130, diameter_mm: 0.04}
run: {type: dynamic, duration_s: 1.0e-6}
