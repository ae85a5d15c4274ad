// SIEM wear accumulator of one wall mesh (see mesh_module_siem.h; docs/model.md eqs. 27-28).
#include "mesh_module_siem.h"

#include <algorithm>
#include <iterator>
#include <string>
#include <unordered_map>

#include "atom.h"
#include "error.h"
#include "fix_mesh_surface.h"
#include "fix_property_atom.h"
#include "fix_wall_gran.h"
#include "fix_wall_gran_facet_merge.h"
#include "force.h"
#include "physics/siem.h"
#include "physics/vec3.h"
#include "scalar_container.h"
#include "tri_mesh.h"
#include "update.h"

namespace erodem::plugins {

namespace {

using physics::Vec3;
// Vec3 is a std::array: its operators (physics/vec3.h) are not found by argument lookup.
using physics::operator+;
using physics::operator-;
using physics::operator*;

// Element property names: the keywords users give to `dump mesh/gran/VTK`.
constexpr const char* kEnergyName = "siem_energy";
constexpr const char* kImpactsName = "siem_impacts";
constexpr const char* kVolumeName = "siem_volume";
constexpr const char* kRateName = "siem_rate";
constexpr const char* kMassRateName = "siem_mass_rate";
constexpr const char* kEnergyStepName = "siem_energy_step";
constexpr const char* kImpactsStepName = "siem_impacts_step";

Vec3 to_vec(const double* a) {
  return {a[0], a[1], a[2]};
}

Vec3 tangential_part(const Vec3& a, const Vec3& n) {
  return a - physics::dot(a, n) * n;
}

// MeshModule's constructor takes the mesh fix's argument cursor by reference (stock modules parse
// their keywords from the fix mesh/surface line); ours has no keywords there.
int& no_arguments() {
  static int cursor = 0;
  cursor = 0;
  return cursor;
}

} // namespace

MeshModuleSiem::MeshModuleSiem(LAMMPS_NS::LAMMPS* lmp, LAMMPS_NS::FixMeshSurface* fix_mesh_surface,
                               LAMMPS_NS::FixWallGran* wall, const SiemSettings& settings)
    : MeshModule(lmp, no_arguments(), 0, nullptr, fix_mesh_surface), wall_(wall),
      contact_normals_(dynamic_cast<const FixWallGranFacetMerge*>(wall)), settings_(settings) {
  // Totals travel with their triangle between ranks (comm_exchange_borders); the per-step
  // increments are summed from ghost copies onto owners (comm_reverse).
  energy_ = element_property(kEnergyName, "comm_exchange_borders");
  impacts_ = element_property(kImpactsName, "comm_exchange_borders");
  energy_step_ = element_property(kEnergyStepName, "comm_reverse");
  impacts_step_ = element_property(kImpactsStepName, "comm_reverse");
  volume_ = element_property(kVolumeName, "comm_exchange_borders");
  rate_ = element_property(kRateName, "comm_exchange_borders");
  if (settings_.wall_density > 0.0) {
    mass_rate_ = element_property(kMassRateName, "comm_exchange_borders");
  }
}

LAMMPS_NS::ScalarContainer<double>* MeshModuleSiem::element_property(const char* name,
                                                                     const char* comm) {
  using Container = LAMMPS_NS::ScalarContainer<double>;
  // A property left by an earlier (unfixed) fix wear/siem on this mesh is reused, not re-added
  // (re-adding is an error in LIGGGHTS); its values are reset.
  Container* c = mesh->prop().getElementProperty<Container>(name);
  if (c == nullptr) {
    c = mesh->prop().addElementProperty<Container>(name, comm, "frame_invariant", "restart_no");
  }
  if (c == nullptr) {
    error->all(FLERR, (std::string("fix wear/siem: cannot add element property '") + name +
                       "' to mesh " + fix_mesh->id)
                          .c_str());
  }
  c->setAll(0.0);
  return c;
}

void MeshModuleSiem::set_contact_state(LAMMPS_NS::FixPropertyAtom* state) {
  contact_state_ = state;
}

double MeshModuleSiem::current_time() const {
  return update->atime + static_cast<double>(update->ntimestep - update->atimestep) * update->dt;
}

void MeshModuleSiem::pre_force(int) {
  // The step containers are zero here: final_integrate() empties them after folding (and the
  // mesh clears its comm_reverse containers before the force pass as well).
  in_step_ = true;
  // ntimestep is already this step's number: current_time() is the time at its end.
  accumulating_ = current_time() > settings_.start_time;
}

bool MeshModuleSiem::contact_begins(int ip) {
  if (contact_state_ == nullptr) return false;
  // Steps are stored as doubles: exact for any step count below 2^53.
  double& last_touch = contact_state_->array_atom[ip][kStateLastTouch];
  const auto now = static_cast<double>(update->ntimestep);
  const bool begins = last_touch != now && last_touch != now - 1.0;
  last_touch = now;
  return begins;
}

long MeshModuleSiem::take_slot_overflows() {
  const long n = slot_overflows_;
  slot_overflows_ = 0;
  return n;
}

Vec3 MeshModuleSiem::step_mean_force(int ip, int iTri, const Vec3& f_t) {
  // F(n+1) . v(n+1/2) dt over-counts the tangential spring's work by k_t |dxi|^2/2 per step (a
  // first-order error: +7 % at 70 steps per contact in the 45-degree test); the mean of the
  // previous and this step's force of the same contact makes it the trapezoidal rule. Falls back
  // to this step's force at the first step of a contact (no record of the previous step).
  if (contact_state_ == nullptr) return f_t;
  double* slots = contact_state_->array_atom[ip] + 1;
  const double tri = static_cast<double>(mesh->id(iTri));
  const auto now = static_cast<double>(update->ntimestep);
  double* mine = nullptr;  // this triangle's record
  double* free = nullptr;  // a record of no current contact (not touched in this or the last step)
  for (int j = 0; j < kContactSlots; ++j) {
    double* slot = slots + j * kSlotSize;
    if (slot[kSlotTriangle] == tri) {
      mine = slot;
      break;
    }
    if (free == nullptr && slot[kSlotStep] < now - 1.0) free = slot;
  }
  Vec3 mean = f_t;
  if (mine != nullptr && mine[kSlotStep] == now - 1.0) {
    mean = 0.5 * (f_t + Vec3{mine[kSlotForce], mine[kSlotForce + 1], mine[kSlotForce + 2]});
  }
  double* slot = mine != nullptr ? mine : free;
  if (slot == nullptr) {  // more simultaneous contacts than slots: this one goes unrecorded
    ++slot_overflows_;
    return mean;
  }
  slot[kSlotTriangle] = tri;
  slot[kSlotStep] = now;
  slot[kSlotForce] = f_t[0];
  slot[kSlotForce + 1] = f_t[1];
  slot[kSlotForce + 2] = f_t[2];
  return mean;
}

void MeshModuleSiem::add_particle_contribution(int ip, double* frc, double* delta, int iTri,
                                               double* v_wall) {
  if (!in_step_) return;             // setup force pass
  if (!wall_->computeflag()) return; // compute wall/gran/local re-evaluation, frc == 0
  if (!(atom->mask[ip] & settings_.groupbit)) return;

  // Impact bookkeeping runs also before the window opens, so that a contact already under way
  // at `start` is not counted as a new impact.
  const bool begins = contact_begins(ip);
  const Vec3 lever = to_vec(delta);
  const double lever_len = physics::norm(lever);
  // A superquadric's contact normal comes from the wall fix (its lever arm is not along it).
  // Spheres: n = 0 only if the centre lies on the triangle (overlap = radius): no direction, no
  // shear.
  const double* sq_normal = contact_normals_ ? contact_normals_->superquadric_contact_normal()
                                             : nullptr;
  const Vec3 n = sq_normal != nullptr ? to_vec(sq_normal)
                 : lever_len > 0.0    ? (1.0 / lever_len) * lever
                                      : Vec3{0.0, 0.0, 0.0};
  const Vec3 v_rel = to_vec(atom->v[ip]) - to_vec(v_wall);
  if (accumulating_ && begins) {
    (*impacts_step_)(iTri) += 1.0;
    if (settings_.record_impacts) record_impact(ip, iTri, n, v_rel, delta);
  }
  if (lever_len <= 0.0) return;

  const Vec3 omega = atom->omega != nullptr ? to_vec(atom->omega[ip]) : Vec3{0.0, 0.0, 0.0};
  const Vec3 v_contact = v_rel + physics::cross(omega, lever);
  const Vec3 f_t = step_mean_force(ip, iTri, tangential_part(to_vec(frc), n));
  const Vec3 v_t = tangential_part(v_contact, n);
  if (!accumulating_) return;

  (*energy_step_)(iTri) += physics::siem_energy_increment(f_t, v_t, v_rel, update->dt);
}

void MeshModuleSiem::record_impact(int ip, int iTri, const Vec3& n, const Vec3& v_rel,
                                   const double* delta) {
  // v is velocity Verlet's half-step velocity v(n+1/2) = v(n) + F(n) dt/(2m); F(n) holds no
  // force of this contact (it begins in this step), so v is the velocity the particle arrives
  // with, up to half a step of the other forces (gravity, gas).
  const double* x = atom->x[ip];
  // A parcel's impact stands for alpha^3 originals' (docs/command_coarsegraining.md): impact
  // counts and spectra weight the row by it. Force::cg is the factor `coarsegraining` sets.
  const double alpha = force->cg(atom->type[ip]);
  const double row[ImpactRecord::kSize] = {
      current_time(),
      static_cast<double>(atom->tag[ip]),
      static_cast<double>(mesh->id(iTri)),
      x[0] + delta[0], x[1] + delta[1], x[2] + delta[2],
      n[0], n[1], n[2],
      v_rel[0], v_rel[1], v_rel[2],
      atom->radius != nullptr ? atom->radius[ip] : 0.0,
      alpha * alpha * alpha,
  };
  impact_rows_.insert(impact_rows_.end(), std::begin(row), std::end(row));
}

void MeshModuleSiem::append_impact_rows(const double* rows, int n_rows) {
  impact_rows_.insert(impact_rows_.end(), rows, rows + n_rows * ImpactRecord::kSize);
}

void MeshModuleSiem::shift_impact_times(double offset) {
  for (size_t r = 0; r < impact_rows_.size(); r += ImpactRecord::kSize)
    impact_rows_[r + ImpactRecord::kTime] += offset;
}

void MeshModuleSiem::final_integrate() {
  // Runs after the mesh's reverse communication: step containers of owned triangles now hold
  // the contributions of all ranks. One pass over the owned triangles per step (on the
  // containers' contiguous storage); the derived fields are computed only when something reads
  // them (update_derived).
  in_step_ = false;
  const int n_owned = mesh->sizeLocal();
  const int n_local = n_owned + mesh->sizeGhost();
  double* energy = energy_->begin();
  double* impacts = impacts_->begin();
  double* energy_step = energy_step_->begin();
  double* impacts_step = impacts_step_->begin();
  for (int i = 0; i < n_owned; ++i) {
    energy[i] += energy_step[i];
    impacts[i] += impacts_step[i];
  }
  // Empty for the next step (ghost copies included: they were sent to their owners).
  std::fill(energy_step, energy_step + n_local, 0.0);
  std::fill(impacts_step, impacts_step + n_local, 0.0);
}

void MeshModuleSiem::update_derived(double now) {
  const double window = now - settings_.start_time;
  const int n_owned = mesh->sizeLocal();
  for (int i = 0; i < n_owned; ++i) {
    const double volume =
        physics::siem_removed_volume((*energy_)(i), settings_.flow_pressure, settings_.k);
    (*volume_)(i) = volume;
    const double rate = window > 0.0 ? volume / (mesh->areaElem(i) * window) : 0.0;
    (*rate_)(i) = rate;
    if (mass_rate_ != nullptr) (*mass_rate_)(i) = settings_.wall_density * rate;
  }
}

double MeshModuleSiem::local_energy() const {
  double sum = 0.0;
  for (int i = 0; i < mesh->sizeLocal(); ++i)
    sum += (*energy_)(i);
  return sum;
}

double MeshModuleSiem::local_impacts() const {
  double sum = 0.0;
  for (int i = 0; i < mesh->sizeLocal(); ++i)
    sum += (*impacts_)(i);
  return sum;
}

std::vector<SiemTriangleTotals> MeshModuleSiem::owned_totals() const {
  std::vector<SiemTriangleTotals> rows;
  rows.reserve(mesh->sizeLocal());
  for (int i = 0; i < mesh->sizeLocal(); ++i) {
    rows.push_back({mesh->id(i), (*energy_)(i), (*impacts_)(i), i});
  }
  return rows;
}

void MeshModuleSiem::set_totals(const std::vector<SiemTriangleTotals>& rows) {
  // Every local copy (owned or ghost image) of a triangle gets its totals.
  std::unordered_map<int, std::vector<int>> copies;
  const int n_local = mesh->sizeLocal() + mesh->sizeGhost();
  for (int i = 0; i < n_local; ++i)
    copies[mesh->id(i)].push_back(i);
  for (const SiemTriangleTotals& row : rows) {
    const auto it = copies.find(row.id);
    if (it == copies.end()) continue;
    for (const int i : it->second) {
      (*energy_)(i) = row.energy;
      (*impacts_)(i) = row.impacts;
    }
  }
}

} // namespace erodem::plugins
