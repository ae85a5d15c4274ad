// Lever-arm corrections (coupling/contact/lever_arm.h) against the contact point's own kinematics:
// the sphere model's formulas (LIGGGHTS' surface default for a wall: vn = v' . n,
// vtr = v'_t - cr omega x n; tangential torque -cr n x Ft, no normal torque), fed the effective
// velocity and followed by the correction torque, must give the true contact point's velocity
// v + omega x r_c and the torque r_c x F of rigid-body mechanics. For a sphere (r_c = -cr n) the
// corrections vanish exactly.
#include <gtest/gtest.h>

#include <cmath>

#include "contact/lever_arm.h"

using namespace erodem::contact;
using erodem::physics::cross;
using erodem::physics::dot;

namespace {

Vec3 tangential(const Vec3& a, const Vec3& n) {
  const double an = dot(a, n);
  return {a[0] - an * n[0], a[1] - an * n[1], a[2] - an * n[2]};
}

Vec3 unit(Vec3 a) {
  const double l = std::sqrt(dot(a, a));
  return {a[0] / l, a[1] / l, a[2] / l};
}

// The sphere surface model's relative velocities for a wall at rest, written out as LIGGGHTS' wall
// branch computes them (delta = r n, wr = cr omega / r, vtr = v_t + delta x wr).
struct SphereModelVelocity {
  double vn;
  Vec3 vtr;
};
SphereModelVelocity sphere_model(const Vec3& v, const Vec3& omega, const Vec3& n, double cr) {
  const Vec3 vt = tangential(v, n);
  const Vec3 n_x_w = cross(n, omega);
  return {dot(v, n), {vt[0] + cr * n_x_w[0], vt[1] + cr * n_x_w[1], vt[2] + cr * n_x_w[2]}};
}

void expect_near(const Vec3& a, const Vec3& b, double tol) {
  for (int d = 0; d < 3; ++d) EXPECT_NEAR(a[d], b[d], tol) << "component " << d;
}

// An oblate ellipsoid's off-centre contact: contact point not along the normal.
const Vec3 kV{0.3, -1.2, 2.5};                 // m/s
const Vec3 kOmega{140.0, -35.0, 610.0};        // 1/s
const Vec3 kN = unit({0.2, -0.1, 1.0});        // wall -> particle
const Vec3 kRc{31e-6, 12e-6, -44e-6};          // centre -> contact point, m
constexpr double kCr = 52e-6;                  // m

} // namespace

TEST(LeverArm, SphereModelSeesTheContactPointVelocity) {
  const Vec3 v_eff = effective_velocity(kV, kOmega, kRc, kN, kCr);
  const SphereModelVelocity model = sphere_model(v_eff, kOmega, kN, kCr);
  const Vec3 w_rc = cross(kOmega, kRc);
  const Vec3 v_contact{kV[0] + w_rc[0], kV[1] + w_rc[1], kV[2] + w_rc[2]};
  EXPECT_NEAR(model.vn, dot(v_contact, kN), 1e-14);
  expect_near(model.vtr, tangential(v_contact, kN), 1e-14);
  // Without the correction the model would be wrong by the lever's offset: check the test can fail.
  const SphereModelVelocity raw = sphere_model(kV, kOmega, kN, kCr);
  EXPECT_GT(std::abs(raw.vn - dot(v_contact, kN)), 1e-4);
}

TEST(LeverArm, TorqueIsRcCrossForce) {
  // A contact force with normal and tangential parts; the model's torque is -cr n x Ft.
  const Vec3 Fn{0.8 * kN[0], 0.8 * kN[1], 0.8 * kN[2]};
  const Vec3 Ft = tangential({0.11, 0.27, -0.05}, kN);
  const Vec3 dF{Fn[0] + Ft[0], Fn[1] + Ft[1], Fn[2] + Ft[2]};
  const Vec3 n_x_ft = cross(kN, Ft);
  const Vec3 model_torque{-kCr * n_x_ft[0], -kCr * n_x_ft[1], -kCr * n_x_ft[2]};
  const Vec3 corr = lever_correction_torque(kRc, kN, kCr, dF);
  const Vec3 total{model_torque[0] + corr[0], model_torque[1] + corr[1], model_torque[2] + corr[2]};
  expect_near(total, cross(kRc, dF), 1e-18);
}

TEST(LeverArm, PartnerUsesReversedNormal) {
  // Pair contact: j's contact point from its centre, j's normal -n, force -dF on j.
  const Vec3 n = kN;
  const Vec3 r_cj{-20e-6, 7e-6, 61e-6};
  const double crj = 40e-6;
  const Vec3 dF{0.2, -0.4, 0.9};
  const Vec3 dFj{-dF[0], -dF[1], -dF[2]};
  const Vec3 nj{-n[0], -n[1], -n[2]};
  const Vec3 Ftj = tangential(dFj, n);
  // LIGGGHTS' j torque: -crj n x Ft with Ft the force on i's tangential part, = +crj n x Ft_j.
  const Vec3 n_x_ftj = cross(n, Ftj);
  const Vec3 model_j{crj * n_x_ftj[0], crj * n_x_ftj[1], crj * n_x_ftj[2]};
  const Vec3 corr = lever_correction_torque(r_cj, nj, crj, dFj);
  const Vec3 total{model_j[0] + corr[0], model_j[1] + corr[1], model_j[2] + corr[2]};
  expect_near(total, cross(r_cj, dFj), 1e-18);
  // j's velocity: the sphere model uses v_j + crj omega_j x n (contact point at +crj n from j).
  const Vec3 omega_j{-300.0, 80.0, 15.0};
  const Vec3 v_j{1.0, 0.5, -0.7};
  const Vec3 v_eff = effective_velocity(v_j, omega_j, r_cj, nj, crj);
  const Vec3 w_n = cross(omega_j, n);
  const Vec3 model_vc{v_eff[0] + crj * w_n[0], v_eff[1] + crj * w_n[1], v_eff[2] + crj * w_n[2]};
  const Vec3 w_rc = cross(omega_j, r_cj);
  expect_near(model_vc, {v_j[0] + w_rc[0], v_j[1] + w_rc[1], v_j[2] + w_rc[2]}, 1e-14);
}

TEST(LeverArm, SphereLimitIsExact) {
  // Sphere: r_c = -cr n. Choose values whose products are exact in binary.
  const Vec3 n{0.0, 0.0, 1.0};
  const double cr = 0.5;
  const Vec3 r_c{0.0, 0.0, -0.5};
  const Vec3 v{1.25, -2.5, 3.0}, omega{4.0, -8.0, 2.0};
  const Vec3 v_eff = effective_velocity(v, omega, r_c, n, cr);
  for (int d = 0; d < 3; ++d) EXPECT_EQ(v_eff[d], v[d]);
  const Vec3 t = lever_correction_torque(r_c, n, cr, {0.3, -0.7, 1.1});
  for (int d = 0; d < 3; ++d) EXPECT_EQ(t[d], 0.0);
}
