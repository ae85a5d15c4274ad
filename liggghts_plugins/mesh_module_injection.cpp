// Access to FixMeshSurface's private module table (see mesh_module_injection.h for why).
//
// The private members themselves are reached in private_access.cpp (the one such place).
#include "mesh_module_injection.h"

#include <algorithm>
#include <map>
#include <vector>

#include "fix_mesh_surface.h"
#include "mesh_module.h"
#include "private_access.h"

namespace erodem::plugins {
namespace {

std::map<std::string, LAMMPS_NS::MeshModule*>& modules(LAMMPS_NS::FixMeshSurface& mesh) {
  return private_access::mesh_modules(mesh);
}
std::vector<std::string>& order(LAMMPS_NS::FixMeshSurface& mesh) {
  return private_access::mesh_module_order(mesh);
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
