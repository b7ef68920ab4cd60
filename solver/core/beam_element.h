// The two-node 3-D corotational beam element (Crisfield 1990; Battini & Pacoste 2002,
// CMAME 191, sec. 2-3, without warping) with natural twist and curvature: the kernel of
// the paper's eqs. 1-4.
//
//  Nodes a, b: positions x_a, x_b, triads R_a, R_b (columns d1, d2, d3).
//
//         R_a                      R_b
//          o------------------------o        r1 = (x_b - x_a)/l
//         x_a          r1 ->       x_b       q  = ½(R_a e2 + R_b e2)   (auxiliary vector)
//                                            r3 = r1 x q / |r1 x q|,  r2 = r3 x r1
//  Element frame R_r = [r1 r2 r3].  Local deformations (7):
//    u      = l - l0                                       (elongation)
//    th_a   = log(R_r^T R_a) - theta0_a,  th_b = log(R_r^T R_b) - theta0_b
//  (rotation vectors in element-frame components; theta0 are the same quantities in the
//  stress-free reference configuration, so any reference shape is stress-free).
//
//  Local energy (eq. 1 integrated over the element):
//    stretch = ½ EA u^2 / l0                               (linear interpolation, eq. 3 n)
//    twist   = ½ GJ (th_b1 - th_a1)^2 / l0                  (linear interpolation, m1)
//    bend    = (2 EI / l0) sum_{k=2,3} (th_ak^2 + th_ak th_bk + th_bk^2)   (cubic Hermite)
//  Local forces f_l = [N, m_a(3), m_b(3)] = dE/d(u, th_a, th_b).
//
//  Variations: dx, and spatial spins dw (R <- exp(dw) R).  d(u, th_a, th_b) = B^T dp with
//  the exact 12x7 matrix B (eq. 4): du = r1.(dx_b - dx_a);
//  dth_a = T_s^{-1}(log(R_r^T R_a)) R_r^T (dw_a - dw_r), dw_r the spin of the element frame
//  (Battini & Pacoste's G matrix).  The global internal force is f_g = B f_l = dE/dp;
//  the force ON the nodes is -f_g.
//
//  Natural curvature (stent.h5 /elements/kappa0, SPEC eq. 1 kappa^0):
//    kappa0 = (theta0_b - theta0_a) / l0
//  component 1 is the twist, 2 and 3 the curvatures about the element axes r2, r3 (for the
//  cubic Hermite field the mean curvature over the element is (th_b - th_a)/l0).
#pragma once

#include <Eigen/Core>

#include "core/rod_model.h"

namespace braid {

/// Result of one element evaluation: forces and moments ON its two nodes (= -dE/dp)
/// [N], [N m] and its strain energy split [J].
struct ElementForces {
  Vec3 f_a = Vec3::Zero(), m_a = Vec3::Zero(), f_b = Vec3::Zero(), m_b = Vec3::Zero();
  Real stretch = 0, bend = 0, twist = 0;
};

/// Element frame R_r = [r1 r2 r3] from the node positions and triads (see above).
Mat3 element_frame(const Vec3& xa, const Vec3& xb, const Mat3& Ra, const Mat3& Rb);

/// Stress-free local rotations theta0 = log(R_r^T R) of a reference configuration.
void reference_rotations(const Vec3& xa, const Vec3& xb, const Mat3& Ra, const Mat3& Rb,
                         Vec3& theta0_a, Vec3& theta0_b);

/// Natural twist and curvatures (kappa1 twist, kappa2, kappa3) [1/m] of an element.
Vec3 element_kappa0(const Element& e);

/// The 7 local deformations [u, th_a(3), th_b(3)] (theta0 subtracted) [m, rad].
Eigen::Matrix<Real, 7, 1> local_deformations(const Element& e, const Vec3& xa, const Vec3& xb,
                                             const Mat3& Ra, const Mat3& Rb);

/// Local forces f_l = dE/d(local deformations) (7) for a section and rest length.
Eigen::Matrix<Real, 7, 1> local_forces(const Section& s, Real l0,
                                       const Eigen::Matrix<Real, 7, 1>& local);

/// The exact 12x7 transformation B: f_g = B f_l, global order (x_a, w_a, x_b, w_b).
Eigen::Matrix<Real, 12, 7> transformation_matrix(const Element& e, const Vec3& xa, const Vec3& xb,
                                                 const Mat3& Ra, const Mat3& Rb);

/// The element kernel: forces on the nodes and energies (pure function, no allocation).
/// Equivalent to -B f_l, evaluated without forming B.
void beam_forces(const Section& s, const Element& e, const Vec3& xa, const Vec3& xb,
                 const Quat& qa, const Quat& qb, ElementForces& out);
/// The same kernel from the nodes' rotation matrices (Ra = qa.toRotationMatrix(), ...):
/// the assembly converts every node once instead of once per adjacent element.
void beam_forces(const Section& s, const Element& e, const Vec3& xa, const Vec3& xb,
                 const Mat3& Ra, const Mat3& Rb, ElementForces& out);

/// One element of beam_forces_pair.
struct BeamPairInput {
  const Section* s;
  const Element* e;
  const Vec3 *xa, *xb;
  const Mat3 *Ra, *Rb;
};
/// Two elements at once in the two lanes of a vector register: bitwise the results of two
/// beam_forces calls (one at a time when a local rotation is off the series path).
void beam_forces_pair(const BeamPairInput& p0, const BeamPairInput& p1, ElementForces& out0,
                      ElementForces& out1);

/// Four elements at once in the four lanes of an AVX register where the CPU has AVX
/// (checked once at run time; otherwise two pairs): bitwise the results of four
/// beam_forces calls.
void beam_forces_quad(const BeamPairInput* const in[4], ElementForces* const out[4]);
/// True when beam_forces_quad runs the four-lane AVX kernel on this CPU.
bool beam_forces_quad_vectorized();

/// Energy only (for finite-difference checks).
Real beam_energy(const Section& s, const Element& e, const Vec3& xa, const Vec3& xb,
                 const Quat& qa, const Quat& qb);

}  // namespace braid
