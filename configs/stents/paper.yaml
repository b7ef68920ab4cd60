# The paper's braided stent (section 2.2).  Units in the key names; docs/geometry.md.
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
# The paper gives both 0.15 mm elements and 198 elements per wire; they disagree for a
# 32.1 mm wire (22.7 mm at 45 deg).  We keep the element length: 214 elements of 0.150 mm.
# (elements_per_wire: 198 gives 0.162 mm elements.)
element_length_mm: 0.15
pattern: one-over-one       # "braided once every two steps": over one, under one
undulation_mm: 0.02         # radial interlacing amplitude = wire radius (over +A, under -A)
