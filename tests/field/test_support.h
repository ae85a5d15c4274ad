// Shared helpers for the field tests: where the bend90 fixture case is, a linear analytic field
// written onto a mesh, random points inside cells, and an OpenFOAM ASCII vector/scalar list reader.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "field_data.h"

namespace erodem::field::test {

inline const std::string kBend90Dir = ERODEM_BEND90_DIR; // made by make_bend90_case.sh
inline const std::string kBend90Field = kBend90Dir + "/field.h5";

// A scratch path unique to this process: ctest runs tests in parallel, and other build trees'
// test runs share /tmp.
inline std::string scratch_path(const std::string& name) {
  return ::testing::TempDir() + "/erodem_field_" + std::to_string(::getpid()) + "_" + name;
}

// U(x) = a + B x [m/s], vorticity = c + D x [1/s], k and epsilon linear scalars: analytic fields
// that piecewise-linear interpolation must reproduce exactly (up to round-off).
struct LinearField {
  Vec3 a{20.0, -15.0, 8.0};
  double B[3][3] = {{40.0, -25.0, 10.0}, {15.0, 30.0, -45.0}, {-20.0, 35.0, 50.0}};
  Vec3 c{-300.0, 120.0, 75.0};
  double D[3][3] = {{900.0, -400.0, 200.0}, {100.0, 700.0, -600.0}, {-500.0, 300.0, 800.0}};
  double k0 = 2.0, eps0 = 50.0;
  Vec3 gk{10.0, -5.0, 7.0}, geps{400.0, 300.0, -200.0};

  Vec3 U(const Vec3& x) const { return affine(a, B, x); }
  Vec3 vorticity(const Vec3& x) const { return affine(c, D, x); }
  double k(const Vec3& x) const { return k0 + gk[0] * x[0] + gk[1] * x[1] + gk[2] * x[2]; }
  double epsilon(const Vec3& x) const {
    return eps0 + geps[0] * x[0] + geps[1] * x[1] + geps[2] * x[2];
  }
  static Vec3 affine(const Vec3& a, const double M[3][3], const Vec3& x) {
    Vec3 r;
    for (int i = 0; i < 3; ++i)
      r[i] = a[i] + M[i][0] * x[0] + M[i][1] * x[1] + M[i][2] * x[2];
    return r;
  }
};

inline Vec3 row(const std::vector<double>& v, std::int64_t i) {
  return {v[3 * i], v[3 * i + 1], v[3 * i + 2]};
}

// Replaces the fields of `d` with the linear field sampled exactly at points and cell centres.
inline void set_linear_fields(FieldData& d, const LinearField& lin) {
  const FieldMesh& m = d.mesh;
  auto make = [&](const char* name, int nk, auto value) {
    FieldArray f;
    f.name = name;
    f.components = nk;
    f.units = expected_units(name);
    for (std::int64_t p = 0; p < m.n_points(); ++p) {
      const auto v = value(row(m.points, p));
      for (int k = 0; k < nk; ++k)
        f.point.push_back(v[k]);
    }
    for (std::int64_t c = 0; c < m.n_cells(); ++c) {
      const auto v = value(row(m.cell_centres, c));
      for (int k = 0; k < nk; ++k)
        f.cell.push_back(v[k]);
    }
    return f;
  };
  d.fields.clear();
  d.fields.push_back(make("U", 3, [&](const Vec3& x) { return lin.U(x); }));
  d.fields.push_back(make("vorticity", 3, [&](const Vec3& x) { return lin.vorticity(x); }));
  d.fields.push_back(make("k", 1, [&](const Vec3& x) { return std::array<double, 1>{lin.k(x)}; }));
  d.fields.push_back(
      make("epsilon", 1, [&](const Vec3& x) { return std::array<double, 1>{lin.epsilon(x)}; }));
}

// Random points strictly inside cells: a random convex combination of a cell's points, pulled
// towards the cell centre (factor <= 0.95) so that it stays inside even for warped faces.
inline std::vector<Vec3> random_interior_points(const FieldMesh& m, int n, unsigned seed) {
  std::vector<std::vector<std::int64_t>> cell_points(m.n_cells());
  for (std::int64_t f = 0; f < m.n_faces(); ++f)
    for (std::int64_t i = m.face_offsets[f]; i < m.face_offsets[f + 1]; ++i)
      for (std::int64_t c : {m.owner[f], m.neighbour[f]})
        if (c >= 0) cell_points[c].push_back(m.face_points[i]);
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<std::int64_t> pick(0, m.n_cells() - 1);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::vector<Vec3> out;
  for (int i = 0; i < n; ++i) {
    const std::int64_t c = pick(rng);
    const Vec3 centre = row(m.cell_centres, c);
    Vec3 q{0, 0, 0};
    double wsum = 0;
    for (std::int64_t p : cell_points[c]) {
      const double w = u01(rng);
      const Vec3 x = row(m.points, p);
      for (int k = 0; k < 3; ++k)
        q[k] += w * x[k];
      wsum += w;
    }
    const double s = 0.95 * u01(rng);
    Vec3 x;
    for (int k = 0; k < 3; ++k)
      x[k] = centre[k] + s * (q[k] / wsum - centre[k]);
    out.push_back(x);
  }
  return out;
}

// Values of an OpenFOAM ASCII `internalField nonuniform List<...> N ( ... )` (vector or scalar).
inline std::vector<double> read_foam_internal_field(const std::string& path, int components) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  const std::size_t at = text.find("internalField");
  std::size_t open = text.find('(', at);
  std::istringstream list(text.substr(open + 1));
  std::vector<double> v;
  std::string tok;
  // Tokens: "(x" "y" "z)" for vectors, plain numbers for scalars, ")" ends the list.
  while (list >> tok) {
    if (tok == ")") break;
    std::string clean;
    for (char ch : tok)
      if (ch != '(' && ch != ')') clean += ch;
    if (!clean.empty()) v.push_back(std::stod(clean));
    if (components == 1 && tok.back() == ')') break;
  }
  return v;
}

} // namespace erodem::field::test

namespace erodem::field::test {

// Structured box of nx*ny*nz hex cells of size h [m] as an OpenFOAM-style polyhedral mesh, all
// boundary faces on one patch "walls"; geometry computed. Faces point out of their owner.
inline FieldMesh box_mesh(int nx, int ny, int nz, double h) {
  FieldMesh m;
  auto P = [&](int i, int j, int k) {
    return std::int64_t(i) + (nx + 1) * (std::int64_t(j) + (ny + 1) * k);
  };
  auto C = [&](int i, int j, int k) { return std::int64_t(i) + nx * (std::int64_t(j) + ny * k); };
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i)
        m.points.insert(m.points.end(), {i * h, j * h, k * h});
  m.face_offsets.push_back(0);
  auto add = [&](std::array<std::int64_t, 4> q, std::int64_t lo, std::int64_t hi, int n_along,
                 int idx) {
    // lo: cell on the - side (or -1), hi: cell on the + side; q has a + normal.
    std::int64_t own = lo, nb = hi;
    if (idx == 0) {
      own = hi;
      nb = -1;
      std::swap(q[1], q[3]);
    } else if (idx == n_along) {
      nb = -1;
    }
    m.face_points.insert(m.face_points.end(), q.begin(), q.end());
    m.face_offsets.push_back(static_cast<std::int64_t>(m.face_points.size()));
    m.owner.push_back(own);
    m.neighbour.push_back(nb);
    m.face_patch.push_back(nb < 0 ? 0 : -1);
  };
  for (int i = 0; i <= nx; ++i)
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j < ny; ++j)
        add({P(i, j, k), P(i, j + 1, k), P(i, j + 1, k + 1), P(i, j, k + 1)},
            i > 0 ? C(i - 1, j, k) : -1, i < nx ? C(i, j, k) : -1, nx, i);
  for (int j = 0; j <= ny; ++j)
    for (int k = 0; k < nz; ++k)
      for (int i = 0; i < nx; ++i)
        add({P(i, j, k), P(i, j, k + 1), P(i + 1, j, k + 1), P(i + 1, j, k)},
            j > 0 ? C(i, j - 1, k) : -1, j < ny ? C(i, j, k) : -1, ny, j);
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        add({P(i, j, k), P(i + 1, j, k), P(i + 1, j + 1, k), P(i, j + 1, k)},
            k > 0 ? C(i, j, k - 1) : -1, k < nz ? C(i, j, k) : -1, nz, k);
  m.patch_names = {"walls"};
  compute_mesh_geometry(m);
  return m;
}

// A complete small FieldData on a box mesh with linear fields (for schema tests).
inline FieldData box_field(int n = 3, double h = 0.01) {
  FieldData d;
  d.source_case = "synthetic-box";
  d.time = 100;
  d.created_by = "erodem tests";
  d.created_at = utc_now_iso8601();
  d.rho = 1.2;
  d.nu = 1.5e-5;
  d.bend_json = "{\"angle_deg\": 90}";
  d.mesh = box_mesh(n, n, n, h);
  set_linear_fields(d, LinearField{});
  return d;
}

} // namespace erodem::field::test

namespace erodem::field::test {

// Removes this process's scratch files and directories when the test program ends.
class ScratchCleaner : public ::testing::Environment {
public:
  void TearDown() override {
    const std::string prefix = "erodem_field_" + std::to_string(::getpid()) + "_";
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(::testing::TempDir(), ec))
      if (e.path().filename().string().rfind(prefix, 0) == 0)
        std::filesystem::remove_all(e.path(), ec);
  }
};
inline ::testing::Environment* const kScratchCleaner =
    ::testing::AddGlobalTestEnvironment(new ScratchCleaner);

} // namespace erodem::field::test
