// rigid_rotation (coupling/superquadric/rigid_rotation.h) against independent references:
//  - the torque-free symmetric top in closed form (Goldstein, Classical Mechanics, 3rd ed.,
//    sec. 5.6: the body turns about the fixed L at |L|/I1 and about its symmetry axis at
//    (1/I3 - 1/I1) L3), which the splitting reproduces to round-off;
//  - an asymmetric body spun near its intermediate axis (Dzhanibekov flip) and a body under a
//    constant torque, against a classical RK4 integration of dq/dt = q (0, w_body)/2, dL/dt = T
//    written here at a 100x smaller step; the measured order of accuracy is 2 (error ratio 4.0
//    for a halved step);
//  - a sphere under a constant torque parallel to L (angle L0 t/I + T t^2/(2I) about a fixed axis);
//  - energy and |q| without drift over 1e5 steps (symplectic, Cayley rotations).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "superquadric/rigid_rotation.h"

namespace sq = erodem::superquadric;
using Eigen::Quaterniond;
using Eigen::Vector3d;

namespace {

// Distance between two orientations (q and -q are the same rotation).
double orientation_error(const Quaterniond& a, const Quaterniond& b) {
  return std::min((a.coeffs() - b.coeffs()).norm(), (a.coeffs() + b.coeffs()).norm());
}

Quaterniond axis_angle(const Vector3d& axis, double angle) {
  return Quaterniond(Eigen::AngleAxisd(angle, axis.normalized()));
}

struct Rk4State {
  Eigen::Vector4d q;  // w, x, y, z
  Vector3d l;         // space frame
};

Quaterniond as_quat(const Eigen::Vector4d& v) { return Quaterniond(v[0], v[1], v[2], v[3]); }

Rk4State derivative(const Vector3d& inertia, const Vector3d& torque, const Rk4State& s) {
  const Quaterniond q = as_quat(s.q);
  const Vector3d w_body = (q.normalized().conjugate() * s.l).cwiseQuotient(inertia);
  const Quaterniond dq = q * Quaterniond(0.0, w_body.x(), w_body.y(), w_body.z());
  return {0.5 * Eigen::Vector4d(dq.w(), dq.x(), dq.y(), dq.z()), torque};
}

// Classical RK4 of the rigid body's equations of motion; calls record(time, state) every step.
template <class Record>
Rk4State rk4(const Vector3d& inertia, const Vector3d& torque, Rk4State s, double dt, long steps,
             Record record) {
  auto add = [](const Rk4State& a, double h, const Rk4State& d) {
    return Rk4State{a.q + h * d.q, a.l + h * d.l};
  };
  for (long n = 0; n < steps; ++n) {
    const Rk4State k1 = derivative(inertia, torque, s);
    const Rk4State k2 = derivative(inertia, torque, add(s, 0.5 * dt, k1));
    const Rk4State k3 = derivative(inertia, torque, add(s, 0.5 * dt, k2));
    const Rk4State k4 = derivative(inertia, torque, add(s, dt, k3));
    s.q += dt / 6 * (k1.q + 2 * k2.q + 2 * k3.q + k4.q);
    s.l += dt / 6 * (k1.l + 2 * k2.l + 2 * k3.l + k4.l);
    record((n + 1) * dt, s);
  }
  return s;
}

// Times where the body-frame omega_2 changes sign, linearly interpolated.
struct FlipRecorder {
  Vector3d inertia;
  double prev_t = 0, prev_w = 0;
  std::vector<double> flips = {};
  void operator()(double t, const Quaterniond& q, const Vector3d& l) {
    const double w = (q.conjugate() * l).y() / inertia.y();
    if (prev_t > 0 && (w > 0) != (prev_w > 0)) flips.push_back(prev_t + (t - prev_t) * prev_w / (prev_w - w));
    prev_t = t;
    prev_w = w;
  }
};

// The splitting's state after `steps` steps of dt under a constant torque.
sq::RotationState run_split(const Vector3d& inertia, sq::RotationState s, const Vector3d& torque,
                            double dt, long steps, FlipRecorder* flips = nullptr) {
  for (long n = 0; n < steps; ++n) {
    s = sq::rigid_rotation_step(inertia, s, torque, dt);
    if (flips) (*flips)((n + 1) * dt, s.orientation, s.angmom);
  }
  return s;
}

}  // namespace

TEST(RigidRotation, SymmetricTopIsTheClosedForm) {
  // Prolate and oblate tops, symmetry axis along body z and along body x (the splitting picks its
  // middle moment by value, so both orders of the moments are covered).
  const Quaterniond q0 = axis_angle(Vector3d(0.3, -0.5, 0.8), 0.7);
  const Vector3d l0(0.4, -1.1, 2.0);
  for (const Vector3d& inertia : {Vector3d(2.0, 2.0, 0.8), Vector3d(1.0, 1.0, 1.9),
                                  Vector3d(0.8, 2.0, 2.0)}) {
    const int axis = inertia[0] == inertia[1] ? 2 : 0;
    const double i1 = inertia[(axis + 1) % 3], i3 = inertia[axis];
    const double l3 = (q0.conjugate() * l0)[axis];
    const double dt = 0.01;  // |omega| dt = 0.013 to 0.025
    const long steps = 20000;
    sq::RotationState s{q0, l0};
    s = run_split(inertia, s, Vector3d::Zero(), dt, steps);
    const double t = steps * dt;
    const Quaterniond exact = axis_angle(l0, l0.norm() * t / i1) * q0 *
                              axis_angle(Vector3d::Unit(axis), (1 / i3 - 1 / i1) * l3 * t);
    EXPECT_LT(orientation_error(s.orientation, exact), 1e-11) << inertia.transpose();
    EXPECT_EQ(s.angmom, l0);  // no torque: L is not touched
  }
}

TEST(RigidRotation, SphereUnderTorqueAlongLTurnsByTheQuadraticAngle) {
  const double moment = 0.3, dt = 1e-3;
  const long steps = 5000;
  const Vector3d axis = Vector3d(1.0, 2.0, -0.5).normalized();
  const double l0 = 0.6, torque = 0.05;
  const Quaterniond q0 = axis_angle(Vector3d(0.0, 1.0, 1.0), 0.4);
  sq::RotationState s{q0, l0 * axis};
  s = run_split(Vector3d::Constant(moment), s, torque * axis, dt, steps);
  const double t = steps * dt;
  const double angle = (l0 * t + 0.5 * torque * t * t) / moment;  // velocity Verlet: exact here
  // Round-off of 5000 steps (the kicks' sums, the angles' products) only.
  EXPECT_LT(orientation_error(s.orientation, axis_angle(axis, angle) * q0), 1e-11);
  EXPECT_LT((s.angmom - (l0 + torque * t) * axis).norm(), 1e-11 * l0);
}

TEST(RigidRotation, IntermediateAxisFlipAgainstRk4SecondOrder) {
  // I1 < I2 < I3, spun 1e-2 off body y: omega_2 changes sign twice within 60 time units.
  const Vector3d inertia(1.0, 1.6, 2.3);
  const Vector3d w0(0.01, 1.0, 0.01);
  const Quaterniond q0 = axis_angle(Vector3d(1.0, 0.2, -0.3), 0.9);
  const Vector3d l0 = q0 * inertia.cwiseProduct(w0);
  const double t_end = 60.0;
  auto reference = [&](double dt, long steps, FlipRecorder& flips) {
    return rk4(inertia, Vector3d::Zero(), {Eigen::Vector4d(q0.w(), q0.x(), q0.y(), q0.z()), l0},
               dt, steps, [&](double t, const Rk4State& s) { flips(t, as_quat(s.q).normalized(), s.l); });
  };
  double errors[2];
  for (int k = 0; k < 2; ++k) {
    const double dt = k == 0 ? 0.01 : 0.005;
    const long steps = std::lround(t_end / dt);
    FlipRecorder flips{inertia}, flips_ref{inertia};
    const Rk4State ref = reference(dt / 100, 100 * steps, flips_ref);
    const sq::RotationState s = run_split(inertia, {q0, l0}, Vector3d::Zero(), dt, steps, &flips);
    ASSERT_GE(flips_ref.flips.size(), 2u);
    ASSERT_EQ(flips.flips.size(), flips_ref.flips.size());
    for (size_t n = 0; n < flips.flips.size(); ++n)
      EXPECT_NEAR(flips.flips[n], flips_ref.flips[n], 2e-3 * flips_ref.flips[0]) << dt << " " << n;
    errors[k] = orientation_error(s.orientation, as_quat(ref.q).normalized());
    EXPECT_LT(errors[k], 1e-6) << dt;
  }
  const double order = std::log2(errors[0] / errors[1]);
  std::printf("orientation error %.3e (dt) %.3e (dt/2): order %.3f\n", errors[0], errors[1], order);
  EXPECT_NEAR(order, 2.0, 0.15) << errors[0] << " " << errors[1];
}

TEST(RigidRotation, ConstantTorqueOnAsymmetricBodyAgainstRk4SecondOrder) {
  const Vector3d inertia(0.7, 1.3, 1.8), torque(0.05, -0.02, 0.03);
  const Quaterniond q0 = axis_angle(Vector3d(-0.2, 1.0, 0.4), 1.3);
  const Vector3d l0(0.5, 0.9, -0.4);
  const double t_end = 10.0;
  double errors[2];
  for (int k = 0; k < 2; ++k) {
    const double dt = k == 0 ? 0.02 : 0.01;
    const long steps = std::lround(t_end / dt);
    const Rk4State ref = rk4(inertia, torque, {Eigen::Vector4d(q0.w(), q0.x(), q0.y(), q0.z()), l0},
                             dt / 100, 100 * steps, [](double, const Rk4State&) {});
    const sq::RotationState s = run_split(inertia, {q0, l0}, torque, dt, steps);
    // L is linear in t: both are exact but for the round-off of their sums (1e5 in the RK4).
    EXPECT_LT((s.angmom - ref.l).norm(), 1e-10 * l0.norm());
    errors[k] = orientation_error(s.orientation, as_quat(ref.q).normalized());
    EXPECT_LT(errors[k], 3e-5) << dt;
  }
  const double order = std::log2(errors[0] / errors[1]);
  std::printf("orientation error %.3e (dt) %.3e (dt/2): order %.3f\n", errors[0], errors[1], order);
  EXPECT_NEAR(order, 2.0, 0.15) << errors[0] << " " << errors[1];
}

TEST(RigidRotation, EnergyAndNormDoNotDrift) {
  const Vector3d inertia(1.0, 1.6, 2.3);
  Quaterniond q = axis_angle(Vector3d(0.4, 0.3, 1.0), 2.0);
  const Vector3d l = q * inertia.cwiseProduct(Vector3d(0.3, 1.0, 0.5));
  auto energy = [&](const Quaterniond& o) {
    const Vector3d w = sq::angular_velocity(inertia, o, l);
    return 0.5 * w.dot(l);
  };
  const double e0 = energy(q), dt = 0.05;  // |omega| dt = 0.06
  double worst = 0, worst_norm = 0;
  for (long n = 0; n < 100000; ++n) {
    q = sq::free_rotation(inertia, q, l, dt);
    worst = std::max(worst, std::abs(energy(q) / e0 - 1));
    worst_norm = std::max(worst_norm, std::abs(q.squaredNorm() - 1));
  }
  // A symplectic step keeps the energy within O(dt^2) of E0 for ever (here ~1e-4), no drift.
  EXPECT_LT(worst, 1e-3);
  EXPECT_LT(worst_norm, 1e-14);
  // The angular velocity is consistent with L: R I R^T omega = L.
  const Vector3d w = sq::angular_velocity(inertia, q, l);
  EXPECT_LT((q * inertia.cwiseProduct(q.conjugate() * w) - l).norm(), 1e-14 * l.norm());
}
