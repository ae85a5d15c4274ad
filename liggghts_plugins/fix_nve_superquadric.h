// fix ID group nve/superquadric [integration_scheme split|0|1|2]: velocity-Verlet translation and
// rigid-body rotation of superquadric particles (docs/fix_nve_superquadric.md).
//
// Default (`split`): erodem's own rotation step, coupling/superquadric/rigid_rotation.h, between
// velocity-Verlet half kicks of the space-frame angular momentum atom->angmom with atom->torque:
// a symplectic splitting of the free rotation about the middle principal moment with Cayley
// sub-rotations of atom->quaternion (no trig, no sqrt; exact for symmetric tops), 2-4x cheaper
// than LIGGGHTS' NO_SQUISH.
// 0, 1, 2: the library's FixNVEAsphereBase (compiled and exported by Debian's LIGGGHTS 3.8, but
// registered under no name), upstream LIGGGHTS' numbering: 0 = Richardson iteration of the
// quaternion, 1 = symplectic NO_SQUISH splitting (Miller et al., J. Chem. Phys. 116, 8649, 2002),
// 2 = predictor-corrector of Euler's equations. The base reads the CFD coupling fix only if
// `couple/cfd/force/implicit` exists (split refuses to run beside it).
// This class checks the keywords and values (the base accepts any scheme number and fails, or
// dereferences CFD-coupling arrays, only at the first step) and that the atoms are superquadrics
// with mass and inertia.
#pragma once

#include "fix_nve_asphere_base.h"

namespace erodem::plugins {

class FixNveSuperquadric : public LAMMPS_NS::FixNVEAsphereBase {
public:
  FixNveSuperquadric(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg);
  void init() override;
  void initial_integrate(int vflag) override;
  void final_integrate() override;

private:
  bool split_;  // integration_scheme split (else the base's scheme 0, 1 or 2)
};

} // namespace erodem::plugins
