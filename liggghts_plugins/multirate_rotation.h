// The rigid-body rotation step fix multirate gives a superquadric (docs/fix_multirate.md), per
// particle: the two halves of one velocity-Verlet step of length dt under a torque held over the
// step, as fix nve/superquadric's default scheme (`integration_scheme split`, the splitting
// rotation of coupling/superquadric/rigid_rotation.h) takes them in its initial_integrate and
// final_integrate.
//
// Both fixes call it per particle on LIGGGHTS' per-atom arrays (fix nve/superquadric for every atom
// of its group, fix multirate for one particle's long step or sub-step), so the two paths share
// one rotation step.
#pragma once

namespace erodem::plugins::multirate_rotation {

// First half at the start of a step of length dt [s]: the angular momentum (world frame) gets half
// of torque dt, the orientation rotates by the whole step, omega follows. quat is (w, x, y, z),
// body -> world; inertia the principal moments (body axes).
// kick = dt force->ftm2v (1 in SI units).
void first_half(double dt, double kick, const double* torque, const double* inertia, double* quat,
                double* angmom, double* omega);

// Second half at the end of the step: the other half of torque dt (the torque evaluated at the
// end-of-step state), omega follows; the orientation is not changed.
void second_half(double kick, const double* torque, const double* inertia, const double* quat,
                 double* angmom, double* omega);

}  // namespace erodem::plugins::multirate_rotation
