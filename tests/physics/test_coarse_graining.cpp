// Coarse graining (docs/model.md eqs. 30-34) against values worked out by hand, never against the
// code itself:
//  - the coarse particle's Di Felice drag and Saffman-Mei lift from the paper's coarse-particle
//    equations (31-34, with the square eq. 32 drops and the beta eq. 34 leaves unscaled);
//  - every fluid force gives the coarse particle the acceleration of one original particle of
//    diameter d/alpha, and the torque its angular acceleration, the originals' values computed
//    from the plain single-particle equations (no alpha in them).
// Reference tables: coarse_graining_{drag,saffman,acceleration}.csv (formulas in their headers).
#include <gtest/gtest.h>

#include <cmath>

#include "csv_table.h"
#include "physics/buoyancy.h"
#include "physics/coarse_graining.h"
#include "physics/constants.h"
#include "physics/drag.h"
#include "physics/lift.h"
#include "physics/torque.h"

using namespace erodem::physics;
using erodem::physics::test::load_reference_table;

namespace {
constexpr double kRhoAir = 1.225;    // kg/m3, paper Table 1
constexpr double kMuAir = 1.7894e-5; // Pa s, paper Table 1
constexpr double kRhoSand = 2650.0;  // kg/m3
constexpr double kD = 300e-6;        // coarse particle diameter, m
constexpr double kTableTol = 1e-8;   // the tables hold 9 significant digits

// Conditions of coarse_graining_acceleration.csv.
const Vec3 kSlip{5.0, 0.0, 0.0};                // m/s
const Vec3 kVorticity{0.0, 0.0, 900.0};         // 1/s
const Vec3 kRotation{0.0, 0.0, 2500.0};         // 1/s, Re_r <= 32 (Stokes torque)
const Vec3 kFastRotation{1e6, 0.0, 0.0};        // 1/s, Re_r > 32 (Dennis torque)
const Vec3 kGravity{0.0, -9.81, 0.0};           // m/s2

// The coarse particle's mass and moment of inertia: pi d^3/6 rho_p, m d^2/10.
constexpr double kCoarseMass = kRhoSand * kPi * kD * kD * kD / 6.0;
constexpr double kCoarseInertia = kCoarseMass * kD * kD / 10.0;
} // namespace

TEST(CoarseGraining, DiFeliceDragMatchesCoarseEquations31And32) {
  const auto t = load_reference_table("coarse_graining_drag.csv");
  ASSERT_EQ(t.rows.size(), 8u);
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const double alpha = t.at(i, "alpha"), u = t.at(i, "U");
    const Vec3 f = difelice_drag_force({u, 0.0, 0.0}, kD, kRhoAir, kMuAir, 1.0, alpha);
    EXPECT_NEAR(f[0] / t.at(i, "F_N"), 1.0, kTableTol) << "alpha " << alpha << " U " << u;
    EXPECT_EQ(f[1], 0.0);
    EXPECT_EQ(f[2], 0.0);
  }
}

TEST(CoarseGraining, SaffmanMeiMatchesCorrectedEquation34NotThePrintedOne) {
  const auto t = load_reference_table("coarse_graining_saffman.csv");
  ASSERT_EQ(t.rows.size(), 5u);
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const double alpha = t.at(i, "alpha"), u = t.at(i, "U"), w = t.at(i, "W");
    const Vec3 f = saffman_mei_lift_force({u, 0.0, 0.0}, {0.0, 0.0, w}, kD, kRhoAir, kMuAir, alpha);
    EXPECT_NEAR(f[1] / t.at(i, "F_y_N"), 1.0, kTableTol) << "alpha " << alpha;
    EXPECT_EQ(f[0], 0.0);
    EXPECT_EQ(f[2], 0.0);
    // The printed eq. 34 (beta unscaled) is a different force wherever alpha > 1: 7.7 % (alpha 2,
    // Re* 10) to 41 % (alpha 2, Re* 51, where it is sqrt(alpha) too large) in this table.
    if (alpha > 1.0) EXPECT_GT(std::fabs(f[1] / t.at(i, "F_y_printed_N") - 1.0), 0.05) << alpha;
  }
}

TEST(CoarseGraining, EveryFluidForceGivesTheOriginalParticlesAcceleration) {
  const auto t = load_reference_table("coarse_graining_acceleration.csv");
  ASSERT_EQ(t.rows.size(), 18u);
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const int law = static_cast<int>(t.at(i, "law_id"));
    const double alpha = t.at(i, "alpha");
    const auto k = static_cast<std::size_t>(t.at(i, "component"));
    double got = 0.0; // acceleration [m/s2] or angular acceleration [1/s2] of the coarse particle
    switch (law) {
    case 0:
      got = difelice_drag_force(kSlip, kD, kRhoAir, kMuAir, 1.0, alpha)[k] / kCoarseMass;
      break;
    case 1:
      got = difelice_drag_force(kSlip, kD, kRhoAir, kMuAir, 0.7, alpha)[k] / kCoarseMass;
      break;
    case 2:
      got = schiller_naumann_drag_force(kSlip, kD, kRhoAir, kMuAir, alpha)[k] / kCoarseMass;
      break;
    case 3:
      got = hoelzer_sommerfeld_drag_force(kSlip, kD, kRhoAir, kMuAir, 0.9, 0.8, 0.85, alpha)[k] /
            kCoarseMass;
      break;
    case 4:
      got = saffman_mei_lift_force(kSlip, kVorticity, kD, kRhoAir, kMuAir, alpha)[k] / kCoarseMass;
      break;
    case 5:
      got = oesterle_dinh_lift_force(kSlip, kRotation, kD, kRhoAir, kMuAir, alpha)[k] / kCoarseMass;
      break;
    case 6:
      got = buoyancy_force(kGravity, kD, kRhoAir, alpha)[k] / kCoarseMass;
      break;
    // Torque: the rotation is the originals' (alpha times the parcel's spin, coarse_graining.h),
    // so the parcel's angular acceleration is 1/alpha of theirs: alpha x it is the table's.
    case 7:
      got = alpha * rotational_torque(kRotation, kD, kRhoAir, kMuAir, alpha)[k] / kCoarseInertia;
      break;
    case 8:
      got = alpha * rotational_torque(kFastRotation, kD, kRhoAir, kMuAir, alpha)[k] / kCoarseInertia;
      break;
    default:
      FAIL() << "coarse_graining_acceleration.csv: unknown law_id " << law;
    }
    EXPECT_NEAR(got / t.at(i, "expected"), 1.0, kTableTol) << "law " << law << " alpha " << alpha;
  }
}

TEST(CoarseGraining, FrictionCorrection) {
  // eq. 30 (text): f_s* = f_s / sqrt(alpha): 0.4 / sqrt(4) = 0.2
  EXPECT_DOUBLE_EQ(cg_friction_coefficient(0.4, 4.0), 0.2);
  EXPECT_DOUBLE_EQ(cg_friction_coefficient(0.4, 1.0), 0.4);
}
