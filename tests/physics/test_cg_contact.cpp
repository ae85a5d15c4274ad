// Coarse-grain contact scaling (coupling/physics/coarse_graining.h cg_contact_law) checked by an
// independent integration, in this test, of the linear spring-dashpot wall impact with a Coulomb
// tangential spring (docs/model.md eqs. 6-9): a parcel of mass alpha^3 m with the scaled law against
// one original with the Table 1 law (k_n 2100 N/m, k_t 600 N/m, e 0.8, 150 um sand at 2650 kg/m3),
// at the same impact velocity. Expected ratios (derived in coarse_graining.h): rebound velocity and
// angle equal, contact time alpha, normal and tangential impulse alpha^3, shear work alpha^3 with
// the friction unchanged; with f_s / sqrt(alpha) in gross sliding the tangential impulse and the shear
// work scale as alpha^2.5 (the ratio is measured here, not assumed).
#include <gtest/gtest.h>

#include <cmath>

#include "physics/coarse_graining.h"
#include "physics/contact.h"

using namespace erodem::physics;

namespace {

struct Impact {
  double vn_out, vt_out;  // rebound velocity components (translation only, no spin)
  double contact_time, impulse_n, impulse_t, shear_work;
};

// Point mass on a flat wall, normal spring-dashpot, tangential spring with Coulomb cap (the
// displacement is rescaled to the cap when sliding), RK-free velocity Verlet at 20,000 steps per
// contact. shear_work = - integral F_t . v_t dt while the wall is worked (both signs as SIEM eq. 28's
// first condition): counted when F_t . v_t < 0.
Impact impact(double m, const LinearContactLaw& law, double vn0, double vt0) {
  const double tc = contact_time(law.kn, m, law.eta_n);
  const double dt = tc / 20000;
  double z = 0, x = 0, vz = -std::abs(vn0), vx = vt0, xi = 0;  // overlap = -z
  Impact out{};
  double t = 0;
  auto forces = [&](double zz, double vzz, double vxx, double& fz, double& fx) {
    const double overlap = -zz;
    fz = overlap > 0 ? law.kn * overlap - law.eta_n * vzz : 0;
    if (fz < 0) fz = 0;  // no attraction
    double ft = -law.kt * xi - law.eta_t * vxx;
    const double cap = law.friction * fz;
    if (std::abs(ft) > cap) {
      ft = std::copysign(cap, ft);
      xi = -(ft + law.eta_t * vxx) / law.kt;  // spring held at the Coulomb limit
    }
    fx = ft;
  };
  double fz, fx;
  forces(z, vz, vx, fz, fx);
  do {
    vz += 0.5 * dt * fz / m;
    vx += 0.5 * dt * fx / m;
    z += dt * vz;
    x += dt * vx;
    xi += dt * vx;
    forces(z, vz, vx, fz, fx);
    vz += 0.5 * dt * fz / m;
    vx += 0.5 * dt * fx / m;
    out.impulse_n += fz * dt;
    out.impulse_t += fx * dt;
    if (fx * vx < 0) out.shear_work -= fx * vx * dt;
    t += dt;
  } while (z < 0 && t < 10 * tc);
  out.vn_out = vz;
  out.vt_out = vx;
  out.contact_time = t;
  return out;
}

constexpr double kD = 150e-6, kRho = 2650;
const double kMass = kRho * kPi / 6 * kD * kD * kD;

LinearContactLaw table1(double friction) {
  LinearContactLaw law;
  law.kn = 2100;
  law.kt = 600;
  law.eta_n = damping_from_restitution(0.8, law.kn, kMass);
  law.eta_t = 0;  // the generated script damps the normal direction only
  law.friction = friction;
  return law;
}

} // namespace

TEST(CgContact, ParcelReboundsAsTheOriginalsWithAlphaCubedImpulse) {
  for (double alpha : {2.0, 3.0}) {
    for (double angle_deg : {90.0, 45.0, 20.0}) {  // normal, stick-slip, gross sliding
      const double v = 30, a = angle_deg * kPi / 180;
      const LinearContactLaw orig = table1(0.5);
      const Impact o = impact(kMass, orig, v * std::sin(a), v * std::cos(a));
      const double M = alpha * alpha * alpha * kMass;
      const Impact p = impact(M, cg_contact_law(orig, alpha), v * std::sin(a), v * std::cos(a));
      EXPECT_NEAR(p.vn_out, o.vn_out, 1e-6 * v) << alpha << " " << angle_deg;
      EXPECT_NEAR(p.vt_out, o.vt_out, 1e-6 * v) << alpha << " " << angle_deg;
      EXPECT_NEAR(p.contact_time / o.contact_time, alpha, 1e-3) << alpha << " " << angle_deg;
      EXPECT_NEAR(p.impulse_n / o.impulse_n, alpha * alpha * alpha, 1e-5 * alpha * alpha * alpha);
      if (angle_deg < 90) {
        EXPECT_NEAR(p.impulse_t / o.impulse_t, alpha * alpha * alpha, 1e-4 * alpha * alpha * alpha);
        EXPECT_NEAR(p.shear_work / o.shear_work, alpha * alpha * alpha, 1e-4 * alpha * alpha * alpha);
      }
    }
    // The restitution coefficient stays at Table 1's 0.8 (with the mass-specific form too).
    const LinearContactLaw scaled = cg_contact_law(table1(0.5), alpha);
    const double M = alpha * alpha * alpha * kMass;
    EXPECT_NEAR(restitution_from_damping(scaled.eta_n, scaled.kn, M), 0.8, 1e-12);
    const double gamma_orig = table1(0.5).eta_n / kMass;
    EXPECT_NEAR(cg_mass_specific_damping(gamma_orig, alpha) * M, scaled.eta_n, 1e-12 * scaled.eta_n);
  }
}

TEST(CgContact, PaperFrictionCorrectionLowersShearWorkInGrossSliding) {
  // At 20 degrees and f_s = 0.3 the whole contact slides: F_t = f_s F_n, so the tangential
  // impulse and the shear work carry the factor 1/sqrt(alpha) on top of alpha^3.
  const double alpha = 3, v = 30, a = 20 * kPi / 180;
  const LinearContactLaw orig = table1(0.3);
  const Impact o = impact(kMass, orig, v * std::sin(a), v * std::cos(a));
  const double M = alpha * alpha * alpha * kMass;
  const Impact p = impact(M, cg_contact_law(orig, alpha, CgFriction::PaperSqrtAlpha), v * std::sin(a),
                          v * std::cos(a));
  const double expected = std::pow(alpha, 2.5);
  EXPECT_NEAR(p.impulse_t / o.impulse_t, expected, 0.02 * expected);
  // Shear work = sliding friction times sliding distance: with less friction the parcel slides
  // faster; the measured ratio lies between alpha^2.5 and alpha^3 and below alpha^3.
  EXPECT_LT(p.shear_work / o.shear_work, alpha * alpha * alpha * 0.99);
  EXPECT_GT(p.shear_work / o.shear_work, 0.9 * expected);
  // With the friction unchanged the parcel's rebound equals the original's; with f_s / sqrt(alpha)
  // it leaves with more tangential speed.
  EXPECT_GT(p.vt_out, o.vt_out);
}
