// Lift forces on a particle in a gas: Saffman shear lift with Mei's correction (docs/model.md eqs.
// 15-19, 33-34) and Magnus (slip-rotation) lift of Oesterle & Bui Dinh (eqs. 20-23).
//
// Inputs: slip u_f - u_p [m/s], gas vorticity curl u_f [1/s] or relative rotation
// Omega = 0.5 curl u_f - omega_p [1/s]; output: force on the particle [N]. Coarse graining as for
// drag (coarse_graining.h): the original particle d/alpha at the same velocities, times alpha^3.
// References and choices (1.615, not the printed 1.165): docs/physics.md.
#pragma once

#include <cmath>

#include "physics/coarse_graining.h"
#include "physics/constants.h"
#include "physics/reynolds.h"
#include "physics/vec3.h"

namespace erodem::physics {

// --- Saffman (1965) with Mei (1992) -------------------------------------------------------------
// Saffman (1965): 6.46 on the radius = 1.615 on the diameter; the paper prints 1.165 (transposed).
constexpr double kSaffmanConstant = 1.615;
constexpr double kMeiSqrtBeta = 0.3314; // eq. 17
constexpr double kMeiDecayRe = 10.0;    // eq. 17: exp(-Re_p/10)
constexpr double kMeiHighRe = 0.0524;   // eq. 17, Re_p > 40
constexpr double kMeiSwitchRe = 40.0;

// Eq. 17 (Mei 1992): Saffman lift correction C_IS(Re_p, beta).
// C_IS = (1 - 0.3314 sqrt b) exp(-Re/10) + 0.3314 sqrt b for Re <= 40, 0.0524 sqrt(b Re) above.
inline double saffman_mei_coefficient(double re_p, double beta) {
  if (re_p <= kMeiSwitchRe) {
    const double a = kMeiSqrtBeta * std::sqrt(beta);
    return (1.0 - a) * std::exp(-re_p / kMeiDecayRe) + a;
  }
  return kMeiHighRe * std::sqrt(beta * re_p);
}

// Eq. 15 (Saffman 1965, Mei 1992): F = 1.615 d^2 sqrt(rho mu / |w|) C_IS(Re_p, beta) (u x w),
// beta = d |w| / (2 |u|) (eq. 19). Zero when slip or vorticity vanishes.
inline Vec3 saffman_mei_lift_force(const Vec3& slip, const Vec3& vorticity, double d, double rho_f,
                                   double mu_f, double alpha = 1.0) {
  const double u = norm(slip);
  const double w = norm(vorticity);
  if (u == 0.0 || w == 0.0) return {0.0, 0.0, 0.0};
  const double d_o = cg_original_diameter(d, alpha);
  const double re_p = particle_reynolds(rho_f, u, d_o, mu_f);
  const double beta = 0.5 * d_o * w / u;
  const double c = saffman_mei_coefficient(re_p, beta);
  const double scale =
      cg_force_scale(alpha) * kSaffmanConstant * d_o * d_o * std::sqrt(rho_f * mu_f / w) * c;
  return scale * cross(slip, vorticity);
}

// --- Oesterle & Bui Dinh (1998) -----------------------------------------------------------------
constexpr double kOesterleDinhHigh = 0.45;     // eq. 21: C_IM -> 0.45 at large Re
constexpr double kOesterleDinhDecay = 0.05684; // eq. 21 exponent factor
constexpr double kOesterleDinhRotExp = 0.4;
constexpr double kOesterleDinhSlipExp = 0.3;

// Eq. 21 decay factor exp(-0.05684 Re_r^0.4 Re_p^0.3); 1 at Re_p = 0 or Re_r = 0. The powers as
// one exp of logs: the whole force took 104 instead of 174 ns with two std::pow (g++ -O2).
inline double oesterle_dinh_decay(double re_p, double re_r) {
  const double powers =
      std::exp(kOesterleDinhRotExp * std::log(re_r) + kOesterleDinhSlipExp * std::log(re_p));
  return std::exp(-kOesterleDinhDecay * powers);
}

// Eq. 21 (Oesterle & Bui Dinh 1998): Magnus lift coefficient C_IM(Re_p, Re_r).
// C_IM = 0.45 + (Re_r/Re_p - 0.45) exp(-0.05684 Re_r^0.4 Re_p^0.3).
inline double oesterle_dinh_coefficient(double re_p, double re_r) {
  return kOesterleDinhHigh + (re_r / re_p - kOesterleDinhHigh) * oesterle_dinh_decay(re_p, re_r);
}

// Eq. 20 (Oesterle & Bui Dinh 1998): F = pi/8 rho d^3 (Re_p/Re_r) C_IM (Omega x u), with
// (Re_p/Re_r) C_IM = 0.45 k + (1 - 0.45 k) exp(...), k = Re_p/Re_r, so it stays finite at u = 0.
inline Vec3 oesterle_dinh_lift_force(const Vec3& slip, const Vec3& rotation, double d, double rho_f,
                                     double mu_f, double alpha = 1.0) {
  const double om = norm(rotation);
  if (om == 0.0) return {0.0, 0.0, 0.0};
  const double u = norm(slip);
  const double d_o = cg_original_diameter(d, alpha);
  const double re_p = particle_reynolds(rho_f, u, d_o, mu_f);
  const double re_r = rotational_reynolds(rho_f, om, d_o, mu_f);
  const double k = re_p / re_r;
  const double decay = oesterle_dinh_decay(re_p, re_r);
  const double k_cim = kOesterleDinhHigh * k + (1.0 - kOesterleDinhHigh * k) * decay;
  const double scale = cg_force_scale(alpha) * 0.125 * kPi * rho_f * d_o * d_o * d_o * k_cim;
  return scale * cross(rotation, slip);
}

} // namespace erodem::physics
