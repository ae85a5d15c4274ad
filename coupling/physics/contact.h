// Linear spring-dashpot contact helpers (docs/model.md eqs. 6-7: F_n = -k d_n - eta v_n): damping from
// the restitution coefficient (Ting & Corkum 1992; the damped-oscillator solution), contact time,
// the inverse relation and a time step. SI: stiffness k [N/m], mass [kg], damping eta [kg/s],
// time [s]. The contact is taken to end when the overlap returns to zero (half a damped period).
#pragma once

#include <cmath>

#include "physics/constants.h"

namespace erodem::physics {

// Time steps per contact duration for recommended_time_step (a half-sine force pulse resolved
// with 50 steps: velocity-Verlet restitution within 1 %, see tests/physics/test_contact.cpp).
constexpr int kStepsPerContact = 50;

// Reduced mass of two bodies; for a particle on a fixed wall pass the particle mass as m_eff.
inline double effective_mass(double m1, double m2) {
  return m1 * m2 / (m1 + m2);
}

// Ting & Corkum (1992): eta = -2 ln(e) sqrt(m_eff k / (ln^2 e + pi^2)); 0 for e = 1.
inline double damping_from_restitution(double e, double k, double m_eff) {
  const double ln_e = std::log(e);
  return -2.0 * ln_e * std::sqrt(m_eff * k / (ln_e * ln_e + kPi * kPi));
}

// Damped oscillator: t_c = pi / sqrt(k/m - (eta/(2m))^2); pi sqrt(m/k) without damping.
inline double contact_time(double k, double m_eff, double eta = 0.0) {
  const double decay = eta / (2.0 * m_eff);
  return kPi / std::sqrt(k / m_eff - decay * decay);
}

// Inverse of damping_from_restitution: e = exp(-eta t_c / (2 m)); 0 when over-damped.
inline double restitution_from_damping(double eta, double k, double m_eff) {
  const double decay = eta / (2.0 * m_eff);
  if (decay * decay >= k / m_eff) return 0.0;
  return std::exp(-decay * contact_time(k, m_eff, eta));
}

// Time step resolving the contact with n steps.
inline double recommended_time_step(double t_contact, int steps_per_contact = kStepsPerContact) {
  return t_contact / steps_per_contact;
}

} // namespace erodem::physics
