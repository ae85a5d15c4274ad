// The per-particle NO_SQUISH rotation step of fix multirate (see multirate_rotation.h).
#include "multirate_rotation.h"

#include "math_extra.h"
#include "math_extra_liggghts_nonspherical.h"

namespace erodem::plugins::multirate_rotation {

namespace {

namespace nonspherical = MathExtraLiggghtsNonspherical;

// The conjugate quaternion momentum of the angular momentum L (world frame) at orientation q,
// after a kick of `kick` x torque: LIGGGHTS' calc_conjqm of the body-frame L, plus the torque's
// quaternion form (MathExtra::quatvec) times 2 x kick/2.
void kicked_conjqm(double kick, const double* torque, double* quat, const double* rot,
                   const double* angmom, double* conjqm) {
  double l_body[3], t_body[3], t_quat[4];
  nonspherical::transpose_matvec(rot, angmom, l_body);
  nonspherical::calc_conjqm(quat, l_body, conjqm);
  nonspherical::transpose_matvec(rot, torque, t_body);
  MathExtra::quatvec(quat, t_body, t_quat);
  for (int k = 0; k < 4; ++k) conjqm[k] += kick * t_quat[k];
}

// Angular momentum and omega (world frame) back from the conjugate momentum at orientation q.
void from_conjqm(double* quat, const double* rot, double* conjqm, const double* inertia,
                 double* angmom, double* omega) {
  double l_body[3], w_body[3];
  MathExtra::invquatvec(quat, conjqm, l_body);
  for (int d = 0; d < 3; ++d) {
    l_body[d] *= 0.5;
    w_body[d] = l_body[d] / inertia[d];
  }
  nonspherical::matvec(rot, l_body, angmom);
  nonspherical::matvec(rot, w_body, omega);
}

}  // namespace

void first_half(double dt, double kick, const double* torque, const double* inertia, double* quat,
                double* angmom, double* omega) {
  double rot[9], conjqm[4], moments[3] = {inertia[0], inertia[1], inertia[2]};
  nonspherical::quat_to_mat(quat, rot);
  kicked_conjqm(kick, torque, quat, rot, angmom, conjqm);
  // Free rotation over dt by the symmetric splitting 3-2-1-2-3 of the body axes (LIGGGHTS' order).
  const double half = 0.5 * dt;
  nonspherical::no_squish_rotate(3, conjqm, quat, moments, half);
  nonspherical::no_squish_rotate(2, conjqm, quat, moments, half);
  nonspherical::no_squish_rotate(1, conjqm, quat, moments, dt);
  nonspherical::no_squish_rotate(2, conjqm, quat, moments, half);
  nonspherical::no_squish_rotate(3, conjqm, quat, moments, half);
  MathExtra::qnormalize(quat);
  nonspherical::quat_to_mat(quat, rot);
  from_conjqm(quat, rot, conjqm, inertia, angmom, omega);
}

void second_half(double kick, const double* torque, const double* inertia, const double* quat,
                 double* angmom, double* omega) {
  double rot[9], conjqm[4], q[4] = {quat[0], quat[1], quat[2], quat[3]};
  nonspherical::quat_to_mat(q, rot);
  kicked_conjqm(kick, torque, q, rot, angmom, conjqm);
  from_conjqm(q, rot, conjqm, inertia, angmom, omega);
}

}  // namespace erodem::plugins::multirate_rotation
