// foam2h5's fallback vorticity (Gauss gradient on triangulated cell faces) against the analytic
// curl of a linear velocity U = a + B x: curl U = (B32 - B23, B13 - B31, B21 - B12), constant;
// the Gauss gradient is exact for linear fields on closed polyhedra (divergence theorem).
#include <gtest/gtest.h>

#include <cmath>

#include "field_data.h"
#include "test_support.h"
#include "vorticity.h"

namespace erodem::field {
namespace {

TEST(Vorticity, CurlOfLinearFieldOnTheBendMesh) {
  FieldData d = read_field_h5(test::kBend90Field);
  const test::LinearField lin;
  test::set_linear_fields(d, lin);
  const FieldArray w = foam2h5::compute_vorticity(d.mesh, *d.find("U"));
  const auto& B = lin.B;
  const Vec3 curl{B[2][1] - B[1][2], B[0][2] - B[2][0], B[1][0] - B[0][1]};
  const double scale = std::hypot(curl[0], curl[1], curl[2]);
  double worst_cell = 0, worst_point = 0;
  for (std::int64_t c = 0; c < d.mesh.n_cells(); ++c)
    for (int k = 0; k < 3; ++k)
      worst_cell = std::max(worst_cell, std::fabs(w.cell[3 * c + k] - curl[k]));
  for (std::int64_t p = 0; p < d.mesh.n_points(); ++p)
    for (int k = 0; k < 3; ++k)
      worst_point = std::max(worst_point, std::fabs(w.point[3 * p + k] - curl[k]));
  EXPECT_LT(worst_cell / scale, 1e-9);
  EXPECT_LT(worst_point / scale, 1e-9); // a constant field averages to itself
  EXPECT_EQ(w.units, "1/s");
}

} // namespace
} // namespace erodem::field
