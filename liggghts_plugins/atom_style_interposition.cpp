// `atom_style superquadric` in an unmodified Debian LIGGGHTS 3.8 (docs/erodem.md, docs/atom_style_superquadric.md).
//
// Why this file exists: atom styles have no registry in LIGGGHTS. `Atom::create_avec` (atom_style,
// read_restart) asks `Atom::new_avec(style, suffix, sflag)` for the AtomVec, a compiled-in if/else
// chain without superquadrics in Debian's build. But libliggghts.so calls new_avec through its
// PLT (the symbol is exported with default visibility), so the dynamic linker binds that call to
// the first definition in load order - and the executable comes first. This file, linked into the
// `erodem` executable itself (not into a library), defines the member function: it answers
// `superquadric` with erodem's AtomVecSuperquadric and hands every other style to the library's
// own definition, found with dlsym(RTLD_NEXT). Nothing in the library is modified; `liggghts`
// itself still rejects `atom_style superquadric`.
//
// If a future libliggghts binds the call internally (e.g. -Bsymbolic or hidden visibility), this
// definition is silently bypassed; tests/plugins/superquadric_checks.py (check `binding`) then
// fails with LIGGGHTS' "Invalid atom style".
#include <dlfcn.h>

#include <cstring>

#include "atom.h"
#include "atom_vec_superquadric.h"
#include "error.h"

namespace {

// Itanium C++ ABI name of LAMMPS_NS::Atom::new_avec(const char*, char*, int&).
constexpr const char* kLibraryNewAvec = "_ZN9LAMMPS_NS4Atom8new_avecEPKcPcRi";

// A non-virtual member function is called like a free function with `this` first.
using NewAvec = LAMMPS_NS::AtomVec* (*)(LAMMPS_NS::Atom*, const char*, char*, int&);

}  // namespace

namespace LAMMPS_NS {

AtomVec* Atom::new_avec(const char* style, char* suffix, int& sflag) {
  if (std::strcmp(style, "superquadric") == 0) {
    sflag = 0;
    return new erodem::plugins::AtomVecSuperquadric(lmp);
  }
  static const auto library = reinterpret_cast<NewAvec>(dlsym(RTLD_NEXT, kLibraryNewAvec));
  if (library == nullptr) {
    error->all(FLERR, "erodem: LIGGGHTS' Atom::new_avec not found in libliggghts (dlsym RTLD_NEXT); "
                      "atom styles cannot be created");
  }
  return library(this, style, suffix, sflag);
}

}  // namespace LAMMPS_NS
