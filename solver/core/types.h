// Precision and vector aliases for all of braidsim (one switch, STYLE.md).
//
// Units: the solver works in SI throughout (m, kg, s, N, rad). Configuration files may
// use other units; they are converted where they are read (solver/io), never inside
// the core.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace braid {

using Real = double;
using Vec3 = Eigen::Matrix<Real, 3, 1>;
using Vec4 = Eigen::Matrix<Real, 4, 1>;
using Mat3 = Eigen::Matrix<Real, 3, 3>;
using Quat = Eigen::Quaternion<Real>;
using VecX = Eigen::Matrix<Real, Eigen::Dynamic, 1>;

}  // namespace braid
