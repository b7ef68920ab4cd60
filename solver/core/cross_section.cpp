#include "core/cross_section.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>

namespace braid {

std::vector<Vec3> plane_crossings(const std::vector<Vec3>& x,
                                  const std::vector<std::array<int64_t, 2>>& elements,
                                  const Vec3& origin, const Vec3& normal, Real search_radius) {
  std::vector<Vec3> out;
  std::vector<char> on_plane;  // nodes with d = 0 exactly that a segment leaves from
  const Real r2 = search_radius * search_radius;
  auto keep = [&](const Vec3& p) {
    if ((p - origin).squaredNorm() <= r2) out.push_back(p);
  };
  for (const auto& e : elements) {
    const Vec3& xi = x[static_cast<size_t>(e[0])];
    const Vec3& xj = x[static_cast<size_t>(e[1])];
    const Real di = normal.dot(xi - origin);
    const Real dj = normal.dot(xj - origin);
    if ((di < 0 && dj > 0) || (di > 0 && dj < 0)) {
      keep(xi + (di / (di - dj)) * (xj - xi));
    } else if ((di == 0) != (dj == 0)) {
      if (on_plane.empty()) on_plane.assign(x.size(), 0);
      on_plane[static_cast<size_t>(di == 0 ? e[0] : e[1])] = 1;
    }
  }
  for (size_t i = 0; i < on_plane.size(); ++i)
    if (on_plane[i]) keep(x[i]);
  return out;
}

SectionShape section_shape(const std::vector<Vec3>& points, const Vec3& normal, int min_points) {
  SectionShape s;
  s.count = static_cast<int>(points.size());
  const Real nan = std::numeric_limits<Real>::quiet_NaN();
  if (s.count == 0 || s.count < min_points) {
    s.a = s.b = s.phi = s.diameter = nan;
    s.centroid = Vec3::Constant(nan);
    return s;
  }
  Vec3 c = Vec3::Zero();
  for (const auto& p : points) c += p;
  c /= static_cast<Real>(s.count);
  s.centroid = c;
  // Orthonormal in-plane basis (e1, e2): e1 from the axis least aligned with n.
  const Vec3 n = normal.normalized();
  Eigen::Index k;
  n.cwiseAbs().minCoeff(&k);
  const Vec3 e1 = (Vec3::Unit(k) - n[k] * n).normalized();
  const Vec3 e2 = n.cross(e1);
  Eigen::Matrix<Real, 2, 2> S = Eigen::Matrix<Real, 2, 2>::Zero();
  for (const auto& p : points) {
    const Eigen::Matrix<Real, 2, 1> q(e1.dot(p - c), e2.dot(p - c));
    S += q * q.transpose();
  }
  S /= static_cast<Real>(s.count);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<Real, 2, 2>> es(S, Eigen::EigenvaluesOnly);
  const Real l1 = std::max(es.eigenvalues()[1], Real(0));  // ascending order
  const Real l2 = std::max(es.eigenvalues()[0], Real(0));
  s.a = std::sqrt(2 * l1);
  s.b = std::sqrt(2 * l2);
  s.diameter = s.a + s.b;
  s.phi = s.diameter > 0 ? (s.a - s.b) / s.diameter : nan;
  return s;
}

std::vector<Real> binned_sum(const std::vector<Real>& s, const std::vector<Real>& value,
                             Real s0, Real width, int nbins) {
  std::vector<Real> out(static_cast<size_t>(std::max(nbins, 0)), 0.0);
  for (size_t i = 0; i < s.size() && i < value.size(); ++i) {
    const Real u = (s[i] - s0) / width;
    if (!(u >= 0)) continue;
    const long k = static_cast<long>(std::floor(u));
    if (k < nbins) out[static_cast<size_t>(k)] += value[i];
  }
  return out;
}

}  // namespace braid
