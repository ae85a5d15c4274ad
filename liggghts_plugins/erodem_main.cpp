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
// `erodem -h-style NAME` prints only the plugin style NAME with its keyword table (no LIGGGHTS
// instance is made); an unknown NAME is an error listing the plugin styles.
//
// Limitation: the input command `clear` makes LIGGGHTS rebuild its style maps from the compiled-in
// lists, so plugin styles are not available after a `clear` (see docs/erodem.md).
#include <mpi.h>

#include <cstdio>
#include <cstring>
#include <string>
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

// `-h-style NAME`: 0 after printing the style, 1 with an error for an unknown or missing NAME.
int style_help(int argc, char** argv, int at) {
  int me = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  const std::string name = at + 1 < argc ? argv[at + 1] : "";
  if (name.empty()) {
    if (me == 0) std::fprintf(stderr, "ERROR: -h-style needs a plugin style name: %s\n",
                              erodem::plugins::plugin_style_names().c_str());
    return 1;
  }
  if (me != 0) return 0;
  if (erodem::plugins::print_plugin_style(stdout, name)) return 0;
  std::fprintf(stderr, "ERROR: -h-style: '%s' is not a plugin style; valid: %s\n", name.c_str(),
               erodem::plugins::plugin_style_names().c_str());
  return 1;
}

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);

  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "-h-style") == 0) {
      const int status = style_help(argc, argv, i);
      MPI_Finalize();
      return status;
    }
  }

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
