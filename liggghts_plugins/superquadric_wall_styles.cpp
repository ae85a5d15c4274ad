// The `fix wall/gran` creators of `surface superquadric`: one per combination of
// superquadric_gran_styles.h (48 instantiations of SuperquadricWall; kept in this one file).
#include "superquadric_wall.h"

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
  for_each_superquadric_gran_style([](auto tag) {
    using Style = typename decltype(tag)::type;
    LIGGGHTS::Walls::Factory::instance().addStyle("gran", static_cast<int>(Style::HASHCODE),
                                                  &create_superquadric_wall<Style>);
  });
}

} // namespace erodem::plugins
