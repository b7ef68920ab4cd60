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

namespace {

// Does segment p-q cross triangle (a, b, c) strictly inside both (Moller & Trumbore 1997)?
bool segment_hits_triangle(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 d = q - p, e1 = b - a, e2 = c - a;
  const Vec3 h = d.cross(e2);
  const Real det = e1.dot(h);
  const Real scale = e1.norm() * e2.norm() * d.norm();
  if (!(std::abs(det) > 1e-12 * scale)) return false;  // parallel or coplanar: not tested
  const Real inv = 1 / det;
  const Vec3 s = p - a;
  const Real u = inv * s.dot(h);
  if (u <= 0 || u >= 1) return false;
  const Vec3 qv = s.cross(e1);
  const Real v = inv * d.dot(qv);
  if (v <= 0 || u + v >= 1) return false;
  const Real t = inv * e2.dot(qv);
  return t > 0 && t < 1;
}

}  // namespace

void check_no_self_intersection(const TriangleMesh& m, const std::string& name) {
  const size_t nf = m.faces.size();
  if (nf < 2) return;
  std::vector<Vec3> lo(nf), hi(nf);
  Vec3 glo = Vec3::Constant(std::numeric_limits<Real>::infinity()), ghi = -glo;
  Real mean = 0;
  for (size_t f = 0; f < nf; ++f) {
    lo[f] = hi[f] = m.vertices[m.faces[f][0]];
    for (int k = 1; k < 3; ++k) {
      lo[f] = lo[f].cwiseMin(m.vertices[m.faces[f][k]]);
      hi[f] = hi[f].cwiseMax(m.vertices[m.faces[f][k]]);
    }
    glo = glo.cwiseMin(lo[f]);
    ghi = ghi.cwiseMax(hi[f]);
    mean += (hi[f] - lo[f]).maxCoeff() / nf;
  }
  // broad phase: a uniform grid of cells about two mean face sizes, at most ~64^3 cells
  const Vec3 ext = ghi - glo;
  Real cell = std::max({2 * mean, ext.maxCoeff() / 64, Real(1e-300)});
  std::array<long, 3> dims;
  for (int k = 0; k < 3; ++k) dims[k] = std::max(1L, static_cast<long>(std::ceil(ext[k] / cell)));
  auto idx = [&](const Vec3& p, int k) {
    return std::clamp(static_cast<long>((p[k] - glo[k]) / cell), 0L, dims[k] - 1);
  };
  std::unordered_map<long, std::vector<int>> cells;
  for (size_t f = 0; f < nf; ++f)
    for (long i = idx(lo[f], 0); i <= idx(hi[f], 0); ++i)
      for (long j = idx(lo[f], 1); j <= idx(hi[f], 1); ++j)
        for (long k = idx(lo[f], 2); k <= idx(hi[f], 2); ++k)
          cells[(i * dims[1] + j) * dims[2] + k].push_back(static_cast<int>(f));
  auto hits = [&](int f, int g) {  // an edge of f through g
    const auto& a = m.faces[f];
    const auto& b = m.faces[g];
    for (int k = 0; k < 3; ++k)
      if (segment_hits_triangle(m.vertices[a[k]], m.vertices[a[(k + 1) % 3]], m.vertices[b[0]],
                                m.vertices[b[1]], m.vertices[b[2]]))
        return true;
    return false;
  };
  for (const auto& kv : cells) {
    const std::vector<int>& list = kv.second;
    for (size_t x = 0; x < list.size(); ++x)
      for (size_t y = x + 1; y < list.size(); ++y) {
        const int f = list[x], g = list[y];
        if ((lo[f].array() > hi[g].array()).any() || (lo[g].array() > hi[f].array()).any()) continue;
        bool shared = false;
        for (int a : m.faces[f])
          for (int b : m.faces[g]) shared = shared || a == b;
        if (shared) continue;
        if (hits(f, g) || hits(g, f)) {
          const Vec3 c = (m.vertices[m.faces[f][0]] + m.vertices[m.faces[f][1]] + m.vertices[m.faces[f][2]]) / 3;
          throw InputError(name + ": the surface intersects itself: faces " + std::to_string(f) + " and " +
                           std::to_string(g) + " cross near (" + std::to_string(1e3 * c.x()) + ", " +
                           std::to_string(1e3 * c.y()) + ", " + std::to_string(1e3 * c.z()) +
                           ") mm (the inside/outside sign needs a surface that does not cross itself)");
        }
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
