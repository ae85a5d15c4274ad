// SIEM wear (docs/model.md eqs. 27-28): sign convention, the accumulation conditions, an analytic
// sliding stop, and the removed volume.
#include <gtest/gtest.h>

#include "physics/siem.h"

using namespace erodem::physics;

// Wall z = 0, normal +z. A particle sliding in +x feels friction -mu N x on itself.
TEST(Siem, SlidingParticleAccumulatesPositiveEnergy) {
  const double mu_n = 0.3 * 2e-3;  // friction force magnitude, N
  const Vec3 f_t{-mu_n, 0.0, 0.0}; // on the particle
  const Vec3 v_t{2.0, 0.0, 0.0};   // contact-point slip relative to the wall
  const Vec3 v{2.0, 0.0, -0.5};    // centre velocity, approaching
  // dE = -f_t . v_t dt = 6e-4 * 2 * 1e-7 = 1.2e-10 J
  EXPECT_NEAR(siem_energy_increment(f_t, v_t, v, 1e-7), 1.2e-10, 1e-22);
}

TEST(Siem, ForceOnWallWithParticleVelocityIsTheWrongConvention) {
  // The same contact described with the force on the wall gives products > 0: nothing counted.
  const Vec3 f_wall{6e-4, 0.0, 0.0};
  EXPECT_EQ(siem_energy_increment(f_wall, {2.0, 0.0, 0.0}, {2.0, 0.0, -0.5}, 1e-7), 0.0);
  // ... and force on the wall with the wall's velocity relative to the particle is ours again.
  EXPECT_NEAR(siem_energy_increment(f_wall, {-2.0, 0.0, 0.0}, {-2.0, 0.0, 0.5}, 1e-7), 1.2e-10,
              1e-22);
}

TEST(Siem, RollingWithoutSlipAccumulatesNothing) {
  // v_t = v + omega x r = 0 at the contact point: no shear work, whatever the static force.
  EXPECT_EQ(siem_energy_increment({-1e-4, 0.0, 0.0}, {0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, 1e-7), 0.0);
}

TEST(Siem, ElasticRecoilOfTheTangentialSpringIsNotCounted) {
  // Stick phase unloading: the tangential spring pushes along the slip (f_t . v_t > 0).
  EXPECT_EQ(siem_energy_increment({1e-4, 0.0, 0.0}, {0.5, 0.0, 0.0}, {0.5, 0.0, 0.0}, 1e-7), 0.0);
}

TEST(Siem, FrictionDrivingTheParticleForwardIsNotCounted) {
  // Fast top-spin: the centre moves +x, the contact point slips -x, friction acts +x on the
  // particle: f_t . v_t < 0 (dissipation) but f_t . v > 0 (it accelerates the particle).
  EXPECT_EQ(siem_energy_increment({1e-4, 0.0, 0.0}, {-3.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, 1e-7), 0.0);
}

TEST(Siem, SlidingStopDissipatesTheKineticEnergy) {
  // A non-rotating block of mass m sliding at v0 under a constant friction force F stops after
  // t = m v0 / F; the shear work is the kinetic energy 1/2 m v0^2 (analytic). The midpoint rule
  // is exact for the linear v(t).
  const double m = 4.68e-9, v0 = 20.0, f = 1e-4;
  const double t_stop = m * v0 / f;
  constexpr int kSteps = 1000;
  const double dt = t_stop / kSteps;
  double e = 0.0;
  for (int i = 0; i < kSteps; ++i) {
    const double v = v0 - f / m * (i + 0.5) * dt;
    e += siem_energy_increment({-f, 0.0, 0.0}, {v, 0.0, 0.0}, {v, 0.0, 0.0}, dt);
  }
  EXPECT_NEAR(e / (0.5 * m * v0 * v0), 1.0, 1e-12);
}

TEST(Siem, RemovedVolume) {
  // W = E / (4 p): 1e-6 J on a wall with p = 1 GPa -> 2.5e-16 m3
  EXPECT_NEAR(siem_removed_volume(1e-6, 1e9), 2.5e-16, 1e-30);
  EXPECT_NEAR(siem_removed_volume(1e-6, 1e9, 2.0), 5e-16, 1e-30);
}
