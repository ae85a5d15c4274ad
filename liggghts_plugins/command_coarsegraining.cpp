// coarsegraining (see command_coarsegraining.h; docs/command_coarsegraining.md).
#include "command_coarsegraining.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "modify.h"
#include "parcel_contact.h"

namespace erodem::plugins {

namespace {

constexpr const char* kStyle = "coarsegraining";

bool is_keyword(const char* word) {
  for (const KeywordSpec& k : CommandCoarsegraining::keywords().specs())
    if (k.name == word) return true;
  return false;
}

}  // namespace

const KeywordTable<CoarseGrainingOptions>& CommandCoarsegraining::keywords() {
  using O = CoarseGrainingOptions;
  static const KeywordTable<CoarseGrainingOptions> table(
      kStyle,
      {
          {{"model_check", {choice({"error", "warn"})}, "-", "error",
            "a style without a parcel law: refused by name, or run unscaled with a warning"},
           [](O& o, const Values& v) { o.model_check_error = v[0].word == "error"; }},
          {{"friction", {choice({"unchanged", "sqrt_alpha"})}, "-", "unchanged",
            "parcel friction coefficient: f_s, or f_s / sqrt(alpha) (the paper's eq. 30)"},
           [](O& o, const Values& v) { o.friction_sqrt_alpha = v[0].word == "sqrt_alpha"; }},
      });
  return table;
}

void CommandCoarsegraining::command(int narg, char** arg) {
  auto fail = [this](const std::string& what) {
    error->all(FLERR, (std::string(kStyle) + ": " + what).c_str());
  };
  CoarseGrainingSettings& s = coarse_graining_settings(lmp);
  if (s.active || force->cg_active()) fail("given twice; one coarsegraining command per script");
  // As in LIGGGHTS-PFM: every length read later (templates, set) is an original's and is scaled,
  // so nothing may have been sized before.
  if (domain->box_exist || modify->nfix > 0)
    fail("must be the first command of the script, before the simulation box and any fix");

  auto alpha_of = [&](const char* word) {
    errno = 0;
    char* end = nullptr;
    const double a = std::strtod(word, &end);
    if (end == word || *end != '\0' || errno == ERANGE || !std::isfinite(a) || a < 1.0)
      fail(std::string("alpha '") + word + "' invalid; expected a number >= 1 (parcel diameter / "
           "original diameter; 1 = off)");
    return a;
  };
  if (narg < 1) fail("expected ALPHA or 'per_type A1 ... AN' (one alpha per atom type)");
  int iarg = 0;
  std::vector<double> per_type;
  double alpha = 1.0;
  if (std::strcmp(arg[0], "per_type") == 0) {
    for (iarg = 1; iarg < narg && !is_keyword(arg[iarg]); ++iarg) per_type.push_back(alpha_of(arg[iarg]));
    if (per_type.empty()) fail("per_type needs one alpha per atom type (per_type A1 ... AN)");
  } else {
    alpha = alpha_of(arg[0]);
    iarg = 1;
  }
  CoarseGrainingOptions o;
  try {
    o = keywords().parse(narg - iarg, arg + iarg);
  } catch (const KeywordError& e) {
    error->all(FLERR, e.what());
  }

  bool any = alpha > 1.0;
  for (double a : per_type) any = any || a > 1.0;
  if (!any) {
    if (comm->me == 0 && screen) std::fprintf(screen, "coarsegraining: every alpha is 1, off\n");
    return;
  }
  s.active = true;
  s.alpha = alpha;
  s.per_type = per_type;
  s.model_check_error = o.model_check_error;
  s.friction = o.friction_sqrt_alpha ? physics::CgFriction::PaperSqrtAlpha
                                     : physics::CgFriction::Unchanged;
  // LIGGGHTS' own record (Force::cg(type), read by fix cfd/frozen; cg_active() makes the stock
  // models call Error::cg): one value per type, or one for all.
  if (per_type.empty()) {
    force->setCG(alpha);
  } else {
    for (double a : per_type) force->setCG(a);
  }
  if (comm->me == 0) {
    std::string text = "coarsegraining: parcels of alpha^3 originals, alpha";
    char buf[32];
    if (per_type.empty()) {
      std::snprintf(buf, sizeof buf, " %g", alpha);
      text += buf;
    } else {
      text += " per type";
      for (double a : per_type) {
        std::snprintf(buf, sizeof buf, " %g", a);
        text += buf;
      }
    }
    text += std::string(", friction ") + (o.friction_sqrt_alpha ? "sqrt_alpha" : "unchanged") +
            ", model_check " + (o.model_check_error ? "error" : "warn") + "\n";
    if (screen) std::fputs(text.c_str(), screen);
    if (logfile) std::fputs(text.c_str(), logfile);
  }
}

}  // namespace erodem::plugins
