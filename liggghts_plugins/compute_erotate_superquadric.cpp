// compute erotate/superquadric (see compute_erotate_superquadric.h).
#include "compute_erotate_superquadric.h"

#include <mpi.h>

#include <string>

#include "atom.h"
#include "error.h"
#include "superquadric/rotational_energy.h"
#include "update.h"

namespace erodem::plugins {

namespace {
constexpr const char* kStyle = "compute erotate/superquadric";
}

ComputeErotateSuperquadric::ComputeErotateSuperquadric(LAMMPS_NS::LAMMPS* lmp, int& iarg, int narg,
                                                       char** arg)
    : Compute(lmp, iarg, narg, arg) {
  if (iarg < narg) {
    error->all(FLERR, (std::string(kStyle) + ": unknown keyword '" + arg[iarg] +
                       "'; this compute takes none").c_str());
  }
  scalar_flag = 1;
  extscalar = 1;
}

void ComputeErotateSuperquadric::init() {
  if (!atom->superquadric_flag) {
    error->all(FLERR, (std::string(kStyle) + ": needs atom_style superquadric (this run has "
                       "atom_style " + atom->atom_style + ")").c_str());
  }
}

double ComputeErotateSuperquadric::compute_scalar() {
  invoked_scalar = update->ntimestep;
  double local = 0.0;
  for (int i = 0; i < atom->nlocal; ++i) {
    if (!(atom->mask[i] & groupbit)) continue;
    const double* q = atom->quaternion[i];
    local += superquadric::rotational_energy(Eigen::Quaterniond(q[0], q[1], q[2], q[3]),
                                             Eigen::Vector3d(atom->inertia[i]),
                                             Eigen::Vector3d(atom->angmom[i]));
  }
  MPI_Allreduce(&local, &scalar, 1, MPI_DOUBLE, MPI_SUM, world);
  return scalar;
}

}  // namespace erodem::plugins
