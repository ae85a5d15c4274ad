// run (see command_run.h).
#include "command_run.h"

#include "coarse_graining_record.h"
#include "run.h"

namespace erodem::plugins {

void CommandRun::command(int narg, char** arg) {
  ensure_coarse_graining_record(lmp);
  LAMMPS_NS::Run stock(lmp);
  stock.command(narg, arg);
}

}  // namespace erodem::plugins
