// Near-wall gas functions (physics/near_wall.h) and Csanady's crossing-trajectory time scales
// (physics/dispersion.h) against hand calculations and the published laws they encode.
#include <gtest/gtest.h>

#include <cmath>

#include "physics/dispersion.h"
#include "physics/near_wall.h"

using namespace erodem::physics;

TEST(NearWall, FrictionVelocityFromKByHand) {
  // C_mu^(1/4) = 0.09^0.25 = 0.5477226; k = 4 m2/s2 -> 1.0954451 m/s.
  EXPECT_NEAR(friction_velocity_from_k(4.0), 1.0954451, 1e-7);
  EXPECT_EQ(friction_velocity_from_k(0.0), 0.0);
}

TEST(NearWall, SpaldingLawLimits) {
  // Viscous sublayer: u+ = y+ to O(y+^4) (the series starts at (kappa u+)^4/24 / E).
  EXPECT_NEAR(spalding_u_plus(1.0), 1.0, 1e-3);
  EXPECT_NEAR(spalding_u_plus(0.1), 0.1, 1e-7);
  // Log layer: u+ = ln(E y+)/kappa, the wall functions' law (kappa 0.41, E 9.8): at y+ = 1000 the
  // exponential dominates and Spalding's formula approaches it from below by (1 + ku + ...)/E.
  const double log_law = std::log(9.8 * 1000.0) / 0.41;
  EXPECT_NEAR(spalding_u_plus(1000.0), log_law, 0.02 * log_law);
  // Hand value: u+ = 10: ku = 4.1, e^4.1 = 60.340288, 1 + 4.1 + 8.405 + 11.486833 = 24.991833,
  // y+ = 10 + (60.340288 - 24.991833)/9.8 = 13.607 (the buffer layer).
  EXPECT_NEAR(spalding_y_plus(10.0), 13.60698, 1e-4);
  EXPECT_NEAR(spalding_u_plus(13.60698), 10.0, 1e-5);
  // Inverse to round-off over the range of a wall cell.
  for (double yp : {0.5, 3.0, 11.0, 30.0, 120.0, 600.0})
    EXPECT_NEAR(spalding_y_plus(spalding_u_plus(yp)), yp, 1e-9 * yp) << yp;
}

TEST(NearWall, SpaldingMeanAgainstQuadrature) {
  for (double top : {0.3, 5.0, 29.5, 59.0, 400.0}) {
    const int n = 100000;  // midpoint rule over y+
    double sum = 0;
    for (int i = 0; i < n; ++i) sum += spalding_u_plus((i + 0.5) / n * top);
    EXPECT_NEAR(spalding_mean_u_plus(top), sum / n, 1e-7 * sum / n) << top;
  }
  EXPECT_NEAR(spalding_mean_u_plus(1e-3), 0.5e-3, 1e-9);  // u+ = y+: the mean is half the top
}

TEST(NearWall, WallNormalDampingFollowsDnsTable) {
  // Moser, Kim & Mansour (1999) Re_tau = 590, <v'v'>+ at y+ = 4.5874, 9.1748, 20.6434, 29.8182
  // (stats/Moser_Channel_ReTau590.csv of sempy): 0.017663639, 0.10682298, 0.47799823, 0.72784982.
  EXPECT_NEAR(dns_wall_normal_stress(4.5874219), 0.017663639, 1e-8);
  EXPECT_NEAR(dns_wall_normal_stress(20.643398), 0.47799823, 1e-8);
  // Between points: linear. y+ = 30 lies 0.0793 of the way from 29.818 to 32.112.
  const double at30 = 0.72784982 + (30.0 - 29.818242) / 2.2937109 * (0.77627345 - 0.72784982);
  EXPECT_NEAR(dns_wall_normal_stress(30.0), at30, 1e-8);
  EXPECT_NEAR(wall_normal_damping(9.1748438), 0.10682298 / at30, 1e-8);
  EXPECT_NEAR(wall_normal_damping(29.999999), 1.0, 1e-6);  // continuous at the top
  EXPECT_EQ(wall_normal_damping(30.0), 1.0);
  EXPECT_EQ(wall_normal_damping(300.0), 1.0);
  EXPECT_EQ(wall_normal_damping(0.0), 0.0);  // no wall-normal fluctuation at the wall
}

TEST(NearWall, DampNormalComponentOnly) {
  const Vec3 n{0.0, 0.6, 0.8};
  const Vec3 u{1.0, 2.0, -1.0};  // u.n = 0.4
  const Vec3 d = damp_normal_component(u, n, 0.25);  // normal part halved: -0.2 n
  EXPECT_NEAR(d[0], 1.0, 1e-15);
  EXPECT_NEAR(d[1], 2.0 - 0.12, 1e-15);
  EXPECT_NEAR(d[2], -1.0 - 0.16, 1e-15);
  EXPECT_NEAR(d[0] * n[0] + d[1] * n[1] + d[2] * n[2], 0.2, 1e-15);
}

TEST(Csanady, TimeScalesByHand) {
  // beta = C_L sqrt(2/3) / C_mu^(3/4): 0.15 * 0.81649658 / 0.16431677 = 0.74535599.
  EXPECT_NEAR(csanady_beta(0.15), 0.74535599, 1e-7);
  // v_d = 2 u', beta = 0.5: T_par = T_L/sqrt(2), T_perp = T_L/sqrt(5).
  const auto t = csanady_time_scales(0.01, 0.04, 0.4, 0.5);
  EXPECT_NEAR(t[0], 0.01 / std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(t[1], 0.01 / std::sqrt(5.0), 1e-15);
  const auto still = csanady_time_scales(0.01, 0.04, 0.0, 0.5);
  EXPECT_EQ(still[0], 0.01);
  EXPECT_EQ(still[1], 0.01);
  // The perpendicular diffusivity's large-drift limit is the eddy-crossing time's, sigma^2 L_e /
  // (2 v_d) (eddy_crossing_time / 2: the DRW's triangular eddy), by the choice of beta.
  const double k = 0.015, eps = 0.225, sigma2 = fluctuation_variance(k), vd = 1e3;
  const auto far = csanady_time_scales(lagrangian_time(0.15, k, eps), sigma2, vd, csanady_beta(0.15));
  EXPECT_NEAR(far[1], 0.5 * eddy_crossing_time(k, eps, vd), 1e-6 * far[1]);
}

TEST(Csanady, AxisymmetricStepReducesToComponentSteps) {
  const Vec3 u{0.3, -0.2, 0.1}, xi{0.5, -1.2, 0.7}, e{0.0, 0.0, 1.0};
  const Vec3 same = ou_step_axisymmetric(u, 0.04, 0.01, 0.01, {0.6, 0.0, 0.8}, 1e-3, xi);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(same[c], ou_step(u[c], 0.04, 0.01, 1e-3, xi[c]), 1e-15);
  // Along e (z) the time scale T_par, across it T_perp.
  const Vec3 d = ou_step_axisymmetric(u, 0.04, 0.02, 0.005, e, 1e-3, xi);
  EXPECT_NEAR(d[2], ou_step(u[2], 0.04, 0.02, 1e-3, xi[2]), 1e-15);
  EXPECT_NEAR(d[0], ou_step(u[0], 0.04, 0.005, 1e-3, xi[0]), 1e-15);
  EXPECT_NEAR(d[1], ou_step(u[1], 0.04, 0.005, 1e-3, xi[1]), 1e-15);
}
