// set with superquadric keywords (see command_set.h; docs/atom_style_superquadric.md).
#include "command_set.h"

#include <mpi.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "atom.h"
#include "atom_vec_superquadric.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "region.h"
#include "set.h"

namespace erodem::plugins {

namespace {

namespace sq = erodem::superquadric;

// The keywords this command owns for superquadrics: name and number of values.
struct Keyword {
  const char* name;
  int nvalues;
};
constexpr Keyword kSuperquadricKeywords[] = {
    {"shape", 3},  {"blockiness", 2}, {"quat", 4},   {"quat/direct", 4}, {"density", 1},
    {"omegax", 1}, {"omegay", 1},     {"omegaz", 1}, {"angmom", 3},
};
// Stock keywords that would contradict the shape of a superquadric.
constexpr const char* kRefusedForSuperquadric[] = {"diameter", "mass", "quat/random", "volume",
                                                   "aspect_ratio"};

const Keyword* find_keyword(const char* name) {
  for (const Keyword& k : kSuperquadricKeywords)
    if (std::strcmp(k.name, name) == 0) return &k;
  return nullptr;
}

struct Setting {
  const Keyword* keyword;
  double value[4];
};

}  // namespace

void CommandSet::command(int narg, char** arg) {
  auto fail = [this](const std::string& what) { error->all(FLERR, ("set: " + what).c_str()); };
  const bool superquadric = atom->superquadric_flag != 0;
  const std::string style = atom->atom_style != nullptr ? atom->atom_style : "(none)";

  // Split the keywords into ours and the stock Set's, each in its order.
  std::vector<char*> stock(arg, arg + std::min(narg, 2));
  std::vector<Setting> settings;
  for (int iarg = 2; iarg < narg; ++iarg) {
    const char* name = arg[iarg];
    const Keyword* keyword = find_keyword(name);
    if (!superquadric) {
      const bool has_shape = atom->ellipsoid_flag != 0;
      const bool has_quat = atom->ellipsoid_flag || atom->tri_flag || atom->body_flag;
      if (std::strcmp(name, "blockiness") == 0 || (std::strcmp(name, "shape") == 0 && !has_shape) ||
          (std::strncmp(name, "quat", 4) == 0 && !has_quat)) {
        fail(std::string("keyword '") + name + "' needs atom_style superquadric (this run has "
             "atom_style " + style + ")");
      }
      stock.push_back(arg[iarg]);
      continue;
    }
    for (const char* refused : kRefusedForSuperquadric) {
      if (std::strcmp(name, refused) == 0)
        fail(std::string("keyword '") + name + "' is not available with atom_style superquadric: "
             "size and mass follow from shape, blockiness and density");
    }
    if (keyword == nullptr) {
      stock.push_back(arg[iarg]);
      continue;
    }
    if (iarg + keyword->nvalues >= narg)
      fail(std::string("keyword '") + name + "' needs " + std::to_string(keyword->nvalues) +
           " values");
    Setting s{keyword, {0, 0, 0, 0}};
    for (int k = 0; k < keyword->nvalues; ++k) {
      const char* text = arg[iarg + 1 + k];
      char* end = nullptr;
      errno = 0;
      s.value[k] = std::strtod(text, &end);
      if (end == text || *end != '\0' || errno == ERANGE || !std::isfinite(s.value[k]))
        fail(std::string(name) + " value '" + text + "' is not a number (variables are not "
             "supported for superquadric keywords)");
    }
    const std::string given = std::string(name) + " '" + arg[iarg + 1] + "'";
    if (std::strcmp(name, "shape") == 0) {
      for (int k = 0; k < 3; ++k)
        if (!(s.value[k] > 0))
          fail(std::string("shape '") + arg[iarg + 1 + k] + "' invalid; half-axes A B C must be "
               "> 0 [m]");
    } else if (std::strcmp(name, "blockiness") == 0) {
      for (int k = 0; k < 2; ++k)
        if (!(s.value[k] >= 2))
          fail(std::string("blockiness '") + arg[iarg + 1 + k] + "' invalid; N1 N2 must be >= 2 "
               "(convex and smooth)");
    } else if (std::strcmp(name, "density") == 0) {
      if (!(s.value[0] > 0)) fail(given + " invalid; must be > 0 [kg/m3]");
    } else if (std::strncmp(name, "quat", 4) == 0) {
      const bool axis_angle = std::strcmp(name, "quat") == 0;  // X Y Z ANGLE, else W X Y Z
      const double n2 = s.value[0] * s.value[0] + s.value[1] * s.value[1] +
                        s.value[2] * s.value[2] + (axis_angle ? 0.0 : s.value[3] * s.value[3]);
      if (!(n2 > 0))
        fail(std::string(name) + (axis_angle ? ": the axis X Y Z" : ": the quaternion") +
             " must not be zero");
    }
    settings.push_back(s);
    iarg += keyword->nvalues;
  }

  if (stock.size() > 2 || settings.empty()) {
    LAMMPS_NS::Set stock_set(lmp);
    stock_set.command(static_cast<int>(stock.size()), stock.data());
  }
  if (settings.empty()) return;

  // Selection (the stock Set's styles except mol: superquadrics have no molecules).
  if (narg < 2) fail("expected: set atom|type|group|region ID keyword values ...");
  if (domain->box_exist == 0) fail("command before simulation box is defined");
  const std::string select = arg[0];
  std::vector<char> selected(atom->nlocal, 0);
  if (select == "atom" || select == "type") {
    int lo = 0, hi = 0;
    force->bounds(arg[1], select == "atom" ? INT_MAX : atom->ntypes, lo, hi);
    for (int i = 0; i < atom->nlocal; ++i) {
      const int value = select == "atom" ? static_cast<int>(atom->tag[i]) : atom->type[i];
      selected[i] = value >= lo && value <= hi;
    }
  } else if (select == "group") {
    const int igroup = group->find(arg[1]);
    if (igroup == -1) fail(std::string("group '") + arg[1] + "' does not exist");
    const int bit = group->bitmask[igroup];
    for (int i = 0; i < atom->nlocal; ++i) selected[i] = (atom->mask[i] & bit) != 0;
  } else if (select == "region") {
    const int iregion = domain->find_region(arg[1]);
    if (iregion == -1) fail(std::string("region '") + arg[1] + "' does not exist");
    LAMMPS_NS::Region* region = domain->regions[iregion];
    region->prematch();
    for (int i = 0; i < atom->nlocal; ++i) selected[i] = region->match(atom->x[i]) != 0;
  } else {
    fail("selection '" + select + "' unknown with superquadric keywords; valid: atom, type, group, "
         "region");
  }

  auto* avec = dynamic_cast<AtomVecSuperquadric*>(atom->avec);
  if (avec == nullptr) fail("atom_style superquadric expected (this run has " + style + ")");

  int count = 0;
  for (int i = 0; i < atom->nlocal; ++i) {
    if (!selected[i]) continue;
    ++count;
    sq::Shape shape = avec->shape_of(i);
    double density = atom->density[i];
    bool omega_last = false;  // which of omega and angmom the settings give last
    for (const Setting& s : settings) {
      const std::string name = s.keyword->name;
      const double* v = s.value;
      if (name == "shape") {
        shape.a = v[0], shape.b = v[1], shape.c = v[2];
      } else if (name == "blockiness") {
        shape.n1 = v[0], shape.n2 = v[1];
      } else if (name == "quat") {  // axis X Y Z, angle in degrees
        const Eigen::Vector3d axis = Eigen::Vector3d(v[0], v[1], v[2]).normalized();
        const Eigen::Quaterniond q(Eigen::AngleAxisd(v[3] * M_PI / 180.0, axis));
        double* out = atom->quaternion[i];
        out[0] = q.w(), out[1] = q.x(), out[2] = q.y(), out[3] = q.z();
      } else if (name == "quat/direct") {
        const double norm = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2] + v[3] * v[3]);
        for (int k = 0; k < 4; ++k) atom->quaternion[i][k] = v[k] / norm;
      } else if (name == "density") {
        density = v[0];
      } else if (name == "omegax" || name == "omegay" || name == "omegaz") {
        atom->omega[i][name[5] - 'x'] = v[0];
        omega_last = true;
      } else if (name == "angmom") {
        for (int k = 0; k < 3; ++k) atom->angmom[i][k] = v[k];
        omega_last = false;
      }
    }
    const std::string problem = sq::shape_error(shape);
    if (!problem.empty()) error->one(FLERR, ("set: atom " + std::to_string(atom->tag[i]) + ": " +
                                             problem).c_str());
    atom->density[i] = density;
    avec->set_shape(i, shape);  // volume, radius, area, mass, inertia
    if (omega_last) {
      avec->angmom_from_omega(i);
    } else {
      avec->omega_from_angmom(i);
    }
  }

  int total = 0;
  MPI_Allreduce(&count, &total, 1, MPI_INT, MPI_SUM, world);
  if (comm->me == 0) {
    for (FILE* out : {screen, logfile}) {
      if (out == nullptr) continue;
      for (const Setting& s : settings)
        std::fprintf(out, "  %d settings made for %s (superquadric)\n", total, s.keyword->name);
    }
  }
}

}  // namespace erodem::plugins
