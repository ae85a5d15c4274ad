// Superquadric pair contact geometry against independent references: two spheres (r_A + r_B - |d|
// along the line of centres), an ellipsoid and a sphere on a principal axis (a + r - |d|), a
// horizontal contact of an ellipsoid with a blocky "pin" whose widest sections are circles in one
// plane (overlap 1.5 - |(1, 0.8)| = 0.21938, the case a native LAMMPS superellipsoid run reports
// with hooke k = 1000 as |F| = 219.37 N), the exchange symmetry, and the minimal-translation
// property checked by sampling: after moving B by (1 + 1e-3) delta along the normal no sampled
// point of B lies inside A, and deep overlaps against an exhaustive scan of directions.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "physics/constants.h"
#include "superquadric/pair_contact.h"

namespace sq = erodem::superquadric;
using erodem::physics::kPi;
using sq::Vec3;

namespace {

sq::Quat random_rotation(std::mt19937_64& rng) {
  std::normal_distribution<double> g(0, 1);
  return sq::Quat(g(rng), g(rng), g(rng), g(rng)).normalized();
}

// Does any of n sampled surface points of B (shape b at pose pb) lie inside A?
bool sampled_overlap(const sq::Shape& a, const sq::Pose& pa, const sq::Shape& b, const sq::Pose& pb,
                     int n, std::mt19937_64& rng) {
  std::normal_distribution<double> g(0, 1);
  const sq::Mat3 Ra = pa.q.toRotationMatrix(), Rb = pb.q.toRotationMatrix();
  for (int k = 0; k < n; ++k) {
    const Vec3 u = Vec3(g(rng), g(rng), g(rng)).normalized();
    for (double shrink : {1.0, 0.9, 0.5}) {  // surface and interior points of B
      const Vec3 xb = pb.x + Rb * (u * (shrink * sq::radius_along(b, u)));
      if (sq::inside_outside(a, Ra.transpose() * (xb - pa.x)) < 0) return true;
    }
  }
  return false;
}

} // namespace

TEST(PairContact, TwoSpheres) {
  const sq::Shape a{1e-3, 1e-3, 1e-3, 2, 2}, b{0.5e-3, 0.5e-3, 0.5e-3, 2, 2};
  std::mt19937_64 rng(1);
  for (int k = 0; k < 50; ++k) {
    const Vec3 dir = Vec3(0.3, -0.4, 0.87).normalized();
    const double dist = 1.5e-3 - 1e-5 * (k + 1);
    const sq::PairContact c = sq::pair_contact(a, {Vec3(1, 2, 3), random_rotation(rng)}, b,
                                               {Vec3(1, 2, 3) + dist * dir, random_rotation(rng)});
    ASSERT_TRUE(c.touching);
    EXPECT_NEAR(c.overlap, 1.5e-3 - dist, 1e-15);
    EXPECT_NEAR((c.normal - dir).norm(), 0.0, 1e-9);
    // Midway between the deepest points: (x_A + r_A n + x_B - r_B n) / 2.
    const Vec3 mid = Vec3(1, 2, 3) + 0.5 * (1e-3 + dist - 0.5e-3) * dir;
    EXPECT_NEAR((c.point - mid).norm(), 0.0, 1e-12);
  }
  EXPECT_FALSE(sq::pair_contact(a, {Vec3::Zero(), sq::Quat::Identity()}, b,
                                {Vec3(1.501e-3, 0, 0), sq::Quat::Identity()})
                   .touching);
}

TEST(PairContact, EllipsoidAndSphereOnAPrincipalAxis) {
  const sq::Shape e{2e-3, 1e-3, 0.5e-3, 2, 2}, s{0.3e-3, 0.3e-3, 0.3e-3, 2, 2};
  for (int axis = 0; axis < 3; ++axis) {
    const double half = axis == 0 ? e.a : (axis == 1 ? e.b : e.c);
    Vec3 x = Vec3::Zero();
    x[axis] = half + 0.3e-3 - 2e-5;
    const sq::PairContact c = sq::pair_contact(e, {Vec3::Zero(), sq::Quat::Identity()}, s,
                                               {x, sq::Quat::Identity()});
    ASSERT_TRUE(c.touching) << axis;
    EXPECT_NEAR(c.overlap, 2e-5, 1e-14) << axis;
    EXPECT_NEAR(c.normal[axis], 1.0, 1e-12) << axis;
  }
}

TEST(PairContact, EllipsoidAgainstABlockyPin) {
  // Ellipsoid (1, 1, 0.5) at (4, 4.2, 5), pin (0.5, 0.5, 2; n1 = 8, n2 = 2) at (5, 5, 5): both
  // are widest in z = 5, circles of radius 1 and 0.5, so the shortest separation is horizontal:
  // delta = 1.5 - |(1, 0.8)|.
  const sq::Shape ell{1, 1, 0.5, 2, 2}, pin{0.5, 0.5, 2, 8, 2};
  const sq::PairContact c = sq::pair_contact(ell, {Vec3(4, 4.2, 5), sq::Quat::Identity()}, pin,
                                             {Vec3(5, 5, 5), sq::Quat::Identity()});
  ASSERT_TRUE(c.touching);
  const double expected = 1.5 - std::hypot(1.0, 0.8);
  EXPECT_NEAR(c.overlap, expected, 1e-12);
  EXPECT_NEAR((c.normal - Vec3(1, 0.8, 0).normalized()).norm(), 0.0, 1e-9);
  // LAMMPS' hooke force on the first body: -k delta n = (-171.303, -137.043, 0) for k = 1000.
  const Vec3 f = -1000 * c.overlap * c.normal;
  EXPECT_NEAR(f[0], -171.303, 5e-3);
  EXPECT_NEAR(f[1], -137.043, 5e-3);
}

// B placed along a random direction u from A so that the overlap is a few per cent of the size
// (the DEM regime): at (1 - shrink) (h_A(u) + h_B(-u)) from A's centre.
sq::Pose near_contact(const sq::Shape& a, const sq::Pose& pa, const sq::Shape& b, sq::Quat qb,
                      const Vec3& u, double shrink) {
  const sq::Mat3 Ra = pa.q.toRotationMatrix(), Rb = qb.toRotationMatrix();
  const double ha = u.dot(Ra * sq::support_point(a, Ra.transpose() * u));
  const double hb = -u.dot(Rb * sq::support_point(b, -(Rb.transpose() * u)));
  return {pa.x + (1 - shrink) * (ha + hb) * u, qb};
}

TEST(PairContact, ExchangingTheBodiesFlipsTheNormal) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g(0, 1);
  const sq::Shape a{1e-3, 0.6e-3, 0.4e-3, 4, 3}, b{0.8e-3, 0.8e-3, 0.3e-3, 2, 4};
  int touching = 0;
  for (int k = 0; k < 200; ++k) {
    const sq::Pose pa{Vec3::Zero(), random_rotation(rng)};
    const sq::Pose pb = near_contact(a, pa, b, random_rotation(rng), Vec3(g(rng), g(rng), g(rng)).normalized(), 0.03);
    const sq::PairContact ab = sq::pair_contact(a, pa, b, pb), ba = sq::pair_contact(b, pb, a, pa);
    ASSERT_EQ(ab.touching, ba.touching) << k;
    if (!ab.touching) continue;
    ++touching;
    EXPECT_NEAR(ab.overlap, ba.overlap, 1e-12 * 1e-3) << k;
    EXPECT_NEAR((ab.normal + ba.normal).norm(), 0.0, 1e-7) << k;
    EXPECT_NEAR((ab.point - ba.point).norm(), 0.0, 1e-10) << k;  // 1e-7 of the size
    EXPECT_LT(ab.iterations, 30) << k;
  }
  EXPECT_GT(touching, 30);  // along u at 97 % of the support sum; other axes separate the rest
}

TEST(PairContact, OverlapIsTheShortestSeparatingTranslation) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g(0, 1);
  const sq::Shape a{1e-3, 0.7e-3, 0.5e-3, 2, 2}, b{0.6e-3, 0.6e-3, 0.3e-3, 4, 4};
  int checked = 0;
  for (int k = 0; k < 60; ++k) {
    const sq::Pose pa{Vec3::Zero(), random_rotation(rng)};
    const sq::Pose pb = near_contact(a, pa, b, random_rotation(rng), Vec3(g(rng), g(rng), g(rng)).normalized(), 0.05);
    const sq::PairContact c = sq::pair_contact(a, pa, b, pb);
    if (!c.touching || c.overlap < 1e-5) continue;
    ++checked;
    EXPECT_TRUE(sampled_overlap(a, pa, b, pb, 20000, rng)) << k;
    sq::Pose apart = pb, still = pb;
    apart.x += (1 + 1e-3) * c.overlap * c.normal;
    still.x += (1 - 1e-2) * c.overlap * c.normal;
    EXPECT_FALSE(sampled_overlap(a, pa, b, apart, 4000, rng)) << k;
    EXPECT_FALSE(sq::pair_contact(a, pa, b, apart).touching) << k;
    EXPECT_TRUE(sq::pair_contact(a, pa, b, still).touching) << k;
  }
  EXPECT_GT(checked, 20);
}

TEST(PairContact, DeepOverlapsFindTheMinimumOfAnExhaustiveScan) {
  // Overlaps of 20-80 % of the size (far beyond the DEM regime, where the blocky body's flat faces
  // make f barely differentiable): the result must be at least as low as the best of 320,000
  // directions, and within that scan's resolution of it.
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g(0, 1);
  const sq::Shape a{1e-3, 0.6e-3, 0.4e-3, 4, 3}, b{0.8e-3, 0.8e-3, 0.3e-3, 2, 6};
  for (int k = 0; k < 3; ++k) {
    const sq::Pose pa{Vec3::Zero(), random_rotation(rng)};
    const sq::Pose pb{Vec3(g(rng), g(rng), g(rng)).normalized() * 1.0e-3, random_rotation(rng)};
    const sq::Mat3 Ra = pa.q.toRotationMatrix(), Rb = pb.q.toRotationMatrix();
    double scan = 1e300;
    for (int i = 0; i < 400; ++i)
      for (int j = 0; j < 800; ++j) {
        const double th = kPi * (i + 0.5) / 400, ph = 2 * kPi * j / 800;
        const Vec3 n(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
        const Vec3 sa = pa.x + Ra * sq::support_point(a, Ra.transpose() * n);
        const Vec3 sb = pb.x + Rb * sq::support_point(b, -(Rb.transpose() * n));
        scan = std::min(scan, n.dot(sa - sb));
      }
    const sq::PairContact c = sq::pair_contact(a, pa, b, pb);
    if (scan <= 0) {
      EXPECT_FALSE(c.touching) << k;
      continue;
    }
    ASSERT_TRUE(c.touching) << k;
    EXPECT_LE(c.overlap, scan * (1 + 1e-12)) << k;
    EXPECT_GE(c.overlap, scan * (1 - 1e-3)) << k;
  }
}

TEST(PairContact, WarmStartFromTheLastNormalConvergesFaster) {
  const sq::Shape a{1e-3, 0.6e-3, 0.4e-3, 4, 3}, b{0.8e-3, 0.8e-3, 0.3e-3, 2, 4};
  const sq::Pose pa{Vec3::Zero(), sq::Quat(Eigen::AngleAxisd(0.4, Vec3(1, 2, 3).normalized()))};
  const sq::Pose pb{Vec3(1.1e-3, 0.3e-3, 0.2e-3), sq::Quat(Eigen::AngleAxisd(1.1, Vec3(0, 1, 1).normalized()))};
  const sq::PairContact cold = sq::pair_contact(a, pa, b, pb);
  ASSERT_TRUE(cold.touching);
  sq::Pose moved = pb;
  moved.x += Vec3(-1e-6, 0.5e-6, 0);
  const sq::PairContact warm = sq::pair_contact(a, pa, b, moved, cold.normal);
  const sq::PairContact again = sq::pair_contact(a, pa, b, moved);
  ASSERT_TRUE(warm.touching);
  EXPECT_NEAR(warm.overlap, again.overlap, 1e-9 * again.overlap);
  EXPECT_LE(warm.iterations, again.iterations);
}
