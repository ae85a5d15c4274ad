// The coarse-graining factor in restart files (docs/command_coarsegraining.md, "Restart files").
//
// A restart file written under `coarsegraining` carries the run's alpha (per type) and friction
// rule as the global state of an internal fix (style coarsegraining/record, ID
// erodem_coarsegraining), which erodem's `run` and `write_restart` create before they act; the
// script does not name it. When a script that read such a file reaches its first run, the record
// fix is created again and LIGGGHTS hands it the stored state (Modify::add_fix matches ID and
// style), which it compares with the script's own `coarsegraining` command: a different alpha
// or friction rule, or no coarsegraining command at all, is refused by name. Re-applying the
// stored alpha is not possible: the command scales the sizes read after it (templates, `set`) and
// must come before read_restart, so a resumed script has to repeat it. A restart file without a
// record (written without coarse graining, or by an erodem before the record existed) under a
// script with coarse graining gets a warning, not an error.
#pragma once

namespace LAMMPS_NS {
class LAMMPS;
}

namespace erodem::plugins {

// Creates the record fix if the run is coarse grained or the restart file just read holds a
// record, and it does not exist yet. Called by the `run` and `write_restart` overrides (the box
// exists then) before the stock command, i.e. before the first run's init discards the restart
// file's fix states.
void ensure_coarse_graining_record(LAMMPS_NS::LAMMPS* lmp);

}  // namespace erodem::plugins
