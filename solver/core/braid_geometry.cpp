#include "core/braid_geometry.h"

#include <cmath>

#include "core/errors.h"

namespace braid {

namespace {

constexpr Real kPi = 3.14159265358979323846;

// Frame of the cylinder at angle theta.
inline Vec3 e_r(Real th) { return Vec3(std::cos(th), std::sin(th), 0); }
inline Vec3 e_theta(Real th) { return Vec3(-std::sin(th), std::cos(th), 0); }

int mod(int a, int n) { return ((a % n) + n) % n; }

}  // namespace

std::string to_string(BraidPattern p) {
  return p == BraidPattern::kOneOverOne ? "1-over-1" : "2-over-2";
}

bool braid_plus_over(BraidPattern pattern, int i, int level) {
  if (pattern == BraidPattern::kOneOverOne) return mod(level, 2) == 0;
  // floor((l + 2 i) / 2) even, with floor division for negative levels.
  const int x = level + 2 * i;
  const int q = (x >= 0) ? x / 2 : -((-x + 1) / 2);
  return mod(q, 2) == 0;
}

void validate(const BraidParams& p) {
  if (p.n_wires < 2 || p.n_wires % 2)
    throw InputError("n_wires must be even and >= 2 (two hands), got " + std::to_string(p.n_wires));
  if (p.pattern == BraidPattern::kTwoOverTwo && (p.n_wires / 2) % 2)
    throw InputError("n_wires: the two-over-two pattern needs an even number of wires per hand "
                     "(n_wires a multiple of 4), got " + std::to_string(p.n_wires));
  if (!(p.wire_diameter > 0)) throw InputError("wire_diameter must be > 0");
  if (!(p.outer_diameter > 2 * p.wire_diameter))
    throw InputError("outer_diameter must exceed twice the wire diameter");
  if (!(p.length > 0)) throw InputError("length must be > 0");
  if (!(p.braid_angle > 0 && p.braid_angle < 0.5 * kPi * (1 - 1e-9)))
    throw InputError("braid_angle must be in (0, 90) degrees");
  if (p.elements_per_wire <= 0 && !(p.element_length > 0))
    throw InputError("element_length must be > 0 (or give elements_per_wire)");
  const Real R = 0.5 * (p.outer_diameter - p.wire_diameter);
  if (!(p.undulation >= 0) || !(p.undulation < 0.25 * R))
    throw InputError("undulation must be in [0, R/4) with R the wire-centre radius");
}

int braid_crossing_count(const BraidParams& p) {
  const int nh = p.n_wires / 2;
  const Real R = 0.5 * (p.outer_diameter - p.wire_diameter);
  const Real dz = kPi * R / (nh * std::tan(p.braid_angle));
  const int lmax = static_cast<int>(std::floor(0.5 * p.length / dz + 1e-12));
  return nh * (2 * lmax + 1);
}

BraidGeometry braided_stent(const BraidParams& p) {
  validate(p);
  BraidGeometry g;
  const int nh = p.n_wires / 2;
  const Real ca = std::cos(p.braid_angle), sa = std::sin(p.braid_angle);
  const Real R = 0.5 * (p.outer_diameter - p.wire_diameter);
  const Real Lw = p.length / ca;
  const int ne = p.elements_per_wire > 0
                     ? p.elements_per_wire
                     : std::max(1, static_cast<int>(std::lround(Lw / p.element_length)));
  const Real du = Lw / ne;
  const Real dz = kPi * R / (nh * std::tan(p.braid_angle));
  const int lmax = static_cast<int>(std::floor(0.5 * p.length / dz + 1e-12));
  g.wire_radius_center = R;
  g.wire_length = Lw;
  g.level_spacing = dz;

  const Real kappa = sa * sa / R;
  for (int w = 0; w < p.n_wires; ++w) {
    const int hand = w < nh ? +1 : -1;
    const int idx = w < nh ? w : w - nh;
    const Real phi = 2 * kPi * idx / nh;
    const Real dth_du = hand * sa / R;

    // Undulation values at the crossing levels of this wire: +1 over, -1 under.
    std::vector<Real> wl(2 * lmax + 1);
    for (int l = -lmax; l <= lmax; ++l) {
      const bool plus_over =
          hand > 0 ? braid_plus_over(p.pattern, idx, l) : braid_plus_over(p.pattern, mod(idx - l, nh), l);
      const bool over = hand > 0 ? plus_over : !plus_over;
      wl[l + lmax] = over ? 1.0 : -1.0;
    }
    // Smooth C1 blend between levels, (1 - cos(pi t)) / 2; constant beyond the end levels.
    auto undulation = [&](Real z, Real& dwdz) {
      dwdz = 0;
      const Real x = z / dz;
      if (x <= -lmax) return wl.front();
      if (x >= lmax) return wl.back();
      int l = static_cast<int>(std::floor(x));
      l = std::min(l, lmax - 1);
      const Real t = x - l;
      const Real a = wl[l + lmax], b = wl[l + 1 + lmax];
      dwdz = (b - a) * 0.5 * kPi * std::sin(kPi * t) / dz;
      return a + (b - a) * 0.5 * (1 - std::cos(kPi * t));
    };

    g.wire_first_node.push_back(static_cast<int>(g.position.size()));
    g.wire_node_count.push_back(ne + 1);
    g.wire_first_element.push_back(static_cast<int>(g.element_nodes.size()));
    g.wire_hand.push_back(hand);
    const int n0 = static_cast<int>(g.position.size());
    for (int k = 0; k <= ne; ++k) {
      const Real u = k * du;
      const Real z = -0.5 * p.length + u * ca;
      const Real th = phi + dth_du * (u - 0.5 * Lw);  // phase phi at z = 0
      const Vec3 er = e_r(th), et = e_theta(th), ez(0, 0, 1);
      // Reference: perfect helix and its Frenet triad.
      const Vec3 t0 = hand * sa * et + ca * ez;
      const Vec3 n0v = -er;
      Mat3 F;
      F.col(0) = t0;
      F.col(1) = n0v;
      F.col(2) = t0.cross(n0v);
      g.ref_position.push_back(R * er + z * ez);
      g.ref_triad.push_back(F);
      // Initial: radial undulation, tangent-aligned triad (d2 = inward normal made
      // orthogonal to the tangent).
      Real dwdz;
      const Real wv = undulation(z, dwdz);
      const Real r = R + p.undulation * wv;
      const Vec3 dx = p.undulation * dwdz * ca * er + r * dth_du * et + ca * ez;
      const Vec3 t = dx.normalized();
      Vec3 d2 = -er - (-er).dot(t) * t;
      d2.normalize();
      Mat3 T;
      T.col(0) = t;
      T.col(1) = d2;
      T.col(2) = t.cross(d2);
      g.position.push_back(r * er + z * ez);
      g.triad.push_back(T);
      g.node_wire.push_back(w);
    }
    for (int k = 0; k < ne; ++k) {
      g.element_nodes.push_back({{n0 + k, n0 + k + 1}});
      g.element_wire.push_back(w);
      g.rest_length.push_back((g.ref_position[n0 + k + 1] - g.ref_position[n0 + k]).norm());
      g.kappa0.emplace_back(hand * sa * ca / R, 0, kappa);
    }
  }

  // Crossings: level l, hand(+1) wire i meets hand(-1) wire (i + l) mod N_h.
  for (int l = -lmax; l <= lmax; ++l) {
    const Real z = l * dz;
    const Real u = (z + 0.5 * p.length) / ca;
    const int el = std::min(static_cast<int>(std::floor(u / du)), ne - 1);
    const Real param = u / du - el;
    for (int i = 0; i < nh; ++i) {
      BraidCrossing c;
      c.wire_a = i;
      c.wire_b = nh + mod(i + l, nh);
      c.element_a = g.wire_first_element[c.wire_a] + el;
      c.element_b = g.wire_first_element[c.wire_b] + el;
      c.param_a = c.param_b = param;
      c.a_over = braid_plus_over(p.pattern, i, l);
      c.z = z;
      c.level = l;
      g.crossings.push_back(c);
    }
  }
  return g;
}

}  // namespace braid
