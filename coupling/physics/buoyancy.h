// Buoyancy of a particle in a gas at rest in the gravity field (docs/model.md eq. 24), and the sphere
// volume it uses. SI: gravity [m/s2], diameter [m], density [kg/m3]; force [N].
#pragma once

#include "physics/coarse_graining.h"
#include "physics/constants.h"
#include "physics/vec3.h"

namespace erodem::physics {

// Volume of a sphere of diameter d: pi d^3 / 6.
inline double sphere_volume(double d) {
  return kPi * d * d * d / 6.0;
}

// Eq. 24 (Archimedes): F_b = -V_p rho_f g. Coarse graining leaves it as it is: alpha^3 originals
// of volume V/alpha^3 displace the coarse particle's own volume.
inline Vec3 buoyancy_force(const Vec3& gravity, double d, double rho_f, double alpha = 1.0) {
  const double v_o = sphere_volume(cg_original_diameter(d, alpha));
  return (-cg_force_scale(alpha) * v_o * rho_f) * gravity;
}

} // namespace erodem::physics
