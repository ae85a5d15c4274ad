// fix ID group wear/siem mesh MESHID [MESHID ...] flow_pressure P [k K] [start T]
//     [wall_density RHO] [file PATH every N] [impacts PATTERN]
//
// Shear impact energy model (SIEM) wear of mesh walls (docs/model.md eqs. 27-28; docs/fix_wear_siem.md):
// per triangle of each named wall mesh, the shear impact energy E_shear = -sum F_ct.v_t dt over
// particle contacts (only while F_ct.v_t < 0 and F_ct.v < 0), the number of impacts, the removed
// volume W = E_shear/(k p) and the wear rate over the window that starts at `start`.
//
// This fix is the adapter: it parses its keywords (one table, keywords()), puts one
// MeshModuleSiem into each mesh (which does the per-contact work), keeps the per-particle contact
// state (contact episodes and each contact's previous force) in a fix property/atom, writes and
// reads the accumulated totals in restart files (wear_siem_restart.h), reduces global totals for
// thermo and writes the per-triangle CSV file and, with `impacts`, the per-impact CSV files
// (wear_siem_csv.h).
//
// Global scalar: total E_shear [J]. Global vector (3): total E_shear [J], total W [m3], total
// impacts, summed over all named meshes. Intensive (not divided by the atom count).
//
// Registered at run time by erodem (erodem_styles.cpp), not through LIGGGHTS' style_fix.h.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "fix.h"
#include "mesh_module_siem.h"
#include "style_keywords.h"

namespace erodem::plugins {

// The parsed keywords (no defaults here: they are in the keyword table, FixWearSiem::keywords()).
struct WearSiemOptions {
  std::vector<std::string> meshes;  // fix mesh/surface IDs
  double flow_pressure;             // p [Pa]
  double k;                         // eq. 27 factor [-]
  double start;                     // [s]
  std::optional<double> wall_density; // [kg/m3]; empty: no mass-loss rate
  std::string file;                 // per-triangle CSV; empty: none
  int every;                        // steps between files (with `file`)
  std::string impacts;              // per-impact CSV pattern; empty: none
};

class FixWearSiem : public LAMMPS_NS::Fix {
public:
  static constexpr const char* kStyle = "wear/siem";
  // The keywords after the style name: parsing, errors, `erodem -h`, docs/fix_wear_siem.md.
  static const KeywordTable<WearSiemOptions>& keywords();

  FixWearSiem(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg);
  ~FixWearSiem() override;

  int setmask() override;
  void post_create_pre_restart() override;
  void pre_delete(bool unfixflag) override;
  void init() override;
  void setup(int vflag) override;
  void end_of_step() override;
  void post_run() override;

  double compute_scalar() override;
  double compute_vector(int i) override;

  void write_restart(FILE* fp) override;
  void restart(char* buf) override;

private:
  LAMMPS_NS::FixMeshSurface* find_wall_mesh(const std::string& mesh_id,
                                            LAMMPS_NS::FixWallGran** wall) const;
  double current_time() const;
  void update_derived();
  void write_files();
  void write_mesh_file(const MeshModuleSiem& module, const std::string& path) const;
  void write_impacts_file(MeshModuleSiem& module, const std::string& path, double window_start,
                          double window_end) const;
  void report_slot_overflows();
  std::string file_name(const std::string& pattern, const std::string& mesh_id) const;
  [[noreturn]] void fail(const std::string& message) const;

  WearSiemOptions options_;
  SiemSettings settings_;
  std::vector<MeshModuleSiem*> modules_; // owned; detached from the meshes in pre_delete
  std::vector<bool> attached_;
  std::vector<std::string> state_ids_; // per mesh: fix property/atom, the contact state
  // Time of the last impacts file (-inf before the first): the next file's window starts there.
  double last_impacts_time_;
  // Simulated time and step at which the restart file that was read was written (NaN: none).
  // LIGGGHTS 3.8's read_restart restarts the clock at 0; setup() moves the restored impact
  // times onto the new clock so that a file's times and window stay consistent.
  double restart_time_;
  double restart_step_ = -1.0;
  void align_restored_clock();
};

} // namespace erodem::plugins
