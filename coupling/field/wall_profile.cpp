// Spalding's wall profile in the wall cells (wall_profile.h).
#include "wall_profile.h"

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
  const double mean = ph::spalding_mean_u_plus(w.height * u_tau / nu);
  if (!(mean > 0.0)) return loc;
  out.U = ph::operator*(ph::spalding_u_plus(w.y * u_tau / nu) / mean, w.u_centre);
  return loc;
}

}  // namespace erodem::field
