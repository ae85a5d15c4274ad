// The gas near a wall as the wall functions of the k-epsilon solve see it: the friction velocity
// from k, Spalding's law of the wall through the viscous, buffer and log layers, and the
// wall-normal velocity fluctuation of channel-flow DNS (docs/physics.md "Near-wall gas",
// docs/fix_cfd_frozen.md `near_wall`, `wall_profile`).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

#include "physics/dispersion.h"

namespace erodem::physics {

// Law-of-the-wall constants of OpenFOAM v1912's wall functions (nutkWallFunction: kappa 0.41,
// E 9.8), so that the profile below matches the solve's own wall treatment; B = ln(E)/kappa.
constexpr double kKarman = 0.41;
constexpr double kWallE = 9.8;

// Friction velocity the standard wall functions use in a wall cell: u_tau = C_mu^(1/4) k^(1/2)
// (Launder & Spalding 1974; OpenFOAM's epsilonWallFunction, nutkWallFunction) [m/s].
inline double friction_velocity_from_k(double k) {
  return k > 0.0 ? std::pow(kCmu, 0.25) * std::sqrt(k) : 0.0;
}

// Spalding's single formula for the law of the wall, y+ as a function of u+ (Spalding, J. Appl.
// Mech. 28 (1961) 455): y+ = u+ + e^(-kappa B) [e^(kappa u+) - 1 - kappa u+ - (kappa u+)^2/2 -
// (kappa u+)^3/6], valid from the wall (u+ = y+) through the buffer into the log layer.
inline double spalding_y_plus(double u_plus) {
  const double ku = kKarman * u_plus;
  return u_plus + (std::exp(ku) - 1.0 - ku - 0.5 * ku * ku - ku * ku * ku / 6.0) / kWallE;
}

// u+(y+) of Spalding's law (the inverse of spalding_y_plus, monotone): Newton from the log-law or
// viscous guess; 1e-12 relative.
inline double spalding_u_plus(double y_plus) {
  if (!(y_plus > 0.0)) return 0.0;
  double u = y_plus < 10.0 ? y_plus : std::log(kWallE * y_plus) / kKarman;
  for (int it = 0; it < 50; ++it) {
    const double ku = kKarman * u;
    const double f = spalding_y_plus(u) - y_plus;
    const double df = 1.0 + kKarman * (std::exp(ku) - 1.0 - ku - 0.5 * ku * ku) / kWallE;
    const double step = f / df;
    u -= step;
    if (u < 0.0) u = 0.5 * (u + step);  // stay on the physical branch
    if (std::fabs(step) <= 1e-12 * (1.0 + std::fabs(u))) break;
  }
  return u;
}

// Mean of Spalding's u+ over 0 <= y+ <= top [-], by parts: (u+ y+ - int_0^u+ y+(u) du) / top with
// the integral in closed form, U^2/2 + [(e^(kappa U) - 1)/kappa - U - kappa U^2/2 - kappa^2 U^3/6
// - kappa^3 U^4/24] / E at U = u+(top).
inline double spalding_mean_u_plus(double top) {
  if (!(top > 0.0)) return 0.0;
  const double u = spalding_u_plus(top), k = kKarman, ku = k * u;
  // e^(ku) - 1 - ku - ku^2/2 - ku^3/6 - ku^4/24, summed as a series where it cancels (ku < 1)
  double tail = 0.0;
  if (ku < 1.0) {
    double term = ku * ku * ku * ku / 24.0;
    for (int n = 5; n < 30; ++n) tail += (term *= ku / n);
  } else {
    tail = std::exp(ku) - 1.0 - ku - 0.5 * ku * ku - ku * ku * ku / 6.0 - ku * ku * ku * ku / 24.0;
  }
  const double integral = 0.5 * u * u + tail / (k * kWallE);
  return (u * top - integral) / top;
}

// Wall-normal Reynolds stress <v'v'>/u_tau^2 of turbulent channel flow at Re_tau = 590 (DNS of
// Moser, Kim & Mansour, Phys. Fluids 11 (1999) 943, file chan590.reystress), at y+ = j 2.2937
// (j = 0..14, the profile resampled at uniform y+ as distributed with the SEM inflow generator
// sempy, stats/Moser_Channel_ReTau590.csv). Up to y+ = 32.1: the range of `near_wall damping`.
inline constexpr double kMkmYPlusStep = 2.2937109;
inline constexpr std::array<double, 15> kMkm590WallNormalStress = {
    0.0,        1.9871522e-3, 1.7663639e-2, 5.3347496e-2, 1.0682298e-1,
    1.7327607e-1, 2.4763871e-1, 3.2540098e-1, 4.0305104e-1, 4.7799823e-1,
    5.4866193e-1, 6.1410899e-1, 6.7386674e-1, 7.2784982e-1, 7.7627345e-1};

// <v'v'>+ at y+ (0 <= y+ <= 32.1), linear between the DNS points.
inline double dns_wall_normal_stress(double y_plus) {
  const double s = std::fmax(0.0, y_plus) / kMkmYPlusStep;
  const int last = static_cast<int>(kMkm590WallNormalStress.size()) - 1;
  const int j = std::min(static_cast<int>(s), last - 1);
  const double w = std::fmin(s - j, 1.0);
  return (1.0 - w) * kMkm590WallNormalStress[j] + w * kMkm590WallNormalStress[j + 1];
}

// Upper end of the damped layer: the top of the buffer layer.
constexpr double kDampedYPlus = 30.0;

// Damping of the wall-normal fluctuation's variance below y+ = 30: the DNS profile's shape,
// <v'v'>+(y+) / <v'v'>+(30), so that the variance is (2k/3) f: continuous with the isotropic
// 2k/3 of the k-epsilon field at y+ = 30 (no step for the random walk to drift across), and
// falling as the DNS does towards the wall (f ~ y+^4 at the wall, 0.15 at y+ = 10). 1 above.
inline double wall_normal_damping(double y_plus) {
  if (!(y_plus < kDampedYPlus)) return 1.0;
  return dns_wall_normal_stress(y_plus) / dns_wall_normal_stress(kDampedYPlus);
}

// u' with its component along the unit wall normal n scaled so that its variance is `damping`
// times the isotropic one (the tangential components unchanged).
inline Vec3 damp_normal_component(const Vec3& u, const Vec3& n, double damping) {
  const double un = u[0] * n[0] + u[1] * n[1] + u[2] * n[2];
  const double s = std::sqrt(damping) - 1.0;
  return {u[0] + s * un * n[0], u[1] + s * un * n[1], u[2] + s * un * n[2]};
}

}  // namespace erodem::physics
