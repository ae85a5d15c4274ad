// Drag shape descriptors against closed forms (coupling/physics/shape.h: exact spheroid area,
// sphericity, crosswise and lengthwise sphericity with an elliptic integral; Hoelzer & Sommerfeld
// 2008 definitions) and against direct shadow computations for the tabulated blocky bodies.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <utility>

#include "physics/drag.h"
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

TEST(DragShape, TabulatedMeanLongitudinalShadowAgainstDirectAverage) {
  // The mean shadow over the directions normal to u, averaged directly over the exact shadow
  // (sq::projected_area, 64 directions on the half circle), against the table built from the
  // tabulated shadow: within the shadow table's 2e-3.
  const sq::Shape s{1.0, 0.7, 0.5, 4, 3};
  const sq::DragShape d(s);
  for (const Vec3& u : {Vec3(0, 0, 1), Vec3(0.3, -0.5, 0.8), Vec3(1, 1, 0.2)}) {
    const Vec3 w = u.normalized();
    const Vec3 e1 = w.unitOrthogonal(), e2 = w.cross(e1);
    double mean = 0;
    constexpr int kSamples = 64;
    for (int k = 0; k < kSamples; ++k) {
      const double psi = M_PI * (k + 0.5) / kSamples;
      mean += sq::projected_area(s, std::cos(psi) * e1 + std::sin(psi) * e2) / kSamples;
    }
    EXPECT_NEAR(d.mean_longitudinal_area(u), mean, 2e-3 * mean) << u.transpose();
    const double phi_par = 0.25 * M_PI * std::pow(d.equivalent_diameter(), 2) /
                           (0.5 * sq::surface_area(s) - mean);
    EXPECT_NEAR(d.lengthwise_sphericity(u), phi_par, 4e-3 * phi_par) << u.transpose();
  }
}

TEST(DragShape, SphericitiesAtOneOrientation) {
  const sq::DragShape d({1.0, 0.6, 0.4, 2, 2});
  const Vec3 u(0.2, -0.7, 0.4);
  const sq::Sphericities s = d.sphericities(u);
  EXPECT_EQ(s.phi, d.sphericity());
  EXPECT_EQ(s.phi_perp, d.crosswise_sphericity(u));
  EXPECT_EQ(s.phi_par, d.lengthwise_sphericity(u));
  // Triaxial ellipsoid: the shadow is pi a b c sqrt(sum u_i^2 / a_i^2) (docs/physics.md).
  const Vec3 w = u.normalized();
  const double shadow = M_PI * 0.24 * std::sqrt(w[0] * w[0] + w[1] * w[1] / 0.36 + w[2] * w[2] / 0.16);
  EXPECT_NEAR(s.phi_perp, 0.25 * M_PI * std::pow(d.equivalent_diameter(), 2) / shadow, 1e-14);
}

TEST(DragShapeTable, BuildsEachShapeOnceAndReturnsItsOwn) {
  sq::DragShapeTable table;
  const sq::Shape oblate{2e-4, 2e-4, 1e-4, 2, 2}, prolate{1e-4, 1e-4, 3e-4, 2, 2};
  const sq::DragShape& a = table.get(oblate);
  const sq::DragShape& b = table.get(prolate);
  EXPECT_EQ(&table.get(oblate), &a);  // after another shape: still the first one's
  EXPECT_EQ(&table.get(prolate), &b);
  EXPECT_EQ(&table.get(prolate), &b);
  EXPECT_EQ(table.size(), 2u);
  EXPECT_NEAR(a.volume(), 4.0 / 3.0 * M_PI * 4e-12, 1e-24);
  EXPECT_NEAR(b.volume(), 4.0 / 3.0 * M_PI * 3e-12, 1e-24);
  // Only one half-axis differs: a shape of its own. (The key holds the blockiness as well; a
  // blocky shape's table takes seconds to build, so that is not exercised here.)
  EXPECT_NE(&table.get({2e-4, 2e-4, 1.5e-4, 2, 2}), &a);
  EXPECT_EQ(table.size(), 3u);
}

TEST(DragShape, HoelzerSommerfeldForceOnARotatedSpheroid) {
  // Prolate spheroid a = a, c = 2a turned 90 degrees about world x: its axis (body z) points along
  // world -y. Slip along world y is axial flow: phi_perp = AR^(2/3), phi_par of the axial
  // spheroid, d_v = 2 a AR^(1/3); the force is along the slip.
  const double a = 1e-4, ar = 2.0, rho = 1.2, mu = 1.8e-5;
  const sq::DragShape d({a, a, ar * a, 2, 2});
  const Eigen::Quaterniond q(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitX()));
  const Vec3 slip(0, 3.0, 0);
  const Vec3 f = sq::hoelzer_sommerfeld_drag_force(d, q, slip, rho, mu);
  const double dv = 2 * a * std::cbrt(ar);
  const double re = rho * 3.0 * dv / mu;
  const double cd = ph::hoelzer_sommerfeld_cd(re, ph::spheroid_sphericity(ar), std::pow(ar, 2.0 / 3.0),
                                              ph::spheroid_lengthwise_sphericity(ar, 1.0));
  EXPECT_NEAR(f[1], 0.125 * M_PI * rho * dv * dv * cd * 9.0, 1e-12 * f[1]);
  EXPECT_NEAR(f[0], 0.0, 1e-15 * f[1]);
  EXPECT_NEAR(f[2], 0.0, 1e-15 * f[1]);
  EXPECT_EQ(sq::hoelzer_sommerfeld_drag_force(d, q, Vec3::Zero(), rho, mu), Vec3::Zero());
}
