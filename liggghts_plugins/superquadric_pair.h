// `pair_style gran model ... surface superquadric`: particle-particle contact of atom_style
// superquadric with LIGGGHTS' own contact models (docs/pair_gran.md).
//
// Debian's LIGGGHTS has no superquadric contact path, and its pair loop
// (PairStyles::Granular<CM>::compute_force, pair_gran_base.h) is one template that cannot be called
// per pair. SuperquadricPair<Style> is erodem's implementation of the same interface
// (IGranularPairStyle), registered with PairStyles::Factory for every GranStyle<..., surface
// superquadric> of for_each_superquadric_gran_style, so `pair_style gran` selects it by the hash
// of its keywords exactly as it selects the stock ones. It keeps LIGGGHTS' models (hertz, hooke,
// tangential history, rolling friction ...) and feeds them the superquadric geometry:
//   broad phase  bounding spheres (atom->radius is the bounding radius, the neighbour list's too);
//   narrow phase superquadric::pair_contact (overlap, normal, contact point), solved with the
//                lower tag as body A so every rank gets the same numbers for a pair, warm-started
//                from the previous step's normal kept in three contact-history values;
//   the model    sees volume-equivalent radii radi, radj, a centre distance r = radi + radj -
//                overlap along the true normal, and effective velocities (contact/lever_arm.h)
//                that make its sphere formulas give the relative velocity of the true contact
//                point; its torques are corrected to act about that point.
#pragma once

namespace LAMMPS_NS {
class LAMMPS;
}

namespace erodem::plugins {

// Registers the pair for every contact-model combination of for_each_superquadric_gran_style with
// LIGGGHTS' pair-style factory (once a process, before the first `pair_style` or `read_restart`).
void register_superquadric_pair_styles();

// Both directions of the name check: `surface superquadric` needs atom_style superquadric (called
// from the pair's init), and atom_style superquadric needs `surface superquadric` under
// `pair_style gran` (called from the atom style's init: the stock pair would treat the particles
// as their bounding spheres). A model combination outside superquadric_gran_styles.h is refused
// already by `pair_style` (register_superquadric_pair_styles puts a refusal in its place).
void check_pair_gran_surface(LAMMPS_NS::LAMMPS* lmp);

}  // namespace erodem::plugins
