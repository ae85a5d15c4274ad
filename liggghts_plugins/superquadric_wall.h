// The wall adapter of `surface superquadric` (docs/gran_surface_superquadric.md): resolves one
// superquadric-wall contact whose geometry (contact point, normal, overlap) the wall fix computed,
// through a LIGGGHTS contact model ContactModel<GranStyle<N,T,C,R,5>>, and then does what LIGGGHTS'
// stock wall adapter (Walls::Granular) does with the result: force and torque update,
// store_force / store_force_contact, compute wall/gran/local, and the mesh modules' callback
// (fix wear/siem, stress) with the wall point under the contact point as lever arm.
//
// The contact model sees a sphere of the volume-equivalent radius radi = (3V/4pi)^(1/3) (as in
// LIGGGHTS-PUBLIC) with its contact point on the normal; the lever-arm corrections of
// coupling/contact/lever_arm.h (effective velocity in, correction torque out) make its velocities
// and torques those of the true contact point (docs/physics.md).
#pragma once

#include <cmath>
#include <cstdio>
#include <string>

#include "atom.h"
#include "compute_pair_gran_local.h"
#include "contact/lever_arm.h"
#include "error.h"
#include "fix_insert_stream.h"  // before fix_wall_gran_base.h (its predefined stub needs it)
#include "fix_mesh_surface.h"
#include "fix_property_atom.h"
#include "fix_wall_gran.h"
#include "granular_wall.h"
#include "math_const.h"
#include "modify.h"
#include "pointers.h"
#include "superquadric_gran_styles.h"
#include "tri_mesh.h"
#include "update.h"

namespace erodem::plugins {

// One superquadric-wall contact as the wall fix found it (world frame).
struct SuperquadricWallContact {
  double r_c[3];   // particle centre -> contact point [m]
  double n[3];     // unit normal, wall -> particle
  double overlap;  // [m], > 0
};

// The wall fix's entry point into the adapter (LIGGGHTS' IGranularWall has only the sphere one).
class ISuperquadricWall {
public:
  virtual ~ISuperquadricWall() = default;
  // sidata: i, mesh, fix_mesh, contact_history set by the caller (as for the stock adapter).
  virtual void compute_superquadric_force(LAMMPS_NS::FixWallGran* wg,
                                          LIGGGHTS::ContactModels::SurfacesIntersectData& sidata,
                                          const SuperquadricWallContact& contact, double* vwall,
                                          LAMMPS_NS::FixMeshSurface* fix_mesh, int iMesh,
                                          LAMMPS_NS::TriMesh* mesh, int iTri) = 0;
};

// Volume-equivalent radius (3V/4pi)^(1/3) [m]: the contact models' particle radius.
inline double volume_equivalent_radius(double volume) {
  return std::cbrt(0.75 * volume / MathConst::MY_PI);
}

template <typename ContactModel>
class SuperquadricWall : private LAMMPS_NS::Pointers,
                         public LIGGGHTS::Walls::IGranularWall,
                         public ISuperquadricWall {
public:
  SuperquadricWall(LAMMPS_NS::LAMMPS* lmp, LAMMPS_NS::FixWallGran* parent, int64_t hash)
      : Pointers(lmp), cmodel_(lmp, parent, true /* is_wall */, hash), parent_(parent) {}

  void init_granular() override { cmodel_.connectToProperties(force->registry); }

  void settings(int nargs, char** args, LIGGGHTS::IContactHistorySetup* hsetup) override {
    Settings settings(lmp);
    cmodel_.registerSettings(settings);
    const bool ok = settings.parseArguments(nargs, args);
    cmodel_.postSettings(hsetup);
    if (!ok) error->fix_error(FLERR, parent_, settings.error_message.c_str());
  }

  bool checkSurfaceIntersect(LIGGGHTS::ContactModels::SurfacesIntersectData& sidata) override {
    return cmodel_.checkSurfaceIntersect(sidata);
  }

  // The sphere entry point: only reached if a stock wall loop ran on superquadrics.
  void compute_force(LAMMPS_NS::FixWallGran*, LIGGGHTS::ContactModels::SurfacesIntersectData&, bool,
                     double*, LAMMPS_NS::FixMeshSurface*, int, LAMMPS_NS::TriMesh*, int) override {
    error->one(FLERR, "fix wall/gran: surface superquadric got a contact without superquadric "
                      "geometry (this wall type has no superquadric contact; see "
                      "docs/fix_wall_gran.md)");
  }

  int get_history_offset(std::string hname) override { return cmodel_.get_history_offset(hname); }
  bool contact_match(const std::string mtype, const std::string model) override {
    return cmodel_.contact_match(mtype, model);
  }

  void compute_superquadric_force(LAMMPS_NS::FixWallGran* wg,
                                  LIGGGHTS::ContactModels::SurfacesIntersectData& sidata,
                                  const SuperquadricWallContact& c, double* vwall,
                                  LAMMPS_NS::FixMeshSurface* fix_mesh, int iMesh,
                                  LAMMPS_NS::TriMesh* mesh, int iTri) override;

private:
  ContactModel cmodel_;
  LAMMPS_NS::FixWallGran* parent_;
};

template <typename ContactModel>
void SuperquadricWall<ContactModel>::compute_superquadric_force(
    LAMMPS_NS::FixWallGran* wg, LIGGGHTS::ContactModels::SurfacesIntersectData& s,
    const SuperquadricWallContact& c, double* vwall, LAMMPS_NS::FixMeshSurface* fix_mesh, int iMesh,
    LAMMPS_NS::TriMesh* mesh, int iTri) {
  using contact::Vec3;
  const int ip = s.i;
  double* x = atom->x[ip];
  double* f = atom->f[ip];
  double* torque = atom->torque[ip];

  // The sphere the model sees: radius radi, centre at distance r = radi - overlap along n.
  const double radi = volume_equivalent_radius(atom->volume[ip]);
  if (!(c.overlap < radi)) {
    char msg[256];
    std::snprintf(msg, sizeof msg,
                  "fix wall/gran: superquadric particle %d overlaps the wall by %g m, more than its "
                  "volume-equivalent radius %g m (time step too large or k_n too small)",
                  static_cast<int>(atom->tag[ip]), c.overlap, radi);
    error->one(FLERR, msg);
  }
  s.is_wall = true;
  s.radi = radi;
  s.radsum = radi;
  s.deltan = c.overlap;
  s.r = radi - c.overlap;
  s.rsq = s.r * s.r;
  s.rinv = 1.0 / s.r;
  for (int d = 0; d < 3; ++d) {
    s.en[d] = c.n[d];
    s.delta[d] = c.n[d] * s.r;
  }
  s.area_ratio = 1.0;
  s.j = mesh ? iTri : -wg->atom_type_wall();  // negative: primitive wall (as LIGGGHTS)
  s.contact_flags = nullptr;
  s.itype = atom->type[ip];
  s.jtype = wg->atom_type_wall();
  s.meff = s.mi = atom->rmass[ip];
  s.computeflag = wg->computeflag();
  s.shearupdate = wg->shearupdate();

  // The model's contact radius (surface default: radi - overlap/2) and the effective velocity.
  const double cr = radi - 0.5 * c.overlap;
  const Vec3 n{c.n[0], c.n[1], c.n[2]}, r_c{c.r_c[0], c.r_c[1], c.r_c[2]};
  const double* v = atom->v[ip];
  double* omega = atom->omega[ip];
  const Vec3 v_eff = contact::effective_velocity({v[0], v[1], v[2]}, {omega[0], omega[1], omega[2]},
                                                 r_c, n, cr);
  double v_i[3] = {v_eff[0], v_eff[1], v_eff[2]};
  s.v_i = v_i;
  s.v_j = vwall;
  s.omega_i = omega;

  LIGGGHTS::ContactModels::ForceData i_forces, j_forces;  // zeroed by their constructor
  // The point on the wall surface under the contact point (for the outputs and the mesh
  // modules): the deepest point of the body moved out by the overlap, i.e. r_c + overlap/2 n from
  // the centre. For a sphere it is the closest wall point LIGGGHTS' sphere adapter reports, so
  // fix wear/siem's lever arm and contact velocity are those of the sphere path.
  double wall_point[3], centre_to_wall[3];
  for (int d = 0; d < 3; ++d) {
    centre_to_wall[d] = c.r_c[d] + 0.5 * c.overlap * c.n[d];
    wall_point[d] = x[d] + centre_to_wall[d];
  }
  const bool local = wg->compute_wall_gran_local() && wg->addflag();
  if (local) wg->compute_wall_gran_local()->add_wall_1(iMesh, mesh ? mesh->id(iTri) : 0, ip,
                                                       wall_point, vwall);

  cmodel_.surfacesIntersect(s, i_forces, j_forces);
  cmodel_.endSurfacesIntersect(s, mesh, i_forces, j_forces);
  s.has_force_update = true;
  // The force acts at the contact point: correct the model's torque (its lever is -cri n).
  const Vec3 dF{i_forces.delta_F[0], i_forces.delta_F[1], i_forces.delta_F[2]};
  const Vec3 dT = contact::lever_correction_torque(r_c, n, s.cri, dF);
  for (int d = 0; d < 3; ++d) i_forces.delta_torque[d] += dT[d];

  if (s.computeflag) {
    for (int d = 0; d < 3; ++d) {
      f[d] += i_forces.delta_F[d];
      torque[d] += i_forces.delta_torque[d];
    }
    if (wg->store_sum_normal_force())
      *wg->get_sum_normal_force_ptr(ip) +=
          dF[0] * c.n[0] + dF[1] * c.n[1] + dF[2] * c.n[2];
  }
  const int id_tri = mesh ? mesh->id(iTri) : 0;
  if (wg->store_force_contact() && update->ntimestep % wg->store_force_contact_every() == 0)
    wg->add_contactforce_wall(ip, i_forces, id_tri);
  double centre_from_contact[3] = {-centre_to_wall[0], -centre_to_wall[1], -centre_to_wall[2]};
  if (wg->store_force_contact_stress())
    wg->add_contactforce_stress_wall(ip, i_forces, centre_from_contact, vwall, id_tri);
  if (local) {
    double normal[3] = {-c.n[0], -c.n[1], -c.n[2]};
    wg->compute_wall_gran_local()->add_wall_2(ip, dF[0], dF[1], dF[2], i_forces.delta_torque[0],
                                              i_forces.delta_torque[1], i_forces.delta_torque[2],
                                              s.contact_history, s.rsq, normal);
  }
  if (wg->heattransfer_flag()) wg->addHeatFlux(mesh, ip, s.radi, s.deltan, 1.0);
  // The force on the particle from this contact, as the stock adapter measures it (f after - f
  // before: zero in compute wall/gran/local's passes, which do not apply forces).
  double f_pw[3] = {0.0, 0.0, 0.0};
  if (s.computeflag)
    for (int d = 0; d < 3; ++d) f_pw[d] = i_forces.delta_F[d];
  if (wg->store_force())
    for (int d = 0; d < 3; ++d) wg->fix_wallforce()->array_atom[ip][d] += f_pw[d];
  if (fix_mesh) fix_mesh->add_particle_contribution(ip, f_pw, centre_to_wall, iTri, vwall);
}

// Adds the `fix wall/gran` creators of every combination in superquadric_gran_styles.h to
// LIGGGHTS' wall factory (superquadric_wall_styles.cpp).
void register_superquadric_wall_styles();

} // namespace erodem::plugins
