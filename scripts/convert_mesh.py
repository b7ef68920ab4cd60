#!/usr/bin/python3
"""Convert a surface mesh between formats with meshio (units unchanged, mm by convention).

braid-sdf and braid-geometry read STL and OBJ; anything meshio reads (VTK, VTU, PLY, OFF,
Gmsh, ...) can be turned into STL here, and an STL can be exported to any meshio format.
Only triangle cells are kept (quads are split into two triangles).

  /usr/bin/python3 scripts/convert_mesh.py vessel.vtk vessel.stl
  /usr/bin/python3 scripts/convert_mesh.py results/x/artery.stl results/x/artery.vtu
"""
import sys

import meshio
import numpy as np


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    src, dst = sys.argv[1], sys.argv[2]
    m = meshio.read(src)
    tris = []
    for block in m.cells:
        if block.type == "triangle":
            tris.append(block.data)
        elif block.type == "quad":
            q = block.data
            tris += [q[:, [0, 1, 2]], q[:, [0, 2, 3]]]
    if not tris:
        sys.exit(f"{src}: no triangle or quad cells")
    faces = np.concatenate(tris).astype(np.int64)
    out = meshio.Mesh(np.asarray(m.points, dtype=float)[:, :3], [("triangle", faces)])
    kwargs = {"binary": True} if dst.lower().endswith(".stl") else {}
    meshio.write(dst, out, **kwargs)
    print(f"{dst}: {len(out.points)} points, {len(faces)} triangles")


if __name__ == "__main__":
    main()
