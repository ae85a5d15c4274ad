// Drag coefficients and drag forces on a particle in a gas (docs/model.md eqs. 11-14, 31-32).
//
// Forces take the slip velocity u_f - u_p [m/s] and return the force on the particle [N], along
// the slip. Each takes the coarse-graining ratio alpha (coarse_graining.h): the correlation is
// evaluated for an original particle of diameter d/alpha and multiplied by alpha^3, i.e.
// Re* = Re/alpha and C_D* = alpha C_D(Re*) on the coarse particle's cross-section (eq. 32 with the
// square the printed equation drops). References and choices: docs/physics.md.
#pragma once

#include <cmath>

#include "physics/coarse_graining.h"
#include "physics/constants.h"
#include "physics/reynolds.h"
#include "physics/vec3.h"

namespace erodem::physics {

// --- Di Felice (1994), as printed in the paper -------------------------------------------------
constexpr double kStokesDragConstant = 24.0; // C_D Re in creeping flow (Stokes 1851)
constexpr double kDallavalleNewton = 0.63;   // Dallavalle (1948) C_D = (0.63 + 4.8/sqrt Re)^2
constexpr double kDallavalleViscous = 4.8;
constexpr double kDiFeliceStokesLimitRe = 1.0; // eq. 13 switches to Dallavalle above Re = 1
constexpr double kDiFeliceGammaMax = 3.7;      // eq. 12: gamma = 3.7 - 0.65 exp(-(1.5 - lg Re)^2/2)
constexpr double kDiFeliceGammaDip = 0.65;
constexpr double kDiFeliceGammaCentre = 1.5;

// Eq. 13 (Di Felice 1994): C_D = 24/Re for Re <= 1, (0.63 + 4.8/sqrt Re)^2 above (jumps at Re = 1).
inline double difelice_cd(double re) {
  if (re <= kDiFeliceStokesLimitRe) return kStokesDragConstant / re;
  const double s = kDallavalleNewton + kDallavalleViscous / std::sqrt(re);
  return s * s;
}

// Eq. 12 (Di Felice 1994): gamma = 3.7 - 0.65 exp(-(1.5 - lg Re)^2 / 2).
// Tends to 3.7 at both ends; minimum 3.05 at Re = 31.6.
inline double difelice_gamma(double re) {
  const double x = kDiFeliceGammaCentre - std::log10(re);
  return kDiFeliceGammaMax - kDiFeliceGammaDip * std::exp(-0.5 * x * x);
}

// Eq. 11 voidage factor a_f^(2 - gamma) (Di Felice 1994; printed: a_f^2 a_f^(1-gamma)).
// Equals 1 for a_f = 1 (one-way coupling).
inline double difelice_voidage_factor(double voidage, double re) {
  if (voidage == 1.0) return 1.0; // one-way coupling: skip the log10/exp/pow per particle step
  return std::pow(voidage, 2.0 - difelice_gamma(re));
}

// --- Schiller & Naumann (1933) ------------------------------------------------------------------
constexpr double kSchillerNaumannA = 0.15;
constexpr double kSchillerNaumannExponent = 0.687;
constexpr double kSchillerNaumannNewton = 0.44; // constant C_D above Re = 1000
constexpr double kSchillerNaumannMaxRe = 1000.0;

// Schiller & Naumann (1933): C_D = 24/Re (1 + 0.15 Re^0.687) for Re < 1000, 0.44 above.
inline double schiller_naumann_cd(double re) {
  if (re >= kSchillerNaumannMaxRe) return kSchillerNaumannNewton;
  // Re^0.687 as exp(0.687 ln Re): the same value, 1.5x faster than std::pow here.
  const double re_pow = std::exp(kSchillerNaumannExponent * std::log(re));
  return kStokesDragConstant / re * (1.0 + kSchillerNaumannA * re_pow);
}

// --- Hoelzer & Sommerfeld (2008), Powder Technol. 184:361 ---------------------------------------
constexpr double kHoelzerLengthwise = 8.0;
constexpr double kHoelzerSphericity = 16.0;
constexpr double kHoelzerIntermediate = 3.0;
constexpr double kHoelzerNewton = 0.42;
constexpr double kHoelzerNewtonExponent = 0.4;
constexpr double kHoelzerNewtonShapePower = 0.2;

// The factors of eq. 14 that depend on the sphericity phi alone: constant for a particle shape,
// so a caller holding a shape computes them once and spares three pow calls per evaluation.
struct HoelzerSommerfeldShapeTerms {
  double viscous;       // 16 / sqrt(phi)
  double intermediate;  // 3 / phi^0.75
  double newton;        // 0.42 10^(0.4 (-log10 phi)^0.2)
};

inline HoelzerSommerfeldShapeTerms hoelzer_sommerfeld_shape_terms(double phi) {
  return {kHoelzerSphericity / std::sqrt(phi), kHoelzerIntermediate / std::pow(phi, 0.75),
          kHoelzerNewton *
              std::pow(10.0, kHoelzerNewtonExponent * std::pow(std::fmax(0.0, -std::log10(phi)),
                                                               kHoelzerNewtonShapePower))}; // phi <= 1
}

// Eq. 14 (Hoelzer & Sommerfeld 2008): C_D(Re, phi, phi_perp, phi_par), published form.
// C_D = 8/(Re sqrt phi_par) + 16/(Re sqrt phi) + 3/(sqrt(Re) phi^0.75)
//       + 0.42 10^(0.4 (-log10 phi)^0.2) / phi_perp   (the paper prints phi_perp in the first term)
// Re on the volume-equivalent diameter; phi sphericity, phi_perp crosswise, phi_par lengthwise.
inline double hoelzer_sommerfeld_cd(double re, const HoelzerSommerfeldShapeTerms& shape,
                                    double phi_perp, double phi_par) {
  return kHoelzerLengthwise / (re * std::sqrt(phi_par)) + shape.viscous / re +
         shape.intermediate / std::sqrt(re) + shape.newton / phi_perp;
}

inline double hoelzer_sommerfeld_cd(double re, double phi, double phi_perp, double phi_par) {
  return hoelzer_sommerfeld_cd(re, hoelzer_sommerfeld_shape_terms(phi), phi_perp, phi_par);
}

// --- forces -------------------------------------------------------------------------------------

// F = 1/2 rho C_D (pi d^2/4) |u| u for one particle of diameter d_o (shared by the laws below).
inline Vec3 drag_from_cd(double cd, const Vec3& slip, double slip_speed, double d_o, double rho_f) {
  return (0.125 * kPi * rho_f * d_o * d_o * cd * slip_speed) * slip;
}

// Eq. 11 (Di Felice 1994): F = 1/8 pi rho C_D(Re) d^2 a_f^(2-gamma) |u| u, Re = rho d a_f |u| / mu.
inline Vec3 difelice_drag_force(const Vec3& slip, double d, double rho_f, double mu_f,
                                double voidage = 1.0, double alpha = 1.0) {
  const double u = norm(slip);
  if (u == 0.0) return {0.0, 0.0, 0.0};
  const double d_o = cg_original_diameter(d, alpha);
  const double re = particle_reynolds(rho_f, u, d_o, mu_f, voidage);
  const double cd = difelice_cd(re) * difelice_voidage_factor(voidage, re);
  return cg_force_scale(alpha) * drag_from_cd(cd, slip, u, d_o, rho_f);
}

// Schiller & Naumann (1933) drag force 1/8 pi rho C_D d^2 |u| u (no voidage correction).
inline Vec3 schiller_naumann_drag_force(const Vec3& slip, double d, double rho_f, double mu_f,
                                        double alpha = 1.0) {
  const double u = norm(slip);
  if (u == 0.0) return {0.0, 0.0, 0.0};
  const double d_o = cg_original_diameter(d, alpha);
  const double re = particle_reynolds(rho_f, u, d_o, mu_f);
  return cg_force_scale(alpha) * drag_from_cd(schiller_naumann_cd(re), slip, u, d_o, rho_f);
}

// Eq. 14 drag force on a non-spherical particle; d_v volume-equivalent diameter, C_D referred to
// the volume-equivalent sphere's cross-section pi d_v^2/4 (as Hoelzer & Sommerfeld define it).
inline Vec3 hoelzer_sommerfeld_drag_force(const Vec3& slip, double d_v, double rho_f, double mu_f,
                                          const HoelzerSommerfeldShapeTerms& shape,
                                          double phi_perp, double phi_par, double alpha = 1.0) {
  const double u = norm(slip);
  if (u == 0.0) return {0.0, 0.0, 0.0};
  const double d_o = cg_original_diameter(d_v, alpha);
  const double re = particle_reynolds(rho_f, u, d_o, mu_f);
  const double cd = hoelzer_sommerfeld_cd(re, shape, phi_perp, phi_par);
  return cg_force_scale(alpha) * drag_from_cd(cd, slip, u, d_o, rho_f);
}

inline Vec3 hoelzer_sommerfeld_drag_force(const Vec3& slip, double d_v, double rho_f, double mu_f,
                                          double phi, double phi_perp, double phi_par,
                                          double alpha = 1.0) {
  return hoelzer_sommerfeld_drag_force(slip, d_v, rho_f, mu_f, hoelzer_sommerfeld_shape_terms(phi),
                                       phi_perp, phi_par, alpha);
}

// --- choice of law by name (one table: parsers list the valid names from it) --------------------
enum class DragLaw { DiFelice, SchillerNaumann, HoelzerSommerfeld };

struct DragLawName {
  const char* name;
  DragLaw law;
};
// "holzer_sommerfeld": the name LIGGGHTS/CFDEM users know (ASCII for Hoelzer).
constexpr DragLawName kDragLawNames[] = {{"difelice", DragLaw::DiFelice},
                                         {"schiller_naumann", DragLaw::SchillerNaumann},
                                         {"holzer_sommerfeld", DragLaw::HoelzerSommerfeld}};

// The name of a law as users type it (kDragLawNames).
inline const char* drag_law_name(DragLaw law) {
  for (const DragLawName& entry : kDragLawNames)
    if (entry.law == law) return entry.name;
  return "?";
}

// Spherical drag force by law (voidage only used by Di Felice). Hoelzer-Sommerfeld on a sphere:
// phi = phi_perp = phi_par = 1 exactly, i.e. C_D = 24/Re + 3/sqrt(Re) + 0.42.
inline Vec3 drag_force(DragLaw law, const Vec3& slip, double d, double rho_f, double mu_f,
                       double alpha = 1.0, double voidage = 1.0) {
  switch (law) {
  case DragLaw::SchillerNaumann:
    return schiller_naumann_drag_force(slip, d, rho_f, mu_f, alpha);
  case DragLaw::HoelzerSommerfeld:
    return hoelzer_sommerfeld_drag_force(slip, d, rho_f, mu_f, 1.0, 1.0, 1.0, alpha);
  case DragLaw::DiFelice:
  default:
    return difelice_drag_force(slip, d, rho_f, mu_f, voidage, alpha);
  }
}

} // namespace erodem::physics
