// braid-post: postprocess one simulated case.  Reads the simulation file of braid-sim
// and the artery file, and for every frame computes the centerline coordinate s of the
// nodes, the cross-section stations (a, b, flatness φ, diameter), the fish-mouth ratios
// and the element energies in bins of s.  Writes a post HDF5 (kind "post"), optional
// CSV tables and an optional summary.json.  With the stent file (--stent) it also counts
// the wire-wire contacts at each stent end in every frame (a jammed end).  Definitions:
// docs/postprocessing.md.
//
//   braid-post results/x/sim.h5 results/x/artery.h5 -o results/x/post.h5
//     --summary results/x/summary.json --csv-dir results/x/tables --stent results/paper/stents/paper/stent.h5
//   braid-post sim.h5 artery.h5 -o post.h5 --station-spacing-mm 0.25 --bin-mm 1.0
//
// Exit codes: 0 success, 1 runtime/I/O error, 2 usage or input error (the message names
// the file and dataset).  Nothing is written unless every frame was read and processed.
#include <cmath>
#include <iostream>
#include <optional>

#include "io/cli.h"
#include "io/h5.h"
#include "sim/postprocess.h"

int main(int argc, char** argv) {
  using namespace braid;
  // 1. Options.
  Cli cli("braid-post", "Postprocess a braidsim simulation: stations, flatness, fish-mouth, energy along s",
          "  braid-post results/x/sim.h5 results/x/artery.h5 -o results/x/post.h5 \\\n"
          "      --summary results/x/summary.json --csv-dir results/x/tables \\\n"
          "      --stent results/paper/stents/paper/stent.h5\n"
          "  braid-post sim.h5 artery.h5 -o post.h5 --station-spacing-mm 0.25 --bin-mm 1.0\n");
  cli.add_io("SIM.h5 ARTERY.h5: the simulation file and the artery file", "post HDF5 file to write");
  cli.add_threads();
  PostSettings ps;
  std::string summary, csv_dir, stent_path;
  double spacing_mm = 1e3 * ps.station_spacing, bin_mm = 1e3 * ps.bin_width;
  double end_mm = 1e3 * ps.end_length, contact_end_mm = 1e3 * ps.contact_end_length;
  cli.app.add_option("--summary", summary, "summary.json to write");
  cli.app.add_option("--csv-dir", csv_dir, "directory for the CSV tables (created)");
  cli.app.add_option("--station-spacing-mm", spacing_mm, "distance between stations [mm]")->capture_default_str();
  cli.app.add_option("--bin-mm", bin_mm, "width of the energy bins along s [mm]")->capture_default_str();
  cli.app.add_option("--min-points", ps.min_points, "fewer wire crossings: station absent")->capture_default_str();
  cli.app.add_option("--min-wire-fraction", ps.min_wire_fraction,
                     "fewer of the stent's wires span the station (its ends): station absent")->capture_default_str();
  cli.app.add_option("--search-radius-factor", ps.search_radius_factor,
                     "crossings farther than this x lumen radius from the station point are ignored")->capture_default_str();
  cli.app.add_option("--end-length-mm", end_mm, "length of each end section (fish-mouth) [mm]")->capture_default_str();
  std::string end_anchor = PostSettings::end_anchor_name(ps.end_anchor);
  cli.app.add_option("--end-anchor", end_anchor,
                     "where the end sections start: wire-ends (where every wire has begun / still continues; "
                     "continuous in the geometry) or stations (the outermost valid stations, the definition "
                     "until 2026-12-21)")
      ->check(CLI::IsMember({PostSettings::end_anchor_name(PostSettings::EndAnchor::kWireEnds),
                             PostSettings::end_anchor_name(PostSettings::EndAnchor::kStations)}))
      ->capture_default_str();
  cli.app.add_option("--end-samples", ps.end_samples, "sections per end section (--end-anchor wire-ends)")
      ->capture_default_str();
  cli.app.add_option("--mid-fraction", ps.mid_fraction, "mid-section length / stent length")->capture_default_str();
  cli.app.add_option("--stent", stent_path,
                     "the stent file the simulation ran (braid-geometry): count the wire-wire contacts at each end");
  cli.app.add_option("--contact-end-mm", contact_end_mm,
                     "arc length from each wire end in which the end contacts are counted [mm]")->capture_default_str();

  return cli.run(argc, argv, [&]() -> int {
    if (cli.inputs.size() != 2)
      throw InputError("expects exactly two inputs, SIM.h5 ARTERY.h5 (got " +
                       std::to_string(cli.inputs.size()) + ")");
    ps.station_spacing = 1e-3 * spacing_mm;
    ps.bin_width = 1e-3 * bin_mm;
    ps.end_length = 1e-3 * end_mm;
    ps.end_anchor = end_anchor == PostSettings::end_anchor_name(PostSettings::EndAnchor::kStations)
                        ? PostSettings::EndAnchor::kStations
                        : PostSettings::EndAnchor::kWireEnds;
    ps.contact_end_length = 1e-3 * contact_end_mm;
    ps.check();
    // 2. Read and check the inputs.
    const SimReader sim(cli.inputs[0]);
    const ArteryData artery = read_artery(cli.inputs[1]);
    if (!cli.quiet)
      std::cerr << "braid-post: " << sim.frames().size() << " frames, "
                << sim.topology().node_count() << " nodes, " << sim.topology().element_count()
                << " elements; stations every " << spacing_mm << " mm, bins " << bin_mm << " mm\n";
    std::optional<EndContactSet> ends;
    if (!stent_path.empty())
      ends = end_contact_set(read_stent(stent_path), sim.topology(), ps.contact_end_length, stent_path,
                             cli.inputs[0]);
    // 3. Compute everything before writing anything.
    PostResult r = postprocess(sim, artery, ps, ends ? &*ends : nullptr);
    r.artery_path = cli.inputs[1];
    // A user-mesh artery may carry no curvature: report null rather than 0.
    if (!H5Reader(cli.inputs[1]).has_attr("/", "curvature")) r.curvature = std::nan("");
    r.sim_sha256 = file_sha256(cli.inputs[0]);
    r.artery_sha256 = file_sha256(cli.inputs[1]);
    if (ends) {
      r.stent_path = stent_path;
      r.stent_sha256 = file_sha256(stent_path);
    }
    // 4. Write.
    write_post_h5(cli.output, r);
    if (!csv_dir.empty()) write_post_csv(csv_dir, r);
    if (!summary.empty()) write_summary_json(summary, r);
    if (!cli.quiet) std::cerr << "braid-post: wrote " << cli.output << "\n";
    return kExitOk;
  });
}
