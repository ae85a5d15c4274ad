// THE table of erodem's plugin styles: one line per style. Adding a style = its
// <kind>_<name>.{h,cpp} pair in this directory (picked up by CMake) + its #include and one table
// line here. The summary is what `erodem -h` lists; each style has a doc page in docs/.
#include "style_registry.h"

#include "command_coarsegraining.h"
#include "command_reset_time.h"
#include "command_run.h"
#include "command_set.h"
#include "command_write_restart.h"
#include "compute_erotate_superquadric.h"
#include "fix_cfd_frozen.h"
#include "fix_insert_sample.h"
#include "fix_multirate.h"
#include "fix_wall_gran_facet_merge.h"
#include "fix_nve_superquadric.h"
#include "fix_particletemplate_superquadric.h"
#include "fix_restart_walltime.h"
#include "fix_wear_siem.h"

namespace erodem::plugins {

const std::vector<StyleEntry>& plugin_styles() {
  static const std::vector<StyleEntry> table = {
      fix_style<FixCfdFrozen>("cfd/frozen", "gas drag, lift, Magnus, buoyancy, torque from field.h5 "
                                            "(docs/fix_cfd_frozen.md)"),
      fix_style<FixWearSiem>("wear/siem", "SIEM shear-impact-energy wear per triangle of mesh walls "
                                          "(docs/fix_wear_siem.md)"),
      replacing_stock(fix_style<FixWallGranFacetMerge>(
          "wall/gran", "LIGGGHTS' granular wall; mesh facet edges merged into one contact "
                       "(facet_merge_angle, docs/fix_wall_gran.md)")),
      fix_style<FixMultirate>("multirate", "multirate stepping of spheres: long free-flight steps, "
                                           "wall contacts sub-stepped (docs/fix_multirate.md)"),
      fix_style<FixNveSuperquadric>("nve/superquadric", "rigid-body integration of atom_style "
                                                        "superquadric (docs/fix_nve_superquadric.md)"),
      fix_style<FixParticletemplateSuperquadric>(
          "particletemplate/superquadric", "superquadric particles for particledistribution/"
                                           "discrete and insert/* (docs/fix_particletemplate_superquadric.md)"),
      fix_style<FixInsertSample>("insert/sample", "spheres fed through a circular face, states drawn "
                                                  "from a development run's sample (docs/fix_insert_sample.md)"),
      fix_style<FixRestartWalltime>("restart/walltime", "a restart file whenever an interval of "
                                                       "wall clock has passed (docs/fix_restart_walltime.md)"),
      compute_style<ComputeErotateSuperquadric>(
          "erotate/superquadric", "rotational kinetic energy of superquadrics "
                                  "(docs/compute_erotate_superquadric.md)"),
      command_override<CommandSet>("set", "stock set plus shape/blockiness/quat for atom_style "
                                          "superquadric (docs/atom_style_superquadric.md)"),
      command_style<CommandCoarsegraining>("coarsegraining", "parcels of alpha^3 originals: "
                                           "LIGGGHTS-PFM's command (docs/command_coarsegraining.md)"),
      command_override<CommandRun>("run", "stock run; a coarse-grained run's restart files carry "
                                          "its alpha (docs/command_coarsegraining.md)"),
      command_override<CommandWriteRestart>(
          "write_restart", "stock write_restart; with the alpha of coarsegraining "
                           "(docs/command_coarsegraining.md)"),
      command_style<CommandResetTime>("reset_time", "set the simulated time of the current step, "
                                                    "e.g. after read_restart (docs/erodem.md)"),
  };
  return table;
}

}  // namespace erodem::plugins
