// Drag shape descriptors against closed forms (coupling/physics/shape.h: exact spheroid area,
// sphericity, crosswise and lengthwise sphericity with an elliptic integral; Hoelzer & Sommerfeld
// 2008 definitions) and against direct shadow computations for the tabulated blocky bodies.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <utility>

#include "physics/shape.h"
#include "superquadric/drag_shape.h"

namespace sq = erodem::superquadric;
namespace ph = erodem::physics;
using sq::Vec3;

TEST(DragShape, SphereIsExactlyOne) {
  const sq::DragShape d({75e-6, 75e-6, 75e-6, 2, 2});
  EXPECT_EQ(d.sphericity(), 1.0);
  EXPECT_EQ(d.crosswise_sphericity(Vec3(0.3, 0.1, 0.9)), 1.0);
  EXPECT_EQ(d.lengthwise_sphericity(Vec3(0.3, 0.1, 0.9)), 1.0);
  EXPECT_DOUBLE_EQ(d.equivalent_diameter(), 150e-6);
}

TEST(DragShape, SpheroidsMatchTheClosedForms) {
  for (double ar : {0.5, 2.0, 3.0}) {
    const sq::DragShape d({1.0, 1.0, ar, 2, 2});
    EXPECT_NEAR(d.sphericity(), ph::spheroid_sphericity(ar), 1e-13) << ar;
    for (double cosang : {1.0, 0.7, 0.2, 0.0}) {
      const Vec3 u(std::sqrt(1 - cosang * cosang), 0, cosang);  // angle to the symmetry axis
      EXPECT_NEAR(d.crosswise_sphericity(u), ph::spheroid_crosswise_sphericity(ar, cosang), 1e-12);
      EXPECT_NEAR(d.lengthwise_sphericity(u), ph::spheroid_lengthwise_sphericity(ar, cosang), 1e-6)
          << ar << " " << cosang;
    }
  }
}

TEST(DragShape, TabulatedShadowOfBlockyBodiesWithinItsStatedError) {
  std::mt19937_64 rng(23);
  std::normal_distribution<double> g(0, 1);
  // Bilinear on 25 x 25 nodes: 2e-3 for moderate blockiness, 1e-2 for n = 10, whose shadow area
  // changes steeply near the face normals.
  for (const auto& [s, tol] : {std::pair{sq::Shape{1.0, 0.7, 0.5, 4, 3}, 2e-3},
                               std::pair{sq::Shape{0.9, 0.6, 0.4, 10, 10}, 1e-2}}) {
    const sq::DragShape d(s);
    EXPECT_LE(d.sphericity(), 1.0);
    EXPECT_NEAR(d.surface_area(), sq::surface_area(s), 1e-15 * sq::surface_area(s));
    for (int k = 0; k < 20; ++k) {
      const Vec3 u = Vec3(g(rng), g(rng), g(rng)).normalized();
      const double exact = sq::projected_area(s, u);
      EXPECT_NEAR(d.projected_area(u), exact, tol * exact) << s.n1 << " " << k;
    }
  }
}
