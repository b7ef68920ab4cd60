# A new stent design for the example sweep (configs/examples/new_cases.yaml): 16 wires
# (8 + 8 opposite hands) instead of the quick stent's 12, otherwise the same (0.4 mm
# elements).  Keys: the stent YAML of braid-geometry (kind: stent, docs/geometry.md).
kind: stent
n_wires: 16
outer_diameter_mm: 5.0
length_mm: 22.7
braid_angle_deg: 45.0
wire_diameter_mm: 0.04
element_length_mm: 0.4
pattern: one-over-one
undulation_mm: 0.02
material:
  youngs_modulus_GPa: 225.0
  shear_modulus_GPa: 98.0
  density_kg_m3: 9130.0
