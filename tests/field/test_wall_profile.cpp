// Wall cells of the frozen field (TetField::wall_point) and the wall-function mean velocity
// (sample_wall_profile) on a channel of hex cells between two walls y = 0 and y = 2h: wall
// distances against the exact distance to the plane, normals, and the profile against Spalding's
// law solved here by bisection (Spalding, J. Appl. Mech. 28 (1961) 455; kappa 0.41, E 9.8).
#include <gtest/gtest.h>

#include <cmath>

#include "test_support.h"
#include "tet_field.h"
#include "wall_profile.h"

namespace erodem::field {
namespace {

constexpr double kH = 0.01;

// Box 2 x 2 x 2 cells of kH, U = (1, 0, 0) everywhere (the points too: no no-slip, so the profile
// alone brings U to 0), k = 0.015; only the y faces are walls (`walls`), x and z are `sides`.
FieldData channel() {
  FieldData d = test::box_field(2, kH);
  FieldMesh& m = d.mesh;
  m.patch_names = {"walls", "sides"};
  for (std::int64_t f = 0; f < m.n_faces(); ++f) {
    if (m.neighbour[f] >= 0) continue;
    bool y_face = true;  // all points of a y face share y
    const double y0 = m.points[3 * m.face_points[m.face_offsets[f]] + 1];
    for (std::int64_t i = m.face_offsets[f]; i < m.face_offsets[f + 1]; ++i)
      y_face = y_face && m.points[3 * m.face_points[i] + 1] == y0;
    m.face_patch[f] = y_face ? 0 : 1;
  }
  for (FieldArray& a : d.fields) {
    if (a.name == "U") {
      for (std::size_t i = 0; i < a.cell.size(); ++i) a.cell[i] = i % 3 == 0 ? 1.0 : 0.0;
      for (std::size_t i = 0; i < a.point.size(); ++i) a.point[i] = i % 3 == 0 ? 1.0 : 0.0;
    }
    if (a.name == "k") {
      for (double& v : a.cell) v = 0.015;
      for (double& v : a.point) v = 0.015;
    }
  }
  return d;
}

// u+ of Spalding's y+(u+) by bisection (independent of the library's Newton).
double spalding_u_plus(double y_plus) {
  auto y_of = [](double u) {
    const double ku = 0.41 * u;
    return u + (std::exp(ku) - 1 - ku - ku * ku / 2 - ku * ku * ku / 6) / 9.8;
  };
  double lo = 0, hi = 100;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (y_of(mid) < y_plus ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

TEST(WallProfile, WallDistanceAndNormalInAChannel) {
  const FieldData d = channel();
  ASSERT_NE(d.find("k"), nullptr);
  const TetField f(d, "channel");
  ASSERT_TRUE(f.has_walls());
  EXPECT_EQ(f.n_wall_cells(), 8);  // every cell touches y = 0 or y = 2h
  for (const Vec3& x : {Vec3{0.013, 0.003, 0.006}, Vec3{0.002, 0.0091, 0.019},
                        Vec3{0.011, 0.0004, 0.0102}}) {
    Hint h = kNoHint;
    GasSample s;
    ASSERT_EQ(f.sample(x, h, s), Location::Inside);
    WallPoint w;
    ASSERT_TRUE(f.wall_point(h, x, w));
    EXPECT_NEAR(w.y, x[1], 1e-15) << x[1];
    EXPECT_NEAR(w.normal[1], 1.0, 1e-15);
    EXPECT_NEAR(w.y_centre, 0.5 * kH, 1e-15);
    EXPECT_NEAR(w.k_centre, 0.015, 1e-15);
  }
  const Vec3 top{0.007, 0.0172, 0.004};
  Hint h = kNoHint;
  GasSample s;
  ASSERT_EQ(f.sample(top, h, s), Location::Inside);
  WallPoint w;
  ASSERT_TRUE(f.wall_point(h, top, w));
  EXPECT_NEAR(w.y, 2 * kH - top[1], 1e-15);
  EXPECT_NEAR(w.normal[1], -1.0, 1e-15);
}

TEST(WallProfile, LawOfTheWallWithTheCellValueAsItsMeanContinuousAtTheTop) {
  const FieldData d = channel();
  const TetField f(d, "channel");
  const double u_tau = std::pow(0.09, 0.25) * std::sqrt(0.015);  // C_mu^(1/4) k^(1/2)
  // Mean of u+ over the cell's height h = kH, by the midpoint rule on 20000 intervals.
  const int n = 20000;
  double mean = 0;
  for (int i = 0; i < n; ++i) mean += spalding_u_plus((i + 0.5) / n * kH * u_tau / d.nu) / n;
  for (double y : {1e-6, 1e-4, 5e-4, 0.002, 0.0049, 0.0051, 0.008, 0.0099}) {
    const Vec3 x{0.006, y, 0.013};
    Hint h = kNoHint;
    GasSample s;
    bool wall_cell = false;
    WallPoint w;
    ASSERT_EQ(sample_wall_profile(f, x, h, d.nu, s, &w, &wall_cell), Location::Inside);
    EXPECT_TRUE(wall_cell);
    EXPECT_NEAR(w.height, kH, 1e-15);
    // The blend to the interpolant at the cell's top (1 here): (3 eta^2 - 2 eta) times the gap.
    const double eta = y / kH;
    const double gap = 1.0 - spalding_u_plus(kH * u_tau / d.nu) / mean;
    EXPECT_NEAR(s.U[0], spalding_u_plus(y * u_tau / d.nu) / mean + eta * (3 * eta - 2) * gap, 1e-7)
        << "y = " << y;
    EXPECT_NEAR(s.U[1], 0.0, 1e-15);
  }
  // The cell value (1) is the profile's mean over the cell: the wall cells carry the solve's flow.
  double sampled = 0;
  Hint h = kNoHint;
  for (int i = 0; i < 1000; ++i) {
    GasSample s;
    ASSERT_EQ(sample_wall_profile(f, {0.0137, (i + 0.5) / 1000 * kH, 0.0071}, h, d.nu, s),
              Location::Inside);
    sampled += s.U[0] / 1000;
  }
  EXPECT_NEAR(sampled, 1.0, 1e-4);
  // Continuous at the cell's top (y = kH) with the next cell's interpolant (1).
  Hint ht = kNoHint;
  GasSample below;
  ASSERT_EQ(sample_wall_profile(f, {0.0137, kH * (1 - 1e-9), 0.0071}, ht, d.nu, below),
            Location::Inside);
  EXPECT_NEAR(below.U[0], 1.0, 1e-6);
}

TEST(WallProfile, NoWallPatchNoWallCells) {
  FieldData d = channel();
  d.mesh.patch_names = {"inlet", "sides"};
  const TetField f(d, "no walls");
  EXPECT_FALSE(f.has_walls());
  Hint h = kNoHint;
  GasSample s;
  ASSERT_EQ(f.sample({0.006, 0.001, 0.013}, h, s), Location::Inside);
  WallPoint w;
  EXPECT_FALSE(f.wall_point(h, {0.006, 0.001, 0.013}, w));
  Hint h2 = kNoHint;
  GasSample p;
  ASSERT_EQ(sample_wall_profile(f, {0.006, 0.001, 0.013}, h2, d.nu, p), Location::Inside);
  EXPECT_EQ(p.U[0], s.U[0]);
}

}  // namespace
}  // namespace erodem::field
