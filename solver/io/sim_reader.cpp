#include "io/sim_reader.h"

#include <cmath>
#include <set>

namespace braid {

namespace {

void require_finite(const std::string& file, const std::string& name, const std::vector<double>& v) {
  for (size_t i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i]))
      throw InputError(file + ": dataset " + name + " has a non-finite value at index " +
                       std::to_string(i));
}

}  // namespace

size_t SimTopology::wire_count() const {
  return std::set<int64_t>(node_wire.begin(), node_wire.end()).size();
}

SimReader::SimReader(const std::string& path) : h5_(path) {
  h5_.expect_kind("simulation");
  const std::string& p = h5_.path();
  const auto el = h5_.ints("/topology/elements", std::vector<long>{-1, 2});
  const long ne = static_cast<long>(el.size() / 2);
  topo_.node_wire = h5_.ints("/topology/node_wire", std::vector<long>{-1});
  topo_.element_wire = h5_.ints("/topology/element_wire", std::vector<long>{ne});
  topo_.rest_length = h5_.doubles("/topology/rest_length", std::vector<long>{ne});
  const int64_t nn = static_cast<int64_t>(topo_.node_wire.size());
  if (ne == 0 || nn == 0) throw InputError(p + ": /topology has no elements or no nodes");
  topo_.elements.resize(static_cast<size_t>(ne));
  for (long e = 0; e < ne; ++e) {
    const int64_t i = el[2 * e], j = el[2 * e + 1];
    if (i < 0 || j < 0 || i >= nn || j >= nn || i == j)
      throw InputError(p + ": dataset /topology/elements row " + std::to_string(e) +
                       " has node indices out of range [0, " + std::to_string(nn) + ")");
    topo_.elements[static_cast<size_t>(e)] = {i, j};
  }
  for (long e = 0; e < ne; ++e)
    if (!(topo_.rest_length[e] > 0) || !std::isfinite(topo_.rest_length[e]))
      throw InputError(p + ": dataset /topology/rest_length[" + std::to_string(e) + "] must be > 0");

  if (!h5_.has("/frames")) throw InputError(p + ": group /frames missing (no frames written)");
  for (const auto& name : h5_.members("/frames")) {
    const std::string g = "/frames/" + name;
    SimFrameInfo fi;
    fi.name = name;
    fi.time = h5_.attr_double(g, "time");
    fi.deployment = h5_.attr_double(g, "deployment");
    fi.step = h5_.has_attr(g, "step") ? h5_.attr_int(g, "step") : 0;
    fi.label = h5_.has_attr(g, "label") ? h5_.attr_string(g, "label") : "frame_" + name;
    if (!std::isfinite(fi.time) || !std::isfinite(fi.deployment))
      throw InputError(p + ": attributes time/deployment of " + g + " must be finite");
    frames_.push_back(fi);
  }
  if (frames_.empty()) throw InputError(p + ": group /frames is empty (no frames written)");
}

SimFrame SimReader::read_frame(size_t i) const {
  SimFrame f;
  f.info = frames_.at(i);
  const std::string g = "/frames/" + f.info.name + "/";
  const long nn = static_cast<long>(topo_.node_count());
  const long ne = static_cast<long>(topo_.element_count());
  const auto pos = h5_.doubles(g + "position", std::vector<long>{nn, 3});
  require_finite(h5_.path(), g + "position", pos);
  f.position.resize(static_cast<size_t>(nn));
  for (long k = 0; k < nn; ++k) f.position[k] = Vec3(pos[3 * k], pos[3 * k + 1], pos[3 * k + 2]);
  f.energy_stretch = h5_.doubles(g + "energy_stretch", std::vector<long>{ne});
  f.energy_bend = h5_.doubles(g + "energy_bend", std::vector<long>{ne});
  f.energy_twist = h5_.doubles(g + "energy_twist", std::vector<long>{ne});
  require_finite(h5_.path(), g + "energy_stretch", f.energy_stretch);
  require_finite(h5_.path(), g + "energy_bend", f.energy_bend);
  require_finite(h5_.path(), g + "energy_twist", f.energy_twist);
  return f;
}

std::map<std::string, std::vector<double>> SimReader::history() const {
  std::map<std::string, std::vector<double>> out;
  if (!h5_.has("/history")) return out;
  size_t len = 0;
  for (const auto& name : h5_.members("/history")) {
    auto v = h5_.doubles("/history/" + name, std::vector<long>{-1});
    if (!out.empty() && v.size() != len)
      throw InputError(h5_.path() + ": dataset /history/" + name + " has length " +
                       std::to_string(v.size()) + ", other history columns " + std::to_string(len));
    len = v.size();
    out[name] = std::move(v);
  }
  return out;
}

std::optional<double> SimReader::root_number(const std::string& name) const {
  if (!h5_.has_attr("/", name)) return std::nullopt;
  const double v = h5_.attr_double("/", name);
  if (!std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<std::string> SimReader::root_string(const std::string& name) const {
  if (!h5_.has_attr("/", name)) return std::nullopt;
  return h5_.attr_string("/", name);
}

}  // namespace braid
