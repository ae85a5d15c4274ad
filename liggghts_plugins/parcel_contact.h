// Coarse graining in the contacts: the parcel contact law applied to the values LIGGGHTS' contact
// models read (docs/command_coarsegraining.md, docs/physics.md "Contact law of a parcel").
//
// Why here and how: every granular contact model of LIGGGHTS 3.8 (pair gran, fix wall/gran, and
// any plugin model) reads its per-type-pair parameters from force->registry, where each run's
// init builds them from the property/global fixes through the creator functions of
// global_properties.h (MODEL_PARAMS::createKn, ...). erodem defines the creators of k_n, k_t,
// gamman(_abs), gammat(_abs) and coeffFrict itself (coarse_graining_interposition.cpp, in the
// executable: the library takes their addresses through its GOT, so its models get these), and
// they build the parcel's values with physics::cg_contact_law, the one place of the scaling, and
// log original -> parcel. So the pair and the wall contacts (and the superquadric adapters, which
// read the same registry) see the parcel's law with no per-model copy. Rolling friction and
// cohesion parameters are refused under coarse graining. The stock models call Error::cg when
// coarse graining is on; erodem answers from one table (coarse_graining_model_check): the models
// whose parcel law is honoured run, any other is refused by name (model_check error) or runs
// unscaled with a warning (model_check warn).
#pragma once

#include <string>
#include <vector>

#include "physics/coarse_graining.h"

class PropertyRegistry;
class MatrixProperty;
namespace LAMMPS_NS {
class LAMMPS;
}

namespace erodem::plugins {

// What the coarsegraining command set (one per LAMMPS instance).
struct CoarseGrainingSettings {
  bool active = false;
  double alpha = 1.0;               // every type (coarsegraining ALPHA)
  std::vector<double> per_type;     // or one per atom type (coarsegraining per_type A1 ... AN)
  physics::CgFriction friction = physics::CgFriction::Unchanged;
  bool model_check_error = true;    // false: warn and run unscaled
};

CoarseGrainingSettings& coarse_graining_settings(LAMMPS_NS::LAMMPS* lmp);

// alpha of atom type `type` (1-based), or an error naming the type if per_type has none for it.
double coarse_graining_alpha(LAMMPS_NS::LAMMPS* lmp, int type);

// The alpha a contact between types i and j is scaled with: equal alphas, or the one > 1 when the
// other is 1 (a wall material type, or an original); two different alphas > 1 are refused.
double pair_alpha(LAMMPS_NS::LAMMPS* lmp, int itype, int jtype, const char* property);

// Hooks of the interposed functions: PropertyRegistry::init (each run), the creators of the
// parcel-scaled properties (name: "k_n", "k_t", "gamman", "gammat", "gamman_abs", "gammat_abs",
// "coeffFrict"; without coarse graining the user's values, as the stock creators) and of those
// without a parcel law (refused or warned).
void parcel_contact_registry_init(LAMMPS_NS::LAMMPS* lmp);
MatrixProperty* parcel_contact_property(PropertyRegistry& registry, const char* name,
                                       const char* caller);
void parcel_contact_unscalable(PropertyRegistry& registry, const char* name, const char* caller);

// Hook of the interposed Error::cg: `what` is the stock caller's name ("model hooke/stiffness").
void coarse_graining_model_check(LAMMPS_NS::LAMMPS* lmp, const char* file, int line,
                                 const char* what);

}  // namespace erodem::plugins
