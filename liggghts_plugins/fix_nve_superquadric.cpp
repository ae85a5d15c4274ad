// fix nve/superquadric (see fix_nve_superquadric.h; docs/fix_nve_superquadric.md).
#include "fix_nve_superquadric.h"

#include <cmath>
#include <cstring>
#include <string>

#include "atom.h"
#include "error.h"

namespace erodem::plugins {

namespace {

constexpr const char* kStyle = "fix nve/superquadric";

// Checks the keywords before FixNVEAsphereBase parses them (it accepts any number as the scheme).
int checked_narg(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg) {
  auto fail = [lmp](const std::string& what) {
    lmp->error->all(FLERR, (std::string(kStyle) + ": " + what).c_str());
  };
  bool scheme_seen = false;
  for (int iarg = 3; iarg < narg; iarg += 2) {
    if (std::strcmp(arg[iarg], "integration_scheme") != 0)
      fail(std::string("unknown keyword '") + arg[iarg] + "'; valid: integration_scheme");
    if (scheme_seen) fail("keyword 'integration_scheme' given twice");
    scheme_seen = true;
    if (iarg + 1 >= narg) fail("keyword 'integration_scheme' needs a value; valid: 0, 1, 2");
    const char* value = arg[iarg + 1];
    if (std::strcmp(value, "0") != 0 && std::strcmp(value, "1") != 0 && std::strcmp(value, "2") != 0)
      fail(std::string("integration_scheme '") + value + "' invalid; valid: 0 (Richardson), "
           "1 (symplectic, default), 2 (predictor-corrector)");
  }
  return narg;
}

}  // namespace

FixNveSuperquadric::FixNveSuperquadric(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg)
    : FixNVEAsphereBase(lmp, checked_narg(lmp, narg, arg), arg) {}

void FixNveSuperquadric::init() {
  FixNVEAsphereBase::init();
  if (!atom->superquadric_flag) {
    error->all(FLERR, (std::string(kStyle) + ": needs atom_style superquadric (this run has "
                       "atom_style " + atom->atom_style + ")").c_str());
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

}  // namespace erodem::plugins
