// The per-particle rotation step of fix nve/superquadric's `integration_scheme split` and of fix
// multirate (see multirate_rotation.h), through the plain functions of
// coupling/superquadric/rigid_rotation.h: one implementation, so a fixed run at dt_c and the
// sub-steps take the same rotation.
#include "multirate_rotation.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "superquadric/rigid_rotation.h"

namespace erodem::plugins::multirate_rotation {

void first_half(double dt, double kick, const double* torque, const double* inertia, double* quat,
                double* angmom, double* omega) {
  for (int k = 0; k < 3; ++k) angmom[k] += 0.5 * kick * torque[k];
  const Eigen::Map<const Eigen::Vector3d> moments(inertia);
  const Eigen::Map<const Eigen::Vector3d> l(angmom);
  Eigen::Vector3d w;  // from the step's own body-frame L (no second rotation into the body)
  const Eigen::Quaterniond q = superquadric::free_rotation(
      moments, Eigen::Quaterniond(quat[0], quat[1], quat[2], quat[3]), l, dt, &w);
  quat[0] = q.w();
  quat[1] = q.x();
  quat[2] = q.y();
  quat[3] = q.z();
  for (int k = 0; k < 3; ++k) omega[k] = w[k];
}

void second_half(double kick, const double* torque, const double* inertia, const double* quat,
                 double* angmom, double* omega) {
  for (int k = 0; k < 3; ++k) angmom[k] += 0.5 * kick * torque[k];
  const Eigen::Quaterniond q(quat[0], quat[1], quat[2], quat[3]);
  const Eigen::Map<const Eigen::Vector3d> moments(inertia);
  const Eigen::Map<const Eigen::Vector3d> l(angmom);
  Eigen::Map<Eigen::Vector3d> w(omega);
  w = superquadric::angular_velocity(moments, q, l);
}

}  // namespace erodem::plugins::multirate_rotation
