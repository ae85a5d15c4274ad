// fix nve/superquadric (see fix_nve_superquadric.h; docs/fix_nve_superquadric.md).
#include "fix_nve_superquadric.h"

#include <cmath>
#include <cstring>
#include <string>

#include "atom.h"
#include "error.h"
#include "modify.h"
#include "multirate_rotation.h"

namespace erodem::plugins {

namespace {

constexpr const char* kStyle = "fix nve/superquadric";
constexpr const char* kSplit = "split";

// True for integration_scheme split (given or by default), false for one of the base's 0, 1, 2.
bool parse_scheme(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg) {
  auto fail = [lmp](const std::string& what) {
    lmp->error->all(FLERR, (std::string(kStyle) + ": " + what).c_str());
  };
  bool scheme_seen = false, split = true;
  for (int iarg = 3; iarg < narg; iarg += 2) {
    if (std::strcmp(arg[iarg], "integration_scheme") != 0)
      fail(std::string("unknown keyword '") + arg[iarg] + "'; valid: integration_scheme");
    if (scheme_seen) fail("keyword 'integration_scheme' given twice");
    scheme_seen = true;
    if (iarg + 1 >= narg)
      fail("keyword 'integration_scheme' needs a value; valid: 0, 1, 2, split");
    const char* value = arg[iarg + 1];
    split = std::strcmp(value, kSplit) == 0;
    if (!split && std::strcmp(value, "0") != 0 && std::strcmp(value, "1") != 0 &&
        std::strcmp(value, "2") != 0)
      fail(std::string("integration_scheme '") + value + "' invalid; valid: 0 (Richardson), "
           "1 (NO_SQUISH), 2 (predictor-corrector), split (default)");
  }
  return split;
}

// The base parses integration_scheme as a number: it sees the keyword only for 0, 1, 2.
int base_narg(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg) {
  return parse_scheme(lmp, narg, arg) ? 3 : narg;
}

}  // namespace

FixNveSuperquadric::FixNveSuperquadric(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg)
    : FixNVEAsphereBase(lmp, base_narg(lmp, narg, arg), arg), split_(parse_scheme(lmp, narg, arg)) {}

void FixNveSuperquadric::init() {
  FixNVEAsphereBase::init();
  if (!atom->superquadric_flag) {
    error->all(FLERR, (std::string(kStyle) + ": needs atom_style superquadric (this run has "
                       "atom_style " + atom->atom_style + ")").c_str());
  }
  if (split_) {
    for (int ifix = 0; ifix < modify->nfix; ++ifix) {
      if (std::strcmp(modify->fix[ifix]->style, "couple/cfd/force/implicit") == 0)
        error->all(FLERR, (std::string(kStyle) + ": integration_scheme split does not take the "
                           "implicit hydrodynamic torque of fix couple/cfd/force/implicit; use "
                           "integration_scheme 1").c_str());
    }
  }
  // Every integrated atom needs a mass, principal moments and a unit orientation.
  for (int i = 0; i < atom->nlocal; ++i) {
    if (!(atom->mask[i] & groupbit)) continue;
    const double* q = atom->quaternion[i];
    const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (!(atom->rmass[i] > 0) || !(atom->inertia[i][0] > 0) || !(atom->inertia[i][1] > 0) ||
        !(atom->inertia[i][2] > 0) || !(std::abs(norm - 1.0) < 1e-6)) {
      error->one(FLERR, (std::string(kStyle) + ": atom " + std::to_string(atom->tag[i]) +
                         " has no positive mass and inertia or no unit quaternion; give it a "
                         "shape and density with `set ... shape A B C blockiness N1 N2 density D`")
                            .c_str());
    }
  }
}

// Velocity Verlet: half kicks of v and L (dtf = dt/2 in SI), a whole drift of x and of q.
void FixNveSuperquadric::initial_integrate(int vflag) {
  if (!split_) return FixNVEAsphereBase::initial_integrate(vflag);
  double **x = atom->x, **v = atom->v, **f = atom->f, **omega = atom->omega;
  double **angmom = atom->angmom, **torque = atom->torque, **quat = atom->quaternion;
  double **inertia = atom->inertia, *rmass = atom->rmass;
  const int* mask = atom->mask;
  const int nlocal = igroup == atom->firstgroup ? atom->nfirst : atom->nlocal;
  for (int i = 0; i < nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    const double dtfm = dtf / rmass[i];
    for (int k = 0; k < 3; ++k) {
      v[i][k] += dtfm * f[i][k];
      x[i][k] += dtv * v[i][k];
    }
    multirate_rotation::first_half(dtv, 2.0 * dtf, torque[i], inertia[i], quat[i], angmom[i],
                                   omega[i]);
  }
}

void FixNveSuperquadric::final_integrate() {
  if (!split_) return FixNVEAsphereBase::final_integrate();
  double **v = atom->v, **f = atom->f, **omega = atom->omega;
  double **angmom = atom->angmom, **torque = atom->torque, **quat = atom->quaternion;
  double **inertia = atom->inertia, *rmass = atom->rmass;
  const int* mask = atom->mask;
  const int nlocal = igroup == atom->firstgroup ? atom->nfirst : atom->nlocal;
  for (int i = 0; i < nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    const double dtfm = dtf / rmass[i];
    for (int k = 0; k < 3; ++k) v[i][k] += dtfm * f[i][k];
    multirate_rotation::second_half(2.0 * dtf, torque[i], inertia[i], quat[i], angmom[i],
                                    omega[i]);
  }
}

}  // namespace erodem::plugins
