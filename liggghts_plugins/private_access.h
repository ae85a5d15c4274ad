// Accessors for the non-public LIGGGHTS 3.8 members erodem needs. The access itself (the only
// place in erodem that reaches private or protected members) is in private_access.cpp.
//
// Why they are needed: LIGGGHTS has no plugin loader. Its style tables are std::maps filled in the
// constructors of Modify (fix_map, compute_map: private) and Input (command_map: protected) from
// compiled-in lists (Force::pair_map is public); adding our styles means inserting into those maps
// after LAMMPS is constructed. LAMMPS::help (private) is reused so `erodem -h` prints exactly what
// `liggghts -h` prints. FixMeshSurface's module table (private) is where fix wear/siem inserts its
// per-contact MeshModule (research/liggghts_hooks.md section 1.4 A). Output's restart writer
// (private) is what fix restart/walltime writes its files with, so that they are the `restart`
// command's files. The granular pair-style
// factory's table (private) is where `pair_style gran ... surface superquadric` replaces the
// library's non-working entries.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace LAMMPS_NS {
class LAMMPS;
class Modify;
class Input;
class Fix;
class Compute;
class FixMeshSurface;
class MeshModule;
class FixContactHistoryMesh;
class Output;
class WriteRestart;
}  // namespace LAMMPS_NS

namespace erodem::plugins::private_access {

using FixCreator = LAMMPS_NS::Fix* (*)(LAMMPS_NS::LAMMPS*, int, char**);
using ComputeCreator = LAMMPS_NS::Compute* (*)(LAMMPS_NS::LAMMPS*, int, int, char**);
using CommandCreator = void (*)(LAMMPS_NS::LAMMPS*, int, char**);

std::map<std::string, FixCreator>& fix_map(LAMMPS_NS::Modify& modify);
std::map<std::string, ComputeCreator>& compute_map(LAMMPS_NS::Modify& modify);
std::map<std::string, CommandCreator>& command_map(LAMMPS_NS::Input& input);

// Prints LIGGGHTS' command-line and compiled-in style help to lmp.screen.
void print_liggghts_help(LAMMPS_NS::LAMMPS& lmp);

// FixMeshSurface's mesh modules by name, and the order in which they are called per contact.
std::map<std::string, LAMMPS_NS::MeshModule*>& mesh_modules(LAMMPS_NS::FixMeshSurface& mesh);
std::vector<std::string>& mesh_module_order(LAMMPS_NS::FixMeshSurface& mesh);

// Removes the entry of `hash` from LIGGGHTS' granular pair-style factory (PairStyles::Factory) and
// returns how many were removed: the library registers a few `surface superquadric` combinations
// whose constructor only stops with an error; erodem's own pair takes their place without the
// factory's "Style collision" warning on every start.
std::size_t erase_gran_pair_style(int64_t hash);

// Marks every mesh contact-history entry of local particle i for deletion (what
// FixContactHistoryMesh::markAllContacts does for all particles; the keep flags are protected):
// fix multirate resolves one particle's contacts at a time. markAllContacts must have run in the
// step (it hands each particle its flag array).
void clear_keep_flags(LAMMPS_NS::FixContactHistoryMesh& history, int i);

// The `restart N FILE` command's writer and file pattern (null without a single-file `restart`),
// and the step of Output's last restart file: fix restart/walltime writes its files with them.
LAMMPS_NS::WriteRestart* restart_writer(LAMMPS_NS::Output& output);
const char* restart_pattern(LAMMPS_NS::Output& output);
int64_t& last_restart_step(LAMMPS_NS::Output& output);

}  // namespace erodem::plugins::private_access
