# Example user artery (SPEC "Adding cases"): a surface mesh + its centerline polyline.
# An S-shaped vessel (two opposite 15 mm bends, 0.08 /mm) with a side-wall aneurysm bulb,
# made by scripts/make_user_artery.py.  Paths are relative to this file; files in mm.
kind: user-artery
mesh: user_example/vessel.stl            # closed triangle surface (STL or OBJ)
centerline: user_example/centerline.csv  # x,y,z per line (or .vtp); proximal -> distal
# diameter_mm: 3.5     # constant lumen diameter; if absent the radius at each centerline
#                      # point is its distance to the mesh (inscribed sphere)
s_zero: midpoint        # s = 0 at: midpoint (by arc length) | first | point (s_zero_point_mm)
