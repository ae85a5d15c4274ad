// Turbulent dispersion of particles by the gas fluctuations of a k-epsilon field: the time and
// length scales of the eddy-interaction (discrete random walk, DRW) and Langevin (continuous
// random walk, CRW) models, the Ornstein-Uhlenbeck step, the well-mixed drift correction, and a
// counter-based random stream (docs/physics.md "Turbulent dispersion", docs/fix_cfd_frozen.md).
//
// One time-scale convention for both models: the fluid Lagrangian integral time
// T_L = C_L k / epsilon. The DRW holds each eddy for 2 T_L (its triangular autocorrelation then
// integrates to T_L); the CRW's Ornstein-Uhlenbeck process has integral time T_L. Both therefore
// give tracers the same diffusivity D = (2k/3) T_L (Taylor 1921). With C_L = 0.15 (Fluent's
// k-epsilon value) D = 0.1 k^2/eps = nu_t / 0.9.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include "physics/constants.h"
#include "physics/vec3.h"

namespace erodem::physics {

constexpr double kCmu = 0.09;  // k-epsilon model constant (Launder & Spalding 1974)
// Fluent Theory Guide, DPM "stochastic tracking": T_L ~ 0.15 k/eps for k-epsilon models, from
// matching the tracer diffusivity u'^2 T_L = (2k/3) T_L to nu_t / sigma_t (0.30 for the RSM).
constexpr double kFluentLagrangianTimeConstant = 0.15;
// OpenFOAM's stochasticDispersionRAS holds an eddy for k/eps: C_L = 0.5 in this convention.
constexpr double kOpenFoamLagrangianTimeConstant = 0.5;
// Gosman & Ioannides (1983): eddy lifetime L_e / sqrt(2k/3), L_e = C_mu^0.75 k^1.5 / eps, i.e.
// C_mu^0.75 sqrt(3/2) k/eps = 0.2012 k/eps = 2 T_L: C_L = 0.1006.
const double kGosmanIoannidesLagrangianTimeConstant = 0.5 * std::pow(kCmu, 0.75) * std::sqrt(1.5);

// Isotropic variance of each fluctuation component, <u'^2> = 2k/3 [m2/s2] (k = (1/2) <u'_i u'_i>).
inline double fluctuation_variance(double k) { return 2.0 * k / 3.0; }

// Fluid Lagrangian integral time T_L = C_L k / eps [s] (Fluent's convention, C_L above).
inline double lagrangian_time(double c_l, double k, double epsilon) { return c_l * k / epsilon; }

// DRW eddy lifetime 2 T_L [s] (Fluent's constant-lifetime option tau_e = 2 T_L).
inline double eddy_lifetime(double c_l, double k, double epsilon) {
  return 2.0 * lagrangian_time(c_l, k, epsilon);
}

// Eddy size L_e = C_mu^(3/4) k^(3/2) / eps [m] (Gosman & Ioannides 1983; OpenFOAM's cps 0.16432).
inline double eddy_length(double k, double epsilon) {
  return std::pow(kCmu, 0.75) * k * std::sqrt(k) / epsilon;
}

// Time for a particle with slip |u_rel| relative to the eddy to cross it, L_e / |u_rel| [s]
// (OpenFOAM stochasticDispersionRAS's form; Gosman-Ioannides' -tau ln(1 - L_e/(tau |u_rel|)) tends
// to it for L_e << tau |u_rel|). Infinite for zero slip.
inline double eddy_crossing_time(double k, double epsilon, double slip) {
  if (!(slip > 0.0)) return std::numeric_limits<double>::infinity();
  return eddy_length(k, epsilon) / slip;
}

// Eddy-interaction time: the eddy lifetime or the crossing time, whichever is shorter
// (Gosman & Ioannides 1983). DRW: the hold; CRW: twice the Ornstein-Uhlenbeck time scale.
inline double eddy_interaction_time(double c_l, double k, double epsilon, double slip,
                                    bool crossing) {
  const double life = eddy_lifetime(c_l, k, epsilon);
  return crossing ? std::fmin(life, eddy_crossing_time(k, epsilon, slip)) : life;
}

// Crossing trajectories after Csanady (J. Atmos. Sci. 20 (1963) 201): a particle drifting at v_d
// through the turbulence sees the fluid velocity decorrelate faster, and more so across the drift
// than along it (continuity makes the transverse Eulerian correlation fall twice as fast):
// T_par = T_L / sqrt(1 + (beta v_d/u')^2), T_perp = T_L / sqrt(1 + 4 (beta v_d/u')^2), so that a
// long-time diffusivity sigma^2 T is lowered by those factors. beta = u' T_L / L_E; with this
// model's eddy size L_E = L_e (eddy_length) it is C_L sqrt(2/3) / C_mu^(3/4) (0.745 at C_L = 0.15),
// which makes the perpendicular form tend to the eddy-crossing time's diffusivity sigma^2 L_e /
// (2 v_d) at large drift (eddy_crossing_time).
inline double csanady_beta(double c_l) {
  return c_l * std::sqrt(2.0 / 3.0) / std::pow(kCmu, 0.75);
}

// {T_par, T_perp} [s] for drift `slip` [m/s] with fluctuation rms u' = sqrt(sigma2).
inline std::array<double, 2> csanady_time_scales(double t_l, double sigma2, double slip,
                                                 double beta) {
  const double r = sigma2 > 0.0 ? beta * slip / std::sqrt(sigma2) : 0.0;
  return {t_l / std::sqrt(1.0 + r * r), t_l / std::sqrt(1.0 + 4.0 * r * r)};
}

// Exact Ornstein-Uhlenbeck step of one component over dt with time scale T and stationary
// variance sigma2, xi ~ N(0,1) (Gillespie, Phys. Rev. E 54 (1996) 2084):
// u(t+dt) = u e^{-dt/T} + sqrt(sigma2 (1 - e^{-2 dt/T})) xi.
inline double ou_step(double u, double sigma2, double T, double dt, double xi) {
  const double decay = std::exp(-dt / T);
  return u * decay + std::sqrt(sigma2 * (1.0 - decay * decay)) * xi;
}

// Exact Ornstein-Uhlenbeck step of a vector fluctuation with stationary variance sigma2 per
// component and time scale T_par along the unit vector e, T_perp across it (Csanady's crossing
// trajectories, csanady_time_scales); xi three N(0,1). The stationary state stays isotropic.
inline Vec3 ou_step_axisymmetric(const Vec3& u, double sigma2, double t_par, double t_perp,
                                 const Vec3& e, double dt, const Vec3& xi) {
  const double u_par = u[0] * e[0] + u[1] * e[1] + u[2] * e[2];
  const double xi_par = xi[0] * e[0] + xi[1] * e[1] + xi[2] * e[2];
  const double a = std::exp(-dt / t_perp), b = std::sqrt(sigma2 * (1.0 - a * a));
  const double par = ou_step(u_par, sigma2, t_par, dt, xi_par);
  Vec3 out;
  for (int c = 0; c < 3; ++c)
    out[c] = (u[c] - u_par * e[c]) * a + b * (xi[c] - xi_par * e[c]) + par * e[c];
  return out;
}

// Well-mixed drift of the Langevin model for isotropic Gaussian turbulence of variance
// sigma2(x) and zero mean flow (Thomson, J. Fluid Mech. 180 (1987) 529, its Gaussian solution with
// tau_ij = sigma2 delta_ij): a_i = (1/2) d_i sigma2 + u'_i (u'_j d_j sigma2) / (2 sigma2) [m/s2];
// in one dimension (1/2)(1 + u'^2/sigma2) d sigma2/dx (Legg & Raupach 1982 have the first term).
inline Vec3 well_mixed_drift(const Vec3& u, double sigma2, const Vec3& grad_sigma2) {
  const double along = (u[0] * grad_sigma2[0] + u[1] * grad_sigma2[1] + u[2] * grad_sigma2[2]) /
                       (2.0 * sigma2);
  return {0.5 * grad_sigma2[0] + u[0] * along, 0.5 * grad_sigma2[1] + u[1] * along,
          0.5 * grad_sigma2[2] + u[2] * along};
}

// --- counter-based random stream ---------------------------------------------------------------
// A draw is a pure function of (seed, particle tag, counter, index): the same on any number of
// MPI ranks, after migration and after a restart, with no generator state to carry.

// SplitMix64 finaliser (Steele, Lea & Flood, OOPSLA 2014): a bijective 64-bit mix.
inline std::uint64_t splitmix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// Uniform on (0, 1), never 0 or 1 (53-bit mantissa of a chained mix of the four keys).
inline double counter_uniform(std::uint64_t seed, std::uint64_t tag, std::uint64_t counter,
                              std::uint64_t index) {
  std::uint64_t h = splitmix64(seed);
  h = splitmix64(h ^ tag);
  h = splitmix64(h ^ counter);
  h = splitmix64(h ^ index);
  return (static_cast<double>(h >> 11) + 0.5) * (1.0 / 9007199254740992.0);  // 2^-53
}

// Four independent N(0,1) draws for (seed, tag, counter): two Box-Muller pairs
// (Box & Muller, Ann. Math. Stat. 29 (1958) 610).
inline std::array<double, 4> counter_normals(std::uint64_t seed, std::uint64_t tag,
                                             std::uint64_t counter) {
  std::array<double, 4> n{};
  for (int pair = 0; pair < 2; ++pair) {
    const double u1 = counter_uniform(seed, tag, counter, 2 * pair);
    const double u2 = counter_uniform(seed, tag, counter, 2 * pair + 1);
    const double r = std::sqrt(-2.0 * std::log(u1));
    n[2 * pair] = r * std::cos(2.0 * kPi * u2);
    n[2 * pair + 1] = r * std::sin(2.0 * kPi * u2);
  }
  return n;
}

// A DRW eddy's fluctuation from four N(0,1) draws n and variance sigma2 = 2k/3:
// components: u'_i = sqrt(sigma2) n_i (2k/3 per component, isotropic; Gosman & Ioannides 1983);
// random direction: |u'| = sqrt(sigma2) n_3 along the unit vector (n_0, n_1, n_2)/|.| (OpenFOAM
// stochasticDispersionRAS; 2k/9 per component).
inline Vec3 eddy_fluctuation(const std::array<double, 4>& n, double sigma2, bool random_direction) {
  const double s = std::sqrt(sigma2);
  if (!random_direction) return {s * n[0], s * n[1], s * n[2]};
  const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (!(len > 0.0)) return {0.0, 0.0, 0.0};
  const double m = s * n[3] / len;
  return {m * n[0], m * n[1], m * n[2]};
}

}  // namespace erodem::physics
