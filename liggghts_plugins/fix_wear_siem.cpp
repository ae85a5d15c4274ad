// fix wear/siem: SIEM wear of mesh walls (see fix_wear_siem.h, docs/fix_wear_siem.md).
#include "fix_wear_siem.h"

#include <mpi.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <limits>
#include <map>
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

namespace erodem::plugins {

namespace {

using LAMMPS_NS::FixMeshSurface;
using LAMMPS_NS::FixWallGran;

// The module that negates the contact force in place (MeshModuleStress): ours must run first so
// that it sees the force on the particle.
constexpr const char* kStressModule = "stress";

// Keywords after the mesh list and what their value is (used in the error messages; the doc
// page's keyword table says the same).
struct Keyword {
  const char* name;
  const char* value;
};
constexpr Keyword kKeywords[] = {
    {"flow_pressure", "the wall's plastic flow pressure p [Pa], > 0 (required)"},
    {"k", "the factor K of eq. 27, W = E_shear/(K p) [-], > 0 (default 4.0)"},
    {"start", "simulated time at which accumulation begins [s], >= 0 (default 0)"},
    {"wall_density", "wall density [kg/m3], > 0, for the mass-loss rate (default: none)"},
    {"file", "PATH every N: per-triangle CSV every N steps (N integer > 0)"},
    {"impacts", "PATTERN with one '*' (replaced by the step): per-impact CSV, written with "
                "the 'file' CSV every N steps"},
};

const char* value_help(const std::string& name) {
  for (const Keyword& k : kKeywords) {
    if (name == k.name) return k.value;
  }
  return "";
}

std::string allowed_keywords() {
  std::string list;
  for (const Keyword& k : kKeywords)
    list += (list.empty() ? "" : ", ") + std::string(k.name);
  return list;
}

bool is_keyword(const char* word) {
  return std::any_of(std::begin(kKeywords), std::end(kKeywords),
                     [&](const Keyword& k) { return std::strcmp(k.name, word) == 0; });
}

// Rows of the restart buffer and of the gathered output table (doubles). Format 2 adds the
// impact records after the triangle totals; format 1 files (no impacts) are still read.
constexpr int kRestartFormat = 2;
constexpr int kRestartFormatNoImpacts = 1;
constexpr int kOutputColumns = 10; // id, cx, cy, cz, nx, ny, nz, area, E, impacts

constexpr double kRadToDeg = 180.0 / physics::kPi;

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

// ------------------------------------------------------------------------------------------------

FixWearSiem::FixWearSiem(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg)
    : Fix(lmp, narg, arg), last_impacts_time_(-std::numeric_limits<double>::infinity()),
      restart_time_(std::numeric_limits<double>::quiet_NaN()) {
  parse(narg, arg);
  settings_.record_impacts = !impacts_pattern_.empty();

  scalar_flag = 1;
  vector_flag = 1;
  size_vector = 3;
  global_freq = 1;
  extscalar = 0;
  extvector = 0;
  restart_global = 1;
  nevery = 1;
  settings_.groupbit = groupbit;

  for (const std::string& mesh_id : mesh_ids_) {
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

void FixWearSiem::parse(int narg, char** arg) {
  // The number arg[i], the value of keyword `key` (default: the word before it).
  auto number = [&](int i, const char* key = nullptr) {
    if (key == nullptr) key = arg[i - 1];
    if (i >= narg) fail(std::string("keyword '") + key + "' needs a value: " + value_help(key));
    char* end = nullptr;
    errno = 0;
    const double value = std::strtod(arg[i], &end);
    if (end == arg[i] || *end != '\0' || errno == ERANGE || !std::isfinite(value)) {
      fail(std::string(key) + " expects a number (" + value_help(key) + "), got '" + arg[i] + "'");
    }
    return value;
  };

  int i = 3;
  if (i >= narg || std::strcmp(arg[i], "mesh") != 0) {
    fail("expected 'mesh MESHID [MESHID ...]' after the style name; syntax: fix ID group "
         "wear/siem mesh MESHID [MESHID ...] flow_pressure P [k K] [start T] "
         "[wall_density RHO] [file PATH every N] [impacts PATTERN]");
  }
  for (++i; i < narg && !is_keyword(arg[i]); ++i)
    mesh_ids_.emplace_back(arg[i]);
  if (mesh_ids_.empty()) fail("'mesh' needs at least one mesh id (a fix mesh/surface ID)");

  while (i < narg) {
    const std::string key = arg[i];
    if (key == "flow_pressure") {
      settings_.flow_pressure = number(i + 1);
      if (!(settings_.flow_pressure > 0.0)) {
        fail(std::string("flow_pressure must be > 0 Pa, got '") + arg[i + 1] + "'");
      }
      have_flow_pressure_ = true;
      i += 2;
    } else if (key == "k") {
      settings_.k = number(i + 1);
      if (!(settings_.k > 0.0)) fail(std::string("k must be > 0, got '") + arg[i + 1] + "'");
      i += 2;
    } else if (key == "start") {
      settings_.start_time = number(i + 1);
      if (settings_.start_time < 0.0) {
        fail(std::string("start must be >= 0 s, got '") + arg[i + 1] + "'");
      }
      i += 2;
    } else if (key == "wall_density") {
      settings_.wall_density = number(i + 1);
      if (!(settings_.wall_density > 0.0)) {
        fail(std::string("wall_density must be > 0 kg/m3, got '") + arg[i + 1] + "'");
      }
      i += 2;
    } else if (key == "file") {
      if (i + 3 >= narg || std::strcmp(arg[i + 2], "every") != 0) {
        fail(std::string("'file' takes ") + value_help("file"));
      }
      file_path_ = arg[i + 1];
      const double every = number(i + 3, "file");
      if (!(every >= 1.0) || every != std::floor(every) || every > 1e9) {
        fail(std::string("file ... every N needs an integer N > 0, got '") + arg[i + 3] + "'");
      }
      file_every_ = static_cast<int>(every);
      i += 4;
    } else if (key == "impacts") {
      if (i + 1 >= narg || is_keyword(arg[i + 1])) {
        fail(std::string("keyword 'impacts' needs a value: ") + value_help("impacts"));
      }
      impacts_pattern_ = arg[i + 1];
      // One file per output interval (disjoint windows): without '*' each would overwrite the
      // previous one and lose its impacts.
      const size_t star = impacts_pattern_.find('*');
      if (star == std::string::npos || impacts_pattern_.find('*', star + 1) != std::string::npos) {
        fail("impacts PATTERN needs exactly one '*' (replaced by the step number, one file per "
             "output), got '" + impacts_pattern_ + "'");
      }
      i += 2;
    } else {
      fail("unknown keyword '" + key + "'; allowed after the mesh list: " + allowed_keywords());
    }
  }
  if (!have_flow_pressure_) {
    fail(std::string("keyword 'flow_pressure' is required: ") + value_help("flow_pressure"));
  }
  if (!impacts_pattern_.empty() && file_every_ == 0) {
    fail("'impacts' needs 'file PATH every N': the impacts files are written with the wear "
         "file, every N steps");
  }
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
  // Per particle and mesh, its last contact (MeshModuleSiem::kState*: step, triangle, tangential
  // force). Restart yes: a contact under way when the restart file was written is not counted
  // again and keeps its force record. Created here, not in the constructor, because LIGGGHTS
  // puts fixes made during construction into the slot of this one.
  constexpr const char* kNeverTouched = "-1.0e18"; // no step is adjacent to this one
  for (size_t m = 0; m < modules_.size(); ++m) {
    std::string name = std::string("siem_contact_") + id + "_" + mesh_ids_[m];
    std::vector<std::string> words = {name, "all", "property/atom", name, "vector", "yes",
                                      "no", "no",  kNeverTouched,   "-1", "0",      "0",
                                      "0"};
    static_assert(MeshModuleSiem::kStateSize == 5, "defaults above: step, triangle, force");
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
    if (modify->find_fix_id(mesh_ids_[m].c_str()) != nullptr) {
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
    if (modify->find_fix_id(mesh_ids_[m].c_str()) != modules_[m]->fix_mesh_surface()) {
      fail("mesh '" + mesh_ids_[m] + "' was removed or replaced; unfix this fix first");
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
  if (file_every_ > 0 && update->ntimestep % file_every_ == 0) write_files();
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

// --- restart: the totals of every triangle, by global triangle id ------------------------------
// Layout (doubles): format, number of meshes, then per mesh: triangle count, (id, E, impacts)...;
// then (format 2) the time of the last impacts file, the time and step of this restart file,
// and per mesh: the count of impact rows not yet written, the rows (ImpactRecord::kSize doubles
// each; none without `impacts`).

void FixWearSiem::write_restart(FILE* fp) {
  std::vector<double> buffer = {static_cast<double>(kRestartFormat),
                                static_cast<double>(modules_.size())};
  for (const MeshModuleSiem* module : modules_) {
    std::vector<double> mine;
    for (const SiemTriangleTotals& row : module->owned_totals()) {
      mine.insert(mine.end(), {static_cast<double>(row.id), row.energy, row.impacts});
    }
    const std::vector<double> all = gather_on_root(mine, world);
    const int total = static_cast<int>(all.size());
    if (comm->me == 0) {
      buffer.push_back(total / 3);
      buffer.insert(buffer.end(), all.begin(), all.begin() + total);
    }
  }
  buffer.insert(buffer.end(), {last_impacts_time_, current_time(),
                               static_cast<double>(update->ntimestep)});
  for (const MeshModuleSiem* module : modules_) {
    const std::vector<double> all = gather_on_root(module->impact_rows(), world);
    if (comm->me == 0) {
      buffer.push_back(static_cast<double>(all.size() / ImpactRecord::kSize));
      buffer.insert(buffer.end(), all.begin(), all.end());
    }
  }
  if (comm->me == 0) {
    const int size = static_cast<int>(buffer.size() * sizeof(double));
    std::fwrite(&size, sizeof(int), 1, fp);
    std::fwrite(buffer.data(), sizeof(double), buffer.size(), fp);
  }
}

void FixWearSiem::restart(char* buf) {
  const auto* list = reinterpret_cast<const double*>(buf);
  const int format = static_cast<int>(list[0]);
  if (format != kRestartFormat && format != kRestartFormatNoImpacts) {
    fail("restart data has an unknown format (" + std::to_string(list[0]) + ")");
  }
  const int n_meshes = static_cast<int>(list[1]);
  if (n_meshes != static_cast<int>(modules_.size())) {
    fail("restart data holds " + std::to_string(n_meshes) + " mesh(es), this fix names " +
         std::to_string(modules_.size()) + "; name the same meshes as before the restart");
  }
  int pos = 2;
  for (MeshModuleSiem* module : modules_) {
    const int n_rows = static_cast<int>(list[pos++]);
    std::vector<SiemTriangleTotals> rows(n_rows);
    for (int r = 0; r < n_rows; ++r, pos += 3) {
      rows[r] = {static_cast<int>(list[pos]), list[pos + 1], list[pos + 2]};
    }
    module->set_totals(rows);
  }
  if (format == kRestartFormatNoImpacts) return;
  last_impacts_time_ = list[pos++];
  restart_time_ = list[pos++];
  restart_step_ = list[pos++];
  for (MeshModuleSiem* module : modules_) {
    const int n_rows = static_cast<int>(list[pos++]);
    // Every rank reads the same buffer: rank 0 alone takes the rows, so that each is written
    // once (the files gather all ranks' rows anyway). Dropped if this fix records no impacts.
    if (comm->me == 0 && settings_.record_impacts) module->append_impact_rows(list + pos, n_rows);
    pos += n_rows * ImpactRecord::kSize;
  }
}

// --- per-triangle CSV (format read by cases/post/erodem_post/wearfile.py) ----------------------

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
    write_mesh_file(*modules_[m], file_name(file_path_, mesh_ids_[m]));
  }
  if (impacts_pattern_.empty()) return;
  // Disjoint windows: (previous impacts file, now], from `start` for the first one. Before the
  // window opens a file is empty and says so with window_end_s = window_start_s (the dem stage
  // removes such files, as the wear files of the fill).
  const double now = current_time();
  const double window_start = now > settings_.start_time
                                  ? std::max(last_impacts_time_, settings_.start_time)
                                  : now;
  for (size_t m = 0; m < modules_.size(); ++m) {
    write_impacts_file(*modules_[m], file_name(impacts_pattern_, mesh_ids_[m]), window_start, now);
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
  const std::vector<double> all = gather_on_root(mine, world);
  const int total = static_cast<int>(all.size());

  int ok = 1;
  if (comm->me == 0) {
    std::vector<const double*> rows;
    for (int r = 0; r < total / kOutputColumns; ++r)
      rows.push_back(&all[r * kOutputColumns]);
    std::sort(rows.begin(), rows.end(),
              [](const double* a, const double* b) { return a[0] < b[0]; });

    const SiemSettings& s = settings_;
    const double now = current_time();
    const double window = now - s.start_time;
    std::ofstream out(path);
    out << std::setprecision(10);
    out << "# erodem wear/siem: shear impact energy wear (docs/model.md eqs. 27-28)\n"
        << "# mesh = " << module.fix_mesh_surface()->id << "\n"
        << "# window_start_s = " << s.start_time << "\n"
        << "# window_end_s = " << now << "\n"
        << "# flow_pressure_Pa = " << s.flow_pressure << "\n"
        << "# k = " << s.k << "\n"
        << "# wall_density_kg_m3 = ";
    if (s.wall_density > 0.0)
      out << s.wall_density;
    else
      out << "nan";
    out << "\n# time = " << now << "\n"
        << "# step = " << update->ntimestep << "\n"
        << "# units: tri = global triangle id (STL order); c = centroid [m]; n = unit normal; "
           "W = E_shear/(k p) [m3]; rate = W/(area (window_end - window_start)) [m/s]; "
           "mass_rate = wall_density * rate [kg/(m2 s)]\n"
        << "tri,cx_m,cy_m,cz_m,nx,ny,nz,area_m2,E_shear_J,W_m3,impacts,rate_m_s,"
           "mass_rate_kg_m2_s\n";
    for (const double* r : rows) {
      const double volume = physics::siem_removed_volume(r[8], s.flow_pressure, s.k);
      const double rate = window > 0.0 ? volume / (r[7] * window) : 0.0;
      out << static_cast<long>(r[0]);
      for (int c = 1; c < 8; ++c)
        out << ',' << r[c];
      out << ',' << r[8] << ',' << volume << ',' << static_cast<long>(r[9]) << ',' << rate << ',';
      if (s.wall_density > 0.0)
        out << s.wall_density * rate;
      else
        out << "nan";
      out << '\n';
    }
    ok = out.good() ? 1 : 0;
  }
  MPI_Bcast(&ok, 1, MPI_INT, 0, world);
  if (!ok) fail("cannot write file '" + path + "'");
}

// --- per-impact CSV (docs/fix_wear_siem.md, "Impacts file") -----------------------------------

void FixWearSiem::write_impacts_file(MeshModuleSiem& module, const std::string& path,
                                     double window_start, double window_end) const {
  constexpr int kSize = ImpactRecord::kSize;
  const std::vector<double> all = gather_on_root(module.impact_rows(), world);
  module.clear_impact_rows();

  int ok = 1;
  if (comm->me == 0) {
    // Sorted by (time, particle, triangle): the order in which ranks and triangles were visited
    // does not show, so 1 and 2 ranks write the same file.
    std::vector<const double*> rows;
    rows.reserve(all.size() / kSize);
    for (size_t r = 0; r + kSize <= all.size(); r += kSize)
      rows.push_back(&all[r]);
    std::sort(rows.begin(), rows.end(), [](const double* a, const double* b) {
      return std::lexicographical_compare(a, a + ImpactRecord::kTriangle + 1, b,
                                          b + ImpactRecord::kTriangle + 1);
    });

    FILE* out = std::fopen(path.c_str(), "w");
    ok = out != nullptr ? 1 : 0;
    if (out != nullptr) {
      std::fprintf(out,
                   "# erodem fix wear/siem impacts: one row per particle-wall impact (a contact "
                   "that begins)\n"
                   "# mesh = %s\n# window_start_s = %.12g\n# window_end_s = %.12g\n"
                   "# time = %.12g\n# step = %ld\n# impacts = %zu\n",
                   module.fix_mesh_surface()->id, window_start, window_end, window_end,
                   static_cast<long>(update->ntimestep), rows.size());
      std::fprintf(out,
                   "# units: time_s [s] (end of the step in which the contact begins); particle: "
                   "atom tag; tri: global triangle id (STL order); x_m,y_m,z_m: contact point "
                   "[m]; nx,ny,nz: unit vector particle centre -> contact point (into the wall); "
                   "vx_m_s,vy_m_s,vz_m_s: particle centre velocity relative to the wall [m/s]; "
                   "speed_m_s: its magnitude; normal_speed_m_s: its component along n (> 0 "
                   "towards the wall); tangential_speed_m_s: magnitude of the rest [m/s]; "
                   "angle_deg: atan2(normal, tangential) [deg] (90 head-on, 0 grazing); radius_m "
                   "[m]\n");
      std::fprintf(out, "time_s,particle,tri,x_m,y_m,z_m,nx,ny,nz,vx_m_s,vy_m_s,vz_m_s,speed_m_s,"
                        "normal_speed_m_s,tangential_speed_m_s,angle_deg,radius_m\n");
      for (const double* r : rows) {
        const double* n = r + ImpactRecord::kNormal;
        const double* v = r + ImpactRecord::kVelocity;
        const double speed = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
        const double v_n = v[0] * n[0] + v[1] * n[1] + v[2] * n[2];
        const double t[3] = {v[0] - v_n * n[0], v[1] - v_n * n[1], v[2] - v_n * n[2]};
        const double v_t = std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
        const double angle = std::atan2(v_n, v_t) * kRadToDeg;
        const double* p = r + ImpactRecord::kPoint;
        std::fprintf(out,
                     "%.12g,%ld,%ld,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,"
                     "%.12g,%.12g,%.12g,%.12g\n",
                     r[ImpactRecord::kTime], static_cast<long>(r[ImpactRecord::kParticle]),
                     static_cast<long>(r[ImpactRecord::kTriangle]), p[0], p[1], p[2], n[0], n[1],
                     n[2], v[0], v[1], v[2], speed, v_n, v_t, angle, r[ImpactRecord::kRadius]);
      }
      ok = std::ferror(out) == 0 ? 1 : 0;
      if (std::fclose(out) != 0) ok = 0;
    }
  }
  MPI_Bcast(&ok, 1, MPI_INT, 0, world);
  if (!ok) fail("cannot write impacts file '" + path + "'");
}

} // namespace erodem::plugins
