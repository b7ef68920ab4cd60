# Design-study variant of configs/stents/quick.yaml (12 wires, 0.4 mm elements): braid angle 55 deg
kind: stent
n_wires: 12
outer_diameter_mm: 5.0
length_mm: 22.7
braid_angle_deg: 55
wire_diameter_mm: 0.04
material:
  youngs_modulus_GPa: 225
  shear_modulus_GPa: 98
  density_kg_m3: 9130
element_length_mm: 0.4
pattern: one-over-one
undulation_mm: 0.02
