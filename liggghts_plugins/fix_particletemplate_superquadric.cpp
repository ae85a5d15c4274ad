// fix particletemplate/superquadric (see fix_particletemplate_superquadric.h;
// docs/fix_particletemplate_superquadric.md).
#include "fix_particletemplate_superquadric.h"

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "atom.h"
#include "atom_vec_superquadric.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "particleToInsert.h"

namespace erodem::plugins {

namespace sq = erodem::superquadric;

namespace {

constexpr const char* kStyle = "fix particletemplate/superquadric";

// One superquadric to insert. The base class checks overlaps with the bounding sphere
// (radius_ins = r_bound_ins = bounding radius) and creates the atom; this class keeps the
// orientation fix insert/* draws (`orientation random|template|constant`) and gives the new atom
// its shape, orientation and everything that follows from them.
class SuperquadricToInsert : public LAMMPS_NS::ParticleToInsert {
public:
  SuperquadricToInsert(LAMMPS_NS::LAMMPS* lmp, LAMMPS_NS::FixPropertyAtom* fix_release)
      : ParticleToInsert(lmp, 1, fix_release) {}

  sq::Shape shape;
  double quat_ins[4] = {1.0, 0.0, 0.0, 0.0};  // body -> space (w, x, y, z)

  int check_near_set_x_v_omega(double* x, double* v, double* omega, double* quat,
                               LAMMPS_NS::RegionNeighborList<interpolate_no>& near) override {
    const int n = ParticleToInsert::check_near_set_x_v_omega(x, v, omega, quat, near);
    if (n > 0) keep_orientation(quat);
    return n;
  }

  int set_x_v_omega(double* x, double* v, double* omega, double* quat) override {
    const int n = ParticleToInsert::set_x_v_omega(x, v, omega, quat);
    keep_orientation(quat);
    return n;
  }

  // The stock insertion makes the atom (position, velocity, omega, type, groups, radius,
  // density, mass) and calls the other fixes' set_arrays; then the shape: bounding radius,
  // volume, area, mass and principal inertia from erodem's geometry (cached per shape by the
  // atom style), the orientation, and the angular momentum that goes with omega.
  int insert() override {
    auto* avec = dynamic_cast<AtomVecSuperquadric*>(atom->avec);
    if (avec == nullptr) {
      error->one(FLERR, (std::string(kStyle) + ": needs atom_style superquadric (this run has "
                         "atom_style " + atom->atom_style + ")").c_str());
    }
    const int first = atom->nlocal;
    const int inserted = ParticleToInsert::insert();
    for (int m = first; m < atom->nlocal; ++m) {
      for (int k = 0; k < 4; ++k) atom->quaternion[m][k] = quat_ins[k];
      atom->density[m] = density_ins;
      avec->set_shape(m, shape);
      avec->angmom_from_omega(m);
    }
    return inserted;
  }

  void scale_pti(double) override {
    error->one(FLERR, (std::string(kStyle) + ": scaling the template (relative insertion) is "
                       "not supported").c_str());
  }

private:
  void keep_orientation(const double* quat) {
    if (quat == nullptr) return;
    const double norm = std::sqrt(quat[0] * quat[0] + quat[1] * quat[1] + quat[2] * quat[2] +
                                  quat[3] * quat[3]);
    if (!(norm > 0.0)) {
      error->one(FLERR, (std::string(kStyle) + ": fix insert passed a zero orientation "
                         "quaternion").c_str());
    }
    for (int k = 0; k < 4; ++k) quat_ins[k] = quat[k] / norm;
  }
};

ValueSpec blockiness_value(const char* placeholder) {
  ValueSpec v = positive(placeholder);
  v.min = 2.0;
  v.min_open = false;
  return v;
}

// LIGGGHTS-PUBLIC keywords and value forms this template does not offer, each with the reason.
void refuse_unsupported(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg) {
  auto fail = [lmp](const std::string& what) {
    lmp->error->all(FLERR, (std::string(kStyle) + ": " + what).c_str());
  };
  for (int i = 4; i < narg; ++i) {
    const std::string word = arg[i];
    if (word == "shapex" || word == "shapey" || word == "shapez" || word == "size" ||
        word == "roundness") {
      fail("keyword '" + word + "' (LIGGGHTS-PUBLIC) is not supported; use shape constant A B C "
           "and blockiness constant N1 N2");
    }
    if (word == "region" || word == "region_variable" || word == "relative") {
      fail("keyword '" + word + "' (LIGGGHTS-PUBLIC) is not supported by erodem's superquadric "
           "template");
    }
    if ((word == "shape" || word == "blockiness" || word == "density") && i + 1 < narg &&
        std::strcmp(arg[i + 1], "constant") != 0) {
      const std::string form = arg[i + 1];
      if (form == "gaussian" || form == "uniform" || form == "lognormal") {
        fail(word + " '" + form + "' is not supported; valid: constant (" +
             (word == "density" ? "as LIGGGHTS-PUBLIC's superquadric template"
                                : "every distinct shape costs a surface-area quadrature of "
                                  "0.1-0.5 s") +
             ")");
      }
    }
  }
}

}  // namespace

const KeywordTable<ParticletemplateSuperquadricOptions>& FixParticletemplateSuperquadric::keywords() {
  using O = ParticletemplateSuperquadricOptions;
  static const KeywordTable<O> table(
      kStyle,
      {
          {{"atom_type", {integer_at_least("T", 1)}, "-", "1", "atom type of the inserted particles"},
           [](O& o, const Values& v) { o.atom_type = static_cast<int>(v[0].integer); }},
          {{"density", {literal("constant"), positive("D")}, "kg/m3", "", "particle density",
            /*required=*/true},
           [](O& o, const Values& v) { o.density = v[1].number; }},
          {{"shape", {literal("constant"), positive("A"), positive("B"), positive("C")}, "m", "",
            "half-axes along the body x, y, z axes", /*required=*/true},
           [](O& o, const Values& v) {
             o.shape.a = v[1].number;
             o.shape.b = v[2].number;
             o.shape.c = v[3].number;
           }},
          {{"blockiness", {literal("constant"), blockiness_value("N1"), blockiness_value("N2")},
            "-", "constant 2 2", "N1 along z, N2 in the x-y plane (2 2: ellipsoid)"},
           [](O& o, const Values& v) {
             o.shape.n1 = v[1].number;
             o.shape.n2 = v[2].number;
           }},
          {{"volume_limit", {positive("V")}, "m3", "1e-12",
            "smallest particle volume accepted (LIGGGHTS' guard against wrong units)"},
           [](O& o, const Values& v) { o.volume_limit = v[0].number; }},
      });
  return table;
}

// The user's keywords, checked, and the argument list the base class parses: the seed and the
// keywords it knows (atom_type, density, volume_limit), so that it sets up the random
// generators (and their restart) exactly as for particletemplate/sphere.
struct FixParticletemplateSuperquadric::Parsed {
  ParticletemplateSuperquadricOptions options;
  std::vector<std::string> words;
  std::vector<char*> argv;

  Parsed(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg) {
    if (narg < 4) {
      lmp->error->all(FLERR, (std::string(kStyle) + ": needs a seed: fix ID group "
                              "particletemplate/superquadric SEED keyword values ...").c_str());
    }
    if (!lmp->atom->superquadric_flag) {
      lmp->error->all(FLERR, (std::string(kStyle) + ": needs atom_style superquadric (this run has "
                              "atom_style " + lmp->atom->atom_style + ")").c_str());
    }
    refuse_unsupported(lmp, narg, arg);
    try {
      options = keywords().parse(narg - 4, arg + 4);
    } catch (const KeywordError& e) {
      lmp->error->all(FLERR, e.what());
    }
    words = {arg[0], arg[1], arg[2], arg[3], "atom_type", std::to_string(options.atom_type),
             "density", "constant", number(options.density), "volume_limit",
             number(options.volume_limit)};
    for (std::string& w : words) argv.push_back(w.data());
  }

  static std::string number(double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", x);
    return buf;
  }
};

FixParticletemplateSuperquadric::FixParticletemplateSuperquadric(LAMMPS_NS::LAMMPS* lmp, int narg,
                                                                 char** arg)
    : FixParticletemplateSuperquadric(lmp, Parsed(lmp, narg, arg)) {}

FixParticletemplateSuperquadric::FixParticletemplateSuperquadric(LAMMPS_NS::LAMMPS* lmp,
                                                                 Parsed&& parsed)
    : FixTemplateSphere(lmp, static_cast<int>(parsed.argv.size()), parsed.argv.data()),
      options_(parsed.options) {
  // Under coarsegraining the half-axes given are the original's; the parcel is alpha times
  // larger in every direction (blockiness and density unchanged), as particletemplate/sphere
  // scales its radius (docs/command_coarsegraining.md). Force::cg is what that command set.
  const double alpha = force->cg(options_.atom_type);
  options_.shape.a *= alpha;
  options_.shape.b *= alpha;
  options_.shape.c *= alpha;
  const sq::Shape& s = options_.shape;
  bounding_radius_ = sq::bounding_radius(s);
  volume_expect = sq::volume(s);
  mass_expect = options_.density * volume_expect;

  delete pti;  // the base made a sphere
  auto* single = new SuperquadricToInsert(lmp, nullptr);
  single->shape = s;
  pti = single;

  if (comm->me == 0) {
    char line[320];
    std::snprintf(line, sizeof line,
                  "%s %s: half-axes %g %g %g m%s, blockiness %g %g: volume %.6g m3, mass %.6g "
                  "kg, bounding radius %.6g m\n",
                  kStyle, id, s.a, s.b, s.c,
                  alpha != 1.0 ? (" (parcel: alpha " + Parsed::number(alpha) +
                                  " x the original's)").c_str() : "",
                  s.n1, s.n2, volume_expect, mass_expect, bounding_radius_);
    if (screen) std::fputs(line, screen);
    if (logfile) std::fputs(line, logfile);
  }
}

FixParticletemplateSuperquadric::~FixParticletemplateSuperquadric() {
  // The base deletes its particles only for particletemplate/sphere.
  delete pti;
  pti = nullptr;
  if (pti_list) delete_ptilist();
}

double FixParticletemplateSuperquadric::volexpect() {
  if (volume_expect < options_.volume_limit) {
    error->all(FLERR, (std::string(kStyle) + ": particle volume " +
                       Parsed::number(volume_expect) + " m3 is below volume_limit " +
                       Parsed::number(options_.volume_limit) +
                       " m3 (wrong units?); lower volume_limit if the size is meant")
                          .c_str());
  }
  return volume_expect;
}

double FixParticletemplateSuperquadric::massexpect() { return mass_expect; }
double FixParticletemplateSuperquadric::min_rad() { return bounding_radius_; }
double FixParticletemplateSuperquadric::max_rad() { return bounding_radius_; }
double FixParticletemplateSuperquadric::max_r_bound() { return bounding_radius_; }

void FixParticletemplateSuperquadric::fill(LAMMPS_NS::ParticleToInsert* p, int groupbit_of_p,
                                           int distorder_of_p) const {
  auto* sqp = static_cast<SuperquadricToInsert*>(p);
  sqp->shape = options_.shape;
  sqp->quat_ins[0] = 1.0;
  sqp->quat_ins[1] = sqp->quat_ins[2] = sqp->quat_ins[3] = 0.0;
  p->atom_type = options_.atom_type;
  p->radius_ins[0] = p->r_bound_ins = bounding_radius_;
  p->density_ins = options_.density;
  p->volume_ins = volume_expect;
  p->mass_ins = mass_expect;
  for (int k = 0; k < 3; ++k) {
    p->x_ins[0][k] = 0.0;
    p->v_ins[k] = 0.0;
    p->omega_ins[k] = 0.0;
  }
  p->groupbit = groupbit_of_p;
  if (distorder_of_p >= 0) p->distorder = distorder_of_p;
}

// A single particle (insertion styles that draw one at a time) carries no distribution order.
void FixParticletemplateSuperquadric::randomize_single() { fill(pti, groupbit, -1); }

void FixParticletemplateSuperquadric::init_ptilist(int n_random_max, const bool /*enforce_single*/,
                                                   LAMMPS_NS::FixPropertyAtom* const fix_release) {
  if (pti_list) error->one(FLERR, (std::string(kStyle) + ": particle list made twice").c_str());
  n_pti_max = n_random_max;
  pti_list = static_cast<LAMMPS_NS::ParticleToInsert**>(
      memory->smalloc(n_pti_max * sizeof(LAMMPS_NS::ParticleToInsert*), "pti_list"));
  for (int i = 0; i < n_pti_max; ++i) pti_list[i] = new SuperquadricToInsert(lmp, fix_release);
}

void FixParticletemplateSuperquadric::randomize_ptilist(int n_random, int distribution_groupbit,
                                                        int distorder) {
  for (int i = 0; i < n_random; ++i) fill(pti_list[i], groupbit | distribution_groupbit, distorder);
}

void FixParticletemplateSuperquadric::direct_set_ptlist(const int, const void* const, const int,
                                                        const int) {
  error->one(FLERR, (std::string(kStyle) + ": insertion of a precomputed packing is not "
                     "supported; use fix insert/stream or fix insert/pack").c_str());
}

unsigned int FixParticletemplateSuperquadric::generate_hash() {
  unsigned int hash = 0;
  unsigned int start = 420001u;  // any fixed start: the hash identifies the particle, not the seed
  add_hash_value(options_.atom_type, start, hash);
  for (double x : {options_.shape.a, options_.shape.b, options_.shape.c, options_.shape.n1,
                   options_.shape.n2, options_.density})
    add_hash_value(x, start, hash);
  return hash;
}

}  // namespace erodem::plugins
