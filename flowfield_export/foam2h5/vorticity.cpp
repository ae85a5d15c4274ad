// See vorticity.h. Gauss: grad U = (1/V) sum_tri S_tri (U_a + U_b + U_c)/3, V = (1/3) sum (x_tri -
// x_c) . S_tri, over the closed triangulated cell surface (divergence theorem).
#include "vorticity.h"

#include <array>

#include "physics/vec3.h"

namespace erodem::foam2h5 {
using physics::operator+;
using physics::operator-;
using physics::operator*;
using physics::cross;
using physics::dot;
using physics::Vec3;

field::FieldArray compute_vorticity(const field::FieldMesh& m, const field::FieldArray& U) {
  const std::int64_t nc = m.n_cells(), np = m.n_points(), nf = m.n_faces();
  std::vector<std::array<double, 9>> grad(nc, std::array<double, 9>{}); // G[i*3+j] = dU_j/dx_i
  std::vector<double> vol(nc, 0.0);
  auto pt = [&](std::int64_t p) {
    return Vec3{m.points[3 * p], m.points[3 * p + 1], m.points[3 * p + 2]};
  };
  for (std::int64_t f = 0; f < nf; ++f) {
    const std::int64_t b = m.face_offsets[f], n = m.face_offsets[f + 1] - b;
    const std::int64_t p0 = m.face_points[b];
    for (std::int64_t j = 1; j + 1 < n; ++j) {
      const std::int64_t p1 = m.face_points[b + j], p2 = m.face_points[b + j + 1];
      const Vec3 S = 0.5 * cross(pt(p1) - pt(p0), pt(p2) - pt(p0));
      const Vec3 xc = (1.0 / 3.0) * (pt(p0) + pt(p1) + pt(p2));
      double u[3];
      for (int k = 0; k < 3; ++k)
        u[k] = (U.point[3 * p0 + k] + U.point[3 * p1 + k] + U.point[3 * p2 + k]) / 3.0;
      for (int side = 0; side < 2; ++side) {
        const std::int64_t c = side == 0 ? m.owner[f] : m.neighbour[f];
        if (c < 0) continue;
        const double sign = side == 0 ? 1.0 : -1.0;
        const Vec3 cc{m.cell_centres[3 * c], m.cell_centres[3 * c + 1], m.cell_centres[3 * c + 2]};
        vol[c] += sign * dot(xc - cc, S) / 3.0;
        for (int i = 0; i < 3; ++i)
          for (int k = 0; k < 3; ++k)
            grad[c][3 * i + k] += sign * S[i] * u[k];
      }
    }
  }
  field::FieldArray w;
  w.name = "vorticity";
  w.components = 3;
  w.units = "1/s";
  w.note = "curl U by foam2h5 (Gauss gradient on the cells' triangulated faces)";
  w.cell.resize(3 * nc);
  for (std::int64_t c = 0; c < nc; ++c) {
    const auto& G = grad[c];
    w.cell[3 * c + 0] = (G[3 * 1 + 2] - G[3 * 2 + 1]) / vol[c];
    w.cell[3 * c + 1] = (G[3 * 2 + 0] - G[3 * 0 + 2]) / vol[c];
    w.cell[3 * c + 2] = (G[3 * 0 + 1] - G[3 * 1 + 0]) / vol[c];
  }
  w.point.assign(3 * np, 0.0);
  std::vector<double> weight(np, 0.0);
  for (std::int64_t f = 0; f < nf; ++f)
    for (std::int64_t i = m.face_offsets[f]; i < m.face_offsets[f + 1]; ++i) {
      const std::int64_t p = m.face_points[i];
      for (std::int64_t c : {m.owner[f], m.neighbour[f]}) {
        if (c < 0) continue;
        for (int k = 0; k < 3; ++k)
          w.point[3 * p + k] += w.cell[3 * c + k];
        weight[p] += 1.0;
      }
    }
  for (std::int64_t p = 0; p < np; ++p)
    for (int k = 0; k < 3; ++k)
      w.point[3 * p + k] /= weight[p] > 0 ? weight[p] : 1.0;
  return w;
}

} // namespace erodem::foam2h5
