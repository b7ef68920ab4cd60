#include "core/mesh_distance.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "core/errors.h"

namespace braid {

Vec3 closest_point_on_triangle(const Vec3& x, const Vec3& a, const Vec3& b, const Vec3& c,
                               TriFeature& feature) {
  const Vec3 ab = b - a, ac = c - a, ap = x - a;
  const Real d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) {
    feature = TriFeature::kVertex0;
    return a;
  }
  const Vec3 bp = x - b;
  const Real d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) {
    feature = TriFeature::kVertex1;
    return b;
  }
  const Real vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    feature = TriFeature::kEdge01;
    return a + (d1 / (d1 - d3)) * ab;
  }
  const Vec3 cp = x - c;
  const Real d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) {
    feature = TriFeature::kVertex2;
    return c;
  }
  const Real vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    feature = TriFeature::kEdge20;
    return a + (d2 / (d2 - d6)) * ac;
  }
  const Real va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    feature = TriFeature::kEdge12;
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  }
  feature = TriFeature::kFace;
  const Real denom = 1 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

AabbTree::AabbTree(const std::vector<Vec3>& lo, const std::vector<Vec3>& hi, int leaf_size) {
  const int n = static_cast<int>(lo.size());
  if (n == 0) return;
  order_.resize(n);
  std::iota(order_.begin(), order_.end(), 0);
  std::vector<Vec3> centroid(n);
  for (int i = 0; i < n; ++i) centroid[i] = 0.5 * (lo[i] + hi[i]);
  nodes_.reserve(2 * n / leaf_size + 2);
  build(0, n, lo, hi, centroid, leaf_size);
}

int AabbTree::build(int first, int count, const std::vector<Vec3>& lo, const std::vector<Vec3>& hi,
                    const std::vector<Vec3>& centroid, int leaf_size) {
  const int id = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  Vec3 blo = Vec3::Constant(std::numeric_limits<Real>::infinity()), bhi = -blo;
  Vec3 clo = blo, chi = bhi;
  for (int k = first; k < first + count; ++k) {
    blo = blo.cwiseMin(lo[order_[k]]);
    bhi = bhi.cwiseMax(hi[order_[k]]);
    clo = clo.cwiseMin(centroid[order_[k]]);
    chi = chi.cwiseMax(centroid[order_[k]]);
  }
  nodes_[id].lo = blo;
  nodes_[id].hi = bhi;
  if (count <= leaf_size) {
    nodes_[id].first = first;
    nodes_[id].count = count;
    return id;
  }
  int axis;
  (chi - clo).maxCoeff(&axis);
  const int mid = first + count / 2;
  std::nth_element(order_.begin() + first, order_.begin() + mid, order_.begin() + first + count,
                   [&](int a, int b) { return centroid[a][axis] < centroid[b][axis]; });
  const int l = build(first, mid - first, lo, hi, centroid, leaf_size);
  const int r = build(mid, first + count - mid, lo, hi, centroid, leaf_size);
  nodes_[id].left = l;
  nodes_[id].right = r;
  return id;
}

MeshDistance::MeshDistance(const TriangleMesh& mesh) : mesh_(mesh) {
  const int nf = mesh_.num_faces();
  const auto& V = mesh_.vertices;
  std::vector<Vec3> lo(nf), hi(nf);
  face_normal_.resize(nf);
  edge_normal_.assign(nf, {{Vec3::Zero(), Vec3::Zero(), Vec3::Zero()}});
  vertex_normal_.assign(V.size(), Vec3::Zero());
  for (int f = 0; f < nf; ++f) {
    const auto& t = mesh_.faces[f];
    lo[f] = V[t[0]].cwiseMin(V[t[1]]).cwiseMin(V[t[2]]);
    hi[f] = V[t[0]].cwiseMax(V[t[1]]).cwiseMax(V[t[2]]);
    const Vec3 n = (V[t[1]] - V[t[0]]).cross(V[t[2]] - V[t[0]]);
    if (!(n.norm() > 0)) throw InputError("mesh face " + std::to_string(f) + " has zero area");
    face_normal_[f] = n.normalized();
    for (int k = 0; k < 3; ++k) {
      const Vec3 e1 = (V[t[(k + 1) % 3]] - V[t[k]]).normalized();
      const Vec3 e2 = (V[t[(k + 2) % 3]] - V[t[k]]).normalized();
      const Real angle = std::acos(std::clamp(e1.dot(e2), Real(-1), Real(1)));
      vertex_normal_[t[k]] += angle * face_normal_[f];
    }
  }
  // Edge pseudonormals: the sum of the normals of the two faces sharing the edge.
  std::vector<std::pair<uint64_t, int>> half;  // (undirected key, face * 3 + k)
  half.reserve(3 * nf);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const uint64_t a = mesh_.faces[f][k], b = mesh_.faces[f][(k + 1) % 3];
      half.emplace_back((std::min(a, b) << 32) | std::max(a, b), 3 * f + k);
    }
  std::sort(half.begin(), half.end());
  for (size_t i = 0; i < half.size();) {
    size_t j = i;
    Vec3 sum = Vec3::Zero();
    while (j < half.size() && half[j].first == half[i].first) sum += face_normal_[half[j++].second / 3];
    for (size_t k = i; k < j; ++k) edge_normal_[half[k].second / 3][half[k].second % 3] = sum;
    i = j;
  }
  tree_ = AabbTree(lo, hi);
  tri_.resize(nf);
  slot_of_face_.resize(nf);
  for (int k = 0; k < nf; ++k) {
    const auto& t = mesh_.faces[tree_.order()[k]];
    tri_[k] = {{V[t[0]], V[t[1]], V[t[2]]}};
    slot_of_face_[tree_.order()[k]] = k;
  }
}

Real MeshDistance::query(const Vec3& x, int hint, Vec3& c, int& face, TriFeature& feat) const {
  Real b2 = std::numeric_limits<Real>::infinity();
  int slot = -1;
  if (hint >= 0 && hint < mesh_.num_faces()) {
    const auto& t = tri_[slot_of_face_[hint]];
    c = closest_point_on_triangle(x, t[0], t[1], t[2], feat);
    b2 = (x - c).squaredNorm();
    slot = slot_of_face_[hint];
  }
  const Real best = tree_.nearest(x, b2, [&](int k, Real cur) {
    const auto& t = tri_[k];
    // cheap reject: the triangle's box is farther than the current best
    const Vec3 lo = t[0].cwiseMin(t[1]).cwiseMin(t[2]), hi = t[0].cwiseMax(t[1]).cwiseMax(t[2]);
    if ((lo - x).cwiseMax(x - hi).cwiseMax(0).squaredNorm() >= cur) return cur;
    TriFeature fe;
    const Vec3 p = closest_point_on_triangle(x, t[0], t[1], t[2], fe);
    const Real d2 = (x - p).squaredNorm();
    if (d2 < cur) {
      c = p;
      slot = k;
      feat = fe;
    }
    return d2;
  });
  if (slot < 0) throw RuntimeError("mesh distance query found no triangle");
  face = tree_.order()[slot];
  return std::sqrt(best);
}

Real MeshDistance::distance(const Vec3& x, Vec3* closest, int* hint) const {
  Vec3 c;
  int f;
  TriFeature fe;
  const Real d = query(x, hint ? *hint : -1, c, f, fe);
  if (closest) *closest = c;
  if (hint) *hint = f;
  return d;
}

Real MeshDistance::signed_distance(const Vec3& x, int* hint) const {
  Vec3 c;
  int f;
  TriFeature fe = TriFeature::kFace;
  const Real d = query(x, hint ? *hint : -1, c, f, fe);
  if (hint) *hint = f;
  if (d == 0) return 0;
  const auto& t = mesh_.faces[f];
  Vec3 n = face_normal_[f];
  switch (fe) {
    case TriFeature::kFace: n = face_normal_[f]; break;
    case TriFeature::kVertex0: n = vertex_normal_[t[0]]; break;
    case TriFeature::kVertex1: n = vertex_normal_[t[1]]; break;
    case TriFeature::kVertex2: n = vertex_normal_[t[2]]; break;
    case TriFeature::kEdge01: n = edge_normal_[f][0]; break;
    case TriFeature::kEdge12: n = edge_normal_[f][1]; break;
    case TriFeature::kEdge20: n = edge_normal_[f][2]; break;
  }
  return (x - c).dot(n) > 0 ? -d : d;
}

}  // namespace braid
