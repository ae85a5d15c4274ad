// fix restart/walltime (see fix_restart_walltime.h; docs/fix_restart_walltime.md).
#include "fix_restart_walltime.h"

#include <mpi.h>

#include <cstring>
#include <string>

#include "comm.h"
#include "error.h"
#include "fix.h"
#include "modify.h"
#include "output.h"
#include "update.h"
#include "write_restart.h"

#include "private_access.h"

namespace erodem::plugins {

namespace {
constexpr const char* kStyle = "fix restart/walltime";

// The `restart` pattern with its '*' replaced by the step, as Output names its files.
std::string file_of_step(const char* pattern, long long step) {
  std::string file(pattern);
  const size_t star = file.find('*');
  file.replace(star, 1, std::to_string(step));
  return file;
}
}  // namespace

const KeywordTable<RestartWalltimeOptions>& FixRestartWalltime::keywords() {
  using O = RestartWalltimeOptions;
  static const KeywordTable<RestartWalltimeOptions> table(
      kStyle,
      {
          {{"interval", {positive("SECONDS")}, "s", "",
            "wall clock between restart files (since the last one of any kind)", /*required=*/true},
           [](O& o, const Values& v) { o.interval = v[0].number; }},
          {{"every", {integer_at_least("N", 1)}, "-", "1",
            "look at the clock, and write, only on steps that are multiples of N"},
           [](O& o, const Values& v) { o.every = static_cast<int>(v[0].integer); }},
      });
  return table;
}

FixRestartWalltime::FixRestartWalltime(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg)
    : LAMMPS_NS::Fix(lmp, narg, arg) {
  try {
    options_ = keywords().parse(narg - 3, arg + 3);
  } catch (const KeywordError& e) {
    error->all(FLERR, e.what());
  }
  nevery = options_.every;   // Modify calls end_of_step on multiples of nevery only
  // the write step is made a reneighbouring step (Neighbor::decide asks next_reneighbor)
  force_reneighbor = 1;
  next_reneighbor = -1;
  scalar_flag = 1;
  global_freq = 1;
  extscalar = 0;
}

int FixRestartWalltime::setmask() { return LAMMPS_NS::FixConst::END_OF_STEP; }

void FixRestartWalltime::init() {
  const char* pattern = private_access::restart_pattern(*output);
  if (pattern == nullptr || std::strchr(pattern, '*') == nullptr ||
      private_access::restart_writer(*output) == nullptr)
    error->all(FLERR, (std::string(kStyle) + ": needs a `restart N FILE` command with a '*' in "
                       "FILE before the run (this fix writes the same files, * = the step)")
                          .c_str());
  // The file must hold the state at the end of the step, as Output writes it: every other fix's
  // end_of_step must have run before this one's.
  bool after_me = false;
  for (int i = 0; i < modify->nfix; ++i) {
    if (modify->fix[i] == this) {
      after_me = true;
    } else if (after_me && (modify->fmask[i] & LAMMPS_NS::FixConst::END_OF_STEP)) {
      error->all(FLERR, (std::string(kStyle) + ": fix " + modify->fix[i]->id + " (" +
                         modify->fix[i]->style + ") acts at the end of the step and is defined "
                         "after this fix; define fix " + id + " after it")
                            .c_str());
    }
  }
}

void FixRestartWalltime::setup(int) {
  last_file_wtime_ = MPI_Wtime();
  seen_last_restart_ = private_access::last_restart_step(*output);
  next_reneighbor = -1;
  written_ = 0;
}

void FixRestartWalltime::end_of_step() {
  const long long step = update->ntimestep;
  LAMMPS_NS::bigint& last_restart = private_access::last_restart_step(*output);
  if (step == next_reneighbor) {
    // the step decided N steps ago, reneighboured: the file (unless Output's schedule wrote
    // one here: it writes after this, and skips a step whose file exists)
    next_reneighbor = -1;
    std::string file = file_of_step(private_access::restart_pattern(*output), step);
    private_access::restart_writer(*output)->write(&file[0]);
    last_restart = step;
    seen_last_restart_ = step;
    if (comm->me == 0) last_file_wtime_ = MPI_Wtime();
    ++written_;
    return;
  }
  int due = 0;
  if (comm->me == 0) {
    const double now = MPI_Wtime();
    // a `restart` file written since the last look (at most N steps ago) restarts the clock
    if (last_restart != seen_last_restart_) last_file_wtime_ = now;
    due = now - last_file_wtime_ >= options_.interval ? 1 : 0;
  }
  seen_last_restart_ = last_restart;
  MPI_Bcast(&due, 1, MPI_INT, 0, world);
  // Written N steps on, on a step the neighbour lists are rebuilt: LIGGGHTS copies the pair
  // contact history (fix contacthistory) into the per-atom arrays a restart file stores only on
  // such steps, which is why Neighbor::decide makes every `restart` step one. Not on or after
  // the run's last step (the script writes its own final file).
  if (due && step + options_.every < update->laststep) next_reneighbor = step + options_.every;
}

double FixRestartWalltime::compute_scalar() { return written_; }

}  // namespace erodem::plugins
