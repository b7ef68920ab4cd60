# The paper's idealised artery (section 2.2): straight - arc - straight in the x-z plane,
# arc midpoint at the origin, arc length 22 mm for every curvature, lumen 4 mm.
# The sweep sets the curvature per case: braid-geometry ... --curvature-per-mm 0.094
kind: artery
curvature_per_mm: 0.0       # 0 = straight; paper sweep 0 ... 0.094
arc_length_mm: 22.0
diameter_mm: 4.0
proximal_length_mm: 25.0    # straight part before the arc (catheter side, s < 0)
distal_length_mm: 25.0
sample_spacing_mm: 0.1      # centerline samples (chord error kappa h^2/8 < 2e-4 mm)
mesh_segments_around: 64    # surface mesh (--mesh): vertices per ring, one ring per sample
