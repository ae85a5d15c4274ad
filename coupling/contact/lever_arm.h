// The lever arm of a non-spherical contact, handed to LIGGGHTS' sphere contact models
// (docs/physics.md, "Lever arm of superquadric contacts").
//
// LIGGGHTS' models (surface default, hooke/hertz, tangential history, rolling friction) are written
// for a sphere: they place the contact point at -cr n from the centre (n the unit normal from the
// partner to the particle, cr = radius - overlap/2), take the normal relative velocity as v . n and
// the tangential one as vtr = v_t - cr (omega x n), and give the tangential force the torque
// -cr n x Ft and the normal force none. For a superquadric the contact point is at r_c (centre ->
// contact point), which is not along n. Two corrections make the sphere formulas exact there:
//
// - feed the models the effective velocity  v' = v + omega x r_c + cr (omega x n):  then their
//   v' . n = (v + omega x r_c) . n and their (v')_t - cr (omega x n) = (v + omega x r_c)_t, i.e. the
//   normal and tangential velocities of the true contact point (omega x n is tangential);
// - add  (r_c + cr n) x dF  to the torque the model gave for the contact force dF: with the model's
//   -cr n x dF_t this is r_c x dF_t + (r_c + cr n) x dF_n = r_c x dF, because n x dF_n = 0.
//
// For a sphere r_c = -cr n and both corrections vanish exactly. For the partner j of a pair contact,
// pass -n (its normal points from i to j) and the force on j.
// Plain functions on erodem's Vec3; no LIGGGHTS.
#pragma once

#include "physics/vec3.h"

namespace erodem::contact {

using physics::Vec3;

// v + omega x r_c + cr (omega x n): the velocity whose sphere-model normal and tangential parts are
// those of the true contact point. v [m/s], omega [1/s], r_c centre -> contact point [m], n unit
// normal from the partner to the particle, cr the sphere model's contact radius [m].
inline Vec3 effective_velocity(const Vec3& v, const Vec3& omega, const Vec3& r_c, const Vec3& n,
                               double cr) {
  const Vec3 w_rc = physics::cross(omega, r_c);
  const Vec3 w_n = physics::cross(omega, n);
  return {v[0] + w_rc[0] + cr * w_n[0], v[1] + w_rc[1] + cr * w_n[1],
          v[2] + w_rc[2] + cr * w_n[2]};
}

// (r_c + cr n) x dF [N m]: what to add to the sphere model's torque so that the contact force dF
// [N] (normal + tangential, on this particle) acts at the true contact point r_c.
inline Vec3 lever_correction_torque(const Vec3& r_c, const Vec3& n, double cr, const Vec3& dF) {
  const Vec3 lever{r_c[0] + cr * n[0], r_c[1] + cr * n[1], r_c[2] + cr * n[2]};
  return physics::cross(lever, dF);
}

} // namespace erodem::contact
