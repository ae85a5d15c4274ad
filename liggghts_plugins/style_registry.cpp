// Puts the plugin-style table (erodem_styles.cpp) into LIGGGHTS' style maps and prints it for
// `erodem -h`. The maps are reached through private_access.h.
#include "style_registry.h"

#include <string>

#include "error.h"
#include "force.h"
#include "input.h"
#include "lammps.h"
#include "modify.h"
#include "private_access.h"

namespace erodem::plugins {

const char* kind_name(StyleKind kind) {
  switch (kind) {
    case StyleKind::Fix: return "fix";
    case StyleKind::Compute: return "compute";
    case StyleKind::Pair: return "pair_style";
    case StyleKind::Command: return "command";
  }
  return "?";
}

namespace {

template <typename Map, typename Creator>
void insert(LAMMPS_NS::LAMMPS* lmp, Map& map, const StyleEntry& entry, Creator creator) {
  if (creator == nullptr) {
    const std::string msg = std::string("erodem: plugin ") + kind_name(entry.kind) + " '" +
                            entry.name + "' has no creator (registry table error)";
    lmp->error->all(FLERR, msg.c_str());
  }
  if ((map.count(entry.name) != 0) != entry.replaces_stock) {
    const std::string msg = std::string("erodem: plugin ") + kind_name(entry.kind) + " '" +
                            entry.name + (entry.replaces_stock
                                              ? "' is to replace a LIGGGHTS style that does not exist"
                                              : "' would replace the LIGGGHTS style of that name");
    lmp->error->all(FLERR, msg.c_str());
  }
  map[entry.name] = creator;
}

}  // namespace

void register_plugin_styles(LAMMPS_NS::LAMMPS* lmp) {
  for (const StyleEntry& entry : plugin_styles()) {
    switch (entry.kind) {
      case StyleKind::Fix:
        insert(lmp, private_access::fix_map(*lmp->modify), entry, entry.fix);
        break;
      case StyleKind::Compute:
        insert(lmp, private_access::compute_map(*lmp->modify), entry, entry.compute);
        break;
      case StyleKind::Pair:
        insert(lmp, *lmp->force->pair_map, entry, entry.pair);
        break;
      case StyleKind::Command:
        insert(lmp, private_access::command_map(*lmp->input), entry, entry.command);
        break;
    }
  }
}

namespace {

void print_entry(std::FILE* out, const StyleEntry& entry) {
  const std::string style = std::string(kind_name(entry.kind)) + " " + entry.name;
  // at least one space between the style and its summary, also for names longer than the column
  std::fprintf(out, "%-31s %s%s\n", style.c_str(), entry.summary,
               entry.replaces_stock ? " [replaces LIGGGHTS' style]" : "");
  if (entry.keywords != nullptr) {
    print_keyword_table(out, *entry.keywords(), "    ");
    std::fprintf(out, "\n");
  }
}

}  // namespace

void print_plugin_styles(std::FILE* out) {
  if (out == nullptr) return;
  std::fprintf(out, "* erodem plugin styles (see docs/erodem.md):\n\n");
  if (plugin_styles().empty()) std::fprintf(out, "(none registered)\n");
  for (const StyleEntry& entry : plugin_styles()) print_entry(out, entry);
  std::fprintf(out, "\n");
}

bool print_plugin_style(std::FILE* out, const std::string& name) {
  for (const StyleEntry& entry : plugin_styles()) {
    if (name != entry.name) continue;
    print_entry(out, entry);
    return true;
  }
  return false;
}

std::string plugin_style_names() {
  std::string names;
  for (const StyleEntry& entry : plugin_styles())
    names += (names.empty() ? "" : ", ") + std::string(entry.name);
  return names;
}

void print_help(LAMMPS_NS::LAMMPS* lmp) {
  if (lmp->screen == nullptr) return;  // -screen none: LIGGGHTS prints no help either
  private_access::print_liggghts_help(*lmp);
  std::fprintf(lmp->screen, "\n");
  print_plugin_styles(lmp->screen);
  std::fflush(lmp->screen);
}

}  // namespace erodem::plugins
