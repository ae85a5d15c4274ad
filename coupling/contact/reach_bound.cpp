// The multirate stepper's no-contact test (see reach_bound.h).
#include "contact/reach_bound.h"

#include <algorithm>

namespace erodem::contact {

double gap_lower_bound(double gap0, const Vec3& n, const Vec3& v, double a_abs, double t) {
  const double v_approach = std::max(0.0, -physics::dot(v, n));
  return gap0 - v_approach * t - 0.5 * a_abs * t * t;
}

bool contact_excluded(const TriangleGap& tri, const Vec3& v, double a_abs, double t) {
  const double bound = std::max(gap_lower_bound(tri.gap, tri.n, v, a_abs, t),
                                gap_lower_bound(tri.plane_gap, tri.plane_n, v, a_abs, t));
  return bound > 0.0;
}

double free_flight_reach(const Vec3& v, double a_abs, double t) {
  return physics::norm(v) * t + 0.5 * a_abs * t * t;
}

} // namespace erodem::contact
