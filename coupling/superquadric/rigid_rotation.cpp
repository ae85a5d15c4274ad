// Splitting rotation step of rigid particles (see rigid_rotation.h for the method and sources).
#include "superquadric/rigid_rotation.h"

namespace erodem::superquadric {

namespace {

// tan(x) / x to O(x^6) (Taylor: 1 + x^2/3 + 2 x^4/15 + 17 x^6/315 + ...), in terms of x^2.
inline double tan_over_x(double x2) {
  constexpr double kC1 = 1.0 / 3.0, kC2 = 2.0 / 15.0;
  return 1.0 + x2 * (kC1 + x2 * kC2);
}

// q <- q (cos(theta/2), sin(theta/2) e_k): the body turns by theta about its own axis k; its
// body-frame angular momentum l turns by -theta about the same axis. theta = rate * l_k * dt.
inline void turn_about_body_axis(int k, double rate, double dt, double q[4], double l[3]) {
  const double x = 0.25 * rate * l[k] * dt;  // theta / 4
  const double t = x * tan_over_x(x * x);     // tan(theta / 4)
  const double inv = 1.0 / (1.0 + t * t);
  const double c = (1.0 - t * t) * inv, s = 2.0 * t * inv;  // cos, sin of theta / 2
  const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
  double* v = q + 1;
  const double w = q[0], vk = v[k], v1 = v[k1], v2 = v[k2];
  q[0] = c * w - s * vk;
  v[k] = c * vk + s * w;
  v[k1] = c * v1 + s * v2;
  v[k2] = c * v2 - s * v1;
  const double cos_theta = c * c - s * s, sin_theta = 2.0 * c * s;
  const double l1 = l[k1], l2 = l[k2];
  l[k1] = cos_theta * l1 + sin_theta * l2;
  l[k2] = cos_theta * l2 - sin_theta * l1;
}

// q <- (cos(phi/2), sin(phi/2) L/|L|) q with phi = |L| dt / moment: the body turns about the
// space-frame L (its body-frame components do not change). No sqrt: tan(phi/4) L/|L| is L times
// a function of |L|^2.
inline void turn_about_angmom(const Eigen::Vector3d& angmom, double moment, double dt, double q[4]) {
  const double scale = 0.25 * dt / moment;  // phi / 4 = scale |L|
  const double x2 = scale * scale * angmom.squaredNorm();
  const Eigen::Vector3d tau = (scale * tan_over_x(x2)) * angmom;  // tan(phi/4) L/|L|
  const double t2 = tau.squaredNorm();
  const double inv = 1.0 / (1.0 + t2);
  const double c = (1.0 - t2) * inv;
  const Eigen::Vector3d s = (2.0 * inv) * tau;  // sin(phi/2) L/|L|
  const double w = q[0], vx = q[1], vy = q[2], vz = q[3];
  q[0] = c * w - (s.x() * vx + s.y() * vy + s.z() * vz);
  q[1] = c * vx + w * s.x() + (s.y() * vz - s.z() * vy);
  q[2] = c * vy + w * s.y() + (s.z() * vx - s.x() * vz);
  q[3] = c * vz + w * s.z() + (s.x() * vy - s.y() * vx);
}

}  // namespace

Eigen::Quaterniond free_rotation(const Eigen::Vector3d& inertia, const Eigen::Quaterniond& q,
                                 const Eigen::Vector3d& angmom, double dt) {
  // m: the middle moment; i, j: the other two (for I1 = I2 either equal one is "middle").
  int m = 0;
  if ((inertia[1] - inertia[0]) * (inertia[1] - inertia[2]) <= 0) m = 1;
  else if ((inertia[2] - inertia[0]) * (inertia[2] - inertia[1]) <= 0) m = 2;
  const int i = (m + 1) % 3, j = (m + 2) % 3;
  const double inv_m = 1.0 / inertia[m];
  const double rate_i = 1.0 / inertia[i] - inv_m, rate_j = 1.0 / inertia[j] - inv_m;

  double qa[4] = {q.w(), q.x(), q.y(), q.z()};
  const Eigen::Vector3d l_body = q.conjugate() * angmom;
  double l[3] = {l_body.x(), l_body.y(), l_body.z()};
  if (rate_i != 0.0) turn_about_body_axis(i, rate_i, 0.5 * dt, qa, l);
  if (rate_j != 0.0) turn_about_body_axis(j, rate_j, dt, qa, l);
  if (rate_i != 0.0) turn_about_body_axis(i, rate_i, 0.5 * dt, qa, l);
  turn_about_angmom(angmom, inertia[m], dt, qa);
  // One Newton step towards |q| = 1 (no sqrt): removes the round-off the products accumulated.
  const double norm2 = qa[0] * qa[0] + qa[1] * qa[1] + qa[2] * qa[2] + qa[3] * qa[3];
  const double fix = 0.5 * (3.0 - norm2);
  return Eigen::Quaterniond(fix * qa[0], fix * qa[1], fix * qa[2], fix * qa[3]);
}

RotationState rigid_rotation_step(const Eigen::Vector3d& inertia, const RotationState& state,
                                  const Eigen::Vector3d& torque, double dt) {
  const Eigen::Vector3d half = state.angmom + (0.5 * dt) * torque;
  return {free_rotation(inertia, state.orientation, half, dt), half + (0.5 * dt) * torque};
}

Eigen::Vector3d angular_velocity(const Eigen::Vector3d& inertia, const Eigen::Quaterniond& q,
                                 const Eigen::Vector3d& angmom) {
  return q * (q.conjugate() * angmom).cwiseQuotient(inertia);
}

} // namespace erodem::superquadric
