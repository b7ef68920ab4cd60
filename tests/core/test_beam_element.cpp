// Corotational beam element: forces = -grad(energy) by finite differences with spin
// perturbations, B matrix = fast kernel, rigid-motion invariance, analytic energies.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>

#include "core/beam_element.h"
#include "core/rotation.h"

using namespace braid;

namespace {

struct Config {
  Vec3 xa, xb;
  Quat qa, qb;
};

// A curved, twisted reference element (a piece of a helix, scale L) and a random
// large-ish deformation of it.
void random_element(std::mt19937& rng, Real L, Element& e, Config& ref, Config& cur) {
  std::normal_distribution<Real> n01;
  auto rvec = [&] { return Vec3(n01(rng), n01(rng), n01(rng)); };
  ref.xa = L * rvec();
  ref.xb = ref.xa + L * Vec3(1, 0.1 * n01(rng), 0.1 * n01(rng));
  const Vec3 t = (ref.xb - ref.xa).normalized();
  // triads roughly aligned with the chord, tilted and twisted a little
  Quat base = Quat::FromTwoVectors(Vec3::UnitX(), t);
  ref.qa = (quat_exp(0.2 * rvec()) * base).normalized();
  ref.qb = (quat_exp(0.2 * rvec()) * base).normalized();
  e.nodes = {0, 1};
  e.rest_length = (ref.xb - ref.xa).norm();
  reference_rotations(ref.xa, ref.xb, ref.qa.toRotationMatrix(), ref.qb.toRotationMatrix(),
                      e.theta0_a, e.theta0_b);
  // deformed: big rigid rotation + stretch + local rotations
  const Quat Q = quat_exp(2.5 * rvec().normalized());
  cur.xa = Q * ref.xa + L * 0.05 * rvec();
  cur.xb = Q * ref.xb + L * 0.05 * rvec();
  cur.qa = (quat_exp(0.4 * rvec()) * Q * ref.qa).normalized();
  cur.qb = (quat_exp(0.4 * rvec()) * Q * ref.qb).normalized();
}

Section test_section(Real L) {
  Section s;
  s.EA = 3.0;
  s.GJ = 0.7 * L * L;
  s.EI = 1.1 * L * L;
  return s;
}

}  // namespace

class BeamElementScale : public ::testing::TestWithParam<Real> {};

// Forces on the nodes equal minus the energy gradient (central differences, spin
// perturbations R <- exp(h e_i) R), relative error < 1e-6, at scales 1e-4 m (the stent
// element), 1 m and 1e3 m.
TEST_P(BeamElementScale, ForcesAreMinusEnergyGradient) {
  const Real L = GetParam();
  std::mt19937 rng(11);
  for (int trial = 0; trial < 50; ++trial) {
    Element e;
    Config ref, c;
    random_element(rng, L, e, ref, c);
    const Section s = test_section(L);
    ElementForces f;
    beam_forces(s, e, c.xa, c.xb, c.qa, c.qb, f);
    Eigen::Matrix<Real, 12, 1> grad, force;
    force << f.f_a, f.m_a, f.f_b, f.m_b;
    for (int i = 0; i < 12; ++i) {
      const int blk = i / 3, k = i % 3;
      const Real h = (blk % 2 == 0) ? 1e-6 * L : 1e-6;
      Real E[2];
      for (int sgn = 0; sgn < 2; ++sgn) {
        Config p = c;
        const Real d = sgn == 0 ? h : -h;
        if (blk == 0) p.xa(k) += d;
        if (blk == 2) p.xb(k) += d;
        if (blk == 1) p.qa = rotate_spatial(p.qa, d * Vec3::Unit(k));
        if (blk == 3) p.qb = rotate_spatial(p.qb, d * Vec3::Unit(k));
        E[sgn] = beam_energy(s, e, p.xa, p.xb, p.qa, p.qb);
      }
      grad(i) = (E[0] - E[1]) / (2 * h);
    }
    // scale forces and moments to comparable units
    Eigen::Matrix<Real, 12, 1> w;
    for (int i = 0; i < 12; ++i) w(i) = ((i / 3) % 2 == 0) ? L : 1.0;
    const Real err = ((force + grad).cwiseProduct(w)).norm();
    const Real ref_norm = (grad.cwiseProduct(w)).norm();
    EXPECT_LT(err, 1e-6 * ref_norm) << "trial " << trial;
    EXPECT_NEAR(f.stretch + f.bend + f.twist, beam_energy(s, e, c.xa, c.xb, c.qa, c.qb),
                1e-14 * ref_norm + 1e-300);
  }
}

INSTANTIATE_TEST_SUITE_P(Scales, BeamElementScale, ::testing::Values(1.5e-4, 1.0, 1e3));

TEST(BeamElement, TransformationMatrixMatchesKernel) {
  std::mt19937 rng(2);
  for (int trial = 0; trial < 20; ++trial) {
    Element e;
    Config ref, c;
    random_element(rng, 1.0, e, ref, c);
    const Section s = test_section(1.0);
    const Mat3 Ra = c.qa.toRotationMatrix(), Rb = c.qb.toRotationMatrix();
    const auto loc = local_deformations(e, c.xa, c.xb, Ra, Rb);
    const Eigen::Matrix<Real, 12, 1> fg = transformation_matrix(e, c.xa, c.xb, Ra, Rb) * local_forces(s, e.rest_length, loc);
    ElementForces f;
    beam_forces(s, e, c.xa, c.xb, c.qa, c.qb, f);
    Eigen::Matrix<Real, 12, 1> force;
    force << f.f_a, f.m_a, f.f_b, f.m_b;
    EXPECT_LT((fg + force).norm(), 1e-12 * fg.norm());
  }
}

// Every combination of the kernel's paths for the two ends (series for small local
// rotations, atan2 beyond tan^2(t/2) = 0.04, the quaternion log near pi): local end
// rotations of 0 to 3 rad, each end independently, against the B-matrix form.
TEST(BeamElement, KernelMatchesTransformationMatrixOnEveryPathPair) {
  const Real angles[] = {0.0, 1e-3, 0.1, 0.38, 0.41, 1.2, 3.0};
  const Vec3 axis_a = Vec3(0.3, 1, -0.4).normalized(), axis_b = Vec3(-0.7, 0.2, 1).normalized();
  const Section s = test_section(1.0);
  Element e;
  e.nodes = {0, 1};
  e.rest_length = 1.1;
  e.theta0_a = Vec3(0.01, -0.02, 0.03);
  e.theta0_b = Vec3(-0.02, 0.01, 0.02);
  const Vec3 xa(0.1, -0.2, 0.3), xb(1.2, 0.1, 0.2);
  const Quat chord = Quat::FromTwoVectors(Vec3::UnitX(), (xb - xa).normalized());
  int n = 0;
  for (Real ta : angles)
    for (Real tb : angles) {
      const Mat3 Ra = (quat_exp(ta * axis_a) * chord).normalized().toRotationMatrix();
      const Mat3 Rb = (quat_exp(tb * axis_b) * chord).normalized().toRotationMatrix();
      const auto loc = local_deformations(e, xa, xb, Ra, Rb);
      const Eigen::Matrix<Real, 12, 1> fg =
          transformation_matrix(e, xa, xb, Ra, Rb) * local_forces(s, e.rest_length, loc);
      ElementForces f;
      beam_forces(s, e, xa, xb, Ra, Rb, f);
      Eigen::Matrix<Real, 12, 1> force;
      force << f.f_a, f.m_a, f.f_b, f.m_b;
      EXPECT_LT((fg + force).norm(), 1e-12 * fg.norm()) << "angles " << ta << ", " << tb;
      const Real E = beam_energy(s, e, xa, xb, Quat(Ra), Quat(Rb));
      EXPECT_NEAR(f.stretch + f.bend + f.twist, E, 1e-13 * E) << "angles " << ta << ", " << tb;
      ++n;
    }
  EXPECT_EQ(n, 49);
}

// Element j of a lane test: a random element, moved by small local rotations (the
// series path) unless `large` (random_element's large motion).
static void lane_element(std::mt19937& rng, int j, bool large, Element& e, Config& c, Mat3& Ra, Mat3& Rb) {
  Config ref;
  random_element(rng, 1.5e-4, e, ref, c);
  if (!large) {
    c.xa = ref.xa;
    c.xb = ref.xb + 1e-3 * (ref.xb - ref.xa);
    c.qa = (quat_exp(Vec3(0.02, -0.01, 0.03 * (j + 1))) * ref.qa).normalized();
    c.qb = (quat_exp(Vec3(-0.01, 0.02 * (j + 1), 0.01)) * ref.qb).normalized();
  }
  Ra = c.qa.toRotationMatrix();
  Rb = c.qb.toRotationMatrix();
}

// Lanes of a multi-element kernel call against the scalar kernel, element by element.
template <int N, class Call>
void expect_lanes_bitwise(int trial, const bool (&large)[N], std::mt19937& rng, const Section& s, Call call) {
  Element e[N];
  Config c[N];
  Mat3 Ra[N], Rb[N];
  ElementForces single[N], lanes[N];
  BeamPairInput in[N];
  for (int j = 0; j < N; ++j) {
    lane_element(rng, j, large[j], e[j], c[j], Ra[j], Rb[j]);
    beam_forces(s, e[j], c[j].xa, c[j].xb, Ra[j], Rb[j], single[j]);
    in[j] = BeamPairInput{&s, &e[j], &c[j].xa, &c[j].xb, &Ra[j], &Rb[j]};
  }
  call(in, lanes);
  for (int j = 0; j < N; ++j) {
    EXPECT_EQ(lanes[j].f_a, single[j].f_a) << "trial " << trial << " lane " << j;
    EXPECT_EQ(lanes[j].f_b, single[j].f_b);
    EXPECT_EQ(lanes[j].m_a, single[j].m_a);
    EXPECT_EQ(lanes[j].m_b, single[j].m_b);
    EXPECT_EQ(lanes[j].stretch, single[j].stretch);
    EXPECT_EQ(lanes[j].bend, single[j].bend);
    EXPECT_EQ(lanes[j].twist, single[j].twist);
  }
}

// The two-lane kernel gives bitwise the results of two scalar calls: both elements on the
// series path, one or both off it (the pair then runs one at a time).
TEST(BeamElement, PairKernelIsBitwiseTwoScalarCalls) {
  std::mt19937 rng(23);
  const Section s = test_section(1.5e-4);
  for (int trial = 0; trial < 200; ++trial) {
    const bool off = trial % 3 == 2;  // mostly small local rotations: the series path
    const bool large[2] = {off && trial % 2 == 0, off};
    expect_lanes_bitwise<2>(trial, large, rng, s, [](const BeamPairInput* in, ElementForces* out) {
      beam_forces_pair(in[0], in[1], out[0], out[1]);
    });
  }
}

// The four-lane kernel (AVX) gives bitwise the results of four scalar calls: all four on
// the series path, and quads with one element off it (the quad then runs as two pairs).
// Without AVX on this CPU beam_forces_quad runs two pairs, and the test checks that path.
TEST(BeamElement, QuadKernelIsBitwiseFourScalarCalls) {
  std::mt19937 rng(29);
  const Section s = test_section(1.5e-4);
  for (int trial = 0; trial < 300; ++trial) {
    const int off = trial % 3 == 2 ? trial % 4 : -1;  // the lane with a large local rotation
    const bool large[4] = {off == 0, off == 1, off == 2, off == 3};
    expect_lanes_bitwise<4>(trial, large, rng, s, [](const BeamPairInput* in, ElementForces* out) {
      const BeamPairInput* pin[4] = {&in[0], &in[1], &in[2], &in[3]};
      ElementForces* pout[4] = {&out[0], &out[1], &out[2], &out[3]};
      beam_forces_quad(pin, pout);
    });
  }
  if (!beam_forces_quad_vectorized()) std::cout << "[ note ] no AVX here: checked the two-pair path\n";
}

// Rigid translation and a 170 degree rotation about a skew axis of a curved element leave
// zero local deformation, force and energy.
TEST(BeamElement, RigidMotionIsStressFree) {
  std::mt19937 rng(4);
  for (int trial = 0; trial < 20; ++trial) {
    Element e;
    Config ref, c;
    random_element(rng, 1e-4, e, ref, c);
    const Quat Q = quat_exp((170.0 * M_PI / 180) * Vec3(1, -2, 0.5).normalized());
    const Vec3 T(3e-3, -1e-3, 2e-3);
    Section s = test_section(1e-4);
    ElementForces f;
    beam_forces(s, e, Q * ref.xa + T, Q * ref.xb + T, Q * ref.qa, Q * ref.qb, f);
    EXPECT_LT(f.stretch + f.bend + f.twist, 1e-25);
    EXPECT_LT(f.f_a.norm() + f.f_b.norm(), 1e-9);
    EXPECT_LT((f.m_a.norm() + f.m_b.norm()) / 1e-4, 1e-9);
  }
}

// A circular arc element (radius rho, subtended angle phi): tangent triads at both ends.
// From a straight reference, energy = ½ EI kappa^2 l0 with kappa = 2 sin(phi/2)... exactly
// the Hermite value (2EI/l0) alpha^2, alpha = phi/2; twist about the chord gives ½GJ tau^2 l0.
TEST(BeamElement, ArcAndTwistEnergies) {
  Section s;
  s.EA = 1;
  s.EI = 2;
  s.GJ = 3;
  Element e;
  e.rest_length = 0.1;
  const Real phi = 0.3;
  const Real chord = e.rest_length;  // inextensible chord
  const Vec3 xa(0, 0, 0), xb(chord, 0, 0);
  const Quat qa = quat_exp(Vec3(0, 0, -phi / 2)), qb = quat_exp(Vec3(0, 0, phi / 2));
  ElementForces f;
  beam_forces(s, e, xa, xb, qa, qb, f);
  EXPECT_NEAR(f.bend, 2 * s.EI / e.rest_length * (phi * phi / 4), 1e-12);
  EXPECT_NEAR(f.twist, 0, 1e-15);
  const Real tau = 0.7;  // twist per length
  beam_forces(s, e, xa, xb, Quat::Identity(), quat_exp(Vec3(tau * e.rest_length, 0, 0)), f);
  EXPECT_NEAR(f.twist, 0.5 * s.GJ * tau * tau * e.rest_length, 1e-12);
  EXPECT_NEAR(f.bend, 0, 1e-15);
  // kappa0 of an element whose reference is the arc: (0, 0, phi / l0)
  reference_rotations(xa, xb, qa.toRotationMatrix(), qb.toRotationMatrix(), e.theta0_a, e.theta0_b);
  EXPECT_LT((element_kappa0(e) - Vec3(0, 0, phi / e.rest_length)).norm(), 1e-12);
}

// kappa0 of a Frenet-framed helix (rod_builder) tends to (tau, 0, kappa) =
// (c, 0, r)/(r^2 + c^2) at second order in the element length.
#include "core/rod_builder.h"
TEST(BeamElement, HelixNaturalCurvatureAndTwist) {
  const Real r = 2.5e-3, pitch = 2 * M_PI * r, c = pitch / (2 * M_PI);
  const Vec3 exact(c / (r * r + c * c), 0, r / (r * r + c * c));
  Real prev = 0;
  for (int n : {50, 100, 200}) {
    RodState st;
    const RodModel m = rod_model({circular_section(40e-6, 225e9, 98e9, 9130)},
                                 {WireInput{helix_wire(Vec3::Zero(), r, pitch, 1.0, n), {}, 0, 1}}, {}, st);
    Real err = 0;
    for (const Element& e : m.elements) err = std::max(err, (element_kappa0(e) - exact).norm() / exact.norm());
    if (prev > 0) {
      EXPECT_GT(std::log2(prev / err), 1.9);
    }
    EXPECT_LT(err, 2e-3);
    prev = err;
  }
}
