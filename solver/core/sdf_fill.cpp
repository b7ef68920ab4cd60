#include "core/sdf_fill.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/errors.h"

namespace braid {

SdfGrid sdf_grid_box(const Vec3& lo, const Vec3& hi, Real spacing, Real padding) {
  if (!(spacing > 0)) throw InputError("SDF cell size must be > 0");
  if (!(padding >= 0)) throw InputError("SDF padding must be >= 0");
  SdfGrid g;
  g.spacing = spacing;
  g.origin = lo - Vec3::Constant(padding);
  const Vec3 ext = hi - lo + Vec3::Constant(2 * padding);
  double total = 1;
  for (int a = 0; a < 3; ++a) {
    g.dims[a] = std::max(2, static_cast<int>(std::ceil(ext[a] / spacing - 1e-9)) + 1);
    total *= g.dims[a];
  }
  if (total > 1.0e9)
    throw InputError("SDF grid of " + std::to_string(g.dims[0]) + " x " + std::to_string(g.dims[1]) +
                     " x " + std::to_string(g.dims[2]) + " nodes is too large: increase the cell size");
  g.values.assign(static_cast<size_t>(total), 0);
  return g;
}

TubeDistance::TubeDistance(const std::vector<Vec3>& points, const std::vector<Real>& radii, Real extension)
    : p_(points), r_(radii) {
  if (p_.size() < 2 || r_.size() != p_.size()) throw InputError("tube: needs >= 2 points with radii");
  const size_t m = p_.size();
  p_.front() += extension * (p_[0] - p_[1]).normalized();
  p_.back() += extension * (p_[m - 1] - p_[m - 2]).normalized();
  std::vector<Vec3> lo(m - 1), hi(m - 1);
  for (size_t i = 0; i + 1 < m; ++i) {
    lo[i] = p_[i].cwiseMin(p_[i + 1]);
    hi[i] = p_[i].cwiseMax(p_[i + 1]);
  }
  tree_ = AabbTree(lo, hi, 2);
}

Real TubeDistance::signed_distance(const Vec3& x, int& hint) const {
  auto seg_d2 = [&](int i, Real& t) {
    const Vec3 d = p_[i + 1] - p_[i];
    t = std::clamp((x - p_[i]).dot(d) / d.squaredNorm(), Real(0), Real(1));
    return (x - p_[i] - t * d).squaredNorm();
  };
  Real b2 = std::numeric_limits<Real>::infinity(), tbest = 0;
  int seg = -1;
  if (hint >= 0 && hint + 1 < static_cast<int>(p_.size())) {
    seg = hint;
    b2 = seg_d2(seg, tbest);
  }
  const Real best = tree_.nearest(x, b2, [&](int k, Real cur) {
    const int i = tree_.order()[k];
    Real t;
    const Real d2 = seg_d2(i, t);
    if (d2 < cur) {
      seg = i;
      tbest = t;
    }
    return d2;
  });
  hint = seg;
  const Real r = (1 - tbest) * r_[seg] + tbest * r_[seg + 1];
  return r - std::sqrt(best);
}

void fill_sdf(SdfGrid& g, const DistanceFn& f) {
  const int nx = g.dims[0], ny = g.dims[1], nz = g.dims[2];
  const long lines = static_cast<long>(nx) * ny;
#pragma omp parallel for schedule(dynamic, 16)
  for (long line = 0; line < lines; ++line) {
    const int i = static_cast<int>(line / ny), j = static_cast<int>(line % ny);
    int hint = -1;
    for (int k = 0; k < nz; ++k) g.values[g.index(i, j, k)] = f(g.node(i, j, k), hint);
  }
}

void fill_sdf(SdfGrid& g, const TubeDistance& tube) {
  fill_sdf(g, [&](const Vec3& x, int& h) { return tube.signed_distance(x, h); });
}

void fill_sdf(SdfGrid& g, const MeshDistance& mesh) {
  fill_sdf(g, [&](const Vec3& x, int& h) { return mesh.signed_distance(x, &h); });
}

}  // namespace braid
