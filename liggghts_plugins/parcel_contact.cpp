// The parcel contact law in LIGGGHTS' contact parameters (see parcel_contact.h).
#include "parcel_contact.h"

#include <cstdio>
#include <cstring>
#include <map>
#include <set>
#include <string>

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_property_global.h"
#include "lammps.h"
#include "property_registry.h"

namespace erodem::plugins {

namespace {

namespace ph = erodem::physics;

// The registry's per-type-pair contact parameters the parcel law changes (names as the stock
// models connect them: k_n from property/global kn, ...), and what each is in cg_contact_law.
enum class Field { Kn, Kt, GammaPerMassN, GammaPerMassT, EtaN, EtaT, Friction };
// Built from the user's property/global value (the originals' law). LIGGGHTS 3.8's own creators
// apply LIGGGHTS-PFM's partial law instead (kn x alpha, gamman / alpha, gamman_abs x alpha^2; kt,
// gammat unchanged; unequal per-type factors refused) and are replaced by these.
struct ScaledProperty {
  const char* name;    // registry name
  const char* global;  // fix property/global name
  Field field;
  const char* units;
};
constexpr ScaledProperty kScaled[] = {
    {"k_n", "kn", Field::Kn, "N/m"},
    {"k_t", "kt", Field::Kt, "N/m"},
    {"gamman", "gamman", Field::GammaPerMassN, "1/s"},
    {"gammat", "gammat", Field::GammaPerMassT, "1/s"},
    {"gamman_abs", "gamman_abs", Field::EtaN, "kg/s"},
    {"gammat_abs", "gammat_abs", Field::EtaT, "kg/s"},
    {"coeffFrict", "coefficientFriction", Field::Friction, "-"},
};

// Stock callers of Error::cg whose parcel law erodem honours, and how.
struct HonouredModel {
  const char* name;
  const char* how;
};
constexpr HonouredModel kHonoured[] = {
    {"model hooke/stiffness", "k_n, k_t, gamman, gammat and friction as in the table"},
    {"model hooke", "k_n, k_t and damping follow from the parcel's mass and radius "
                    "(k ~ alpha, damping ~ alpha^2, restitution kept); friction as in the table"},
};

struct State {
  CoarseGrainingSettings settings;
  std::set<std::string> logged;  // models and properties reported since the registry's last init
  bool header = false;
};

std::map<LAMMPS_NS::LAMMPS*, State>& states() {
  static std::map<LAMMPS_NS::LAMMPS*, State> s;
  return s;
}

State& state(LAMMPS_NS::LAMMPS* lmp) { return states()[lmp]; }

void say(LAMMPS_NS::LAMMPS* lmp, const std::string& line) {
  if (lmp->comm->me != 0) return;
  if (lmp->screen) std::fprintf(lmp->screen, "%s\n", line.c_str());
  if (lmp->logfile) std::fprintf(lmp->logfile, "%s\n", line.c_str());
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

const char* friction_rule_name(ph::CgFriction rule) {
  return rule == ph::CgFriction::Unchanged ? "unchanged" : "sqrt_alpha (f_s / sqrt(alpha))";
}

std::string alphas_text(const CoarseGrainingSettings& s) {
  if (s.per_type.empty()) return "alpha " + num(s.alpha) + " for every type";
  std::string t = "alpha per type";
  for (size_t i = 0; i < s.per_type.size(); ++i)
    t += " " + std::to_string(i + 1) + ":" + num(s.per_type[i]);
  return t;
}

// The parcel's value of one parameter: cg_contact_law (or, for LIGGGHTS' damping per unit
// effective mass, cg_mass_specific_damping), so no factor is written twice.
double parcel_value(Field field, double original, double alpha, ph::CgFriction rule) {
  if (field == Field::GammaPerMassN || field == Field::GammaPerMassT)
    return ph::cg_mass_specific_damping(original, alpha);
  ph::LinearContactLaw law;
  switch (field) {
    case Field::Kn: law.kn = original; break;
    case Field::Kt: law.kt = original; break;
    case Field::EtaN: law.eta_n = original; break;
    case Field::EtaT: law.eta_t = original; break;
    default: law.friction = original; break;
  }
  const ph::LinearContactLaw p = ph::cg_contact_law(law, alpha, rule);
  switch (field) {
    case Field::Kn: return p.kn;
    case Field::Kt: return p.kt;
    case Field::EtaN: return p.eta_n;
    case Field::EtaT: return p.eta_t;
    default: return p.friction;
  }
}

void refuse_or_warn(LAMMPS_NS::LAMMPS* lmp, const std::string& what, const std::string& why) {
  const CoarseGrainingSettings& s = state(lmp).settings;
  const std::string text = "coarsegraining: " + what + " cannot honour coarse graining (" + why +
                           "); parcel laws: model hooke/stiffness, hooke, hertz, tangential "
                           "history, fix cfd/frozen (docs/command_coarsegraining.md)";
  if (s.model_check_error) {
    lmp->error->all(FLERR, (text + "; 'model_check warn' runs it unscaled").c_str());
  }
  if (state(lmp).logged.insert("warn " + what).second && lmp->comm->me == 0)
    lmp->error->warning(FLERR, (text + "; running it unscaled (model_check warn)").c_str());
}

}  // namespace

CoarseGrainingSettings& coarse_graining_settings(LAMMPS_NS::LAMMPS* lmp) {
  return state(lmp).settings;
}

double coarse_graining_alpha(LAMMPS_NS::LAMMPS* lmp, int type) {
  const CoarseGrainingSettings& s = state(lmp).settings;
  if (!s.active) return 1.0;
  if (s.per_type.empty()) return s.alpha;
  if (type < 1 || type > static_cast<int>(s.per_type.size())) {
    lmp->error->all(FLERR, ("coarsegraining per_type: atom type " + std::to_string(type) +
                            " has no alpha (" + std::to_string(s.per_type.size()) +
                            " values given, one per atom type 1.." +
                            std::to_string(s.per_type.size()) + ")")
                               .c_str());
  }
  return s.per_type[type - 1];
}

double pair_alpha(LAMMPS_NS::LAMMPS* lmp, int itype, int jtype, const char* property) {
  const double ai = coarse_graining_alpha(lmp, itype);
  const double aj = coarse_graining_alpha(lmp, jtype);
  if (ai == aj || aj == 1.0) return ai;
  if (ai == 1.0) return aj;
  lmp->error->all(FLERR, ("coarsegraining per_type: " + std::string(property) + " of types " +
                          std::to_string(itype) + " and " + std::to_string(jtype) +
                          ": alpha " + num(ai) + " and " + num(aj) +
                          "; a contact between parcels of different alpha has no scaling law "
                          "(give them equal alpha, or 1 to one of them)")
                             .c_str());
  return ai;
}

void parcel_contact_registry_init(LAMMPS_NS::LAMMPS* lmp) {
  State& st = state(lmp);
  st.logged.clear();
  st.header = false;
  if (!st.settings.active || st.settings.per_type.empty()) return;
  const int ntypes = lmp->atom->ntypes;
  if (static_cast<int>(st.settings.per_type.size()) != ntypes) {
    lmp->error->all(FLERR, ("coarsegraining per_type: " + std::to_string(st.settings.per_type.size()) +
                            " values for " + std::to_string(ntypes) +
                            " atom types; give one alpha per atom type")
                               .c_str());
  }
}

MatrixProperty* parcel_contact_property(PropertyRegistry& registry, const char* name,
                                       const char* caller) {
  LAMMPS_NS::LAMMPS* lmp = registry.getLAMMPS();
  const ScaledProperty* sp = nullptr;
  for (const ScaledProperty& p : kScaled)
    if (std::strcmp(name, p.name) == 0) sp = &p;
  if (sp == nullptr) lmp->error->all(FLERR, "coarsegraining: internal: no parcel law for a property");
  State& st = state(lmp);
  const int ntypes = registry.max_type();
  auto* m = new MatrixProperty(ntypes + 1, ntypes + 1);
  LAMMPS_NS::FixPropertyGlobal* given = registry.getGlobalProperty(
      sp->global, "property/global", "peratomtypepair", ntypes, ntypes, caller);
  const bool log = st.settings.active && st.logged.insert(name).second;
  if (log && !st.header) {
    st.header = true;
    say(lmp, "coarsegraining: parcel contact law (cg_contact_law, docs/command_coarsegraining.md), " +
                 alphas_text(st.settings) + ", friction " +
                 friction_rule_name(st.settings.friction) + "; per type pair i-j: original -> parcel");
  }
  for (int i = 1; i <= ntypes; ++i) {
    for (int j = 1; j <= ntypes; ++j) {
      const double original = given->compute_array(i - 1, j - 1);
      if (!st.settings.active) {
        m->data[i][j] = original;
        continue;
      }
      const double alpha = pair_alpha(lmp, i, j, sp->global);
      m->data[i][j] = parcel_value(sp->field, original, alpha, st.settings.friction);
      if (log && j >= i)
        say(lmp, "  " + std::string(sp->global) + " " + std::to_string(i) + "-" +
                     std::to_string(j) + ": " + num(original) + " -> " + num(m->data[i][j]) + " " +
                     sp->units + " (alpha " + num(alpha) + ")");
    }
  }
  return m;
}

void parcel_contact_unscalable(PropertyRegistry& registry, const char* name, const char* caller) {
  LAMMPS_NS::LAMMPS* lmp = registry.getLAMMPS();
  if (!state(lmp).settings.active) return;
  refuse_or_warn(lmp, std::string(caller ? caller : "a contact model") + " (" + name + ")",
                 "rolling friction and cohesion have no parcel scaling law");
}

void coarse_graining_model_check(LAMMPS_NS::LAMMPS* lmp, const char* /*file*/, int /*line*/,
                                 const char* what) {
  State& st = state(lmp);
  const std::string name = what ? what : "(unnamed)";
  for (const HonouredModel& h : kHonoured) {
    if (name == h.name) {
      if (st.logged.insert(name).second) say(lmp, "coarsegraining: " + name + ": " + h.how);
      return;
    }
  }
  refuse_or_warn(lmp, name, "LIGGGHTS flags it as not coarse-graining consistent and erodem has no "
                            "parcel law for it");
}

}  // namespace erodem::plugins
