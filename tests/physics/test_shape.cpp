// Ellipsoid and spheroid shape descriptors against closed forms, numerical quadrature written in
// the test (surface integral, Cauchy's mean-shadow theorem, direct averaging) and
// spheroid_sphericity.csv.
#include <gtest/gtest.h>

#include <cmath>

#include "csv_table.h"
#include "physics/constants.h"
#include "physics/shape.h"

using namespace erodem::physics;
using erodem::physics::test::load_reference_table;

namespace {

// Surface of the ellipsoid (a, b, c) by the parametric surface integral
// |r_theta x r_phi| over theta in [0, pi], phi in [0, 2 pi] (midpoint rule).
double numeric_ellipsoid_surface(double a, double b, double c, int n = 800) {
  double sum = 0.0;
  const double dt = kPi / n, dp = 2.0 * kPi / (2 * n);
  for (int i = 0; i < n; ++i) {
    const double t = (i + 0.5) * dt, st = std::sin(t), ct = std::cos(t);
    for (int j = 0; j < 2 * n; ++j) {
      const double p = (j + 0.5) * dp, sp = std::sin(p), cp = std::cos(p);
      const Vec3 rt{a * ct * cp, b * ct * sp, -c * st};
      const Vec3 rp{-a * st * sp, b * st * cp, 0.0};
      sum += norm(cross(rt, rp));
    }
  }
  return sum * dt * dp;
}

// Mean of the projected area over all directions of the unit sphere (midpoint in cos theta, phi).
double numeric_mean_shadow(double a, double b, double c, int n = 400) {
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const double z = -1.0 + (i + 0.5) * 2.0 / n, r = std::sqrt(1.0 - z * z);
    for (int j = 0; j < 2 * n; ++j) {
      const double p = (j + 0.5) * kPi / n;
      sum += ellipsoid_projected_area(a, b, c, {r * std::cos(p), r * std::sin(p), z});
    }
  }
  return sum / (2.0 * n * n);
}

} // namespace

TEST(Shape, SphereLimits) {
  const double r = 0.7;
  EXPECT_NEAR(spheroid_surface_area(r, r), 4.0 * kPi * r * r, 1e-13);
  EXPECT_NEAR(ellipsoid_projected_area(r, r, r, {0.6, 0.0, 0.8}), kPi * r * r, 1e-13);
  EXPECT_NEAR(ellipsoid_mean_longitudinal_area(r, r, r, {0.0, 0.6, 0.8}), kPi * r * r, 1e-13);
  EXPECT_NEAR(spheroid_sphericity(1.0), 1.0, 1e-14);
  EXPECT_NEAR(spheroid_crosswise_sphericity(1.0, 0.3), 1.0, 1e-14);
  EXPECT_NEAR(spheroid_lengthwise_sphericity(1.0, 0.3), 1.0, 1e-13);
  // just off the sphere (series branch of the area formulas): continuous
  EXPECT_NEAR(spheroid_sphericity(1.0 + 1e-9), 1.0, 1e-12);
  EXPECT_NEAR(spheroid_sphericity(1.0 - 1e-9), 1.0, 1e-12);
}

TEST(Shape, SpheroidSurfaceClosedForms) {
  // Prolate a = 1, c = 2: e = sqrt(3)/2, asin e = pi/3, S = 2 pi (1 + 4 pi / (3 sqrt 3))
  // = 21.4784353
  EXPECT_NEAR(spheroid_surface_area(1.0, 2.0),
              2.0 * kPi * (1.0 + 4.0 * kPi / (3.0 * std::sqrt(3.0))), 1e-12);
  // Oblate a = 1, c = 1/2: e = sqrt(3)/2, atanh e = ln(2 + sqrt 3), S = 2 pi (1 + ln(2 + sqrt 3)/(2
  // sqrt 3))
  EXPECT_NEAR(spheroid_surface_area(1.0, 0.5),
              2.0 * kPi * (1.0 + std::log(2.0 + std::sqrt(3.0)) / (2.0 * std::sqrt(3.0))), 1e-12);
  // Very flat limit: a disc of radius 1 has both faces, 2 pi
  EXPECT_NEAR(spheroid_surface_area(1.0, 1e-7) / (2.0 * kPi), 1.0, 1e-6);
}

TEST(Shape, SpheroidSurfaceAgreesWithSurfaceIntegral) {
  for (double ar : {0.2, 0.7, 1.5, 5.0}) {
    EXPECT_NEAR(spheroid_surface_area(1.3, 1.3 * ar) /
                    numeric_ellipsoid_surface(1.3, 1.3, 1.3 * ar),
                1.0, 1e-5)
        << "AR = " << ar;
  }
}

TEST(Shape, ProjectedAreaAlongAxesAndCauchyTheorem) {
  const double a = 1.0, b = 0.6, c = 2.5;
  // along an axis the shadow is the ellipse of the other two half-axes
  EXPECT_NEAR(ellipsoid_projected_area(a, b, c, {1.0, 0.0, 0.0}), kPi * b * c, 1e-13);
  EXPECT_NEAR(ellipsoid_projected_area(a, b, c, {0.0, 0.0, -1.0}), kPi * a * b, 1e-13);
  // Cauchy: for a convex body the shadow averaged over all directions is a quarter of the surface.
  const double s_tri = numeric_ellipsoid_surface(a, b, c);
  EXPECT_NEAR(numeric_mean_shadow(a, b, c) / (0.25 * s_tri), 1.0, 1e-4);
  EXPECT_NEAR(numeric_mean_shadow(1.0, 1.0, 2.0) / (0.25 * spheroid_surface_area(1.0, 2.0)), 1.0,
              1e-4);
  EXPECT_NEAR(numeric_mean_shadow(1.0, 1.0, 0.3) / (0.25 * spheroid_surface_area(1.0, 0.3)), 1.0,
              1e-4);
}

TEST(Shape, MeanLongitudinalAreaAgreesWithDirectAverage) {
  // Average the shadow over 4000 directions normal to n, built here independently of the library.
  const double a = 1.0, b = 0.6, c = 2.5;
  for (const Vec3& raw : {Vec3{0.3, -0.5, 0.81}, Vec3{1.0, 0.0, 0.0}, Vec3{0.0, 0.2, -1.0}}) {
    const Vec3 n = (1.0 / norm(raw)) * raw;
    const Vec3 helper = std::fabs(n[0]) < 0.9 ? Vec3{1.0, 0.0, 0.0} : Vec3{0.0, 1.0, 0.0};
    const Vec3 e1 = (1.0 / norm(cross(helper, n))) * cross(helper, n);
    const Vec3 e2 = cross(n, e1);
    constexpr int kN = 4000;
    double sum = 0.0;
    for (int k = 0; k < kN; ++k) {
      const double p = 2.0 * kPi * (k + 0.5) / kN;
      sum += ellipsoid_projected_area(a, b, c, std::cos(p) * e1 + std::sin(p) * e2);
    }
    EXPECT_NEAR(ellipsoid_mean_longitudinal_area(a, b, c, n) / (sum / kN), 1.0, 1e-12);
  }
  // spheroid in axial flow: every side view is the ellipse pi a c
  EXPECT_NEAR(ellipsoid_mean_longitudinal_area(1.0, 1.0, 3.0, {0.0, 0.0, 1.0}), kPi * 3.0, 1e-12);
}

TEST(Shape, EllipticIntegralKnownValues) {
  // E(0) = pi/2, E(1) = 1, E(1/2) = 1.3506438810476755 (Abramowitz & Stegun table 17.6, m = 0.5)
  EXPECT_NEAR(elliptic_e(0.0), kPi / 2.0, 1e-15);
  EXPECT_NEAR(elliptic_e(1.0), 1.0, 1e-15);
  EXPECT_NEAR(elliptic_e(0.5), 1.3506438810476755, 1e-14);
  // ellipse with semi-axes 1 and 0.5: perimeter 4 E(1 - 0.25) = 4.8442241102738 (Ramanujan II
  // agrees to 1e-9)
  const double h = std::pow((1.0 - 0.5) / (1.0 + 0.5), 2);
  const double ramanujan = kPi * 1.5 * (1.0 + 3.0 * h / (10.0 + std::sqrt(4.0 - 3.0 * h)));
  EXPECT_NEAR(4.0 * elliptic_e(0.75), ramanujan, 1e-8);
}

TEST(Shape, SpheroidSphericityTable) {
  const auto t = load_reference_table("spheroid_sphericity.csv");
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const double ar = t.at(i, "AR");
    const double cos_th = std::cos(t.at(i, "theta_deg") * kPi / 180.0);
    EXPECT_NEAR(spheroid_sphericity(ar), t.at(i, "phi"), 1e-9) << "row " << i;
    EXPECT_NEAR(spheroid_crosswise_sphericity(ar, cos_th), t.at(i, "phi_perp"), 1e-9)
        << "row " << i;
    EXPECT_NEAR(spheroid_lengthwise_sphericity(ar, cos_th), t.at(i, "phi_par"), 1e-9)
        << "row " << i;
  }
}

TEST(Shape, CrosswiseSphericityHandDerivation) {
  // Axial flow sees pi a^2: phi_perp = (a^2 c)^(2/3)/a^2 = AR^(2/3); broadside pi a c: AR^(-1/3).
  EXPECT_NEAR(spheroid_crosswise_sphericity(2.0, 1.0), std::pow(2.0, 2.0 / 3.0), 1e-14);
  EXPECT_NEAR(spheroid_crosswise_sphericity(2.0, 0.0), std::pow(2.0, -1.0 / 3.0), 1e-14);
  EXPECT_NEAR(spheroid_crosswise_sphericity(0.5, 1.0), std::pow(0.5, 2.0 / 3.0), 1e-14);
  // lengthwise, axial prolate AR = 2: pi 2^(2/3) / (S/2 - 2 pi), S from the closed form above
  const double s = 2.0 * kPi * (1.0 + 4.0 * kPi / (3.0 * std::sqrt(3.0)));
  EXPECT_NEAR(spheroid_lengthwise_sphericity(2.0, 1.0),
              kPi * std::pow(2.0, 2.0 / 3.0) / (0.5 * s - 2.0 * kPi), 1e-12);
}

TEST(Shape, SameVolumeSpheroidAndEquivalentDiameter) {
  const double d = 150e-6;
  for (double ar : {0.5, 2.0, 3.0}) {
    const Vec3 h = spheroid_half_axes_same_volume(d, ar);
    EXPECT_EQ(h[0], h[1]);
    EXPECT_NEAR(h[2] / h[0], ar, 1e-14);
    EXPECT_NEAR(ellipsoid_volume(h[0], h[1], h[2]) / (kPi * d * d * d / 6.0), 1.0, 1e-14);
    EXPECT_NEAR(volume_equivalent_diameter(ellipsoid_volume(h[0], h[1], h[2])) / d, 1.0, 1e-14);
  }
  // hand: AR = 8, d = 2: a = 1 / 8^(1/3) = 0.5, c = 4 (0.5^2 * 4 = 1 = (d/2)^3)
  const Vec3 h = spheroid_half_axes_same_volume(2.0, 8.0);
  EXPECT_NEAR(h[0], 0.5, 1e-15);
  EXPECT_NEAR(h[2], 4.0, 1e-14);
}
