// Rotational kinetic energy of a rigid body from its angular momentum (the state fix
// nve/superquadric integrates): in the principal body frame the inertia tensor is diagonal, so
//   E = 1/2 omega . I omega = 1/2 sum_k (L_body,k)^2 / I_k,   L_body = R^T L
// with R the body-to-space rotation (Goldstein, Classical Mechanics, 3rd ed., eqs. 5.15 and 5.43).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace erodem::superquadric {

// body_to_space: unit quaternion (w, x, y, z); principal_inertia [kg m2]; angmom_space [kg m2/s].
// Returns [J].
inline double rotational_energy(const Eigen::Quaterniond& body_to_space,
                                const Eigen::Vector3d& principal_inertia,
                                const Eigen::Vector3d& angmom_space) {
  const Eigen::Vector3d l_body = body_to_space.normalized().conjugate() * angmom_space;
  return 0.5 * l_body.cwiseProduct(l_body).cwiseQuotient(principal_inertia).sum();
}

} // namespace erodem::superquadric
