// Reynolds numbers of a particle in a gas (docs/model.md eqs. 12, 18, 22; Saffman/Mei shear Reynolds
// number as in OpenFOAM's SaffmanMeiLift). All take SI values: density [kg/m3], speed [m/s],
// rate [1/s], diameter [m], dynamic viscosity [Pa s]; they return a plain number.
#pragma once

namespace erodem::physics {

// Eqs. 12, 18: particle Reynolds number rho d a_f |u_f - u_p| / mu (a_f = voidage, gas fraction).
inline double particle_reynolds(double rho_f, double slip_speed, double d, double mu_f,
                                double voidage = 1.0) {
  return rho_f * d * voidage * slip_speed / mu_f;
}

// Eq. 22: rotational Reynolds number rho d^2 |Omega| / mu, Omega = 0.5 curl u_f - omega_p.
inline double rotational_reynolds(double rho_f, double rotation_rate, double d, double mu_f) {
  return rho_f * d * d * rotation_rate / mu_f;
}

// Shear (vorticity) Reynolds number rho d^2 |curl u_f| / mu (Mei 1992; OpenFOAM SaffmanMeiLift).
// With it, eq. 19's beta = d |w_f| / (2 |u_f - u_p|) = 0.5 Re_w / Re_p.
inline double shear_reynolds(double rho_f, double vorticity_magnitude, double d, double mu_f) {
  return rho_f * d * d * vorticity_magnitude / mu_f;
}

} // namespace erodem::physics
