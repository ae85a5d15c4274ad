// fix insert/sample (see fix_insert_sample.h; docs/fix_insert_sample.md).
#include "fix_insert_sample.h"

#include <mpi.h>

#include <climits>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include "atom.h"
#include "atom_vec.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "modify.h"
#include "update.h"

namespace erodem::plugins {

namespace {
constexpr const char* kStyle = "fix insert/sample";
constexpr const char* kColumns = "x1,x2,ua,u1,u2,wa,w1,w2,diameter";
constexpr int kRowDoubles = 9;

ValueSpec real(const char* placeholder) {
  ValueSpec v;
  v.kind = ValueKind::Real;
  v.placeholder = placeholder;
  return v;
}

std::string trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}

std::string without_spaces(const std::string& s) {
  std::string out;
  for (char c : s)
    if (c != ' ' && c != '\t' && c != '\r') out += c;
  return out;
}

double norm(const double* a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }

[[noreturn]] void fail(const std::string& what) { throw KeywordError(std::string(kStyle) + ": " + what); }
}  // namespace

std::vector<SampleRow> read_inlet_sample(const std::string& path, double face_radius) {
  std::ifstream in(path);
  if (!in) fail("file '" + path + "' cannot be opened (the state sample of a development run: "
                "docs/fix_insert_sample.md)");
  std::vector<SampleRow> rows;
  std::string line;
  bool header = false;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    if (!header) {
      if (without_spaces(t) != kColumns)
        fail("file '" + path + "' line " + std::to_string(line_no) + ": columns '" + t +
             "'; expected exactly '" + kColumns + "'");
      header = true;
      continue;
    }
    std::stringstream ss(t);
    double v[kRowDoubles];
    std::string cell;
    int n = 0;
    while (std::getline(ss, cell, ',')) {
      if (n == kRowDoubles) { ++n; break; }
      char* end = nullptr;
      const std::string c = trim(cell);
      v[n] = std::strtod(c.c_str(), &end);
      if (c.empty() || *end != '\0' || !std::isfinite(v[n]))
        fail("file '" + path + "' line " + std::to_string(line_no) + ": '" + c +
             "' is not a finite number");
      ++n;
    }
    if (n != kRowDoubles)
      fail("file '" + path + "' line " + std::to_string(line_no) + ": " +
           (n > kRowDoubles ? "more" : std::to_string(n)) + " values; expected " +
           std::to_string(kRowDoubles) + " (" + kColumns + ")");
    SampleRow r{v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8]};
    if (!(r.diameter > 0.0))
      fail("file '" + path + "' line " + std::to_string(line_no) + ": diameter " + cell +
           " must be > 0");
    if (!(r.ua > 0.0))
      fail("file '" + path + "' line " + std::to_string(line_no) + ": ua = " +
           std::to_string(r.ua) + " m/s; a particle crossing the plane moves downstream (ua > 0)");
    const double reach = std::hypot(r.x1, r.x2) + 0.5 * r.diameter;
    if (reach > face_radius * (1.0 + 1e-9))
      fail("file '" + path + "' line " + std::to_string(line_no) + ": sphere at r = " +
           std::to_string(std::hypot(r.x1, r.x2)) + " m of diameter " + std::to_string(r.diameter) +
           " m lies outside the face (radius " + std::to_string(face_radius) + " m)");
    rows.push_back(r);
  }
  if (!header) fail("file '" + path + "' has no header line '" + kColumns + "'");
  if (rows.empty()) fail("file '" + path + "' has no particle rows");
  return rows;
}

long long sample_draw(long long seed, long long k, long long n) {
  // splitmix64 (Steele, Lea & Flood 2014) of a counter: every particle's draw is independent of
  // how the run was split over ranks or restarts
  std::uint64_t z = static_cast<std::uint64_t>(seed) * 0x9E3779B97F4A7C15ULL +
                    static_cast<std::uint64_t>(k) + 0x632BE59BD9B4E019ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  z ^= z >> 31;
  return static_cast<long long>((static_cast<unsigned __int128>(z) * static_cast<std::uint64_t>(n)) >> 64);
}

const KeywordTable<InsertSampleOptions>& FixInsertSample::keywords() {
  using O = InsertSampleOptions;
  static const KeywordTable<InsertSampleOptions> table(
      kStyle,
      {
          {{"file", {path("PATH")}, "-", "", "the state sample (CSV, docs/fix_insert_sample.md)",
            /*required=*/true},
           [](O& o, const Values& v) { o.file = v[0].word; }},
          {{"massrate", {positive("M")}, "kg/s", "", "mass fed per unit time", /*required=*/true},
           [](O& o, const Values& v) { o.massrate = v[0].number; }},
          {{"seed", {integer_at_least("S", 1)}, "-", "", "seed of the draws from the sample",
            /*required=*/true},
           [](O& o, const Values& v) { o.seed = v[0].integer; }},
          {{"centre", {real("X"), real("Y"), real("Z")}, "m", "", "centre of the inlet face",
            /*required=*/true},
           [](O& o, const Values& v) { for (int i = 0; i < 3; ++i) o.centre[i] = v[i].number; }},
          {{"axis", {real("AX"), real("AY"), real("AZ")}, "-", "",
            "direction into the pipe (the sample's axial direction)", /*required=*/true},
           [](O& o, const Values& v) { for (int i = 0; i < 3; ++i) o.axis[i] = v[i].number; }},
          {{"e1", {real("EX"), real("EY"), real("EZ")}, "-", "",
            "the face's direction of the sample's x1 (normal to axis; x2 along axis x e1)",
            /*required=*/true},
           [](O& o, const Values& v) { for (int i = 0; i < 3; ++i) o.e1[i] = v[i].number; }},
          {{"radius", {positive("R")}, "m", "", "radius of the face: every sampled sphere lies inside",
            /*required=*/true},
           [](O& o, const Values& v) { o.radius = v[0].number; }},
          {{"density", {positive("RHO")}, "kg/m3", "", "particle density", /*required=*/true},
           [](O& o, const Values& v) { o.density = v[0].number; }},
          {{"type", {integer_at_least("T", 1)}, "-", "1", "atom type of the inserted particles"},
           [](O& o, const Values& v) { o.type = static_cast<int>(v[0].integer); }},
          {{"every", {integer_at_least("N", 1)}, "-", "1",
            "insert on every N-th step (the particles due since the last insertion)"},
           [](O& o, const Values& v) { o.every = static_cast<int>(v[0].integer); }},
          {{"mass", {non_negative("MTOT")}, "kg", "0", "stop feeding after this mass (0: no limit)"},
           [](O& o, const Values& v) { o.mass_limit = v[0].number; }},
      });
  return table;
}

FixInsertSample::FixInsertSample(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg)
    : LAMMPS_NS::Fix(lmp, narg, arg) {
  try {
    options_ = keywords().parse(narg - 3, arg + 3);
    const double la = norm(options_.axis), l1 = norm(options_.e1);
    if (!(la > 0.0)) fail("axis must not be zero");
    if (!(l1 > 0.0)) fail("e1 must not be zero");
    for (int i = 0; i < 3; ++i) {
      options_.axis[i] /= la;
      options_.e1[i] /= l1;
    }
    const double* a = options_.axis;
    const double* b = options_.e1;
    if (std::fabs(a[0] * b[0] + a[1] * b[1] + a[2] * b[2]) > 1e-6)
      fail("e1 must be normal to axis (axis . e1 = 0)");
    e2_[0] = a[1] * b[2] - a[2] * b[1];
    e2_[1] = a[2] * b[0] - a[0] * b[2];
    e2_[2] = a[0] * b[1] - a[1] * b[0];
    if (options_.type > atom->ntypes)
      fail("type " + std::to_string(options_.type) + " > the box's " +
           std::to_string(atom->ntypes) + " atom types");
    // read on rank 0 (its error goes to every rank), the rows broadcast
    std::string err;
    if (comm->me == 0) {
      try {
        sample_ = read_inlet_sample(options_.file, options_.radius);
      } catch (const KeywordError& e) {
        err = e.what();
      }
    }
    int len = static_cast<int>(err.size());
    MPI_Bcast(&len, 1, MPI_INT, 0, world);
    if (len > 0) {
      err.resize(len);
      MPI_Bcast(&err[0], len, MPI_CHAR, 0, world);
      throw KeywordError(err);
    }
    long long n = static_cast<long long>(sample_.size());
    MPI_Bcast(&n, 1, MPI_LONG_LONG, 0, world);
    sample_.resize(n);
    MPI_Bcast(sample_.data(), static_cast<int>(n * kRowDoubles), MPI_DOUBLE, 0, world);
  } catch (const KeywordError& e) {
    error->all(FLERR, e.what());
  }
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->density_flag)
    error->all(FLERR, (std::string(kStyle) + ": needs spheres with radius, mass, density and "
                       "spin (atom_style granular)").c_str());
  if (!atom->tag_enable) error->all(FLERR, (std::string(kStyle) + ": needs atom IDs").c_str());
  force_reneighbor = 1;  // insertion steps are reneighbouring steps (next_reneighbor)
  next_reneighbor = -1;
  restart_global = 1;
  vector_flag = 1;
  size_vector = 2;
  global_freq = 1;
  extvector = 1;
}

int FixInsertSample::setmask() { return LAMMPS_NS::FixConst::PRE_EXCHANGE; }

void FixInsertSample::init() {
  if (domain->triclinic)
    error->all(FLERR, (std::string(kStyle) + ": needs an orthogonal box").c_str());
}

double FixInsertSample::particle_mass(const SampleRow& row) const {
  return options_.density * M_PI / 6.0 * row.diameter * row.diameter * row.diameter;
}

bool FixInsertSample::feed_done() const {
  if (options_.mass_limit <= 0.0) return false;
  const long long n_rows = static_cast<long long>(sample_.size());
  const double m = particle_mass(sample_[sample_draw(options_.seed, inserted_, n_rows)]);
  return mass_inserted_ + m > options_.mass_limit * (1.0 + 1e-12);
}

void FixInsertSample::schedule_next() {
  // no more reneighbouring steps of this fix once the next particle would exceed `mass`
  if (feed_done()) {
    next_reneighbor = -1;
    return;
  }
  const long long now = update->ntimestep;
  next_reneighbor = start_step_ + ((now - start_step_) / options_.every + 1) * options_.every;
}

void FixInsertSample::setup_pre_exchange() {
  if (start_step_ < 0) start_step_ = update->ntimestep;  // the feed starts with the first run
  schedule_next();
}

void FixInsertSample::pre_exchange() {
  if (next_reneighbor != update->ntimestep) return;
  const double t = (update->ntimestep - start_step_) * update->dt;  // s since the feed started
  const long long n_rows = static_cast<long long>(sample_.size());

  // the largest tag so far: the new particles get the next ones, in their order of crossing
  int max_tag_local = 0;
  for (int i = 0; i < atom->nlocal; ++i)
    if (atom->tag[i] > max_tag_local) max_tag_local = atom->tag[i];
  int max_tag = 0;
  MPI_Allreduce(&max_tag_local, &max_tag, 1, MPI_INT, MPI_MAX, world);

  bool prepared = false;
  int batch = 0;
  for (;;) {
    const SampleRow& r = sample_[sample_draw(options_.seed, inserted_, n_rows)];
    const double m = particle_mass(r);
    if (options_.mass_limit > 0.0 && mass_inserted_ + m > options_.mass_limit * (1.0 + 1e-12))
      break;
    const double t_cross = (mass_inserted_ + 0.5 * m) / options_.massrate;
    if (t_cross > t) break;
    const double lag = t - t_cross;  // free flight since the face
    const double* a = options_.axis;
    const double* b = options_.e1;
    double x[3], v[3], w[3];
    for (int i = 0; i < 3; ++i) {
      x[i] = options_.centre[i] + a[i] * r.ua * lag + b[i] * (r.x1 + r.u1 * lag) +
             e2_[i] * (r.x2 + r.u2 * lag);
      v[i] = a[i] * r.ua + b[i] * r.u1 + e2_[i] * r.u2;
      w[i] = a[i] * r.wa + b[i] * r.w1 + e2_[i] * r.w2;
    }
    for (int d = 0; d < 3; ++d)
      if (!domain->periodicity[d] && (x[d] < domain->boxlo[d] || x[d] >= domain->boxhi[d]))
        error->all(FLERR, (std::string(kStyle) + ": particle " + std::to_string(inserted_) +
                           " at the face lies outside the box (check centre, axis, radius)")
                              .c_str());
    LAMMPS_NS::tagint image = (static_cast<LAMMPS_NS::tagint>(IMGMAX) << IMG2BITS) |
                              (static_cast<LAMMPS_NS::tagint>(IMGMAX) << IMGBITS) | IMGMAX;  // no wrap yet
    domain->remap(x, image);
    bool mine = true;
    for (int d = 0; d < 3; ++d)
      if (x[d] < domain->sublo[d] || x[d] >= domain->subhi[d]) mine = false;
    if (max_tag + batch + 1 >= INT_MAX)
      error->all(FLERR, (std::string(kStyle) + ": atom IDs exhausted").c_str());
    if (mine) {
      if (!prepared) {
        for (int j = 0; j < modify->nfix; ++j)
          if (modify->fix[j]->create_attribute) modify->fix[j]->pre_set_arrays();
        prepared = true;
      }
      atom->avec->create_atom(options_.type, x);
      const int i = atom->nlocal - 1;
      atom->tag[i] = max_tag + batch + 1;
      atom->mask[i] = 1 | groupbit;
      atom->image[i] = image;
      atom->radius[i] = 0.5 * r.diameter;
      atom->density[i] = options_.density;
      atom->rmass[i] = m;
      for (int d = 0; d < 3; ++d) {
        atom->v[i][d] = v[d];
        atom->omega[i][d] = w[d];
      }
      for (int j = 0; j < modify->nfix; ++j)
        if (modify->fix[j]->create_attribute) modify->fix[j]->set_arrays(i);
    }
    ++batch;
    ++inserted_;
    mass_inserted_ += m;
  }
  schedule_next();
  if (batch == 0) return;
  atom->natoms += batch;
  if (atom->map_style) {
    atom->nghost = 0;
    atom->map_init();
    atom->map_set();
  }
}

double FixInsertSample::compute_vector(int i) {
  return i == 0 ? static_cast<double>(inserted_) : mass_inserted_;
}

void FixInsertSample::write_restart(FILE* fp) {
  if (comm->me != 0) return;
  const double state[3] = {static_cast<double>(start_step_), static_cast<double>(inserted_),
                           mass_inserted_};
  const int size = sizeof(state);
  std::fwrite(&size, sizeof(int), 1, fp);
  std::fwrite(state, sizeof(double), 3, fp);
}

void FixInsertSample::restart(char* buf) {
  double state[3];
  std::memcpy(state, buf, sizeof(state));
  start_step_ = static_cast<long long>(state[0]);
  inserted_ = static_cast<long long>(state[1]);
  mass_inserted_ = state[2];
}

}  // namespace erodem::plugins
