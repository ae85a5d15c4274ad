// The one place where erodem reaches non-public members of LIGGGHTS 3.8 (why: private_access.h).
//
// How: C++ does not apply access checking to names used in an explicit template instantiation
// ([temp.explicit]). Instantiating Steal<Tag, &Class::member> therefore compiles for a private
// member, and defines the friend function get(Tag), which returns the member pointer; the
// accessors below call it. Nothing in the library is modified. The member types are spelled out
// to match the installed headers exactly, so a mismatch is a compile error, not undefined
// behaviour. Each instantiation must exist once in the program: keep them in this file only.
#include "private_access.h"

#include "fix_contact_history_mesh.h"
#include "fix_mesh_surface.h"
#include "granular_pair_style.h"
#include "input.h"
#include "lammps.h"
#include "mesh_module.h"
#include "modify.h"
#include "output.h"

namespace erodem::plugins::private_access {
namespace {

template <typename Tag, typename Tag::type Member>
struct Steal {
  friend typename Tag::type get(Tag) { return Member; }
};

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
struct MeshModules {
  using type = std::map<std::string, LAMMPS_NS::MeshModule*> LAMMPS_NS::FixMeshSurface::*;
  friend type get(MeshModules);
};
struct MeshModuleOrder {
  using type = std::vector<std::string> LAMMPS_NS::FixMeshSurface::*;
  friend type get(MeshModuleOrder);
};

struct HistoryKeepFlags {
  using type = bool** LAMMPS_NS::FixContactHistoryMesh::*;
  friend type get(HistoryKeepFlags);
};

using PairFactory = LIGGGHTS::Utils::AbstractFactory<LIGGGHTS::PairStyles::IGranularPairStyle>;
using PairStyleCreator = LIGGGHTS::PairStyles::IGranularPairStyle* (*)(LAMMPS_NS::LAMMPS*,
                                                                      LAMMPS_NS::PairGran*, int64_t);
struct PairStyleTable {
  using type = std::map<std::pair<std::string, int>, PairStyleCreator> PairFactory::*;
  friend type get(PairStyleTable);
};
struct OutputRestartWriter {
  using type = LAMMPS_NS::WriteRestart* LAMMPS_NS::Output::*;
  friend type get(OutputRestartWriter);
};
struct OutputRestartPattern {
  using type = char* LAMMPS_NS::Output::*;
  friend type get(OutputRestartPattern);
};
struct OutputLastRestart {
  using type = LAMMPS_NS::bigint LAMMPS_NS::Output::*;
  friend type get(OutputLastRestart);
};
}  // namespace

template struct Steal<OutputRestartWriter, &LAMMPS_NS::Output::restart>;
template struct Steal<OutputRestartPattern, &LAMMPS_NS::Output::restart1>;
template struct Steal<OutputLastRestart, &LAMMPS_NS::Output::last_restart>;
template struct Steal<PairStyleTable, &PairFactory::styleTable>;
template struct Steal<HistoryKeepFlags, &LAMMPS_NS::FixContactHistoryMesh::keepflag_>;
template struct Steal<ModifyFixMap, &LAMMPS_NS::Modify::fix_map>;
template struct Steal<ModifyComputeMap, &LAMMPS_NS::Modify::compute_map>;
template struct Steal<InputCommandMap, &LAMMPS_NS::Input::command_map>;
template struct Steal<LammpsHelp, &LAMMPS_NS::LAMMPS::help>;
template struct Steal<MeshModules, &LAMMPS_NS::FixMeshSurface::active_mesh_modules>;
template struct Steal<MeshModuleOrder, &LAMMPS_NS::FixMeshSurface::mesh_module_order>;

std::map<std::string, FixCreator>& fix_map(LAMMPS_NS::Modify& modify) {
  return *(modify.*get(ModifyFixMap{}));
}
std::map<std::string, ComputeCreator>& compute_map(LAMMPS_NS::Modify& modify) {
  return *(modify.*get(ModifyComputeMap{}));
}
std::map<std::string, CommandCreator>& command_map(LAMMPS_NS::Input& input) {
  return *(input.*get(InputCommandMap{}));
}
void print_liggghts_help(LAMMPS_NS::LAMMPS& lmp) { (lmp.*get(LammpsHelp{}))(); }

std::map<std::string, LAMMPS_NS::MeshModule*>& mesh_modules(LAMMPS_NS::FixMeshSurface& mesh) {
  return mesh.*get(MeshModules{});
}
std::vector<std::string>& mesh_module_order(LAMMPS_NS::FixMeshSurface& mesh) {
  return mesh.*get(MeshModuleOrder{});
}

LAMMPS_NS::WriteRestart* restart_writer(LAMMPS_NS::Output& output) {
  return output.*get(OutputRestartWriter{});
}
const char* restart_pattern(LAMMPS_NS::Output& output) { return output.*get(OutputRestartPattern{}); }
int64_t& last_restart_step(LAMMPS_NS::Output& output) { return output.*get(OutputLastRestart{}); }

std::size_t erase_gran_pair_style(int64_t hash) {
  auto& table = LIGGGHTS::PairStyles::Factory::instance().*get(PairStyleTable{});
  return table.erase({"gran", static_cast<int>(hash)});
}

void clear_keep_flags(LAMMPS_NS::FixContactHistoryMesh& history, int i) {
  bool* keep = (history.*get(HistoryKeepFlags{}))[i];
  const int n = history.nneighs(i);
  for (int j = 0; j < n; ++j) keep[j] = false;
}

}  // namespace erodem::plugins::private_access
