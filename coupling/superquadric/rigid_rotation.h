// Rigid-body rotation step of a particle with principal moments I = (I1, I2, I3) (docs/physics.md,
// "Rigid-body rotation"): the orientation q (unit quaternion, body to space) and the space-frame
// angular momentum L under a torque T, as a kick-drift-kick splitting
//   L += T dt/2;   q <- free rotation of (q, L) over dt;   L += T' dt/2   (T' the new torque).
// The free rotation splits the rigid body's Hamiltonian H = sum_k L_k^2 / (2 I_k) (body-frame L)
// about the middle moment I_m (Dullweber, Leimkuhler & McLachlan, J. Chem. Phys. 107, 5840, 1997):
//   H = |L|^2 / (2 I_m) + sum_{k != m} (1/I_k - 1/I_m) L_k^2 / 2.
// The first term is a rotation about the fixed space-frame L at the rate |L| / I_m; it commutes
// with the rest (|L|^2 is a Casimir), so it is applied once. The other two are rotations about
// the body axes k at (1/I_k - 1/I_m) L_k, applied in the symmetric (Strang) order i(dt/2) j(dt)
// i(dt/2). Each sub-flow is the exact flow of its term, so the step is symplectic and
// time-reversible, second order in dt, and exact for a symmetric top (I_i = I_m or I_j = I_m: the
// axis term vanishes) and a sphere. Rotation angles enter through tan(angle/4) as a series to
// O(angle^7) and the rotations in the Cayley form (1 - t^2, 2 t) / (1 + t^2): exactly orthogonal, no
// trig or sqrt; an angle is thereby off by 17/315 (angle/4)^7, i.e. 1e-25 relative at the 1e-3
// rad a step of the study. The space-frame L is untouched by the free rotation (it is a constant
// of the torque-free motion), so it is conserved to the round-off of the kicks alone.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace erodem::superquadric {

struct RotationState {
  Eigen::Quaterniond orientation;  // unit, body to space
  Eigen::Vector3d angmom;          // space frame [kg m2/s]
};

// Torque-free motion over dt [s] of a body with principal moments inertia [kg m2] (all > 0),
// orientation q and space-frame angular momentum angmom: the new orientation (unit to round-off;
// angmom stays as it is).
Eigen::Quaterniond free_rotation(const Eigen::Vector3d& inertia, const Eigen::Quaterniond& q,
                                 const Eigen::Vector3d& angmom, double dt);

// One whole step under a torque [N m] held over it (space frame): L += T dt/2, free_rotation over
// dt, L += T dt/2. A time integrator with a new torque at the end of the step (velocity Verlet)
// calls free_rotation between its own half kicks instead.
RotationState rigid_rotation_step(const Eigen::Vector3d& inertia, const RotationState& state,
                                  const Eigen::Vector3d& torque, double dt);

// Space-frame angular velocity omega = R I^-1 R^T L [rad/s].
Eigen::Vector3d angular_velocity(const Eigen::Vector3d& inertia, const Eigen::Quaterniond& q,
                                 const Eigen::Vector3d& angmom);

} // namespace erodem::superquadric
