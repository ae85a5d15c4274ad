// Adding a MeshModule of our own to an existing `fix mesh/surface` (and taking it out again).
//
// Why: FixMeshSurface builds its module list (stress, servo, liquidtransfer) from a compiled-in
// table while parsing its style name, so a plugin module cannot be requested by name. It calls
// every module in its private `mesh_module_order` for each particle-wall contact
// (add_particle_contribution) and in its pre_force / final_integrate / setup. Inserting our module
// into that order gives it every contact's force, lever arm, triangle and wall velocity
// (research/liggghts_hooks.md section 1.4 A). Only the mesh fix's table is touched; the module
// object stays owned by the caller.
#pragma once

#include <string>

namespace LAMMPS_NS {
class FixMeshSurface;
class MeshModule;
} // namespace LAMMPS_NS

namespace erodem::plugins {

// True if `mesh` has a module registered under `name`.
bool has_mesh_module(LAMMPS_NS::FixMeshSurface& mesh, const std::string& name);

// Registers `module` under `name` and calls it just before the module `before` (at the end if
// the mesh has no such module). Returns false, changing nothing, if `name` is already taken.
bool insert_mesh_module(LAMMPS_NS::FixMeshSurface& mesh, const std::string& name,
                        LAMMPS_NS::MeshModule* module, const std::string& before);

// Unregisters the module `name` (no-op if absent). Does not delete it.
void remove_mesh_module(LAMMPS_NS::FixMeshSurface& mesh, const std::string& name);

} // namespace erodem::plugins
