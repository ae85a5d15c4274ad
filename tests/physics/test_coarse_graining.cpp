// Coarse graining (docs/model.md eqs. 30-34): every fluid force on a coarse particle of diameter d with
// ratio alpha equals alpha^3 times the force on an original particle of diameter d/alpha at the
// same velocities; the torque alpha^5 times (same spin relaxation). Also the paper's corrected eqs.
// 32 and 34 written out independently, and where the printed forms differ.
#include <gtest/gtest.h>

#include <cmath>

#include "physics/buoyancy.h"
#include "physics/coarse_graining.h"
#include "physics/drag.h"
#include "physics/lift.h"
#include "physics/torque.h"

using namespace erodem::physics;

namespace {
constexpr double kRhoAir = 1.225;             // kg/m3, paper Table 1
constexpr double kMuAir = 1.7894e-5;          // Pa s, paper Table 1
constexpr double kD = 300e-6;                 // coarse particle diameter, m
const Vec3 kSlip{4.0, -3.0, 1.5};             // m/s
const Vec3 kVorticity{-200.0, 900.0, 350.0};  // 1/s
const Vec3 kRotation{1500.0, -400.0, 2500.0}; // 1/s
constexpr double kAlphas[] = {1.0, 2.0, 3.0, 4.5};

void expect_vec_ratio(const Vec3& got, const Vec3& want, double tol, const char* what,
                      double alpha) {
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(got[i], want[i], tol * std::fabs(want[i]) + 1e-300)
        << what << " alpha=" << alpha << " i=" << i;
}
Vec3 scaled(double s, const Vec3& v) {
  return {s * v[0], s * v[1], s * v[2]};
}
} // namespace

TEST(CoarseGraining, EveryForceIsAlphaCubedTimesOriginal) {
  for (double alpha : kAlphas) {
    const double d_o = kD / alpha;
    const double s = alpha * alpha * alpha;
    expect_vec_ratio(difelice_drag_force(kSlip, kD, kRhoAir, kMuAir, 1.0, alpha),
                     scaled(s, difelice_drag_force(kSlip, d_o, kRhoAir, kMuAir)), 1e-13, "difelice",
                     alpha);
    expect_vec_ratio(difelice_drag_force(kSlip, kD, kRhoAir, kMuAir, 0.7, alpha),
                     scaled(s, difelice_drag_force(kSlip, d_o, kRhoAir, kMuAir, 0.7)), 1e-13,
                     "difelice voidage", alpha);
    expect_vec_ratio(schiller_naumann_drag_force(kSlip, kD, kRhoAir, kMuAir, alpha),
                     scaled(s, schiller_naumann_drag_force(kSlip, d_o, kRhoAir, kMuAir)), 1e-13,
                     "schiller_naumann", alpha);
    expect_vec_ratio(
        hoelzer_sommerfeld_drag_force(kSlip, kD, kRhoAir, kMuAir, 0.9, 0.8, 1.1, alpha),
        scaled(s, hoelzer_sommerfeld_drag_force(kSlip, d_o, kRhoAir, kMuAir, 0.9, 0.8, 1.1)), 1e-13,
        "hoelzer_sommerfeld", alpha);
    expect_vec_ratio(saffman_mei_lift_force(kSlip, kVorticity, kD, kRhoAir, kMuAir, alpha),
                     scaled(s, saffman_mei_lift_force(kSlip, kVorticity, d_o, kRhoAir, kMuAir)),
                     1e-13, "saffman_mei", alpha);
    expect_vec_ratio(oesterle_dinh_lift_force(kSlip, kRotation, kD, kRhoAir, kMuAir, alpha),
                     scaled(s, oesterle_dinh_lift_force(kSlip, kRotation, d_o, kRhoAir, kMuAir)),
                     1e-13, "oesterle_dinh", alpha);
    expect_vec_ratio(buoyancy_force({0.0, -9.81, 0.0}, kD, kRhoAir, alpha),
                     scaled(s, buoyancy_force({0.0, -9.81, 0.0}, d_o, kRhoAir)), 1e-13, "buoyancy",
                     alpha);
  }
}

TEST(CoarseGraining, CoarseParticleKeepsOriginalAcceleration) {
  // Mass scales with d^3, so F/m of the coarse particle equals that of an original (drag example).
  constexpr double kRhoSand = 2650.0;
  for (double alpha : kAlphas) {
    const double d_o = kD / alpha;
    const double a_coarse = difelice_drag_force(kSlip, kD, kRhoAir, kMuAir, 1.0, alpha)[0] /
                            (kRhoSand * sphere_volume(kD));
    const double a_orig =
        difelice_drag_force(kSlip, d_o, kRhoAir, kMuAir)[0] / (kRhoSand * sphere_volume(d_o));
    EXPECT_NEAR(a_coarse / a_orig, 1.0, 1e-13) << alpha;
  }
}

TEST(CoarseGraining, TorqueKeepsOriginalSpinRelaxation) {
  // Moment of inertia m d^2 / 10 scales with alpha^5, so
  // T(alpha, d) / I(d) = T(1, d/alpha) / I(d/alpha).
  auto inertia = [](double d) { return 2650.0 * sphere_volume(d) * d * d / 10.0; };
  for (double alpha : kAlphas) {
    const double d_o = kD / alpha;
    for (const Vec3& rot : {kRotation, Vec3{1e6, 0.0, 0.0}}) { // Stokes and Dennis branches
      const double coarse = rotational_torque(rot, kD, kRhoAir, kMuAir, alpha)[0] / inertia(kD);
      const double orig = rotational_torque(rot, d_o, kRhoAir, kMuAir)[0] / inertia(d_o);
      EXPECT_NEAR(coarse / orig, 1.0, 1e-13) << alpha;
    }
  }
}

TEST(CoarseGraining, DragMatchesCorrectedEquation32) {
  // Eq. 31-32 with the square restored: Re* = Re/alpha (Re on the coarse diameter),
  // C_D* = 24 alpha/Re* (Re* <= 1) or alpha (0.63 + 4.8/sqrt(Re*))^2, F = 1/2 rho C_D* (pi d^2/4)
  // |u| u.
  for (double u : {0.02, 0.3, 5.0, 40.0}) { // Re from 0.4 to 800 on the coarse diameter
    for (double alpha : kAlphas) {
      const double re_star = kRhoAir * kD * u / kMuAir / alpha;
      const double s = 0.63 + 4.8 / std::sqrt(re_star);
      const double cd_star = re_star <= 1.0 ? 24.0 * alpha / re_star : alpha * s * s;
      const double expected = 0.5 * kRhoAir * cd_star * kPi * kD * kD / 4.0 * u * u;
      EXPECT_NEAR(difelice_drag_force({u, 0.0, 0.0}, kD, kRhoAir, kMuAir, 1.0, alpha)[0] / expected,
                  1.0, 1e-13)
          << "u=" << u << " alpha=" << alpha;
      // The printed eq. 32 (alpha (0.63 + 4.8/sqrt Re*), no square) is short by the factor s, so it
      // breaks the alpha^3 rule; pinned so nobody "fixes" the code back to it.
      if (re_star > 1.0) {
        const double printed = 0.5 * kRhoAir * alpha * s * kPi * kD * kD / 4.0 * u * u;
        EXPECT_NEAR(difelice_drag_force({u, 0.0, 0.0}, kD, kRhoAir, kMuAir, 1.0, alpha)[0] /
                        printed,
                    s, 1e-12 * s);
      }
    }
  }
}

TEST(CoarseGraining, SaffmanMatchesEquation34WithScaledBeta) {
  // Eq. 33-34: C_IS* = alpha C_IS(Re_p/alpha, beta*) on the coarse particle's eq. 15. The alpha^3
  // rule needs beta* = beta/alpha too (beta = d |w| / (2 |u|) holds d); the printed eq. 34 keeps
  // beta.
  const double u = norm(kSlip), w = norm(kVorticity);
  for (double alpha : {2.0, 3.0}) {
    const double re_star = kRhoAir * kD * u / kMuAir / alpha;
    const double beta = kD * w / (2.0 * u);
    auto c_is = [](double re, double b) {
      const double a = 0.3314 * std::sqrt(b);
      return re <= 40.0 ? (1.0 - a) * std::exp(-re / 10.0) + a : 0.0524 * std::sqrt(b * re);
    };
    const double amplitude = 1.615 * kD * kD * std::sqrt(kRhoAir * kMuAir / w) * u * w;
    const Vec3 f = saffman_mei_lift_force(kSlip, kVorticity, kD, kRhoAir, kMuAir, alpha);
    const double corrected =
        amplitude * alpha * c_is(re_star, beta / alpha) * norm(cross(kSlip, kVorticity)) / (u * w);
    EXPECT_NEAR(norm(f) / corrected, 1.0, 1e-13) << alpha;
    const double printed =
        amplitude * alpha * c_is(re_star, beta) * norm(cross(kSlip, kVorticity)) / (u * w);
    EXPECT_GT(std::fabs(printed / corrected - 1.0), 1e-2) << alpha; // the difference is real
  }
}

TEST(CoarseGraining, FrictionCorrection) {
  // eq. 30 (text): f_s* = f_s / sqrt(alpha): 0.4 / sqrt(4) = 0.2
  EXPECT_DOUBLE_EQ(cg_friction_coefficient(0.4, 4.0), 0.2);
  EXPECT_DOUBLE_EQ(cg_friction_coefficient(0.4, 1.0), 0.4);
}
