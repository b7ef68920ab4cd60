// Triangle surface mesh files: STL (ASCII and binary) and Wavefront OBJ, read and write.
// Other formats (VTK, VTU, PLY, OFF, ...) go through meshio: scripts/convert_mesh.py.
//
// Mesh files are in millimetres (STL has no unit; the convention of the whole pipeline);
// in memory the mesh is SI (metres).  STL is a triangle soup: vertices with bit-identical
// coordinates are merged when it is read.  OBJ polygons are split into fans; only `v` and
// `f` records are used.
#pragma once

#include <string>

#include "core/triangle_mesh.h"

namespace braid {

/// Read an .stl or .obj file (by extension, case-insensitive); InputError naming the file
/// and line/record on malformed input.
TriangleMesh read_mesh(const std::string& path);
/// Write .stl (binary) or .obj, atomically (`<path>.part` renamed when complete).
void write_mesh(const std::string& path, const TriangleMesh& m);
/// Lower-case extension without the dot ("stl", "obj", ...).
std::string mesh_extension(const std::string& path);

}  // namespace braid
