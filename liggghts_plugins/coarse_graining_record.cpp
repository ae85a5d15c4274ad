// The coarse-graining record in restart files (see coarse_graining_record.h).
#include "coarse_graining_record.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix.h"
#include "modify.h"
#include "parcel_contact.h"
#include "private_access.h"

namespace erodem::plugins {

namespace {

constexpr const char* kId = "erodem_coarsegraining";
constexpr const char* kStyle = "coarsegraining/record";
constexpr double kFormat = 1.0;

// Layout of the state: format, friction (0 unchanged, 1 sqrt_alpha), number of types N, then
// alpha of types 1..N (the run's Force::cg per type; 1 everywhere without coarse graining).
std::vector<double> current_record(LAMMPS_NS::LAMMPS* lmp) {
  const CoarseGrainingSettings& s = coarse_graining_settings(lmp);
  const int ntypes = lmp->atom->ntypes;
  std::vector<double> r = {kFormat,
                           s.friction == physics::CgFriction::PaperSqrtAlpha ? 1.0 : 0.0,
                           static_cast<double>(ntypes)};
  for (int t = 1; t <= ntypes; ++t) r.push_back(s.active ? coarse_graining_alpha(lmp, t) : 1.0);
  return r;
}

std::string alphas_text(const double* alpha, int n) {
  std::string text;
  char buf[32];
  for (int t = 0; t < n; ++t) {
    std::snprintf(buf, sizeof buf, "%s%g", t ? " " : "", alpha[t]);
    text += buf;
  }
  return text;
}

const char* friction_text(double code) { return code != 0.0 ? "sqrt_alpha" : "unchanged"; }

class FixCoarseGrainingRecord : public LAMMPS_NS::Fix {
public:
  FixCoarseGrainingRecord(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg) : Fix(lmp, narg, arg) {
    restart_global = 1;
  }
  int setmask() override { return 0; }

  void write_restart(FILE* fp) override {
    if (comm->me != 0) return;
    const std::vector<double> r = current_record(lmp);
    const int size = static_cast<int>(r.size() * sizeof(double));
    std::fwrite(&size, sizeof(int), 1, fp);
    std::fwrite(r.data(), sizeof(double), r.size(), fp);
  }

  // Every rank gets the same buffer: the comparison and error->all are collective.
  void restart(char* buf) override {
    const double* stored = reinterpret_cast<const double*>(buf);
    auto fail = [this](const std::string& what) {
      error->all(FLERR, ("coarsegraining: " + what).c_str());
    };
    if (stored[0] != kFormat)
      fail("the restart file's coarse-graining record has an unknown format; written by a "
           "newer erodem?");
    const int n = static_cast<int>(stored[2]);
    const std::vector<double> now = current_record(lmp);
    const std::string was = alphas_text(stored + 3, n);
    const std::string is = alphas_text(now.data() + 3, static_cast<int>(now[2]));
    bool coarse = false;
    for (int t = 0; t < n; ++t) coarse = coarse || stored[3 + t] > 1.0;
    if (coarse && !coarse_graining_settings(lmp).active)
      fail("the restart file was written with coarse graining (alpha per type " + was +
           ", friction " + friction_text(stored[1]) + "); this script has no coarsegraining "
           "command. Repeat the run's coarsegraining command as the first command of the script");
    bool same = n == static_cast<int>(now[2]);
    for (int t = 0; same && t < n; ++t)
      same = std::fabs(stored[3 + t] - now[3 + t]) <= 1e-12 * stored[3 + t];
    if (!same)
      fail("the restart file was written with alpha per type " + was + ", this script's "
           "coarsegraining gives " + is + "; a parcel of one alpha cannot continue as another "
           "(give the run's alpha)");
    if (coarse && stored[1] != now[1])
      fail(std::string("the restart file was written with friction ") +
           friction_text(stored[1]) + ", this script's coarsegraining has friction " +
           friction_text(now[1]) + "; give the run's friction rule");
    checked_ = true;
  }

  bool checked() const { return checked_; }

private:
  bool checked_ = false;
};

LAMMPS_NS::Fix* create_record(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg) {
  return new FixCoarseGrainingRecord(lmp, narg, arg);
}

}  // namespace

void ensure_coarse_graining_record(LAMMPS_NS::LAMMPS* lmp) {
  LAMMPS_NS::Modify* modify = lmp->modify;
  if (modify->find_fix(kId) >= 0) return;
  const bool in_file = modify->n_restart_data_global_style(kStyle) > 0;
  const bool active = coarse_graining_settings(lmp).active;
  if (!active && !in_file) return;
  private_access::fix_map(*modify)[kStyle] = &create_record;
  std::string id = kId, group = "all", style = kStyle;
  char* arg[] = {&id[0], &group[0], &style[0]};
  modify->add_fix(3, arg);
  auto* fix = static_cast<FixCoarseGrainingRecord*>(modify->fix[modify->find_fix(kId)]);
  // A script with coarse graining that read a restart file without a record cannot be checked.
  if (active && !in_file && modify->nfix_restart_global > 0 && !fix->checked() &&
      lmp->comm->me == 0)
    lmp->error->warning(FLERR, "coarsegraining: the restart file read holds no coarse-graining "
                               "record (written without coarse graining, or by an older "
                               "erodem): its alpha is not checked");
}

}  // namespace erodem::plugins
