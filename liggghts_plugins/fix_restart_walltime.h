// fix ID group restart/walltime interval SECONDS [every N]: a restart file whenever SECONDS of
// wall clock have passed since the last one (docs/fix_restart_walltime.md).
//
// The `restart` command schedules files by step count; a job killed at a cluster's wall-time limit
// then loses whatever it ran since the last of them, which can be hours when the step rate is not
// known in advance. This fix adds files on the wall clock: on steps that are multiples of N it
// compares rank 0's MPI_Wtime with the time of the last restart file (its own or one of the
// `restart` command's) and broadcasts the decision; a file due is written N steps later, on a
// step it makes a reneighbouring step (next_reneighbor), at the end of that step, after every
// other fix's end_of_step, with the `restart` command's own writer and file name (`*` = the
// step). Reneighbouring, because LIGGGHTS copies the pair contact history into the per-atom
// arrays a restart file stores only then (as Neighbor::decide does for every `restart` step).
//
// It has no restart state of its own: the clock starts again with every run.
#pragma once

#include "fix.h"
#include "style_keywords.h"

namespace erodem::plugins {

struct RestartWalltimeOptions {
  double interval = 0.0; // [s] of wall clock between restart files
  int every = 1;         // checked on steps that are multiples of this
};

class FixRestartWalltime : public LAMMPS_NS::Fix {
public:
  FixRestartWalltime(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg);
  int setmask() override;
  void init() override;
  void setup(int vflag) override;
  void end_of_step() override;
  double compute_scalar() override; // files written by this fix in this run

  static const KeywordTable<RestartWalltimeOptions>& keywords();

private:
  RestartWalltimeOptions options_;
  double last_file_wtime_ = 0.0; // rank 0's MPI_Wtime at the last restart file or the run start
  long long seen_last_restart_ = -1; // Output's last restart step when last looked at
  int written_ = 0;
};

} // namespace erodem::plugins
