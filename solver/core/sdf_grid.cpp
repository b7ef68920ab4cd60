#include "core/sdf_grid.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/errors.h"

namespace braid {

namespace {

// Cell index and local coordinate in [0,1] of a clamped coordinate along one axis.
inline void locate(Real u, int n, int& i, Real& t) {
  i = static_cast<int>(std::floor(u));
  i = std::clamp(i, 0, n - 2);
  t = std::clamp(u - i, Real(0), Real(1));
}

}  // namespace

bool SdfGrid::contains(const Vec3& x) const {
  const Vec3 hi = upper();
  return (x.array() >= origin.array()).all() && (x.array() <= hi.array()).all();
}

void SdfGrid::validate() const {
  if (dims[0] < 2 || dims[1] < 2 || dims[2] < 2)
    throw InputError("SDF grid needs at least 2 nodes along every axis");
  if (!(spacing > 0)) throw InputError("SDF grid spacing must be > 0");
  const size_t n = size_t(dims[0]) * dims[1] * dims[2];
  if (values.size() != n)
    throw InputError("SDF grid has " + std::to_string(values.size()) + " values, expected " +
                     std::to_string(n));
}

Vec3 SdfGrid::nodal_gradient(int i, int j, int k) const {
  const std::array<int, 3> c{{i, j, k}};
  Vec3 g;
  for (int a = 0; a < 3; ++a) {
    std::array<int, 3> lo = c, hi = c;
    lo[a] = std::max(c[a] - 1, 0);
    hi[a] = std::min(c[a] + 1, dims[a] - 1);
    g[a] = (values[index(hi[0], hi[1], hi[2])] - values[index(lo[0], lo[1], lo[2])]) /
           (spacing * (hi[a] - lo[a]));
  }
  return g;
}

Real SdfGrid::value(const Vec3& x) const {
  const Vec3 xc = x.cwiseMax(origin).cwiseMin(upper());
  const Vec3 u = (xc - origin) / spacing;
  int i, j, k;
  Real tx, ty, tz;
  locate(u[0], dims[0], i, tx);
  locate(u[1], dims[1], j, ty);
  locate(u[2], dims[2], k, tz);
  Real v = 0;
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b)
      for (int c = 0; c < 2; ++c) {
        const Real w = (a ? tx : 1 - tx) * (b ? ty : 1 - ty) * (c ? tz : 1 - tz);
        v += w * values[index(i + a, j + b, k + c)];
      }
  return v - (x - xc).norm();
}

Real SdfGrid::value_and_normal(const Vec3& x, Vec3& normal, Normal mode, Real* gradient_norm) const {
  const Vec3 xc = x.cwiseMax(origin).cwiseMin(upper());
  const Vec3 u = (xc - origin) / spacing;
  int i, j, k;
  Real tx, ty, tz;
  locate(u[0], dims[0], i, tx);
  locate(u[1], dims[1], j, ty);
  locate(u[2], dims[2], k, tz);
  Real v = 0;
  Vec3 g = Vec3::Zero();
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b)
      for (int c = 0; c < 2; ++c) {
        const Real wx = a ? tx : 1 - tx, wy = b ? ty : 1 - ty, wz = c ? tz : 1 - tz;
        const Real val = values[index(i + a, j + b, k + c)];
        v += wx * wy * wz * val;
        if (mode == Normal::kInterpolated) {
          g += wx * wy * wz * nodal_gradient(i + a, j + b, k + c);
        } else {  // d/dx of the trilinear weights (times the spacing)
          g += val * Vec3((a ? 1 : -1) * wy * wz, wx * (b ? 1 : -1) * wz, wx * wy * (c ? 1 : -1));
        }
      }
  const Vec3 out = x - xc;
  const Real dout = out.norm();
  if (dout > 0) g = -out / dout;  // outside the box the field decreases away from it
  const Real gn = g.norm();
  normal = gn > 0 ? Vec3(g / gn) : Vec3::UnitZ();
  if (gradient_norm) *gradient_norm = mode == Normal::kGradient && dout == 0 ? gn / spacing : Real(1);
  return v - dout;
}

}  // namespace braid
