// Triangle surface meshes: the type, closedness/manifold checks, and the tessellation
// of a tube around a centerline (the artery's surface mesh).
//
//   vertices #V by 3 [m], faces #F by 3 (vertex indices, counter-clockwise seen from
//   outside: normals point out of the enclosed volume, i.e. out of the lumen).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "core/types.h"

namespace braid {

struct TriangleMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> faces;
  int num_faces() const { return static_cast<int>(faces.size()); }
};

/// Throws InputError ("<name>: ...") unless the mesh is a closed, edge-manifold,
/// consistently oriented triangle surface without degenerate faces: every undirected edge
/// is shared by exactly two faces that traverse it in opposite directions.
void check_closed_manifold(const TriangleMesh& m, const std::string& name);

/// Throws InputError ("<name>: ...") if two faces that share no vertex intersect: some edge
/// of one crosses the interior of the other (segment-triangle test, Moller & Trumbore
/// 1997), with a uniform-grid broad phase over face bounding boxes.  Faces sharing a
/// vertex or an edge, and exactly coplanar overlaps, are not tested (limitation).
void check_no_self_intersection(const TriangleMesh& m, const std::string& name);

/// Signed enclosed volume (> 0 for outward normals) [m^3].
Real signed_volume(const TriangleMesh& m);
/// Reverse the orientation of every face.
void flip_orientation(TriangleMesh& m);
/// Axis-aligned bounds.
void bounds(const TriangleMesh& m, Vec3& lo, Vec3& hi);

/// A closed tube around a centerline polyline: rings of `n_around` vertices at every
/// centerline point (radius radii[i], in the plane normal to tangents[i], oriented by a
/// rotation-minimising frame), joined by quads split into two triangles, closed by a
/// flat fan cap at each end.  Outward normals.   points, tangents, radii  #M.
TriangleMesh tube_mesh(const std::vector<Vec3>& points, const std::vector<Vec3>& tangents,
                       const std::vector<Real>& radii, int n_around);

}  // namespace braid
