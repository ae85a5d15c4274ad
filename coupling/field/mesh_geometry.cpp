// Mesh geometry derived from the polyhedral topology: face centres/areas and cell centres/volumes
// by OpenFOAM's decomposition (face: triangles about the point average; cell: pyramids about the
// face-centre average; primitiveMeshFaceCentresAndAreas/CellCentresAndVols in OpenFOAM's docs),
// so cell values sit where OpenFOAM puts them. Also the bounding box and the cell bin grid that
// the locator's global search starts from.
#include <algorithm>
#include <cmath>
#include <ctime>
#include <string>

#include "field_data.h"
#include "physics/vec3.h"

namespace erodem::field {
using physics::operator+;
using physics::operator-;
using physics::operator*;
using physics::cross;
using physics::dot;
using physics::norm;

namespace {

// Bins per cell, on average over the bounding box: one keeps bin lists short (a few cells).
constexpr double kBinsPerCell = 1.0;
constexpr std::int64_t kMaxBins = std::int64_t{1} << 24;

Vec3 point_at(const FieldMesh& m, std::int64_t p) {
  return {m.points[3 * p], m.points[3 * p + 1], m.points[3 * p + 2]};
}

void face_centre_and_area(const FieldMesh& m, std::int64_t f, Vec3& centre, Vec3& area) {
  const std::int64_t b = m.face_offsets[f], e = m.face_offsets[f + 1];
  const std::int64_t n = e - b;
  Vec3 avg{0, 0, 0};
  for (std::int64_t i = b; i < e; ++i)
    avg = avg + point_at(m, m.face_points[i]);
  avg = (1.0 / static_cast<double>(n)) * avg;
  if (n == 3) {
    centre = avg;
    area = 0.5 * cross(point_at(m, m.face_points[b + 1]) - point_at(m, m.face_points[b]),
                       point_at(m, m.face_points[b + 2]) - point_at(m, m.face_points[b]));
    return;
  }
  Vec3 sum_n{0, 0, 0}, sum_ac{0, 0, 0};
  double sum_a = 0;
  for (std::int64_t i = 0; i < n; ++i) {
    const Vec3 p0 = point_at(m, m.face_points[b + i]);
    const Vec3 p1 = point_at(m, m.face_points[b + (i + 1) % n]);
    const Vec3 c = (1.0 / 3.0) * (p0 + p1 + avg);
    const Vec3 nrm = cross(p1 - p0, avg - p0);
    const double a = norm(nrm);
    sum_n = sum_n + nrm;
    sum_a += a;
    sum_ac = sum_ac + a * c;
  }
  centre = sum_a > 0 ? (1.0 / sum_a) * sum_ac : avg;
  area = 0.5 * sum_n;
}

void build_bins(FieldMesh& m) {
  const std::int64_t nc = m.n_cells();
  std::vector<double> box(6 * nc);
  for (std::int64_t c = 0; c < nc; ++c) {
    for (int d = 0; d < 3; ++d) {
      box[6 * c + d] = m.bounds_max[d];
      box[6 * c + 3 + d] = m.bounds_min[d];
    }
  }
  for (std::int64_t f = 0; f < m.n_faces(); ++f) {
    for (std::int64_t i = m.face_offsets[f]; i < m.face_offsets[f + 1]; ++i) {
      const Vec3 p = point_at(m, m.face_points[i]);
      for (std::int64_t c : {m.owner[f], m.neighbour[f]}) {
        if (c < 0) continue;
        for (int d = 0; d < 3; ++d) {
          box[6 * c + d] = std::min(box[6 * c + d], p[d]);
          box[6 * c + 3 + d] = std::max(box[6 * c + 3 + d], p[d]);
        }
      }
    }
  }
  CellBins& g = m.bins;
  const Vec3 ext = m.bounds_max - m.bounds_min;
  const double vol = std::max(ext[0], 1e-30) * std::max(ext[1], 1e-30) * std::max(ext[2], 1e-30);
  const double target = std::min<double>(kMaxBins, std::max(1.0, kBinsPerCell * nc));
  const double h = std::cbrt(vol / target);
  for (int d = 0; d < 3; ++d) {
    g.dims[d] = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(ext[d] / h)));
    g.size[d] = ext[d] > 0 ? ext[d] / static_cast<double>(g.dims[d]) : 1.0;
    g.origin[d] = m.bounds_min[d];
  }
  const std::int64_t nb = g.dims[0] * g.dims[1] * g.dims[2];
  auto range = [&](std::int64_t c, int d, std::int64_t& lo, std::int64_t& hi) {
    lo = static_cast<std::int64_t>(std::floor((box[6 * c + d] - g.origin[d]) / g.size[d]));
    hi = static_cast<std::int64_t>(std::floor((box[6 * c + 3 + d] - g.origin[d]) / g.size[d]));
    lo = std::clamp<std::int64_t>(lo, 0, g.dims[d] - 1);
    hi = std::clamp<std::int64_t>(hi, 0, g.dims[d] - 1);
  };
  g.offsets.assign(nb + 1, 0);
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<std::int64_t> fill;
    if (pass == 1) {
      for (std::int64_t b = 0; b < nb; ++b)
        g.offsets[b + 1] += g.offsets[b];
      g.cells.assign(g.offsets[nb], 0);
      fill.assign(g.offsets.begin(), g.offsets.end() - 1);
    }
    for (std::int64_t c = 0; c < nc; ++c) {
      std::int64_t lo[3], hi[3];
      for (int d = 0; d < 3; ++d)
        range(c, d, lo[d], hi[d]);
      for (std::int64_t k = lo[2]; k <= hi[2]; ++k)
        for (std::int64_t j = lo[1]; j <= hi[1]; ++j)
          for (std::int64_t i = lo[0]; i <= hi[0]; ++i) {
            const std::int64_t b = i + g.dims[0] * (j + g.dims[1] * k);
            if (pass == 0) {
              ++g.offsets[b + 1];
            } else {
              g.cells[fill[b]++] = c;
            }
          }
    }
  }
}

} // namespace

void compute_mesh_geometry(FieldMesh& m) {
  const std::int64_t nf = m.n_faces();
  if (m.points.empty() || m.points.size() % 3 != 0)
    throw FieldError("mesh: points must be a non-empty list of 3-vectors");
  if (static_cast<std::int64_t>(m.face_offsets.size()) != nf + 1 ||
      static_cast<std::int64_t>(m.neighbour.size()) != nf)
    throw FieldError("mesh: face_offsets/neighbour sizes do not match owner");
  const std::int64_t np = m.n_points();
  if (m.face_offsets.empty() || m.face_offsets[0] != 0 ||
      m.face_offsets[nf] != static_cast<std::int64_t>(m.face_points.size()))
    throw FieldError("mesh: face_offsets must start at 0 and end at the size of face_points");
  for (std::int64_t f = 0; f < nf; ++f)
    if (m.face_offsets[f + 1] < m.face_offsets[f])
      throw FieldError("mesh: face_offsets decrease at face " + std::to_string(f));
  for (std::int64_t p : m.face_points)
    if (p < 0 || p >= np)
      throw FieldError("mesh: face point index " + std::to_string(p) + " outside [0, " +
                       std::to_string(np) + ")");
  std::int64_t nc = 0;
  for (std::int64_t f = 0; f < nf; ++f) {
    if (m.owner[f] < 0 || m.neighbour[f] < -1)
      throw FieldError("mesh: face " + std::to_string(f) + " has an invalid owner/neighbour");
    nc = std::max({nc, m.owner[f] + 1, m.neighbour[f] + 1});
  }
  if (nc == 0) throw FieldError("mesh: no cells");

  std::vector<Vec3> fc(nf), fa(nf);
  for (std::int64_t f = 0; f < nf; ++f) {
    if (m.face_offsets[f + 1] - m.face_offsets[f] < 3)
      throw FieldError("mesh: face " + std::to_string(f) + " has fewer than 3 points");
    face_centre_and_area(m, f, fc[f], fa[f]);
  }

  std::vector<Vec3> est(nc, Vec3{0, 0, 0});
  std::vector<int> nfaces(nc, 0);
  for (std::int64_t f = 0; f < nf; ++f) {
    for (std::int64_t c : {m.owner[f], m.neighbour[f]}) {
      if (c < 0) continue;
      est[c] = est[c] + fc[f];
      ++nfaces[c];
    }
  }
  for (std::int64_t c = 0; c < nc; ++c) {
    if (nfaces[c] < 4) throw FieldError("mesh: cell " + std::to_string(c) + " has < 4 faces");
    est[c] = (1.0 / nfaces[c]) * est[c];
  }

  std::vector<Vec3> ctr(nc, Vec3{0, 0, 0});
  std::vector<double> vol(nc, 0.0);
  for (std::int64_t f = 0; f < nf; ++f) {
    for (int side = 0; side < 2; ++side) {
      const std::int64_t c = side == 0 ? m.owner[f] : m.neighbour[f];
      if (c < 0) continue;
      const double sign = side == 0 ? 1.0 : -1.0;
      const double pyr3 = sign * dot(fa[f], fc[f] - est[c]); // 3 x pyramid volume
      ctr[c] = ctr[c] + pyr3 * (0.75 * fc[f] + 0.25 * est[c]);
      vol[c] += pyr3;
    }
  }
  m.cell_centres.resize(3 * nc);
  m.cell_volumes.resize(nc);
  for (std::int64_t c = 0; c < nc; ++c) {
    if (!(vol[c] > 0))
      throw FieldError("mesh: cell " + std::to_string(c) + " has a non-positive volume");
    for (int d = 0; d < 3; ++d)
      m.cell_centres[3 * c + d] = ctr[c][d] / vol[c];
    m.cell_volumes[c] = vol[c] / 3.0;
  }

  m.bounds_min = m.bounds_max = point_at(m, 0);
  for (std::int64_t p = 1; p < m.n_points(); ++p) {
    const Vec3 x = point_at(m, p);
    for (int d = 0; d < 3; ++d) {
      m.bounds_min[d] = std::min(m.bounds_min[d], x[d]);
      m.bounds_max[d] = std::max(m.bounds_max[d], x[d]);
    }
  }
  build_bins(m);
}

std::string utc_now_iso8601() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

} // namespace erodem::field
