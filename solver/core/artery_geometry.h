// The idealised artery centerline of the paper (section 2.2): straight - circular arc -
// straight in the x-z plane, tangent-continuous.
//
//   s = 0 at the arc midpoint (the origin), tangent +z there, bending towards +x;
//   arc for |s| <= a/2 (a = arc length), angle phi(s) = kappa s:
//     x(s) = ((1 - cos phi) / kappa, 0, sin phi / kappa),  t(s) = (sin phi, 0, cos phi)
//   beyond the arc ends the centerline continues straight along the end tangent,
//   proximal part s in [-a/2 - Lp, -a/2], distal part s in [a/2, a/2 + Ld].
//   kappa = 0 gives the straight z axis.  SI units.
#pragma once

#include <vector>

#include "core/types.h"

namespace braid {

struct ArteryParams {
  Real curvature = 0;          ///< kappa of the arc [1/m]
  Real arc_length = 22e-3;     ///< a [m]
  Real diameter = 4e-3;        ///< lumen diameter [m]
  Real proximal_length = 20e-3;///< straight part before the arc [m]
  Real distal_length = 20e-3;  ///< straight part after the arc [m]
  Real sample_spacing = 0.1e-3;///< target centerline sample spacing [m]
};

/// Throws InputError naming the parameter for impossible inputs (e.g. kappa a > 2 pi).
void validate(const ArteryParams& p);

/// Exact point and unit tangent at coordinate s (any s; straight beyond the ends).
Vec3 artery_point(const ArteryParams& p, Real s);
Vec3 artery_tangent(const ArteryParams& p, Real s);

/// Samples s_i (increasing, proximal end first) with spacing <= sample_spacing; the arc
/// ends and s = 0 are always samples.   s, point, tangent  #M.
struct CenterlineSamples {
  std::vector<Real> s;
  std::vector<Vec3> point;
  std::vector<Vec3> tangent;
};
CenterlineSamples artery_centerline(const ArteryParams& p);

}  // namespace braid
