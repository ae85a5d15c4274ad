// The one place where erodem reaches non-public members of LIGGGHTS 3.8 (include it from one
// translation unit only: style_registry.cpp).
//
// Why: LIGGGHTS has no plugin loader. Its style tables are std::maps filled in the constructors of
// Modify (fix_map, compute_map: private), Input (command_map: protected) from compiled-in lists;
// Force::pair_map is public. Adding our styles means inserting into those maps after LAMMPS is
// constructed. The help text (LAMMPS::help, private) is reused so `erodem -h` prints exactly what
// `liggghts -h` prints before listing the plugin styles.
//
// How: C++ allows naming a private member in an explicit template instantiation ([temp.explicit]:
// "the usual access checking rules do not apply to names used to specify explicit
// instantiations"). The instantiation of Steal<Tag, &Class::member> defines a friend function
// get(Tag) that returns the member pointer; afterwards any code can call get(Tag{}). Nothing in
// the library is modified, and the member types below are spelled out to match the installed
// headers exactly (a mismatch is a compile error, not undefined behaviour).
#pragma once

#include <map>
#include <string>

#include "input.h"
#include "lammps.h"
#include "modify.h"

namespace erodem::plugins::private_access {

template <typename Tag, typename Tag::type Member>
struct Steal {
  friend typename Tag::type get(Tag) { return Member; }
};

using FixCreator = LAMMPS_NS::Fix* (*)(LAMMPS_NS::LAMMPS*, int, char**);
using ComputeCreator = LAMMPS_NS::Compute* (*)(LAMMPS_NS::LAMMPS*, int, int, char**);
using CommandCreator = void (*)(LAMMPS_NS::LAMMPS*, int, char**);

struct ModifyFixMap {
  using type = std::map<std::string, FixCreator>* LAMMPS_NS::Modify::*;
  friend type get(ModifyFixMap);
};
struct ModifyComputeMap {
  using type = std::map<std::string, ComputeCreator>* LAMMPS_NS::Modify::*;
  friend type get(ModifyComputeMap);
};
struct InputCommandMap {
  using type = std::map<std::string, CommandCreator>* LAMMPS_NS::Input::*;
  friend type get(InputCommandMap);
};
struct LammpsHelp {
  using type = void (LAMMPS_NS::LAMMPS::*)();
  friend type get(LammpsHelp);
};

template struct Steal<ModifyFixMap, &LAMMPS_NS::Modify::fix_map>;
template struct Steal<ModifyComputeMap, &LAMMPS_NS::Modify::compute_map>;
template struct Steal<InputCommandMap, &LAMMPS_NS::Input::command_map>;
template struct Steal<LammpsHelp, &LAMMPS_NS::LAMMPS::help>;

inline std::map<std::string, FixCreator>& fix_map(LAMMPS_NS::Modify& modify) {
  return *(modify.*get(ModifyFixMap{}));
}
inline std::map<std::string, ComputeCreator>& compute_map(LAMMPS_NS::Modify& modify) {
  return *(modify.*get(ModifyComputeMap{}));
}
inline std::map<std::string, CommandCreator>& command_map(LAMMPS_NS::Input& input) {
  return *(input.*get(InputCommandMap{}));
}
// Prints LIGGGHTS' command-line and compiled-in style help to lmp.screen.
inline void print_liggghts_help(LAMMPS_NS::LAMMPS& lmp) { (lmp.*get(LammpsHelp{}))(); }

}  // namespace erodem::plugins::private_access
