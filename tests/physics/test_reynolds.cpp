// Reynolds numbers (docs/model.md eqs. 12, 18, 22) against hand calculation with the paper's Table 1
// air.
#include <gtest/gtest.h>

#include "physics/reynolds.h"

using namespace erodem::physics;

namespace {
constexpr double kRhoAir = 1.225;    // kg/m3, paper Table 1
constexpr double kMuAir = 1.7894e-5; // Pa s, paper Table 1
} // namespace

TEST(Reynolds, ParticleReynoldsHandCalculation) {
  // 150 um sand, 10 m/s slip: 1.225 * 150e-6 * 10 / 1.7894e-5 = 1.8375e-3 / 1.7894e-5 = 102.6880
  EXPECT_NEAR(particle_reynolds(kRhoAir, 10.0, 150e-6, kMuAir), 102.68805, 1e-4);
  // gas fraction 0.5 halves it (eq. 12 includes a_f)
  EXPECT_NEAR(particle_reynolds(kRhoAir, 10.0, 150e-6, kMuAir, 0.5), 51.344026, 1e-5);
}

TEST(Reynolds, RotationalReynoldsHandCalculation) {
  // 150 um, |Omega| = 1000 1/s: 1.225 * (150e-6)^2 * 1000 / 1.7894e-5 = 2.75625e-5 / 1.7894e-5
  // = 1.540320
  EXPECT_NEAR(rotational_reynolds(kRhoAir, 1000.0, 150e-6, kMuAir), 1.5403208, 1e-6);
}

TEST(Reynolds, ShearReynoldsGivesMeiBeta) {
  // beta = d |w| / (2 |u|) (eq. 19) equals 0.5 Re_w / Re_p for any inputs.
  const double d = 100e-6, w = 2500.0, u = 3.0;
  const double beta =
      0.5 * shear_reynolds(kRhoAir, w, d, kMuAir) / particle_reynolds(kRhoAir, u, d, kMuAir);
  EXPECT_NEAR(beta, d * w / (2.0 * u), 1e-15);
}
