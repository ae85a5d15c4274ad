// `surface superquadric` (surface_model_superquadric.h, docs/gran_surface_superquadric.md).
#include "surface_model_superquadric.h"

#include <cstdio>
#include <string>

#include "atom.h"
#include "error.h"
#include "superquadric_gran_styles.h"
#include "superquadric_wall.h"

namespace LIGGGHTS {
namespace ContactModels {

SurfaceModel<SURFACE_SUPERQUADRIC>::SurfaceModel(LAMMPS* lmp, IContactHistorySetup* hsetup,
                                                 ContactModelBase* cmb)
    : SurfaceModel<SURFACE_DEFAULT>(lmp, hsetup, cmb) {
  if (!atom->superquadric_flag) {
    const std::string msg = std::string("surface superquadric needs atom_style superquadric (this "
                                        "run's atom style is '") +
                            (atom->atom_style ? atom->atom_style : "?") +
                            "'); remove `surface superquadric` for spheres";
    error->all(FLERR, msg.c_str());
  }
}

void SurfaceModel<SURFACE_SUPERQUADRIC>::postSettings(IContactHistorySetup*, ContactModelBase*) {
  // The curvature-limited radius of LIGGGHTS-PUBLIC is not implemented: refuse rather than ignore.
  if (curvature_limit_factor_ != 0.0) {
    char msg[200];
    std::snprintf(msg, sizeof msg,
                  "surface superquadric: curvatureLimitFactor %g is not supported; allowed: 0 (the "
                  "default: the contact radius is the volume-equivalent radius)",
                  curvature_limit_factor_);
    error->all(FLERR, msg);
  }
  if (mean_curvature_)
    error->all(FLERR, "surface superquadric: meanCurvature yes is not supported; allowed: no");
  if (gaussian_curvature_)
    error->all(FLERR, "surface superquadric: gaussianCurvature yes is not supported; allowed: no");
}

} // namespace ContactModels
} // namespace LIGGGHTS

namespace erodem::plugins {

void register_superquadric_contact_models() {
  static bool done = false;  // the factories are process-wide singletons
  if (done) return;
  done = true;
  LIGGGHTS::ContactModels::Factory::instance().addSurfaceModel("superquadric",
                                                               kSurfaceSuperquadric);
  register_superquadric_wall_styles();
}

} // namespace erodem::plugins
