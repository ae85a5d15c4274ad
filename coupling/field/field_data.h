// field.h5 schema version 1 in memory: the polyhedral mesh, cell and point fields, provenance.
// Written by foam2h5 (and by tests that build synthetic fields), read and validated by
// FrozenField::load. The file layout is documented in docs/field_h5_schema.md. No HDF5 here.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "frozen_field.h"

namespace erodem::field {

inline constexpr const char* kSchemaName = "erodem-field";
inline constexpr int kSchemaVersion = 1;

// Uniform grid of bins over the mesh bounding box; bin b lists the cells whose bounding box
// overlaps it (CSR: cells[offsets[b] .. offsets[b+1])). Bin (i,j,k) is b = i + nx*(j + ny*k).
struct CellBins {
  Vec3 origin{0, 0, 0}; // [m]
  Vec3 size{0, 0, 0};   // edge lengths of one bin [m]
  std::array<std::int64_t, 3> dims{0, 0, 0};
  std::vector<std::int64_t> offsets; // n_bins + 1
  std::vector<std::int64_t> cells;
};

// OpenFOAM-style polyhedral mesh: faces as point lists, each face owned by one cell (its normal
// points out of the owner) and shared with a neighbour cell, or on a boundary patch.
struct FieldMesh {
  std::vector<double> points;             // 3 * n_points [m]
  std::vector<std::int64_t> face_offsets; // n_faces + 1
  std::vector<std::int64_t> face_points;  // point indices of face f: [face_offsets[f], [f+1])
  std::vector<std::int64_t> owner;        // n_faces
  std::vector<std::int64_t> neighbour;    // n_faces, -1 on the boundary
  std::vector<std::int32_t> face_patch;   // n_faces, patch index or -1 for internal faces
  std::vector<std::string> patch_names;
  // Derived by compute_mesh_geometry():
  std::vector<double> cell_centres;              // 3 * n_cells [m]
  std::vector<double> cell_volumes;              // n_cells [m3]
  Vec3 bounds_min{0, 0, 0}, bounds_max{0, 0, 0}; // [m]
  CellBins bins;

  std::int64_t n_points() const { return static_cast<std::int64_t>(points.size() / 3); }
  std::int64_t n_faces() const { return static_cast<std::int64_t>(owner.size()); }
  std::int64_t n_cells() const { return static_cast<std::int64_t>(cell_centres.size() / 3); }
};

// One physical field with values at cell centres and at mesh points (same components).
struct FieldArray {
  std::string name;          // U, p, k, epsilon, nut, vorticity, ...
  int components = 1;        // 1 (scalar) or 3 (vector)
  std::string units;         // e.g. "m/s"
  std::string note;          // optional: how it was obtained (e.g. "kinematic: p/rho")
  std::vector<double> cell;  // components * n_cells
  std::vector<double> point; // components * n_points
};

struct FieldData {
  std::string source_case; // path of the OpenFOAM case
  double time = 0;         // OpenFOAM time exported [s] (iteration count for simpleFoam)
  std::string openfoam_version = "unknown";
  std::string created_by; // program and version
  std::string created_at; // ISO 8601 UTC
  double rho = 0;         // gas density [kg/m3]
  double nu = 0;          // kinematic viscosity [m2/s]; mu = rho * nu [Pa s]
  std::string bend_json;  // verbatim constant/erodem_bend.json, or empty
  FieldMesh mesh;
  std::vector<FieldArray> fields;

  const FieldArray* find(const std::string& name) const;
  FieldArray* find(const std::string& name);
};

// Units the schema requires for the known field names; nullptr for others.
const char* expected_units(const std::string& field_name);

// Computes cell centres and volumes (OpenFOAM's face-pyramid decomposition), the bounding box
// and the bin grid from points/faces/owner/neighbour. Throws FieldError on inconsistent topology.
void compute_mesh_geometry(FieldMesh& mesh);

// Checks every size, index range and value (no NaN/inf) against the schema; throws FieldError
// naming `what` (a file name) and the problem.
void validate(const FieldData& data, const std::string& what);

// Writes `data` to `path` (validated first, so no invalid file is ever written).
void write_field_h5(const std::string& path, const FieldData& data);

// Reads and validates a field.h5; throws FieldError with one line naming the file and problem.
FieldData read_field_h5(const std::string& path);

// ISO 8601 UTC time stamp of now (for created_at).
std::string utc_now_iso8601();

} // namespace erodem::field
