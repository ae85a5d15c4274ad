// Rotational fluid torque (docs/model.md eqs. 25-26) against the Stokes/Rubinow-Keller torque, hand
// calculations of the Dennis branch, the branch points and the sign.
#include <gtest/gtest.h>

#include <cmath>

#include "physics/torque.h"

using namespace erodem::physics;

namespace {
constexpr double kRhoAir = 1.225;    // kg/m3, paper Table 1
constexpr double kMuAir = 1.7894e-5; // Pa s, paper Table 1
} // namespace

TEST(RotationalTorque, LowReIsStokesRotlet) {
  // Rotating sphere in creeping flow (Stokes; Rubinow & Keller 1961): T = 8 pi mu r^3 Omega = pi mu
  // d^3 Omega. 150 um at |Omega| = 1000 1/s: Re_r = 1.54 (test_reynolds.cpp).
  const double d = 150e-6;
  const Vec3 t = rotational_torque({0.0, 0.0, 1000.0}, d, kRhoAir, kMuAir);
  const double r = 0.5 * d;
  EXPECT_NEAR(t[2] / (8.0 * kPi * kMuAir * r * r * r * 1000.0), 1.0, 1e-12);
  EXPECT_EQ(t[0], 0.0);
}

TEST(RotationalTorque, OpposesParticleSpinInStillGas) {
  // Still gas, particle spinning with +w about x: Omega = 0 - w, torque along -x (spins it down).
  const Vec3 t = rotational_torque({-2000.0, 0.0, 0.0}, 100e-6, kRhoAir, kMuAir);
  EXPECT_LT(t[0], 0.0);
  EXPECT_EQ(t[1], 0.0);
  EXPECT_EQ(t[2], 0.0);
}

TEST(RotationalTorque, DennisBranchHandCalculation) {
  // Re_r = 64: 12.9/8 + 128.4/64 = 1.6125 + 2.00625 = 3.61875
  EXPECT_NEAR(rotational_torque_coefficient(64.0), 3.61875, 1e-12);
  // Re_r = 400, above the paper's range (Dennis form kept):
  // 12.9/20 + 128.4/400 = 0.645 + 0.321 = 0.966
  EXPECT_NEAR(rotational_torque_coefficient(400.0), 0.966, 1e-12);
}

TEST(RotationalTorque, BranchPointsAreNearlyContinuous) {
  // Re_r = 32: 64 pi/32 = 6.283185 vs 12.9/sqrt(32) + 128.4/32 = 6.292919 (+0.155 %).
  const double left = rotational_torque_coefficient(32.0);
  const double right = rotational_torque_coefficient(std::nextafter(32.0, 33.0));
  EXPECT_NEAR(left, 6.283185, 1e-6);
  EXPECT_NEAR(right, 6.292919, 1e-6);
  EXPECT_NEAR(right / left, 1.0, 2e-3);
  // Re_r = 100: the same (Dennis) form on both sides, so exactly continuous.
  EXPECT_NEAR(rotational_torque_coefficient(std::nextafter(100.0, 0.0)),
              rotational_torque_coefficient(std::nextafter(100.0, 200.0)), 1e-12);
}

TEST(RotationalTorque, TorqueHandCalculationDennisBranch) {
  // d = 1 mm, |Omega| = 1000 1/s: Re_r = 1.225 * 1e-6 * 1000 / 1.7894e-5 = 68.458701,
  // C_R = 12.9/8.2739774 + 128.4/68.458701 = 1.5591051 + 1.8755833 = 3.4346884,
  // T = rho/2 r^5 C_R Omega^2 = 0.6125 * 3.125e-17 * 3.4346884 * 1e6 = 6.574208e-11 N m
  const Vec3 t = rotational_torque({0.0, 1000.0, 0.0}, 1e-3, kRhoAir, kMuAir);
  EXPECT_NEAR(t[1] / 6.574208e-11, 1.0, 1e-6);
}

TEST(RotationalTorque, ZeroRotationIsZero) {
  const Vec3 t = rotational_torque({0.0, 0.0, 0.0}, 1e-4, kRhoAir, kMuAir);
  EXPECT_EQ(t[0], 0.0);
  EXPECT_EQ(t[1], 0.0);
  EXPECT_EQ(t[2], 0.0);
}
