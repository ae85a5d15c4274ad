// write_restart (see command_write_restart.h).
#include "command_write_restart.h"

#include "coarse_graining_record.h"
#include "write_restart.h"

namespace erodem::plugins {

void CommandWriteRestart::command(int narg, char** arg) {
  ensure_coarse_graining_record(lmp);
  LAMMPS_NS::WriteRestart stock(lmp);
  stock.command(narg, arg);
}

}  // namespace erodem::plugins
