// Buoyancy (docs/model.md eq. 24) against hand calculation.
#include <gtest/gtest.h>

#include "physics/buoyancy.h"

using namespace erodem::physics;

TEST(Buoyancy, ArchimedesHandCalculation) {
  // 150 um sphere: V = pi/6 * 3.375e-12 = 1.7671459e-12 m3; F = -V rho g = 1.7671459e-12 * 1.225
  // * 9.81 = 2.1236234e-11 N, pointing against gravity.
  const Vec3 f = buoyancy_force({0.0, 0.0, -9.81}, 150e-6, 1.225);
  EXPECT_NEAR(f[2] / 2.1236234e-11, 1.0, 1e-7);
  EXPECT_EQ(f[0], 0.0);
  EXPECT_NEAR(sphere_volume(150e-6) / 1.7671459e-12, 1.0, 1e-7);
}
