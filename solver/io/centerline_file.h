// Centerline polylines of user arteries: CSV or VTK PolyData (.vtp, ASCII), in mm.
//
// CSV: one point per line "x, y, z" or "x, y, z, r" (r = lumen radius), commas or
// blanks; '#' starts a comment; one non-numeric header line is allowed.
// VTP: the <Points> DataArray (format="ascii"); if a <Lines> connectivity array is
// present it gives the order; an optional point-data array named "radius" gives r.
// Points run proximal -> distal.  In memory SI (m).
#pragma once

#include <string>
#include <vector>

#include "core/types.h"

namespace braid {

struct CenterlinePolyline {
  std::vector<Vec3> points;  ///< #M [m]
  std::vector<Real> radii;   ///< #M [m], or empty if the file has none
};

/// Read .csv or .vtp; InputError naming the file and line otherwise (>= 2 distinct points).
CenterlinePolyline read_centerline(const std::string& path);
/// Write .csv or .vtp (ASCII), mm.
void write_centerline(const std::string& path, const CenterlinePolyline& c);

}  // namespace braid
