#include "io/mesh_file.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <tuple>

#include "core/errors.h"

namespace braid {

namespace {

constexpr Real kMm = 1e-3;

struct Welder {
  std::map<std::tuple<double, double, double>, int> index;
  TriangleMesh* m;
  int add(double x, double y, double z) {
    auto [it, fresh] = index.emplace(std::make_tuple(x, y, z), static_cast<int>(m->vertices.size()));
    if (fresh) m->vertices.emplace_back(kMm * x, kMm * y, kMm * z);
    return it->second;
  }
};

TriangleMesh read_stl(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open mesh file");
  std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  TriangleMesh m;
  Welder w{{}, &m};
  // Binary if the size matches 84 + 50 n (ASCII files start with "solid" but so do some
  // binary headers, so the size decides).
  if (data.size() >= 84) {
    uint32_t n;
    std::memcpy(&n, data.data() + 80, 4);
    if (data.size() == 84 + 50ull * n) {
      for (uint32_t f = 0; f < n; ++f) {
        const char* rec = data.data() + 84 + 50ull * f;
        std::array<int, 3> t;
        for (int k = 0; k < 3; ++k) {
          float v[3];
          std::memcpy(v, rec + 12 + 12 * k, 12);
          if (!std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2]))
            throw InputError(path + ": triangle " + std::to_string(f) + " has a non-finite vertex");
          t[k] = w.add(v[0], v[1], v[2]);
        }
        m.faces.push_back(t);
      }
      return m;
    }
  }
  std::istringstream s(data);
  std::string line, word;
  int lineno = 0, nv = 0;
  std::array<int, 3> t{};
  bool solid = false;
  while (std::getline(s, line)) {
    ++lineno;
    std::istringstream ls(line);
    if (!(ls >> word)) continue;
    if (word == "solid") solid = true;
    else if (word == "vertex") {
      double x, y, z;
      if (!(ls >> x >> y >> z) || !std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
        throw InputError(path + ": line " + std::to_string(lineno) + ": malformed vertex");
      if (nv >= 3) throw InputError(path + ": line " + std::to_string(lineno) + ": facet with more than 3 vertices");
      t[nv++] = w.add(x, y, z);
    } else if (word == "endloop") {
      if (nv != 3) throw InputError(path + ": line " + std::to_string(lineno) + ": facet without 3 vertices");
      m.faces.push_back(t);
      nv = 0;
    }
  }
  if (!solid) throw InputError(path + ": neither a binary STL (size mismatch) nor an ASCII STL ('solid' missing)");
  return m;
}

TriangleMesh read_obj(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open mesh file");
  TriangleMesh m;
  std::string line, word;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    std::istringstream ls(line);
    if (!(ls >> word)) continue;
    if (word == "v") {
      double x, y, z;
      if (!(ls >> x >> y >> z) || !std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
        throw InputError(path + ": line " + std::to_string(lineno) + ": malformed vertex");
      m.vertices.emplace_back(kMm * x, kMm * y, kMm * z);
    } else if (word == "f") {
      std::vector<int> poly;
      std::string tok;
      while (ls >> tok) {
        const int idx = std::atoi(tok.substr(0, tok.find('/')).c_str());
        const int nv = static_cast<int>(m.vertices.size());
        const int i = idx > 0 ? idx - 1 : nv + idx;  // negative = relative
        if (idx == 0 || i < 0 || i >= nv)
          throw InputError(path + ": line " + std::to_string(lineno) + ": face vertex '" + tok + "' out of range");
        poly.push_back(i);
      }
      if (poly.size() < 3) throw InputError(path + ": line " + std::to_string(lineno) + ": face with fewer than 3 vertices");
      for (size_t k = 1; k + 1 < poly.size(); ++k) m.faces.push_back({{poly[0], poly[k], poly[k + 1]}});
    }
  }
  return m;
}

}  // namespace

std::string mesh_extension(const std::string& path) {
  const auto dot = path.find_last_of('.');
  const auto slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string e = path.substr(dot + 1);
  for (auto& c : e) c = static_cast<char>(std::tolower(c));
  return e;
}

TriangleMesh read_mesh(const std::string& path) {
  const std::string ext = mesh_extension(path);
  TriangleMesh m;
  if (ext == "stl") m = read_stl(path);
  else if (ext == "obj") m = read_obj(path);
  else
    throw InputError(path + ": unsupported mesh format '." + ext +
                     "' (STL or OBJ; convert others with scripts/convert_mesh.py)");
  if (m.faces.empty()) throw InputError(path + ": mesh has no triangles");
  return m;
}

void write_mesh(const std::string& path, const TriangleMesh& m) {
  const std::string ext = mesh_extension(path);
  if (ext != "stl" && ext != "obj")
    throw InputError(path + ": can write .stl or .obj only (other formats: scripts/convert_mesh.py)");
  const std::string part = path + ".part";
  {
    std::ofstream out(part, std::ios::binary);
    if (!out) throw RuntimeError(part + ": cannot create file");
    if (ext == "stl") {
      char header[80] = {0};
      std::snprintf(header, sizeof header, "braidsim surface mesh, units mm");
      out.write(header, 80);
      const uint32_t n = static_cast<uint32_t>(m.faces.size());
      out.write(reinterpret_cast<const char*>(&n), 4);
      for (const auto& t : m.faces) {
        const Vec3 nn = (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]).normalized();
        float rec[12];
        for (int c = 0; c < 3; ++c) rec[c] = static_cast<float>(nn[c]);
        for (int k = 0; k < 3; ++k)
          for (int c = 0; c < 3; ++c) rec[3 + 3 * k + c] = static_cast<float>(m.vertices[t[k]][c] / kMm);
        out.write(reinterpret_cast<const char*>(rec), 48);
        const uint16_t attr = 0;
        out.write(reinterpret_cast<const char*>(&attr), 2);
      }
    } else {
      out << "# braidsim surface mesh, units mm\n";
      char buf[128];
      for (const auto& v : m.vertices) {
        std::snprintf(buf, sizeof buf, "v %.17g %.17g %.17g\n", v.x() / kMm, v.y() / kMm, v.z() / kMm);
        out << buf;
      }
      for (const auto& t : m.faces) out << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
    }
    if (!out) throw RuntimeError(part + ": write failed");
  }
  if (std::rename(part.c_str(), path.c_str()) != 0) {
    std::remove(part.c_str());
    throw RuntimeError(path + ": cannot rename from " + part);
  }
}

}  // namespace braid
