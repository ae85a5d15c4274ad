// erodem: the LIGGGHTS 3.8 executable plus erodem's plugin styles.
//
// Same command line and behaviour as Debian's `liggghts` (-in, -echo, -log, -screen, -var, ...,
// `mpirun -np N erodem -in in.case`): LIGGGHTS parses the switches and reads the input script; the
// only addition is that the plugin styles of erodem_styles.cpp are registered right after LIGGGHTS
// is constructed, before the first input line is read.
//
// Help (-h / -help): LIGGGHTS prints its help inside its constructor and exits, before any plugin
// could be registered. erodem therefore takes the switch out of the argument list, builds LIGGGHTS
// normally, registers the plugins and then prints LIGGGHTS' help followed by the plugin styles.
// Unlike `liggghts -h` (which exits with status 1), `erodem -h` exits with status 0.
//
// Limitation: the input command `clear` makes LIGGGHTS rebuild its style maps from the compiled-in
// lists, so plugin styles are not available after a `clear` (see docs/erodem.md).
#include <mpi.h>

#include <cstring>
#include <vector>

#include "input.h"
#include "lammps.h"
#include "style_registry.h"
#include "universe.h"

namespace {

bool is_help_switch(const char* arg) {
  return std::strcmp(arg, "-h") == 0 || std::strcmp(arg, "-help") == 0;
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);

  bool help = false;
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    if (i > 0 && is_help_switch(argv[i])) {
      help = true;
    } else {
      args.push_back(argv[i]);
    }
  }

  auto* lmp = new LAMMPS_NS::LAMMPS(static_cast<int>(args.size()), args.data(), MPI_COMM_WORLD);
  erodem::plugins::register_plugin_styles(lmp);
  if (help) {
    if (lmp->universe->me == 0) erodem::plugins::print_help(lmp);
  } else {
    lmp->input->file();
  }
  delete lmp;

  MPI_Finalize();
  return 0;
}
