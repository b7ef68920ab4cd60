# Work-precision variant of configs/stents/paper.yaml: element length 0.2 mm (all else equal).
kind: stent
n_wires: 24                 # 12 + 12 opposite hands
outer_diameter_mm: 5.0      # braid OD; wire centres at OD/2 - wire radius
length_mm: 22.7             # axial length
braid_angle_deg: 45         # between a wire and the stent axis
wire_diameter_mm: 0.04
material:
  youngs_modulus_GPa: 225   # Co-Cr
  shear_modulus_GPa: 98
  density_kg_m3: 9130
element_length_mm: 0.2
pattern: one-over-one       # "braided once every two steps": over one, under one
undulation_mm: 0.02         # radial interlacing amplitude = wire radius (over +A, under -A)
