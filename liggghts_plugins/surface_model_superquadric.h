// `surface superquadric` (docs/gran_surface_superquadric.md): LIGGGHTS' surface-model slot 5, the
// id Debian's library reserves for superquadrics but compiles out (its header of this name then
// defines a stub that only errors). This header takes that header's place: it has the same name and
// liggghts_plugins/ comes before LIGGGHTS' include directory on the include path, so the generated
// style_surface_model.h includes this one (superquadric_gran_styles.h checks that it did).
//
// The model itself is LIGGGHTS' default surface model (the sphere formulas for vn, vtr, wr, cri, crj
// and deltan from sidata): the superquadric geometry is applied around it by the adapters, which
// hand it the effective velocity of coupling/contact/lever_arm.h in sidata.v_i / v_j and add the
// lever-arm correction to the torque afterwards (docs/physics.md, "Lever arm of superquadric
// contacts"). So every LIGGGHTS normal, tangential and rolling model in
// superquadric_gran_styles.h works unchanged on the true contact point.
//
// Keywords as in LIGGGHTS-PUBLIC's surface superquadric: curvatureLimitFactor (only 0, the default:
// the effective radius is the volume-equivalent radius (3V/4pi)^(1/3), as upstream does without a
// curvature limit), meanCurvature and gaussianCurvature (only `no`).
#ifdef SURFACE_MODEL
SURFACE_MODEL(SURFACE_SUPERQUADRIC, superquadric, 5)
#else
// First, so that a translation unit including this header directly gets the class defined where
// contact_models.h expects it (its generic ContactModel instantiates every surface model):
// contact_models.h includes this header again, through style_surface_model.h.
#include "contact_models.h"
#ifndef ERODEM_SURFACE_MODEL_SUPERQUADRIC_H
#define ERODEM_SURFACE_MODEL_SUPERQUADRIC_H
// Marks that erodem's definition, not Debian's stub, is the one in this translation unit.
#define ERODEM_SURFACE_MODEL_SUPERQUADRIC 1

#include "surface_model_default.h"

namespace LIGGGHTS {
namespace ContactModels {

template <>
class SurfaceModel<SURFACE_SUPERQUADRIC> : public SurfaceModel<SURFACE_DEFAULT> {
public:
  SurfaceModel(LAMMPS* lmp, IContactHistorySetup* hsetup, ContactModelBase* cmb);

  // Only the three superquadric keywords: LIGGGHTS' default-model energy bookkeeping
  // (computeElasticPotential, computeDissipatedEnergy) assumes sphere lever arms.
  void registerSettings(Settings& settings) {
    settings.registerDoubleSetting("curvatureLimitFactor", curvature_limit_factor_, 0.0);
    settings.registerYesNo("meanCurvature", mean_curvature_, false);
    settings.registerYesNo("gaussianCurvature", gaussian_curvature_, false);
  }
  void postSettings(IContactHistorySetup*, ContactModelBase*);

private:
  double curvature_limit_factor_ = 0.0;
  bool mean_curvature_ = false;
  bool gaussian_curvature_ = false;
};

} // namespace ContactModels
} // namespace LIGGGHTS

namespace erodem::plugins {

// Adds the name `superquadric` (id 5) to LIGGGHTS' contact-model factory and the supported
// `fix wall/gran` combinations to its wall factory; idempotent. Must run before the first
// pair_style / fix wall/gran / read_restart (register_plugin_styles does it).
void register_superquadric_contact_models();

} // namespace erodem::plugins

#endif // ERODEM_SURFACE_MODEL_SUPERQUADRIC_H
#endif // SURFACE_MODEL
