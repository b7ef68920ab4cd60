#include "io/artery_file.h"

#include <algorithm>
#include <cmath>

#include "io/h5.h"

namespace braid {

namespace {

std::vector<double> flatten(const std::vector<Vec3>& v) {
  std::vector<double> out;
  out.reserve(3 * v.size());
  for (const auto& p : v) out.insert(out.end(), {p.x(), p.y(), p.z()});
  return out;
}

std::vector<Vec3> unflatten(const std::vector<double>& d) {
  std::vector<Vec3> out(d.size() / 3);
  for (size_t i = 0; i < out.size(); ++i) out[i] = Vec3(d[3 * i], d[3 * i + 1], d[3 * i + 2]);
  return out;
}

}  // namespace

Real ArteryData::radius_at(Real sq) const {
  if (sq <= s.front()) return radius.front();
  if (sq >= s.back()) return radius.back();
  const auto it = std::upper_bound(s.begin(), s.end(), sq);
  const size_t i = static_cast<size_t>(it - s.begin()) - 1;
  const Real t = (sq - s[i]) / (s[i + 1] - s[i]);
  return (1 - t) * radius[i] + t * radius[i + 1];
}

Vec3 ArteryData::tangent_at(Real sq) const {
  if (sq <= s.front()) return tangent.front().normalized();
  if (sq >= s.back()) return tangent.back().normalized();
  const auto it = std::upper_bound(s.begin(), s.end(), sq);
  const size_t i = static_cast<size_t>(it - s.begin()) - 1;
  if (sq == s[i]) return tangent[i].normalized();
  const Real t = (sq - s[i]) / (s[i + 1] - s[i]);
  return ((1 - t) * tangent[i] + t * tangent[i + 1]).normalized();
}

ArteryData read_artery(const std::string& path) {
  H5Reader r(path);
  r.expect_kind("artery");
  ArteryData a;
  std::vector<size_t> shape;
  a.position = unflatten(r.doubles("/centerline/position", std::vector<long>{-1, 3}));
  const long m = static_cast<long>(a.position.size());
  a.s = r.doubles("/centerline/s", std::vector<long>{m});
  a.tangent = unflatten(r.doubles("/centerline/tangent", std::vector<long>{m, 3}));
  a.radius = r.doubles("/centerline/radius", std::vector<long>{m});
  if (m < 2) throw InputError(path + ": centerline needs at least 2 samples");
  for (long i = 0; i < m; ++i) {
    if (!(a.radius[i] > 0) || !std::isfinite(a.radius[i]))
      throw InputError(path + ": /centerline/radius[" + std::to_string(i) + "] must be > 0");
    if (i && !(a.s[i] > a.s[i - 1]))
      throw InputError(path + ": /centerline/s must increase strictly (index " + std::to_string(i) + ")");
  }
  a.kind = r.attr_string("/", "kind");
  a.curvature = r.has_attr("/", "curvature") ? r.attr_double("/", "curvature") : 0;
  a.arc_length = r.has_attr("/", "arc_length") ? r.attr_double("/", "arc_length") : 0;
  a.diameter = r.has_attr("/", "diameter") ? r.attr_double("/", "diameter") : 2 * a.radius[0];
  a.surface_mesh = r.has_attr("/", "surface_mesh") ? r.attr_string("/", "surface_mesh") : "";
  a.source_config = r.has_attr("/", "source_config") ? r.attr_string("/", "source_config") : "";
  return a;
}

void write_artery(const std::string& path, const ArteryData& a) {
  const size_t m = a.position.size();
  if (m < 2 || a.s.size() != m || a.tangent.size() != m || a.radius.size() != m)
    throw RuntimeError("internal: inconsistent artery arrays for " + path);
  H5Writer w(path, "artery");
  w.write("/centerline/position", flatten(a.position), {m, 3});
  w.write("/centerline/s", a.s);
  w.write("/centerline/tangent", flatten(a.tangent), {m, 3});
  w.write("/centerline/radius", a.radius);
  w.attr("/centerline", "units", "m");
  w.attr("/", "kind", a.kind);
  w.attr("/", "curvature", a.curvature);
  w.attr("/", "arc_length", a.arc_length);
  w.attr("/", "diameter", a.diameter);
  w.attr("/", "surface_mesh", a.surface_mesh);
  w.attr("/", "source_config", a.source_config);
  w.finish();
}

}  // namespace braid
