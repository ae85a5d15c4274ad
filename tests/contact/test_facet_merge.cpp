// Facet-edge merging (coupling/contact/facet_merge.h) on hand-computed geometry: the inside of a
// chordal n-gon (a pipe wall meshed with n facets whose corners lie on the circle of radius R), a
// genuine 90-degree corner, ties, and the choice of the contact whose history a merged contact
// continues.
#include <gtest/gtest.h>

#include <cmath>

#include "contact/facet_merge.h"
#include "physics/constants.h"

using namespace erodem::contact;
using erodem::physics::kPi;

namespace {

constexpr double kR = 20.5e-3;       // m, the default pipe (D = 41 mm)
constexpr int kFacets = 32;          // around the circumference: 11.25 deg between neighbours
constexpr double kAlpha = 2.0 * kPi / kFacets;
constexpr double kRadius = 75e-6;    // m, 150 um sand
const double kCos30 = merge_cosine(30.0);

// Facet k of the n-gon spans polar angles [k alpha, (k+1) alpha] (y-z plane); its plane lies at
// distance R cos(alpha/2) from the axis, its unit normal into the pipe points at -(mid-angle).
FacetContact facet_candidate(int k, double y, double z) {
  const double mid = (k + 0.5) * kAlpha;
  const Vec3 outward{0.0, std::cos(mid), std::sin(mid)};
  const double distance = kR * std::cos(0.5 * kAlpha) - (y * outward[1] + z * outward[2]);
  return {k, kRadius - distance, {0.0, -outward[1], -outward[2]}};
}

// Candidates of a sphere whose centre is at polar angle phi, depth `gap` inside the circle.
std::vector<FacetContact> valley_candidates(double phi, double gap) {
  const double rho = kR - gap;
  const double y = rho * std::cos(phi), z = rho * std::sin(phi);
  return {facet_candidate(kFacets - 1, y, z), facet_candidate(0, y, z), facet_candidate(1, y, z)};
}

} // namespace

TEST(FacetMerge, ValleyBetweenTwoFacetsIsOneContactTheDeepest) {
  // Centre 40 um inside the circle, 2 um (along the wall) past the corner at phi = 0, facet 0
  // nearer: within r tan(alpha/2) = 7.4 um of the edge, so facet -1 is touched as well.
  const auto c = valley_candidates(2e-6 / kR, 40e-6);
  ASSERT_GT(c[0].overlap, 0.0); // facet -1 is touched too
  ASSERT_GT(c[1].overlap, c[0].overlap);
  const auto resolved = resolved_contacts(c, kCos30);
  ASSERT_EQ(resolved.size(), 1u);
  EXPECT_EQ(c[resolved[0]].triangle, 0);
  // Without merging both touched facets are resolved (facet 1 does not reach the sphere).
  std::vector<FacetContact> touching;
  for (const auto& f : c)
    if (f.overlap > 0.0) touching.push_back(f);
  EXPECT_EQ(resolved_contacts(touching, merge_cosine(5.0)).size(), 2u);
}

TEST(FacetMerge, DeepestIsClosestToTheSmoothWallOverlap) {
  // Smooth overlap r - (R - rho); facet overlaps from the plane distances. Across one facet
  // (phi from the corner to the facet middle) the deepest is never further from the smooth value
  // than any other candidate (touching or not); at the corner both are r - gap cos(alpha/2) (hand calculation:
  // the facet planes through the corner are tilted by alpha/2 against the circle's tangent).
  const double gap = 40e-6, smooth = kRadius - gap;
  for (int i = 0; i <= 10; ++i) {
    const double phi = 0.05 * kAlpha * i;
    const auto c = valley_candidates(phi, gap);
    const auto resolved = resolved_contacts(c, kCos30);
    ASSERT_EQ(resolved.size(), 1u);
    const double deepest = c[resolved[0]].overlap;
    for (const auto& f : c)
      EXPECT_LE(std::abs(deepest - smooth), std::abs(f.overlap - smooth) + 1e-15) << phi;
    // the chordal facet lies inside the circle by at most the sagitta R (1 - cos(alpha/2))
    EXPECT_GE(deepest, smooth - 1e-15);
    EXPECT_LE(deepest - smooth, kR * (1.0 - std::cos(0.5 * kAlpha)) + 1e-15);
  }
  const auto corner = valley_candidates(0.0, gap);
  EXPECT_NEAR(corner[1].overlap, kRadius - gap * std::cos(0.5 * kAlpha), 1e-15);
  EXPECT_NEAR(corner[0].overlap, corner[1].overlap, 1e-15);
}

TEST(FacetMerge, ResolvedOverlapIsContinuousAcrossTheEdge) {
  // Just before and just after the corner (1e-9 of the wall's width apart) the merged overlap
  // max_i(overlap_i) is the same, while resolving every touched facet (no merging) doubles it.
  const double gap = 40e-6, eps = 1e-9 * kAlpha;
  double merged[2], all[2];
  for (int side = 0; side < 2; ++side) {
    const auto c = valley_candidates(side == 0 ? -eps : eps, gap);
    merged[side] = all[side] = 0.0;
    for (int k : resolved_contacts(c, kCos30)) merged[side] += std::max(0.0, c[k].overlap);
    for (const auto& f : c) all[side] += std::max(0.0, f.overlap);
  }
  EXPECT_NEAR(merged[0], merged[1], 1e-15);
  EXPECT_NEAR(merged[0], kRadius - gap * std::cos(0.5 * kAlpha), 1e-12);
  EXPECT_NEAR(all[0] / merged[0], 2.0, 1e-6);
}

TEST(FacetMerge, GenuineCornerStaysTwoContacts) {
  // Floor (normal +z) and wall (normal +x) of a 90-degree corner, sphere pressed into both.
  const std::vector<FacetContact> c = {{7, 2e-6, {0.0, 0.0, 1.0}}, {3, 1e-6, {1.0, 0.0, 0.0}}};
  const auto resolved = resolved_contacts(c, kCos30);
  ASSERT_EQ(resolved.size(), 2u);
  EXPECT_EQ(resolved[0], 0); // deepest first
  EXPECT_EQ(resolved[1], 1);
  // Even a 60-degree merge angle keeps a right angle apart.
  EXPECT_EQ(resolved_contacts(c, merge_cosine(60.0)).size(), 2u);
}

TEST(FacetMerge, AngleIsMeasuredToTheDeepestNotChained) {
  // Normals at 0, 20 and 40 degrees, overlaps decreasing: 20 merges into 0; 40 is 20 degrees
  // from its neighbour but 40 from the deepest, so it stays a contact of its own.
  auto dir = [](double deg) {
    const double a = deg * kPi / 180.0;
    return Vec3{std::sin(a), 0.0, std::cos(a)};
  };
  const std::vector<FacetContact> c = {{1, 3e-6, dir(0)}, {2, 2e-6, dir(20)}, {3, 1e-6, dir(40)}};
  std::vector<int> as;
  merge_facet_contacts(c, kCos30, as);
  EXPECT_EQ(as, (std::vector<int>{0, 0, 2}));
}

TEST(FacetMerge, TiesGoToTheLowerTriangleIdWhateverTheOrder) {
  const Vec3 n0{0.0, -std::sin(0.5 * kAlpha), std::cos(0.5 * kAlpha)};
  const Vec3 n1{0.0, std::sin(0.5 * kAlpha), std::cos(0.5 * kAlpha)};
  const std::vector<FacetContact> a = {{12, 5e-6, n0}, {9, 5e-6, n1}};
  const std::vector<FacetContact> b = {{9, 5e-6, n1}, {12, 5e-6, n0}};
  EXPECT_EQ(a[resolved_contacts(a, kCos30)[0]].triangle, 9);
  EXPECT_EQ(b[resolved_contacts(b, kCos30)[0]].triangle, 9);
}

TEST(FacetMerge, OffResolvesEveryCandidate) {
  const auto c = valley_candidates(0.1 * kAlpha, 40e-6);
  // cos > 1: no two normals are "within" the angle, not even equal ones
  EXPECT_EQ(resolved_contacts(c, 2.0).size(), c.size());
  EXPECT_TRUE(resolved_contacts({}, kCos30).empty());
}

TEST(FacetMerge, ContinuedContactIsTheClosestPreviousNormalWithinTheAngle) {
  const Vec3 z{0.0, 0.0, 1.0};
  const double t = 0.5 * kAlpha;
  const std::vector<Vec3> prev = {{1.0, 0.0, 0.0},                       // 90 deg: other wall
                                  {0.0, std::sin(2 * t), std::cos(2 * t)}, // 11.25 deg
                                  {0.0, -std::sin(t), std::cos(t)}};     // 5.6 deg
  EXPECT_EQ(continued_contact(z, prev, {true, true, true}, kCos30), 2);
  EXPECT_EQ(continued_contact(z, prev, {true, true, false}, kCos30), 1); // 2 taken already
  EXPECT_EQ(continued_contact(z, prev, {true, false, false}, kCos30), -1);
  EXPECT_EQ(continued_contact(z, {}, {}, kCos30), -1);
}
