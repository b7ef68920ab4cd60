# Stress suite, reduced size (ctest): 6 wires, 10 mm, 1 mm elements (docs/robustness.md).
kind: stent
n_wires: 6
outer_diameter_mm: 5
length_mm: 10
braid_angle_deg: 45
wire_diameter_mm: 0.04
material: {youngs_modulus_GPa: 225, shear_modulus_GPa: 98, density_kg_m3: 9130}
element_length_mm: 1.0
