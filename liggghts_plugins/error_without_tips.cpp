// LIGGGHTS' fatal-error functions, minus the random second line after the ERROR line.
//
// Why: in LIGGGHTS-PUBLIC 3.8, Error::all, one, universe_all, universe_one, fix_error and
// compute_error print, one time in five, a "Comment from the off" or "Tip of the day" after the
// error line. The text comes from SpecialMessages::generate_message() (error_special.h, inline),
// which returns c_str() of a local std::string that is destroyed on return, so what gets printed
// is a freed buffer: a line of random bytes followed by " (file:line)". Users saw it after e.g.
// `ERROR: fix cfd/frozen: ...: cannot open HDF5 file ...`.
//
// How: generate_message() prints nothing when universe->version does not contain "PUBLIC". The
// erodem executable defines these six member functions itself; the library calls them through its
// PLT, so the dynamic linker binds every call (the library's own and the plugins') to these
// definitions (symbol interposition, as for Atom::new_avec in research on LIGGGHTS' hooks). Each
// points universe->version at a copy without "PUBLIC" and hands over to the library's own
// function (dlsym RTLD_NEXT), which prints the error exactly as before and never returns (exit or
// MPI_Abort), so nothing reads the changed version afterwards.
//
// This file is compiled into the executable (not the plugin library), so that the definitions are
// in the executable's dynamic symbol table. tests/plugins/cfd_frozen_checks.py `corrupt_file`
// fails if the binding stops working (it forces the message with a rand() that returns 1).
#include <dlfcn.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "error.h"
#include "lammps.h"
#include "universe.h"

namespace {

// The library's definition of the member function `mangled`, or abort: without it the error
// could not be reported at all.
void* library_function(const char* mangled) {
  void* f = dlsym(RTLD_NEXT, mangled);
  if (f == nullptr) {
    std::fprintf(stderr, "erodem: LIGGGHTS error function %s not found in the library\n", mangled);
    std::abort();
  }
  return f;
}

// LAMMPS' version string with "PUBLIC" spelled "Public", so that generate_message() returns no
// message (it tests strstr(version, "PUBLIC")).
void disable_special_messages(LAMMPS_NS::Universe* universe) {
  if (universe == nullptr || universe->version == nullptr) return;
  static std::string version;
  version = universe->version;
  for (size_t at = version.find("PUBLIC"); at != std::string::npos; at = version.find("PUBLIC"))
    version.replace(at, 6, "Public");
  universe->version = &version[0];
}

template <typename F> F next(const char* mangled) {
  return reinterpret_cast<F>(library_function(mangled));
}

} // namespace

namespace LAMMPS_NS {

// Each (a member, so it reaches the protected Pointers::universe): drop the special message,
// then the library's function, which does not return.
void Error::all(const char* file, int line, const char* str) {
  using F = void (*)(Error*, const char*, int, const char*);
  static const F f = next<F>("_ZN9LAMMPS_NS5Error3allEPKciS2_");
  disable_special_messages(universe);
  f(this, file, line, str);
  std::exit(1); // not reached
}

void Error::one(const char* file, int line, const char* str) {
  using F = void (*)(Error*, const char*, int, const char*);
  static const F f = next<F>("_ZN9LAMMPS_NS5Error3oneEPKciS2_");
  disable_special_messages(universe);
  f(this, file, line, str);
  std::exit(1);
}

void Error::universe_all(const char* file, int line, const char* str) {
  using F = void (*)(Error*, const char*, int, const char*);
  static const F f = next<F>("_ZN9LAMMPS_NS5Error12universe_allEPKciS2_");
  disable_special_messages(universe);
  f(this, file, line, str);
  std::exit(1);
}

void Error::universe_one(const char* file, int line, const char* str) {
  using F = void (*)(Error*, const char*, int, const char*);
  static const F f = next<F>("_ZN9LAMMPS_NS5Error12universe_oneEPKciS2_");
  disable_special_messages(universe);
  f(this, file, line, str);
  std::exit(1);
}

void Error::fix_error(const char* file, int line, Fix* fix, const char* varname,
                      const char* str) {
  using F = void (*)(Error*, const char*, int, Fix*, const char*, const char*);
  static const F f = next<F>("_ZN9LAMMPS_NS5Error9fix_errorEPKciPNS_3FixES2_S2_");
  disable_special_messages(universe);
  f(this, file, line, fix, varname, str);
  std::exit(1);
}

void Error::compute_error(const char* file, int line, Compute* compute, const char* str) {
  using F = void (*)(Error*, const char*, int, Compute*, const char*);
  static const F f = next<F>("_ZN9LAMMPS_NS5Error13compute_errorEPKciPNS_7ComputeES2_");
  disable_special_messages(universe);
  f(this, file, line, compute, str);
  std::exit(1);
}

} // namespace LAMMPS_NS
