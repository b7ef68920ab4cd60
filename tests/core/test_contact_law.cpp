// contact_law: the restitution inversion under the release rule (against an ODE solve),
// never-attractive normal force, stick -> slip transition of the tangential spring,
// its rotation into the tangent plane, the energy terms of one step, and their
// trapezoidal rebooking.
#include <gtest/gtest.h>

#include <cmath>

#include "core/contact_law.h"
#include "core/errors.h"

using namespace braid;

namespace {

// Rebound coefficient of m x'' = -max(0, k x + eta x') from x = 0, x' = v0 (RK4, fine step).
Real simulate_restitution(Real zeta) {
  const Real m = 1.72e-9, k = 1.9e4, v0 = 0.1;
  const Real eta = 2 * zeta * std::sqrt(k * m);
  auto acc = [&](Real x, Real v) { return x > 0 ? -std::max(Real(0), k * x + eta * v) / m : 0; };
  const Real dt = 2e-4 * std::sqrt(m / k);
  Real x = 0, v = v0;
  for (int i = 0; i < 10000000; ++i) {
    const Real k1x = v, k1v = acc(x, v);
    const Real k2x = v + 0.5 * dt * k1v, k2v = acc(x + 0.5 * dt * k1x, v + 0.5 * dt * k1v);
    const Real k3x = v + 0.5 * dt * k2v, k3v = acc(x + 0.5 * dt * k2x, v + 0.5 * dt * k2v);
    const Real k4x = v + dt * k3v, k4v = acc(x + dt * k3x, v + dt * k3v);
    x += dt / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    v += dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (v < 0 && acc(x, v) == 0) return -v / v0;  // released: free flight from here on
  }
  return -1;
}

ContactCoefficients coeffs(Real mu) {
  ContactParams p;
  p.mu_stick = mu;
  return contact_coefficients(p, 1e4, 1e-9, damping_ratio_for_restitution(0.1));
}

}  // namespace

TEST(ContactLaw, RestitutionMapRoundTrip) {
  for (Real e : {0.01, 0.05, 0.1, 0.135, 0.2, 0.5, 0.9, 0.999}) {
    const Real z = damping_ratio_for_restitution(e);
    EXPECT_NEAR(restitution_for_damping_ratio(z), e, 1e-12 * std::max(Real(1), 1 / e)) << e;
  }
  EXPECT_EQ(damping_ratio_for_restitution(1), 0);
  // Continuous and decreasing through the critical damping zeta = 1 (e = exp(-2)).
  EXPECT_NEAR(restitution_for_damping_ratio(1.0), std::exp(-2.0), 1e-9);
  EXPECT_NEAR(restitution_for_damping_ratio(1 - 1e-5), restitution_for_damping_ratio(1 + 1e-5), 1e-5);
  Real prev = 1;
  for (Real z = 0.01; z < 20; z *= 1.1) {
    const Real e = restitution_for_damping_ratio(z);
    EXPECT_LT(e, prev);
    prev = e;
  }
  EXPECT_THROW(damping_ratio_for_restitution(0), InputError);
  EXPECT_THROW(damping_ratio_for_restitution(1.5), InputError);
}

TEST(ContactLaw, RestitutionMatchesOdeWithReleaseRule) {
  for (Real e : {0.1, 0.5, 0.9}) {
    const Real z = damping_ratio_for_restitution(e);
    EXPECT_NEAR(simulate_restitution(z), e, 5e-4 * e) << "e = " << e;
  }
  // The textbook (unclamped) zeta would give a much larger rebound at e = 0.1: this is
  // why the solver inverts the release-rule relation instead.
  const Real naive = simulate_restitution(damping_ratio_unclamped(0.1));
  EXPECT_GT(naive, 0.15);
}

TEST(ContactLaw, NormalForceNeverAttractive) {
  const ContactCoefficients c = coeffs(0);
  ContactResult r;
  const Vec3 n = Vec3::UnitZ();
  contact_force(c, n, 1e-6, Vec3(0, 0, -0.1), Vec3::Zero(), false, 1e-9, r);  // approaching
  EXPECT_NEAR(r.f_n, c.k_n * 1e-6 + c.eta_n * 0.1, 1e-15);
  contact_force(c, n, 1e-6, Vec3(0, 0, 10.0), Vec3::Zero(), false, 1e-9, r);  // leaving fast
  EXPECT_EQ(r.f_n, 0);
  EXPECT_EQ(r.force.norm(), 0);
  EXPECT_GE(r.damping_work, 0);  // the clamped dashpot also dissipates
  EXPECT_NEAR(r.damping_work, c.k_n * 1e-6 * 10.0 * 1e-9, 1e-20);
  EXPECT_EQ(r.xi.norm(), 0);
}

TEST(ContactLaw, StickThenSlipWithSpringAtSlipLimit) {
  const ContactCoefficients c = coeffs(0.5);
  const Vec3 n = Vec3::UnitZ();
  const Real delta = 1e-6, dt = 1e-7, v = 1e-3;
  const Real fn = c.k_n * delta;  // no normal motion: elastic only
  Vec3 xi = Vec3::Zero();
  ContactResult r;
  int steps_in_stick = 0;
  for (int i = 0; i < 10000; ++i) {
    contact_force(c, n, delta, Vec3(v, 0, 0), xi, true, dt, r);
    if (r.slipping) break;
    EXPECT_NEAR(r.force.x(), -c.k_t * (i + 1) * v * dt - c.eta_t * v, 1e-12 * fn);
    EXPECT_GE(r.friction_work, 0);
    xi = r.xi;
    ++steps_in_stick;
  }
  ASSERT_TRUE(r.slipping);
  // Stick lasted until k_t xi + eta_t v reached mu_stick f_n.
  EXPECT_NEAR(steps_in_stick, (c.mu_stick * fn - c.eta_t * v) / (c.k_t * v * dt), 1.0);
  EXPECT_NEAR(r.force.x(), -c.mu_slip * fn * v / (v + c.eps_t), 1e-12 * fn);
  EXPECT_NEAR(r.force.z(), fn, 1e-12 * fn);
  EXPECT_NEAR(r.xi.norm(), c.mu_slip * fn / c.k_t, 1e-15);
  EXPECT_GT(r.friction_work, 0);
  // Once the motion stops, the spring holds mu_slip f_n: stick again, no creep.
  contact_force(c, n, delta, Vec3::Zero(), r.xi, true, dt, r);
  EXPECT_FALSE(r.slipping);
  EXPECT_NEAR(r.force.x(), -c.mu_slip * fn, 1e-12 * fn);
}

// trapezoid_dissipation against closed forms.  A sticking spring without a tangential
// dashpot stores all the work done on it: the one-point booking -f_t,n+1 . v_t dt -
// d(1/2 k_t xi^2) counts 1/2 k_t |v_t dt|^2 per step as dissipated, the trapezoid nothing.
// A dashpot force that changes over the step is booked at its mean.
TEST(ContactLaw, TrapezoidDissipationAgainstClosedForms) {
  ContactCoefficients c = coeffs(0.8);
  c.eta_t = 0;
  const Vec3 n = Vec3::UnitZ();
  const Real delta = 1e-6, dt = 1e-7, v = 1e-3;
  const Vec3 xi_old(2e-10, 0, 0);
  ContactResult r;
  contact_force(c, n, delta, Vec3(v, 0, 0), xi_old, true, dt, r);
  ASSERT_FALSE(r.slipping);
  EXPECT_NEAR(r.friction_work, 0.5 * c.k_t * (v * dt) * (v * dt), 1e-12 * c.k_t * (v * dt) * (v * dt));
  trapezoid_dissipation(n, Vec3(v, 0, 0), dt, 0, -c.k_t * xi_old, r);
  EXPECT_NEAR(r.friction_work, 0, 1e-9 * c.k_t * (v * dt) * (v * dt));
  // Normal dashpot: approaching at vn, the dashpot force eta vn at the end; from f0 at
  // the start the booking is 1/2 (f0 + eta vn) vn dt.
  const Real vn = 1e-3, f0 = 0.25 * c.eta_n * vn;
  ContactResult q;
  contact_force(c, n, delta, Vec3(0, 0, -vn), Vec3::Zero(), false, dt, q);
  EXPECT_NEAR(q.f_damp, c.eta_n * vn, 1e-12 * c.eta_n * vn);
  EXPECT_NEAR(q.damping_work, c.eta_n * vn * vn * dt, 1e-12 * c.eta_n * vn * vn * dt);
  trapezoid_dissipation(n, Vec3(0, 0, -vn), dt, f0, Vec3::Zero(), q);
  EXPECT_NEAR(q.damping_work, 0.5 * (f0 + c.eta_n * vn) * vn * dt, 1e-12 * c.eta_n * vn * vn * dt);
}

TEST(ContactLaw, SpringRotatesIntoTangentPlane) {
  const ContactCoefficients c = coeffs(0.8);
  const Vec3 xi_old(1e-9, 0, 0);
  const Vec3 n = Vec3(1, 0, 1).normalized();  // the normal turned by 45 degrees
  ContactResult r;
  contact_force(c, n, 1e-5, Vec3::Zero(), xi_old, true, 1e-9, r);
  EXPECT_FALSE(r.slipping);
  EXPECT_NEAR(r.xi.dot(n), 0, 1e-24);
  EXPECT_NEAR(r.xi.norm(), xi_old.norm(), 1e-24);
  EXPECT_NEAR(r.friction_work, 0, 1e-30);  // rotation stores and loses nothing
}

TEST(ContactLaw, FrictionlessHasNoTangentialForce) {
  const ContactCoefficients c = coeffs(0);
  ContactResult r;
  contact_force(c, Vec3::UnitZ(), 1e-6, Vec3(1, 2, 0), Vec3(1, 1, 0), false, 1e-9, r);
  EXPECT_EQ(r.force.x(), 0);
  EXPECT_EQ(r.force.y(), 0);
  EXPECT_EQ(r.friction_work, 0);
  EXPECT_EQ(r.xi.norm(), 0);
}

TEST(ContactLaw, ParamsValidateAndDefaults) {
  EXPECT_EQ(default_wire_contact().mu_stick, 0.8);
  EXPECT_EQ(default_artery_contact().mu_stick, 0.1);
  EXPECT_EQ(default_catheter_contact().mu_stick, 0.01);
  EXPECT_NEAR(default_wire_contact().mu_slip(), 0.72, 1e-15);
  EXPECT_EQ(default_wire_contact().restitution, 0.1);
  ContactParams p;
  p.restitution = 0;
  EXPECT_THROW(p.validate(), InputError);
  p = ContactParams();
  p.slip_ratio = 1.2;
  EXPECT_THROW(p.validate(), InputError);
  p = ContactParams();
  p.eps_t = 0;
  EXPECT_THROW(p.validate(), InputError);
}
