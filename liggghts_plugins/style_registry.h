// erodem's plugin-style registry: what a style entry is, and how the table in erodem_styles.cpp is
// put into a running LIGGGHTS instance.
//
// A style entry is {kind, name, creator, one-line summary, keyword table}. The table itself lives in
// erodem_styles.cpp (one line per style); register_plugin_styles() inserts every entry into the
// matching LIGGGHTS style map, so the input-script commands `fix`, `compute`, `pair_style` and
// plugin commands find them exactly like compiled-in styles.
#pragma once

#include <cstdio>
#include <string>
#include <type_traits>
#include <vector>

#include "style_keywords.h"

namespace LAMMPS_NS {
class LAMMPS;
class Fix;
class Compute;
class Pair;
}  // namespace LAMMPS_NS

namespace erodem::plugins {

enum class StyleKind { Fix, Compute, Pair, Command };

struct StyleEntry {
  using FixCreator = LAMMPS_NS::Fix* (*)(LAMMPS_NS::LAMMPS*, int, char**);
  using ComputeCreator = LAMMPS_NS::Compute* (*)(LAMMPS_NS::LAMMPS*, int, int, char**);
  using PairCreator = LAMMPS_NS::Pair* (*)(LAMMPS_NS::LAMMPS*);
  using CommandCreator = void (*)(LAMMPS_NS::LAMMPS*, int, char**);

  StyleKind kind;
  const char* name;     // as typed in the input script, e.g. "cfd/frozen"
  const char* summary;  // one line for `erodem -h`
  // true: the entry deliberately takes over the LIGGGHTS style of the same name (replacing_stock)
  bool replaces_stock = false;
  // The style's keyword table (style_keywords.h), for `erodem -h`; null if it has none.
  const std::vector<KeywordSpec>* (*keywords)() = nullptr;
  // Exactly the creator matching `kind` is set.
  FixCreator fix = nullptr;
  ComputeCreator compute = nullptr;
  PairCreator pair = nullptr;
  CommandCreator command = nullptr;
};

// Entry makers for the table: fix_style<FixCfdFrozen>("cfd/frozen", "...").
template <typename T>
LAMMPS_NS::Fix* create_fix(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg) {
  return new T(lmp, narg, arg);
}
template <typename T>
LAMMPS_NS::Compute* create_compute(LAMMPS_NS::LAMMPS* lmp, int iregion, int narg, char** arg) {
  return new T(lmp, iregion, narg, arg);
}
template <typename T>
LAMMPS_NS::Pair* create_pair(LAMMPS_NS::LAMMPS* lmp) {
  return new T(lmp);
}
template <typename T>
void run_command(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg) {
  T command(lmp);
  command.command(narg, arg);
}

// A style class with `static const KeywordTable<...>& keywords()` brings its table along.
template <typename T, typename = void> struct has_keywords : std::false_type {};
template <typename T>
struct has_keywords<T, std::void_t<decltype(T::keywords().specs())>> : std::true_type {};
template <typename T> const std::vector<KeywordSpec>* keyword_specs() {
  return &T::keywords().specs();
}
template <typename T> void attach_keywords(StyleEntry& e) {
  if constexpr (has_keywords<T>::value) e.keywords = &keyword_specs<T>;
}

template <typename T>
StyleEntry fix_style(const char* name, const char* summary) {
  StyleEntry e{StyleKind::Fix, name, summary};
  e.fix = &create_fix<T>;
  attach_keywords<T>(e);
  return e;
}
template <typename T>
StyleEntry compute_style(const char* name, const char* summary) {
  StyleEntry e{StyleKind::Compute, name, summary};
  e.compute = &create_compute<T>;
  attach_keywords<T>(e);
  return e;
}
template <typename T>
StyleEntry pair_style(const char* name, const char* summary) {
  StyleEntry e{StyleKind::Pair, name, summary};
  e.pair = &create_pair<T>;
  attach_keywords<T>(e);
  return e;
}
template <typename T>
StyleEntry command_style(const char* name, const char* summary) {
  StyleEntry e{StyleKind::Command, name, summary};
  e.command = &run_command<T>;
  attach_keywords<T>(e);
  return e;
}

// Marks an entry that replaces the LIGGGHTS style of its name (e.g. `fix wall/gran`, extended by
// a subclass): without it a name clash is an error.
inline StyleEntry replacing_stock(StyleEntry e) {
  e.replaces_stock = true;
  return e;
}

// A command that takes the place of the stock command of the same name (e.g. `set`, which must
// learn the superquadric keywords and hands all others to the stock class).
template <typename T>
StyleEntry command_override(const char* name, const char* summary) {
  StyleEntry e = command_style<T>(name, summary);
  e.replaces_stock = true;
  return e;
}

// The table (defined in erodem_styles.cpp).
const std::vector<StyleEntry>& plugin_styles();

// Inserts every table entry into lmp's style maps. A name that LIGGGHTS already defines is an
// error (a plugin must not silently shadow a stock style) unless the entry is replacing_stock,
// which in turn must name a style LIGGGHTS has.
void register_plugin_styles(LAMMPS_NS::LAMMPS* lmp);

// `erodem -h`: LIGGGHTS' own help text on lmp->screen, then the plugin styles.
void print_help(LAMMPS_NS::LAMMPS* lmp);

// The plugin-style section of the help text: each style's summary and keyword table.
void print_plugin_styles(std::FILE* out);

// `erodem -h-style NAME`: the summary and keyword table of the plugin style NAME (e.g.
// "wear/siem"). False, printing nothing, if no plugin style has that name.
bool print_plugin_style(std::FILE* out, const std::string& name);
// The plugin style names, comma-separated (for the error of an unknown name).
std::string plugin_style_names();

const char* kind_name(StyleKind kind);

}  // namespace erodem::plugins
