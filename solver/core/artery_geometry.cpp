#include "core/artery_geometry.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/errors.h"

namespace braid {

namespace {
constexpr Real kPi = 3.14159265358979323846;

// Point/tangent on the (infinite) arc, exact also for kappa -> 0.
void arc(Real kappa, Real s, Vec3& x, Vec3& t) {
  const Real phi = kappa * s;
  t = Vec3(std::sin(phi), 0, std::cos(phi));
  if (std::abs(phi) < 1e-6) {
    // series: (1 - cos phi)/kappa = kappa s^2/2 - ..., sin(phi)/kappa = s - kappa^2 s^3/6
    x = Vec3(0.5 * kappa * s * s * (1 - phi * phi / 12), 0, s * (1 - phi * phi / 6));
  } else {
    x = Vec3((1 - std::cos(phi)) / kappa, 0, std::sin(phi) / kappa);
  }
}

// Append uniformly spaced samples of (a, b], spacing <= h.
void segment(std::vector<Real>& s, Real a, Real b, Real h) {
  const int n = std::max(1, static_cast<int>(std::ceil((b - a) / h - 1e-9)));
  for (int i = 1; i <= n; ++i) s.push_back(a + (b - a) * i / n);
}
}  // namespace

void validate(const ArteryParams& p) {
  if (!(p.curvature >= 0) || !std::isfinite(p.curvature)) throw InputError("curvature must be >= 0");
  if (!(p.arc_length > 0)) throw InputError("arc_length must be > 0");
  if (!(p.diameter > 0)) throw InputError("diameter must be > 0");
  if (!(p.proximal_length >= 0) || !(p.distal_length >= 0))
    throw InputError("proximal_length and distal_length must be >= 0");
  if (!(p.sample_spacing > 0)) throw InputError("sample_spacing must be > 0");
  if (p.curvature * p.arc_length > 2 * kPi)
    throw InputError("curvature * arc_length exceeds a full turn (the vessel would overlap itself)");
  if (p.curvature * 0.5 * p.diameter >= 1)
    throw InputError("curvature must be below 2/diameter (the lumen would fold)");
  if (p.sample_spacing > 0.25 * p.arc_length) throw InputError("sample_spacing must be <= arc_length / 4");
}

Vec3 artery_point(const ArteryParams& p, Real s) {
  const Real h = 0.5 * p.arc_length;
  Vec3 x, t;
  if (s > h) {
    arc(p.curvature, h, x, t);
    return x + (s - h) * t;
  }
  if (s < -h) {
    arc(p.curvature, -h, x, t);
    return x + (s + h) * t;
  }
  arc(p.curvature, s, x, t);
  return x;
}

Vec3 artery_tangent(const ArteryParams& p, Real s) {
  const Real h = 0.5 * p.arc_length;
  Vec3 x, t;
  arc(p.curvature, std::clamp(s, -h, h), x, t);
  return t;
}

CenterlineSamples artery_centerline(const ArteryParams& p) {
  validate(p);
  const Real h = 0.5 * p.arc_length;
  CenterlineSamples c;
  c.s.push_back(-h - p.proximal_length);
  if (p.proximal_length > 0) segment(c.s, -h - p.proximal_length, -h, p.sample_spacing);
  segment(c.s, -h, 0, p.sample_spacing);
  segment(c.s, 0, h, p.sample_spacing);
  if (p.distal_length > 0) segment(c.s, h, h + p.distal_length, p.sample_spacing);
  for (Real s : c.s) {
    c.point.push_back(artery_point(p, s));
    c.tangent.push_back(artery_tangent(p, s));
  }
  return c;
}

}  // namespace braid
