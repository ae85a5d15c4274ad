// fix wear/siem: SIEM wear of mesh walls (see fix_wear_siem.h, docs/fix_wear_siem.md).
#include "fix_wear_siem.h"

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iomanip>
#include <limits>
#include <sstream>

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_mesh_surface.h"
#include "fix_property_atom.h"
#include "fix_wall_gran.h"
#include "group.h"
#include "mesh_module_injection.h"
#include "modify.h"
#include "output.h"
#include "physics/constants.h"
#include "physics/siem.h"
#include "tri_mesh.h"
#include "update.h"
#include "wear_siem_csv.h"
#include "wear_siem_restart.h"

namespace erodem::plugins {

namespace {

using LAMMPS_NS::FixMeshSurface;
using LAMMPS_NS::FixWallGran;

// The module that negates the contact force in place (MeshModuleStress): ours must run first so
// that it sees the force on the particle.
constexpr const char* kStressModule = "stress";

// Every rank's rows concatenated in rank order on rank 0 (empty elsewhere): the restart and CSV
// writers need each triangle once, and each rank holds its owned triangles only.
std::vector<double> gather_on_root(const std::vector<double>& mine, MPI_Comm world) {
  int me = 0, nprocs = 1;
  MPI_Comm_rank(world, &me);
  MPI_Comm_size(world, &nprocs);
  int count = static_cast<int>(mine.size());
  std::vector<int> counts(nprocs), offsets(nprocs, 0);
  MPI_Gather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, world);
  int total = 0;
  for (int p = 0; me == 0 && p < nprocs; ++p) {
    offsets[p] = total;
    total += counts[p];
  }
  std::vector<double> all(std::max(total, 1));
  MPI_Gatherv(mine.data(), count, MPI_DOUBLE, all.data(), counts.data(), offsets.data(),
              MPI_DOUBLE, 0, world);
  all.resize(total);
  return all;
}

} // namespace

// --- keywords: declared once, driving parsing, error text, erodem -h and the doc page's table ---
const KeywordTable<WearSiemOptions>& FixWearSiem::keywords() {
  using O = WearSiemOptions;
  static const KeywordTable<WearSiemOptions> table(
      "fix wear/siem",
      {
          {{"mesh", {word("MESHID")}, "-", "",
            "fix mesh/surface walls, each listed by a fix wall/gran defined before this fix",
            /*required=*/true, /*default_text=*/"", /*repeat_last=*/true},
           [](O& o, const Values& v) {
             for (const Value& id : v) o.meshes.push_back(id.word);
           }},
          {{"flow_pressure", {positive("P")}, "Pa", "",
            "the wall material's plastic flow pressure p", /*required=*/true},
           [](O& o, const Values& v) { o.flow_pressure = v[0].number; }},
          {{"k", {positive("K")}, "-", "4.0", "factor of eq. 27, W = E_shear/(K p)"},
           [](O& o, const Values& v) { o.k = v[0].number; }},
          {{"start", {non_negative("T")}, "s", "0",
            "simulated time at which accumulation begins"},
           [](O& o, const Values& v) { o.start = v[0].number; }},
          {{"wall_density", {positive("RHO")}, "kg/m3", "", "wall density, for the mass-loss rate",
            /*required=*/false, /*default_text=*/"none"},
           [](O& o, const Values& v) { o.wall_density = v[0].number; }},
          {{"file", {path("PATH"), literal("every"), integer_at_least("N", 1)}, "steps", "",
            "write the per-triangle CSV every N steps ('*' in PATH: the step)", /*required=*/false,
            /*default_text=*/"no file"},
           [](O& o, const Values& v) {
             o.file = v[0].word;
             o.every = static_cast<int>(v[2].integer);
           }},
          {{"impacts", {pattern("PATTERN")}, "-", "",
            "with file: one row per impact, to the CSV PATTERN ('*': the step) every N steps",
            /*required=*/false, /*default_text=*/"no record"},
           [](O& o, const Values& v) { o.impacts = v[0].word; }},
      });
  return table;
}

// ------------------------------------------------------------------------------------------------

FixWearSiem::FixWearSiem(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg)
    : Fix(lmp, narg, arg), last_impacts_time_(-std::numeric_limits<double>::infinity()),
      restart_time_(std::numeric_limits<double>::quiet_NaN()) {
  try {
    options_ = keywords().parse(narg - 3, arg + 3);
  } catch (const KeywordError& e) {
    error->all(FLERR, e.what());
  }
  if (!options_.impacts.empty() && options_.file.empty()) {
    fail("'impacts' needs 'file PATH every N': the impacts files are written with the wear "
         "file, every N steps");
  }
  settings_ = {options_.flow_pressure, options_.k,  options_.start,
               options_.wall_density.value_or(0.0), groupbit, !options_.impacts.empty()};

  scalar_flag = 1;
  vector_flag = 1;
  size_vector = 3;
  global_freq = 1;
  extscalar = 0;
  extvector = 0;
  restart_global = 1;
  nevery = 1;

  for (const std::string& mesh_id : options_.meshes) {
    FixWallGran* wall = nullptr;
    FixMeshSurface* mesh = find_wall_mesh(mesh_id, &wall);
    if (has_mesh_module(*mesh, MeshModuleSiem::kModuleName)) {
      fail("mesh '" + mesh_id + "' already has a fix wear/siem; use one fix per mesh");
    }
    auto* module = new MeshModuleSiem(lmp, mesh, wall, settings_);
    insert_mesh_module(*mesh, MeshModuleSiem::kModuleName, module, kStressModule);
    modules_.push_back(module);
    attached_.push_back(true);
  }
}

FixWearSiem::~FixWearSiem() {
  // MeshModule's destructor is not virtual: delete through our own type. The modules were
  // detached in pre_delete when this fix was unfixed; at program end the meshes are gone.
  for (MeshModuleSiem* module : modules_)
    delete module;
}

[[noreturn]] void FixWearSiem::fail(const std::string& message) const {
  error->all(FLERR, ("fix wear/siem: " + message).c_str());
  std::abort(); // not reached: Error::all ends the run
}

FixMeshSurface* FixWearSiem::find_wall_mesh(const std::string& mesh_id, FixWallGran** wall) const {
  LAMMPS_NS::Fix* fix = modify->find_fix_id(mesh_id.c_str());
  if (fix == nullptr) {
    fail("mesh '" + mesh_id +
         "' not found; it must be the ID of a fix mesh/surface defined "
         "before this fix");
  }
  auto* mesh = dynamic_cast<FixMeshSurface*>(fix);
  if (mesh == nullptr) {
    fail("'" + mesh_id + "' is a fix " + fix->style + ", not a fix mesh/surface");
  }
  for (int j = 0; j < modify->nfix; ++j) {
    LAMMPS_NS::Fix* other = modify->fix[j];
    if (other == nullptr || std::strncmp(other->style, "wall/gran", 9) != 0) continue;
    auto* candidate = dynamic_cast<FixWallGran*>(other);
    if (candidate == nullptr || !candidate->is_mesh_wall()) continue;
    for (int m = 0; m < candidate->n_meshes(); ++m) {
      if (candidate->mesh_list()[m] == mesh) {
        *wall = candidate;
        return mesh;
      }
    }
  }
  fail("mesh '" + mesh_id +
       "' is not a wall mesh: no fix wall/gran lists it (define `fix ... "
       "wall/gran ... mesh n_meshes N meshes " +
       mesh_id + " ...` before this fix)");
}

int FixWearSiem::setmask() {
  // end_of_step runs every step (before output): it refreshes the derived per-triangle fields
  // on dump steps and writes the CSV files on their steps.
  return LAMMPS_NS::FixConst::END_OF_STEP;
}

void FixWearSiem::post_create_pre_restart() {
  // Per particle and mesh, its contact state (MeshModuleSiem::kState*: the last step it touched
  // the mesh, and a record per current contact: triangle, step, tangential force). Restart yes:
  // a contact under way when the restart file was written is not counted again and keeps its
  // force records. Created here, not in the constructor, because LIGGGHTS puts fixes made
  // during construction into the slot of this one. (Named siem_contacts_*: restart files of the
  // one-record layout, siem_contact_*, hold a vector of another length.)
  using M = MeshModuleSiem;
  constexpr const char* kNeverTouched = "-1.0e18"; // no step is adjacent to this one
  for (size_t m = 0; m < modules_.size(); ++m) {
    std::string name = std::string("siem_contacts_") + id + "_" + options_.meshes[m];
    std::vector<std::string> words = {name, "all", "property/atom", name, "vector", "yes",
                                      "no", "no", kNeverTouched};
    for (int j = 0; j < M::kContactSlots; ++j) {
      std::vector<std::string> slot(M::kSlotSize, "0");
      slot[M::kSlotTriangle] = "-1";
      slot[M::kSlotStep] = kNeverTouched;
      words.insert(words.end(), slot.begin(), slot.end());
    }
    std::vector<char*> argv;
    for (std::string& w : words)
      argv.push_back(&w[0]);
    LAMMPS_NS::FixPropertyAtom* state =
        modify->add_fix_property_atom(static_cast<int>(argv.size()), argv.data(), style);
    modules_[m]->set_contact_state(state);
    state_ids_.push_back(name);
  }
}

void FixWearSiem::pre_delete(bool unfixflag) {
  // On `unfix` the meshes are still there and must stop calling our modules. At program end
  // (unfixflag false) the mesh fixes were deleted before this one: touch nothing.
  if (!unfixflag) return;
  for (size_t m = 0; m < modules_.size(); ++m) {
    if (!attached_[m]) continue;
    if (modify->find_fix_id(options_.meshes[m].c_str()) != nullptr) {
      remove_mesh_module(*modules_[m]->fix_mesh_surface(), MeshModuleSiem::kModuleName);
    }
    attached_[m] = false;
  }
  for (const std::string& name : state_ids_) {
    if (modify->find_fix_id(name.c_str()) != nullptr) modify->delete_fix(name.c_str());
  }
}

void FixWearSiem::init() {
  for (size_t m = 0; m < modules_.size(); ++m) {
    if (modify->find_fix_id(options_.meshes[m].c_str()) != modules_[m]->fix_mesh_surface()) {
      fail("mesh '" + options_.meshes[m] + "' was removed or replaced; unfix this fix first");
    }
  }
  if (atom->omega == nullptr && comm->me == 0) {
    error->warning(FLERR, "fix wear/siem: atom style has no angular velocity; v_t ignores "
                          "particle rotation");
  }
}

void FixWearSiem::setup(int) {
  // Derived fields (volume, rates) are right from the first dump of a run, also after a restart.
  update_derived();
  align_restored_clock();
}

void FixWearSiem::align_restored_clock() {
  // Once, in the first run after read_restart: at the restart step the clock should read the
  // time stored with the restart data; LIGGGHTS 3.8 reads 0 there instead. The restored impact
  // rows and the last file's time move by the difference, so that files written from now on
  // use one clock (the run's own, which `start` and thermo use too).
  if (std::isnan(restart_time_)) return;
  const double written = restart_time_;
  restart_time_ = std::numeric_limits<double>::quiet_NaN();
  if (!settings_.record_impacts) return;
  if (static_cast<double>(update->ntimestep) != restart_step_) return; // reset_timestep: leave
  const double offset = current_time() - written;
  if (std::fabs(offset) <= 1e-6 * update->dt) return;
  for (MeshModuleSiem* module : modules_)
    module->shift_impact_times(offset);
  last_impacts_time_ += offset;
  if (comm->me == 0) {
    std::ostringstream msg;
    msg << std::setprecision(10) << "fix wear/siem: simulated time at the restart step "
        << update->ntimestep << " is " << current_time() << " s, the restart file was written at "
        << written << " s; impact times carried over from before the restart are shifted by "
        << offset << " s onto the new clock";
    error->warning(FLERR, msg.str().c_str());
  }
}

void FixWearSiem::post_run() {
  // ... and for a write_dump after the run.
  update_derived();
  report_slot_overflows();
}

void FixWearSiem::report_slot_overflows() {
  double mine = 0.0;
  for (MeshModuleSiem* module : modules_)
    mine += static_cast<double>(module->take_slot_overflows());
  double total = 0.0;
  MPI_Allreduce(&mine, &total, 1, MPI_DOUBLE, MPI_SUM, world);
  if (total > 0.0 && comm->me == 0) {
    const std::string msg =
        "fix wear/siem: in " + std::to_string(static_cast<long long>(total)) +
        " contact steps of this run a particle touched more than " +
        std::to_string(MeshModuleSiem::kContactSlots) +
        " triangles of one mesh at once; for those contacts eq. 28 used this step's force "
        "instead of the two-step mean";
    error->warning(FLERR, msg.c_str());
  }
}

void FixWearSiem::update_derived() {
  const double now = current_time();
  for (MeshModuleSiem* module : modules_)
    module->update_derived(now);
}

double FixWearSiem::current_time() const {
  return update->atime + static_cast<double>(update->ntimestep - update->atimestep) * update->dt;
}

void FixWearSiem::end_of_step() {
  // Output::write follows end_of_step in the same step; dumps read the element properties.
  if (update->ntimestep == output->next_dump_any) update_derived();
  if (!options_.file.empty() && update->ntimestep % options_.every == 0) write_files();
}

double FixWearSiem::compute_scalar() {
  return compute_vector(0);
}

double FixWearSiem::compute_vector(int i) {
  double local[2] = {0.0, 0.0};
  for (const MeshModuleSiem* module : modules_) {
    local[0] += module->local_energy();
    local[1] += module->local_impacts();
  }
  double total[2];
  MPI_Allreduce(local, total, 2, MPI_DOUBLE, MPI_SUM, world);
  switch (i) {
  case 0:
    return total[0];
  case 1:
    return physics::siem_removed_volume(total[0], settings_.flow_pressure, settings_.k);
  case 2:
    return total[1];
  default:
    return 0.0;
  }
}

// --- restart: totals per triangle and pending impact rows (layout: wear_siem_restart.h) --------

void FixWearSiem::write_restart(FILE* fp) {
  WearSiemRestart data;
  data.last_impacts_time = last_impacts_time_;
  data.written_time = current_time();
  data.written_step = static_cast<double>(update->ntimestep);
  for (const MeshModuleSiem* module : modules_) {
    std::vector<double> mine;
    for (const SiemTriangleTotals& row : module->owned_totals()) {
      mine.insert(mine.end(), {static_cast<double>(row.id), row.energy, row.impacts});
    }
    const std::vector<double> all = gather_on_root(mine, world);
    std::vector<SiemTriangleTotals> rows;
    for (size_t r = 0; r + 3 <= all.size(); r += 3)
      rows.push_back({static_cast<int>(all[r]), all[r + 1], all[r + 2]});
    data.totals.push_back(std::move(rows));
    data.impact_rows.push_back(gather_on_root(module->impact_rows(), world));
  }
  if (comm->me == 0) {
    const std::vector<double> buffer = encode_wear_siem_restart(data);
    const int size = static_cast<int>(buffer.size() * sizeof(double));
    std::fwrite(&size, sizeof(int), 1, fp);
    std::fwrite(buffer.data(), sizeof(double), buffer.size(), fp);
  }
}

void FixWearSiem::restart(char* buf) {
  WearSiemRestart data;
  try {
    data = decode_wear_siem_restart(reinterpret_cast<const double*>(buf),
                                    static_cast<int>(modules_.size()));
  } catch (const std::runtime_error& e) {
    fail(e.what());
  }
  for (size_t m = 0; m < modules_.size(); ++m)
    modules_[m]->set_totals(data.totals[m]);
  if (!data.has_impacts) return;
  last_impacts_time_ = data.last_impacts_time;
  restart_time_ = data.written_time;
  restart_step_ = data.written_step;
  // Every rank reads the same buffer: rank 0 alone takes the rows, so that each is written once
  // (the files gather all ranks' rows anyway). Dropped if this fix records no impacts.
  if (comm->me != 0 || !settings_.record_impacts) return;
  for (size_t m = 0; m < modules_.size(); ++m) {
    const std::vector<double>& rows = data.impact_rows[m];
    modules_[m]->append_impact_rows(rows.data(),
                                    static_cast<int>(rows.size() / ImpactRecord::kSize));
  }
}

// --- file names and the files of a step (writers: wear_siem_csv.h) -----------------------------

std::string FixWearSiem::file_name(const std::string& pattern, const std::string& mesh_id) const {
  std::string path = pattern;
  const size_t star = path.find('*');
  if (star != std::string::npos) path.replace(star, 1, std::to_string(update->ntimestep));
  if (modules_.size() > 1) {
    const size_t slash = path.find_last_of('/');
    const size_t dot = path.find_last_of('.');
    const bool has_ext = dot != std::string::npos && (slash == std::string::npos || dot > slash);
    path.insert(has_ext ? dot : path.size(), "_" + mesh_id);
  }
  return path;
}

void FixWearSiem::write_files() {
  for (size_t m = 0; m < modules_.size(); ++m) {
    write_mesh_file(*modules_[m], file_name(options_.file, options_.meshes[m]));
  }
  if (options_.impacts.empty()) return;
  // Disjoint windows: (previous impacts file, now], from `start` for the first one. Before the
  // window opens a file is empty and says so with window_end_s = window_start_s (the dem stage
  // removes such files, as the wear files of the fill).
  const double now = current_time();
  const double window_start = now > settings_.start_time
                                  ? std::max(last_impacts_time_, settings_.start_time)
                                  : now;
  for (size_t m = 0; m < modules_.size(); ++m) {
    write_impacts_file(*modules_[m], file_name(options_.impacts, options_.meshes[m]), window_start, now);
  }
  last_impacts_time_ = now;
}

void FixWearSiem::write_mesh_file(const MeshModuleSiem& module, const std::string& path) const {
  LAMMPS_NS::TriMesh* mesh = module.fix_mesh_surface()->triMesh();
  std::vector<double> mine;
  for (const SiemTriangleTotals& row : module.owned_totals()) {
    const int i = row.local;
    double c[3], n[3];
    mesh->center(i, c);
    mesh->surfaceNorm(i, n);
    mine.insert(mine.end(), {static_cast<double>(row.id), c[0], c[1], c[2], n[0], n[1], n[2],
                             mesh->areaElem(i), row.energy, row.impacts});
  }
  static_assert(kTriangleColumns == 10, "the row above");
  const std::vector<double> all = gather_on_root(mine, world);
  int ok = 1;
  if (comm->me == 0) {
    const WearFileInfo info{module.fix_mesh_surface()->id, settings_.start_time, current_time(),
                            settings_.flow_pressure,       settings_.k,         settings_.wall_density,
                            static_cast<long>(update->ntimestep)};
    ok = write_triangles_csv(path, info, all) ? 1 : 0;
  }
  MPI_Bcast(&ok, 1, MPI_INT, 0, world);
  if (!ok) fail("cannot write file '" + path + "'");
}

// --- per-impact CSV (docs/fix_wear_siem.md, "Impacts file") -----------------------------------

void FixWearSiem::write_impacts_file(MeshModuleSiem& module, const std::string& path,
                                     double window_start, double window_end) const {
  const std::vector<double> all = gather_on_root(module.impact_rows(), world);
  module.clear_impact_rows();
  int ok = 1;
  if (comm->me == 0) {
    const ImpactsFileInfo info{module.fix_mesh_surface()->id, window_start, window_end,
                               static_cast<long>(update->ntimestep)};
    ok = write_impacts_csv(path, info, all) ? 1 : 0;
  }
  MPI_Bcast(&ok, 1, MPI_INT, 0, world);
  if (!ok) fail("cannot write impacts file '" + path + "'");
}

} // namespace erodem::plugins
