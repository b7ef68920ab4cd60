#include "io/stent_file.h"

#include <cmath>

#include "io/h5.h"

namespace braid {

namespace {

std::vector<double> flat3(const std::vector<Vec3>& v) {
  std::vector<double> out;
  out.reserve(3 * v.size());
  for (const auto& p : v) out.insert(out.end(), {p.x(), p.y(), p.z()});
  return out;
}
// Row-major N x 3 x 3: entry [n][r][c] = R(r, c), so columns are the directors.
std::vector<double> flat33(const std::vector<Mat3>& v) {
  std::vector<double> out;
  out.reserve(9 * v.size());
  for (const auto& m : v)
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) out.push_back(m(r, c));
  return out;
}
std::vector<Vec3> vec3s(const std::vector<double>& d) {
  std::vector<Vec3> out(d.size() / 3);
  for (size_t i = 0; i < out.size(); ++i) out[i] = Vec3(d[3 * i], d[3 * i + 1], d[3 * i + 2]);
  return out;
}
std::vector<Mat3> mat3s(const std::vector<double>& d) {
  std::vector<Mat3> out(d.size() / 9);
  for (size_t i = 0; i < out.size(); ++i)
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) out[i](r, c) = d[9 * i + 3 * r + c];
  return out;
}
template <class T> std::vector<int64_t> i64(const std::vector<T>& v) {
  return std::vector<int64_t>(v.begin(), v.end());
}
std::vector<int> ints(const std::vector<int64_t>& v) { return std::vector<int>(v.begin(), v.end()); }

}  // namespace

void write_stent(const std::string& path, const StentData& s) {
  const BraidGeometry& g = s.geometry;
  const size_t N = g.position.size(), E = g.element_nodes.size(), W = g.wire_hand.size(),
               C = g.crossings.size();
  H5Writer w(path, "stent");
  w.write("/nodes/position", flat3(g.position), {N, 3});
  w.write("/nodes/triad", flat33(g.triad), {N, 3, 3});
  w.write("/nodes/wire", i64(g.node_wire));
  w.write("/reference/position", flat3(g.ref_position), {N, 3});
  w.write("/reference/triad", flat33(g.ref_triad), {N, 3, 3});
  std::vector<int64_t> en;
  for (const auto& e : g.element_nodes) en.insert(en.end(), {e[0], e[1]});
  w.write("/elements/nodes", en, {E, 2});
  w.write("/elements/wire", i64(g.element_wire));
  w.write("/elements/rest_length", g.rest_length);
  w.write("/elements/kappa0", flat3(g.kappa0), {E, 3});
  w.write("/wires/first_node", i64(g.wire_first_node));
  w.write("/wires/node_count", i64(g.wire_node_count));
  w.write("/wires/first_element", i64(g.wire_first_element));
  w.write("/wires/hand", i64(g.wire_hand));
  std::vector<int64_t> ce, cw, over, level;
  std::vector<double> cp, cz;
  for (const auto& c : g.crossings) {
    ce.insert(ce.end(), {c.element_a, c.element_b});
    cw.insert(cw.end(), {c.wire_a, c.wire_b});
    cp.insert(cp.end(), {c.param_a, c.param_b});
    over.push_back(c.a_over ? 1 : 0);
    cz.push_back(c.z);
    level.push_back(c.level);
  }
  w.write("/crossings/elements", ce, {C, 2});
  w.write("/crossings/wires", cw, {C, 2});
  w.write("/crossings/params", cp, {C, 2});
  w.write("/crossings/over", over, {C});
  w.write("/crossings/axial_position", cz, {C});
  w.write("/crossings/level", level, {C});
  w.attr("/", "units", "m");
  w.attr("/", "n_wires", static_cast<int64_t>(s.n_wires));
  w.attr("/", "wire_diameter", s.wire_diameter);
  w.attr("/", "youngs_modulus", s.youngs_modulus);
  w.attr("/", "shear_modulus", s.shear_modulus);
  w.attr("/", "density", s.density);
  w.attr("/", "outer_diameter", s.outer_diameter);
  w.attr("/", "length", s.length);
  w.attr("/", "braid_angle", s.braid_angle);
  w.attr("/", "undulation", s.undulation);
  w.attr("/", "pattern", s.pattern);
  w.attr("/", "wire_center_radius", g.wire_radius_center);
  w.attr("/", "wire_length", g.wire_length);
  w.attr("/", "crossing_level_spacing", g.level_spacing);
  w.attr("/", "source_config", s.source_config);
  (void)W;
  w.finish();
}

StentData read_stent(const std::string& path) {
  H5Reader r(path);
  r.expect_kind("stent");
  StentData s;
  BraidGeometry& g = s.geometry;
  auto bad = [&](const std::string& what) { throw InputError(path + ": " + what); };
  g.position = vec3s(r.doubles("/nodes/position", std::vector<long>{-1, 3}));
  const long N = static_cast<long>(g.position.size());
  if (N < 2) bad("/nodes/position: needs at least 2 nodes");
  g.triad = mat3s(r.doubles("/nodes/triad", std::vector<long>{N, 3, 3}));
  g.node_wire = ints(r.ints("/nodes/wire", std::vector<long>{N}));
  g.ref_position = vec3s(r.doubles("/reference/position", std::vector<long>{N, 3}));
  g.ref_triad = mat3s(r.doubles("/reference/triad", std::vector<long>{N, 3, 3}));
  const auto en = r.ints("/elements/nodes", std::vector<long>{-1, 2});
  const long E = static_cast<long>(en.size() / 2);
  for (long e = 0; e < E; ++e) {
    if (en[2 * e] < 0 || en[2 * e] >= N || en[2 * e + 1] < 0 || en[2 * e + 1] >= N)
      bad("/elements/nodes[" + std::to_string(e) + "]: node index out of range");
    g.element_nodes.push_back({{static_cast<int>(en[2 * e]), static_cast<int>(en[2 * e + 1])}});
  }
  g.element_wire = ints(r.ints("/elements/wire", std::vector<long>{E}));
  g.rest_length = r.doubles("/elements/rest_length", std::vector<long>{E});
  g.kappa0 = vec3s(r.doubles("/elements/kappa0", std::vector<long>{E, 3}));
  g.wire_hand = ints(r.ints("/wires/hand", std::vector<long>{-1}));
  const long W = static_cast<long>(g.wire_hand.size());
  g.wire_first_node = ints(r.ints("/wires/first_node", std::vector<long>{W}));
  g.wire_node_count = ints(r.ints("/wires/node_count", std::vector<long>{W}));
  g.wire_first_element = ints(r.ints("/wires/first_element", std::vector<long>{W}));
  for (long w = 0; w < W; ++w) {
    if (g.wire_first_node[w] < 0 || g.wire_node_count[w] < 2 ||
        g.wire_first_node[w] + g.wire_node_count[w] > N || g.wire_first_element[w] < 0 ||
        g.wire_first_element[w] + g.wire_node_count[w] - 1 > E)
      bad("/wires: range of wire " + std::to_string(w) + " out of bounds");
  }
  for (long e = 0; e < E; ++e)
    if (!(g.rest_length[e] > 0)) bad("/elements/rest_length[" + std::to_string(e) + "] must be > 0");
  for (long n = 0; n < N; ++n) {
    if (g.node_wire[n] < 0 || g.node_wire[n] >= W) bad("/nodes/wire[" + std::to_string(n) + "] out of range");
    for (const Mat3* m : {&g.triad[n], &g.ref_triad[n]})
      if (!((*m).transpose() * (*m) - Mat3::Identity()).isZero(1e-6) || (*m).determinant() < 0)
        bad("triad of node " + std::to_string(n) + " is not a rotation");
  }
  if (r.has("/crossings/elements")) {
    const auto ce = r.ints("/crossings/elements", std::vector<long>{-1, 2});
    const long C = static_cast<long>(ce.size() / 2);
    const auto cw = r.ints("/crossings/wires", std::vector<long>{C, 2});
    const auto cp = r.doubles("/crossings/params", std::vector<long>{C, 2});
    const auto ov = r.ints("/crossings/over", std::vector<long>{C});
    const auto cz = r.doubles("/crossings/axial_position", std::vector<long>{C});
    const bool has_level = r.has("/crossings/level");
    const auto lv = has_level ? r.ints("/crossings/level", std::vector<long>{C}) : std::vector<int64_t>(C, 0);
    for (long c = 0; c < C; ++c) {
      BraidCrossing x;
      x.element_a = static_cast<int>(ce[2 * c]);
      x.element_b = static_cast<int>(ce[2 * c + 1]);
      x.wire_a = static_cast<int>(cw[2 * c]);
      x.wire_b = static_cast<int>(cw[2 * c + 1]);
      if (x.element_a < 0 || x.element_a >= E || x.element_b < 0 || x.element_b >= E)
        bad("/crossings/elements[" + std::to_string(c) + "] out of range");
      x.param_a = cp[2 * c];
      x.param_b = cp[2 * c + 1];
      x.a_over = ov[c] != 0;
      x.z = cz[c];
      x.level = static_cast<int>(lv[c]);
      g.crossings.push_back(x);
    }
  }
  s.n_wires = static_cast<int>(r.attr_int("/", "n_wires"));
  s.wire_diameter = r.attr_double("/", "wire_diameter");
  s.youngs_modulus = r.attr_double("/", "youngs_modulus");
  s.shear_modulus = r.attr_double("/", "shear_modulus");
  s.density = r.attr_double("/", "density");
  s.outer_diameter = r.attr_double("/", "outer_diameter");
  s.length = r.attr_double("/", "length");
  s.braid_angle = r.attr_double("/", "braid_angle");
  s.undulation = r.attr_double("/", "undulation");
  s.pattern = r.attr_string("/", "pattern");
  if (r.has_attr("/", "wire_center_radius")) g.wire_radius_center = r.attr_double("/", "wire_center_radius");
  if (r.has_attr("/", "wire_length")) g.wire_length = r.attr_double("/", "wire_length");
  if (r.has_attr("/", "crossing_level_spacing")) g.level_spacing = r.attr_double("/", "crossing_level_spacing");
  s.source_config = r.has_attr("/", "source_config") ? r.attr_string("/", "source_config") : "";
  if (s.n_wires != W) bad("attribute n_wires = " + std::to_string(s.n_wires) + " but /wires has " + std::to_string(W));
  for (double v : {s.wire_diameter, s.youngs_modulus, s.shear_modulus, s.density})
    if (!(v > 0)) bad("material/section attributes must be > 0");
  return s;
}

}  // namespace braid
