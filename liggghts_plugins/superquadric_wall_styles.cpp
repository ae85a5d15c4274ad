// The `fix wall/gran` creators of `surface superquadric`: one per combination of
// superquadric_gran_styles.h (48 instantiations of SuperquadricWall; kept in this one file).
#include "superquadric_wall.h"

#include <iostream>
#include <sstream>

namespace erodem::plugins {

namespace {

template <typename Style>
LIGGGHTS::Walls::IGranularWall* create_superquadric_wall(LAMMPS_NS::LAMMPS* lmp,
                                                         LAMMPS_NS::FixWallGran* parent,
                                                         int64_t hash) {
  return new SuperquadricWall<LIGGGHTS::ContactModels::ContactModel<Style>>(lmp, parent, hash);
}

} // namespace

void register_superquadric_wall_styles() {
  // Debian's library already has wall creators for four of these hashes (hooke and
  // hooke/stiffness with surface superquadric, from its whitelist), built on its stub
  // SurfaceModel<5> that only errors; ours replace them. The factory reports every replacement on
  // std::cerr as a "style collision": expected here, so it is not shown.
  std::ostringstream collisions;
  std::streambuf* cerr_buffer = std::cerr.rdbuf(collisions.rdbuf());
  for_each_superquadric_gran_style([](auto tag) {
    using Style = typename decltype(tag)::type;
    LIGGGHTS::Walls::Factory::instance().addStyle("gran", static_cast<int>(Style::HASHCODE),
                                                  &create_superquadric_wall<Style>);
  });
  std::cerr.rdbuf(cerr_buffer);
}

} // namespace erodem::plugins
