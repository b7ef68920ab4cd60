#include "io/sdf_file.h"

#include <cmath>

#include "io/h5.h"

namespace braid {

void write_sdf(const std::string& path, const SdfGrid& g, const SdfProvenance& p) {
  g.validate();
  H5Writer w(path, "sdf");
  w.write("/sdf/values", g.values,
          {static_cast<size_t>(g.dims[0]), static_cast<size_t>(g.dims[1]), static_cast<size_t>(g.dims[2])});
  w.attr("/sdf", "origin", std::vector<double>{g.origin.x(), g.origin.y(), g.origin.z()});
  w.attr("/sdf", "spacing", g.spacing);
  w.attr("/sdf", "units", "m");
  w.attr("/sdf", "sign", "positive inside the lumen");
  w.attr("/sdf", "layout", "values[i][j][k] at origin + spacing * (i, j, k), k fastest");
  w.attr("/sdf", "source", p.source);
  w.attr("/sdf", "input_file", p.input_file);
  w.attr("/sdf", "input_sha256", p.input_sha256);
  w.attr("/sdf", "mesh_file", p.mesh_file);
  w.attr("/sdf", "padding", p.padding);
  w.finish();
}

SdfGrid read_sdf(const std::string& path, SdfProvenance* prov) {
  H5Reader r(path);
  r.expect_kind("sdf");
  SdfGrid g;
  std::vector<size_t> shape;
  g.values = r.doubles("/sdf/values", &shape);
  if (shape.size() != 3) throw InputError(path + ": /sdf/values must be 3-D (nx x ny x nz)");
  for (int a = 0; a < 3; ++a) g.dims[a] = static_cast<int>(shape[a]);
  const auto o = r.attr_doubles("/sdf", "origin");
  if (o.size() != 3) throw InputError(path + ": /sdf attribute 'origin' must have 3 values");
  g.origin = Vec3(o[0], o[1], o[2]);
  g.spacing = r.attr_double("/sdf", "spacing");
  if (r.has_attr("/sdf", "units") && r.attr_string("/sdf", "units") != "m")
    throw InputError(path + ": /sdf attribute 'units' must be \"m\"");
  try {
    g.validate();
  } catch (const InputError& e) {
    throw InputError(path + ": " + e.what());
  }
  for (size_t i = 0; i < g.values.size(); ++i)
    if (!std::isfinite(g.values[i])) throw InputError(path + ": /sdf/values contains a non-finite value");
  if (prov) {
    auto str = [&](const char* n) { return r.has_attr("/sdf", n) ? r.attr_string("/sdf", n) : std::string(); };
    prov->source = str("source");
    prov->input_file = str("input_file");
    prov->input_sha256 = str("input_sha256");
    prov->mesh_file = str("mesh_file");
    prov->padding = r.has_attr("/sdf", "padding") ? r.attr_double("/sdf", "padding") : 0;
  }
  return g;
}

}  // namespace braid
