// The LIGGGHTS contact-model combinations that work with `surface superquadric`
// (docs/gran_surface_superquadric.md): one list, visited by the wall factory registrations
// (superquadric_wall_styles.cpp) and the pair ones, so both accept the same scripts.
//
//   model             hooke (0), hooke/stiffness (1), hertz (3), hertz/stiffness (4)
//   tangential        off (0), no_history (1), history (2)
//   cohesion          off (0)
//   rolling_friction  off (0), cdt (1), epsd (2), epsd2 (3)
//
// These are the models whose formulas depend on the contact only through sidata (overlap, normal,
// relative velocities, cri/crj, radius, mass), which is what the superquadric adapters set; the
// others (cohesion, hysteresis, Luding, ...) use sphere geometry of their own. 4 x 3 x 4 = 48
// instantiations: keep them in one translation unit per factory.
#pragma once

#include <cstdint>
#include <utility>

#include "contact_models.h"
#include "surface_model_superquadric.h"

#if !defined(ERODEM_SURFACE_MODEL_SUPERQUADRIC)
#error "LIGGGHTS' stub surface_model_superquadric.h was included instead of erodem's: liggghts_plugins/ must precede LIGGGHTS' include directory"
#endif

namespace erodem::plugins {

inline constexpr int kSurfaceSuperquadric = LIGGGHTS::ContactModels::SURFACE_SUPERQUADRIC;
static_assert(kSurfaceSuperquadric == 5, "LIGGGHTS' superquadric surface id is 5");

// The type a visitor receives: Tag::type is the GranStyle.
template <typename Style> struct GranStyleTag { using type = Style; };

namespace detail {

template <typename Visitor, int N, int T, int... R>
void visit_rolling(Visitor& visit, std::integer_sequence<int, R...>) {
  (visit(GranStyleTag<LIGGGHTS::ContactModels::GranStyle<N, T, 0, R, kSurfaceSuperquadric>>{}), ...);
}
template <typename Visitor, int N, int... T>
void visit_tangential(Visitor& visit, std::integer_sequence<int, T...>) {
  (visit_rolling<Visitor, N, T>(visit, std::integer_sequence<int, 0, 1, 2, 3>{}), ...);
}
template <typename Visitor, int... N>
void visit_normal(Visitor& visit, std::integer_sequence<int, N...>) {
  (visit_tangential<Visitor, N>(visit, std::integer_sequence<int, 0, 1, 2>{}), ...);
}

} // namespace detail

// Calls visit(GranStyleTag<GranStyle<N, T, 0, R, 5>>{}) once for every supported combination.
template <typename Visitor> void for_each_superquadric_gran_style(Visitor&& visit) {
  detail::visit_normal(visit, std::integer_sequence<int, 0, 1, 3, 4>{});
}

// The part of a contact-model hash (LIGGGHTS' GranStyle::HASHCODE layout, 6 bits per model) that
// `surface superquadric` does not support: "model", "tangential", "cohesion" or
// "rolling_friction"; nullptr if the combination is supported (or the surface is not superquadric).
inline const char* unsupported_superquadric_part(int64_t hash) {
  const int normal = static_cast<int>(hash & 63), tangential = static_cast<int>((hash >> 6) & 63);
  const int cohesion = static_cast<int>((hash >> 12) & 63), rolling = static_cast<int>((hash >> 18) & 63);
  const int surface = static_cast<int>((hash >> 24) & 63);
  if (surface != kSurfaceSuperquadric) return nullptr;
  if (!(normal == 0 || normal == 1 || normal == 3 || normal == 4)) return "model";
  if (!(tangential >= 0 && tangential <= 2)) return "tangential";
  if (cohesion != 0) return "cohesion";
  if (!(rolling >= 0 && rolling <= 3)) return "rolling_friction";
  return nullptr;
}

// What `surface superquadric` allows, for error messages.
inline constexpr const char* kSuperquadricModelsAllowed =
    "model hooke | hooke/stiffness | hertz | hertz/stiffness, tangential off | no_history | history, "
    "cohesion off, rolling_friction off | cdt | epsd | epsd2";

} // namespace erodem::plugins
