// `run`: the stock command, after erodem made sure a coarse-grained run's restart files
// carry its alpha (coarse_graining_record.h; docs/command_coarsegraining.md, "Restart files").
//
// Why a replacement: the record is a fix, and a fix can only be created once the box exists, i.e.
// after the coarsegraining command (the first of the script); `run` and `write_restart` are the
// commands before which a restart file can be written or a restart file's states are discarded
// (the first run's init), and both are command classes that erodem can register under the same
// name (style_registry: command_override). Everything else is the stock Run's.
#pragma once

#include "pointers.h"

namespace erodem::plugins {

class CommandRun : protected LAMMPS_NS::Pointers {
public:
  explicit CommandRun(LAMMPS_NS::LAMMPS* lmp) : Pointers(lmp) {}
  void command(int narg, char** arg);
};

}  // namespace erodem::plugins
