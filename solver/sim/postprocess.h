// Postprocessing of one simulated case (braid-post): centerline coordinates,
// cross-section stations, fish-mouth ratios and energy along s, for every frame.
// Definitions (also in docs/postprocessing.md):
//
//  * s of a node: arc length of its closest point on the artery centerline
//    (Centerline::project, ends extended).  s of an element: s of its midpoint.
//  * Stations: s_k = k·Δ (integers k, Δ = station_spacing, so s = 0 is a station),
//    covering [min, max] of the node s over all frames; one grid for all frames.
//    Station k is the plane through centerline point(s_k) normal to tangent(s_k);
//    crossings farther than search_radius_factor × lumen radius(s_k) from that point
//    are ignored, and so are wires whose node-s range does not extend past s_k on both
//    sides (by 1 nm): a plane through the wire ends gives no partial, biased section.
//    A station that fewer than min_wire_fraction of the stent's wires span (a plane
//    past some wire ends, at the staggered ends of a deployed braid) is absent (NaN):
//    an ellipse through part of the wires is not the section's shape.  Fewer than
//    min_points crossings: absent too.
//  * Energy bins: [j·w, (j+1)·w) in s (w = bin_width) covering every element's s, so
//    the bins of a frame sum exactly to its totals.  Sums in J; density = sum / w.
//  * Stent extent of a frame: [s_min, s_max] = range of its node s.
//    End sections (end_anchor kWireEnds, the default): [s_p, s_p + end_length] and
//    [s_d − end_length, s_d], s_p the s from which the required wires (min_wire_fraction)
//    have all begun and s_d the s up to which they all continue, each sampled by
//    end_samples sections at the midpoints of equal parts (off the station grid).  Both
//    anchors move continuously with the wires, so the end diameters do too.  (end_anchor
//    kStations, the definition until 2026-12-21: valid grid stations in [s_first,
//    s_first + end_length) and (s_last − end_length, s_last], s_first/s_last the outermost
//    valid stations; it jumps by the diameter change over one station spacing, 20 % at a
//    flattened stent's conical end, when one wire end crosses a station: docs/performance.md
//    §26.2.  Until 2026-12-17 the window started at the extreme node and took partial
//    sections there.)  Mid-section: valid stations with
//    |s − s_c| ≤ mid_fraction·(s_max − s_min)/2, s_c = (s_min + s_max)/2.
//    Fish-mouth ratio = mean end-section diameter / mean mid-section diameter
//    (< 1: the end is under-expanded).  NaN if a section has no valid station.
//  * End contacts (with the stent file, braid-post --stent): per frame, the wire-wire
//    contacts within contact_end_length of arc length of each end and those between wires
//    of the same hand (core/end_contacts.h); -1 without the stent file.
//  * Final frame: the frame labelled "final", else the last frame.
#pragma once

#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/cross_section.h"
#include "core/end_contacts.h"
#include "io/artery_file.h"
#include "io/sim_reader.h"
#include "io/stent_file.h"

namespace braid {

struct PostSettings {
  Real station_spacing = 0.5e-3;     ///< Δ between stations [m]
  Real bin_width = 0.5e-3;           ///< energy bin width w [m]
  int min_points = 6;                ///< fewer crossings -> station absent
  Real min_wire_fraction = 1.0;      ///< fewer of the wires span the station -> absent [-]
  Real search_radius_factor = 1.5;   ///< crossing search radius / lumen radius [-]
  Real end_length = 1.0e-3;          ///< length of each end section [m]
  /// Where the end sections start: at the wires' ends (continuous in the geometry) or
  /// at the outermost valid grid stations (the former definition; see above).
  enum class EndAnchor { kWireEnds, kStations } end_anchor = EndAnchor::kWireEnds;
  /// "wire-ends" / "stations" (braid-post's --end-anchor, post.h5 and summary.json).
  static const char* end_anchor_name(EndAnchor a) { return a == EndAnchor::kStations ? "stations" : "wire-ends"; }
  int end_samples = 5;               ///< sections per end section (kWireEnds)
  Real mid_fraction = 1.0 / 3.0;     ///< mid-section length / stent length [-]
  Real contact_end_length = 1.0e-3;  ///< arc length from each wire end for the end contacts [m]
  /// InputError if a value is out of range.
  void check() const;
};

struct FishMouth {
  Real proximal_diameter;  ///< mean diameter of the proximal end section [m] (NaN: none)
  Real distal_diameter;    ///< [m]
  Real mid_diameter;       ///< mean diameter of the mid-section [m]
  Real proximal_ratio;     ///< proximal / mid [-]
  Real distal_ratio;       ///< distal / mid [-]
};

struct FramePost {
  SimFrameInfo info;
  std::vector<Real> node_s;            ///< #N [m]
  std::vector<Real> element_s;         ///< #E [m]
  std::vector<SectionShape> stations;  ///< #K, aligned with PostResult::station_s
  std::vector<Real> bin_stretch, bin_bend, bin_twist;  ///< #B sums [J]
  Real total_stretch = 0, total_bend = 0, total_twist = 0;  ///< [J]
  Real s_min = 0, s_max = 0;           ///< stent extent along s [m]
  /// the end sections' anchors (end_anchor kWireEnds; NaN otherwise) [m]
  Real end_s_proximal = std::numeric_limits<Real>::quiet_NaN(), end_s_distal = std::numeric_limits<Real>::quiet_NaN();
  FishMouth fish_mouth{};
  Real phi_max = 0;                    ///< max φ over valid stations (NaN if none)
  Real phi_max_s = 0;                  ///< its s [m]
  EndContacts end_contacts;            ///< -1 counts without the stent file
};

struct PostResult {
  PostSettings settings;
  std::vector<Real> station_s;            ///< #K [m]
  std::vector<Vec3> station_point;        ///< #K centerline points [m]
  std::vector<Vec3> station_tangent;      ///< #K plane normals
  std::vector<Real> station_search_radius;  ///< #K [m]
  std::vector<Real> bin_edges;            ///< #B+1 [m]
  std::vector<FramePost> frames;
  size_t final_frame = 0;                 ///< index into frames
  std::map<std::string, std::vector<double>> history;  ///< copied from the sim file
  SimTopology topology;
  Real curvature = 0;                     ///< artery arc curvature [1/m]
  std::string artery_kind;
  std::optional<double> steps, wall_time, max_kinetic_strain_ratio;  ///< sim root attrs
  /// Root attribute crimp_wall_time: the wall time of the shared crimp a run started from
  /// (--from-crimp; 0 when the run crimped itself, its wall_time then includes the crimp).
  std::optional<double> crimp_wall_time;
  /// The deployment's energy audit (output.energy_audit; root attributes energy_audit_*):
  /// residual [J] by source, in the order of kAuditSources (postprocess.cpp), present
  /// ones only; empty when the run had no audit.
  std::vector<std::pair<std::string, double>> energy_audit;
  std::optional<double> energy_audit_steps;
  /// Of those residuals, the contact rules' non-conservative work
  /// (energy_audit_<source>_nonconservative_work), for the sources that report a non-zero
  /// one (the wire-wire contacts) [J].
  std::vector<std::pair<std::string, double>> energy_audit_nonconservative;
  /// Root attributes of a deployment's relaxation (null in files older than them):
  /// relax_converged (1: the final kinetic/strain is below relax_kinetic_ratio; 0: the
  /// run stopped at relax_max_s above it), relax_time [s], final_kinetic_strain_ratio.
  std::optional<double> relax_converged, relax_time, relax_kinetic_ratio, final_kinetic_strain_ratio;
  /// procedure.relax_real_kinetic_ratio: the criterion on the real masses' kinetic/strain
  /// (absent from files older than session 14).
  std::optional<double> relax_real_kinetic_ratio;
  /// Nodes the catheter still touches at the end of its withdrawal (0 for a clean
  /// deployment; more: it carried them along; null in older files, -1 if not measured).
  std::optional<double> nodes_touching_catheter;
  std::optional<double> catheter_withdrawal_extension;  ///< beyond the planned end [m]; null for older files
  std::string sim_path, artery_path, sim_sha256, artery_sha256;
  bool has_end_contacts = false;          ///< the end contacts were counted (stent file given)
  std::string stent_path, stent_sha256;   ///< empty without the stent file
};

/// The end-contact data of the stent file `stent_path` for the simulation `sim_path`:
/// InputError naming both files if the stent's elements, their nodes or wires are not the
/// simulation's.
EndContactSet end_contact_set(const StentData& stent, const SimTopology& topology, Real end_length,
                              const std::string& stent_path, const std::string& sim_path);

/// Run the postprocessing of every frame (no output written); with `ends`, count the end
/// contacts of every frame too.
PostResult postprocess(const SimReader& sim, const ArteryData& artery, const PostSettings& settings,
                       const EndContactSet* ends = nullptr);

/// Post HDF5 (kind "post"), written atomically.
void write_post_h5(const std::string& path, const PostResult& r);
/// CSV tables into `dir` (created): frames.csv and, per frame,
/// <frame>_<label>_stations.csv and <frame>_<label>_energy.csv.
void write_post_csv(const std::string& dir, const PostResult& r);
/// summary.json (docs/postprocessing.md lists the keys and units).
void write_summary_json(const std::string& path, const PostResult& r);

}  // namespace braid
