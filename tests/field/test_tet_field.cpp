// FrozenField on a real small bend mesh (bend90 fixture: blockMesh O-grid, 3,696 hex cells, a
// 90-degree arc with non-planar wall faces), with analytic linear fields written onto it.
// Reference values are the analytic fields themselves: piecewise-linear interpolation on a
// conforming tet decomposition reproduces any linear field exactly (up to round-off).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <thread>

#include "field_data.h"
#include "frozen_field.h"
#include "physics/constants.h"
#include "tet_field.h"
#include "test_support.h"

namespace erodem::field {
namespace {

using physics::kPi;
using test::LinearField;

constexpr int kRandomPoints = 10000;
constexpr double kRelTol = 1e-9; // issue 2: "reproduces it to 1e-9 relative"

double rel_err(const Vec3& got, const Vec3& want) {
  const double d = std::hypot(got[0] - want[0], got[1] - want[1], got[2] - want[2]);
  return d / std::hypot(want[0], want[1], want[2]);
}

class Bend90 : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    data_ = new FieldData(read_field_h5(test::kBend90Field));
    test::set_linear_fields(*data_, LinearField{});
    path_ = new std::string(test::scratch_path("bend90_linear.h5"));
    write_field_h5(*path_, *data_);
    field_ = FrozenField::load(*path_).release();
  }
  static void TearDownTestSuite() {
    delete field_;
    delete data_;
    std::filesystem::remove(*path_);
    delete path_;
  }
  static const TetField& tets() { return dynamic_cast<const TetField&>(*field_); }
  static FieldData* data_;
  static std::string* path_;
  static FrozenField* field_;
};
FieldData* Bend90::data_ = nullptr;
std::string* Bend90::path_ = nullptr;
FrozenField* Bend90::field_ = nullptr;

TEST_F(Bend90, MeshMatchesOpenFOAM) {
  // blockMesh's own report for the fixture (log.blockMesh): 4205 points, 3696 cells, 11556 faces
  // of which 10620 internal; patches inlet 132, outlet 132, walls 672 faces.
  const FieldMesh& m = data_->mesh;
  EXPECT_EQ(m.n_points(), 4205);
  EXPECT_EQ(m.n_cells(), 3696);
  EXPECT_EQ(m.n_faces(), 11556);
  std::int64_t internal = 0;
  std::vector<int> per_patch(m.patch_names.size(), 0);
  for (std::int64_t f = 0; f < m.n_faces(); ++f) {
    if (m.neighbour[f] >= 0)
      ++internal;
    else
      ++per_patch[m.face_patch[f]];
  }
  EXPECT_EQ(internal, 10620);
  ASSERT_EQ(m.patch_names, (std::vector<std::string>{"inlet", "outlet", "walls"}));
  EXPECT_EQ(per_patch, (std::vector<int>{132, 132, 672}));
}

TEST_F(Bend90, CellCentresAndVolumesMatchOpenFOAM) {
  // OpenFOAM's postProcess -func writeCellCentres / writeCellVolumes (run by the fixture script)
  // are the independent reference. Points pass through VTK as float32 (~1e-8 m here).
  const std::vector<double> C =
      test::read_foam_internal_field(test::kBend90Dir + "/reference/C", 3);
  const std::vector<double> V =
      test::read_foam_internal_field(test::kBend90Dir + "/reference/V", 1);
  const FieldMesh& m = data_->mesh;
  ASSERT_EQ(static_cast<std::int64_t>(C.size()), 3 * m.n_cells());
  ASSERT_EQ(static_cast<std::int64_t>(V.size()), m.n_cells());
  double max_dc = 0, max_dv = 0;
  for (std::int64_t c = 0; c < m.n_cells(); ++c) {
    for (int k = 0; k < 3; ++k)
      max_dc = std::max(max_dc, std::fabs(C[3 * c + k] - m.cell_centres[3 * c + k]));
    max_dv = std::max(max_dv, std::fabs(V[c] - m.cell_volumes[c]) / V[c]);
  }
  EXPECT_LT(max_dc, 1e-7); // [m], cells are ~3 mm
  EXPECT_LT(max_dv, 1e-5);
}

TEST_F(Bend90, LinearFieldReproducedAtRandomInteriorPoints) {
  const LinearField lin;
  const auto pts = test::random_interior_points(data_->mesh, kRandomPoints, 42);
  double worst_u = 0, worst_w = 0, worst_k = 0, worst_e = 0;
  int outside = 0;
  for (const Vec3& x : pts) {
    Hint h = kNoHint;
    GasSample s;
    if (field_->sample(x, h, s) != Location::Inside) {
      ++outside;
      continue;
    }
    worst_u = std::max(worst_u, rel_err(s.U, lin.U(x)));
    worst_w = std::max(worst_w, rel_err(s.vorticity, lin.vorticity(x)));
    worst_k = std::max(worst_k, std::fabs(s.k - lin.k(x)) / std::fabs(lin.k(x)));
    worst_e = std::max(worst_e, std::fabs(s.epsilon - lin.epsilon(x)) / std::fabs(lin.epsilon(x)));
  }
  EXPECT_EQ(outside, 0);
  EXPECT_LT(worst_u, kRelTol);
  EXPECT_LT(worst_w, kRelTol);
  EXPECT_LT(worst_k, kRelTol);
  EXPECT_LT(worst_e, kRelTol);
  EXPECT_TRUE(field_->has_vorticity());
}

TEST_F(Bend90, MeshPointsAndCellCentresAreInsideWithTheirValues) {
  // Points exactly on tet faces/edges/vertices, including wall points on the boundary.
  const FieldMesh& m = data_->mesh;
  const FieldArray& U = *data_->find("U");
  for (std::int64_t p = 0; p < m.n_points(); ++p) {
    const Vec3 x = test::row(m.points, p);
    Hint h = kNoHint;
    GasSample s;
    ASSERT_EQ(field_->sample(x, h, s), Location::Inside) << "mesh point " << p;
    ASSERT_LT(rel_err(s.U, test::row(U.point, p)), kRelTol) << "mesh point " << p;
  }
  for (std::int64_t c = 0; c < m.n_cells(); ++c) {
    Hint h = kNoHint;
    GasSample s;
    ASSERT_EQ(field_->sample(test::row(m.cell_centres, c), h, s), Location::Inside);
    ASSERT_LT(rel_err(s.U, test::row(U.cell, c)), kRelTol) << "cell " << c;
    ASSERT_EQ(tets().cell_of(h), c);
  }
}

// A particle-like path: a helix winding through the inlet leg and the bend, each step a small
// fraction of a cell (cells are ~1.5-3 mm; steps 0.2 mm).
std::vector<Vec3> helix_path(int n) {
  std::vector<Vec3> path;
  const double R = 0.06, r = 0.012;
  for (int i = 0; i < n; ++i) {
    const double s = 1e-3 + 0.2e-3 * i; // arc length along the centreline [m]
    const double phi = 2.0 * s / r;     // winding angle (0.4 mm per step along the wall)
    const double leg = 0.04;
    const double u = r * std::cos(phi), v = r * std::sin(phi); // u along z, v radial
    if (s < leg) {
      path.push_back({R + v, -leg + s, u});
    } else {
      const double th = std::min((s - leg) / R, kPi / 2 * 0.999);
      path.push_back({(R + v) * std::cos(th), (R + v) * std::sin(th), u});
    }
  }
  return path;
}

TEST_F(Bend90, HintedWalkAgreesWithColdSearch) {
  const auto path = helix_path(600);
  Hint hint = kNoHint;
  int identical_tets = 0;
  for (const Vec3& x : path) {
    GasSample hinted, cold;
    Hint cold_hint = kNoHint;
    ASSERT_EQ(field_->sample(x, hint, hinted), Location::Inside);
    ASSERT_EQ(field_->sample(x, cold_hint, cold), Location::Inside);
    if (hint == cold_hint) ++identical_tets;
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(hinted.U[k], cold.U[k], 1e-12 * std::fabs(cold.U[k]) + 1e-12);
      EXPECT_NEAR(hinted.vorticity[k], cold.vorticity[k],
                  1e-12 * std::fabs(cold.vorticity[k]) + 1e-12);
    }
    EXPECT_NEAR(hinted.k, cold.k, 1e-12 * std::fabs(cold.k));
  }
  // Generic points never sit on a shared face, so both searches find the very same tet.
  EXPECT_EQ(identical_tets, static_cast<int>(path.size()));
}

TEST_F(Bend90, PointsOutsideTheGasAreOutsideWithZeroStateAndKeepTheHint) {
  // Pipe radius 0.02 m, bend radius 0.06 m about z, inlet plane y = -0.04, outlet plane x = 0.
  const double c45 = std::cos(kPi / 4);
  const std::vector<Vec3> outside = {
      {0.06 + 0.0205, -0.02, 0.0},                         // beyond the wall of the inlet leg
      {0.06, -0.02, 0.0205},                               // beyond the wall, +z side
      {(0.06 - 0.0205) * c45, (0.06 - 0.0205) * c45, 0.0}, // inside of the bend, past the wall
      {(0.06 + 0.0205) * c45, (0.06 + 0.0205) * c45, 0.0}, // outside of the bend, past the wall
      {0.06, -0.0401, 0.0},                                // beyond the inlet
      {-0.0001, 0.06, 0.0},                                // beyond the outlet
      {1.0, 1.0, 1.0},                                     // far outside the bounding box
      {0.0, 0.0, 0.0}, // bend centre: in the box, not in the pipe
  };
  // Start each from a valid hint near the wall, so the walk leaves through the boundary.
  Hint start = kNoHint;
  GasSample s;
  ASSERT_EQ(field_->sample({0.06 + 0.019, -0.02, 0.0}, start, s), Location::Inside);
  for (const Vec3& x : outside) {
    Hint h = start;
    GasSample out;
    out.U = {1, 1, 1};
    out.k = 1;
    EXPECT_EQ(field_->sample(x, h, out), Location::Outside) << x[0] << " " << x[1] << " " << x[2];
    EXPECT_EQ(h, start);
    EXPECT_EQ(out.U, (Vec3{0, 0, 0}));
    EXPECT_EQ(out.vorticity, (Vec3{0, 0, 0}));
    EXPECT_EQ(out.k, 0.0);
    EXPECT_EQ(out.epsilon, 0.0);
    Hint cold = kNoHint;
    EXPECT_EQ(field_->sample(x, cold, out), Location::Outside);
    EXPECT_EQ(cold, kNoHint);
  }
  // Just inside the same walls is inside.
  for (const Vec3& x :
       std::vector<Vec3>{{0.06 + 0.0195, -0.02, 0.0}, {0.06, -0.0399, 0.0}, {0.0001, 0.06, 0.0}}) {
    Hint h = kNoHint;
    EXPECT_EQ(field_->sample(x, h, s), Location::Inside);
  }
}

TEST_F(Bend90, FarHintStillFindsThePoint) {
  // Hint at the inlet, point at the outlet: the walk gives up (step limit or the bend's inner
  // wall) and the global search must take over, with the same answer as a cold search.
  Hint h = kNoHint;
  GasSample s, cold;
  ASSERT_EQ(field_->sample({0.06, -0.039, 0.0}, h, s), Location::Inside);
  const Vec3 far{0.001, 0.06, 0.005};
  Hint c = kNoHint;
  ASSERT_EQ(field_->sample(far, h, s), Location::Inside);
  ASSERT_EQ(field_->sample(far, c, cold), Location::Inside);
  EXPECT_EQ(h, c);
  EXPECT_EQ(s.U, cold.U);
  EXPECT_LT(rel_err(s.U, LinearField{}.U(far)), kRelTol);
}

TEST_F(Bend90, InvalidHintFallsBackToGlobalSearch) {
  const Vec3 x{0.06, -0.02, 0.001};
  for (Hint bad : {Hint{-5}, Hint{tets().n_tets()}, Hint{1} << 40}) {
    Hint h = bad;
    GasSample s;
    ASSERT_EQ(field_->sample(x, h, s), Location::Inside);
    EXPECT_LT(rel_err(s.U, LinearField{}.U(x)), kRelTol);
  }
}

TEST_F(Bend90, ConcurrentSamplingMatchesSerial) {
  // Two threads, each following its own particle paths with its own hints, must reproduce the
  // serial results bit for bit (sample() is const and keeps no shared mutable state).
  constexpr int kPaths = 64, kSteps = 200;
  std::vector<std::vector<Vec3>> paths;
  const auto starts = test::random_interior_points(data_->mesh, kPaths, 7);
  for (int p = 0; p < kPaths; ++p) {
    std::vector<Vec3> path;
    Vec3 x = starts[p];
    for (int s = 0; s < kSteps; ++s) {
      path.push_back(x);
      x[0] += 2e-5 * std::sin(0.1 * s + p); // 20 um steps, wandering
      x[1] += 2e-5 * std::cos(0.07 * s + p);
      x[2] += 1e-5 * std::sin(0.05 * s);
    }
    paths.push_back(path);
  }
  auto run = [&](int first, int stride, std::vector<std::vector<GasSample>>& out) {
    for (int p = first; p < kPaths; p += stride) {
      Hint h = kNoHint;
      for (int s = 0; s < kSteps; ++s)
        field_->sample(paths[p][s], h, out[p][s]);
    }
  };
  std::vector<std::vector<GasSample>> serial(kPaths, std::vector<GasSample>(kSteps));
  std::vector<std::vector<GasSample>> threaded(kPaths, std::vector<GasSample>(kSteps));
  run(0, 1, serial);
  std::thread t0(run, 0, 2, std::ref(threaded)), t1(run, 1, 2, std::ref(threaded));
  t0.join();
  t1.join();
  for (int p = 0; p < kPaths; ++p)
    for (int s = 0; s < kSteps; ++s) {
      ASSERT_EQ(serial[p][s].U, threaded[p][s].U) << "path " << p << " step " << s;
      ASSERT_EQ(serial[p][s].vorticity, threaded[p][s].vorticity);
      ASSERT_EQ(serial[p][s].k, threaded[p][s].k);
      ASSERT_EQ(serial[p][s].epsilon, threaded[p][s].epsilon);
    }
}

TEST_F(Bend90, GasPropertiesAndBounds) {
  // transportProperties of the fixture: nu = 1.5e-5 m2/s, rho = 1.2 kg/m3 -> mu = 1.8e-5 Pa s.
  EXPECT_DOUBLE_EQ(field_->density(), 1.2);
  EXPECT_NEAR(field_->viscosity(), 1.8e-5, 1e-18);
  // Box of the fixture geometry: x in [0, 0.08], y in [-0.04, 0.08], z in [-0.02, 0.02].
  EXPECT_NEAR(field_->bounds_min()[1], -0.04, 1e-8);
  EXPECT_NEAR(field_->bounds_max()[0], 0.08, 1e-8);
  EXPECT_NEAR(field_->bounds_max()[2], 0.02, 1e-8);
  EXPECT_EQ(field_->n_cells(), 3696);
  EXPECT_NE(field_->source().find("bend90_linear.h5"), std::string::npos);
}

} // namespace
} // namespace erodem::field
