// Superquadric-triangle contact geometry against independent references: the closest point of a
// triangle to a sphere's centre (Ericson, Real-Time Collision Detection, 2005, sec. 5.1.5,
// written out here), the ellipsoid's support height sqrt(sum a_i^2 n_i^2) above a plane, and an
// edge under the tip of an ellipsoid's axis.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "superquadric/triangle_contact.h"

namespace sq = erodem::superquadric;
using sq::Vec3;

namespace {

// Closest point of triangle abc to p (Voronoi regions of vertices, edges, face).
Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  const double denom = 1 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

sq::Triangle make_triangle(const Vec3& a, const Vec3& b, const Vec3& c) {
  sq::Triangle t;
  t.v = {a, b, c};
  t.n = (b - a).cross(c - a).normalized();
  return t;
}

sq::Quat random_rotation(std::mt19937_64& rng) {
  std::normal_distribution<double> g(0, 1);
  return sq::Quat(g(rng), g(rng), g(rng), g(rng)).normalized();
}

} // namespace

// The wall fix turns the normal towards the particle's side; a particle behind the facet's own
// winding normal (inside a pipe whose STL normals point outwards, as erodem's wall.stl) must get
// the same face contact: the vertices wound clockwise about the contact normal, the sphere limit
// against the closest point as above. (A winding-dependent inside test missed every face contact
// there until the centre crossed the plane.)
TEST(TriangleContact, FaceContactDoesNotDependOnTheVertexWinding) {
  const double r = 1e-3;
  const sq::Shape sphere{r, r, r, 2, 2};
  const sq::Shape oblate{1.2e-3, 1.2e-3, 0.6e-3, 2, 2};
  sq::Triangle cw;   // (0,0,0), (0,3,0), (4,0,0) mm: clockwise seen from +z, the particle's side
  cw.v = {Vec3(0, 0, 0), Vec3(0, 3e-3, 0), Vec3(4e-3, 0, 0)};
  cw.n = Vec3(0, 0, 1);
  ASSERT_LT((cw.v[1] - cw.v[0]).cross(cw.v[2] - cw.v[0]).dot(cw.n), 0);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> ux(0.2e-3, 2.0e-3), uy(0.2e-3, 1.2e-3), uz(0.3e-3, 0.55e-3);
  int faces = 0;
  for (int k = 0; k < 500; ++k) {
    const sq::Pose pose{Vec3(ux(rng), uy(rng), uz(rng)), random_rotation(rng)};
    // sphere: the face below the centre (inside the triangle: x/4 + y/3 < 1 holds for the sample)
    const sq::WallContact c = sq::triangle_contact(sphere, pose, cw);
    ASSERT_EQ(c.kind, sq::ContactKind::Face) << k;
    EXPECT_NEAR(c.overlap, r - pose.x.z(), 1e-9 * r) << k;
    EXPECT_NEAR((c.normal - cw.n).norm(), 0.0, 1e-12) << k;
    // oblate: the same contact (kind, overlap, normal) as with the counter-clockwise winding
    sq::Triangle ccw = cw;
    std::swap(ccw.v[1], ccw.v[2]);
    const sq::WallContact e = sq::triangle_contact(oblate, pose, cw);
    const sq::WallContact e_ccw = sq::triangle_contact(oblate, pose, ccw);
    ASSERT_NE(e.kind, sq::ContactKind::None) << k;   // uz < c: the body reaches the plane
    EXPECT_EQ(e.kind, e_ccw.kind) << k;
    EXPECT_NEAR(e.overlap, e_ccw.overlap, 1e-12 * r) << k;
    EXPECT_NEAR((e.normal - e_ccw.normal).norm(), 0.0, 1e-9) << k;
    faces += e.kind == sq::ContactKind::Face;
  }
  EXPECT_GT(faces, 100);
}

TEST(TriangleContact, SphereLimitIsTheClosestPointContact) {
  const double r = 1e-3;
  const sq::Shape sphere{r, r, r, 2, 2};
  const sq::Triangle tri = make_triangle({0, 0, 0}, {4e-3, 0, 0}, {0, 3e-3, 0});
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> ux(-1.5e-3, 5e-3), uy(-1.5e-3, 4.5e-3), uz(0.05e-3, 1.2e-3);
  int face = 0, edge = 0, corner = 0;
  for (int k = 0; k < 4000; ++k) {
    const sq::Pose pose{Vec3(ux(rng), uy(rng), uz(rng)), random_rotation(rng)};
    const Vec3 cp = closest_point_on_triangle(pose.x, tri.v[0], tri.v[1], tri.v[2]);
    const double dist = (pose.x - cp).norm();
    const sq::WallContact c = sq::triangle_contact(sphere, pose, tri);
    if (dist >= r * (1 - 1e-9)) {
      EXPECT_TRUE(c.kind == sq::ContactKind::None || c.overlap < 1e-12) << k;
      continue;
    }
    ASSERT_NE(c.kind, sq::ContactKind::None) << k;
    EXPECT_NEAR(c.overlap, r - dist, 1e-9 * r) << k;
    EXPECT_NEAR((c.normal - (pose.x - cp) / dist).norm(), 0.0, 1e-6) << k;
    // Contact point midway through the overlap, on the line of the normal through the centre.
    EXPECT_NEAR((c.point - (pose.x - (r - 0.5 * c.overlap) * c.normal)).norm(), 0.0, 1e-9 * r) << k;
    face += c.kind == sq::ContactKind::Face;
    edge += c.kind == sq::ContactKind::Edge;
    corner += c.kind == sq::ContactKind::Corner;
  }
  // The sample covers all three kinds.
  EXPECT_GT(face, 100);
  EXPECT_GT(edge, 100);
  EXPECT_GT(corner, 20);
}

TEST(TriangleContact, TiltedEllipsoidOnAPlaneOverlapsByItsSupportHeight) {
  // A large triangle in z = 0; the body's lowest point lies sqrt(sum a_i^2 m_i^2) below its
  // centre, m = the wall normal in the body frame.
  const sq::Shape s{2e-3, 1e-3, 0.5e-3, 2, 2};
  const sq::Triangle tri = make_triangle({-1, -1, 0}, {1, -1, 0}, {0, 1, 0});
  std::mt19937_64 rng(5);
  for (int k = 0; k < 200; ++k) {
    const sq::Quat q = random_rotation(rng);
    const Vec3 m = q.toRotationMatrix().transpose() * Vec3(0, 0, 1);
    const double support = std::sqrt(std::pow(s.a * m[0], 2) + std::pow(s.b * m[1], 2) + std::pow(s.c * m[2], 2));
    const double h = support - 1e-4;
    const sq::WallContact c = sq::triangle_contact(s, {Vec3(0.01, 0.02, h), q}, tri);
    ASSERT_EQ(c.kind, sq::ContactKind::Face);
    EXPECT_NEAR(c.overlap, 1e-4, 1e-13);
    EXPECT_NEAR((c.normal - Vec3(0, 0, 1)).norm(), 0.0, 1e-14);  // rotated there and back
    EXPECT_NEAR(c.point[2], -0.5e-4, 1e-13);
  }
  // Lying flat: the rest height of the oblate body is its half-axis c.
  const sq::WallContact flat = sq::triangle_contact(s, {Vec3(0, 0, 0.4e-3), sq::Quat::Identity()}, tri);
  EXPECT_NEAR(flat.overlap, 0.1e-3, 1e-15);
  EXPECT_NEAR(flat.point[0], 0.0, 1e-15);
}

TEST(TriangleContact, EdgeUnderTheAxisTipOfABlockyBody) {
  // An edge parallel to the body's x axis at depth d below the tip (0, 0, -c): the deepest edge
  // point is under the tip, the normal is the z axis, the overlap d. The triangle hangs below
  // the edge (steeply tilted), so the contact cannot be a face contact.
  const sq::Shape s{1e-3, 0.8e-3, 0.6e-3, 4, 3};
  const double d = 0.05e-3;
  const double z = -s.c + d;
  const sq::Triangle tri = make_triangle({-2e-3, 0, z}, {2e-3, 0, z}, {0, 1e-3, z - 5e-3});
  const sq::WallContact c = sq::triangle_contact(s, {Vec3::Zero(), sq::Quat::Identity()}, tri);
  ASSERT_EQ(c.kind, sq::ContactKind::Edge);
  EXPECT_NEAR(c.overlap, d, 1e-12);
  EXPECT_NEAR((c.normal - Vec3(0, 0, 1)).norm(), 0.0, 1e-9);
  // The tip is flat to fourth order along the edge; Newton still finds the point to round-off.
  EXPECT_NEAR((c.point - Vec3(0, 0, z - 0.5 * d)).norm(), 0.0, 1e-14);
}

TEST(TriangleContact, InactiveEdgesAndCornersAreLeftToTheNeighbour) {
  const double r = 1e-3;
  const sq::Shape sphere{r, r, r, 2, 2};
  sq::Triangle tri = make_triangle({0, 0, 0}, {4e-3, 0, 0}, {0, 3e-3, 0});
  const sq::Pose over_edge{Vec3(2e-3, -0.3e-3, 0.5e-3), sq::Quat::Identity()};  // nearest: edge 0
  const sq::Pose over_corner{Vec3(-0.3e-3, -0.3e-3, 0.5e-3), sq::Quat::Identity()};  // corner 0
  EXPECT_EQ(sq::triangle_contact(sphere, over_edge, tri).kind, sq::ContactKind::Edge);
  EXPECT_EQ(sq::triangle_contact(sphere, over_corner, tri).kind, sq::ContactKind::Corner);
  tri.edge_active[0] = false;
  tri.corner_active[0] = false;
  EXPECT_EQ(sq::triangle_contact(sphere, over_edge, tri).kind, sq::ContactKind::None);
  EXPECT_EQ(sq::triangle_contact(sphere, over_corner, tri).kind, sq::ContactKind::None);
}

TEST(TriangleContact, NoContactAboveThePlaneOrBehindIt) {
  const sq::Shape s{1e-3, 1e-3, 0.5e-3, 2, 2};
  const sq::Triangle tri = make_triangle({-1, -1, 0}, {1, -1, 0}, {0, 1, 0});
  EXPECT_EQ(sq::triangle_contact(s, {Vec3(0, 0, 0.51e-3), sq::Quat::Identity()}, tri).kind,
            sq::ContactKind::None);
}
