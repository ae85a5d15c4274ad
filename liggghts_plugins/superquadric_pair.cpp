// pair_style gran ... surface superquadric (superquadric_pair.h, docs/pair_gran.md): the pair loop,
// the narrow phase and the registration of every model combination.
#include "superquadric_pair.h"

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <set>
#include <string>

#include "superquadric_gran_styles.h"  // the contact models, surface superquadric included

#include "atom.h"
#include "comm.h"
#include "contact/lever_arm.h"
#include "error.h"
#include "fix_contact_property_atom.h"
#include "force.h"
#include "granular_pair_style.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "pair_gran.h"
#include "physics/constants.h"
#include "pointers.h"
#include "private_access.h"
#include "superquadric/pair_contact.h"
#include "update.h"

namespace erodem::plugins {

namespace sq = erodem::superquadric;
using LIGGGHTS::ContactModels::ForceData;
using LIGGGHTS::ContactModels::SurfacesIntersectData;
using physics::operator-;
using physics::operator*;
using physics::operator+;

namespace {

constexpr const char* kStyle = "pair_style gran ... surface superquadric";

sq::Shape shape_of(const LAMMPS_NS::Atom& atom, int i) {
  sq::Shape s;
  s.a = atom.shape[i][0];
  s.b = atom.shape[i][1];
  s.c = atom.shape[i][2];
  s.n1 = atom.blockiness[i][0];
  s.n2 = atom.blockiness[i][1];
  return s;
}

sq::Pose pose_of(const LAMMPS_NS::Atom& atom, int i) {
  const double* q = atom.quaternion[i];
  return {sq::Vec3(atom.x[i][0], atom.x[i][1], atom.x[i][2]), sq::Quat(q[0], q[1], q[2], q[3])};
}

physics::Vec3 vec(const double* a) { return {a[0], a[1], a[2]}; }
physics::Vec3 vec(const sq::Vec3& a) { return {a[0], a[1], a[2]}; }

// Radius of the sphere of the same volume: the radius LIGGGHTS' superquadric path hands to its
// sphere formulas (R* of hertz, the rolling models).
double volume_equivalent_radius(double volume) {
  return std::cbrt(3.0 * volume / (4.0 * physics::kPi));
}

void add_force(double relax, double* f, double* torque, const ForceData& forces) {
  for (int k = 0; k < 3; ++k) {
    f[k] += relax * forces.delta_F[k];
    torque[k] += relax * forces.delta_torque[k];
  }
}

void add_torque(ForceData& forces, const physics::Vec3& t) {
  for (int k = 0; k < 3; ++k) forces.delta_torque[k] += t[k];
}

// The per-step work that does not depend on the contact model, compiled once rather than per
// model combination: the loop over the neighbour list, the narrow phase, the lever-arm corrections
// and the force bookkeeping. The model is reached through three plain function pointers (begin of
// pass, one touching pair, end of pass), whose cost is nothing beside the narrow phase.
struct SuperquadricPairPass {
  struct ModelCalls {
    void* model;
    void (*begin)(void* model, LIGGGHTS::ContactModels::SurfacesIntersectData&,
                  LIGGGHTS::ContactModels::ForceData&, LIGGGHTS::ContactModels::ForceData&);
    void (*intersect)(void* model, LIGGGHTS::ContactModels::SurfacesIntersectData&,
                      LIGGGHTS::ContactModels::ForceData&, LIGGGHTS::ContactModels::ForceData&);
    void (*end)(void* model, LIGGGHTS::ContactModels::SurfacesIntersectData&,
                LIGGGHTS::ContactModels::ForceData&, LIGGGHTS::ContactModels::ForceData&);
  };
  // What one pair style keeps between steps.
  struct State {
    int normal_offset = -1;  // history index of the warm-start normal; -1 without settings()
    long long warned_run = -1;  // firststep of the run that has had its overlap warning
  };
  static void run(LAMMPS_NS::LAMMPS* lmp, LAMMPS_NS::PairGran* pg, int eflag, int vflag,
                  int addflag, State& state, const ModelCalls& model);
};

template <typename Style>
class SuperquadricPair : private LAMMPS_NS::Pointers,
                         public LIGGGHTS::PairStyles::IGranularPairStyle {
  using ContactModel = LIGGGHTS::ContactModels::ContactModel<Style>;
  using SurfacesIntersectData = LIGGGHTS::ContactModels::SurfacesIntersectData;
  using ForceData = LIGGGHTS::ContactModels::ForceData;

 public:
  SuperquadricPair(LAMMPS_NS::LAMMPS* lmp, LAMMPS_NS::PairGran* parent, int64_t hash)
      : Pointers(lmp), cmodel_(lmp, parent, false /* not a wall */, hash) {}

  int64_t hashcode() override { return cmodel_.hashcode(); }

  // The model keywords as for the stock pair; then three history values for the warm-start normal
  // (A -> B with A the lower tag: the same whichever atom of the pair holds the history, hence
  // newton flag "0").
  void settings(int nargs, char** args, LIGGGHTS::IContactHistorySetup* hsetup) override {
    ::Settings settings(lmp);
    cmodel_.registerSettings(settings);
    const bool ok = settings.parseArguments(nargs, args);
    cmodel_.postSettings(hsetup);
    if (!ok) {
      const std::string msg = "pair_style gran ... surface superquadric: " + settings.error_message;
      error->all(FLERR, msg.c_str());
    }
    state_.normal_offset = hsetup->add_history_value("sq_normal_x", "0");
    hsetup->add_history_value("sq_normal_y", "0");
    hsetup->add_history_value("sq_normal_z", "0");
  }

  void init_granular() override {
    check_pair_gran_surface(lmp);
    cmodel_.connectToProperties(force->registry);
  }

  void write_restart_settings(FILE* fp) override {
    const int64_t hash = cmodel_.hashcode();
    std::fwrite(&hash, sizeof hash, 1, fp);
  }

  // The proxy has already chosen this class from the stored hash; the hash is read to move past it
  // and checked like the stock pair does.
  void read_restart_settings(FILE* fp, int64_t hash) override;

  void compute_force(LAMMPS_NS::PairGran* pg, int eflag, int vflag, int addflag) override {
    const SuperquadricPairPass::ModelCalls calls{&cmodel_, &begin_pass, &intersect, &end_pass};
    SuperquadricPairPass::run(lmp, pg, eflag, vflag, addflag, state_, calls);
  }

  int get_history_offset(const std::string name) override {
    return cmodel_.get_history_offset(name);
  }
  double stressStrainExponent() override { return cmodel_.stressStrainExponent(); }
  bool contact_match(const std::string mtype, const std::string model) override {
    return cmodel_.contact_match(mtype, model);
  }

 private:
  static void begin_pass(void* m, SurfacesIntersectData& s, ForceData& fi, ForceData& fj) {
    static_cast<ContactModel*>(m)->beginPass(s, fi, fj);
  }
  static void intersect(void* m, SurfacesIntersectData& s, ForceData& fi, ForceData& fj) {
    auto* cm = static_cast<ContactModel*>(m);
    cm->surfacesIntersect(s, fi, fj);
    cm->endSurfacesIntersect(s, nullptr, fi, fj);
  }
  static void end_pass(void* m, SurfacesIntersectData& s, ForceData& fi, ForceData& fj) {
    static_cast<ContactModel*>(m)->endPass(s, fi, fj);
  }

  ContactModel cmodel_;
  SuperquadricPairPass::State state_;
};

// Reads the stored hash (rank 0 holds the file) and refuses a restart of another model.
void read_pair_restart_hash(LAMMPS_NS::LAMMPS* lmp, FILE* fp, int64_t expected, int64_t hash);

template <typename Style>
void SuperquadricPair<Style>::read_restart_settings(FILE* fp, int64_t hash) {
  read_pair_restart_hash(lmp, fp, cmodel_.hashcode(), hash);
}


}  // namespace

namespace {

// Table 1's k_n is soft for small grains (docs/physics.md, "The study's aspect ratios"): the
// contact geometry means little once the overlap is a good part of the body, so say so.
constexpr double kOverlapWarnFraction = 0.5;

void note_overlap(LAMMPS_NS::LAMMPS* lmp, SuperquadricPairPass::State& state,
                  const LAMMPS_NS::Atom& atom, int i, int j, double overlap) {
  const double* si = atom.shape[i];
  const double* sj = atom.shape[j];
  const double smallest = std::min({si[0], si[1], si[2], sj[0], sj[1], sj[2]});
  if (overlap <= kOverlapWarnFraction * smallest) return;
  if (state.warned_run == lmp->update->firststep) return;
  state.warned_run = lmp->update->firststep;
  char msg[400];
  std::snprintf(msg, sizeof msg,
                "%s: particles %d and %d overlap by %g m = %.3g of the smaller smallest half-axis "
                "%g m (more than %g: k_n soft or the time step large for these shapes; warned once "
                "per run and rank)",
                kStyle, atom.tag[i], atom.tag[j], overlap, overlap / smallest, smallest,
                kOverlapWarnFraction);
  lmp->error->warning(FLERR, msg);  // screen and log of rank 0
  if (lmp->screen == nullptr && lmp->logfile == nullptr)
    std::fprintf(stderr, "WARNING: %s\n", msg);  // ranks > 0 have neither
}

// The sphere the model sees would have its centres on the wrong sides.
[[noreturn]] void overlap_too_large(LAMMPS_NS::LAMMPS* lmp, int tag_i, int tag_j, double overlap,
                                    double radsum) {
  char msg[300];
  std::snprintf(msg, sizeof msg,
                "%s: particles %d and %d overlap by %g m, more than the sum of their "
                "volume-equivalent radii %g m (time step far too large for k_n)",
                kStyle, tag_i, tag_j, overlap, radsum);
  lmp->error->one(FLERR, msg);
  std::abort();  // error->one does not return
}

}  // namespace

void SuperquadricPairPass::run(LAMMPS_NS::LAMMPS* lmp, LAMMPS_NS::PairGran* pg, int eflag,
                               int vflag, int addflag, State& state, const ModelCalls& model) {
  const int normal_offset = state.normal_offset;
  if (eflag || vflag) {
    pg->ev_setup(eflag, vflag);
  } else {
    pg->evflag = pg->vflag_fdotr = 0;
  }
  LAMMPS_NS::Atom& atom = *lmp->atom;
  double** x = atom.x;
  double** v = atom.v;
  double** f = atom.f;
  double** omega = atom.omega;
  double** torque = atom.torque;
  const double* radius = atom.radius;
  const double* rmass = atom.rmass;
  const double* volume = atom.volume;
  const int* mask = atom.mask;
  const int* tag = atom.tag;
  const int nlocal = atom.nlocal;
  const int newton_pair = lmp->force->newton_pair;

  const int inum = pg->list->inum;
  const int* ilist = pg->list->ilist;
  const int* numneigh = pg->list->numneigh;
  int** firstneigh = pg->list->firstneigh;
  int** first_contact_flag = pg->listgranhistory ? pg->listgranhistory->firstneigh : nullptr;
  double** first_contact_hist = pg->listgranhistory ? pg->listgranhistory->firstdouble : nullptr;
  const int dnum = pg->dnum();
  const bool store_forces = pg->storeContactForces() &&
                            lmp->update->ntimestep % pg->storeContactForcesEvery() == 0;
  const bool store_forces_stress = pg->storeContactForcesStress();
  const int freeze_group_bit = pg->freeze_group_bit();

  alignas(32) SurfacesIntersectData sidata;
  alignas(32) ForceData i_forces;
  alignas(32) ForceData j_forces;
  sidata.area_ratio = 1.0;
  sidata.is_wall = false;
  sidata.computeflag = pg->computeflag();
  sidata.shearupdate = pg->shearupdate();
  model.begin(model.model, sidata, i_forces, j_forces);

  for (int ii = 0; ii < inum; ++ii) {
    const int i = ilist[ii];
    int* const contact_flags = first_contact_flag ? first_contact_flag[i] : nullptr;
    double* const all_hist = first_contact_hist ? first_contact_hist[i] : nullptr;
    const int* jlist = firstneigh[i];
    const int jnum = numneigh[i];

    for (int jj = 0; jj < jnum; ++jj) {
      const int j = jlist[jj] & NEIGHMASK;
      const physics::Vec3 dx = vec(x[i]) - vec(x[j]);
      const double bound = radius[i] + radius[j];
      if (physics::dot(dx, dx) >= bound * bound) continue;  // bounding spheres apart

      double* const hist = all_hist ? &all_hist[dnum * jj] : nullptr;
      double* const warm = hist && normal_offset >= 0 ? &hist[normal_offset] : nullptr;

      // Narrow phase with the lower tag as A: the same solve, hence the same numbers, on every
      // rank that sees the pair. The warm start is stored A -> B.
      const bool i_is_a = tag[i] < tag[j];
      const int a = i_is_a ? i : j, b = i_is_a ? j : i;
      const sq::Vec3 warm_normal = warm ? sq::Vec3(warm[0], warm[1], warm[2]) : sq::Vec3::Zero();
      const sq::PairContact c =
          sq::pair_contact(shape_of(atom, a), pose_of(atom, a), shape_of(atom, b), pose_of(atom, b),
                           warm_normal);
      if (!c.touching) continue;
      if (warm) {
        for (int k = 0; k < 3; ++k) warm[k] = c.normal[k];
      }

      // The model's view: en from j to i, volume-equivalent radii, the centre distance that gives
      // the true overlap, r_c from each centre to the contact point.
      const physics::Vec3 en = (i_is_a ? -1.0 : 1.0) * vec(c.normal);
      // Per touching pair, not per particle: the cube root is the pass's dearest call otherwise.
      const double radi = volume_equivalent_radius(volume[i]);
      const double radj = volume_equivalent_radius(volume[j]);
      const double radsum = radi + radj;
      const double r = radsum - c.overlap;
      if (!(r > 0.0)) overlap_too_large(lmp, tag[i], tag[j], c.overlap, radsum);
      note_overlap(lmp, state, atom, i, j, c.overlap);
      const physics::Vec3 point = vec(c.point);
      const physics::Vec3 r_ci = point - vec(x[i]);
      const physics::Vec3 r_cj = point - vec(x[j]);
      const double cri = radi - 0.5 * c.overlap;
      const double crj = radj - 0.5 * c.overlap;
      physics::Vec3 v_i = contact::effective_velocity(vec(v[i]), vec(omega[i]), r_ci, en, cri);
      physics::Vec3 v_j =
          contact::effective_velocity(vec(v[j]), vec(omega[j]), r_cj, -1.0 * en, crj);

      double mi = rmass[i], mj = rmass[j];
      if (pg->fr_pair()) {
        const double* mass_rigid = pg->mr_pair();
        if (mass_rigid[i] > 0.0) mi = mass_rigid[i];
        if (mass_rigid[j] > 0.0) mj = mass_rigid[j];
      }
      double meff = mi * mj / (mi + mj);
      if (mask[i] & freeze_group_bit) meff = mj;
      if (mask[j] & freeze_group_bit) meff = mi;

      sidata.i = i;
      sidata.j = j;
      sidata.itype = atom.type[i];
      sidata.jtype = atom.type[j];
      sidata.radi = radi;
      sidata.radj = radj;
      sidata.radsum = radsum;
      sidata.r = r;
      sidata.rinv = 1.0 / r;
      sidata.rsq = r * r;
      for (int k = 0; k < 3; ++k) {
        sidata.en[k] = en[k];
        sidata.delta[k] = r * en[k];
      }
      sidata.mi = mi;
      sidata.mj = mj;
      sidata.meff = meff;
      sidata.v_i = v_i.data();
      sidata.v_j = v_j.data();
      sidata.omega_i = omega[i];
      sidata.omega_j = omega[j];
      sidata.contact_flags = contact_flags ? &contact_flags[jj] : nullptr;
      sidata.contact_history = hist;
      sidata.has_force_update = true;

      i_forces.reset();
      j_forces.reset();
      model.intersect(model.model, sidata, i_forces, j_forces);
      // The models' torques act about a point on the normal at cri (crj) from the centre; move
      // them to the true contact point.
      add_torque(i_forces, contact::lever_correction_torque(r_ci, en, cri, vec(i_forces.delta_F)));
      add_torque(j_forces,
                 contact::lever_correction_torque(r_cj, -1.0 * en, crj, vec(j_forces.delta_F)));

      if (sidata.computeflag) {
        add_force(pg->relax(i), f[i], torque[i], i_forces);
        if (newton_pair || j < nlocal) add_force(pg->relax(j), f[j], torque[j], j_forces);
        if (pg->store_sum_normal_force()) {
          const double fn = physics::dot(vec(i_forces.delta_F), en);
          *pg->get_sum_normal_force_ptr(i) += fn;
          if (newton_pair || j < nlocal) *pg->get_sum_normal_force_ptr(j) += fn;
        }
      }
      if (pg->cpl() && addflag) pg->cpl_add_pair(sidata, i_forces);
      if (pg->evflag) {
        pg->ev_tally_xyz(i, j, nlocal, newton_pair, 0.0, 0.0, i_forces.delta_F[0],
                         i_forces.delta_F[1], i_forces.delta_F[2], dx[0], dx[1], dx[2]);
      }
      if (store_forces) {
        LAMMPS_NS::FixContactPropertyAtom* store = pg->fix_contact_forces();
        double ft[6];
        if (store->has_partner(i, tag[j]) == -1) {
          std::memcpy(ft, i_forces.delta_F, 3 * sizeof(double));
          std::memcpy(ft + 3, i_forces.delta_torque, 3 * sizeof(double));
          store->add_partner(i, tag[j], ft);
        }
        if (store->has_partner(j, tag[i]) == -1) {
          std::memcpy(ft, j_forces.delta_F, 3 * sizeof(double));
          std::memcpy(ft + 3, j_forces.delta_torque, 3 * sizeof(double));
          store->add_partner(j, tag[i], ft);
        }
      }
      if (store_forces_stress) {
        LAMMPS_NS::FixContactPropertyAtom* store = pg->fix_contact_forces_stress();
        double fp[4];
        if (store->has_partner(i, tag[j]) == -1) {
          std::memcpy(fp, i_forces.delta_F, 3 * sizeof(double));
          fp[3] = static_cast<double>(j);
          store->add_partner(i, tag[j], fp);
        }
        if (store->has_partner(j, tag[i]) == -1) {
          std::memcpy(fp, j_forces.delta_F, 3 * sizeof(double));
          fp[3] = static_cast<double>(i);
          store->add_partner(j, tag[i], fp);
        }
      }
    }
  }

  model.end(model.model, sidata, i_forces, j_forces);
  if (pg->cpl() && addflag) pg->cpl_pair_finalize();
  if (pg->storeContactForces()) pg->fix_contact_forces()->do_forward_comm();
  if (store_forces_stress) pg->fix_contact_forces_stress()->do_forward_comm();
}

namespace {
// Hashes of the registered combinations, and their keywords for the error of any other.
std::set<int64_t>& registered_hashes() {
  static std::set<int64_t> hashes;
  return hashes;
}
}  // namespace

void check_pair_gran_surface(LAMMPS_NS::LAMMPS* lmp) {
  LAMMPS_NS::Pair* pair = lmp->force->pair_match("gran", 0);
  if (pair == nullptr) return;
  auto* gran = dynamic_cast<LAMMPS_NS::PairGran*>(pair);
  if (gran == nullptr) return;
  const bool surface_sq = gran->contact_match("surface", "superquadric");
  const bool atom_sq = lmp->atom->superquadric_flag != 0;
  if (surface_sq && !atom_sq) {
    const std::string msg = std::string(kStyle) + ": needs atom_style superquadric, not '" +
                            lmp->atom->atom_style + "' (drop 'surface superquadric' for spheres)";
    lmp->error->all(FLERR, msg.c_str());
  }
  if (atom_sq && !surface_sq) {
    lmp->error->all(FLERR,
                    "pair_style gran: atom_style superquadric needs 'surface superquadric' (the "
                    "last model keyword); without it the particles would touch as their bounding "
                    "spheres");
  }
}

namespace {
void read_pair_restart_hash(LAMMPS_NS::LAMMPS* lmp, FILE* fp, int64_t expected, int64_t hash) {
  if (lmp->comm->me != 0) return;
  int64_t stored = -1;
  if (std::fread(&stored, sizeof stored, 1, fp) != 1)
    lmp->error->one(FLERR, "pair_style gran ... surface superquadric: restart file ends early");
  if ((hash != -1 ? hash : stored) != expected)
    lmp->error->one(FLERR, "pair_style gran ... surface superquadric: the restart file holds "
                           "another contact model");
}
}  // namespace

namespace {

template <typename Style>
LIGGGHTS::PairStyles::IGranularPairStyle* create_pair(LAMMPS_NS::LAMMPS* lmp,
                                                      LAMMPS_NS::PairGran* parent, int64_t hash) {
  return new SuperquadricPair<Style>(lmp, parent, hash);
}

// Every model id of Debian's LIGGGHTS 3.8 (generated style headers, research notes), to cover
// each `surface superquadric` combination not offered with a refusal.
constexpr int kNormalIds[] = {0, 1, 2, 3, 4, 8, 9, 10, 11, 12};
constexpr int kTangentialIds[] = {0, 1, 2, 4};
constexpr int kCohesionIds[] = {0, 1, 2, 7, 8};
constexpr int kRollingIds[] = {0, 1, 2, 3, 4, 6};

// Takes the place of every other `surface superquadric` combination: the library's generic model
// (or its few whitelisted entries) would only stop with "Surface model used without support for
// superquadric particles".
LIGGGHTS::PairStyles::IGranularPairStyle* refuse_pair(LAMMPS_NS::LAMMPS* lmp, LAMMPS_NS::PairGran*,
                                                      int64_t hash) {
  const char* part = unsupported_superquadric_part(hash);
  const std::string msg = std::string(kStyle) + ": the '" + (part ? part : "model") +
                          "' model given is not supported with surface superquadric; allowed: " +
                          kSuperquadricModelsAllowed;
  lmp->error->all(FLERR, msg.c_str());
  return nullptr;
}

}  // namespace

void register_superquadric_pair_styles() {
  static bool done = false;
  if (done) return;
  done = true;
  auto& factory = LIGGGHTS::PairStyles::Factory::instance();
  for_each_superquadric_gran_style([&factory](auto tag) {
    using Style = typename decltype(tag)::type;
    const int64_t hash = Style::HASHCODE;  // a value: the static member has no definition
    registered_hashes().insert(hash);
    private_access::erase_gran_pair_style(hash);
    factory.addStyle("gran", hash, &create_pair<Style>);
  });
  const int64_t surface = static_cast<int64_t>(LIGGGHTS::ContactModels::SURFACE_SUPERQUADRIC) << 24;
  for (int n : kNormalIds)
    for (int t : kTangentialIds)
      for (int c : kCohesionIds)
        for (int r : kRollingIds) {
          const int64_t hash = surface | n | (t << 6) | (c << 12) | (static_cast<int64_t>(r) << 18);
          if (registered_hashes().count(hash) != 0) continue;
          private_access::erase_gran_pair_style(hash);
          factory.addStyle("gran", hash, &refuse_pair);
        }
}

}  // namespace erodem::plugins
