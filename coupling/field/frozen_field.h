// The frozen gas field: a steady OpenFOAM solution loaded from field.h5, located and interpolated
// at particle positions. No HDF5 or VTK in this header (the implementation hides them).
//
// Interpolation is piecewise linear on a tetrahedral decomposition of every cell (cell centre +
// face triangles, as OpenFOAM's cellPoint), with the cell value at the centre and point values at
// the mesh points, so it is continuous and exact for linear fields.
#pragma once

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>

#include "physics/vec3.h"

namespace erodem::field {

// Any problem with a field file (missing, wrong schema, truncated, missing dataset). what() is one
// line naming the file and the problem.
class FieldError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

using physics::Vec3; // the one 3-vector type (physics/vec3.h)

// Gas state at a point. SI units: U [m/s], vorticity = curl U [1/s], k [m2/s2], epsilon [m2/s3].
struct GasSample {
  Vec3 U{0, 0, 0};
  Vec3 vorticity{0, 0, 0};
  double k = 0;
  double epsilon = 0;
};

enum class Location { Inside, Outside };

// Where a point of a wall cell (a cell with a face on a wall patch) is relative to the wall:
// distance y to the wall [m] (linear in each tet between the vertices' distances to the cell's
// wall faces: exact for a planar wall), the unit wall normal into the gas (the cell's), the cell
// centre's distance y_centre [m], the cell's height (its farthest vertex from the wall) [m], and
// the cell-centre values of U [m/s] and k [m2/s2] (what the wall functions use).
struct WallPoint {
  double y = 0;
  Vec3 normal{0, 0, 0};
  double y_centre = 0;
  double height = 0;
  Vec3 u_centre{0, 0, 0};
  double k_centre = 0;
};

// Opaque per-caller location hint (e.g. one per particle): the tetrahedron found last time.
// kNoHint starts a global search. Store it as a plain integer (LIGGGHTS per-atom property).
using Hint = std::int64_t;
constexpr Hint kNoHint = -1;

class FrozenField {
public:
  // Loads and validates field.h5; throws FieldError.
  static std::unique_ptr<FrozenField> load(const std::string& path);
  virtual ~FrozenField() = default;

  // Locates x (walking from `hint`, falling back to a global search) and interpolates.
  // Inside: `out` holds the interpolated gas state, `hint` is updated.
  // Outside the gas mesh: `out` is the no-slip wall state (all zero) and `hint` is left unchanged,
  // so a particle that pokes past the wall for a step keeps its hint.
  // Const and free of shared mutable state: safe to call from several threads.
  virtual Location sample(const Vec3& x, Hint& hint, GasSample& out) const = 0;

  // Optional: asks the CPU to fetch what sample() will read for `hint`. A caller looping over many
  // particles may call it a few particles ahead to hide memory latency; results are unchanged.
  virtual void prefetch(Hint /*hint*/) const {}

  // Gradient of the interpolated k [m/s2] in the tetrahedron `hint` found by the last sample()
  // (constant there: the interpolant is linear per tet); zero for kNoHint. Used by the
  // well-mixed drift of turbulent dispersion (physics/dispersion.h).
  virtual Vec3 k_gradient(Hint /*hint*/) const { return {0, 0, 0}; }

  // Near-wall state at x in the tet `hint` found by the last sample(): false unless that tet
  // belongs to a wall cell. Wall patches: those whose name contains "wall" (any case).
  virtual bool wall_point(Hint /*hint*/, const Vec3& /*x*/, WallPoint& /*out*/) const {
    return false;
  }
  virtual bool has_walls() const { return false; } // at least one wall patch face

  virtual double density() const = 0;   // rho [kg/m3]
  virtual double viscosity() const = 0; // dynamic viscosity mu [Pa s]
  virtual bool has_vorticity() const = 0;
  virtual bool has_turbulence() const { return false; } // k and epsilon present
  virtual Vec3 bounds_min() const = 0; // axis-aligned bounding box of the gas mesh [m]
  virtual Vec3 bounds_max() const = 0;
  virtual std::int64_t n_cells() const = 0;
  virtual std::string source() const = 0; // provenance: file path, source case, time
};

} // namespace erodem::field
