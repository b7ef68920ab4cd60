// Exact signed distance to a closed triangle surface.
//
//   * closest point on a triangle: the Voronoi-region method of Ericson, "Real-Time
//     Collision Detection" (2005), section 5.1.5, which also says which feature (face,
//     edge, vertex) holds the closest point;
//   * acceleration: an axis-aligned bounding-box tree (median split on the widest axis of
//     the centroids, leaves of <= 4 primitives), depth-first with the nearer child first
//     and pruning by box distance;
//   * sign: angle-weighted pseudonormals (Baerentzen & Aanaes, IEEE TVCG 11(3), 2005):
//     the sign of (x - c) . n, with n the pseudonormal of the feature holding the closest
//     point c (face normal; sum of the two face normals of an edge; angle-weighted sum of
//     the face normals around a vertex).  Correct for any closed, manifold, consistently
//     oriented mesh, convex or not.
//
// Convention: outward face normals; signed_distance > 0 inside the enclosed volume (the
// lumen), < 0 outside, as in the SDF grid (sdf_grid.h).  SI units.
#pragma once

#include <array>
#include <vector>

#include "core/triangle_mesh.h"
#include "core/types.h"

namespace braid {

/// Feature of a triangle holding the closest point.
enum class TriFeature : int { kFace = 0, kVertex0, kVertex1, kVertex2, kEdge01, kEdge12, kEdge20 };

/// Closest point c on triangle (a, b, c) to x and the feature it lies on (Ericson 5.1.5).
Vec3 closest_point_on_triangle(const Vec3& x, const Vec3& a, const Vec3& b, const Vec3& c,
                               TriFeature& feature);

/// A bounding-box tree over primitives given by their boxes.
class AabbTree {
 public:
  struct Node {
    Vec3 lo, hi;
    int first = 0, count = 0;  ///< leaf: primitives order[first, first + count)
    int left = -1, right = -1; ///< inner node children
  };
  AabbTree() = default;
  /// lo, hi  #P boxes.
  AabbTree(const std::vector<Vec3>& lo, const std::vector<Vec3>& hi, int leaf_size = 4);

  /// Smallest leaf_d2(slot, best2) below `bound2` (squared); `slot` indexes order() (the
  /// primitive is order()[slot]); `leaf_d2` returns a squared distance and may record the
  /// argmin.  Returns bound2 if nothing is closer.
  template <class F> Real nearest(const Vec3& x, Real bound2, F&& leaf_d2) const;

  const std::vector<Node>& nodes() const { return nodes_; }
  const std::vector<int>& order() const { return order_; }

 private:
  int build(int first, int count, const std::vector<Vec3>& lo, const std::vector<Vec3>& hi,
            const std::vector<Vec3>& centroid, int leaf_size);
  static Real box_d2(const Vec3& x, const Vec3& lo, const Vec3& hi) {
    return (lo - x).cwiseMax(x - hi).cwiseMax(0).squaredNorm();
  }
  std::vector<Node> nodes_;
  std::vector<int> order_;
};

class MeshDistance {
 public:
  /// Precondition: `mesh` closed, manifold, outward oriented (check_closed_manifold and
  /// signed_volume > 0); the mesh is copied.
  explicit MeshDistance(const TriangleMesh& mesh);

  /// Signed distance [m], > 0 inside.  `hint` (in/out, optional): a face likely to be
  /// near x (e.g. the neighbouring grid node's closest face), -1 if none; its distance
  /// starts the search as an upper bound.  On return it is the closest face.
  Real signed_distance(const Vec3& x, int* hint = nullptr) const;
  /// Unsigned distance and closest point.
  Real distance(const Vec3& x, Vec3* closest = nullptr, int* hint = nullptr) const;

  const TriangleMesh& mesh() const { return mesh_; }

 private:
  Real query(const Vec3& x, int hint, Vec3& c, int& face, TriFeature& feat) const;
  TriangleMesh mesh_;
  std::vector<std::array<Vec3, 3>> tri_;          ///< triangle corners in tree slot order
  std::vector<int> slot_of_face_;
  AabbTree tree_;
  std::vector<Vec3> face_normal_;                 ///< #F unit normals
  std::vector<std::array<Vec3, 3>> edge_normal_;  ///< #F pseudonormals of edges 01, 12, 20
  std::vector<Vec3> vertex_normal_;               ///< #V angle-weighted pseudonormals
};

// ---- template implementation ------------------------------------------------------------
template <class F> Real AabbTree::nearest(const Vec3& x, Real bound2, F&& leaf_d2) const {
  if (nodes_.empty()) return bound2;
  Real best = bound2;
  int stack[128];
  Real sd2[128];  // box distance of the stacked node (not recomputed when popped)
  int top = 0;
  stack[top] = 0;
  sd2[top++] = box_d2(x, nodes_[0].lo, nodes_[0].hi);
  while (top) {
    --top;
    if (sd2[top] >= best) continue;
    const Node& n = nodes_[stack[top]];
    if (n.left < 0) {
      for (int k = n.first; k < n.first + n.count; ++k) {
        const Real d2 = leaf_d2(k, best);
        if (d2 < best) best = d2;
      }
      continue;
    }
    const Real dl = box_d2(x, nodes_[n.left].lo, nodes_[n.left].hi);
    const Real dr = box_d2(x, nodes_[n.right].lo, nodes_[n.right].hi);
    // push the farther child first so the nearer one is popped next
    const bool left_first = dl < dr;
    const int a = left_first ? n.right : n.left, b = left_first ? n.left : n.right;
    const Real da = left_first ? dr : dl, db = left_first ? dl : dr;
    if (da < best) { stack[top] = a; sd2[top++] = da; }
    if (db < best) { stack[top] = b; sd2[top++] = db; }
  }
  return best;
}

}  // namespace braid
