// The wall-function-consistent mean gas velocity in the wall cells (docs/physics.md "Near-wall
// gas"). The linear interpolant runs from the no-slip 0 at the wall points to the point values at
// the wall cell's top, and across the cell it dips far below the cell value (at the centre's
// height beside the centre it is ~0.7 of it): the sampled field carries 1.5-2.4 % less flow than
// the solve, nearly all of it in the wall cells. Here a point of a wall cell takes instead
//   U(x) = U_c u+(y+) / <u+> + (3 eta^2 - 2 eta) [U_lin(x_top) - U_c u+(h+) / <u+>],
// y+ = y u_tau / nu, u_tau = C_mu^(1/4) k_c^(1/2), U_c and k_c the cell's centre values, u+
// Spalding's law of the wall, <u+> its mean over the cell's height h, eta = y/h, and U_lin(x_top)
// the ordinary interpolant at x_top = x + (h - y) n, where the wall-normal line meets the cell's
// top. The first term is the law of the wall with the cell value as its mean over the cell (the
// finite-volume meaning of a cell value); the second has zero mean over the height, vanishes at
// the wall and makes U continuous with the next cell's interpolant at the top. So: no slip, the
// law of the wall's shape, and the flow through the wall cells is the solve's.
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
