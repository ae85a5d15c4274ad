// The FrozenField implementation: every cell is split into tetrahedra (cell centre + the fan
// triangles of each face, the same triangles seen from both sides, so the tets conform), and a
// point is located by walking across tet faces from the hint, falling back to the cell bin grid.
// Values are linear in each tet: cell values at the centre, point values at the mesh points.
// Exposed (beyond the FrozenField contract) for tests, the benchmark and diagnostics.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "field_data.h"
#include "frozen_field.h"

namespace erodem::field {

class TetField final : public FrozenField {
public:
  // Builds the decomposition from validated data; `origin` names it in messages and source().
  TetField(const FieldData& data, const std::string& origin);

  Location sample(const Vec3& x, Hint& hint, GasSample& out) const override;
  double density() const override { return rho_; }
  double viscosity() const override { return rho_ * nu_; }
  bool has_vorticity() const override { return has_vorticity_; }
  Vec3 bounds_min() const override { return bounds_min_; }
  Vec3 bounds_max() const override { return bounds_max_; }
  std::int64_t n_cells() const override { return n_cells_; }
  std::string source() const override { return source_; }

  // Tet containing x, walking from `hint` (kNoHint or out of range: global search); -1 outside.
  // `weights` receives the barycentric coordinates (vertex 0 is the cell centre).
  std::int64_t locate(const Vec3& x, Hint hint, std::array<double, 4>& weights) const;
  // Same, global search only (no walk).
  std::int64_t locate_cold(const Vec3& x, std::array<double, 4>& weights) const;
  // Walk only, from a valid tet `start`: -1 if it leaves through the boundary or runs out of
  // steps (locate() then falls back to the global search). For diagnostics and the benchmark.
  std::int64_t walk(const Vec3& x, std::int64_t start, std::array<double, 4>& weights) const;
  std::int64_t cell_of(Hint tet) const; // owning cell of a tet (a hint), -1 if invalid
  std::int64_t n_tets() const { return static_cast<std::int64_t>(tets_.size()); }
  Vec3 k_gradient(Hint hint) const override;
  bool wall_point(Hint hint, const Vec3& x, WallPoint& out) const override;
  bool has_walls() const override { return !wall_cells_.empty(); }
  std::int64_t n_wall_cells() const { return static_cast<std::int64_t>(wall_cells_.size()); }
  void prefetch(Hint hint) const override {
    if (hint < 0 || hint >= n_tets()) return;
    const char* t = reinterpret_cast<const char*>(&tets_[static_cast<std::size_t>(hint)]);
    __builtin_prefetch(t);
    __builtin_prefetch(t + 64);
  }
  bool has_turbulence() const override { return has_turbulence_; } // k and epsilon present
  std::size_t memory_bytes() const; // heap held by the decomposition, values and bins

  // Barycentric tolerance: a point this close to a tet face (in barycentric units) is inside,
  // so points exactly on faces, edges and vertices are found.
  static constexpr double kTolerance = 1e-10;
  // Walk steps before giving up on the hint; particle-like moves need a handful.
  static constexpr int kMaxWalkSteps = 64;
  // Interpolated values per vertex: U (3), vorticity (3), k, epsilon.
  static constexpr int kValuesPerVertex = 8;

private:
  struct alignas(64) Tet {
    double origin[3];   // vertex 0 = the cell centre [m]
    double inv[9];      // row-major inverse of [v1-v0 | v2-v0 | v3-v0]: lambda_1..3
    std::int32_t v[4];  // value-table vertex: mesh point p -> p, cell c -> n_points + c
    std::int32_t nb[4]; // tet across the face opposite v[i], -1 on the boundary
  };

  void build_tets(const FieldMesh& m);
  void build_walls(const FieldMesh& m);
  void barycentric(const Tet& t, const Vec3& x, std::array<double, 4>& l) const;

  std::vector<Tet> tets_;
  std::vector<std::int32_t> cell_tets_; // CSR: tets of cell c in [cell_tets_[c], [c+1])
  std::vector<double> cell_boxes_;      // 6 per cell: min xyz, max xyz [m]
  // One cache line per value-table vertex (the four gathers of an interpolation are 4 lines).
  struct alignas(64) VertexValues {
    double v[kValuesPerVertex];
  };
  std::vector<VertexValues> values_;
  // Wall cells (docs/field_h5_schema.md "Near-wall"): per tet of a wall cell its vertices' wall
  // distances; empty without wall patches.
  struct WallCell {
    Vec3 normal;        // unit, into the gas
    double y_centre;    // cell centre's distance to the cell's wall faces [m]
    double height;      // the largest vertex distance of the cell [m]
    std::int64_t cell;
  };
  struct WallTet {
    double d[4];        // wall distance of the tet's vertices [m]
    std::int32_t wall_cell;
  };
  std::vector<std::int32_t> tet_wall_;  // per tet: index into wall_tets_, or -1
  std::vector<WallTet> wall_tets_;
  std::vector<WallCell> wall_cells_;
  std::int64_t n_points_ = 0;
  CellBins bins_;
  Vec3 bounds_min_{}, bounds_max_{};
  double rho_ = 0, nu_ = 0;
  bool has_vorticity_ = false, has_turbulence_ = false;
  std::int64_t n_cells_ = 0;
  std::string source_, origin_;
};

} // namespace erodem::field
