// compute ID group erotate/superquadric: rotational kinetic energy of the group's superquadric
// particles, sum of 1/2 omega . I omega with I the principal inertia in the body frame
// (docs/compute_erotate_superquadric.md). LIGGGHTS-PUBLIC's style of this name is compiled out of
// Debian's LIGGGHTS 3.8; the energy of one body is coupling/superquadric/rotational_energy.h.
#pragma once

#include "compute.h"

namespace erodem::plugins {

class ComputeErotateSuperquadric : public LAMMPS_NS::Compute {
public:
  ComputeErotateSuperquadric(LAMMPS_NS::LAMMPS* lmp, int& iarg, int narg, char** arg);
  void init() override;
  double compute_scalar() override;  // [J], summed over all ranks
};

} // namespace erodem::plugins
