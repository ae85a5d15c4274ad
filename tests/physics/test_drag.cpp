// Drag coefficients and forces (docs/model.md eqs. 11-14) against hand calculations, the Stokes limit,
// the reference tables schiller_naumann_cd.csv and hoelzer_sommerfeld_cd.csv, and branch points.
#include <gtest/gtest.h>

#include <cmath>

#include "csv_table.h"
#include "physics/drag.h"

using namespace erodem::physics;
using erodem::physics::test::load_reference_table;

namespace {
constexpr double kRhoAir = 1.225;    // kg/m3, paper Table 1
constexpr double kMuAir = 1.7894e-5; // Pa s, paper Table 1

// Speed that gives particle Reynolds number re for diameter d in the paper's air.
double speed_for_re(double re, double d) {
  return re * kMuAir / (kRhoAir * d);
}
} // namespace

TEST(DiFeliceDrag, StokesLimitIsThreePiMuDU) {
  // Stokes (1851): F = 3 pi mu d U. Eq. 13 is exactly 24/Re for Re <= 1, so equal to round-off.
  const double d = 50e-6;
  const double u = speed_for_re(0.01, d);
  const Vec3 f = difelice_drag_force({u, 0.0, 0.0}, d, kRhoAir, kMuAir);
  EXPECT_NEAR(f[0] / (3.0 * kPi * kMuAir * d * u), 1.0, 1e-12);
  EXPECT_EQ(f[1], 0.0);
  EXPECT_EQ(f[2], 0.0);
}

TEST(DiFeliceDrag, DallavalleBranchHandCalculation) {
  // Re = 100: (0.63 + 4.8/10)^2 = 1.11^2 = 1.2321; Re = 4: (0.63 + 2.4)^2 = 9.1809
  EXPECT_NEAR(difelice_cd(100.0), 1.2321, 1e-12);
  EXPECT_NEAR(difelice_cd(4.0), 9.1809, 1e-12);
}

TEST(DiFeliceDrag, PrintedFormJumpsAtReOne) {
  // Eq. 13 as printed is discontinuous: 24/1 = 24 on the left, (0.63 + 4.8)^2 = 29.4849 on the
  // right
  // (+22.9 %). Documented in docs/physics.md; this pins the printed form.
  EXPECT_NEAR(difelice_cd(1.0), 24.0, 1e-12);
  EXPECT_NEAR(difelice_cd(std::nextafter(1.0, 2.0)), 29.4849, 1e-9);
}

TEST(DiFeliceDrag, GammaExponentHandCalculation) {
  // eq. 12 at lg Re = 1.5: 3.7 - 0.65 = 3.05 (the minimum)
  EXPECT_NEAR(difelice_gamma(std::pow(10.0, 1.5)), 3.05, 1e-12);
  // Re = 1: 3.7 - 0.65 exp(-1.125) = 3.7 - 0.65 * 0.3246525 = 3.4889759
  EXPECT_NEAR(difelice_gamma(1.0), 3.4889759, 1e-7);
  // Re = 1000: (1.5 - 3)^2/2 = 1.125 again, symmetric in lg Re about 1.5
  EXPECT_NEAR(difelice_gamma(1000.0), 3.4889759, 1e-7);
}

TEST(DiFeliceDrag, VoidageFactorIsOneForSinglePhaseAndPowerOtherwise) {
  EXPECT_DOUBLE_EQ(difelice_voidage_factor(1.0, 57.0), 1.0);
  // a_f = 0.5 at the gamma minimum: 0.5^(2 - 3.05) = 2^1.05 = 2.0705298
  EXPECT_NEAR(difelice_voidage_factor(0.5, std::pow(10.0, 1.5)), 2.0705298, 1e-7);
}

TEST(DiFeliceDrag, ForceHandCalculationPaperSand) {
  // 150 um sand, 10 m/s slip in the paper's air: Re = 102.68805 (test_reynolds.cpp),
  // C_D = (0.63 + 4.8/10.133511)^2 = (0.63 + 0.4736759)^2 = 1.2181005,
  // F = pi/8 rho d^2 C_D U^2 = 0.3926991 * 1.225 * 2.25e-8 * 1.2181005 * 100 = 1.3184437e-6 N
  const Vec3 f = difelice_drag_force({0.0, 0.0, 10.0}, 150e-6, kRhoAir, kMuAir);
  EXPECT_NEAR(f[2], 1.3184437e-6, 1e-12);
  EXPECT_EQ(f[0], 0.0);
  // force points along the slip u_f - u_p, whatever its direction
  const Vec3 g = difelice_drag_force({-6.0, 8.0, 0.0}, 150e-6, kRhoAir, kMuAir);
  EXPECT_NEAR(g[0], -0.6 * 1.3184437e-6, 1e-12);
  EXPECT_NEAR(g[1], 0.8 * 1.3184437e-6, 1e-12);
}

TEST(DiFeliceDrag, ZeroSlipGivesZeroForce) {
  const Vec3 f = difelice_drag_force({0.0, 0.0, 0.0}, 150e-6, kRhoAir, kMuAir);
  EXPECT_EQ(f[0], 0.0);
  EXPECT_EQ(f[1], 0.0);
  EXPECT_EQ(f[2], 0.0);
}

TEST(SchillerNaumannDrag, MatchesHandTable) {
  const auto t = load_reference_table("schiller_naumann_cd.csv");
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const double re = t.at(i, "Re");
    EXPECT_NEAR(schiller_naumann_cd(re) / t.at(i, "C_D"), 1.0, 1e-8) << "Re = " << re;
  }
}

TEST(SchillerNaumannDrag, StokesLimit) {
  // F / (3 pi mu d U) = 1 + 0.15 Re^0.687 -> 1; at Re = 1e-4: 1 + 0.15 * 1.77e-3 = 1.000266
  const double d = 20e-6;
  const double u = speed_for_re(1e-4, d);
  const Vec3 f = schiller_naumann_drag_force({u, 0.0, 0.0}, d, kRhoAir, kMuAir);
  EXPECT_NEAR(f[0] / (3.0 * kPi * kMuAir * d * u), 1.0, 3e-4);
}

TEST(SchillerNaumannDrag, ContinuousAtReThousandWithinHalfPercent) {
  // 24/1000 (1 + 0.15 * 1000^0.687) = 0.024 * 18.262 = 0.43829 vs 0.44 (0.39 %)
  const double left = schiller_naumann_cd(std::nextafter(1000.0, 0.0));
  const double right = schiller_naumann_cd(1000.0);
  EXPECT_NEAR(left, 0.438288, 1e-6);
  EXPECT_NEAR(right / left, 1.0, 5e-3);
}

TEST(HoelzerSommerfeldDrag, MatchesReferenceTable) {
  const auto t = load_reference_table("hoelzer_sommerfeld_cd.csv");
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const double cd = hoelzer_sommerfeld_cd(t.at(i, "Re"), t.at(i, "phi"), t.at(i, "phi_perp"),
                                            t.at(i, "phi_par"));
    // hand values carry 9 digits, the references-page values 4-5
    const double tol = t.at(i, "source_id") == 0.0 ? 1e-8 : 2e-4;
    EXPECT_NEAR(cd / t.at(i, "C_D"), 1.0, tol) << "row " << i;
  }
}

TEST(HoelzerSommerfeldDrag, FirstTermUsesLengthwiseSphericity) {
  // Only 8/(Re sqrt phi_par) depends on phi_par: at Re = 2, phi_par 1 -> 0.25 adds 8/2 (1/0.5 - 1)
  // = 4.
  const double base = hoelzer_sommerfeld_cd(2.0, 0.9, 0.8, 1.0);
  EXPECT_NEAR(hoelzer_sommerfeld_cd(2.0, 0.9, 0.8, 0.25) - base, 4.0, 1e-12);
  // and only the Newton term depends on phi_perp: 0.42 10^(0.4 (-lg 0.9)^0.2) (1/0.4 - 1/0.8)
  const double newton = 0.42 * std::pow(10.0, 0.4 * std::pow(-std::log10(0.9), 0.2));
  EXPECT_NEAR(hoelzer_sommerfeld_cd(2.0, 0.9, 0.4, 1.0) - base, newton * (2.5 - 1.25), 1e-12);
}

TEST(HoelzerSommerfeldDrag, SphereFollowsStandardDragCurve) {
  // For phi = phi_perp = phi_par = 1 the correlation is 24/Re + 3/sqrt(Re) + 0.42; against the
  // Schiller-Naumann standard curve it stays within 15 % for 0.1 <= Re <= 500 (largest gap -13.9 %
  // near Re = 47; Hoelzer & Sommerfeld report a mean deviation of order 14 % over all shapes).
  // Above Re ~ 600 the 3/sqrt(Re) term keeps it high: +23 % at Re = 1000 (docs/physics.md).
  for (double lg = -1.0; lg <= std::log10(500.0); lg += 0.05) {
    const double re = std::pow(10.0, lg);
    EXPECT_NEAR(hoelzer_sommerfeld_cd(re, 1.0, 1.0, 1.0) / schiller_naumann_cd(re), 1.0, 0.15)
        << "Re = " << re;
  }
  EXPECT_NEAR(hoelzer_sommerfeld_cd(1000.0, 1.0, 1.0, 1.0) / 0.44, 1.2247, 1e-3);
}

TEST(HoelzerSommerfeldDrag, SphereForceEqualsStokesTimesCorrection) {
  // F = pi/8 rho d^2 C_D U^2 with C_D = 24/Re + 3/sqrt(Re) + 0.42 at Re = 4: 6 + 1.5 + 0.42 = 7.92
  const double d = 100e-6;
  const double u = speed_for_re(4.0, d);
  const Vec3 f = hoelzer_sommerfeld_drag_force({0.0, u, 0.0}, d, kRhoAir, kMuAir, 1.0, 1.0, 1.0);
  EXPECT_NEAR(f[1] / (0.125 * kPi * kRhoAir * d * d * u * u), 7.92, 1e-10);
}

TEST(HoelzerSommerfeldDrag, ShapeTermsOnceGiveTheSameCoefficient) {
  // A shape's phi-only factors, computed once, against the hand values (Python as a calculator) and
  // the one-call form.
  const HoelzerSommerfeldShapeTerms t = hoelzer_sommerfeld_shape_terms(0.8);
  EXPECT_NEAR(t.viscous, 16.0 / std::sqrt(0.8), 1e-13);               // 17.888544
  EXPECT_NEAR(t.intermediate, 3.0 / std::pow(0.8, 0.75), 1e-13);     // 3.5465310
  EXPECT_NEAR(t.newton, 0.42 * std::pow(10.0, 0.4 * std::pow(-std::log10(0.8), 0.2)), 1e-13);
  EXPECT_NEAR(t.newton, 0.7482606, 1e-7);
  for (double re : {0.3, 7.0, 400.0})
    EXPECT_NEAR(hoelzer_sommerfeld_cd(re, t, 1.1, 0.7) / hoelzer_sommerfeld_cd(re, 0.8, 1.1, 0.7),
                1.0, 1e-15);
  // The sphere's factors are exact, and the Newton term's slope at phi = 1 is infinite:
  // phi = 0.9999 already moves it by 13 % (issue 10), hence phi = 1 exactly for spheres.
  const HoelzerSommerfeldShapeTerms sphere = hoelzer_sommerfeld_shape_terms(1.0);
  EXPECT_EQ(sphere.viscous, 16.0);
  EXPECT_EQ(sphere.intermediate, 3.0);
  EXPECT_EQ(sphere.newton, 0.42);
  EXPECT_NEAR(hoelzer_sommerfeld_shape_terms(0.9999).newton / 0.42, 1.131, 1e-3);
}

TEST(HoelzerSommerfeldDrag, SphereIs18To23PercentBelowDiFelice) {
  // The claim of issue 10 that makes the shape study run its sphere with Hoelzer-Sommerfeld too:
  // at Re 10-300 the sphere curve 24/Re + 3/sqrt(Re) + 0.42 lies 18-23 % below Di Felice's
  // (0.63 + 4.8/sqrt Re)^2. Hand values: Re = 10: 3.76868 vs 4.61345 (18.3 %); Re = 100: 0.96 vs
  // 1.2321 (22.1 %); Re = 300: 0.67321 vs 0.82288 (18.2 %).
  EXPECT_NEAR(1.0 - hoelzer_sommerfeld_cd(10.0, 1, 1, 1) / difelice_cd(10.0), 0.183109, 1e-6);
  EXPECT_NEAR(1.0 - hoelzer_sommerfeld_cd(100.0, 1, 1, 1) / difelice_cd(100.0), 0.220842, 1e-6);
  EXPECT_NEAR(1.0 - hoelzer_sommerfeld_cd(300.0, 1, 1, 1) / difelice_cd(300.0), 0.181893, 1e-6);
  for (double lg = 1.0; lg <= std::log10(300.0) + 1e-12; lg += 0.01) {
    const double re = std::pow(10.0, lg);
    const double below = 1.0 - hoelzer_sommerfeld_cd(re, 1, 1, 1) / difelice_cd(re);
    EXPECT_GE(below, 0.18) << "Re = " << re;
    EXPECT_LE(below, 0.23) << "Re = " << re;
  }
}

TEST(DragLawTable, NamesMapToLawsAndDispatch) {
  ASSERT_EQ(std::size(kDragLawNames), 3u);
  EXPECT_STREQ(kDragLawNames[0].name, "difelice");
  EXPECT_STREQ(kDragLawNames[1].name, "schiller_naumann");
  EXPECT_STREQ(kDragLawNames[2].name, "holzer_sommerfeld");
  const Vec3 slip{3.0, -1.0, 2.0};
  const Vec3 a = drag_force(DragLaw::SchillerNaumann, slip, 1e-4, kRhoAir, kMuAir);
  const Vec3 b = schiller_naumann_drag_force(slip, 1e-4, kRhoAir, kMuAir);
  const Vec3 c = drag_force(DragLaw::DiFelice, slip, 1e-4, kRhoAir, kMuAir);
  const Vec3 e = difelice_drag_force(slip, 1e-4, kRhoAir, kMuAir);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(a[i], b[i]);
    EXPECT_EQ(c[i], e[i]);
  }
  EXPECT_NE(a[0], c[0]); // the two laws differ at Re ~ 27
  // holzer_sommerfeld on a sphere: exactly the sphere curve phi = phi_perp = phi_par = 1.
  const Vec3 h = drag_force(DragLaw::HoelzerSommerfeld, slip, 1e-4, kRhoAir, kMuAir);
  const Vec3 k = hoelzer_sommerfeld_drag_force(slip, 1e-4, kRhoAir, kMuAir, 1.0, 1.0, 1.0);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(h[i], k[i]);
  EXPECT_STREQ(drag_law_name(DragLaw::HoelzerSommerfeld), "holzer_sommerfeld");
}
