// Superquadric geometry (coupling/superquadric) against references computed independently here:
// Monte Carlo integration of volume and inertia, the ellipsoid's closed forms (volume, inertia,
// spheroid surface, projected area pi a b c sqrt(sum u_i^2/a_i^2)), the superellipse area
// 4 a b Gamma(1 + 1/n)^2 / Gamma(1 + 2/n) as the shadow along z, a triangulated surface
// (Richardson-extrapolated) for the area of blocky bodies, and finite differences for the
// gradient and Hessian.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "physics/constants.h"
#include "physics/shape.h"
#include "superquadric/superquadric.h"

namespace sq = erodem::superquadric;
using sq::Shape;
using sq::Vec3;
constexpr double kPi = erodem::physics::kPi;

namespace {

// Shapes spanning ellipsoids, mildly and strongly blocky bodies, unequal exponents.
const std::vector<Shape> kShapes = {
    {1.0, 1.0, 1.0, 2, 2}, {1.0, 0.7, 0.5, 4, 3}, {0.5, 0.5, 1.0, 2, 2},
    {1.0, 0.8, 0.6, 8, 2}, {1.0, 1.0, 0.5, 2, 6}, {0.9, 0.6, 0.4, 10, 10}};

struct MonteCarlo {
  double volume, ixx, iyy, izz;   // estimates
  double volume_se, ixx_se, iyy_se, izz_se;  // one standard error each
};

// Hit-or-miss Monte Carlo over the bounding box, fixed seed (reproducible).
MonteCarlo monte_carlo(const Shape& s, int n) {
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> ux(-s.a, s.a), uy(-s.b, s.b), uz(-s.c, s.c);
  const double box = 8 * s.a * s.b * s.c;
  double sum[4] = {0, 0, 0, 0}, sum2[4] = {0, 0, 0, 0};
  for (int i = 0; i < n; ++i) {
    const Vec3 x(ux(rng), uy(rng), uz(rng));
    if (sq::inside_outside(s, x) > 0) continue;
    const double v[4] = {1.0, x[1] * x[1] + x[2] * x[2], x[0] * x[0] + x[2] * x[2],
                         x[0] * x[0] + x[1] * x[1]};
    for (int k = 0; k < 4; ++k) sum[k] += v[k], sum2[k] += v[k] * v[k];
  }
  MonteCarlo m{};
  double est[4], se[4];
  for (int k = 0; k < 4; ++k) {
    const double mean = sum[k] / n, var = sum2[k] / n - mean * mean;
    est[k] = box * mean;
    se[k] = box * std::sqrt(var / n);
  }
  m = {est[0], est[1], est[2], est[3], se[0], se[1], se[2], se[3]};
  return m;
}

// Surface area of the triangulated surface on an N x N ray grid per octant (an algorithm that
// shares nothing with the library's quadrature but the ray radius), h^2-extrapolated.
double triangulated_area(const Shape& s, int n) {
  auto point = [&](int i, int j) {
    const double th = 0.5 * kPi * i / n, ph = 0.5 * kPi * j / n;
    const Vec3 u(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
    return Vec3(u * sq::radius_along(s, u));
  };
  double area = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const Vec3 p00 = point(i, j), p10 = point(i + 1, j), p01 = point(i, j + 1), p11 = point(i + 1, j + 1);
      area += 0.5 * (p10 - p00).cross(p11 - p00).norm() + 0.5 * (p11 - p00).cross(p01 - p00).norm();
    }
  return 8 * area;
}

// Shadow area along u from the same triangulation by Cauchy's formula A = 1/2 sum |n . u| dA
// over the eight octants (mirror images flip the normal's signs).
double triangulated_shadow(const Shape& s, int n, const Vec3& u) {
  auto point = [&](int i, int j) {
    const double th = 0.5 * kPi * i / n, ph = 0.5 * kPi * j / n;
    const Vec3 d(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
    return Vec3(d * sq::radius_along(s, d));
  };
  double sum = 0;
  auto add = [&](const Vec3& area_vector) {
    for (int sx = -1; sx <= 1; sx += 2)
      for (int sy = -1; sy <= 1; sy += 2)
        for (int sz = -1; sz <= 1; sz += 2)
          sum += std::abs(sx * area_vector[0] * u[0] + sy * area_vector[1] * u[1] + sz * area_vector[2] * u[2]);
  };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const Vec3 p00 = point(i, j), p10 = point(i + 1, j), p01 = point(i, j + 1), p11 = point(i + 1, j + 1);
      add(0.5 * (p10 - p00).cross(p11 - p00));
      add(0.5 * (p11 - p00).cross(p01 - p00));
    }
  return 0.5 * sum;
}

Vec3 random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> g(0, 1);
  return Vec3(g(rng), g(rng), g(rng)).normalized();
}

} // namespace

TEST(Superquadric, RefusesInvalidShapesByName) {
  EXPECT_STREQ(sq::shape_error({1, 1, 1, 2, 2}), "");
  EXPECT_NE(std::string(sq::shape_error({0, 1, 1, 2, 2})).find("half-axes"), std::string::npos);
  EXPECT_NE(std::string(sq::shape_error({1, -1, 1, 2, 2})).find("half-axes"), std::string::npos);
  EXPECT_NE(std::string(sq::shape_error({1, 1, 1, 1.5, 2})).find("blockiness"), std::string::npos);
  EXPECT_NE(std::string(sq::shape_error({1, 1, 1, 2, 1.9})).find("blockiness"), std::string::npos);
}

TEST(Superquadric, VolumeAndInertiaMatchMonteCarlo) {
  // 4e6 samples: standard errors ~3e-4 relative; the check allows 4 standard errors.
  for (const Shape& s : kShapes) {
    const MonteCarlo mc = monte_carlo(s, 4000000);
    const Vec3 inertia = sq::inertia_per_density(s);
    EXPECT_NEAR(sq::volume(s), mc.volume, 4 * mc.volume_se) << s.a << " " << s.n1 << " " << s.n2;
    EXPECT_NEAR(inertia[0], mc.ixx, 4 * mc.ixx_se) << s.a << " " << s.n1 << " " << s.n2;
    EXPECT_NEAR(inertia[1], mc.iyy, 4 * mc.iyy_se) << s.a << " " << s.n1 << " " << s.n2;
    EXPECT_NEAR(inertia[2], mc.izz, 4 * mc.izz_se) << s.a << " " << s.n1 << " " << s.n2;
  }
}

TEST(Superquadric, EllipsoidLimitsInClosedForm) {
  // V = 4/3 pi a b c, I_xx = V (b^2 + c^2) / 5 per unit density.
  const Shape s{0.3, 0.5, 0.7, 2, 2};
  const double v = 4.0 / 3.0 * kPi * 0.3 * 0.5 * 0.7;
  EXPECT_NEAR(sq::volume(s), v, 1e-14 * v);
  const Vec3 i = sq::inertia_per_density(s);
  EXPECT_NEAR(i[0], v * (0.25 + 0.49) / 5, 1e-13 * v);
  EXPECT_NEAR(i[1], v * (0.09 + 0.49) / 5, 1e-13 * v);
  EXPECT_NEAR(i[2], v * (0.09 + 0.25) / 5, 1e-13 * v);
  EXPECT_NEAR(sq::bounding_radius(s), 0.7, 1e-11);
}

TEST(Superquadric, GradientAndHessianMatchFiniteDifferences) {
  std::mt19937_64 rng(7);
  for (const Shape& s : kShapes) {
    for (int k = 0; k < 20; ++k) {
      const Vec3 u = random_unit(rng);
      const Vec3 x = u * (0.9 * sq::radius_along(s, u));
      const double h = 1e-6;
      const Vec3 g = sq::gradient(s, x);
      const sq::Mat3 hess = sq::hessian(s, x);
      for (int d = 0; d < 3; ++d) {
        Vec3 e = Vec3::Zero();
        e[d] = h;
        const double fd = (sq::inside_outside(s, x + e) - sq::inside_outside(s, x - e)) / (2 * h);
        EXPECT_NEAR(g[d], fd, 1e-6 * (1 + g.norm()));
        const Vec3 gd = (sq::gradient(s, x + e) - sq::gradient(s, x - e)) / (2 * h);
        for (int r = 0; r < 3; ++r) EXPECT_NEAR(hess(r, d), gd[r], 1e-4 * (1 + hess.norm()));
      }
    }
  }
}

TEST(Superquadric, SupportPointIsOnTheSurfaceAndFarthestAlongTheDirection) {
  std::mt19937_64 rng(11);
  for (const Shape& s : kShapes) {
    // Sampled surface points: the support value must bound them all.
    std::vector<Vec3> surface;
    for (int k = 0; k < 20000; ++k) {
      const Vec3 u = random_unit(rng);
      surface.push_back(u * sq::radius_along(s, u));
    }
    for (int k = 0; k < 50; ++k) {
      const Vec3 d = random_unit(rng);
      const Vec3 p = sq::support_point(s, d);
      EXPECT_NEAR(sq::inside_outside(s, p), 0.0, 1e-12);
      const Vec3 n = sq::gradient(s, p).normalized();
      EXPECT_NEAR(n.dot(d), 1.0, 1e-10);  // outward normal parallel to d
      double best = -1e300;
      for (const Vec3& x : surface) best = std::max(best, x.dot(d));
      EXPECT_GE(p.dot(d), best - 1e-12);
      EXPECT_LE(p.dot(d) - best, 2e-2 * std::max({s.a, s.b, s.c}));  // and the samples get close
    }
    // Along an axis the support point is the half-axis.
    EXPECT_NEAR(sq::support_point(s, Vec3(0, 0, -2))[2], -s.c, 1e-15);
    EXPECT_NEAR(sq::support_point(s, Vec3(3, 0, 0))[0], s.a, 1e-14);
  }
}

TEST(Superquadric, BoundingRadiusHoldsEverySurfacePoint) {
  std::mt19937_64 rng(13);
  for (const Shape& s : kShapes) {
    const double rb = sq::bounding_radius(s);
    double rmax = 0;
    for (int k = 0; k < 200000; ++k) rmax = std::max(rmax, sq::radius_along(s, random_unit(rng)));
    EXPECT_GE(rb, rmax);
    EXPECT_LT(rb, rmax * (1 + 1e-3));
  }
  // A blocky cube-like body reaches out to its corner direction, beyond every half-axis.
  EXPECT_GT(sq::bounding_radius({1, 1, 1, 10, 10}), 1.5);
}

TEST(Superquadric, SurfaceAreaOfSpheroidsInClosedForm) {
  EXPECT_NEAR(sq::surface_area({2, 2, 2, 2, 2}), 16 * kPi, 1e-10 * 16 * kPi);
  for (double c : {0.3, 0.5, 2.0, 3.0}) {
    const double exact = erodem::physics::spheroid_surface_area(1.0, c);
    EXPECT_NEAR(sq::surface_area({1, 1, c, 2, 2}), exact, 1e-8 * exact) << c;
  }
}

TEST(Superquadric, SurfaceAreaOfBlockyBodiesMatchesTriangulation) {
  // Triangulation error ~ h^2: Richardson from N and 2N gives ~1e-6; the library claims 1e-6.
  for (const Shape& s : {Shape{1.0, 0.7, 0.5, 4, 3}, Shape{1.0, 0.8, 0.6, 8, 2},
                         Shape{0.9, 0.6, 0.4, 10, 10}}) {
    const double t1 = triangulated_area(s, 400), t2 = triangulated_area(s, 800);
    const double extrapolated = (4 * t2 - t1) / 3;
    EXPECT_NEAR(sq::surface_area(s), extrapolated, 2e-5 * extrapolated) << s.n1 << " " << s.n2;
  }
}

TEST(Superquadric, ProjectedAreaOfEllipsoidInClosedForm) {
  std::mt19937_64 rng(17);
  const Shape s{1.0, 0.6, 0.35, 2, 2};
  for (int k = 0; k < 8; ++k) {
    const Vec3 u = random_unit(rng);
    const double exact = kPi * s.a * s.b * s.c *
                         std::sqrt(u[0] * u[0] / (s.a * s.a) + u[1] * u[1] / (s.b * s.b) +
                                   u[2] * u[2] / (s.c * s.c));
    EXPECT_NEAR(sq::projected_area(s, u), exact, 1e-10 * exact);
  }
}

TEST(Superquadric, ShadowAlongTheAxisIsTheSuperellipse) {
  // Seen along z, the shadow of a superquadric is its z = 0 section |x/a|^n2 + |y/b|^n2 <= 1,
  // of area 4 a b Gamma(1 + 1/n2)^2 / Gamma(1 + 2/n2).
  for (const Shape& s : {Shape{1.0, 0.7, 0.5, 4, 3}, Shape{0.9, 0.6, 0.4, 10, 10},
                         Shape{1.0, 0.8, 0.6, 8, 2}}) {
    const double g1 = std::tgamma(1 + 1 / s.n2), g2 = std::tgamma(1 + 2 / s.n2);
    const double exact = 4 * s.a * s.b * g1 * g1 / g2;
    EXPECT_NEAR(sq::projected_area(s, Vec3(0, 0, 1)), exact, 1e-10 * exact) << s.n2;
  }
}

TEST(Superquadric, ShadowOfBlockyBodiesMatchesCauchyOnATriangulation) {
  // Independent of the silhouette tracing: Cauchy's formula on a 600 x 600-per-octant mesh
  // (error ~1e-5, dominated by the kink of |n . u| and the chords).
  std::mt19937_64 rng(19);
  for (const Shape& s : {Shape{1.0, 0.7, 0.5, 4, 3}, Shape{0.9, 0.6, 0.4, 10, 10}}) {
    for (int k = 0; k < 3; ++k) {
      const Vec3 u = random_unit(rng);
      const double reference = triangulated_shadow(s, 600, u);
      EXPECT_NEAR(sq::projected_area(s, u), reference, 1e-4 * reference) << s.n1 << " " << k;
    }
  }
}
