// `fix ID group multirate wall WALLID substeps N [a_max A]`: multirate time integration of
// spheres, coarse-grain parcels and superquadrics (docs/fix_multirate.md, docs/multirate.md). It
// replaces `fix nve/sphere` (`fix nve/superquadric`) and takes over the mesh contacts of the named
// `fix wall/gran`. Parcels: radius and mass are the parcel's, the contact law LIGGGHTS' registry's.
// Superquadrics: the bound on the bounding sphere (atom radius), the rotation per particle by
// multirate_rotation.h, the wall contacts through the wall fix's superquadric candidate path.
//
// The LIGGGHTS `timestep` Dt is the free-flight step. Each step, in post_force (after gravity and
// fix cfd/frozen have put this step's forces on the particles at the start-of-step state, which
// are then held over the step), every owned particle is either
// - advanced by one long step under the held force (x += v Dt + a Dt^2/2, v += a Dt), if a
//   conservative bound proves that no wall contact can begin within Dt: for every triangle of
//   its mesh neighbour list, max(distance to the triangle - v_approach Dt, distance to its plane
//   - v_approach,plane Dt) - |a| Dt^2/2 > r (contact::no_contact_within, exact for a parabolic
//   path under the held acceleration a: the distance to a convex set is convex and 1-Lipschitz);
// - or sub-stepped at dt_c = Dt/N by velocity Verlet to the end of the step, the wall force
//   evaluated every sub-step by the wall fix's own per-particle entry point
//   (FixWallGranFacetMerge::resolve_particle_contacts: the fixed path's candidates, facet merge,
//   contact model and mesh modules, i.e. fix wear/siem's SIEM accumulation), with LIGGGHTS' clock
//   (step, dt, time) set to the sub-step's for the duration of the call, so that the tangential
//   spring and the SIEM increments and impact steps are those of a fixed run at dt_c.
//
// Completeness of the triangle lists: a triangle is in a particle's mesh neighbour list if it was
// within r + skin/2 at the last build. Before the neighbour check of each step, a rebuild is forced
// (on all ranks) if any particle's displacement since the build plus its reach over the step
// (|v| Dt + a_max Dt^2/2, twice that for a particle in contact) exceeds skin/2; during sub-steps the actual displacement is checked
// against skin/2 (error if exceeded: the skin is too small for this Dt). Ghost triangles cover the
// subdomain's ghost cut-off (>= skin), which contains every such point, so this holds on any
// number of ranks.
//
// State: the wall force and torque of a particle's last sub-step (the first half-kick of the next
// sub-step needs them, as velocity Verlet carries f across steps), a fix property/atom: migrates,
// in restart files. N goes into the restart file; a restarted run must use the same N. Counters
// (long steps, contact sub-steps, sub-stepped particle-steps) are the fix's global vector.
#pragma once

#include <string>
#include <vector>

#include "fix.h"
#include "style_keywords.h"

namespace LAMMPS_NS {
class FixPropertyAtom;
}

namespace erodem::plugins {

class FixWallGranFacetMerge;

struct MultirateOptions {
  std::string wall;  // fix wall/gran ID
  int substeps = 1;  // N: contact sub-steps per global step
  double a_max = 0;  // bound on |non-contact acceleration| [m/s^2]
};

class FixMultirate : public LAMMPS_NS::Fix {
public:
  FixMultirate(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg);
  static const KeywordTable<MultirateOptions>& keywords();

  int setmask() override;
  void post_create_pre_restart() override;
  void init() override;
  void setup(int vflag) override;
  void setup_pre_neighbor() override;
  void initial_integrate(int vflag) override;
  void pre_neighbor() override;
  void post_force(int vflag) override;
  void post_run() override;
  void reset_dt() override;

  double compute_vector(int i) override;
  void write_restart(FILE* fp) override;
  void restart(char* buf) override;

private:
  // Per particle: the local triangle indices of each mesh in its mesh neighbour list (CSR).
  void build_triangle_lists();
  bool contact_possible(int i, double a_abs) const;
  void long_step(int i);
  void sub_step(int i);
  double reach(int i) const;
  [[noreturn]] void fail_one(const std::string& what);  // an error found on this rank only  // bound on the distance particle i moves in one global step

  MultirateOptions options_;
  FixWallGranFacetMerge* wall_ = nullptr;
  LAMMPS_NS::FixPropertyAtom* wall_force_ = nullptr;  // 6 per atom: f_w, torque_w
  int restart_substeps_ = 0;                          // N read from a restart file (0: none)

  bool superquadric_ = false;  // atom_style superquadric: rotation by multirate_rotation.h
  double dt_ = 0;  // global step [s]
  double dtc_ = 0; // contact sub-step [s]

  std::vector<double> x_build_;          // 3 per local atom: position at the last rebuild
  bool lists_stale_ = true;
  std::vector<std::vector<int>> first_;  // per mesh: CSR offsets per local atom (nlocal + 1)
  std::vector<std::vector<int>> tris_;   // per mesh: triangle indices

  // This run's counters, this rank; summed over ranks in compute_vector.
  double long_steps_ = 0;        // particle-steps taken as one long step
  double substepped_ = 0;        // particle-steps resolved by sub-stepping
  double contact_substeps_ = 0;  // sub-steps taken (substepped_ x N)
  double forced_rebuilds_ = 0;
  double rotation_steps_ = 0;    // superquadrics: rotation steps taken within long steps
};

} // namespace erodem::plugins
