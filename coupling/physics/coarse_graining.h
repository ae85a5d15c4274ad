// Coarse graining (docs/model.md eqs. 30-34): one coarse particle of diameter d stands for alpha^3
// original particles of diameter d/alpha moving with the same velocities.
//
// The rule applied to every fluid force in this library: evaluate the correlation for one
// original particle (diameter d/alpha, same slip, same rotation, same gas) and multiply by
// alpha^3, so the coarse particle has the originals' acceleration. This is what the paper's
// corrected eqs. 31-34 express for drag and Saffman lift (see docs/physics.md for where the printed
// forms differ). The fluid torque is scaled by alpha^5 instead, because the coarse particle's
// moment of inertia is alpha^5 times an original's: that keeps the originals' spin relaxation rate.
#pragma once

#include <cmath>

namespace erodem::physics {

// Diameter of the original particles a coarse particle of diameter d represents.
inline double cg_original_diameter(double d, double alpha) {
  return d / alpha;
}

// Factor from one original particle's fluid force to the coarse particle's (mass ratio).
inline double cg_force_scale(double alpha) {
  return alpha * alpha * alpha;
}

// Factor from one original particle's fluid torque to the coarse particle's (inertia ratio).
inline double cg_torque_scale(double alpha) {
  return alpha * alpha * alpha * alpha * alpha;
}

// Eq. 30 (text): sliding friction corrected so the coarse system dissipates at the original rate.
inline double cg_friction_coefficient(double f_s, double alpha) {
  return f_s / std::sqrt(alpha);
}

} // namespace erodem::physics
