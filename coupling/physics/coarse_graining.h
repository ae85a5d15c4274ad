// Coarse graining (docs/model.md eqs. 30-34): one coarse particle of diameter d stands for alpha^3
// original particles of diameter d/alpha moving with the same velocities.
//
// The rule applied to every fluid force in this library: evaluate the correlation for one
// original particle (diameter d/alpha, same slip, same rotation, same gas) and multiply by
// alpha^3, so the coarse particle has the originals' acceleration. This is what the paper's
// corrected eqs. 31-34 express for drag and Saffman lift (see docs/physics.md for where the printed
// forms differ).
//
// Spin (issue 11's convention): a parcel's contacts give it 1/alpha of its originals' spin (the
// same surface speed omega d/2: tangential impulse ~ alpha^3, lever ~ alpha, inertia ~ alpha^5),
// so the originals a parcel stands for spin at alpha omega_p. The fluid's spin effects (Magnus
// lift, fluid torque) are evaluated for them: rotation Omega = 0.5 curl u - alpha omega_p
// (cg_original_spin). The fluid torque is then alpha^4 times an original's: with I_p = alpha^5 I_o
// and omega_p = omega_o / alpha, I_p d omega_p/dt = alpha^4 I_o d omega_o/dt. That keeps both
// conventions consistent (omega_p stays omega_o / alpha under the gas too) and the originals' spin
// relaxation rate; the Magnus lift of a rebounding parcel is then alpha^3 its originals'.
#pragma once

#include <cmath>

namespace erodem::physics {

// Diameter of the original particles a coarse particle of diameter d represents.
inline double cg_original_diameter(double d, double alpha) {
  return d / alpha;
}

// Factor from one original particle's fluid force to the coarse particle's (mass ratio).
inline double cg_force_scale(double alpha) {
  return alpha * alpha * alpha;
}

// Factor from one original particle's fluid torque to the coarse particle's: inertia ratio
// alpha^5 over the spin ratio alpha (the spin convention above).
inline double cg_torque_scale(double alpha) {
  return alpha * alpha * alpha * alpha;
}

// The spin of the originals a parcel of spin omega_p stands for (the spin convention above).
inline double cg_original_spin(double omega_parcel, double alpha) {
  return alpha * omega_parcel;
}

// Eq. 30 (text): sliding friction corrected so the coarse system dissipates at the original rate.
inline double cg_friction_coefficient(double f_s, double alpha) {
  return f_s / std::sqrt(alpha);
}

} // namespace erodem::physics

namespace erodem::physics {

// Contact law of a parcel (issue 11's scaling, docs/physics.md "Coarse graining"): one place for
// every contact parameter of the linear spring-dashpot (docs/model.md eqs. 6-9). The paper does not
// state it; erodem keeps each original contact's dimensionless history:
//   k_n, k_t ~ alpha   : peak overlap / diameter and the contact-time / transit ratio preserved
//                        (t_c ~ sqrt(m / k) ~ alpha, the parcel's size over the same speed);
//   eta_n, eta_t ~ alpha^2 (absolute, kg/s), i.e. eta / m ~ 1/alpha (mass-specific, as LIGGGHTS'
//                        hooke/stiffness takes gamman): the restitution coefficient is unchanged
//                        (e depends on eta / sqrt(m k) only);
//   friction           : unchanged by default (the literature's choice: the same sliding angle
//                        and shear work per mass), or f_s / sqrt(alpha) (the paper's eq. 30).
// With this, every contact force of a parcel is alpha^2 times an original's at the same
// dimensionless time and, integrated over its alpha-times-longer contact, the impulse and the
// shear work are alpha^3 times an original's: what alpha^3 originals exert and dissipate.
enum class CgFriction { Unchanged, PaperSqrtAlpha };

struct LinearContactLaw {
  double kn = 0, kt = 0;        // N/m
  double eta_n = 0, eta_t = 0;  // kg/s (absolute damping)
  double friction = 0;          // Coulomb coefficient
};

inline LinearContactLaw cg_contact_law(const LinearContactLaw& original, double alpha,
                                       CgFriction rule = CgFriction::Unchanged) {
  LinearContactLaw p = original;
  p.kn = alpha * original.kn;
  p.kt = alpha * original.kt;
  p.eta_n = alpha * alpha * original.eta_n;
  p.eta_t = alpha * alpha * original.eta_t;
  if (rule == CgFriction::PaperSqrtAlpha) p.friction = cg_friction_coefficient(original.friction, alpha);
  return p;
}

// The same for a mass-specific damping coefficient (gamma = eta / m_eff, LIGGGHTS' hooke/stiffness
// gamman in 1/s): the parcel's mass is alpha^3 times larger, so gamma scales by 1/alpha.
inline double cg_mass_specific_damping(double gamma_original, double alpha) {
  return gamma_original / alpha;
}

} // namespace erodem::physics
