// Contact geometry of two superquadric particles: overlap, contact normal and contact point.
//
// The overlap is the penetration depth of the two convex bodies, the shortest translation that
// separates them: delta = min over unit n of f(n), f(n) = h_A(n) + h_B(-n), with h the support
// function of each body in the world frame (h_X(m) = max over X of m . x). f(n) < 0 for some n
// proves the bodies apart (n is a separating axis); otherwise the minimiser is the contact normal
// (from A towards B) and the support points s_A(n), s_B(-n) are the two deepest points, the contact
// point lying midway between them. For spheres this is r_A + r_B - |d| along the line of centres.
// The gradient of f on the unit sphere is the tangential part of s_A(n) - s_B(-n), in closed form
// through support_point; f is minimised by BFGS in the tangent plane, warm-started from the
// previous step's normal (the contact history), from the line of centres otherwise.
#pragma once

#include "superquadric/triangle_contact.h"

namespace erodem::superquadric {

struct PairContact {
  bool touching = false;
  double overlap = 0;          // [m]
  Vec3 normal = Vec3::Zero();  // unit, from A towards B (the force on B acts along +normal)
  Vec3 point = Vec3::Zero();   // contact point [m]: midway between the two deepest points
  int iterations = 0;          // of the minimisation (for diagnostics and tests)
};

// warm_normal: the previous step's normal of this pair (zero vector: none).
PairContact pair_contact(const Shape& a, const Pose& pa, const Shape& b, const Pose& pb,
                         const Vec3& warm_normal = Vec3::Zero());

} // namespace erodem::superquadric
