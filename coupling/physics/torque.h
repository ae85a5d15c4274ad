// Fluid torque on a rotating particle: Rubinow & Keller (1961) / Dennis, Singh & Ingham (1980)
// (docs/model.md eqs. 25-26). Input: relative rotation Omega = 0.5 curl u_f - omega_p [1/s]; output:
// torque on the particle [N m], along Omega, i.e. opposing the particle's rotation relative to the
// gas. Above Re_r = 100, where the paper gives no form, the Dennis form is kept (continuous, no
// new constant; Kratos' torque law applies the same form up to Re_r = 1000). Coarse graining:
// original particle d/alpha at the originals' rotation, torque times alpha^4 (inertia ratio over
// spin ratio; coarse_graining.h).
#pragma once

#include <cmath>

#include "physics/coarse_graining.h"
#include "physics/constants.h"
#include "physics/reynolds.h"
#include "physics/vec3.h"

namespace erodem::physics {

constexpr double kRubinowKellerConstant =
    64.0 * kPi; // eq. 26: C_R = 64 pi / Re_r (Stokes rotation)
constexpr double kRubinowKellerMaxRe = 32.0;
constexpr double kDennisSqrt = 12.9; // eq. 26: C_R = 12.9/sqrt(Re_r) + 128.4/Re_r
constexpr double kDennisLinear = 128.4;

// Eq. 26 (Rubinow & Keller 1961; Dennis et al. 1980): rotational torque coefficient C_R(Re_r).
inline double rotational_torque_coefficient(double re_r) {
  if (re_r <= kRubinowKellerMaxRe) return kRubinowKellerConstant / re_r;
  return kDennisSqrt / std::sqrt(re_r) + kDennisLinear / re_r;
}

// Eq. 25 (Rubinow & Keller 1961): T = rho/2 (d/2)^5 C_R |Omega| Omega.
// Equals pi mu d^3 Omega (= 8 pi mu r^3 Omega) for Re_r <= 32.
inline Vec3 rotational_torque(const Vec3& rotation, double d, double rho_f, double mu_f,
                              double alpha = 1.0) {
  const double om = norm(rotation);
  if (om == 0.0) return {0.0, 0.0, 0.0};
  const double d_o = cg_original_diameter(d, alpha);
  const double re_r = rotational_reynolds(rho_f, om, d_o, mu_f);
  const double r = 0.5 * d_o;
  const double r5 = r * r * r * r * r;
  const double scale =
      cg_torque_scale(alpha) * 0.5 * rho_f * r5 * rotational_torque_coefficient(re_r) * om;
  return scale * rotation;
}

} // namespace erodem::physics
