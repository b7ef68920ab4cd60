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

// Sample i and weight t in [0, 1) with sq between s[i] and s[i + 1] (t = 0 at or before
// the first sample, i = last and t = 0 at or after the last).
void bracket(const std::vector<Real>& s, Real sq, size_t& i, Real& t) {
  t = 0;
  if (sq <= s.front()) {
    i = 0;
  } else if (sq >= s.back()) {
    i = s.size() - 1;
  } else {
    i = static_cast<size_t>(std::upper_bound(s.begin(), s.end(), sq) - s.begin()) - 1;
    t = (sq - s[i]) / (s[i + 1] - s[i]);
  }
}

}  // namespace

Real ArteryData::radius_at(Real sq) const {
  size_t i;
  Real t;
  bracket(s, sq, i, t);
  return t == 0 ? radius[i] : (1 - t) * radius[i] + t * radius[i + 1];
}

Vec3 ArteryData::tangent_at(Real sq) const {
  size_t i;
  Real t;
  bracket(s, sq, i, t);
  return (t == 0 ? tangent[i] : Vec3((1 - t) * tangent[i] + t * tangent[i + 1])).normalized();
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
