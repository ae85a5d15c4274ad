// Where coarse graining reaches LIGGGHTS' contact models (see parcel_contact.h for why).
//
// The erodem executable defines these library functions itself. Debian's libliggghts.so calls
// PropertyRegistry::init and Error::cg through its PLT and takes the addresses of the
// MODEL_PARAMS creators through its GOT (readelf -r: R_X86_64_GLOB_DAT), so every use, the
// library's own contact models included, binds here (symbol interposition, as Error::all in
// error_without_tips.cpp and Atom::new_avec in atom_style_interposition.cpp):
//   PropertyRegistry::init()         Force::init, every run: the properties are rebuilt;
//   MODEL_PARAMS::createKn, ...      build k_n, k_t, gamman(_abs), gammat(_abs), coeffFrict with
//                                    the parcel contact law (the user's values without it);
//   createCoeffRollFrict, ...        refuse rolling friction and cohesion under coarse graining,
//                                    else the library's own;
//   Error::cg()                      a stock model or command flags itself under coarse graining:
//                                    honoured or refused by name (instead of the stock message).
// The tests that fail if the binding stops working: tests/plugins/coarse_graining (contact_law:
// the logged and the measured parcel law; errors: the refusals).
#include <dlfcn.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "error.h"
#include "global_properties.h"
#include "lammps.h"
#include "parcel_contact.h"
#include "property_registry.h"

namespace {

template <typename F> F library_function(const char* mangled) {
  void* f = dlsym(RTLD_NEXT, mangled);
  if (f == nullptr) {
    std::fprintf(stderr, "erodem: LIGGGHTS function %s not found in the library\n", mangled);
    std::abort();
  }
  return reinterpret_cast<F>(f);
}

}  // namespace

void PropertyRegistry::init() {
  using F = void (*)(PropertyRegistry*);
  static const F f = library_function<F>("_ZN16PropertyRegistry4initEv");
  f(this);
  erodem::plugins::parcel_contact_registry_init(lmp);
}

namespace MODEL_PARAMS {

// The parcel-scaled contact parameters (registry names as the stock models register them).
MatrixProperty* createKn(PropertyRegistry& r, const char* caller, bool) {
  return erodem::plugins::parcel_contact_property(r, "k_n", caller);
}
MatrixProperty* createKt(PropertyRegistry& r, const char* caller, bool) {
  return erodem::plugins::parcel_contact_property(r, "k_t", caller);
}
MatrixProperty* createGamman(PropertyRegistry& r, const char* caller, bool) {
  return erodem::plugins::parcel_contact_property(r, "gamman", caller);
}
MatrixProperty* createGammat(PropertyRegistry& r, const char* caller, bool) {
  return erodem::plugins::parcel_contact_property(r, "gammat", caller);
}
MatrixProperty* createGammanAbs(PropertyRegistry& r, const char* caller, bool) {
  return erodem::plugins::parcel_contact_property(r, "gamman_abs", caller);
}
MatrixProperty* createGammatAbs(PropertyRegistry& r, const char* caller, bool) {
  return erodem::plugins::parcel_contact_property(r, "gammat_abs", caller);
}
MatrixProperty* createCoeffFrict(PropertyRegistry& r, const char* caller, bool) {
  return erodem::plugins::parcel_contact_property(r, "coeffFrict", caller);
}

// No parcel law: refused (or warned), then the library's own.
using Creator = MatrixProperty* (*)(PropertyRegistry&, const char*, bool);
MatrixProperty* createCoeffRollFrict(PropertyRegistry& r, const char* caller, bool sanity) {
  static const Creator f = library_function<Creator>(
      "_ZN12MODEL_PARAMS20createCoeffRollFrictER16PropertyRegistryPKcb");
  erodem::plugins::parcel_contact_unscalable(r, "coefficientRollingFriction", caller);
  return f(r, caller, sanity);
}
MatrixProperty* createCoeffRollVisc(PropertyRegistry& r, const char* caller, bool sanity) {
  static const Creator f = library_function<Creator>(
      "_ZN12MODEL_PARAMS19createCoeffRollViscER16PropertyRegistryPKcb");
  erodem::plugins::parcel_contact_unscalable(r, "coefficientRollingViscousDamping", caller);
  return f(r, caller, sanity);
}
MatrixProperty* createCohesionEnergyDensity(PropertyRegistry& r, const char* caller, bool sanity) {
  static const Creator f = library_function<Creator>(
      "_ZN12MODEL_PARAMS27createCohesionEnergyDensityER16PropertyRegistryPKcb");
  erodem::plugins::parcel_contact_unscalable(r, "cohesionEnergyDensity", caller);
  return f(r, caller, sanity);
}

}  // namespace MODEL_PARAMS

namespace LAMMPS_NS {

void Error::cg(const char* file, int line, const char* what) {
  erodem::plugins::coarse_graining_model_check(lmp, file, line, what);
}

}  // namespace LAMMPS_NS
