// Shear impact energy model (SIEM) of wall wear (docs/model.md eqs. 27-28; Zhao, Ma, Xu & Zheng,
// Particuology 34 (2017) 81; factor 4 as printed in the paper): per contact step, the shear impact
// energy increment, and the removed wall volume. SI: force [N], velocity [m/s], time [s],
// energy [J], pressure [Pa], volume [m3].
//
// Sign convention (docs/physics.md, "SIEM"): f_t is the tangential contact force ON THE PARTICLE
// (eq. 7, as LIGGGHTS computes it), v_t the tangential slip velocity of the particle relative to
// the wall at the contact point (centre velocity + omega x lever - wall velocity, tangential part),
// v the particle's centre velocity relative to the wall. A particle sliding along the wall feels
// friction against its slip, so f_t . v_t < 0 and dE = -f_t . v_t dt > 0. The paper's wording
// (force on the wall, velocities of the particle) would make every such product positive and
// E_shear <= 0; force on the wall with the wall's velocity relative to the particle is the same
// as ours. v is the centre velocity because with the contact-point velocity the second condition
// f_t . v < 0 would repeat the first (f_t has no normal component): it keeps only steps where
// friction brakes the particle's translation (not, e.g., a spinning particle driven along).
#pragma once

#include "physics/vec3.h"

namespace erodem::physics {

constexpr double kSiemEnergyRatio = 4.0; // eq. 27: W = E_shear / (4.0 p)

// Eq. 28: dE = -f_t . v_t dt, counted only while f_t . v_t < 0 and f_t . v < 0; else 0.
inline double siem_energy_increment(const Vec3& f_t, const Vec3& v_t, const Vec3& v, double dt) {
  const double slip_power = dot(f_t, v_t);
  if (slip_power < 0.0 && dot(f_t, v) < 0.0) return -slip_power * dt;
  return 0.0;
}

// Eq. 27: W = E_shear / (k p), p the wall's plastic flow pressure.
inline double siem_removed_volume(double e_shear, double flow_pressure,
                                  double k = kSiemEnergyRatio) {
  return e_shear / (k * flow_pressure);
}

} // namespace erodem::physics
