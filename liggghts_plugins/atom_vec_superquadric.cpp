// atom_style superquadric (see atom_vec_superquadric.h; docs/atom_style_superquadric.md).
//
// Which values travel where (LIGGGHTS' AtomVec contract):
//   forward comm     x, quaternion                 (ghosts move and turn every step)
//   forward comm vel x, v, omega, quaternion       (`communicate ... vel yes`)
//   reverse comm     f, torque
//   border           x, tag, type, mask, body      (body = radius, rmass, density, shape,
//   border vel       ... + v, omega                  blockiness, inertia, volume, area, quaternion)
//   exchange/restart x, tag, type, mask, image, v, omega, angmom, body, then the fixes' per-atom data
// The body values are listed once (kBody) and every pack/unpack walks that list, so a value added
// there travels everywhere consistently.
#include "atom_vec_superquadric.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>

#include <Eigen/Geometry>

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix.h"
#include "memory.h"
#include "modify.h"
#include "superquadric_pair.h"

namespace erodem::plugins {

using LAMMPS_NS::Atom;
namespace sq = erodem::superquadric;

namespace {

// A per-atom double value of class Atom: a scalar array (width 1) or a [nmax][width] array.
struct Field {
  double* Atom::*scalar;
  double** Atom::*array;
  int width;
};

constexpr Field kBody[] = {
    {&Atom::radius, nullptr, 1},     {&Atom::rmass, nullptr, 1},      {&Atom::density, nullptr, 1},
    {nullptr, &Atom::shape, 3},      {nullptr, &Atom::blockiness, 2}, {nullptr, &Atom::inertia, 3},
    {&Atom::volume, nullptr, 1},     {&Atom::area, nullptr, 1},       {nullptr, &Atom::quaternion, 4},
};
constexpr Field kMotion[] = {{nullptr, &Atom::v, 3}, {nullptr, &Atom::omega, 3}};
constexpr Field kOwnedMotion[] = {
    {nullptr, &Atom::v, 3}, {nullptr, &Atom::omega, 3}, {nullptr, &Atom::angmom, 3}};

template <std::size_t N>
constexpr int width_of(const Field (&fields)[N]) {
  int w = 0;
  for (const Field& f : fields) w += f.width;
  return w;
}
constexpr int kBodyWidth = width_of(kBody);                 // 17
constexpr int kMotionWidth = width_of(kMotion);             // 6
constexpr int kOwnedMotionWidth = width_of(kOwnedMotion);   // 9
constexpr int kIdWidth = 3;                                 // tag, type, mask
constexpr int kExchangeWidth = 1 + 3 + kIdWidth + 1 + kOwnedMotionWidth + kBodyWidth;  // count .. body

template <std::size_t N>
int pack(const Atom& atom, const Field (&fields)[N], int j, double* buf) {
  int m = 0;
  for (const Field& f : fields) {
    if (f.scalar != nullptr) {
      buf[m++] = (atom.*f.scalar)[j];
    } else {
      for (int k = 0; k < f.width; ++k) buf[m++] = (atom.*f.array)[j][k];
    }
  }
  return m;
}

template <std::size_t N>
int unpack(Atom& atom, const Field (&fields)[N], int i, const double* buf) {
  int m = 0;
  for (const Field& f : fields) {
    if (f.scalar != nullptr) {
      (atom.*f.scalar)[i] = buf[m++];
    } else {
      for (int k = 0; k < f.width; ++k) (atom.*f.array)[i][k] = buf[m++];
    }
  }
  return m;
}

template <std::size_t N>
void copy_fields(Atom& atom, const Field (&fields)[N], int i, int j) {
  for (const Field& f : fields) {
    if (f.scalar != nullptr) {
      (atom.*f.scalar)[j] = (atom.*f.scalar)[i];
    } else {
      for (int k = 0; k < f.width; ++k) (atom.*f.array)[j][k] = (atom.*f.array)[i][k];
    }
  }
}

// Integers travel in double buffers bit for bit (LAMMPS' ubuf idiom).
double int_to_buf(std::int64_t value) {
  double d;
  static_assert(sizeof(d) == sizeof(value), "ubuf needs 64-bit doubles");
  std::memcpy(&d, &value, sizeof d);
  return d;
}
std::int64_t buf_to_int(double d) {
  std::int64_t value;
  std::memcpy(&value, &d, sizeof value);
  return value;
}

// What follows from a shape: per process, computed once per distinct shape (the surface area is a
// quadrature of 0.1-0.5 s; a run has few distinct shapes and many particles).
struct Derived {
  double volume, area, bounding_radius;
  sq::Vec3 inertia_per_density;
};
const Derived& derived(const sq::Shape& s) {
  static std::map<std::array<double, 5>, Derived> cache;
  const std::array<double, 5> key{s.a, s.b, s.c, s.n1, s.n2};
  auto it = cache.find(key);
  if (it == cache.end()) {
    it = cache.emplace(key, Derived{sq::volume(s), sq::surface_area(s), sq::bounding_radius(s),
                                    sq::inertia_per_density(s)})
             .first;
  }
  return it->second;
}

Eigen::Matrix3d rotation(const double* q) {  // body -> space; q = (w, x, y, z), unit
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
}

constexpr int kGrowDelta = 10000;

}  // namespace

AtomVecSuperquadric::AtomVecSuperquadric(LAMMPS_NS::LAMMPS* lmp) : AtomVec(lmp) {
  molecular = 0;
  comm_x_only = 0;  // ghosts need their orientation too
  comm_f_only = 0;  // and send back torque
  size_forward = 3 + 4;
  size_reverse = 6;
  size_border = 3 + kIdWidth + kBodyWidth;
  size_velocity = kMotionWidth;
  size_data_atom = 11;  // id type density a b c n1 n2 x y z
  size_data_vel = 7;    // id vx vy vz omegax omegay omegaz
  xcol_data = 9;

  atom->superquadric_flag = 1;
  atom->radius_flag = atom->rmass_flag = atom->density_flag = 1;
  atom->omega_flag = atom->torque_flag = atom->angmom_flag = 1;
}

void AtomVecSuperquadric::init() {
  AtomVec::init();
  if (domain->dimension != 3) error->all(FLERR, "atom_style superquadric: needs dimension 3");
  check_pair_gran_surface(lmp);  // the stock pair would see bounding spheres
}

sq::Shape AtomVecSuperquadric::shape_of(int i) const {
  sq::Shape s;
  s.a = atom->shape[i][0];
  s.b = atom->shape[i][1];
  s.c = atom->shape[i][2];
  s.n1 = atom->blockiness[i][0];
  s.n2 = atom->blockiness[i][1];
  return s;
}

void AtomVecSuperquadric::set_shape(int i, const sq::Shape& s) {
  atom->shape[i][0] = s.a;
  atom->shape[i][1] = s.b;
  atom->shape[i][2] = s.c;
  atom->blockiness[i][0] = s.n1;
  atom->blockiness[i][1] = s.n2;
  const Derived& d = derived(s);
  atom->radius[i] = d.bounding_radius;
  atom->volume[i] = d.volume;
  atom->area[i] = d.area;
  set_density(i, atom->density[i]);
}

void AtomVecSuperquadric::set_density(int i, double density) {
  atom->density[i] = density;
  atom->rmass[i] = density * atom->volume[i];
  const sq::Vec3 per_density = derived(shape_of(i)).inertia_per_density;
  for (int k = 0; k < 3; ++k) atom->inertia[i][k] = density * per_density[k];
}

void AtomVecSuperquadric::omega_from_angmom(int i) {
  const Eigen::Matrix3d r = rotation(atom->quaternion[i]);
  const Eigen::Vector3d l_body = r.transpose() * Eigen::Vector3d(atom->angmom[i]);
  const Eigen::Vector3d w = r * l_body.cwiseQuotient(Eigen::Vector3d(atom->inertia[i]));
  for (int k = 0; k < 3; ++k) atom->omega[i][k] = w[k];
}

void AtomVecSuperquadric::angmom_from_omega(int i) {
  const Eigen::Matrix3d r = rotation(atom->quaternion[i]);
  const Eigen::Vector3d w_body = r.transpose() * Eigen::Vector3d(atom->omega[i]);
  const Eigen::Vector3d l = r * w_body.cwiseProduct(Eigen::Vector3d(atom->inertia[i]));
  for (int k = 0; k < 3; ++k) atom->angmom[i][k] = l[k];
}

// --- storage ---------------------------------------------------------------------------------------

void AtomVecSuperquadric::grow(int n) {
  nmax = (n == 0) ? nmax + kGrowDelta : n;
  atom->nmax = nmax;
  if (nmax < 0 || nmax > MAXSMALLINT) error->one(FLERR, "Per-processor system is too big");
  memory->grow(atom->tag, nmax, "atom:tag");
  memory->grow(atom->type, nmax, "atom:type");
  memory->grow(atom->mask, nmax, "atom:mask");
  memory->grow(atom->image, nmax, "atom:image");
  memory->grow(atom->x, nmax, 3, "atom:x");
  memory->grow(atom->v, nmax, 3, "atom:v");
  memory->grow(atom->f, nmax * comm->nthreads, 3, "atom:f");
  memory->grow(atom->torque, nmax * comm->nthreads, 3, "atom:torque");
  memory->grow(atom->omega, nmax, 3, "atom:omega");
  memory->grow(atom->angmom, nmax, 3, "atom:angmom");
  for (const Field& f : kBody) {
    if (f.scalar != nullptr) {
      memory->grow(atom->*f.scalar, nmax, "atom:superquadric");
    } else {
      memory->grow(atom->*f.array, nmax, f.width, "atom:superquadric");
    }
  }
  for (int iextra = 0; iextra < atom->nextra_grow; ++iextra)
    modify->fix[atom->extra_grow[iextra]]->grow_arrays(nmax);
}

// The arrays live in Atom only (no local copies), so there is nothing to reset.
void AtomVecSuperquadric::grow_reset() {}

void AtomVecSuperquadric::copy(int i, int j, int delflag) {
  atom->tag[j] = atom->tag[i];
  atom->type[j] = atom->type[i];
  atom->mask[j] = atom->mask[i];
  atom->image[j] = atom->image[i];
  for (int k = 0; k < 3; ++k) atom->x[j][k] = atom->x[i][k];
  copy_fields(*atom, kOwnedMotion, i, j);
  copy_fields(*atom, kBody, i, j);
  for (int iextra = 0; iextra < atom->nextra_grow; ++iextra)
    modify->fix[atom->extra_grow[iextra]]->copy_arrays(i, j, delflag);
}

// --- forward and reverse communication --------------------------------------------------------------

void AtomVecSuperquadric::shift_of(int pbc_flag, const int* pbc, bool border, double shift[3]) const {
  shift[0] = shift[1] = shift[2] = 0.0;
  if (pbc_flag == 0) return;
  if (domain->triclinic == 0) {
    shift[0] = pbc[0] * domain->xprd;
    shift[1] = pbc[1] * domain->yprd;
    shift[2] = pbc[2] * domain->zprd;
  } else if (border) {  // borders of triclinic boxes are exchanged in lamda coordinates
    shift[0] = pbc[0];
    shift[1] = pbc[1];
    shift[2] = pbc[2];
  } else {
    shift[0] = pbc[0] * domain->xprd + pbc[5] * domain->xy + pbc[4] * domain->xz;
    shift[1] = pbc[1] * domain->yprd + pbc[3] * domain->yz;
    shift[2] = pbc[2] * domain->zprd;
  }
}

int AtomVecSuperquadric::pack_comm(int n, int* list, double* buf, int pbc_flag, int* pbc) {
  double shift[3];
  shift_of(pbc_flag, pbc, false, shift);
  int m = 0;
  for (int ii = 0; ii < n; ++ii) {
    const int j = list[ii];
    for (int k = 0; k < 3; ++k) buf[m++] = atom->x[j][k] + shift[k];
    for (int k = 0; k < 4; ++k) buf[m++] = atom->quaternion[j][k];
  }
  return m;
}

int AtomVecSuperquadric::pack_comm_vel(int n, int* list, double* buf, int pbc_flag, int* pbc) {
  double shift[3];
  shift_of(pbc_flag, pbc, false, shift);
  // fix deform with remap v: ghosts across a deforming periodic boundary see the box velocity.
  double dv[3] = {0.0, 0.0, 0.0};
  if (pbc_flag != 0 && deform_vremap) {
    dv[0] = pbc[0] * h_rate[0] + pbc[5] * h_rate[5] + pbc[4] * h_rate[4];
    dv[1] = pbc[1] * h_rate[1] + pbc[3] * h_rate[3];
    dv[2] = pbc[2] * h_rate[2];
  }
  int m = 0;
  for (int ii = 0; ii < n; ++ii) {
    const int j = list[ii];
    const bool remap = (atom->mask[j] & deform_groupbit) != 0;
    for (int k = 0; k < 3; ++k) buf[m++] = atom->x[j][k] + shift[k];
    for (int k = 0; k < 3; ++k) buf[m++] = atom->v[j][k] + (remap ? dv[k] : 0.0);
    for (int k = 0; k < 3; ++k) buf[m++] = atom->omega[j][k];
    for (int k = 0; k < 4; ++k) buf[m++] = atom->quaternion[j][k];
  }
  return m;
}

void AtomVecSuperquadric::unpack_comm(int n, int first, double* buf) {
  int m = 0;
  for (int i = first; i < first + n; ++i) {
    for (int k = 0; k < 3; ++k) atom->x[i][k] = buf[m++];
    for (int k = 0; k < 4; ++k) atom->quaternion[i][k] = buf[m++];
  }
}

void AtomVecSuperquadric::unpack_comm_vel(int n, int first, double* buf) {
  int m = 0;
  for (int i = first; i < first + n; ++i) {
    for (int k = 0; k < 3; ++k) atom->x[i][k] = buf[m++];
    for (int k = 0; k < 3; ++k) atom->v[i][k] = buf[m++];
    for (int k = 0; k < 3; ++k) atom->omega[i][k] = buf[m++];
    for (int k = 0; k < 4; ++k) atom->quaternion[i][k] = buf[m++];
  }
}

int AtomVecSuperquadric::pack_reverse(int n, int first, double* buf) {
  int m = 0;
  for (int i = first; i < first + n; ++i) {
    for (int k = 0; k < 3; ++k) buf[m++] = atom->f[i][k];
    for (int k = 0; k < 3; ++k) buf[m++] = atom->torque[i][k];
  }
  return m;
}

void AtomVecSuperquadric::unpack_reverse(int n, int* list, double* buf) {
  int m = 0;
  for (int ii = 0; ii < n; ++ii) {
    const int j = list[ii];
    for (int k = 0; k < 3; ++k) atom->f[j][k] += buf[m++];
    for (int k = 0; k < 3; ++k) atom->torque[j][k] += buf[m++];
  }
}

// --- borders (ghost atoms) ----------------------------------------------------------------------------

int AtomVecSuperquadric::pack_ghosts(int n, int* list, double* buf, int pbc_flag, int* pbc,
                                     bool with_motion) {
  double shift[3];
  shift_of(pbc_flag, pbc, true, shift);
  int m = 0;
  for (int ii = 0; ii < n; ++ii) {
    const int j = list[ii];
    for (int k = 0; k < 3; ++k) buf[m++] = atom->x[j][k] + shift[k];
    buf[m++] = int_to_buf(atom->tag[j]);
    buf[m++] = int_to_buf(atom->type[j]);
    buf[m++] = int_to_buf(atom->mask[j]);
    m += pack(*atom, kBody, j, &buf[m]);
    if (with_motion) m += pack(*atom, kMotion, j, &buf[m]);
  }
  for (int iextra = 0; iextra < atom->nextra_border; ++iextra)
    m += modify->fix[atom->extra_border[iextra]]->pack_border(n, list, &buf[m]);
  return m;
}

void AtomVecSuperquadric::unpack_ghosts(int n, int first, double* buf, bool with_motion) {
  int m = 0;
  for (int i = first; i < first + n; ++i) {
    if (i == nmax) grow(0);
    for (int k = 0; k < 3; ++k) atom->x[i][k] = buf[m++];
    atom->tag[i] = static_cast<int>(buf_to_int(buf[m++]));
    atom->type[i] = static_cast<int>(buf_to_int(buf[m++]));
    atom->mask[i] = static_cast<int>(buf_to_int(buf[m++]));
    m += unpack(*atom, kBody, i, &buf[m]);
    if (with_motion) m += unpack(*atom, kMotion, i, &buf[m]);
  }
  for (int iextra = 0; iextra < atom->nextra_border; ++iextra)
    m += modify->fix[atom->extra_border[iextra]]->unpack_border(n, first, &buf[m]);
}

int AtomVecSuperquadric::pack_border(int n, int* list, double* buf, int pbc_flag, int* pbc) {
  return pack_ghosts(n, list, buf, pbc_flag, pbc, false);
}

int AtomVecSuperquadric::pack_border_vel(int n, int* list, double* buf, int pbc_flag, int* pbc) {
  return pack_ghosts(n, list, buf, pbc_flag, pbc, true);
}

void AtomVecSuperquadric::unpack_border(int n, int first, double* buf) {
  unpack_ghosts(n, first, buf, false);
}

void AtomVecSuperquadric::unpack_border_vel(int n, int first, double* buf) {
  unpack_ghosts(n, first, buf, true);
}

// --- migration and restart files: everything an owned atom has ---------------------------------------

namespace {

int pack_owned(const Atom& atom, int i, double* buf) {
  int m = 1;  // buf[0] = number of values, set by the caller
  for (int k = 0; k < 3; ++k) buf[m++] = atom.x[i][k];
  buf[m++] = int_to_buf(atom.tag[i]);
  buf[m++] = int_to_buf(atom.type[i]);
  buf[m++] = int_to_buf(atom.mask[i]);
  buf[m++] = int_to_buf(atom.image[i]);
  m += pack(atom, kOwnedMotion, i, &buf[m]);
  m += pack(atom, kBody, i, &buf[m]);
  return m;
}

int unpack_owned(Atom& atom, int i, const double* buf) {
  int m = 1;
  for (int k = 0; k < 3; ++k) atom.x[i][k] = buf[m++];
  atom.tag[i] = static_cast<int>(buf_to_int(buf[m++]));
  atom.type[i] = static_cast<int>(buf_to_int(buf[m++]));
  atom.mask[i] = static_cast<int>(buf_to_int(buf[m++]));
  atom.image[i] = static_cast<LAMMPS_NS::tagint>(buf_to_int(buf[m++]));
  m += unpack(atom, kOwnedMotion, i, &buf[m]);
  m += unpack(atom, kBody, i, &buf[m]);
  return m;
}

}  // namespace

int AtomVecSuperquadric::pack_exchange(int i, double* buf) {
  int m = pack_owned(*atom, i, buf);
  for (int iextra = 0; iextra < atom->nextra_grow; ++iextra)
    m += modify->fix[atom->extra_grow[iextra]]->pack_exchange(i, &buf[m]);
  buf[0] = m;
  return m;
}

int AtomVecSuperquadric::unpack_exchange(double* buf) {
  const int nlocal = atom->nlocal;
  if (nlocal == nmax) grow(0);
  int m = unpack_owned(*atom, nlocal, buf);
  for (int iextra = 0; iextra < atom->nextra_grow; ++iextra)
    m += modify->fix[atom->extra_grow[iextra]]->unpack_exchange(nlocal, &buf[m]);
  atom->nlocal++;
  return m;
}

int AtomVecSuperquadric::size_restart() {
  const int nlocal = atom->nlocal;
  int n = kExchangeWidth * nlocal;
  for (int iextra = 0; iextra < atom->nextra_restart; ++iextra)
    for (int i = 0; i < nlocal; ++i) n += modify->fix[atom->extra_restart[iextra]]->size_restart(i);
  return n;
}

int AtomVecSuperquadric::pack_restart(int i, double* buf) {
  int m = pack_owned(*atom, i, buf);
  for (int iextra = 0; iextra < atom->nextra_restart; ++iextra)
    m += modify->fix[atom->extra_restart[iextra]]->pack_restart(i, &buf[m]);
  buf[0] = m;
  return m;
}

int AtomVecSuperquadric::unpack_restart(double* buf) {
  const int nlocal = atom->nlocal;
  if (nlocal == nmax) {
    grow(0);
    if (atom->nextra_store) memory->grow(atom->extra, nmax, atom->nextra_store, "atom:extra");
  }
  int m = unpack_owned(*atom, nlocal, buf);
  // The fixes' values stay in atom->extra until the fixes are defined again (LIGGGHTS' rule).
  if (atom->nextra_store) {
    const int size = static_cast<int>(buf[0]) - m;
    for (int k = 0; k < size; ++k) atom->extra[nlocal][k] = buf[m++];
  }
  atom->nlocal++;
  return m;
}

// --- new atoms: create_atoms and data files ------------------------------------------------------------

namespace {

// A new atom is the sphere style's default (diameter 1, density 1) until `set` gives it a shape.
void reset_new_atom(Atom& atom, int i) {
  for (int k = 0; k < 3; ++k) atom.v[i][k] = atom.omega[i][k] = atom.angmom[i][k] = 0.0;
  for (int k = 0; k < 3; ++k) atom.torque[i][k] = atom.f[i][k] = 0.0;
  atom.quaternion[i][0] = 1.0;
  atom.quaternion[i][1] = atom.quaternion[i][2] = atom.quaternion[i][3] = 0.0;
  atom.density[i] = 1.0;
}

double data_number(LAMMPS_NS::Error* error, const char* text, const char* what) {
  char* end = nullptr;
  const double value = std::strtod(text, &end);
  if (end == text || *end != '\0' || !std::isfinite(value)) {
    error->one(FLERR, (std::string("atom_style superquadric: Atoms line: ") + what + " '" + text +
                       "' is not a number")
                          .c_str());
  }
  return value;
}

}  // namespace

void AtomVecSuperquadric::create_atom(int itype, double* coord) {
  const int i = atom->nlocal;
  if (i == nmax) grow(0);
  atom->tag[i] = 0;
  atom->type[i] = itype;
  for (int k = 0; k < 3; ++k) atom->x[i][k] = coord[k];
  atom->mask[i] = 1;
  atom->image[i] = (static_cast<LAMMPS_NS::tagint>(IMGMAX) << IMG2BITS) |
                   (static_cast<LAMMPS_NS::tagint>(IMGMAX) << IMGBITS) | IMGMAX;
  reset_new_atom(*atom, i);
  sq::Shape sphere;
  sphere.a = sphere.b = sphere.c = 0.5;
  set_shape(i, sphere);
  atom->nlocal++;
}

// Atoms line: atom-ID atom-type density a b c n1 n2 x y z (upstream LIGGGHTS' order).
void AtomVecSuperquadric::data_atom(double* coord, LAMMPS_NS::tagint imageflags, char** values) {
  const int i = atom->nlocal;
  if (i == nmax) grow(0);
  atom->tag[i] = std::atoi(values[0]);
  atom->type[i] = std::atoi(values[1]);
  if (atom->tag[i] <= 0) error->one(FLERR, "Invalid atom ID in Atoms section of data file");
  if (atom->type[i] <= 0 || atom->type[i] > atom->ntypes)
    error->one(FLERR, "Invalid atom type in Atoms section of data file");
  for (int k = 0; k < 3; ++k) atom->x[i][k] = coord[k];
  atom->image[i] = imageflags;
  atom->mask[i] = 1;
  reset_new_atom(*atom, i);
  const double density = data_number(error, values[2], "density");
  sq::Shape s;
  s.a = data_number(error, values[3], "half-axis a");
  s.b = data_number(error, values[4], "half-axis b");
  s.c = data_number(error, values[5], "half-axis c");
  s.n1 = data_number(error, values[6], "blockiness n1");
  s.n2 = data_number(error, values[7], "blockiness n2");
  const std::string problem = sq::shape_error(s);
  if (!problem.empty())
    error->one(FLERR, ("atom_style superquadric: Atoms line: " + problem).c_str());
  if (!(density > 0.0))
    error->one(FLERR, "atom_style superquadric: Atoms line: density must be > 0 [kg/m3]");
  atom->density[i] = density;
  set_shape(i, s);
  atom->nlocal++;
}

// Velocities line: atom-ID vx vy vz omegax omegay omegaz; the angular momentum follows.
void AtomVecSuperquadric::data_vel(int i, char** values) {
  for (int k = 0; k < 3; ++k) atom->v[i][k] = data_number(error, values[k], "velocity");
  for (int k = 0; k < 3; ++k) atom->omega[i][k] = data_number(error, values[3 + k], "omega");
  angmom_from_omega(i);
}

void AtomVecSuperquadric::pack_data(double** buf) {
  for (int i = 0; i < atom->nlocal; ++i) {
    buf[i][0] = int_to_buf(atom->tag[i]);
    buf[i][1] = int_to_buf(atom->type[i]);
    buf[i][2] = atom->density[i];
    for (int k = 0; k < 3; ++k) buf[i][3 + k] = atom->shape[i][k];
    for (int k = 0; k < 2; ++k) buf[i][6 + k] = atom->blockiness[i][k];
    for (int k = 0; k < 3; ++k) buf[i][8 + k] = atom->x[i][k];
    buf[i][11] = int_to_buf((atom->image[i] & IMGMASK) - IMGMAX);
    buf[i][12] = int_to_buf((atom->image[i] >> IMGBITS & IMGMASK) - IMGMAX);
    buf[i][13] = int_to_buf((atom->image[i] >> IMG2BITS) - IMGMAX);
  }
}

void AtomVecSuperquadric::write_data(FILE* fp, int n, double** buf) {
  for (int i = 0; i < n; ++i) {
    std::fprintf(fp, "%d %d", static_cast<int>(buf_to_int(buf[i][0])),
                 static_cast<int>(buf_to_int(buf[i][1])));
    for (int k = 2; k < 11; ++k) std::fprintf(fp, " %-1.16e", buf[i][k]);
    std::fprintf(fp, " %d %d %d\n", static_cast<int>(buf_to_int(buf[i][11])),
                 static_cast<int>(buf_to_int(buf[i][12])), static_cast<int>(buf_to_int(buf[i][13])));
  }
}

void AtomVecSuperquadric::pack_vel(double** buf) {
  for (int i = 0; i < atom->nlocal; ++i) {
    buf[i][0] = int_to_buf(atom->tag[i]);
    for (int k = 0; k < 3; ++k) buf[i][1 + k] = atom->v[i][k];
    for (int k = 0; k < 3; ++k) buf[i][4 + k] = atom->omega[i][k];
  }
}

void AtomVecSuperquadric::write_vel(FILE* fp, int n, double** buf) {
  for (int i = 0; i < n; ++i) {
    std::fprintf(fp, "%d", static_cast<int>(buf_to_int(buf[i][0])));
    for (int k = 1; k < 7; ++k) std::fprintf(fp, " %-1.16e", buf[i][k]);
    std::fprintf(fp, "\n");
  }
}

LAMMPS_NS::bigint AtomVecSuperquadric::memory_usage() {
  // Per atom: tag, type, mask, image (ints), x, v, f, torque, omega, angmom (3 each), the body.
  const LAMMPS_NS::bigint per_atom =
      4 * sizeof(int) + (6 * 3 + kBodyWidth) * sizeof(double);
  return per_atom * nmax;
}

}  // namespace erodem::plugins
