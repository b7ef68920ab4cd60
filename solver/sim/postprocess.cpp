#include "sim/postprocess.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numeric>
#include <sstream>
#include <utility>

#include "io/h5.h"
#include "io/version.h"

namespace braid {

namespace {

constexpr Real kNaN = std::numeric_limits<Real>::quiet_NaN();
/// A wire spans a station if its s-range extends beyond it by more than this [m].
constexpr Real kSpanTol = 1e-9;

std::vector<double> flatten(const std::vector<Vec3>& v) {
  std::vector<double> out;
  out.reserve(3 * v.size());
  for (const auto& p : v) out.insert(out.end(), {p.x(), p.y(), p.z()});
  return out;
}

/// Mean diameter of the valid stations with s in [lo, hi]; NaN if none.
Real mean_diameter(const std::vector<Real>& s, const std::vector<SectionShape>& st, Real lo, Real hi) {
  Real sum = 0;
  int n = 0;
  for (size_t k = 0; k < s.size(); ++k)
    if (s[k] >= lo && s[k] <= hi && st[k].valid()) {
      sum += st[k].diameter;
      ++n;
    }
  return n ? sum / n : kNaN;
}

/// The fish-mouth of the end and mid-section diameters (a ratio is NaN where either is).
FishMouth fish_mouth(Real proximal, Real distal, Real mid) {
  return FishMouth{proximal, distal, mid, proximal / mid, distal / mid};
}

/// The mid-section's mean diameter: valid stations within mid_fraction / 2 of the stent
/// extent's centre.
Real mid_section_diameter(const std::vector<Real>& s, const std::vector<SectionShape>& st, Real s_min,
                          Real s_max, const PostSettings& ps) {
  const Real sc = 0.5 * (s_min + s_max);
  const Real half_mid = 0.5 * ps.mid_fraction * (s_max - s_min);
  return mean_diameter(s, st, sc - half_mid, sc + half_mid);
}

/// The end sections of end_anchor kStations (the definition until 2026-12-21): the first
/// and last end_length of the measured stent, i.e. from its outermost valid stations (the
/// wire ends are staggered, so the extreme node can lie a millimetre or more beyond the
/// last station that every wire spans).  Half-open (1e-9 m against rounding), so a window
/// holds end_length / spacing stations.  (proximal, distal) mean diameters.
std::pair<Real, Real> station_end_diameters(const std::vector<Real>& s, const std::vector<SectionShape>& st,
                                            const PostSettings& ps) {
  Real first = kNaN, last = kNaN;
  for (size_t k = 0; k < s.size(); ++k)
    if (st[k].valid()) {
      if (first != first) first = s[k];
      last = s[k];
    }
  const Real tol = 1e-9;
  return {mean_diameter(s, st, first, first + ps.end_length - tol),
          mean_diameter(s, st, last - ps.end_length + tol, last)};
}

std::string atomic_tmp(const std::string& path) { return path + ".part"; }

void commit_file(const std::string& tmp, const std::string& path) {
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw RuntimeError(path + ": cannot rename " + tmp + " onto it");
  }
}

/// Plain number for CSV/JSON: shortest round-trippable-enough form, "nan" / null for NaN.
std::string num(double v, const char* nan_text) {
  if (!std::isfinite(v)) return nan_text;
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return buf;
}

std::string json_escape(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    switch (c) {
      case '"': o += "\\\""; break;
      case '\\': o += "\\\\"; break;
      case '\n': o += "\\n"; break;
      case '\t': o += "\\t"; break;
      case '\r': o += "\\r"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char b[8];
          std::snprintf(b, sizeof b, "\\u%04x", c);
          o += b;
        } else {
          o += c;
        }
    }
  }
  return o + "\"";
}

std::string frame_stem(const FramePost& f) { return f.info.name + "_" + f.info.label; }

}  // namespace

void PostSettings::check() const {
  if (!(station_spacing > 0)) throw InputError("--station-spacing-mm must be > 0");
  if (!(bin_width > 0)) throw InputError("--bin-mm must be > 0");
  if (min_points < 3) throw InputError("--min-points must be >= 3");
  if (!(min_wire_fraction >= 0 && min_wire_fraction <= 1))
    throw InputError("--min-wire-fraction must be in [0, 1]");
  if (!(search_radius_factor > 0)) throw InputError("--search-radius-factor must be > 0");
  if (!(end_length > 0)) throw InputError("--end-length-mm must be > 0");
  if (end_samples < 1) throw InputError("--end-samples must be >= 1");
  if (!(mid_fraction > 0 && mid_fraction <= 1)) throw InputError("--mid-fraction must be in (0, 1]");
  if (!(contact_end_length > 0)) throw InputError("--contact-end-mm must be > 0");
}

EndContactSet end_contact_set(const StentData& stent, const SimTopology& topology, Real end_length,
                              const std::string& stent_path, const std::string& sim_path) {
  const BraidGeometry& g = stent.geometry;
  const std::string mismatch = stent_path + ": the stent does not match the simulation " + sim_path + ": ";
  if (g.element_nodes.size() != topology.element_count() || g.position.size() != topology.node_count())
    throw InputError(mismatch + std::to_string(g.element_nodes.size()) + " elements and " +
                     std::to_string(g.position.size()) + " nodes, the simulation has " +
                     std::to_string(topology.element_count()) + " and " +
                     std::to_string(topology.node_count()));
  std::vector<Real> z(g.position.size());
  for (size_t n = 0; n < z.size(); ++n) z[n] = g.position[n].z();
  std::vector<int> hand(g.element_nodes.size());
  for (size_t e = 0; e < hand.size(); ++e) {
    if (g.element_nodes[e][0] != topology.elements[e][0] || g.element_nodes[e][1] != topology.elements[e][1] ||
        g.element_wire[e] != topology.element_wire[e])
      throw InputError(mismatch + "element " + std::to_string(e) + " has other nodes or another wire");
    const int w = g.element_wire[e];
    if (w < 0 || static_cast<size_t>(w) >= g.wire_hand.size())
      throw InputError(stent_path + ": dataset /wires/hand has no entry for wire " + std::to_string(w));
    hand[e] = g.wire_hand[w];
  }
  return end_contact_set(topology.elements, topology.element_wire, topology.rest_length, z, hand,
                         stent.wire_diameter, end_length);
}

PostResult postprocess(const SimReader& sim, const ArteryData& artery, const PostSettings& ps,
                       const EndContactSet* ends) {
  ps.check();
  PostResult r;
  r.settings = ps;
  r.has_end_contacts = ends != nullptr;
  r.topology = sim.topology();
  r.curvature = artery.curvature;
  r.artery_kind = artery.kind;
  r.steps = sim.root_number("steps");
  r.wall_time = sim.root_number("wall_time");
  r.crimp_wall_time = sim.root_number("crimp_wall_time");
  // the deployment's audit sources (deploy_scene.cpp's term labels, then the integrator's)
  static const char* kAuditSources[] = {"wire-wire", "catheter", "artery", "pusher", "holder", "elastic", "dynamics"};
  for (const char* src : kAuditSources) {
    if (const auto v = sim.root_number(std::string("energy_audit_") + src + "_residual")) r.energy_audit.emplace_back(src, *v);
    if (const auto v = sim.root_number(std::string("energy_audit_") + src + "_nonconservative_work"); v && *v != 0)
      r.energy_audit_nonconservative.emplace_back(src, *v);
  }
  r.energy_audit_steps = sim.root_number("energy_audit_steps");
  r.max_kinetic_strain_ratio = sim.root_number("max_kinetic_strain_ratio");
  r.relax_converged = sim.root_number("relax_converged");
  r.relax_time = sim.root_number("relax_time");
  r.relax_kinetic_ratio = sim.root_number("relax_kinetic_ratio");
  r.relax_real_kinetic_ratio = sim.root_number("relax_real_kinetic_ratio");
  r.final_kinetic_strain_ratio = sim.root_number("final_kinetic_strain_ratio");
  r.nodes_touching_catheter = sim.root_number("nodes_touching_catheter_at_withdrawal_end");
  r.catheter_withdrawal_extension = sim.root_number("catheter_withdrawal_extension");
  r.history = sim.history();
  r.sim_path = sim.path();
  const Centerline cl = artery.centerline();
  const auto& topo = r.topology;
  const size_t ne = topo.element_count();

  // 1. Per frame: read, s of nodes and element midpoints, energy totals.  Frames are
  //    not kept (a run may write many); pass 3 reads each again.
  Real gmin = std::numeric_limits<Real>::infinity(), gmax = -gmin;
  Real emin = gmin, emax = -gmin;
  for (size_t f = 0; f < sim.frames().size(); ++f) {
    SimFrame fr = sim.read_frame(f);
    FramePost fp;
    fp.info = fr.info;
    const long nn = static_cast<long>(fr.position.size());
    fp.node_s.resize(fr.position.size());
#pragma omp parallel for
    for (long i = 0; i < nn; ++i) fp.node_s[i] = cl.project(fr.position[i]).s;
    fp.element_s.resize(ne);
#pragma omp parallel for
    for (long e = 0; e < static_cast<long>(ne); ++e) {
      const auto& el = topo.elements[e];
      const Vec3 mid = 0.5 * (fr.position[el[0]] + fr.position[el[1]]);
      fp.element_s[e] = cl.project(mid).s;
    }
    const auto [mn, mx] = std::minmax_element(fp.node_s.begin(), fp.node_s.end());
    fp.s_min = *mn;
    fp.s_max = *mx;
    gmin = std::min(gmin, fp.s_min);
    gmax = std::max(gmax, fp.s_max);
    const auto [emn, emx] = std::minmax_element(fp.element_s.begin(), fp.element_s.end());
    emin = std::min(emin, *emn);
    emax = std::max(emax, *emx);
    fp.total_stretch = std::accumulate(fr.energy_stretch.begin(), fr.energy_stretch.end(), 0.0);
    fp.total_bend = std::accumulate(fr.energy_bend.begin(), fr.energy_bend.end(), 0.0);
    fp.total_twist = std::accumulate(fr.energy_twist.begin(), fr.energy_twist.end(), 0.0);
    r.frames.push_back(std::move(fp));
  }

  // 2. One station grid and one bin grid for all frames.
  const Real d = ps.station_spacing;
  const long k0 = static_cast<long>(std::ceil(gmin / d - 1e-9));
  const long k1 = static_cast<long>(std::floor(gmax / d + 1e-9));
  for (long k = k0; k <= k1; ++k) {
    const Real s = k * d;
    r.station_s.push_back(s);
    r.station_point.push_back(cl.point(s));
    r.station_tangent.push_back(cl.tangent(s));
    r.station_search_radius.push_back(ps.search_radius_factor * artery.radius_at(s));
  }
  const Real w = ps.bin_width;
  const long j0 = static_cast<long>(std::floor(emin / w));
  const long j1 = static_cast<long>(std::floor(emax / w)) + 1;
  for (long j = j0; j <= j1; ++j) r.bin_edges.push_back(j * w);
  const int nbins = static_cast<int>(r.bin_edges.size()) - 1;

  // 3. Stations, bins, fish-mouth per frame.
  const long nk = static_cast<long>(r.station_s.size());
  for (size_t f = 0; f < r.frames.size(); ++f) {
    FramePost& fp = r.frames[f];
    const SimFrame fr = sim.read_frame(f);
    fp.stations.assign(static_cast<size_t>(nk), SectionShape{});
    // s-range of each wire: a station only sees the wires that span it (by more than
    // kSpanTol), so a plane through the wire ends gives no partial, biased section.
    std::map<int64_t, std::pair<Real, Real>> span;
    for (size_t i = 0; i < fp.node_s.size(); ++i) {
      auto it = span.emplace(topo.node_wire[i], std::make_pair(fp.node_s[i], fp.node_s[i])).first;
      it->second.first = std::min(it->second.first, fp.node_s[i]);
      it->second.second = std::max(it->second.second, fp.node_s[i]);
    }
    std::vector<std::pair<Real, Real>> el_span(ne);
    for (size_t e = 0; e < ne; ++e) el_span[e] = span.at(topo.element_wire[e]);
    // wires a station must see (min_wire_fraction of all, rounded up; 1e-9 against
    // rounding of fraction x count)
    const long need = static_cast<long>(std::ceil(ps.min_wire_fraction * span.size() - 1e-9));
    // The section at s (plane through the centerline point, normal to its tangent).
    auto section_at = [&](Real sk, const Vec3& point, const Vec3& tangent, Real radius) {
      long spanning = 0;
      for (const auto& ws : span)
        if (ws.second.first < sk - kSpanTol && ws.second.second > sk + kSpanTol) ++spanning;
      std::vector<std::array<int64_t, 2>> els;
      els.reserve(ne);
      for (size_t e = 0; e < ne; ++e)
        if (el_span[e].first < sk - kSpanTol && el_span[e].second > sk + kSpanTol)
          els.push_back(topo.elements[e]);
      SectionShape st = section_shape(plane_crossings(fr.position, els, point, tangent, radius), tangent,
                                      ps.min_points);
      if (spanning < need) st.a = st.b = st.phi = st.diameter = kNaN;  // absent (count and centroid kept)
      return st;
    };
#pragma omp parallel for schedule(dynamic)
    for (long k = 0; k < nk; ++k)
      fp.stations[k] = section_at(r.station_s[k], r.station_point[k], r.station_tangent[k],
                                  r.station_search_radius[k]);
    const Real s0 = r.bin_edges.front();
    fp.bin_stretch = binned_sum(fp.element_s, fr.energy_stretch, s0, w, nbins);
    fp.bin_bend = binned_sum(fp.element_s, fr.energy_bend, s0, w, nbins);
    fp.bin_twist = binned_sum(fp.element_s, fr.energy_twist, s0, w, nbins);
    const Real mid = mid_section_diameter(r.station_s, fp.stations, fp.s_min, fp.s_max, ps);
    if (ps.end_anchor == PostSettings::EndAnchor::kStations) {
      const auto [prox, dist] = station_end_diameters(r.station_s, fp.stations, ps);
      fp.fish_mouth = fish_mouth(prox, dist, mid);
    } else {
      // The end sections' anchors: where the need-th wire begins (proximal) and where the
      // need-th wire from the other side ends (distal), i.e. from/up to where `need`
      // wires span.  Sampled off the station grid, so nothing jumps when a wire end
      // crosses a station.
      std::vector<Real> begins, finishes;
      for (const auto& ws : span) begins.push_back(ws.second.first), finishes.push_back(ws.second.second);
      std::sort(begins.begin(), begins.end());
      std::sort(finishes.begin(), finishes.end(), std::greater<Real>());
      const size_t at = static_cast<size_t>(std::max<long>(need, 1)) - 1;
      fp.end_s_proximal = begins[std::min(at, begins.size() - 1)];
      fp.end_s_distal = finishes[std::min(at, finishes.size() - 1)];
      auto end_mean = [&](Real from, Real dir) {
        Real sum = 0;
        int n = 0;
        for (int j = 0; j < ps.end_samples; ++j) {
          const Real sj = from + dir * (j + Real(0.5)) / ps.end_samples * ps.end_length;
          const SectionShape st = section_at(sj, cl.point(sj), cl.tangent(sj),
                                             ps.search_radius_factor * artery.radius_at(sj));
          if (st.valid()) sum += st.diameter, ++n;
        }
        return n ? sum / n : kNaN;
      };
      fp.fish_mouth = fish_mouth(end_mean(fp.end_s_proximal, 1), end_mean(fp.end_s_distal, -1), mid);
    }
    if (ends) fp.end_contacts = count_end_contacts(fr.position, *ends);
    fp.phi_max = kNaN;
    fp.phi_max_s = kNaN;
    for (long k = 0; k < nk; ++k)
      if (fp.stations[k].valid() && !(fp.stations[k].phi <= fp.phi_max)) {
        fp.phi_max = fp.stations[k].phi;
        fp.phi_max_s = r.station_s[k];
      }
  }
  r.final_frame = r.frames.size() - 1;
  for (size_t f = 0; f < r.frames.size(); ++f)
    if (r.frames[f].info.label == "final") r.final_frame = f;
  return r;
}

// ---------------------------------------------------------------------------------------
// Output writers.

void write_post_h5(const std::string& path, const PostResult& r) {
  H5Writer w(path, "post");
  const size_t nk = r.station_s.size(), nb = r.bin_edges.size() - 1, nf = r.frames.size();
  w.write("/stations/s", r.station_s);
  w.write("/stations/point", flatten(r.station_point), {nk, 3});
  w.write("/stations/tangent", flatten(r.station_tangent), {nk, 3});
  w.write("/stations/search_radius", r.station_search_radius);
  w.write("/bins/edges", r.bin_edges);
  const auto& t = r.topology;
  std::vector<int64_t> el;
  for (const auto& e : t.elements) el.insert(el.end(), {e[0], e[1]});
  w.write("/topology/elements", el, {t.element_count(), 2});
  w.write("/topology/element_wire", t.element_wire);
  w.write("/topology/node_wire", t.node_wire);
  w.write("/topology/rest_length", t.rest_length);
  for (const auto& [name, col] : r.history) w.write("/history/" + name, col);

  std::vector<std::string> names, labels;
  std::vector<double> time, dep, step, es, eb, et, phimax, pr, dr, md, pd, dd, smin, smax, eps, eds;
  std::vector<int64_t> cp, cps, cd, cds;
  for (const auto& f : r.frames) {
    const std::string g = "/frames/" + f.info.name;
    w.write(g + "/node_s", f.node_s);
    w.write(g + "/element_s", f.element_s);
    std::vector<double> a(nk), b(nk), phi(nk), dia(nk), cen;
    std::vector<int64_t> cnt(nk);
    for (size_t k = 0; k < nk; ++k) {
      const auto& s = f.stations[k];
      a[k] = s.a;
      b[k] = s.b;
      phi[k] = s.phi;
      dia[k] = s.diameter;
      cnt[k] = s.count;
      cen.insert(cen.end(), {s.centroid.x(), s.centroid.y(), s.centroid.z()});
    }
    w.write(g + "/station_a", a);
    w.write(g + "/station_b", b);
    w.write(g + "/station_phi", phi);
    w.write(g + "/station_diameter", dia);
    w.write(g + "/station_count", cnt);
    w.write(g + "/station_centroid", cen, {nk, 3});
    w.write(g + "/bin_stretch", f.bin_stretch, {nb});
    w.write(g + "/bin_bend", f.bin_bend, {nb});
    w.write(g + "/bin_twist", f.bin_twist, {nb});
    w.attr(g, "time", f.info.time);
    w.attr(g, "deployment", f.info.deployment);
    w.attr(g, "step", static_cast<int64_t>(f.info.step));
    w.attr(g, "label", f.info.label);
    w.attr(g, "s_min", f.s_min);
    w.attr(g, "s_max", f.s_max);
    w.attr(g, "energy_stretch", f.total_stretch);
    w.attr(g, "energy_bend", f.total_bend);
    w.attr(g, "energy_twist", f.total_twist);
    w.attr(g, "phi_max", f.phi_max);
    w.attr(g, "phi_max_s", f.phi_max_s);
    w.attr(g, "proximal_diameter", f.fish_mouth.proximal_diameter);
    w.attr(g, "distal_diameter", f.fish_mouth.distal_diameter);
    w.attr(g, "mid_diameter", f.fish_mouth.mid_diameter);
    w.attr(g, "proximal_ratio", f.fish_mouth.proximal_ratio);
    w.attr(g, "distal_ratio", f.fish_mouth.distal_ratio);
    w.attr(g, "end_s_proximal", f.end_s_proximal);
    w.attr(g, "end_s_distal", f.end_s_distal);
    const EndContacts& ec = f.end_contacts;
    w.attr(g, "contacts_proximal", ec.proximal);
    w.attr(g, "same_hand_proximal", ec.proximal_same_hand);
    w.attr(g, "contacts_distal", ec.distal);
    w.attr(g, "same_hand_distal", ec.distal_same_hand);
    cp.push_back(ec.proximal);
    cps.push_back(ec.proximal_same_hand);
    cd.push_back(ec.distal);
    cds.push_back(ec.distal_same_hand);
    names.push_back(f.info.name);
    labels.push_back(f.info.label);
    time.push_back(f.info.time);
    dep.push_back(f.info.deployment);
    step.push_back(static_cast<double>(f.info.step));
    es.push_back(f.total_stretch);
    eb.push_back(f.total_bend);
    et.push_back(f.total_twist);
    phimax.push_back(f.phi_max);
    pr.push_back(f.fish_mouth.proximal_ratio);
    dr.push_back(f.fish_mouth.distal_ratio);
    md.push_back(f.fish_mouth.mid_diameter);
    pd.push_back(f.fish_mouth.proximal_diameter);
    dd.push_back(f.fish_mouth.distal_diameter);
    smin.push_back(f.s_min);
    smax.push_back(f.s_max);
    eps.push_back(f.end_s_proximal);
    eds.push_back(f.end_s_distal);
  }
  w.write_strings("/frame_table/name", names);
  w.write_strings("/frame_table/label", labels);
  w.write("/frame_table/time", time);
  w.write("/frame_table/deployment", dep);
  w.write("/frame_table/step", step);
  w.write("/frame_table/energy_stretch", es);
  w.write("/frame_table/energy_bend", eb);
  w.write("/frame_table/energy_twist", et);
  w.write("/frame_table/phi_max", phimax);
  w.write("/frame_table/proximal_ratio", pr);
  w.write("/frame_table/distal_ratio", dr);
  w.write("/frame_table/mid_diameter", md);
  w.write("/frame_table/proximal_diameter", pd);
  w.write("/frame_table/distal_diameter", dd);
  w.write("/frame_table/s_min", smin);
  w.write("/frame_table/s_max", smax);
  w.write("/frame_table/end_s_proximal", eps);
  w.write("/frame_table/end_s_distal", eds);
  w.write("/frame_table/contacts_proximal", cp);
  w.write("/frame_table/same_hand_proximal", cps);
  w.write("/frame_table/contacts_distal", cd);
  w.write("/frame_table/same_hand_distal", cds);
  (void)nf;

  const auto& ps = r.settings;
  w.attr("/", "final_frame", r.frames[r.final_frame].info.name);
  w.attr("/", "station_spacing", ps.station_spacing);
  w.attr("/", "bin_width", ps.bin_width);
  w.attr("/", "min_points", static_cast<int64_t>(ps.min_points));
  w.attr("/", "min_wire_fraction", ps.min_wire_fraction);
  w.attr("/", "search_radius_factor", ps.search_radius_factor);
  w.attr("/", "end_length", ps.end_length);
  w.attr("/", "end_anchor", std::string(PostSettings::end_anchor_name(ps.end_anchor)));
  w.attr("/", "end_samples", static_cast<int64_t>(ps.end_samples));
  w.attr("/", "mid_fraction", ps.mid_fraction);
  w.attr("/", "contact_end_length", ps.contact_end_length);
  w.attr("/", "stent_file", r.stent_path);
  w.attr("/", "stent_sha256", r.stent_sha256);
  w.attr("/", "curvature", r.curvature);
  w.attr("/", "artery_kind", r.artery_kind);
  w.attr("/", "sim_file", r.sim_path);
  w.attr("/", "artery_file", r.artery_path);
  w.attr("/", "sim_sha256", r.sim_sha256);
  w.attr("/", "artery_sha256", r.artery_sha256);
  w.attr("/", "version", BRAID_VERSION);
  w.finish();
}

void write_post_csv(const std::string& dir, const PostResult& r) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw RuntimeError(dir + ": cannot create the CSV directory: " + ec.message());
  auto write = [&](const std::string& name, const std::string& text) {
    const std::string path = (std::filesystem::path(dir) / name).string();
    const std::string tmp = atomic_tmp(path);
    {
      std::ofstream out(tmp, std::ios::binary);
      out << text;
      if (!out) throw RuntimeError(tmp + ": write failed");
    }
    commit_file(tmp, path);
  };
  const auto N = [](double v) { return num(v, "nan"); };
  std::ostringstream fr;
  fr << "frame,label,time_s,deployment_pct,step,energy_stretch_J,energy_bend_J,energy_twist_J,"
        "s_min_mm,s_max_mm,phi_max,phi_max_s_mm,proximal_diameter_mm,distal_diameter_mm,"
        "mid_diameter_mm,proximal_ratio,distal_ratio,contacts_proximal,same_hand_proximal,"
        "contacts_distal,same_hand_distal,end_s_proximal_mm,end_s_distal_mm\n";
  for (const auto& f : r.frames) {
    const auto& m = f.fish_mouth;
    fr << f.info.name << ',' << f.info.label << ',' << N(f.info.time) << ',' << N(f.info.deployment)
       << ',' << f.info.step << ',' << N(f.total_stretch) << ',' << N(f.total_bend) << ','
       << N(f.total_twist) << ',' << N(1e3 * f.s_min) << ',' << N(1e3 * f.s_max) << ','
       << N(f.phi_max) << ',' << N(1e3 * f.phi_max_s) << ',' << N(1e3 * m.proximal_diameter) << ','
       << N(1e3 * m.distal_diameter) << ',' << N(1e3 * m.mid_diameter) << ',' << N(m.proximal_ratio)
       << ',' << N(m.distal_ratio) << ',' << f.end_contacts.proximal << ','
       << f.end_contacts.proximal_same_hand << ',' << f.end_contacts.distal << ','
       << f.end_contacts.distal_same_hand << ',' << N(1e3 * f.end_s_proximal) << ',' << N(1e3 * f.end_s_distal)
       << '\n';
  }
  write("frames.csv", fr.str());
  const Real w = r.settings.bin_width;
  for (const auto& f : r.frames) {
    std::ostringstream st;
    st << "s_mm,a_mm,b_mm,phi,diameter_mm,n_points\n";
    for (size_t k = 0; k < r.station_s.size(); ++k) {
      const auto& s = f.stations[k];
      st << N(1e3 * r.station_s[k]) << ',' << N(1e3 * s.a) << ',' << N(1e3 * s.b) << ',' << N(s.phi)
         << ',' << N(1e3 * s.diameter) << ',' << s.count << '\n';
    }
    write(frame_stem(f) + "_stations.csv", st.str());
    std::ostringstream en;
    en << "s_lo_mm,s_hi_mm,s_mid_mm,stretch_J_per_mm,bend_J_per_mm,twist_J_per_mm\n";
    for (size_t j = 0; j + 1 < r.bin_edges.size(); ++j) {
      const Real lo = r.bin_edges[j], hi = r.bin_edges[j + 1];
      en << N(1e3 * lo) << ',' << N(1e3 * hi) << ',' << N(0.5e3 * (lo + hi)) << ','
         << N(f.bin_stretch[j] / (1e3 * w)) << ',' << N(f.bin_bend[j] / (1e3 * w)) << ','
         << N(f.bin_twist[j] / (1e3 * w)) << '\n';
    }
    write(frame_stem(f) + "_energy.csv", en.str());
  }
}

void write_summary_json(const std::string& path, const PostResult& r) {
  const auto J = [](double v) { return num(v, "null"); };
  const auto O = [&](const std::optional<double>& v) { return v ? J(*v) : std::string("null"); };
  const auto list = [&](const std::vector<double>& v) {
    std::string o = "[";
    for (size_t i = 0; i < v.size(); ++i) o += (i ? ", " : "") + J(v[i]);
    return o + "]";
  };
  const FramePost& fin = r.frames[r.final_frame];
  const auto& t = r.topology;
  const auto [lmin, lmax] = std::minmax_element(t.rest_length.begin(), t.rest_length.end());
  const Real lmean = std::accumulate(t.rest_length.begin(), t.rest_length.end(), 0.0) / t.rest_length.size();

  // Energy components: from /history (first/last row) when present, else the frames'
  // element sums (stretch, bend, twist only; the others are then null).
  static const char* kComponents[] = {"stretch", "bend", "twist", "kinetic", "contact",
                                      "friction_dissipated", "contact_damping_dissipated",
                                      "damping_dissipated", "external_work"};
  const bool hist = r.history.count("stretch") && !r.history.at("stretch").empty();
  auto energies = [&](bool first) {
    std::string o = "{";
    const FramePost& f = first ? r.frames.front() : fin;
    bool sep = false;
    for (const char* c : kComponents) {
      std::string v = "null";
      if (hist) {
        const auto it = r.history.find(c);
        if (it != r.history.end() && !it->second.empty())
          v = J(first ? it->second.front() : it->second.back());
      } else if (std::string(c) == "stretch") {
        v = J(f.total_stretch);
      } else if (std::string(c) == "bend") {
        v = J(f.total_bend);
      } else if (std::string(c) == "twist") {
        v = J(f.total_twist);
      }
      o += std::string(sep ? ", " : "") + json_escape(c) + ": " + v;
      sep = true;
    }
    return o + "}";
  };
  // The energy audit of the run (braid-sim output.energy_audit): residual by source.
  std::string audit = "null";
  if (!r.energy_audit.empty()) {
    auto by_source = [&](const std::vector<std::pair<std::string, double>>& v) {
      std::string o = "{";
      for (size_t k = 0; k < v.size(); ++k) o += (k ? ", " : "") + json_escape(v[k].first) + ": " + J(v[k].second);
      return o + "}";
    };
    audit = "{\"steps\": " + O(r.energy_audit_steps) + ", \"residual_J\": " + by_source(r.energy_audit) +
            ", \"nonconservative_work_J\": " + by_source(r.energy_audit_nonconservative) + "}";
  }
  // Energy balance over the run, from the first and last history rows: what the stored,
  // kinetic and contact energies gained minus the external work plus what was dissipated
  // (friction, contact dashpots, Rayleigh damping).  Zero for an exact integration; the
  // relative value is against the energy that came in (the initial energy plus the
  // external work).  null unless the history has every column.
  std::string balance = "null";
  if (hist) {
    static const char* kStored[] = {"stretch", "bend", "twist", "kinetic", "contact"};
    static const char* kLost[] = {"friction_dissipated", "contact_damping_dissipated", "damping_dissipated"};
    auto has = [&](const char* c) { return r.history.count(c) && !r.history.at(c).empty(); };
    bool all = has("external_work");
    for (const char* c : kStored) all = all && has(c);
    for (const char* c : kLost) all = all && has(c);
    if (all) {
      auto delta = [&](const char* c) { return r.history.at(c).back() - r.history.at(c).front(); };
      double e0 = 0, res = -delta("external_work");
      for (const char* c : kStored) {
        e0 += r.history.at(c).front();
        res += delta(c);
      }
      for (const char* c : kLost) res += delta(c);
      const double in = e0 + std::abs(delta("external_work"));
      balance = "{\"residual_J\": " + J(res) + ", \"relative\": " + (in > 0 ? J(res / in) : std::string("null")) + "}";
    }
  }
  // Contact forces of the deployment's history (docs/formats.md): the largest catheter
  // force (the crimp's) and the pusher's largest and mean force over the deployment phase.
  auto column_or_null = [&](const char* name, auto reduce) {
    const auto it = r.history.find(name);
    if (it == r.history.end() || it->second.empty()) return std::string("null");
    return J(reduce(it->second));
  };
  const auto ph = r.history.find("phase");
  auto deploy_rows = [&](const std::vector<double>& v, bool mean) {
    double m = 0;
    int n = 0;
    for (size_t i = 0; i < v.size(); ++i) {
      if (ph == r.history.end() || i >= ph->second.size() || ph->second[i] != 2) continue;
      m = mean ? m + v[i] : std::max(m, v[i]);
      ++n;
    }
    return mean && n > 0 ? m / n : m;
  };
  const std::string forces =
      "{\"catheter_max\": " +
      column_or_null("catheter_force", [](const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); }) +
      ", \"pusher_max\": " + column_or_null("pusher_force", [&](const std::vector<double>& v) { return deploy_rows(v, false); }) +
      ", \"pusher_mean_deploy\": " + column_or_null("pusher_force", [&](const std::vector<double>& v) { return deploy_rows(v, true); }) +
      "}";
  // Wire-wire contacts at each end in the final frame (null without the stent file).
  std::string end_contacts = "null";
  if (r.has_end_contacts) {
    const EndContacts& ec = fin.end_contacts;
    end_contacts = "{\"proximal\": " + std::to_string(ec.proximal) + ", \"proximal_same_hand\": " +
                   std::to_string(ec.proximal_same_hand) + ", \"distal\": " + std::to_string(ec.distal) +
                   ", \"distal_same_hand\": " + std::to_string(ec.distal_same_hand) + "}";
  }
  std::vector<double> s_mm, phi, dia;
  for (size_t k = 0; k < r.station_s.size(); ++k) {
    s_mm.push_back(1e3 * r.station_s[k]);
    phi.push_back(fin.stations[k].phi);
    dia.push_back(1e3 * fin.stations[k].diameter);
  }
  std::ostringstream o;
  const auto& m = fin.fish_mouth;
  const auto& ps = r.settings;
  o << "{\n"
    << "  \"braidsim_kind\": \"summary\",\n"
    << "  \"braidsim_format\": " << kFormatVersion << ",\n"
    << "  \"version\": " << json_escape(BRAID_VERSION) << ",\n"
    << "  \"sim_file\": " << json_escape(r.sim_path) << ",\n"
    << "  \"artery_file\": " << json_escape(r.artery_path) << ",\n"
    << "  \"sim_sha256\": " << json_escape(r.sim_sha256) << ",\n"
    << "  \"artery_sha256\": " << json_escape(r.artery_sha256) << ",\n"
    << "  \"stent_file\": " << (r.has_end_contacts ? json_escape(r.stent_path) : std::string("null")) << ",\n"
    << "  \"stent_sha256\": " << (r.has_end_contacts ? json_escape(r.stent_sha256) : std::string("null")) << ",\n"
    << "  \"artery_kind\": " << json_escape(r.artery_kind) << ",\n"
    << "  \"curvature_per_mm\": " << J(1e-3 * r.curvature) << ",\n"
    << "  \"mesh\": {\"wires\": " << t.wire_count() << ", \"nodes\": " << t.node_count()
    << ", \"elements\": " << t.element_count() << ", \"element_length_mm\": " << J(1e3 * lmean)
    << ", \"element_length_min_mm\": " << J(1e3 * *lmin) << ", \"element_length_max_mm\": "
    << J(1e3 * *lmax) << "},\n"
    << "  \"steps\": " << O(r.steps) << ",\n"
    << "  \"wall_time_s\": " << O(r.wall_time) << ",\n"
    << "  \"crimp_wall_time_s\": " << O(r.crimp_wall_time) << ",\n"
    << "  \"energy_audit\": " << audit << ",\n"
    << "  \"max_kinetic_strain_ratio\": " << O(r.max_kinetic_strain_ratio) << ",\n"
    << "  \"relaxation\": {\"converged\": "
    << (r.relax_converged ? std::string(*r.relax_converged != 0 ? "true" : "false") : std::string("null"))
    << ", \"duration_s\": " << O(r.relax_time) << ", \"final_kinetic_strain_ratio\": "
    << O(r.final_kinetic_strain_ratio) << ", \"criterion\": " << O(r.relax_kinetic_ratio)
    << ", \"real_criterion\": " << O(r.relax_real_kinetic_ratio) << "},\n"
    << "  \"nodes_touching_catheter_at_withdrawal_end\": " << O(r.nodes_touching_catheter) << ",\n"
    << "  \"catheter_withdrawal_extension_mm\": "
    << (r.catheter_withdrawal_extension ? J(1e3 * *r.catheter_withdrawal_extension) : std::string("null")) << ",\n"
    << "  \"settings\": {\"station_spacing_mm\": " << J(1e3 * ps.station_spacing)
    << ", \"bin_mm\": " << J(1e3 * ps.bin_width) << ", \"min_points\": " << ps.min_points
    << ", \"min_wire_fraction\": " << J(ps.min_wire_fraction)
    << ", \"search_radius_factor\": " << J(ps.search_radius_factor)
    << ", \"end_length_mm\": " << J(1e3 * ps.end_length) << ", \"end_anchor\": "
    << json_escape(PostSettings::end_anchor_name(ps.end_anchor))
    << ", \"end_samples\": " << ps.end_samples << ", \"mid_fraction\": "
    << J(ps.mid_fraction) << ", \"contact_end_mm\": " << J(1e3 * ps.contact_end_length) << "},\n"
    << "  \"frames\": [";
  for (size_t f = 0; f < r.frames.size(); ++f) {
    const auto& fi = r.frames[f].info;
    o << (f ? ",\n    " : "\n    ") << "{\"frame\": " << json_escape(fi.name)
      << ", \"label\": " << json_escape(fi.label) << ", \"time_s\": " << J(fi.time)
      << ", \"deployment_pct\": " << J(fi.deployment) << ", \"step\": " << fi.step << "}";
  }
  o << "\n  ],\n"
    << "  \"final_frame\": {\"frame\": " << json_escape(fin.info.name) << ", \"label\": "
    << json_escape(fin.info.label) << ", \"time_s\": " << J(fin.info.time)
    << ", \"deployment_pct\": " << J(fin.info.deployment) << "},\n"
    << "  \"final_s_mm\": " << list(s_mm) << ",\n"
    << "  \"final_phi\": " << list(phi) << ",\n"
    << "  \"final_diameter_mm\": " << list(dia) << ",\n"
    << "  \"final_phi_max\": " << J(fin.phi_max) << ",\n"
    << "  \"final_phi_max_s_mm\": " << J(1e3 * fin.phi_max_s) << ",\n"
    << "  \"final_stent_s_range_mm\": [" << J(1e3 * fin.s_min) << ", " << J(1e3 * fin.s_max) << "],\n"
    << "  \"fish_mouth\": {\"proximal_diameter_mm\": " << J(1e3 * m.proximal_diameter)
    << ", \"distal_diameter_mm\": " << J(1e3 * m.distal_diameter) << ", \"mid_diameter_mm\": "
    << J(1e3 * m.mid_diameter) << ", \"proximal_ratio\": " << J(m.proximal_ratio)
    << ", \"distal_ratio\": " << J(m.distal_ratio) << ", \"proximal_end_s_mm\": " << J(1e3 * fin.end_s_proximal)
    << ", \"distal_end_s_mm\": " << J(1e3 * fin.end_s_distal) << "},\n"
    << "  \"final_end_contacts\": " << end_contacts << ",\n"
    << "  \"contact_forces_N\": " << forces << ",\n"
    << "  \"energy_source\": " << json_escape(hist ? "history" : "frames") << ",\n"
    << "  \"energy_initial_J\": " << energies(true) << ",\n"
    << "  \"energy_final_J\": " << energies(false) << ",\n"
    << "  \"energy_balance\": " << balance << "\n"
    << "}\n";
  const std::string tmp = atomic_tmp(path);
  {
    std::ofstream out(tmp, std::ios::binary);
    out << o.str();
    if (!out) throw RuntimeError(tmp + ": write failed");
  }
  commit_file(tmp, path);
}

}  // namespace braid
