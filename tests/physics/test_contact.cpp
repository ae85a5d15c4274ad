// Linear spring-dashpot helpers against the undamped analytic contact time, hand calculation and an
// independent numerical integration of m x'' = -k x - eta x' (RK4 here; velocity Verlet for dt).
#include <gtest/gtest.h>

#include <cmath>

#include "physics/constants.h"
#include "physics/contact.h"

using namespace erodem::physics;

namespace {
constexpr double kStiffness = 2100.0; // N/m, paper Table 1
// 150 um sand, 2650 kg/m3: m = 2650 pi/6 (150e-6)^3 = 4.6829365e-9 kg
constexpr double kMass = 2650.0 * kPi / 6.0 * 150e-6 * 150e-6 * 150e-6;

struct Rebound {
  double duration;
  double speed_ratio;
};

// Integrates a normal impact at speed v0 until the overlap returns to zero (RK4, fine step).
Rebound integrate_impact_rk4(double k, double m, double eta, double v0, int steps_per_tc = 20000) {
  const double dt = kPi * std::sqrt(m / k) / steps_per_tc;
  double x = 0.0, v = v0, t = 0.0; // x = overlap, v = approach speed
  auto acc = [&](double xx, double vv) { return (-k * xx - eta * vv) / m; };
  while (true) {
    const double k1x = v, k1v = acc(x, v);
    const double k2x = v + 0.5 * dt * k1v, k2v = acc(x + 0.5 * dt * k1x, v + 0.5 * dt * k1v);
    const double k3x = v + 0.5 * dt * k2v, k3v = acc(x + 0.5 * dt * k2x, v + 0.5 * dt * k2v);
    const double k4x = v + dt * k3v, k4v = acc(x + dt * k3x, v + dt * k3v);
    const double x_new = x + dt / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
    const double v_new = v + dt / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (t > 0.0 && x_new <= 0.0) { // separation: interpolate the zero crossing linearly
      const double f = x / (x - x_new);
      return {t + f * dt, -(v + f * (v_new - v)) / v0};
    }
    x = x_new;
    v = v_new;
    t += dt;
  }
}
} // namespace

TEST(Contact, UndampedContactTime) {
  // t_c = pi sqrt(m/k) = pi sqrt(4.6829365e-9 / 2100) = pi * 1.4933083e-6 = 4.691366e-6 s
  EXPECT_NEAR(contact_time(kStiffness, kMass), 4.691366e-6, 1e-12);
  EXPECT_DOUBLE_EQ(contact_time(kStiffness, kMass, 0.0), kPi * std::sqrt(kMass / kStiffness));
  EXPECT_EQ(damping_from_restitution(1.0, kStiffness, kMass), 0.0);
}

TEST(Contact, DampingHandCalculation) {
  // e = 0.8: ln e = -0.2231436, ln^2 e + pi^2 = 0.0497930 + 9.8696044 = 9.9193974,
  // sqrt(m k / 9.9193974) = sqrt(9.8341668e-6 / 9.9193974) = 9.956946e-4, eta = 0.4462871
  // * 9.956946e-4 = 4.443656e-4 kg/s
  EXPECT_NEAR(damping_from_restitution(0.8, kStiffness, kMass) / 4.443656e-4, 1.0, 1e-6);
}

TEST(Contact, RestitutionRoundTrip) {
  for (double e : {0.05, 0.3, 0.5, 0.8, 0.95, 0.999}) {
    const double eta = damping_from_restitution(e, kStiffness, kMass);
    EXPECT_NEAR(restitution_from_damping(eta, kStiffness, kMass), e, 1e-13) << e;
  }
  // over-damped: no rebound
  EXPECT_EQ(restitution_from_damping(10.0 * std::sqrt(kMass * kStiffness), kStiffness, kMass), 0.0);
}

TEST(Contact, IntegratedImpactReproducesRestitutionAndContactTime) {
  for (double e : {0.3, 0.8, 0.95}) {
    const double eta = damping_from_restitution(e, kStiffness, kMass);
    const Rebound r = integrate_impact_rk4(kStiffness, kMass, eta, 10.0);
    EXPECT_NEAR(r.speed_ratio, e, 1e-6) << e;
    EXPECT_NEAR(r.duration / contact_time(kStiffness, kMass, eta), 1.0, 1e-6) << e;
  }
}

TEST(Contact, RecommendedStepResolvesTheImpact) {
  // Velocity Verlet with the dashpot on the half-step velocity (as LIGGGHTS integrates) at
  // dt = t_c/50 gives the target restitution within 1 %.
  const double e = 0.8;
  const double eta = damping_from_restitution(e, kStiffness, kMass);
  const double dt = recommended_time_step(contact_time(kStiffness, kMass, eta));
  EXPECT_NEAR(dt, contact_time(kStiffness, kMass, eta) / 50.0, 1e-20);
  double x = 0.0, v = 1.0, f = 0.0;
  do {
    v += 0.5 * dt * f / kMass;
    x += dt * v;
    f = -kStiffness * x - eta * v;
    v += 0.5 * dt * f / kMass;
  } while (x > 0.0);
  EXPECT_NEAR(-v / 1.0, e, 0.01 * e);
}

TEST(Contact, EffectiveMass) {
  EXPECT_DOUBLE_EQ(effective_mass(2.0, 2.0), 1.0);
  EXPECT_NEAR(effective_mass(1.0, 1e30), 1.0, 1e-15);
}
