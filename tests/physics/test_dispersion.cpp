// Turbulent dispersion functions (physics/dispersion.h) against hand calculations, the published
// constants they encode, and sample statistics of the random stream (tolerances 4.5 standard
// errors of the sample size used; the stream is deterministic, so the tests are too).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "physics/dispersion.h"

using namespace erodem::physics;

namespace {
constexpr double kZ = 4.5;  // standard errors
}

TEST(Dispersion, TimeAndLengthScalesByHand) {
  EXPECT_DOUBLE_EQ(fluctuation_variance(1.5), 1.0);  // 2k/3
  // T_L = 0.15 * 0.015 / 0.225 = 0.01 s; the DRW eddy lives 2 T_L.
  EXPECT_NEAR(lagrangian_time(0.15, 0.015, 0.225), 0.01, 1e-15);
  EXPECT_NEAR(eddy_lifetime(0.15, 0.015, 0.225), 0.02, 1e-15);
  // L_e = 0.09^0.75 k^1.5/eps: OpenFOAM's stochasticDispersionRAS writes the constant as 0.16432.
  EXPECT_NEAR(eddy_length(1.0, 1.0), 0.16432, 1e-5);
  EXPECT_NEAR(eddy_length(4.0, 2.0), 0.16431677 * 8.0 / 2.0, 1e-7);
  // Crossing L_e/|u_rel|: 0.16431677 / 2 m/s.
  EXPECT_NEAR(eddy_crossing_time(1.0, 1.0, 2.0), 0.082158385, 1e-8);
  EXPECT_EQ(eddy_crossing_time(1.0, 1.0, 0.0), std::numeric_limits<double>::infinity());
  // Interaction time: min(2 T_L = 0.3 k/eps, crossing), or the lifetime alone.
  EXPECT_NEAR(eddy_interaction_time(0.15, 1.0, 1.0, 2.0, true), 0.082158385, 1e-8);
  EXPECT_NEAR(eddy_interaction_time(0.15, 1.0, 1.0, 0.1, true), 0.3, 1e-15);
  EXPECT_NEAR(eddy_interaction_time(0.15, 1.0, 1.0, 2.0, false), 0.3, 1e-15);
  // Gosman-Ioannides' lifetime L_e/sqrt(2k/3) = 0.16431677 * sqrt(1.5) k/eps = 2 * 0.1006 k/eps.
  EXPECT_NEAR(kGosmanIoannidesLagrangianTimeConstant, 0.5 * 0.16431677 * 1.22474487, 1e-7);
  EXPECT_NEAR(2.0 * lagrangian_time(kGosmanIoannidesLagrangianTimeConstant, 1.0, 1.0),
              eddy_length(1.0, 1.0) / std::sqrt(fluctuation_variance(1.0)), 1e-12);
}

TEST(Dispersion, OrnsteinUhlenbeckStepByHand) {
  // Mean part: u e^{-dt/T}; noise part: sqrt(sigma2 (1 - e^{-2 dt/T})) xi.
  EXPECT_NEAR(ou_step(2.0, 0.5, 0.1, 0.01, 0.0), 2.0 * std::exp(-0.1), 1e-15);
  EXPECT_NEAR(ou_step(0.0, 0.5, 0.1, 0.01, 1.0), std::sqrt(0.5 * (1.0 - std::exp(-0.2))), 1e-15);
  // A step much longer than T forgets u and draws from the stationary N(0, sigma2).
  EXPECT_NEAR(ou_step(7.0, 4.0, 1e-3, 1.0, -1.5), -3.0, 1e-12);
}

TEST(Dispersion, OrnsteinUhlenbeckStationaryStatistics) {
  // 2e5 steps of dt = T/10: variance sigma2 and lag-1 autocorrelation e^{-0.1}. Standard errors
  // with the correlation time (effective samples N (1 - rho^2)/(1 + rho^2) for the variance).
  const double sigma2 = 2.0, T = 1.0, dt = 0.1, rho = std::exp(-dt / T);
  const int n = 200000;
  double u = 0.0, s2 = 0.0, s11 = 0.0, prev = 0.0;
  for (int i = 0; i < n; ++i) {
    prev = u;
    u = ou_step(u, sigma2, T, dt, counter_normals(3, 1, static_cast<std::uint64_t>(i))[0]);
    s2 += u * u;
    s11 += u * prev;
  }
  const double var = s2 / n, lag1 = s11 / s2;
  const double n_eff = n * (1 - rho * rho) / (1 + rho * rho);
  EXPECT_NEAR(var / sigma2, 1.0, kZ * std::sqrt(2.0 / n_eff));
  EXPECT_NEAR(lag1, rho, kZ * std::sqrt((1 - rho * rho) / n));
}

TEST(Dispersion, WellMixedDriftByHand) {
  // u' = (1, 0, 0), sigma2 = 2, grad sigma2 = (0.4, 0, 0.2): u'.grad/(2 sigma2) = 0.1;
  // a = (0.2 + 0.1, 0, 0.1 + 0).
  const Vec3 a = well_mixed_drift({1.0, 0.0, 0.0}, 2.0, {0.4, 0.0, 0.2});
  EXPECT_NEAR(a[0], 0.3, 1e-15);
  EXPECT_NEAR(a[1], 0.0, 1e-15);
  EXPECT_NEAR(a[2], 0.1, 1e-15);
  // 1D form (1/2)(1 + u'^2/sigma2) dsigma2/dx: u' = 2, sigma2 = 1, slope 0.3 -> 0.75.
  EXPECT_NEAR(well_mixed_drift({2.0, 0.0, 0.0}, 1.0, {0.3, 0.0, 0.0})[0], 0.75, 1e-15);
}

TEST(Dispersion, CounterStreamIsAFunctionOfItsKeys) {
  EXPECT_EQ(counter_uniform(1, 2, 3, 0), counter_uniform(1, 2, 3, 0));
  EXPECT_NE(counter_uniform(1, 2, 3, 0), counter_uniform(1, 3, 3, 0));  // another particle
  EXPECT_NE(counter_uniform(1, 2, 3, 0), counter_uniform(1, 2, 4, 0));  // its next eddy
  EXPECT_NE(counter_uniform(1, 2, 3, 0), counter_uniform(2, 2, 3, 0));  // another seed
  // splitmix64 of 0 (Vigna's reference implementation, first output from state 0).
  EXPECT_EQ(splitmix64(0), 0xe220a8397b1dcdafULL);
}

TEST(Dispersion, CounterStreamStatistics) {
  // Uniform: mean 1/2 (se sqrt(1/12 / n)), variance 1/12 (se sqrt(1/180 / n)), never 0 or 1.
  const int n = 100000;
  double s = 0, s2 = 0, lo = 1, hi = 0;
  for (int i = 0; i < n; ++i) {
    const double u = counter_uniform(42, static_cast<std::uint64_t>(i % 1000), i / 1000, 1);
    s += u;
    s2 += u * u;
    lo = std::fmin(lo, u);
    hi = std::fmax(hi, u);
  }
  const double mean = s / n, var = s2 / n - mean * mean;
  EXPECT_NEAR(mean, 0.5, kZ * std::sqrt(1.0 / 12.0 / n));
  EXPECT_NEAR(var, 1.0 / 12.0, kZ * std::sqrt(1.0 / 180.0 / n));
  EXPECT_GT(lo, 0.0);
  EXPECT_LT(hi, 1.0);
  // Normals: mean 0, variance 1 (se sqrt(2/n)), the four of a draw uncorrelated (se 1/sqrt(n)).
  double m[4] = {}, v[4] = {}, c01 = 0, c23 = 0, c02 = 0;
  for (int i = 0; i < n; ++i) {
    const auto z = counter_normals(7, static_cast<std::uint64_t>(i), 1);
    for (int k = 0; k < 4; ++k) {
      m[k] += z[k];
      v[k] += z[k] * z[k];
    }
    c01 += z[0] * z[1];
    c23 += z[2] * z[3];
    c02 += z[0] * z[2];
  }
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(m[k] / n, 0.0, kZ / std::sqrt(n));
    EXPECT_NEAR(v[k] / n, 1.0, kZ * std::sqrt(2.0 / n));
  }
  EXPECT_NEAR(c01 / n, 0.0, kZ / std::sqrt(n));
  EXPECT_NEAR(c23 / n, 0.0, kZ / std::sqrt(n));
  EXPECT_NEAR(c02 / n, 0.0, kZ / std::sqrt(n));
}

TEST(Dispersion, EddyFluctuationVariances) {
  // components: sigma2 per component; random_direction (OpenFOAM): |u'|^2 has mean sigma2, so
  // sigma2/3 per component (2k/9 for sigma2 = 2k/3).
  const int n = 100000;
  const double sigma2 = 0.6;
  double comp = 0, dir = 0, dir_mag = 0;
  for (int i = 0; i < n; ++i) {
    const auto z = counter_normals(11, static_cast<std::uint64_t>(i), 5);
    comp += eddy_fluctuation(z, sigma2, false)[1] * eddy_fluctuation(z, sigma2, false)[1];
    const Vec3 u = eddy_fluctuation(z, sigma2, true);
    dir += u[2] * u[2];
    dir_mag += u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
  }
  EXPECT_NEAR(comp / n / sigma2, 1.0, kZ * std::sqrt(2.0 / n));
  // u_z^2 = sigma2 n3^2 cos^2: variance of that over its mean^2 is 3 * 9/5 - 1 = 4.4.
  EXPECT_NEAR(dir / n / (sigma2 / 3.0), 1.0, kZ * std::sqrt(4.4 / n));
  EXPECT_NEAR(dir_mag / n / sigma2, 1.0, kZ * std::sqrt(2.0 / n));
}
