// Superquadric-triangle contact geometry: see triangle_contact.h.
#include "superquadric/triangle_contact.h"

#include <algorithm>
#include <cmath>

namespace erodem::superquadric {
namespace {

// The body's gauge: (F + 1)^(1/n1) is 1 on the surface, < 1 inside, and convex along any line
// (it is a norm whose unit ball is the body), so its minimum on a segment is found by
// golden-section search.
double gauge(const Shape& s, const Vec3& x) { return std::pow(inside_outside(s, x) + 1, 1 / s.n1); }

// Minimum of the gauge on the segment a + t (b - a), t in [0, 1]: returns t.
double deepest_on_segment(const Shape& s, const Vec3& a, const Vec3& b) {
  constexpr double kInvPhi = 0.6180339887498949;  // (sqrt 5 - 1) / 2
  double lo = 0, hi = 1;
  double t1 = hi - kInvPhi * (hi - lo), t2 = lo + kInvPhi * (hi - lo);
  double g1 = gauge(s, a + t1 * (b - a)), g2 = gauge(s, a + t2 * (b - a));
  for (int it = 0; it < 80 && hi - lo > 1e-14; ++it) {
    if (g1 <= g2) {
      hi = t2, t2 = t1, g2 = g1;
      t1 = hi - kInvPhi * (hi - lo);
      g1 = gauge(s, a + t1 * (b - a));
    } else {
      lo = t1, t1 = t2, g1 = g2;
      t2 = lo + kInvPhi * (hi - lo);
      g2 = gauge(s, a + t2 * (b - a));
    }
  }
  double t = 0.5 * (lo + hi);
  // Golden section leaves t at ~sqrt(eps) of a quadratic minimum and ~eps^(1/4) of the quartic
  // one at a blocky body's flat tip; Newton on dF/dt = 0 with the Hessian brings the point to
  // ~1e-12 of the edge (linearly, by (n-1)/n a step, at an n-th order minimum), which the lever
  // arm of the contact force needs.
  const Vec3 e = b - a;
  for (int it = 0; it < 100 && t > 0 && t < 1; ++it) {
    const Vec3 x = a + t * e;
    const double d1 = gradient(s, x).dot(e), d2 = e.dot(hessian(s, x) * e);
    if (!(d2 > 0)) break;
    const double next = std::clamp(t - d1 / d2, 0.0, 1.0);
    const double step = std::abs(next - t);
    t = next;
    if (step < 1e-13) break;
  }
  // The ends are candidates too (the minimum of a convex function on [0, 1] may sit on one).
  const double g0 = gauge(s, a), gt = gauge(s, a + t * (b - a)), g1e = gauge(s, b);
  if (g0 <= gt && g0 <= g1e) return 0;
  if (g1e <= gt) return 1;
  return t;
}

// Distance along the unit outward direction n from the interior point x to the surface
// (bisection on F, which changes sign exactly once along a ray leaving a convex body).
double distance_to_surface(const Shape& s, const Vec3& x, const Vec3& n, double reach) {
  double lo = 0, hi = reach;
  for (int it = 0; it < 200 && hi - lo > 1e-15 * reach; ++it) {
    const double mid = 0.5 * (lo + hi);
    (inside_outside(s, x + mid * n) < 0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// Is the point p (in the triangle's plane) inside the triangle v? Tested against the normal of the
// vertices' own winding, not the contact normal: the wall fix turns that towards the particle, so
// a particle behind the mesh's facet normal (inside a pipe whose STL normals point out of it) sees
// the vertices clockwise, and every inside point would fail a test against it.
bool inside_triangle(const std::array<Vec3, 3>& v, const Vec3& p) {
  const Vec3 w = (v[1] - v[0]).cross(v[2] - v[0]);
  for (int i = 0; i < 3; ++i) {
    const Vec3& a = v[i];
    const Vec3& b = v[(i + 1) % 3];
    if ((b - a).cross(p - a).dot(w) < 0) return false;
  }
  return true;
}

// Edge or corner contact at the body-frame point x (inside the body): normal = outward normal of
// the body there, perpendicular to the edge direction u (zero vector for a corner).
WallContact point_contact(const Shape& s, const Vec3& x, const Vec3& u, double reach, ContactKind kind) {
  WallContact c;
  Vec3 g = gradient(s, x);
  if (u.squaredNorm() > 0) g -= g.dot(u) * u;
  if (!(g.norm() > 0)) return c;  // the centre itself: no defined direction (cannot happen for a wall point)
  const Vec3 n = g.normalized();
  c.kind = kind;
  c.overlap = distance_to_surface(s, x, n, reach);
  c.normal = -n;                              // body frame for now
  c.point = x + 0.5 * c.overlap * n;
  return c;
}

} // namespace

WallContact triangle_contact(const Shape& s, const Pose& pose, const Triangle& tri) {
  const Mat3 R = pose.q.normalized().toRotationMatrix();
  std::array<Vec3, 3> v;
  for (int i = 0; i < 3; ++i) v[i] = R.transpose() * (tri.v[i] - pose.x);
  const Vec3 n = R.transpose() * tri.n;

  WallContact best;
  // Face: the deepest point below the plane, and the plane's point deepest in the body's gauge
  // (the radial image of the deepest point on the plane, always inside the cross-section).
  const Vec3 p = support_point(s, -n);
  const double plane_level = v[0].dot(n);  // < 0: the centre is on the normal's side
  const double depth = plane_level - p.dot(n);
  if (!(depth > 0)) return best;
  // Any chord of the body is shorter than its bounding box's diagonal: a bracket for the
  // bisection that costs nothing (bounding_radius scans the surface, far too slow per contact).
  const double reach = 2 * std::sqrt(s.a * s.a + s.b * s.b + s.c * s.c);
  const Vec3 q = p * (plane_level / p.dot(n));
  if (plane_level < 0 && inside_triangle(v, q)) {
    best.kind = ContactKind::Face;
    best.overlap = depth;
    best.normal = n;
    best.point = p + 0.5 * depth * n;
  } else {
    for (int i = 0; i < 3; ++i) {
      const Vec3& a = v[i];
      const Vec3& b = v[(i + 1) % 3];
      const double t = deepest_on_segment(s, a, b);
      const Vec3 x = a + t * (b - a);
      if (!(inside_outside(s, x) < 0)) continue;
      WallContact c;
      if (t > 0 && t < 1) {
        if (!tri.edge_active[i]) continue;
        c = point_contact(s, x, (b - a).normalized(), reach, ContactKind::Edge);
      } else {
        const int corner = t == 0 ? i : (i + 1) % 3;
        if (!tri.corner_active[corner]) continue;
        c = point_contact(s, x, Vec3::Zero(), reach, ContactKind::Corner);
      }
      if (c.kind != ContactKind::None && c.overlap > best.overlap) best = c;
    }
  }
  if (best.kind == ContactKind::None) return best;
  best.normal = R * best.normal;
  best.point = pose.x + R * best.point;
  return best;
}

} // namespace erodem::superquadric
