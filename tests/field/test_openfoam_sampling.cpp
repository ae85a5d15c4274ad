// Slow check on a solved case (issue 2, "OpenFOAM agreement"): at 1,000 random interior points
// of the solved default U-bend, U interpolated by FrozenField agrees with OpenFOAM's own sampling
// (postProcess, `sets` function object, cloud of points, interpolationScheme cellPoint) within
// 0.5 % of the bulk velocity. OpenFOAM is the independent reference here.
// Needs a run made by `erodem-case run` (RUN/foam = the OpenFOAM case, RUN/field.h5):
// ERODEM_SOLVED_RUN, or the one the slow label's fixture makes (tests/support/solved_run.h).
// Excluded from the 0.5 % bound, and reported separately: samples in cells that touch a rim point
// (a mesh point on both the wall and the inlet or outlet). Its value is a convention: VTK's
// cell-to-point averages the wall's no-slip 0 with the open patch's value, OpenFOAM's
// volPointInterpolation gives something close to the open patch's value (measured on the
// default U-bend: 9.3 vs 16.5 m/s at an outlet rim point), so the two interpolants differ
// in those cells by design, not by error.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <numeric>
#include <sstream>

#include "field_data.h"
#include "frozen_field.h"
#include "tet_field.h"
#include "require.h"
#include "solved_run.h"
#include "test_support.h"

namespace erodem::field {
namespace {
namespace fs = std::filesystem;

constexpr int kPoints = 1000;
constexpr double kAgreement = 0.005; // of the bulk velocity (issue 2)

TEST(OpenFOAMSampling, CellPointAgreesWithinHalfAPercentOfBulk) {
  const std::string run = erodem::test::solved_run();
  ERODEM_REQUIRE(fs::exists(run + "/field.h5") && fs::is_directory(run + "/foam"),
                 "no solved run at " << run << " (ctest -L slow makes it, or set ERODEM_SOLVED_RUN)");
  const FieldData data = read_field_h5(run + "/field.h5");
  const auto field = FrozenField::load(run + "/field.h5");
  std::ostringstream tname;
  tname << data.time;

  // A scratch copy of what postProcess needs: system, constant, the exported time's U.
  const std::string dir = test::scratch_path("ofsample");
  fs::remove_all(dir);
  fs::create_directories(dir + "/" + tname.str());
  fs::copy(run + "/foam/system", dir + "/system", fs::copy_options::recursive);
  fs::copy(run + "/foam/constant", dir + "/constant", fs::copy_options::recursive);
  fs::copy(run + "/foam/" + tname.str() + "/U", dir + "/" + tname.str() + "/U");

  const std::vector<Vec3> pts = test::random_interior_points(data.mesh, kPoints, 2026);
  {
    std::ofstream d(dir + "/system/sampleCloud");
    d << std::setprecision(17)
      << "FoamFile { version 2.0; format ascii; class dictionary; object sampleCloud; }\n"
         "functions { cloud { type sets; libs (\"libsampling.so\"); interpolationScheme cellPoint;"
         " setFormat raw; writePrecision 12; fields (U); sets ( pts { type cloud; axis xyz; points "
         "(";
    for (const Vec3& x : pts)
      d << "(" << x[0] << " " << x[1] << " " << x[2] << ")\n";
    d << "); } ); } }\n";
  }
  const std::string cmd = "cd " + dir + " && postProcess -dict system/sampleCloud -time " +
                          tname.str() + " -fields '(U)' > log.sample 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << "postProcess failed: see " << dir << "/log.sample";
  std::ifstream in(dir + "/postProcessing/cloud/" + tname.str() + "/pts_U.xy");
  ASSERT_TRUE(in) << "no sample output in " << dir;

  // Bulk velocity: volume-weighted mean speed over the cells.
  const FieldArray& U = *data.find("U");
  double bulk = 0, volume = 0;
  for (std::int64_t c = 0; c < data.mesh.n_cells(); ++c) {
    bulk +=
        std::hypot(U.cell[3 * c], U.cell[3 * c + 1], U.cell[3 * c + 2]) * data.mesh.cell_volumes[c];
    volume += data.mesh.cell_volumes[c];
  }
  bulk /= volume;

  // Cells touching a rim point (see the file header).
  const FieldMesh& m = data.mesh;
  std::vector<int> touch(m.n_points(), 0); // bit 1: on walls, bit 2: on inlet/outlet
  for (std::int64_t f = 0; f < m.n_faces(); ++f) {
    if (m.face_patch[f] < 0) continue;
    const int bit = m.patch_names[m.face_patch[f]] == "walls" ? 1 : 2;
    for (std::int64_t i = m.face_offsets[f]; i < m.face_offsets[f + 1]; ++i)
      touch[m.face_points[i]] |= bit;
  }
  std::vector<char> rim_cell(m.n_cells(), 0);
  for (std::int64_t f = 0; f < m.n_faces(); ++f)
    for (std::int64_t i = m.face_offsets[f]; i < m.face_offsets[f + 1]; ++i)
      if (touch[m.face_points[i]] == 3) {
        rim_cell[m.owner[f]] = 1;
        if (m.neighbour[f] >= 0) rim_cell[m.neighbour[f]] = 1;
      }
  const auto& tets = dynamic_cast<const TetField&>(*field);

  std::vector<double> dev, rim_dev;
  std::size_t next = 0;
  double x, y, z, ux, uy, uz;
  while (in >> x >> y >> z >> ux >> uy >> uz) {
    // The cloud lists the points OpenFOAM found, in the given order.
    while (next < pts.size() &&
           std::hypot(pts[next][0] - x, pts[next][1] - y, pts[next][2] - z) > 1e-9)
      ++next;
    ASSERT_LT(next, pts.size()) << "sample point (" << x << " " << y << " " << z << ") not matched";
    Hint h = kNoHint;
    GasSample s;
    ASSERT_EQ(field->sample(pts[next], h, s), Location::Inside);
    const double d = std::hypot(s.U[0] - ux, s.U[1] - uy, s.U[2] - uz) / bulk;
    (rim_cell[tets.cell_of(h)] ? rim_dev : dev).push_back(d);
    if (d > kAgreement)
      std::cout << "point (" << x << " " << y << " " << z << ")"
                << (rim_cell[tets.cell_of(h)] ? " [rim cell]" : "") << ": ours (" << s.U[0] << " "
                << s.U[1] << " " << s.U[2] << "), OpenFOAM (" << ux << " " << uy << " " << uz
                << ")\n";
    ++next;
  }
  ASSERT_GE(dev.size() + rim_dev.size(), 0.99 * kPoints) << "OpenFOAM found too few of the points";
  ASSERT_GE(dev.size(), 0.95 * kPoints) << "too many samples in rim cells";
  std::sort(dev.begin(), dev.end());
  const double mean = std::accumulate(dev.begin(), dev.end(), 0.0) / dev.size();
  std::cout << "bulk " << bulk << " m/s; |dU|/U_bulk over " << dev.size() << " points: mean "
            << mean << ", 99th percentile " << dev[dev.size() * 99 / 100] << ", max " << dev.back()
            << "; " << rim_dev.size() << " more in rim cells, max "
            << (rim_dev.empty() ? 0.0 : *std::max_element(rim_dev.begin(), rim_dev.end())) << "\n";
  EXPECT_LT(dev.back(), kAgreement);
  fs::remove_all(dir);
}

} // namespace
} // namespace erodem::field
