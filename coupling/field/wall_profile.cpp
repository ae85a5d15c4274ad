// Spalding's wall profile in the wall cells (wall_profile.h).
#include "wall_profile.h"

#include <cmath>

#include "physics/near_wall.h"
#include "physics/vec3.h"

namespace erodem::field {

Location sample_wall_profile(const FrozenField& field, const Vec3& x, Hint& hint, double nu,
                             GasSample& out, WallPoint* wall, bool* in_wall_cell) {
  namespace ph = erodem::physics;
  if (in_wall_cell) *in_wall_cell = false;
  const Location loc = field.sample(x, hint, out);
  if (loc == Location::Outside) return loc;
  WallPoint w;
  if (!field.wall_point(hint, x, w)) return loc;
  if (in_wall_cell) *in_wall_cell = true;
  if (wall) *wall = w;
  const double u_tau = ph::friction_velocity_from_k(w.k_centre);
  if (!(u_tau > 0.0) || !(nu > 0.0) || !(w.height > 0.0)) return loc;
  const double top_plus = w.height * u_tau / nu;
  const double mean = ph::spalding_mean_u_plus(top_plus);
  if (!(mean > 0.0)) return loc;
  const double scale = 1.0 / mean;
  // The interpolant where the wall-normal line through x meets the cell's top (the next cell's
  // side of it): the profile is blended to it with the zero-mean 3 eta^2 - 2 eta.
  Hint h = hint;
  GasSample top;
  const Vec3 x_top = ph::operator+(x, ph::operator*(w.height - w.y, w.normal));
  Vec3 step{0, 0, 0};
  if (field.sample(x_top, h, top) == Location::Inside)
    step = ph::operator-(top.U, ph::operator*(ph::spalding_u_plus(top_plus) * scale, w.u_centre));
  const double eta = std::fmin(w.y / w.height, 1.0);
  out.U = ph::operator+(ph::operator*(ph::spalding_u_plus(w.y * u_tau / nu) * scale, w.u_centre),
                        ph::operator*(eta * (3.0 * eta - 2.0), step));
  return loc;
}

}  // namespace erodem::field
