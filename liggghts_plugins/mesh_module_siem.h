// Per-triangle SIEM wear accumulator of one wall mesh: the MeshModule that `fix wear/siem` puts
// into a `fix mesh/surface` (mesh_module_injection.h), ahead of `stress`, so that it sees every
// particle-wall contact of that mesh with the force on the particle.
//
// Per contact step (docs/model.md eq. 28, physics/siem.h for the sign convention):
//   n = delta/|delta| (delta: particle centre -> contact point; for a superquadric the wall fix's
//   contact normal, which is not along the lever arm), F_ct = F - (F.n) n with F the
//   contact force on the particle, v_c = v + omega x delta - v_wall, v_t = v_c - (v_c.n) n,
//   dE = -F_ct.v_t dt while F_ct.v_t < 0 and F_ct.(v - v_wall) < 0,
// with F_ct the mean of this and the previous step's tangential force of the same contact, i.e.
// of the same (particle, triangle) (trapezoidal rule: v is the half-step velocity of velocity
// Verlet; docs/fix_wear_siem.md); a sphere touching two facets at once integrates each contact
// with its own previous force.
// Per triangle, as mesh element properties (so `dump mesh/gran/VTK ... siem_energy ...` writes
// them): siem_energy E_shear [J], siem_impacts (contacts that began there), siem_volume
// W = E_shear/(k p) [m3] (eq. 27), siem_rate W/(A (t - start)) [m/s] and, with a wall density,
// siem_mass_rate rho_wall * siem_rate [kg/(m2 s)].
//
// MPI: contacts on ghost triangles go into comm_reverse step containers that the mesh adds onto
// the owners in its final_integrate; final_integrate() here then folds them into the totals of
// owned triangles. Only owned triangles' totals are meaningful (ghost copies are refreshed when
// the mesh exchanges borders). Per step it works on the triangles touched in that step only
// (SiemStepContainer keeps their list), never on the whole mesh. Totals are not mesh restart
// properties (the mesh re-reads its restart data before this module exists); fix wear/siem
// stores them in its own restart data.
//
// Impact records (only with SiemSettings::record_impacts): each counted impact also appends one
// ImpactRecord row to a per-rank buffer, on the rank that owns the particle (LIGGGHTS computes
// every particle-wall contact there, also on ghost triangles). fix wear/siem gathers, writes
// and clears the buffers every N steps. Plain doubles, no per-atom state: nothing migrates.
#pragma once

#include <vector>

#include "mesh_module.h"
#include "physics/vec3.h"
#include "wear_siem_records.h"

namespace LAMMPS_NS {
class FixMeshSurface;
class FixWallGran;
class FixPropertyAtom;
template <typename T> class ScalarContainer;
} // namespace LAMMPS_NS

namespace erodem::plugins {

class FixWallGranFacetMerge;
class SiemStepContainer;

// What the module needs of fix wear/siem's keywords (no defaults here: they are the fix's
// keyword table's).
struct SiemSettings {
  double flow_pressure;  // p [Pa]
  double k;              // eq. 27 factor [-]
  double start_time;     // accumulation begins at this simulated time [s]
  double wall_density;   // rho_wall [kg/m3]; <= 0: not given, no mass-loss rate
  int groupbit;          // particles counted
  bool record_impacts;   // keep one ImpactRecord row per impact (fix keyword `impacts`)
};

class MeshModuleSiem : public LAMMPS_NS::MeshModule {
public:
  static constexpr const char* kModuleName = "siem";

  MeshModuleSiem(LAMMPS_NS::LAMMPS* lmp, LAMMPS_NS::FixMeshSurface* fix_mesh,
                 LAMMPS_NS::FixWallGran* wall, const SiemSettings& settings);

  // Per-particle contact state with this mesh (a fix property/atom vector of kStateSize, so it
  // migrates with the particle and goes into restart files):
  // - kStateLastTouch: the last step in which the particle touched the mesh. An impact is one
  //   contact episode of a particle with the mesh: it begins in a step in which the particle
  //   touches the mesh and did not in the previous one, however many triangles it touches or
  //   slides across meanwhile.
  // - kContactSlots records of the particle's current contacts, one per triangle it touches:
  //   global triangle id (-1: free), the step, and the tangential force on the particle then
  //   (3). The trapezoidal rule takes the previous force of the same (particle, triangle).
  static constexpr int kStateLastTouch = 0;
  static constexpr int kContactSlots = 6;  // a sphere at a vertex of 6 facets touches all 6
  static constexpr int kSlotTriangle = 0;
  static constexpr int kSlotStep = 1;
  static constexpr int kSlotForce = 2;     // 3 components
  static constexpr int kSlotSize = 5;
  static constexpr int kStateSize = 1 + kContactSlots * kSlotSize;
  void set_contact_state(LAMMPS_NS::FixPropertyAtom* state);
  // Contact steps (this rank, since the last call) for which all slots were taken, so the
  // trapezoidal rule fell back to this step's force; resets the count.
  long take_slot_overflows();

  void pre_force(int vflag) override;
  void add_particle_contribution(int ip, double* frc, double* delta, int iTri,
                                 double* v_wall) override;
  void final_integrate() override;

  // Recomputes siem_volume, siem_rate, siem_mass_rate of owned triangles for time `now` [s].
  // Called by fix wear/siem before a mesh dump is written (a pass over the whole mesh, so not
  // every step).
  void update_derived(double now);

  // Sums over this rank's owned triangles.
  double local_energy() const;
  double local_impacts() const;

  // Owned triangles' totals (restart, file output); set_totals assigns by global triangle id
  // to every local (owned or ghost) copy of that triangle.
  std::vector<SiemTriangleTotals> owned_totals() const;
  void set_totals(const std::vector<SiemTriangleTotals>& rows);

  // This rank's impact rows since the last clear (ImpactRecord::kSize doubles each).
  const std::vector<double>& impact_rows() const { return impact_rows_; }
  void clear_impact_rows() { impact_rows_.clear(); }
  // Restart: rows recorded before the restart file was written (rank 0 only).
  void append_impact_rows(const double* rows, int n_rows);
  void shift_impact_times(double offset);

  const SiemSettings& settings() const { return settings_; }
  LAMMPS_NS::FixMeshSurface* fix_mesh_surface() const { return fix_mesh; }

private:
  template <typename Container> Container* element_property(const char* name, const char* comm);
  double current_time() const;
  // Records that particle ip touches the mesh in this step; true if it did not in the previous.
  bool contact_begins(int ip);
  // Mean of this and the previous step's tangential force of the contact (particle ip, triangle
  // iTri) (trapezoidal rule for eq. 28), recording this step's in the particle's slot for iTri.
  physics::Vec3 step_mean_force(int ip, int iTri, const physics::Vec3& f_t);
  void record_impact(int ip, int iTri, const physics::Vec3& n, const physics::Vec3& v_rel,
                     const double* delta);

  LAMMPS_NS::FixWallGran* wall_;
  // The same wall as erodem's fix wall/gran (always, as erodem registers it over the stock one):
  // it gives the contact normal of superquadric contacts.
  const FixWallGranFacetMerge* contact_normals_ = nullptr;
  SiemSettings settings_;
  LAMMPS_NS::FixPropertyAtom* contact_state_ = nullptr;

  // true between this step's pre_force and final_integrate: contacts seen outside (the force
  // pass of a run's setup) are not counted, they repeat the previous step's.
  bool in_step_ = false;
  bool accumulating_ = false; // this step lies in the window (t > start)

  LAMMPS_NS::ScalarContainer<double>* energy_;
  SiemStepContainer* energy_step_;
  LAMMPS_NS::ScalarContainer<double>* impacts_;
  SiemStepContainer* impacts_step_;
  LAMMPS_NS::ScalarContainer<double>* volume_;
  LAMMPS_NS::ScalarContainer<double>* rate_;
  LAMMPS_NS::ScalarContainer<double>* mass_rate_ = nullptr;

  std::vector<int> touched_;        // final_integrate's scratch: this step's touched triangles
  std::vector<double> impact_rows_; // ImpactRecord rows, this rank's particles
  long slot_overflows_ = 0;
};

} // namespace erodem::plugins
