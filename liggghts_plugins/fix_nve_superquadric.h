// fix ID group nve/superquadric [integration_scheme 0|1|2]: velocity-Verlet translation and
// rigid-body rotation of superquadric particles (docs/fix_nve_superquadric.md).
//
// The integrator is the library's FixNVEAsphereBase (compiled and exported by Debian's LIGGGHTS 3.8,
// but registered under no name): it advances atom->x, v with f/rmass and the orientation
// atom->quaternion, angular momentum atom->angmom and omega with atom->torque, in the principal
// frame of atom->inertia. Schemes (upstream LIGGGHTS' numbering): 0 = Richardson iteration of the
// quaternion, 1 = symplectic NO_SQUISH splitting (Miller et al., J. Chem. Phys. 116, 8649, 2002;
// default), 2 = predictor-corrector of Euler's equations. This subclass adds what the base does not
// check: its keywords and values (the base accepts any scheme number and fails, or dereferences
// CFD-coupling arrays, only at the first step) and that the atoms are superquadrics with mass and
// inertia. The base needs no orientation fix (unlike fix nve/asphere, which crashes without
// `updateRotation`): it reads the CFD coupling fix only if `couple/cfd/force/implicit` exists.
#pragma once

#include "fix_nve_asphere_base.h"

namespace erodem::plugins {

class FixNveSuperquadric : public LAMMPS_NS::FixNVEAsphereBase {
public:
  FixNveSuperquadric(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg);
  void init() override;
};

} // namespace erodem::plugins
