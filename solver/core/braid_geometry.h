// A braided stent as two hands of helical wires (paper section 2.2, Fig. 1).
//
// Geometry (docs/geometry.md has the derivation):
//
//   stent axis z, centred at z = 0, distal end +z; length L, braid angle alpha between
//   a wire and the axis, wire-centre radius R = OD/2 - d/2 (the perfect helix touches
//   the outer diameter OD with its outer surface).  Wire w of hand h (+1 / -1), phase
//   phi_w, arc length u in [0, L / cos(alpha)]:
//
//     z(u) = -L/2 + u cos(alpha),   theta(u) = phi_w + h z(u) tan(alpha) / R
//     x    = (R + A w(z)) (cos theta, sin theta, z)       (A w(z): interlacing undulation)
//
//   The reference (stress-free) configuration is the perfect helix (A = 0); its Frenet
//   triad (d1 = tangent, d2 = principal normal towards the axis, d3 = binormal) has the
//   constant Darboux vector, in the triad,
//
//     kappa0 = (tau, 0, kappa),  kappa = sin^2(alpha) / R,  tau = h sin(alpha) cos(alpha) / R.
//
//   Crossings: the hand(+1) wire i and the hand(-1) wire j cross where
//   theta_i - theta_j = 2 pi m, i.e. on axial levels z_l = l dz, dz = pi R / (N_h tan alpha)
//   (N_h = wires per hand); each level holds N_h crossings and every wire crosses once per
//   level, at level l wire i (+) meets wire j = (i + l) mod N_h (-).
//   Over/under (true = the hand(+1) wire is radially outside):
//     one-over-one:  over(i, l) = l even
//     two-over-two:  over(i, l) = floor((l + 2 i) / 2) even      (needs N_h even)
//
// Wires 0..N_h-1 are hand +1 (phase 2 pi i / N_h), wires N_h..2 N_h-1 hand -1 (phase
// 2 pi j / N_h); a crossing level sits at z = 0.  SI units throughout.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "core/types.h"

namespace braid {

enum class BraidPattern { kOneOverOne, kTwoOverTwo };

/// Inputs of the braid generator (SI).  Defaults: the paper's stent.
struct BraidParams {
  int n_wires = 24;                    ///< total wires, even (two hands of n_wires / 2)
  Real outer_diameter = 5e-3;          ///< braid outer diameter OD [m]
  Real length = 22.7e-3;               ///< axial length L [m]
  Real braid_angle = 0.785398163397448;///< angle between wire and stent axis [rad]
  Real wire_diameter = 40e-6;          ///< d [m]
  int elements_per_wire = 0;           ///< if > 0 it wins over element_length
  Real element_length = 0.15e-3;       ///< target element length [m] (count rounded)
  BraidPattern pattern = BraidPattern::kOneOverOne;
  Real undulation = 20e-6;             ///< radial interlacing amplitude A [m] (over +A, under -A)
};

/// One wire crossing (from the analytic lattice above).
struct BraidCrossing {
  int wire_a = 0, wire_b = 0;          ///< wire_a hand +1, wire_b hand -1
  int element_a = 0, element_b = 0;    ///< global element indices
  Real param_a = 0, param_b = 0;       ///< position along the element, [0, 1]
  bool a_over = false;                 ///< wire_a radially outside wire_b
  Real z = 0;                          ///< axial position [m]
  int level = 0;                       ///< axial level index l (z = l dz)
};

/// The generated stent: node chains, triads, elements, crossings.
///   position, ref_position  #N; triad, ref_triad #N (columns d1 = tangent, d2, d3);
///   element_nodes, element_wire, rest_length, kappa0 #E; wire_* #W; crossings #C.
struct BraidGeometry {
  std::vector<Vec3> position;          ///< initial positions (with undulation) [m]
  std::vector<Mat3> triad;             ///< initial triads
  std::vector<Vec3> ref_position;      ///< stress-free perfect helix [m]
  std::vector<Mat3> ref_triad;         ///< stress-free Frenet triads
  std::vector<int> node_wire;
  std::vector<std::array<int, 2>> element_nodes;
  std::vector<int> element_wire;
  std::vector<Real> rest_length;       ///< chord length of the reference helix [m]
  std::vector<Vec3> kappa0;            ///< (twist, kappa2, kappa3) [1/m] in the element triad
  std::vector<int> wire_first_node, wire_node_count, wire_first_element, wire_hand;
  std::vector<BraidCrossing> crossings;
  Real wire_radius_center = 0;         ///< R [m]
  Real wire_length = 0;                ///< L / cos(alpha) [m]
  Real level_spacing = 0;              ///< dz [m]
};

/// Throws InputError (naming the parameter) for impossible inputs.
void validate(const BraidParams& p);
/// Build the braid (pure function of the parameters).
BraidGeometry braided_stent(const BraidParams& p);

/// Analytic number of crossings: N_h * (2 floor(L / (2 dz)) + 1) (levels with |z_l| <= L/2).
int braid_crossing_count(const BraidParams& p);
/// Over/under of the hand(+1) wire i at level l (see the header comment).
bool braid_plus_over(BraidPattern pattern, int i, int level);
std::string to_string(BraidPattern p);

}  // namespace braid
