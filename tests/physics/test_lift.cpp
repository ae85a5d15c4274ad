// Saffman-Mei lift (docs/model.md eqs. 15-19) and Oesterle-Dinh Magnus lift (eqs. 20-23) against
// Saffman's (1965) and Rubinow & Keller's (1961) analytic results, hand calculations and branch
// points.
#include <gtest/gtest.h>

#include <cmath>

#include "physics/lift.h"

using namespace erodem::physics;

namespace {
constexpr double kRhoAir = 1.225;    // kg/m3, paper Table 1
constexpr double kMuAir = 1.7894e-5; // Pa s, paper Table 1
} // namespace

TEST(SaffmanMeiLift, CoefficientHandCalculation) {
  // Re = 10, beta = 0.1: a = 0.3314 sqrt(0.1) = 0.1047979; (1 - a) e^-1 + a = 0.8952021 * 0.3678794
  // + a = 0.4341243
  EXPECT_NEAR(saffman_mei_coefficient(10.0, 0.1), 0.4341243, 1e-7);
  // Re = 100, beta = 0.1: 0.0524 sqrt(10) = 0.1657033
  EXPECT_NEAR(saffman_mei_coefficient(100.0, 0.1), 0.1657033, 1e-7);
  // Re -> 0: (1 - a) + a = 1 for any beta (Saffman's own result)
  EXPECT_NEAR(saffman_mei_coefficient(0.0, 0.3), 1.0, 1e-15);
}

TEST(SaffmanMeiLift, BranchAtReFortyJumpsByTheDecayTerm) {
  // Mei's high-Re branch 0.0524 sqrt(40 beta) = 0.33141 sqrt(beta) is the low branch's
  // asymptote, so the printed form jumps at Re = 40 by (1 - a) e^-4:
  // at beta = 0.1, 0.1211941 -> 0.1048 (-13.5 %).
  EXPECT_NEAR(saffman_mei_coefficient(40.0, 0.1), 0.1211941, 1e-7);
  EXPECT_NEAR(saffman_mei_coefficient(std::nextafter(40.0, 41.0), 0.1), 0.1048, 1e-7);
}

TEST(SaffmanMeiLift, LowShearLimitIsSaffmansFormula) {
  // Saffman (1965): F = 6.46 mu a^2 U sqrt(G/nu) (a radius) = 1.615 mu d^2 U sqrt(G/nu).
  // 10 um particle, U = 1 mm/s, G = 100 1/s: Re_p = 6.8e-4, so C_IS = 1 - (1-a)(1-e^(-Re/10)) = 1 -
  // 5e-5.
  const double d = 10e-6, u = 1e-3, g = 100.0;
  const Vec3 f = saffman_mei_lift_force({u, 0.0, 0.0}, {0.0, 0.0, -g}, d, kRhoAir, kMuAir);
  const double a = 0.5 * d;
  const double saffman = 6.46 * kMuAir * a * a * u * std::sqrt(g * kRhoAir / kMuAir);
  EXPECT_NEAR(f[1] / saffman, 1.0, 1e-4);
}

TEST(SaffmanMeiLift, LaggingParticleMovesTowardFasterGas) {
  // Simple shear u_f = (G y, 0, 0): curl u_f = (0, 0, -G). A particle slower than the gas
  // (slip +x) is pushed to +y, where the gas is faster (Saffman 1965); a leading one to -y.
  const double g = 500.0;
  const Vec3 lag = saffman_mei_lift_force({2.0, 0.0, 0.0}, {0.0, 0.0, -g}, 100e-6, kRhoAir, kMuAir);
  const Vec3 lead =
      saffman_mei_lift_force({-2.0, 0.0, 0.0}, {0.0, 0.0, -g}, 100e-6, kRhoAir, kMuAir);
  EXPECT_GT(lag[1], 0.0);
  EXPECT_LT(lead[1], 0.0);
  EXPECT_EQ(lag[0], 0.0);
  EXPECT_EQ(lag[2], 0.0);
  EXPECT_NEAR(lag[1], -lead[1], 1e-20);
}

TEST(SaffmanMeiLift, ForceHandCalculation) {
  // d = 100 um, slip 2 m/s, |w| = 500 1/s: Re_p = 1.225e-4 * 2 / 1.7894e-5 = 13.691740,
  // beta = 1e-4 * 500 / 4 = 0.0125, a = 0.3314 * 0.1118034 = 0.0370516,
  // C_IS = 0.9629484 * exp(-1.3691740) + a = 0.9629484 * 0.2543169 + a = 0.2819457,
  // F = 1.615 * 1e-8 * sqrt(1.225 * 1.7894e-5 / 500) * C_IS * (2 * 500)
  //   = 1.615e-8 * 2.0938075e-4 * 0.2819457 * 1000 = 9.533992e-10 N
  const Vec3 f =
      saffman_mei_lift_force({2.0, 0.0, 0.0}, {0.0, 0.0, -500.0}, 100e-6, kRhoAir, kMuAir);
  EXPECT_NEAR(f[1] / 9.533992e-10, 1.0, 1e-6);
}

TEST(SaffmanMeiLift, NoVorticityOrNoSlipGivesZero) {
  const Vec3 a = saffman_mei_lift_force({1.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, 1e-4, kRhoAir, kMuAir);
  const Vec3 b = saffman_mei_lift_force({0.0, 0.0, 0.0}, {0.0, 0.0, 9.0}, 1e-4, kRhoAir, kMuAir);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(a[i], 0.0);
    EXPECT_EQ(b[i], 0.0);
  }
}

TEST(OesterleDinhLift, CoefficientHandCalculation) {
  // Re_p = 10, Re_r = 5: 5^0.4 * 10^0.3 = 1.9036539 * 1.9952623 = 3.7982887; * 0.05684 = 0.2158947;
  // exp(-0.2158947) = 0.8058201; C_IM = 0.45 + (0.5 - 0.45) * 0.8058201 = 0.4902910
  EXPECT_NEAR(oesterle_dinh_coefficient(10.0, 5.0), 0.4902910, 1e-7);
  // large Re: exp(-0.05684 * 1000^0.7) = 7.80378e-4; C_IM = 0.45 + 0.55 * 7.80378e-4 = 0.4504292
  EXPECT_NEAR(oesterle_dinh_coefficient(1000.0, 1000.0), 0.4504292, 1e-7);
}

TEST(OesterleDinhLift, LowReynoldsLimitIsRubinowKeller) {
  // Rubinow & Keller (1961): a sphere of radius a moving with V and spinning with w in still fluid
  // feels F = pi a^3 rho w x V. Here V = (U,0,0), w = (0,0,W): slip = -V, Omega = -w,
  // F = pi a^3 rho W U (0,1,0). At Re_p = 6.8e-4, Re_r = 6.8e-5 eq. 20 deviates by
  // (0.45 k - 1)(1 - e^x) with k = 10, x = -1.4e-4: +4.8e-4 relative.
  const double d = 10e-6, u = 1e-3, w = 10.0;
  const Vec3 f = oesterle_dinh_lift_force({-u, 0.0, 0.0}, {0.0, 0.0, -w}, d, kRhoAir, kMuAir);
  const double a = 0.5 * d;
  const double rk = kPi * a * a * a * kRhoAir * w * u;
  EXPECT_NEAR(f[1] / rk, 1.0, 1e-3);
  EXPECT_GT(f[1] / rk, 1.0);
  EXPECT_EQ(f[0], 0.0);
  EXPECT_EQ(f[2], 0.0);
}

TEST(OesterleDinhLift, ForceEqualsEquationTwentyAtModerateRe) {
  // d = 100 um: pick slip and rotation so that Re_p = 10, Re_r = 5 (C_IM = 0.4902910, see above):
  // |u| = 10 mu/(rho d), |Omega| = 5 mu/(rho d^2); F = pi/8 rho d^3 (Re_p/Re_r) C_IM |Omega| |u|.
  const double d = 100e-6;
  const double u = 10.0 * kMuAir / (kRhoAir * d);
  const double om = 5.0 * kMuAir / (kRhoAir * d * d);
  const Vec3 f = oesterle_dinh_lift_force({0.0, u, 0.0}, {om, 0.0, 0.0}, d, kRhoAir, kMuAir);
  const double expected = kPi / 8.0 * kRhoAir * d * d * d * 2.0 * 0.4902910 * om * u;
  EXPECT_NEAR(f[2] / expected, 1.0, 1e-6); // x cross y = +z
}

TEST(OesterleDinhLift, ZeroRotationOrZeroSlipIsFiniteZero) {
  const Vec3 a = oesterle_dinh_lift_force({1.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, 1e-4, kRhoAir, kMuAir);
  const Vec3 b = oesterle_dinh_lift_force({0.0, 0.0, 0.0}, {0.0, 0.0, 50.0}, 1e-4, kRhoAir, kMuAir);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(a[i], 0.0);
    EXPECT_EQ(b[i], 0.0);
  }
}
