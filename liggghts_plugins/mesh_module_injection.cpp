// Access to FixMeshSurface's private module table (see mesh_module_injection.h for why).
//
// Same idiom as private_access.h (explicit instantiation may name private members,
// [temp.explicit]), kept in this one translation unit: private_access.h holds its explicit
// instantiations in the header and is included by style_registry.cpp only, so including it here
// too would instantiate them twice. The member types are spelled out to match the installed
// fix_mesh_surface.h exactly; a mismatch is a compile error.
#include "mesh_module_injection.h"

#include <algorithm>
#include <map>
#include <vector>

#include "fix_mesh_surface.h"
#include "mesh_module.h"

namespace erodem::plugins {
namespace {

template <typename Tag, typename Tag::type Member>
struct Steal {
  friend typename Tag::type get(Tag) { return Member; }
};

struct ActiveModules {
  using type = std::map<std::string, LAMMPS_NS::MeshModule*> LAMMPS_NS::FixMeshSurface::*;
  friend type get(ActiveModules);
};
struct ModuleOrder {
  using type = std::vector<std::string> LAMMPS_NS::FixMeshSurface::*;
  friend type get(ModuleOrder);
};

template struct Steal<ActiveModules, &LAMMPS_NS::FixMeshSurface::active_mesh_modules>;
template struct Steal<ModuleOrder, &LAMMPS_NS::FixMeshSurface::mesh_module_order>;

std::map<std::string, LAMMPS_NS::MeshModule*>& modules(LAMMPS_NS::FixMeshSurface& mesh) {
  return mesh.*get(ActiveModules{});
}
std::vector<std::string>& order(LAMMPS_NS::FixMeshSurface& mesh) {
  return mesh.*get(ModuleOrder{});
}

}  // namespace

bool has_mesh_module(LAMMPS_NS::FixMeshSurface& mesh, const std::string& name) {
  return modules(mesh).count(name) != 0;
}

bool insert_mesh_module(LAMMPS_NS::FixMeshSurface& mesh, const std::string& name,
                        LAMMPS_NS::MeshModule* module, const std::string& before) {
  if (has_mesh_module(mesh, name)) return false;
  modules(mesh)[name] = module;
  std::vector<std::string>& names = order(mesh);
  names.insert(std::find(names.begin(), names.end(), before), name);
  return true;
}

void remove_mesh_module(LAMMPS_NS::FixMeshSurface& mesh, const std::string& name) {
  modules(mesh).erase(name);
  std::vector<std::string>& names = order(mesh);
  names.erase(std::remove(names.begin(), names.end(), name), names.end());
}

}  // namespace erodem::plugins
