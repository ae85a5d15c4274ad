// The multirate stepper's test "can a wall contact begin within the long step?" (docs/multirate.md,
// "How the step is chosen"), as plain functions on one particle and one triangle.
//
// Over a step t in [0, T] the particle follows p(t) = x + v t + a t^2/2 (the free-flight forces are
// held over the step). For a convex set C (a triangle, a plane) the distance d_C is convex and
// 1-Lipschitz, so
//   d_C(p(t)) >= d_C(x + v t) - |a| t^2/2 >= d_C(x) - max(0, -v.n) t - |a| t^2/2,
// with n the unit vector from C's closest point to x (the gradient of d_C). The bound decreases with
// t, so if it stays above the contact distance at t = T no contact with C can begin in the step.
// For a triangle both the triangle itself and its plane (d_plane <= d_triangle) give such a bound;
// the larger one is used: the plane's is tight for a particle sliding along a facet, the
// triangle's for one flying past a facet's edge.
#pragma once

#include "physics/vec3.h"

namespace erodem::contact {

using physics::Vec3;

// Lower bound on the gap (distance - contact distance) after time t, from gap0 now, the unit
// normal n pointing from the set to the particle, velocity v and |acceleration| <= a_abs.
double gap_lower_bound(double gap0, const Vec3& n, const Vec3& v, double a_abs, double t);

// One triangle as seen from the particle: the gap to the triangle and to its plane, each with
// its normal towards the particle.
struct TriangleGap {
  double gap;        // |x - closest point| - contact distance [m]
  Vec3 n;            // (x - closest point) / |x - closest point|
  double plane_gap;  // |signed distance to the plane| - contact distance [m]
  Vec3 plane_n;      // the plane's unit normal on the particle's side
};

// True if no contact with the triangle can begin within t (both bounds above use the same v, a).
bool contact_excluded(const TriangleGap& tri, const Vec3& v, double a_abs, double t);

// Upper bound on the distance the particle moves in t (for the neighbour-list reach).
double free_flight_reach(const Vec3& v, double a_abs, double t);

} // namespace erodem::contact
