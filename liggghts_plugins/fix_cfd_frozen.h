// fix cfd/frozen: one-way gas forces on particles from a frozen (steady) gas field in field.h5.
//
//   fix ID group cfd/frozen file FIELD.h5 [drag difelice|schiller_naumann|holzer_sommerfeld|off]
//       [lift saffman_mei|off] [magnus oesterle_dinh|off] [buoyancy yes|no]
//       [torque rubinow_keller|off] [rho R] [mu M] [every N]
//       [dispersion off|drw|crw] [lagrangian_time C] [crossing yes|no]
//       [fluctuation components|random_direction] [seed S] [crossing yes|no|csanady]
//       [near_wall off|damping] [wall_profile linear|spalding]
//
// Every step (post_force) each particle of the group gets drag, Saffman-Mei lift, Magnus lift,
// buoyancy and the fluid torque of the paper (docs/model.md eqs. 11-26), from the gas state
// interpolated at its centre; with `every N` the gas state and the forces are re-evaluated on
// steps that are multiples of N and held (per particle, migrating with it) in between.
// `dispersion drw|crw` adds a turbulent fluctuation u' (from k, epsilon; physics/dispersion.h) to
// the gas velocity every force sees, with per-particle eddy state in a property/atom.
// `near_wall damping` damps the wall-normal fluctuation in y+ < 30 (channel DNS profile);
// `wall_profile spalding` replaces the linear interpolant in the wall cells by the law of the
// wall (physics/near_wall.h, field/wall_profile.h).
// Superquadric particles (atom_style superquadric) take drag holzer_sommerfeld with their
// sphericities at their current orientation and the volume-equivalent diameter for every force.
// This class only adapts: keywords, particle loop, per-particle state,
// MPI sums and output; the correlations are coupling/physics, the field is coupling/field.
// Doc page: docs/fix_cfd_frozen.md.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>

#include "fix.h"
#include "frozen_field.h"
#include "physics/drag.h"
#include "physics/vec3.h"
#include "style_keywords.h"

namespace LAMMPS_NS {
class FixGravity;
class FixPropertyAtom;
}  // namespace LAMMPS_NS

namespace erodem::superquadric {
class DragShapeTable;
}

namespace erodem::plugins {

// The parsed keywords of one fix cfd/frozen. No defaults here: they are in the keyword table
// (FixCfdFrozen::keywords(), fix_cfd_frozen.cpp), which fills every field.
struct CfdFrozenOptions {
  std::string file;
  std::optional<erodem::physics::DragLaw> drag;  // empty: drag off
  bool lift;                     // saffman_mei
  bool magnus;                   // oesterle_dinh
  bool buoyancy;
  bool torque;                   // rubinow_keller
  std::optional<double> rho;     // gas density [kg/m3]; empty: from the file
  std::optional<double> mu;      // gas dynamic viscosity [Pa s]; empty: from the file
  int every;                     // re-evaluate the gas forces on steps that are multiples of this
  enum class Dispersion { Off, Drw, Crw } dispersion;
  double lagrangian_time;        // C_L of T_L = C_L k/eps (physics/dispersion.h)
  bool crossing;                 // eddy crossing time limits the eddy-interaction time
  bool csanady;                  // CRW: Csanady's time scales along and across the slip
  bool near_wall_damping;        // wall-normal fluctuation damped in y+ < 30 (DRW)
  bool wall_profile;             // Spalding's law of the wall in the wall cells
  bool random_direction;         // DRW draw: OpenFOAM's |u'| along a random direction
  long long seed;                // key of the per-particle counter-based random stream
};

class FixCfdFrozen : public LAMMPS_NS::Fix {
 public:
  // The keywords after the style name: parsing, errors, `erodem -h`, docs/fix_cfd_frozen.md.
  static const KeywordTable<CfdFrozenOptions>& keywords();

  FixCfdFrozen(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg);
  ~FixCfdFrozen() override;

  int setmask() override;
  void post_create() override;
  void pre_delete(bool unfixflag) override;
  void init() override;
  void setup(int vflag) override;
  void post_force(int vflag) override;

  double compute_vector(int n) override;
  void write_restart(FILE* fp) override;
  void restart(char* buf) override;

  // Per-atom output columns (f_ID[1..13] in dump custom), 0-based here: the last evaluation.
  enum Column { kDragX = 0, kLiftX = 3, kMagnusX = 6, kTorqueX = 9, kOutside = 12, kColumns = 13 };
  // Held per-atom state of `every N`, one 64-byte row (all the held-step path reads): the total
  // force and torque applied, the outside flag, and 1 once the particle has been evaluated.
  enum Held { kHeldForceX = 0, kHeldTorqueX = 3, kHeldOutside = 6, kHeldEvaluated = 7,
              kHeldColumns = 8 };
  // Per-atom eddy state of `dispersion` (property/atom cfd_frozen_eddy_ID, dumpable as
  // f_cfd_frozen_eddy_ID[1..5]): the fluctuation u' the particle sees [m/s]; DRW: the time left in
  // the current eddy [s], CRW: the step of the last Ornstein-Uhlenbeck update; the number of
  // draws so far (the random stream's counter; 0 = no eddy yet).
  enum Eddy { kEddyUX = 0, kEddyClock = 3, kEddyDraws = 4, kEddyColumns = 5 };
  // Global output vector (f_ID[1..8] in thermo), 0-based here.
  enum Output { kSumDragX = 0, kSumLiftX = 3, kNowOutside = 6, kStepsOutside = 7, kOutputs = 8 };

 private:
  void log_settings() const;
  // Samples the gas at particle i and writes its forces into its output row `out` (kColumns)
  // and its held row `held` (kHeldColumns). Aborts on a non-finite force.
  void evaluate(int i, const erodem::physics::Vec3& g, double* out, double* held);
  // The gas fluctuation particle i sees now (updates its eddy row), from the gas sample at its
  // centre, the tet it is in and its velocity. Zero without dispersion or turbulence.
  // `wall`: the particle's wall point if it is in a wall cell (for near_wall damping), else null.
  erodem::physics::Vec3 fluctuation(int i, const erodem::field::GasSample& gas,
                                    erodem::field::Hint tet, const erodem::physics::Vec3& v,
                                    const erodem::field::WallPoint* wall);

  CfdFrozenOptions options_;
  std::unique_ptr<erodem::field::FrozenField> field_;
  double rho_ = 0;  // gas density used [kg/m3]
  double mu_ = 0;   // gas viscosity used [Pa s]
  double nu_wall_ = 0;  // the file's kinematic viscosity [m2/s]: y+ of the solve's wall functions
  bool superquadric_ = false;  // atom_style superquadric: shapes, not spheres of diameter 2 r
  // Drag descriptors of each distinct superquadric shape met on this rank, built once.
  std::unique_ptr<erodem::superquadric::DragShapeTable> drag_shapes_;

  std::string hint_name_;                             // property/atom holding the location hint
  LAMMPS_NS::FixPropertyAtom* hint_ = nullptr;        // migrates, restarts (LIGGGHTS machinery)
  std::string state_name_;                            // property/atom: kColumns per atom
  LAMMPS_NS::FixPropertyAtom* state_ = nullptr;       // output columns (array_atom); migrates
  std::string held_name_;                             // property/atom: kHeldColumns per atom
  LAMMPS_NS::FixPropertyAtom* held_ = nullptr;        // held force and torque; migrates
  std::string eddy_name_;                             // property/atom: kEddyColumns per atom
  LAMMPS_NS::FixPropertyAtom* eddy_ = nullptr;        // eddy state (dispersion only); migrates
  LAMMPS_NS::FixGravity* gravity_ = nullptr;          // for buoyancy

  // This step's sums over the local particles, reduced lazily by compute_vector.
  std::array<double, kOutputs> local_{};
  std::array<double, kOutputs> global_{};
  bool reduced_ = false;
  bool in_setup_ = false;
  double steps_outside_total_ = 0;  // particle-steps outside the gas mesh since the fix was defined
};

}  // namespace erodem::plugins
