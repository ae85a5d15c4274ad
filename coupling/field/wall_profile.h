// The wall-function-consistent mean gas velocity in the wall cells (docs/physics.md "Near-wall
// gas"): the linear interpolant runs from the no-slip 0 at the wall points to the cell-centre
// value across a cell whose centre sits in the log layer (y+ ~ 30), which a log profile is not;
// the sampled field then carries 1.5-2.4 % less flow than the solve. Below the cell centre's height
// this replaces it by Spalding's law of the wall scaled to the field there:
//   U(x) = U_lin(x + (y_c - y) n) u+(y+) / u+(y_c+),   y+ = y u_tau / nu,
// u_tau = C_mu^(1/4) k_c^(1/2) of the wall cell's centre (as the wall functions of the solve),
// U_lin the ordinary interpolant at the point y_c above the same wall point (continuous at
// y = y_c, no slip at y = 0, the lateral variation of the interpolant kept).
#pragma once

#include "frozen_field.h"

namespace erodem::field {

// sample() followed by the wall-profile correction of U (k, epsilon, vorticity unchanged).
// `nu` [m2/s] the gas kinematic viscosity. `wall` (optional) receives the wall point when x is in
// a wall cell; returns whether it was (`in_wall_cell`).
Location sample_wall_profile(const FrozenField& field, const Vec3& x, Hint& hint, double nu,
                             GasSample& out, WallPoint* wall = nullptr,
                             bool* in_wall_cell = nullptr);

}  // namespace erodem::field
