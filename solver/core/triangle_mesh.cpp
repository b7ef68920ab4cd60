#include "core/triangle_mesh.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

#include "core/errors.h"

namespace braid {

void check_closed_manifold(const TriangleMesh& m, const std::string& name) {
  const int nv = static_cast<int>(m.vertices.size());
  if (m.faces.empty()) throw InputError(name + ": mesh has no triangles");
  // directed edge (a, b) -> count
  std::unordered_map<uint64_t, int> directed;
  directed.reserve(3 * m.faces.size());
  auto key = [](int a, int b) { return (static_cast<uint64_t>(a) << 32) | static_cast<uint32_t>(b); };
  for (size_t f = 0; f < m.faces.size(); ++f) {
    const auto& t = m.faces[f];
    for (int k = 0; k < 3; ++k)
      if (t[k] < 0 || t[k] >= nv)
        throw InputError(name + ": face " + std::to_string(f) + " has a vertex index out of range");
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
      throw InputError(name + ": face " + std::to_string(f) + " is degenerate (repeated vertex)");
    const Vec3 n = (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]);
    if (!(n.norm() > 0)) throw InputError(name + ": face " + std::to_string(f) + " has zero area");
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      if (++directed[key(a, b)] > 1)
        throw InputError(name + ": edge (" + std::to_string(a) + ", " + std::to_string(b) +
                         ") is used twice in the same direction: the mesh is non-manifold or "
                         "inconsistently oriented (face " + std::to_string(f) + ")");
    }
  }
  for (const auto& kv : directed) {
    const int a = static_cast<int>(kv.first >> 32), b = static_cast<int>(kv.first & 0xffffffffu);
    if (!directed.count(key(b, a))) {
      const Vec3& p = m.vertices[a];
      throw InputError(name + ": the mesh is not closed: edge (" + std::to_string(a) + ", " +
                       std::to_string(b) + ") near (" + std::to_string(1e3 * p.x()) + ", " +
                       std::to_string(1e3 * p.y()) + ", " + std::to_string(1e3 * p.z()) +
                       ") mm borders only one face (a sign inside/outside needs a closed, "
                       "watertight surface: cap the open ends)");
    }
  }
}

Real signed_volume(const TriangleMesh& m) {
  Real v = 0;
  for (const auto& t : m.faces)
    v += m.vertices[t[0]].dot(m.vertices[t[1]].cross(m.vertices[t[2]]));
  return v / 6;
}

void flip_orientation(TriangleMesh& m) {
  for (auto& t : m.faces) std::swap(t[1], t[2]);
}

void bounds(const TriangleMesh& m, Vec3& lo, Vec3& hi) {
  lo = Vec3::Constant(std::numeric_limits<Real>::infinity());
  hi = -lo;
  for (const auto& v : m.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
}

TriangleMesh tube_mesh(const std::vector<Vec3>& points, const std::vector<Vec3>& tangents,
                       const std::vector<Real>& radii, int n_around) {
  const int M = static_cast<int>(points.size());
  if (M < 2 || static_cast<int>(tangents.size()) != M || static_cast<int>(radii.size()) != M)
    throw InputError("tube_mesh: needs >= 2 centerline points with tangents and radii");
  if (n_around < 3) throw InputError("tube_mesh: needs >= 3 vertices around");
  constexpr Real kPi = 3.14159265358979323846;
  TriangleMesh m;
  // Rotation-minimising frame by projection transport of the first normal.
  Vec3 t = tangents[0].normalized();
  Vec3 a = std::abs(t.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  Vec3 u = (a - a.dot(t) * t).normalized();
  for (int i = 0; i < M; ++i) {
    t = tangents[i].normalized();
    u = (u - u.dot(t) * t).normalized();
    const Vec3 v = t.cross(u);
    for (int k = 0; k < n_around; ++k) {
      const Real ph = 2 * kPi * k / n_around;
      m.vertices.push_back(points[i] + radii[i] * (std::cos(ph) * u + std::sin(ph) * v));
    }
  }
  // Walls: ring i vertex k at i*n + k.  Going around (u -> v) is counter-clockwise about
  // the tangent, so (i,k) -> (i,k+1) -> (i+1,k) faces outward.
  for (int i = 0; i + 1 < M; ++i)
    for (int k = 0; k < n_around; ++k) {
      const int k1 = (k + 1) % n_around;
      const int a0 = i * n_around + k, a1 = i * n_around + k1;
      const int b0 = (i + 1) * n_around + k, b1 = (i + 1) * n_around + k1;
      m.faces.push_back({{a0, b0, a1}});
      m.faces.push_back({{a1, b0, b1}});
    }
  // Caps: a centre vertex at each end.
  const int c0 = static_cast<int>(m.vertices.size());
  m.vertices.push_back(points.front());
  const int c1 = static_cast<int>(m.vertices.size());
  m.vertices.push_back(points.back());
  const int last = (M - 1) * n_around;
  for (int k = 0; k < n_around; ++k) {
    const int k1 = (k + 1) % n_around;
    m.faces.push_back({{c0, k, k1}});
    m.faces.push_back({{c1, last + k1, last + k}});
  }
  if (signed_volume(m) < 0) flip_orientation(m);
  return m;
}

}  // namespace braid
