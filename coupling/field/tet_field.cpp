// Tetrahedral decomposition, point location (hinted walk + bin-grid search) and linear
// interpolation for the frozen field; see tet_field.h for the why. The decomposition follows the
// idea of OpenFOAM's tetIndices / cellPoint interpolation (cell centre + face triangles); the code
// is ours. Walk: the classic "visibility walk" (cross the face whose barycentric coordinate is
// most negative), bounded in steps because a walk can stall on a non-convex boundary.
#include "tet_field.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <sstream>

#include "physics/vec3.h"

namespace erodem::field {
using physics::operator-;
using physics::cross;
using physics::dot;
using physics::norm;

namespace {

// A tet whose |6V| is below this fraction of (its longest edge)^3 is degenerate (collinear face
// points): its inverse would be meaningless.
constexpr double kDegenerateVolume = 1e-12;

Vec3 mesh_point(const FieldMesh& m, std::int64_t p) {
  return {m.points[3 * p], m.points[3 * p + 1], m.points[3 * p + 2]};
}

} // namespace

TetField::TetField(const FieldData& d, const std::string& origin)
    : bins_(d.mesh.bins), bounds_min_(d.mesh.bounds_min), bounds_max_(d.mesh.bounds_max),
      rho_(d.rho), nu_(d.nu), n_cells_(d.mesh.n_cells()), origin_(origin) {
  const FieldMesh& m = d.mesh;
  const std::int64_t np = m.n_points(), nc = m.n_cells();
  if (np + nc >= std::int64_t{1} << 31)
    throw FieldError(origin + ": mesh too large for 32-bit tet vertex ids");
  build_tets(m);
  n_points_ = np;

  // Value table: mesh points first, then cell centres.
  values_.assign(static_cast<std::size_t>(np + nc), VertexValues{});
  auto fill = [&](const FieldArray* f, int offset) {
    if (!f) return;
    const int nk = f->components;
    for (std::int64_t p = 0; p < np; ++p)
      for (int k = 0; k < nk; ++k)
        values_[p].v[offset + k] = f->point[nk * p + k];
    for (std::int64_t c = 0; c < nc; ++c)
      for (int k = 0; k < nk; ++k)
        values_[np + c].v[offset + k] = f->cell[nk * c + k];
  };
  const FieldArray* vort = d.find("vorticity");
  const FieldArray* k = d.find("k");
  const FieldArray* eps = d.find("epsilon");
  if (vort && vort->components != 3) throw FieldError(origin + ": vorticity must be a vector");
  if ((k && k->components != 1) || (eps && eps->components != 1))
    throw FieldError(origin + ": k and epsilon must be scalars");
  fill(d.find("U"), 0);
  fill(vort, 3);
  fill(k, 6);
  fill(eps, 7);
  has_vorticity_ = vort != nullptr;
  has_turbulence_ = k && eps;
  build_walls(m);

  std::ostringstream s;
  s << origin << " (case " << (d.source_case.empty() ? "?" : d.source_case) << ", time " << d.time
    << ", " << nc << " cells, " << tets_.size() << " tets)";
  source_ = s.str();
}

void TetField::build_tets(const FieldMesh& m) {
  const std::int64_t nf = m.n_faces(), nc = m.n_cells(), np = m.n_points();
  // Cell -> faces (CSR), faces in increasing order within each cell.
  std::vector<std::int64_t> cf_off(nc + 1, 0), cf;
  for (std::int64_t f = 0; f < nf; ++f) {
    ++cf_off[m.owner[f] + 1];
    if (m.neighbour[f] >= 0) ++cf_off[m.neighbour[f] + 1];
  }
  for (std::int64_t c = 0; c < nc; ++c)
    cf_off[c + 1] += cf_off[c];
  cf.resize(cf_off[nc]);
  {
    std::vector<std::int64_t> pos(cf_off.begin(), cf_off.end() - 1);
    for (std::int64_t f = 0; f < nf; ++f) {
      cf[pos[m.owner[f]]++] = f;
      if (m.neighbour[f] >= 0) cf[pos[m.neighbour[f]]++] = f;
    }
  }
  std::int64_t n_tets = 0;
  for (std::int64_t f = 0; f < nf; ++f) {
    const std::int64_t tris = m.face_offsets[f + 1] - m.face_offsets[f] - 2;
    n_tets += tris * (m.neighbour[f] >= 0 ? 2 : 1);
  }
  if (n_tets >= std::int64_t{1} << 31)
    throw FieldError(origin_ + ": mesh too large for 32-bit tet ids");
  tets_.resize(n_tets);
  cell_tets_.assign(nc + 1, 0);
  cell_boxes_.resize(6 * nc);
  // First tet of face f's triangles on the owner (side 0) and neighbour (side 1) side.
  std::vector<std::int32_t> face_first(2 * nf, -1);

  struct EdgeRef {
    std::int64_t a, b; // sorted mesh-point ids of the edge
    std::int32_t tet;
    int face; // local face of the tet (opposite vertex `face`)
    bool operator<(const EdgeRef& o) const { return a != o.a ? a < o.a : b < o.b; }
  };
  std::vector<EdgeRef> edges;
  std::int32_t t = 0;
  for (std::int64_t c = 0; c < nc; ++c) {
    cell_tets_[c] = t;
    const Vec3 centre{m.cell_centres[3 * c], m.cell_centres[3 * c + 1], m.cell_centres[3 * c + 2]};
    double* box = &cell_boxes_[6 * c];
    for (int k = 0; k < 3; ++k)
      box[k] = box[3 + k] = centre[k];
    edges.clear();
    for (std::int64_t i = cf_off[c]; i < cf_off[c + 1]; ++i) {
      const std::int64_t f = cf[i];
      const int side = m.owner[f] == c ? 0 : 1;
      face_first[2 * f + side] = t;
      const std::int64_t* fp = &m.face_points[m.face_offsets[f]];
      const std::int64_t n = m.face_offsets[f + 1] - m.face_offsets[f];
      for (std::int64_t q = 0; q < n; ++q) {
        const Vec3 p = mesh_point(m, fp[q]);
        for (int k = 0; k < 3; ++k) {
          box[k] = std::min(box[k], p[k]);
          box[3 + k] = std::max(box[3 + k], p[k]);
        }
      }
      for (std::int64_t j = 1; j + 1 < n; ++j, ++t) {
        // Fan from the face's first point; reversed on the neighbour side so that every tet
        // (centre, a, b, c) has positive volume when the face normal points out of the owner.
        std::int64_t a = fp[0], b = fp[j], cc = fp[j + 1];
        if (side == 1) std::swap(b, cc);
        Tet& tet = tets_[t];
        tet.v[0] = static_cast<std::int32_t>(np + c);
        tet.v[1] = static_cast<std::int32_t>(a);
        tet.v[2] = static_cast<std::int32_t>(b);
        tet.v[3] = static_cast<std::int32_t>(cc);
        std::fill(std::begin(tet.nb), std::end(tet.nb), -1);
        const Vec3 e1 = mesh_point(m, a) - centre, e2 = mesh_point(m, b) - centre,
                   e3 = mesh_point(m, cc) - centre;
        const Vec3 c23 = cross(e2, e3), c31 = cross(e3, e1), c12 = cross(e1, e2);
        const double det = dot(e1, c23);
        const double len = std::max({norm(e1), norm(e2), norm(e3)});
        if (!(std::fabs(det) > kDegenerateVolume * len * len * len))
          throw FieldError(origin_ + ": cell " + std::to_string(c) + " face " + std::to_string(f) +
                           " gives a degenerate tetrahedron (collinear " +
                           "face points?); this mesh is not supported");
        // Rows of the inverse of the column matrix [e1 e2 e3] are (e2 x e3, e3 x e1, e1 x e2)/det.
        for (int k = 0; k < 3; ++k) {
          tet.origin[k] = centre[k];
          tet.inv[k] = c23[k] / det;
          tet.inv[3 + k] = c31[k] / det;
          tet.inv[6 + k] = c12[k] / det;
        }
        // Faces opposite vertices 1, 2, 3 lie inside the cell: keyed by their mesh-point edge.
        const std::int64_t ev[3][2] = {{b, cc}, {a, cc}, {a, b}};
        for (int k = 0; k < 3; ++k)
          edges.push_back({std::min(ev[k][0], ev[k][1]), std::max(ev[k][0], ev[k][1]), t, k + 1});
      }
    }
    std::sort(edges.begin(), edges.end());
    for (std::size_t i = 0; i < edges.size(); i += 2) {
      if (i + 1 >= edges.size() || edges[i].a != edges[i + 1].a || edges[i].b != edges[i + 1].b ||
          (i + 2 < edges.size() && edges[i + 2].a == edges[i].a && edges[i + 2].b == edges[i].b))
        throw FieldError(origin_ + ": cell " + std::to_string(c) +
                         " is not closed (a face edge is not shared by exactly two faces)");
      tets_[edges[i].tet].nb[edges[i].face] = edges[i + 1].tet;
      tets_[edges[i + 1].tet].nb[edges[i + 1].face] = edges[i].tet;
    }
  }
  cell_tets_[nc] = t;
  // Across mesh faces: triangle j on the owner side meets triangle j on the neighbour side.
  for (std::int64_t f = 0; f < nf; ++f) {
    if (m.neighbour[f] < 0) continue;
    const std::int64_t tris = m.face_offsets[f + 1] - m.face_offsets[f] - 2;
    for (std::int64_t j = 0; j < tris; ++j) {
      const std::int32_t to = face_first[2 * f] + static_cast<std::int32_t>(j);
      const std::int32_t tn = face_first[2 * f + 1] + static_cast<std::int32_t>(j);
      tets_[to].nb[0] = tn;
      tets_[tn].nb[0] = to;
    }
  }
}

inline void TetField::barycentric(const Tet& t, const Vec3& x, std::array<double, 4>& l) const {
  const double dx = x[0] - t.origin[0], dy = x[1] - t.origin[1], dz = x[2] - t.origin[2];
  l[1] = t.inv[0] * dx + t.inv[1] * dy + t.inv[2] * dz;
  l[2] = t.inv[3] * dx + t.inv[4] * dy + t.inv[5] * dz;
  l[3] = t.inv[6] * dx + t.inv[7] * dy + t.inv[8] * dz;
  l[0] = 1.0 - l[1] - l[2] - l[3];
}

std::int64_t TetField::walk(const Vec3& x, std::int64_t start, std::array<double, 4>& l) const {
  std::int64_t t = start;
  for (int step = 0; step < kMaxWalkSteps; ++step) {
    const Tet& tet = tets_[t];
    barycentric(tet, x, l);
    int worst = 0;
    for (int k = 1; k < 4; ++k)
      if (l[k] < l[worst]) worst = k;
    if (l[worst] >= -kTolerance) return t;
    t = tet.nb[worst];
    if (t < 0) return -1; // left through the boundary: outside, or a non-convex detour
  }
  return -1;
}

std::int64_t TetField::locate_cold(const Vec3& x, std::array<double, 4>& l) const {
  std::int64_t ijk[3];
  for (int d = 0; d < 3; ++d) {
    const double s = (x[d] - bins_.origin[d]) / bins_.size[d];
    if (!(s >= -kTolerance && s <= static_cast<double>(bins_.dims[d]) + kTolerance)) return -1;
    ijk[d] =
        std::clamp<std::int64_t>(static_cast<std::int64_t>(std::floor(s)), 0, bins_.dims[d] - 1);
  }
  const std::int64_t b = ijk[0] + bins_.dims[0] * (ijk[1] + bins_.dims[1] * ijk[2]);
  for (std::int64_t i = bins_.offsets[b]; i < bins_.offsets[b + 1]; ++i) {
    const std::int64_t c = bins_.cells[i];
    const double* box = &cell_boxes_[6 * c];
    const double pad = kTolerance * (box[3] - box[0] + box[4] - box[1] + box[5] - box[2]);
    if (x[0] < box[0] - pad || x[1] < box[1] - pad || x[2] < box[2] - pad || x[0] > box[3] + pad ||
        x[1] > box[4] + pad || x[2] > box[5] + pad)
      continue;
    for (std::int32_t t = cell_tets_[c]; t < cell_tets_[c + 1]; ++t) {
      barycentric(tets_[t], x, l);
      if (std::min({l[0], l[1], l[2], l[3]}) >= -kTolerance) return t;
    }
  }
  return -1;
}

std::int64_t TetField::locate(const Vec3& x, Hint hint, std::array<double, 4>& l) const {
  if (hint >= 0 && hint < n_tets()) {
    const std::int64_t t = walk(x, hint, l);
    if (t >= 0) return t;
  }
  return locate_cold(x, l);
}

Location TetField::sample(const Vec3& x, Hint& hint, GasSample& out) const {
  std::array<double, 4> l;
  const std::int64_t t = locate(x, hint, l);
  if (t < 0) {
    out = GasSample{};
    return Location::Outside;
  }
  hint = t;
  const Tet& tet = tets_[t];
  const double* v0 = values_[static_cast<std::size_t>(tet.v[0])].v;
  const double* v1 = values_[static_cast<std::size_t>(tet.v[1])].v;
  const double* v2 = values_[static_cast<std::size_t>(tet.v[2])].v;
  const double* v3 = values_[static_cast<std::size_t>(tet.v[3])].v;
  double r[kValuesPerVertex];
  for (int k = 0; k < kValuesPerVertex; ++k)
    r[k] = l[0] * v0[k] + l[1] * v1[k] + l[2] * v2[k] + l[3] * v3[k];
  out.U = {r[0], r[1], r[2]};
  out.vorticity = {r[3], r[4], r[5]};
  out.k = r[6];
  out.epsilon = r[7];
  return Location::Inside;
}

// k = sum_j lambda_j k_j with lambda_1..3 = rows of inv (x - origin), lambda_0 = 1 - their sum:
// grad k = sum_{j=1..3} (k_j - k_0) row_j.
Vec3 TetField::k_gradient(Hint hint) const {
  if (hint < 0 || hint >= n_tets()) return {0, 0, 0};
  const Tet& tet = tets_[hint];
  constexpr int kK = 6;  // k's slot in VertexValues
  const double k0 = values_[static_cast<std::size_t>(tet.v[0])].v[kK];
  Vec3 g{0, 0, 0};
  for (int j = 1; j < 4; ++j) {
    const double dk = values_[static_cast<std::size_t>(tet.v[j])].v[kK] - k0;
    for (int c = 0; c < 3; ++c) g[c] += dk * tet.inv[3 * (j - 1) + c];
  }
  return g;
}

// Wall cells: the owners of faces on a patch named *wall* (foam2h5's cases: `walls`). Each wall
// face is taken as a plane (centroid, unit normal from its fan area vector); a vertex's distance
// is the smallest over the cell's wall faces of its height above their planes (0 on the wall).
void TetField::build_walls(const FieldMesh& m) {
  std::vector<char> wall_patch(m.patch_names.size(), 0);
  for (std::size_t p = 0; p < m.patch_names.size(); ++p) {
    std::string lower = m.patch_names[p];
    for (auto& ch : lower) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    wall_patch[p] = lower.find("wall") != std::string::npos;
  }
  struct Plane {
    Vec3 centroid, normal;  // normal: unit, into the gas (the owner cell)
  };
  std::vector<std::vector<Plane>> planes;  // per wall cell
  std::vector<std::int32_t> cell_wall(static_cast<std::size_t>(m.n_cells()), -1);
  std::vector<char> on_wall(static_cast<std::size_t>(m.n_points()), 0);
  for (std::int64_t f = 0; f < m.n_faces(); ++f) {
    const std::int32_t patch = m.face_patch[f];
    if (patch < 0 || !wall_patch[static_cast<std::size_t>(patch)]) continue;
    const std::int64_t b = m.face_offsets[f], e = m.face_offsets[f + 1];
    Vec3 centroid{0, 0, 0}, area{0, 0, 0};
    const Vec3 p0 = mesh_point(m, m.face_points[b]);
    for (std::int64_t i = b; i < e; ++i) {
      centroid = physics::operator+(centroid, mesh_point(m, m.face_points[i]));
      on_wall[static_cast<std::size_t>(m.face_points[i])] = 1;
      if (i > b && i + 1 < e)
        area = physics::operator+(area, cross(mesh_point(m, m.face_points[i]) - p0,
                                              mesh_point(m, m.face_points[i + 1]) - p0));
    }
    const double a = norm(area);
    if (!(a > 0)) continue;
    const std::int64_t c = m.owner[f];
    if (cell_wall[c] < 0) {
      cell_wall[c] = static_cast<std::int32_t>(planes.size());
      planes.emplace_back();
      wall_cells_.push_back({{0, 0, 0}, 0.0, 0.0, c});
    }
    // The face normal points out of the owner, i.e. into the wall: the gas side is -normal.
    planes[cell_wall[c]].push_back(
        {physics::operator*(1.0 / static_cast<double>(e - b), centroid),
         physics::operator*(-1.0 / a, area)});
    WallCell& wc = wall_cells_[cell_wall[c]];
    wc.normal = physics::operator+(wc.normal, physics::operator*(-0.5, area));
  }
  if (wall_cells_.empty()) return;
  auto distance = [&](const std::vector<Plane>& ps, const Vec3& x) {
    double d = std::numeric_limits<double>::infinity();
    for (const Plane& p : ps) d = std::min(d, std::max(0.0, dot(x - p.centroid, p.normal)));
    return d;
  };
  tet_wall_.assign(tets_.size(), -1);
  const std::int64_t np = m.n_points();
  for (std::size_t w = 0; w < wall_cells_.size(); ++w) {
    WallCell& wc = wall_cells_[w];
    wc.normal = physics::operator*(1.0 / norm(wc.normal), wc.normal);
    const std::int64_t c = wc.cell;
    const Vec3 centre{m.cell_centres[3 * c], m.cell_centres[3 * c + 1], m.cell_centres[3 * c + 2]};
    wc.y_centre = distance(planes[w], centre);
    for (std::int32_t t = cell_tets_[c]; t < cell_tets_[c + 1]; ++t) {
      WallTet wt{};
      wt.wall_cell = static_cast<std::int32_t>(w);
      for (int j = 0; j < 4; ++j) {
        const std::int64_t v = tets_[t].v[j];
        wt.d[j] = v >= np ? wc.y_centre
                          : (on_wall[static_cast<std::size_t>(v)] ? 0.0
                                                                  : distance(planes[w], mesh_point(m, v)));
      }
      for (double dj : wt.d) wc.height = std::max(wc.height, dj);
      tet_wall_[t] = static_cast<std::int32_t>(wall_tets_.size());
      wall_tets_.push_back(wt);
    }
  }
}

bool TetField::wall_point(Hint hint, const Vec3& x, WallPoint& out) const {
  if (hint < 0 || hint >= static_cast<Hint>(tet_wall_.size())) return false;
  const std::int32_t i = tet_wall_[static_cast<std::size_t>(hint)];
  if (i < 0) return false;
  const WallTet& wt = wall_tets_[static_cast<std::size_t>(i)];
  const WallCell& wc = wall_cells_[static_cast<std::size_t>(wt.wall_cell)];
  std::array<double, 4> l;
  barycentric(tets_[static_cast<std::size_t>(hint)], x, l);
  out.y = std::max(0.0, l[0] * wt.d[0] + l[1] * wt.d[1] + l[2] * wt.d[2] + l[3] * wt.d[3]);
  out.normal = wc.normal;
  out.y_centre = wc.y_centre;
  out.height = wc.height;
  const double* centre = values_[static_cast<std::size_t>(n_points_ + wc.cell)].v;
  out.u_centre = {centre[0], centre[1], centre[2]};
  out.k_centre = centre[6];
  return true;
}

std::int64_t TetField::cell_of(Hint tet) const {
  if (tet < 0 || tet >= n_tets()) return -1;
  const auto it =
      std::upper_bound(cell_tets_.begin(), cell_tets_.end(), static_cast<std::int32_t>(tet));
  return static_cast<std::int64_t>(it - cell_tets_.begin()) - 1;
}

std::size_t TetField::memory_bytes() const {
  return tets_.capacity() * sizeof(Tet) + cell_tets_.capacity() * sizeof(std::int32_t) +
         cell_boxes_.capacity() * sizeof(double) + values_.capacity() * sizeof(VertexValues) +
         (bins_.offsets.capacity() + bins_.cells.capacity()) * sizeof(std::int64_t) +
         tet_wall_.capacity() * sizeof(std::int32_t) + wall_tets_.capacity() * sizeof(WallTet) +
         wall_cells_.capacity() * sizeof(WallCell);
}

std::unique_ptr<FrozenField> FrozenField::load(const std::string& path) {
  const FieldData data = read_field_h5(path);
  return std::make_unique<TetField>(data, path);
}

} // namespace erodem::field
