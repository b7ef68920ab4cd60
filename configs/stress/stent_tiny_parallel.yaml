# Stress suite: near-parallel wire-wire contacts (crossing angle 180 - 2 x 85 = 10 deg).
kind: stent
n_wires: 6
outer_diameter_mm: 5
length_mm: 10
braid_angle_deg: 85          # wires 10 deg apart at crossings: near-parallel contacts
wire_diameter_mm: 0.04
material: {youngs_modulus_GPa: 225, shear_modulus_GPa: 98, density_kg_m3: 9130}
element_length_mm: 1.0
