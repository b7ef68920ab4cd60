// braid-sdf: the SDF-grid stage.  Fills a Cartesian signed distance grid (positive inside
// the lumen, paper eq. 5) from the analytic tube of an artery file's centerline and radius,
// or from any closed triangle mesh (exact point-triangle distance through a bounding-box
// tree, sign from angle-weighted pseudonormals).  docs/geometry.md, docs/formats.md.
//
//   braid-sdf results/x/artery.h5 -o results/x/sdf.h5 --cell-mm 1.0
//   braid-sdf results/x/artery.h5 -o sdf_mesh.h5 --cell-mm 0.25 --source mesh
//   braid-sdf vessel.stl -o sdf.h5 --cell-mm 0.1 --padding-mm 1 --threads 2
//
// main(): 1. parse options  2. load the input (artery or mesh, checked)  3. size the grid
//         (bounds + padding)  4. fill it (OpenMP)  5. write with provenance.
#include <chrono>
#include <filesystem>
#include <iostream>

#include "core/mesh_distance.h"
#include "core/sdf_fill.h"
#include "core/triangle_mesh.h"
#include "io/artery_file.h"
#include "io/cli.h"
#include "io/h5.h"
#include "io/mesh_file.h"
#include "io/sdf_file.h"

using namespace braid;

namespace {

constexpr Real kMm = 1e-3;

const char* kExamples =
    "  braid-sdf results/x/artery.h5 -o results/x/sdf.h5 --cell-mm 1.0\n"
    "  braid-sdf results/x/artery.h5 -o sdf_mesh.h5 --cell-mm 0.25 --source mesh\n"
    "  braid-sdf configs/arteries/user_example/vessel.stl -o sdf.h5 --cell-mm 0.2 --padding-mm 1\n"
    "  braid-sdf big_mesh.stl -o sdf.h5 --cell-mm 0.1 --band-mm 0.5 --threads 2   # narrow band\n";

TriangleMesh load_closed_mesh(const std::string& path) {
  TriangleMesh m = read_mesh(path);
  check_closed_manifold(m, path);
  check_no_self_intersection(m, path);
  if (signed_volume(m) < 0) flip_orientation(m);  // inward-oriented file: turn it around
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  // 1. options
  Cli cli("braid-sdf",
          "Fill a Cartesian signed distance grid (positive inside the lumen) from an artery "
          "HDF5 (analytic tube, or its surface mesh) or a closed STL/OBJ mesh (mm).",
          kExamples);
  cli.add_io("ARTERY.h5 or MESH.stl|MESH.obj", "output SDF HDF5");
  cli.add_threads();
  double cell_mm = 0, padding_mm = -1;
  std::string source;
  double band_mm = 0;
  cli.app.add_option("--cell-mm", cell_mm, "grid cell size [mm]")->required()->check(CLI::PositiveNumber);
  cli.app.add_option("--padding-mm", padding_mm, "margin around the bounds [mm] (default max(2 mm, 2 cells))")
      ->check(CLI::NonNegativeNumber);
  cli.app.add_option("--band-mm", band_mm,
                     "mesh source: exact distance only within this band [mm], +-band beyond "
                     "(0 = exact everywhere; raised to 2 cells)")
      ->check(CLI::NonNegativeNumber);
  cli.app.add_option("--source", source, "tube (default for an artery file) or mesh")
      ->check(CLI::IsMember({"tube", "mesh"}));
  return cli.run(argc, argv, [&]() -> int {
    if (cli.inputs.size() != 1) throw InputError("expected exactly one input (ARTERY.h5 or a mesh file)");
    const std::string in = cli.inputs[0];
    const Real h = kMm * cell_mm;
    const Real pad = padding_mm >= 0 ? kMm * padding_mm : std::max(2 * kMm, 2 * h);
    const std::string ext = mesh_extension(in);
    const bool is_mesh_file = ext == "stl" || ext == "obj";
    if (is_mesh_file && source == "tube")
      throw InputError("--source tube needs an artery HDF5 file, got the mesh " + in);
    const bool use_mesh = is_mesh_file || source == "mesh";

    // 2. load
    SdfProvenance prov;
    prov.input_file = in;
    prov.input_sha256 = file_sha256(in);
    prov.padding = pad;
    if (band_mm > 0 && !use_mesh) throw InputError("--band-mm applies to the mesh source only");
    prov.band = band_mm > 0 ? std::max(kMm * band_mm, 2 * h) : 0;
    prov.source = use_mesh ? "mesh" : "analytic-tube";
    std::unique_ptr<MeshDistance> mesh;
    std::unique_ptr<TubeDistance> tube;
    Vec3 lo, hi;
    if (is_mesh_file) {
      const TriangleMesh m = load_closed_mesh(in);
      bounds(m, lo, hi);
      mesh = std::make_unique<MeshDistance>(m);
    } else {
      const ArteryData a = read_artery(in);
      if (use_mesh) {
        if (a.surface_mesh.empty())
          throw InputError(in + ": attribute 'surface_mesh' is empty (rerun braid-geometry with --mesh) "
                           "but --source mesh was asked");
        const std::filesystem::path mp = std::filesystem::path(in).parent_path() / a.surface_mesh;
        prov.mesh_file = mp.string();
        const TriangleMesh m = load_closed_mesh(mp.string());
        bounds(m, lo, hi);
        mesh = std::make_unique<MeshDistance>(m);
      } else {
        Real rmax = 0;
        lo = Vec3::Constant(1e300);
        hi = -lo;
        for (size_t i = 0; i < a.position.size(); ++i) {
          rmax = std::max(rmax, a.radius[i]);
          lo = lo.cwiseMin(a.position[i]);
          hi = hi.cwiseMax(a.position[i]);
        }
        lo -= Vec3::Constant(rmax);
        hi += Vec3::Constant(rmax);
        tube = std::make_unique<TubeDistance>(a.position, a.radius, 2 * (hi - lo).norm() + 10 * pad);
      }
    }
    // 3. grid
    SdfGrid grid = sdf_grid_box(lo, hi, h, pad);
    if (!cli.quiet)
      std::cout << "braid-sdf: " << prov.source << " " << grid.dims[0] << " x " << grid.dims[1] << " x "
                << grid.dims[2] << " nodes, cell " << cell_mm << " mm, padding " << pad / kMm << " mm"
                << (mesh ? ", " + std::to_string(mesh->mesh().num_faces()) + " triangles" : "") << "\n";
    // 4. fill
    const auto t0 = std::chrono::steady_clock::now();
    if (mesh) fill_sdf(grid, *mesh, prov.band);
    else fill_sdf(grid, *tube);
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    // 5. write
    write_sdf(cli.output, grid, prov);
    if (!cli.quiet) std::cout << "braid-sdf: filled in " << secs << " s -> " << cli.output << "\n";
    return 0;
  });
}
