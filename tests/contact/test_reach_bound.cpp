// The multirate no-contact test (coupling/contact/reach_bound.h) against hand-computed gaps and an
// independent sampling of the exact parabolic path's distance to a triangle.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "contact/reach_bound.h"

using namespace erodem::contact;
using erodem::physics::dot;

namespace {

Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 unit(const Vec3& a) {
  const double l = std::sqrt(dot(a, a));
  return {a[0] / l, a[1] / l, a[2] / l};
}

// Closest point on the triangle z = 0, 0 <= x, 0 <= y, x + y <= 1 (by clamping in its plane: the
// triangle's closest point is the closest point of the clamped candidates on its edges/interior).
Vec3 closest_on_triangle(const Vec3& p) {
  auto seg = [](const Vec3& a, const Vec3& b, const Vec3& q) {
    const Vec3 ab = sub(b, a);
    const double s = std::clamp(dot(sub(q, a), ab) / dot(ab, ab), 0.0, 1.0);
    return Vec3{a[0] + s * ab[0], a[1] + s * ab[1], a[2] + s * ab[2]};
  };
  if (p[0] >= 0 && p[1] >= 0 && p[0] + p[1] <= 1) return {p[0], p[1], 0.0};
  const Vec3 a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0};
  Vec3 best = seg(a, b, p);
  for (const Vec3& q : {seg(b, c, p), seg(c, a, p)})
    if (dot(sub(p, q), sub(p, q)) < dot(sub(p, best), sub(p, best))) best = q;
  return best;
}

TriangleGap gap_of(const Vec3& x, double r) {
  const Vec3 c = closest_on_triangle(x);
  const Vec3 d = sub(x, c);
  return {std::sqrt(dot(d, d)) - r, unit(d), std::fabs(x[2]) - r,
          {0.0, 0.0, x[2] >= 0 ? 1.0 : -1.0}};
}

}  // namespace

// Hand values: approach at 2 m/s from 1 mm above the plane, |a| = 1000 m/s^2, t = 2e-4 s:
// 1e-3 - 2 * 2e-4 - 0.5 * 1000 * 4e-8 = 1e-3 - 4e-4 - 2e-5 = 5.8e-4 m.
TEST(ReachBound, ApproachHandValue) {
  EXPECT_NEAR(gap_lower_bound(1e-3, {0, 0, 1}, {0.3, 0, -2.0}, 1000.0, 2e-4), 5.8e-4, 1e-15);
  // Moving away: only the acceleration closes the gap.
  EXPECT_NEAR(gap_lower_bound(1e-3, {0, 0, 1}, {0, 0, 2.0}, 1000.0, 2e-4), 1e-3 - 2e-5, 1e-15);
}

// Sliding 0.1 mm above a facet at 30 m/s along it: the plane bound excludes a contact (the
// triangle's own bound, towards a closest point on the far edge, alone would not).
TEST(ReachBound, SlidingAlongFacetUsesPlane) {
  const double r = 75e-6, t = 2e-5;
  const Vec3 x{-0.2e-3, 0.3, r + 0.1e-3}, v{30.0, 0.0, 0.0};
  const TriangleGap g = gap_of(x, r);
  EXPECT_LT(gap_lower_bound(g.gap, g.n, v, 10.0, t), 0.0);
  EXPECT_TRUE(contact_excluded(g, v, 10.0, t));
  // Towards the plane at 6 m/s: 0.1 mm closes in 1.7e-5 s < t.
  EXPECT_FALSE(contact_excluded(g, {30.0, 0.0, -6.0}, 10.0, t));
}

// Whenever the test excludes a contact, the exact path x + v s + a s^2/2 (sampled finely) stays
// farther than r from the triangle for all s in [0, t]; and it never excludes a path that touches.
TEST(ReachBound, NeverExcludesATouchingPath) {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double r = 0.05, t = 0.1;
  int excluded = 0, touching = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const Vec3 x{0.5 + u(rng), 0.5 + u(rng), 0.3 * u(rng)};
    const Vec3 v{2.0 * u(rng), 2.0 * u(rng), 2.0 * u(rng)};
    const Vec3 a{20.0 * u(rng), 20.0 * u(rng), 20.0 * u(rng)};
    const TriangleGap g = gap_of(x, r);
    if (g.gap <= 0) continue;
    double min_gap = 1e300;
    for (int k = 0; k <= 2000; ++k) {
      const double s = t * k / 2000.0;
      const Vec3 p{x[0] + v[0] * s + 0.5 * a[0] * s * s, x[1] + v[1] * s + 0.5 * a[1] * s * s,
                   x[2] + v[2] * s + 0.5 * a[2] * s * s};
      min_gap = std::min(min_gap, gap_of(p, r).gap);
    }
    const bool ex = contact_excluded(g, v, std::sqrt(dot(a, a)), t);
    if (ex) ++excluded;
    if (min_gap <= 0) ++touching;
    if (ex) EXPECT_GT(min_gap, 0.0) << "trial " << trial;
  }
  EXPECT_GT(excluded, 500);  // the test is not vacuous
  EXPECT_GT(touching, 100);
}

TEST(ReachBound, Reach) {
  EXPECT_NEAR(free_flight_reach({3.0, 4.0, 0.0}, 100.0, 0.01), 0.05 + 0.005, 1e-15);
}
