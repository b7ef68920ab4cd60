#!/usr/bin/python3
"""Generate the example user artery: an S-shaped vessel with a side-wall aneurysm bulb.

Writes (deterministic, units mm) into configs/arteries/user_example/:
  vessel.stl       closed, outward-oriented triangle surface (binary STL, via meshio)
  centerline.csv   x,y,z of the centerline polyline (proximal -> distal)
  centerline.vtp   the same polyline as ASCII VTK PolyData

Geometry: in the x-z plane, straight 10 mm along +z, an arc of curvature +0.08/mm
(15 mm), an arc of curvature -0.08/mm (15 mm), straight 10 mm.  Lumen radius 1.75 mm,
with a bulb on the outer side of the first bend: the radius grows by up to 60 % over a
Gaussian of 2.5 mm in s, on the side facing -x (angular cos^2 profile).

Usage:  /usr/bin/python3 scripts/make_user_artery.py [OUT_DIR]
"""
import os
import sys

import meshio
import numpy as np

R0 = 1.75            # lumen radius [mm]
DS = 0.5             # ring spacing along the centerline [mm]
N_AROUND = 36        # vertices per ring
SEGMENTS = [(10.0, 0.0), (15.0, 0.08), (15.0, -0.08), (10.0, 0.0)]  # (length mm, curvature 1/mm)
BULB_S, BULB_SIGMA, BULB_GAIN = 17.5, 2.5, 0.6   # s from the proximal end [mm]


def centerline():
    """Points, tangents, in-plane normals and s of the S-curve, sampled every DS."""
    pts, tans, ss = [np.zeros(3)], [np.array([0.0, 0.0, 1.0])], [0.0]
    p, ang, s = np.zeros(3), 0.0, 0.0
    for length, kappa in SEGMENTS:
        n = int(round(length / DS))
        h = length / n
        for _ in range(n):
            if kappa == 0.0:
                p = p + h * np.array([np.sin(ang), 0.0, np.cos(ang)])
            else:  # exact arc step
                a1 = ang + kappa * h
                p = p + np.array([(np.cos(ang) - np.cos(a1)) / kappa, 0.0, (np.sin(a1) - np.sin(ang)) / kappa])
                ang = a1
            s += h
            pts.append(p.copy())
            tans.append(np.array([np.sin(ang), 0.0, np.cos(ang)]))
            ss.append(s)
    return np.array(pts), np.array(tans), np.array(ss)


def surface(pts, tans, ss):
    binormal = np.array([0.0, 1.0, 0.0])           # the curve is planar (x-z)
    verts = []
    for p, t, s in zip(pts, tans, ss):
        nrm = np.cross(binormal, t)                # in-plane normal
        for k in range(N_AROUND):
            phi = 2 * np.pi * k / N_AROUND
            d = np.cos(phi) * nrm + np.sin(phi) * binormal
            side = max(0.0, -d[0]) ** 2             # bulb faces -x
            r = R0 * (1 + BULB_GAIN * np.exp(-((s - BULB_S) / BULB_SIGMA) ** 2) * side)
            verts.append(p + r * d)
    m = len(pts)
    faces = []
    for i in range(m - 1):
        for k in range(N_AROUND):
            k1 = (k + 1) % N_AROUND
            a0, a1 = i * N_AROUND + k, i * N_AROUND + k1
            b0, b1 = a0 + N_AROUND, a1 + N_AROUND
            faces += [[a0, b0, a1], [a1, b0, b1]]
    c0, c1 = len(verts), len(verts) + 1
    verts += [pts[0], pts[-1]]
    last = (m - 1) * N_AROUND
    for k in range(N_AROUND):
        k1 = (k + 1) % N_AROUND
        faces += [[c0, k, k1], [c1, last + k1, last + k]]
    verts, faces = np.array(verts), np.array(faces, dtype=np.int64)
    vol = np.einsum("ij,ij->i", verts[faces[:, 0]], np.cross(verts[faces[:, 1]], verts[faces[:, 2]])).sum() / 6
    if vol < 0:                                     # make the normals point outward
        faces = faces[:, [0, 2, 1]]
    return verts, faces


def write_vtp(path, pts):
    n = len(pts)
    with open(path, "w") as f:
        f.write('<?xml version="1.0"?>\n<VTKFile type="PolyData" version="0.1" byte_order="LittleEndian">\n')
        f.write(f'<PolyData><Piece NumberOfPoints="{n}" NumberOfLines="1">\n<Points>\n')
        f.write('<DataArray type="Float64" NumberOfComponents="3" format="ascii">\n')
        for p in pts:
            f.write(f"{p[0]:.9f} {p[1]:.9f} {p[2]:.9f}\n")
        f.write("</DataArray>\n</Points>\n<Lines>\n")
        f.write('<DataArray type="Int64" Name="connectivity" format="ascii">\n')
        f.write(" ".join(str(i) for i in range(n)) + "\n</DataArray>\n")
        f.write(f'<DataArray type="Int64" Name="offsets" format="ascii">\n{n}\n</DataArray>\n')
        f.write("</Lines>\n</Piece></PolyData>\n</VTKFile>\n")


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "..", "configs", "arteries", "user_example")
    os.makedirs(out, exist_ok=True)
    pts, tans, ss = centerline()
    verts, faces = surface(pts, tans, ss)
    meshio.write(os.path.join(out, "vessel.stl"), meshio.Mesh(verts, [("triangle", faces)]), binary=True)
    with open(os.path.join(out, "centerline.csv"), "w") as f:
        f.write("x_mm,y_mm,z_mm\n")
        for p in pts:
            f.write(f"{p[0]:.9f},{p[1]:.9f},{p[2]:.9f}\n")
    write_vtp(os.path.join(out, "centerline.vtp"), pts)
    print(f"{out}: {len(verts)} vertices, {len(faces)} triangles, centerline {len(pts)} points, "
          f"length {ss[-1]:.1f} mm")


if __name__ == "__main__":
    main()
