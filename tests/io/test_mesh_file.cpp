// STL (binary, ASCII) and OBJ reading/writing; centerline CSV/VTP; SDF file round trip.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "core/sdf_grid.h"
#include "core/triangle_mesh.h"
#include "io/centerline_file.h"
#include "io/h5.h"
#include "io/mesh_file.h"
#include "io/sdf_file.h"

using namespace braid;

namespace {
TriangleMesh tetra() {
  TriangleMesh m;
  m.vertices = {Vec3(0, 0, 0), Vec3(1e-3, 0, 0), Vec3(0, 1e-3, 0), Vec3(0, 0, 1e-3)};
  m.faces = {{{0, 2, 1}}, {{0, 1, 3}}, {{0, 3, 2}}, {{1, 2, 3}}};
  return m;
}
void write_text(const std::string& path, const std::string& text) { std::ofstream(path) << text; }
}  // namespace

TEST(MeshFile, StlAndObjRoundTrip) {
  const TriangleMesh m = tetra();
  check_closed_manifold(m, "tetra");
  for (const char* path : {"test_tetra.stl", "test_tetra.obj"}) {
    write_mesh(path, m);
    const TriangleMesh r = read_mesh(path);
    EXPECT_EQ(r.vertices.size(), 4u) << path;  // STL soup welded back
    EXPECT_EQ(r.faces.size(), 4u);
    check_closed_manifold(r, path);
    EXPECT_NEAR(signed_volume(r), signed_volume(m), 1e-15);
    std::remove(path);
  }
}

TEST(MeshFile, AsciiStl) {
  write_text("test_ascii.stl",
             "solid t\n"
             " facet normal 0 0 -1\n  outer loop\n   vertex 0 0 0\n   vertex 0 1 0\n   vertex 1 0 0\n  endloop\n endfacet\n"
             " facet normal 0 -1 0\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n   vertex 0 0 1\n  endloop\n endfacet\n"
             " facet normal -1 0 0\n  outer loop\n   vertex 0 0 0\n   vertex 0 0 1\n   vertex 0 1 0\n  endloop\n endfacet\n"
             " facet normal 1 1 1\n  outer loop\n   vertex 1 0 0\n   vertex 0 1 0\n   vertex 0 0 1\n  endloop\n endfacet\n"
             "endsolid t\n");
  const TriangleMesh r = read_mesh("test_ascii.stl");
  EXPECT_EQ(r.vertices.size(), 4u);
  check_closed_manifold(r, "ascii");
  EXPECT_NEAR(signed_volume(r), 1e-9 / 6, 1e-20);  // mm -> m
  std::remove("test_ascii.stl");
}

TEST(MeshFile, MalformedInputNamesTheFile) {
  write_text("test_bad.obj", "v 0 0 0\nv 1 0 0\nf 1 2 7\n");
  try {
    read_mesh("test_bad.obj");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("test_bad.obj: line 3"), std::string::npos) << e.what();
  }
  std::remove("test_bad.obj");
  EXPECT_THROW(read_mesh("mesh.ply"), InputError);
  EXPECT_THROW(read_mesh("missing.stl"), InputError);
}

TEST(CenterlineFile, CsvAndVtp) {
  CenterlinePolyline c;
  for (int i = 0; i < 5; ++i) {
    c.points.emplace_back(1e-3 * i, 0, 2e-3 * i);
    c.radii.push_back(1e-3 + 1e-4 * i);
  }
  for (const char* path : {"test_cl.csv", "test_cl.vtp"}) {
    write_centerline(path, c);
    const CenterlinePolyline r = read_centerline(path);
    ASSERT_EQ(r.points.size(), 5u) << path;
    ASSERT_EQ(r.radii.size(), 5u) << path;
    EXPECT_LT((r.points[3] - c.points[3]).norm(), 1e-15);
    EXPECT_NEAR(r.radii[4], c.radii[4], 1e-15);
    std::remove(path);
  }
  write_text("test_cl_bad.csv", "x,y,z\n0,0,0\n1,2\n");
  try {
    read_centerline("test_cl_bad.csv");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("line 3"), std::string::npos) << e.what();
  }
  std::remove("test_cl_bad.csv");
}

TEST(SdfFile, RoundTripWithProvenance) {
  SdfGrid g;
  g.origin = Vec3(-1e-3, 0, 2e-3);
  g.spacing = 0.5e-3;
  g.dims = {{3, 4, 5}};
  for (int i = 0; i < 60; ++i) g.values.push_back(1e-4 * i);
  SdfProvenance p;
  p.source = "mesh";
  p.input_file = "x.stl";
  p.input_sha256 = "abc";
  p.padding = 2e-3;
  write_sdf("test_sdf_rt.h5", g, p);
  SdfProvenance q;
  const SdfGrid r = read_sdf("test_sdf_rt.h5", &q);
  EXPECT_EQ(r.dims, g.dims);
  EXPECT_EQ(r.values, g.values);
  EXPECT_EQ(r.origin, g.origin);
  EXPECT_EQ(r.spacing, g.spacing);
  EXPECT_EQ(r.values[r.index(1, 2, 3)], g.values[(1 * 4 + 2) * 5 + 3]);
  EXPECT_EQ(q.source, "mesh");
  EXPECT_EQ(q.input_sha256, "abc");
  EXPECT_EQ(q.padding, 2e-3);
  std::remove("test_sdf_rt.h5");
  {
    H5Writer w("test_sdf_kind.h5", "stent");
    w.finish();
  }
  EXPECT_THROW(read_sdf("test_sdf_kind.h5"), InputError);
  std::remove("test_sdf_kind.h5");
}
