// atom_style superquadric: per-atom storage of superquadric particles (docs/atom_style_superquadric.md).
//
// Debian's LIGGGHTS 3.8 is built without SUPERQUADRIC_ACTIVE_FLAG, so its own AtomVecSuperquadric
// is compiled out; but class Atom still declares (and ~Atom frees) the arrays shape, blockiness,
// inertia, volume, area, quaternion and the flag superquadric_flag, and `dump custom` writes
// shapex/y/z, quat1..4 and blockiness1/2 from them when the flag is set. This AtomVec allocates,
// grows, copies and communicates those arrays (plus the sphere-style radius, density, rmass,
// omega, torque and the angular momentum angmom), so stock dumps, restarts and fix nve/asphere's
// rotational integrator (fix nve/superquadric) find them where upstream LIGGGHTS puts them.
// `atom_style superquadric` reaches this class through atom_style_interposition.cpp.
//
// Per atom, body frame = principal axes: shape = half-axes a, b, c [m] along body x, y, z;
// blockiness = n1, n2 (>= 2); quaternion = body-to-space rotation (w, x, y, z), unit; inertia =
// principal moments [kg m2]; volume [m3]; area = surface area [m2]; radius = bounding radius [m]
// (what neighbour lists and mesh neighbour lists see); rmass = density x volume [kg].
// The geometry comes from coupling/superquadric (erodem::superquadric), never from this file.
#pragma once

#include "atom_vec.h"
#include "superquadric/superquadric.h"

namespace erodem::plugins {

class AtomVecSuperquadric : public LAMMPS_NS::AtomVec {
public:
  explicit AtomVecSuperquadric(LAMMPS_NS::LAMMPS* lmp);

  // Shape of atom i as stored (half-axes, blockiness).
  superquadric::Shape shape_of(int i) const;
  // Stores a valid shape for atom i and recomputes what follows from it and the density: bounding
  // radius, volume, surface area, mass, principal inertia. The angular momentum is kept.
  void set_shape(int i, const superquadric::Shape& s);
  // Density [kg/m3] of atom i; mass and inertia follow.
  void set_density(int i, double density);
  // omega = R I^-1 R^T L from the atom's angular momentum, orientation and inertia...
  void omega_from_angmom(int i);
  // ...and the reverse, L = R I R^T omega.
  void angmom_from_omega(int i);

  void init() override;
  void grow(int n) override;
  void grow_reset() override;
  void copy(int i, int j, int delflag) override;

  int pack_comm(int n, int* list, double* buf, int pbc_flag, int* pbc) override;
  int pack_comm_vel(int n, int* list, double* buf, int pbc_flag, int* pbc) override;
  void unpack_comm(int n, int first, double* buf) override;
  void unpack_comm_vel(int n, int first, double* buf) override;
  int pack_reverse(int n, int first, double* buf) override;
  void unpack_reverse(int n, int* list, double* buf) override;
  int pack_border(int n, int* list, double* buf, int pbc_flag, int* pbc) override;
  int pack_border_vel(int n, int* list, double* buf, int pbc_flag, int* pbc) override;
  void unpack_border(int n, int first, double* buf) override;
  void unpack_border_vel(int n, int first, double* buf) override;
  int pack_exchange(int i, double* buf) override;
  int unpack_exchange(double* buf) override;
  int size_restart() override;
  int pack_restart(int i, double* buf) override;
  int unpack_restart(double* buf) override;

  void create_atom(int itype, double* coord) override;
  void data_atom(double* coord, LAMMPS_NS::tagint imageflags, char** values) override;
  void data_vel(int i, char** values) override;
  void pack_data(double** buf) override;
  void write_data(FILE* fp, int n, double** buf) override;
  void pack_vel(double** buf) override;
  void write_vel(FILE* fp, int n, double** buf) override;
  LAMMPS_NS::bigint memory_usage() override;

private:
  // The shift of x for a periodic image (pbc as LIGGGHTS' Comm passes it).
  void shift_of(int pbc_flag, const int* pbc, bool border, double shift[3]) const;
  // Ghost atoms' data; with_motion adds v and omega (the _vel variants).
  int pack_ghosts(int n, int* list, double* buf, int pbc_flag, int* pbc, bool with_motion);
  void unpack_ghosts(int n, int first, double* buf, bool with_motion);
};

} // namespace erodem::plugins
