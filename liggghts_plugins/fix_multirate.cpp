// fix multirate (see fix_multirate.h; docs/fix_multirate.md, docs/multirate.md).
#include "fix_multirate.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>
#include <string>

#include <mpi.h>

#include "atom.h"
#include "comm.h"
#include "contact/reach_bound.h"
#include "error.h"
#include "fix_contact_history_mesh.h"
#include "fix_mesh_surface.h"
#include "fix_neighlist_mesh.h"
#include "fix_property_atom.h"
#include "fix_wall_gran_facet_merge.h"
#include "force.h"
#include "modify.h"
#include "multirate_rotation.h"
#include "neighbor.h"
#include "tri_mesh.h"
#include "update.h"

namespace erodem::plugins {

namespace {

constexpr const char* kStyle = "fix multirate";
constexpr double kSphereInertia = 0.4;  // I = 0.4 m r^2 (solid sphere), as fix nve/sphere
// The neighbour-list reach over one step of a particle already in wall contact at its start is
// this many times its free-flight reach at a_max: the spring's stored energy can give it back at
// most about its approach speed again (the contact is dissipative). A particle not in contact
// moves at most its free-flight reach until a contact begins and no faster after it.
constexpr double kReachInContact = 2.0;
// Largest rotation [rad] of one rotation step within a superquadric's long step: the splitting's
// orientation error per step grows as the cube of the angle (about 1e-5 relative at 0.05 rad,
// where a fixed run at dt_c is for a particle spinning at 0.05 / dt_c).
constexpr double kMaxLongStepAngle = 0.05;

using contact::Vec3;

Vec3 vec(const double* a) { return {a[0], a[1], a[2]}; }

std::string num(double x) {
  std::ostringstream s;
  s.precision(6);
  s << x;
  return s.str();
}

}  // namespace

void FixMultirate::fail_one(const std::string& what) {
  // Error::one prints to stdout and then MPI_Abort()s without flushing it: the line goes to the
  // unbuffered stderr as well, so that it is seen.
  const std::string msg = std::string(kStyle) + ": " + what;
  std::fprintf(stderr, "ERROR on proc %d: %s\n", comm->me, msg.c_str());
  error->one(FLERR, msg.c_str());
}

const KeywordTable<MultirateOptions>& FixMultirate::keywords() {
  using O = MultirateOptions;
  static const KeywordTable<MultirateOptions> table(
      kStyle,
      {
          {{"wall", {word("WALLID")}, "-", "",
            "the fix wall/gran (mesh walls) whose contacts this fix resolves", /*required=*/true},
           [](O& o, const Values& v) { o.wall = v[0].word; }},
          {{"substeps", {integer_at_least("N", 1)}, "-", "",
            "contact sub-steps per global step: dt_c = timestep / N", /*required=*/true},
           [](O& o, const Values& v) { o.substeps = static_cast<int>(v[0].integer); }},
          {{"a_max", {positive("A")}, "m/s2", "10000",
            "bound on |non-contact acceleration| (gas, gravity), checked every step"},
           [](O& o, const Values& v) { o.a_max = v[0].number; }},
      });
  return table;
}

FixMultirate::FixMultirate(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg)
    : LAMMPS_NS::Fix(lmp, narg, arg) {
  try {
    options_ = keywords().parse(narg - 3, arg + 3);
  } catch (const KeywordError& e) {
    error->all(FLERR, e.what());
  }
  time_integrate = 1;
  force_reneighbor = 1;
  next_reneighbor = -1;
  restart_global = 1;
  vector_flag = 1;
  size_vector = 4;
  global_freq = 1;
  extvector = 1;
}

int FixMultirate::setmask() {
  using namespace LAMMPS_NS::FixConst;
  return INITIAL_INTEGRATE | PRE_NEIGHBOR | POST_FORCE;
}

void FixMultirate::post_create_pre_restart() {
  // The last sub-step's wall force and torque per particle (restart yes, no ghost communication).
  // Created here, not in the constructor: LIGGGHTS would put it into this fix's slot.
  std::string name = std::string("multirate_wall_force_") + id;
  std::vector<std::string> words = {name, "all", "property/atom", name, "vector", "yes", "no", "no",
                                    "0", "0", "0", "0", "0", "0"};
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(&w[0]);
  wall_force_ = modify->add_fix_property_atom(static_cast<int>(argv.size()), argv.data(), style);
}

void FixMultirate::init() {
  auto fail = [this](const std::string& what) {
    error->all(FLERR, (std::string(kStyle) + ": " + what).c_str());
  };
  // Parcels (coarsegraining) need nothing of their own: LIGGGHTS' radius and mass are the
  // parcel's (alpha r, alpha^3 m), so the bound uses the contact radius alpha r, and the wall
  // fix's contact model reads the parcel contact law from the registry (parcel_contact.h).
  superquadric_ = atom->superquadric_flag != 0;
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    fail("needs atom_style sphere, granular or superquadric (radius, mass, omega, torque)");
  if (superquadric_ && (!atom->angmom_flag || atom->quaternion == nullptr || atom->inertia == nullptr))
    fail("superquadric particles need angular momentum, orientation and inertia (atom_style "
         "superquadric)");
  if (force->pair != nullptr)
    fail(std::string("particle-particle contacts are not sub-stepped: the run must have "
                     "`pair_style none` (this run has pair_style ") +
         force->pair_style + "); docs/multirate.md gives their measured frequency");

  const int iwall = modify->find_fix(options_.wall.c_str());
  if (iwall < 0) fail("wall '" + options_.wall + "': no fix with this ID");
  wall_ = dynamic_cast<FixWallGranFacetMerge*>(modify->fix[iwall]);
  if (wall_ == nullptr)
    fail("wall '" + options_.wall + "' is a fix " + modify->fix[iwall]->style +
         "; allowed: a fix wall/gran with mesh walls");
  if (!wall_->is_mesh_wall())
    fail("wall '" + options_.wall + "' is a primitive wall; allowed: mesh walls only");
  if (!wall_->merges_facets())
    fail("wall '" + options_.wall + "' has facet_merge_angle 0; fix multirate resolves contacts "
         "through the facet-merge path (facet_merge_angle > 0)");

  // Order: the wall fix (delegated), gravity and the gas forces act in post_force before this fix,
  // which holds their sum over the step; no other fix may integrate the particles.
  int me = -1;
  for (int i = 0; i < modify->nfix; ++i)
    if (modify->fix[i] == this) me = i;
  for (int i = 0; i < modify->nfix; ++i) {
    LAMMPS_NS::Fix* f = modify->fix[i];
    if (f == this) continue;
    if (f->time_integrate && (f->groupbit & groupbit))
      fail(std::string("fix ") + f->id + " (" + f->style + ") also integrates these particles; "
           "fix multirate replaces it");
    const bool force_fix = std::strcmp(f->style, "gravity") == 0 ||
                           std::strcmp(f->style, "cfd/frozen") == 0 || f == wall_;
    if (force_fix && i > me)
      fail(std::string("fix ") + f->id + " (" + f->style + ") is defined after this fix; define "
           "fix multirate after the wall, gravity and gas forces (it holds their sum over the step)");
  }
  if (restart_substeps_ > 0 && restart_substeps_ != options_.substeps)
    fail("substeps " + std::to_string(options_.substeps) + " differs from the restart file's " +
         std::to_string(restart_substeps_) + "; a restarted run must keep N (contact steps are "
         "counted on the dt_c grid)");
  wall_->delegate_mesh_contacts();
  reset_dt();
  if (comm->me == 0 && screen) {
    std::fprintf(screen,
                 "fix multirate %s: global step %g s, contact sub-step %g s (N = %d), a_max %g "
                 "m/s^2, skin %g m\n",
                 id, dt_, dtc_, options_.substeps, options_.a_max, neighbor->skin);
  }
}

void FixMultirate::reset_dt() {
  dt_ = update->dt;
  dtc_ = dt_ / options_.substeps;
}

void FixMultirate::setup(int) {
  long_steps_ = substepped_ = contact_substeps_ = forced_rebuilds_ = rotation_steps_ = 0;
  lists_stale_ = true;
}

void FixMultirate::setup_pre_neighbor() { pre_neighbor(); }

void FixMultirate::pre_neighbor() {
  const int nlocal = atom->nlocal;
  x_build_.resize(3 * static_cast<size_t>(nlocal));
  for (int i = 0; i < nlocal; ++i)
    for (int d = 0; d < 3; ++d) x_build_[3 * i + d] = atom->x[i][d];
  lists_stale_ = true;
}

double FixMultirate::reach(int i) const {
  const double* w = wall_force_->array_atom[i];  // the last sub-step's wall force: 0 if free
  const bool in_contact = w[0] != 0.0 || w[1] != 0.0 || w[2] != 0.0;
  return (in_contact ? kReachInContact : 1.0) *
         contact::free_flight_reach(vec(atom->v[i]), options_.a_max, dt_);
}

void FixMultirate::initial_integrate(int) {
  // Nothing moves here (the step is taken in post_force, after the forces); decide whether the
  // mesh neighbour lists must be rebuilt to stay complete over this step's reach.
  const int nlocal = atom->nlocal;
  const double half_skin = 0.5 * neighbor->skin;
  int need = static_cast<size_t>(nlocal) * 3 != x_build_.size() ? 1 : 0;
  for (int i = 0; i < nlocal && !need; ++i) {
    if (!(atom->mask[i] & groupbit)) continue;
    const double* x = atom->x[i];
    const double dx = x[0] - x_build_[3 * i], dy = x[1] - x_build_[3 * i + 1],
                 dz = x[2] - x_build_[3 * i + 2];
    if (std::sqrt(dx * dx + dy * dy + dz * dz) + reach(i) > half_skin) need = 1;
  }
  int any = 0;
  MPI_Allreduce(&need, &any, 1, MPI_INT, MPI_MAX, world);
  if (any) {
    next_reneighbor = update->ntimestep;
    forced_rebuilds_ += 1;
  }
}

void FixMultirate::build_triangle_lists() {
  const int nlocal = atom->nlocal;
  const int n_mesh = wall_->n_meshes();
  first_.assign(n_mesh, {});
  tris_.assign(n_mesh, {});
  for (int m = 0; m < n_mesh; ++m) {
    LAMMPS_NS::FixMeshSurface* fix_mesh = wall_->mesh_list()[m];
    LAMMPS_NS::TriMesh* mesh = fix_mesh->triMesh();
    LAMMPS_NS::FixNeighlistMesh* neighbours = fix_mesh->meshNeighlist();
    const int n_tri = mesh->sizeLocal() + mesh->sizeGhost();
    std::vector<int>& first = first_[m];
    std::vector<int>& tris = tris_[m];
    first.assign(nlocal + 1, 0);
    for (int t = 0; t < n_tri; ++t)
      for (int ip : neighbours->get_contact_list(t))
        if (ip < nlocal) ++first[ip + 1];
    for (int i = 0; i < nlocal; ++i) first[i + 1] += first[i];
    tris.assign(first[nlocal], 0);
    std::vector<int> fill(first.begin(), first.end() - 1);
    for (int t = 0; t < n_tri; ++t)
      for (int ip : neighbours->get_contact_list(t))
        if (ip < nlocal) tris[fill[ip]++] = t;
  }
  lists_stale_ = false;
}

bool FixMultirate::contact_possible(int i, double a_abs) const {
  // The contact distance is the wall fix's (radius x contact distance factor: cohesion models
  // resolve contacts up to it).
  const double r_c = atom->radius[i] * neighbor->contactDistanceFactor;
  double* x = atom->x[i];
  const Vec3 v = vec(atom->v[i]);
  for (int m = 0; m < wall_->n_meshes(); ++m) {
    LAMMPS_NS::TriMesh* mesh = wall_->mesh_list()[m]->triMesh();
    for (int k = first_[m][i]; k < first_[m][i + 1]; ++k) {
      const int t = tris_[m][k];
      double delta[3], bary[3], sn[3], node0[3];
      int barysign;
      const double gap = mesh->resolveTriSphereContactBary(i, t, r_c, x, delta, bary, barysign,
                                                           false);
      const double dist = gap + r_c;
      if (!(dist > 0.0)) return true;
      mesh->surfaceNorm(t, sn);
      mesh->node(t, 0, node0);
      const double s = (x[0] - node0[0]) * sn[0] + (x[1] - node0[1]) * sn[1] +
                       (x[2] - node0[2]) * sn[2];
      const double side = s >= 0.0 ? 1.0 : -1.0;
      const contact::TriangleGap tri{gap,
                                     {-delta[0] / dist, -delta[1] / dist, -delta[2] / dist},
                                     std::fabs(s) - r_c,
                                     {side * sn[0], side * sn[1], side * sn[2]}};
      if (!contact::contact_excluded(tri, v, a_abs, dt_)) return true;
    }
  }
  return false;
}

void FixMultirate::long_step(int i) {
  // Velocity Verlet under the held force: exact for a constant force. Superquadrics rotate by
  // one splitting step of Dt under the held torque (multirate_rotation.h), as fix
  // nve/superquadric would at timestep Dt; the bound needs no orientation (bounding sphere).
  const double dtf = 0.5 * dt_ * force->ftm2v;
  const double dtfm = dtf / atom->rmass[i];
  double *x = atom->x[i], *v = atom->v[i], *f = atom->f[i];
  double *omega = atom->omega[i], *torque = atom->torque[i];
  for (int d = 0; d < 3; ++d) {
    v[d] += dtfm * f[d];
    x[d] += dt_ * v[d];
    v[d] += dtfm * f[d];
  }
  if (superquadric_) {
    // The rotation in M splitting steps of Dt/M, each turning the body by at most
    // kMaxLongStepAngle (a fast-spinning body would otherwise turn by radians in one step; the
    // centre's path and the bound do not depend on it). M <= N while |omega| dt_c stays below
    // that angle, i.e. never more rotation steps than the fixed path takes.
    const double w = std::sqrt(omega[0] * omega[0] + omega[1] * omega[1] + omega[2] * omega[2]);
    const int m = std::max(1, static_cast<int>(std::ceil(w * dt_ / kMaxLongStepAngle)));
    const double h = dt_ / m;
    const double kick = h * force->ftm2v;
    for (int k = 0; k < m; ++k) {
      multirate_rotation::first_half(h, kick, torque, atom->inertia[i], atom->quaternion[i],
                                     atom->angmom[i], omega);
      multirate_rotation::second_half(kick, torque, atom->inertia[i], atom->quaternion[i],
                                      atom->angmom[i], omega);
    }
    rotation_steps_ += m;
    return;
  }
  const double dtirotate = dtf / kSphereInertia / (atom->radius[i] * atom->radius[i] * atom->rmass[i]);
  for (int d = 0; d < 3; ++d) omega[d] += 2.0 * dtirotate * torque[d];
}

void FixMultirate::sub_step(int i) {
  const double m = atom->rmass[i];
  const double r = atom->radius[i];
  const double dtf = 0.5 * dtc_ * force->ftm2v;
  const double dtfm = dtf / m;
  const double dtirotate = dtf / kSphereInertia / (r * r * m);
  double *x = atom->x[i], *v = atom->v[i], *f = atom->f[i];
  double *omega = atom->omega[i], *torque = atom->torque[i];
  double* stored = wall_force_->array_atom[i];  // f_w (3), torque_w (3) of the last sub-step
  const double f_held[3] = {f[0], f[1], f[2]};
  const double t_held[3] = {torque[0], torque[1], torque[2]};
  double f_tot[3], t_tot[3];
  for (int d = 0; d < 3; ++d) {
    f_tot[d] = f_held[d] + stored[d];
    t_tot[d] = t_held[d] + stored[3 + d];
  }

  // LIGGGHTS' clock reads the sub-step's for the wall fix's contact model (tangential spring
  // increment dt) and fix wear/siem's module (step numbers of contact episodes, dt, time): the
  // sub-steps are the fine grid's steps (step - 1) N + k, as a fixed run at dt_c counts them.
  const double dt_save = update->dt;
  const LAMMPS_NS::bigint step_save = update->ntimestep;
  const double atime_save = update->atime;
  const LAMMPS_NS::bigint atimestep_save = update->atimestep;
  const double t_begin = atime_save + static_cast<double>(step_save - 1 - atimestep_save) * dt_save;
  const LAMMPS_NS::bigint fine0 = (step_save - 1) * options_.substeps;
  const double half_skin = 0.5 * neighbor->skin;

  const double kick = dtc_ * force->ftm2v;  // superquadrics: torque kick per sub-step
  update->dt = dtc_;
  for (int k = 1; k <= options_.substeps; ++k) {
    for (int d = 0; d < 3; ++d) {
      v[d] += dtfm * f_tot[d];
      x[d] += dtc_ * v[d];
      if (!superquadric_) omega[d] += dtirotate * t_tot[d];
    }
    if (superquadric_)
      multirate_rotation::first_half(dtc_, kick, t_tot, atom->inertia[i], atom->quaternion[i],
                                     atom->angmom[i], omega);
    const double dx = x[0] - x_build_[3 * i], dy = x[1] - x_build_[3 * i + 1],
                 dz = x[2] - x_build_[3 * i + 2];
    if (std::sqrt(dx * dx + dy * dy + dz * dz) > half_skin) {
      update->dt = dt_save;
      update->ntimestep = step_save;
      fail_one("particle " + std::to_string(atom->tag[i]) + " moved more than skin/2 = " +
               num(half_skin) + " m from its neighbour-list position within one step; its wall "
               "list may be incomplete: raise the neighbor skin or lower the timestep");
    }
    update->ntimestep = fine0 + k;
    update->atimestep = update->ntimestep;
    update->atime = t_begin + k * dtc_;
    for (int d = 0; d < 3; ++d) f[d] = torque[d] = 0.0;
    for (int mesh = 0; mesh < wall_->n_meshes(); ++mesh) {
      const int n = first_[mesh][i + 1] - first_[mesh][i];
      if (n > 0) wall_->resolve_particle_contacts(mesh, i, &tris_[mesh][first_[mesh][i]], n);
    }
    for (int d = 0; d < 3; ++d) {
      stored[d] = f[d];
      stored[3 + d] = torque[d];
      f_tot[d] = f_held[d] + stored[d];
      t_tot[d] = t_held[d] + stored[3 + d];
      v[d] += dtfm * f_tot[d];
      if (!superquadric_) omega[d] += dtirotate * t_tot[d];
    }
    if (superquadric_)
      multirate_rotation::second_half(kick, t_tot, atom->inertia[i], atom->quaternion[i],
                                      atom->angmom[i], omega);
  }
  update->dt = dt_save;
  update->ntimestep = step_save;
  update->atime = atime_save;
  update->atimestep = atimestep_save;
  for (int d = 0; d < 3; ++d) {
    f[d] = f_tot[d];
    torque[d] = t_tot[d];
  }
}

void FixMultirate::post_force(int) {
  const int nlocal = atom->nlocal;
  if (static_cast<size_t>(nlocal) * 3 != x_build_.size())
    fail_one("the number of local particles changed without a neighbour rebuild (internal error)");
  if (lists_stale_) build_triangle_lists();
  for (int m = 0; m < wall_->n_meshes(); ++m) {
    LAMMPS_NS::FixContactHistoryMesh* history = wall_->mesh_list()[m]->contactHistory();
    if (history) history->markAllContacts();  // hands every particle its keep flags
  }
  for (int i = 0; i < nlocal; ++i) {
    if (!(atom->mask[i] & groupbit)) continue;
    const double* f = atom->f[i];
    const double a_abs = std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]) / atom->rmass[i];
    if (a_abs > options_.a_max)
      fail_one("particle " + std::to_string(atom->tag[i]) + " has a non-contact acceleration of " +
               num(a_abs) + " m/s^2, above a_max " + num(options_.a_max) +
               " (the neighbour-list reach is computed with it); raise a_max");
    if (contact_possible(i, a_abs)) {
      sub_step(i);
      substepped_ += 1;
      contact_substeps_ += options_.substeps;
    } else {
      long_step(i);
      long_steps_ += 1;
    }
  }
}

double FixMultirate::compute_vector(int n) {
  const double mine[3] = {long_steps_, substepped_, contact_substeps_};
  if (n == 3) return forced_rebuilds_;
  double all = 0.0;
  MPI_Allreduce(&mine[n], &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all;
}

void FixMultirate::post_run() {
  double mine[4] = {long_steps_, substepped_, contact_substeps_, rotation_steps_}, all[4];
  MPI_Allreduce(mine, all, 4, MPI_DOUBLE, MPI_SUM, world);
  if (comm->me != 0) return;
  const double particle_steps = all[0] + all[1];
  const double fixed = particle_steps * options_.substeps;
  const double taken = all[0] + all[2];
  char line[1024];
  std::snprintf(line, sizeof line,
                "fix multirate %s: %.0f particle-steps of %g s: %.0f long, %.0f sub-stepped "
                "(%.0f contact sub-steps of %g s), %.0f forced neighbour rebuilds; "
                "particle-steps at dt_c: fixed %.0f, multirate %.0f, ratio %.4g\n",
                id, particle_steps, dt_, all[0], all[1], all[2], dtc_, forced_rebuilds_, fixed,
                taken, taken > 0 ? fixed / taken : 0.0);
  if (superquadric_) {
    const size_t used = std::strlen(line);
    std::snprintf(line + used, sizeof line - used,
                  "fix multirate %s: superquadric rotation in the long steps: %.0f rotation "
                  "steps (%.4g per long step; at most %g rad each)\n",
                  id, all[3], all[0] > 0 ? all[3] / all[0] : 0.0, kMaxLongStepAngle);
  }
  if (screen) std::fputs(line, screen);
  if (logfile) std::fputs(line, logfile);
}

void FixMultirate::write_restart(FILE* fp) {
  if (comm->me != 0) return;
  const double list[1] = {static_cast<double>(options_.substeps)};
  const int bytes = sizeof list;  // LAMMPS' convention: the size in bytes, then the data
  std::fwrite(&bytes, sizeof(int), 1, fp);
  std::fwrite(list, sizeof(double), 1, fp);
}

void FixMultirate::restart(char* buf) {
  const auto* list = reinterpret_cast<const double*>(buf);
  restart_substeps_ = static_cast<int>(list[0]);
}

} // namespace erodem::plugins
