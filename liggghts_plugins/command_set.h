// `set` with upstream LIGGGHTS' superquadric keywords (docs/atom_style_superquadric.md):
//   set atom|type|group|region ID shape A B C blockiness N1 N2 quat X Y Z ANGLE density D ...
//
// Why a replacement: Debian's Set class was compiled without SUPERQUADRIC_ACTIVE_FLAG, so it
// rejects shape/blockiness/quat for superquadrics, and its `density`, `omegax..z` and `diameter`
// would leave mass, inertia and angular momentum inconsistent with the shape. `set` is a command
// class, so erodem registers this one under the same name (style_registry: command_override). It
// takes out the keywords it owns and hands all other keywords, in their order, to the stock Set.
//
// With atom_style superquadric it owns: shape A B C (half-axes [m]), blockiness N1 N2 (>= 2),
// quat X Y Z ANGLE (axis, degrees), quat/direct W X Y Z, density D [kg/m3], omegax/omegay/omegaz W
// [rad/s], angmom LX LY LZ [kg m2/s]; it refuses diameter and mass (they contradict the shape).
// Per atom the stock keywords act first, then these in their order; then volume, bounding radius,
// area, mass = density x volume and the principal inertia follow from the shape, and omega and
// angmom are made consistent (from whichever of the two was given last; angmom is kept otherwise).
// With any other atom style it only refuses blockiness (and shape/quat where the style has no
// shape or orientation) with a message naming the keyword and the style; the rest is stock.
#pragma once

#include "pointers.h"

namespace erodem::plugins {

class CommandSet : protected LAMMPS_NS::Pointers {
public:
  explicit CommandSet(LAMMPS_NS::LAMMPS* lmp) : Pointers(lmp) {}
  void command(int narg, char** arg);
};

} // namespace erodem::plugins
