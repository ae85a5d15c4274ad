// fix wall/gran with the facet-edge policy (fix_wall_gran_facet_merge.h, docs/fix_wall_gran.md).
#include "fix_wall_gran_facet_merge.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_contact_history_mesh.h"
#include "fix_mesh_surface.h"
#include "fix_neighlist_mesh.h"
#include "neighbor.h"
#include "tri_mesh.h"

namespace erodem::plugins {

using erodem::contact::FacetContact;
using erodem::contact::Vec3;
using LAMMPS_NS::FixContactHistoryMesh;
using LAMMPS_NS::TriMesh;

namespace {

constexpr const char* kKeyword = "facet_merge_angle";
constexpr double kMaxMergeAngle = 90.0; // a right angle is a genuine corner, never one wall

// LIGGGHTS' barycentric case of a face contact (all three coordinates inside).
constexpr int kFaceContact = 7;

Vec3 unit_or_zero(const double* v) {
  const double len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (len <= 0.0) return {0.0, 0.0, 0.0}; // centre on the wall: no direction, merges with nothing
  return {v[0] / len, v[1] / len, v[2] / len};
}

} // namespace

FixWallGranFacetMerge::StrippedArgs FixWallGranFacetMerge::strip_merge_keyword(int narg,
                                                                               char** arg) {
  StrippedArgs out;
  for (int i = 0; i < narg; ++i) {
    if (i >= 3 && std::strcmp(arg[i], kKeyword) == 0) {
      out.given = true;
      if (i + 1 >= narg) {
        out.bad_value = "";
        continue;
      }
      char* end = nullptr;
      out.merge_angle = std::strtod(arg[i + 1], &end);
      if (end == arg[i + 1] || *end != '\0') out.bad_value = arg[i + 1];
      ++i;
      continue;
    }
    out.argv.push_back(arg[i]);
  }
  return out;
}

FixWallGranFacetMerge::FixWallGranFacetMerge(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg)
    : FixWallGranFacetMerge(lmp, strip_merge_keyword(narg, arg)) {}

FixWallGranFacetMerge::FixWallGranFacetMerge(LAMMPS_NS::LAMMPS* lmp, StrippedArgs&& args)
    : FixWallGran(lmp, static_cast<int>(args.argv.size()), args.argv.data()),
      merge_angle_(args.merge_angle) {
  const std::string allowed = "allowed: 0 (off: LIGGGHTS' stock mesh contacts) or an angle "
                              "between neighbouring facet normals, 0 < DEG < 90 [deg]";
  if (args.bad_value != nullptr) {
    const std::string msg = std::string("fix wall/gran: ") + kKeyword + " needs a number, got '" +
                            args.bad_value + "'; " + allowed;
    error->all(FLERR, msg.c_str());
  }
  if (!(merge_angle_ >= 0.0 && merge_angle_ < kMaxMergeAngle)) {
    char value[32];
    std::snprintf(value, sizeof value, "%g", merge_angle_);
    const std::string msg = std::string("fix wall/gran: ") + kKeyword + " " + value +
                            " is out of range; " + allowed;
    error->all(FLERR, msg.c_str());
  }
  if (args.given && !is_mesh_wall()) {
    const std::string msg = std::string("fix wall/gran: ") + kKeyword +
                            " applies to mesh walls (`mesh n_meshes ... meshes ...`), not to "
                            "primitive walls";
    error->all(FLERR, msg.c_str());
  }
  // cos > 1 matches no pair of normals: every candidate is resolved (and the stock loop runs).
  cos_merge_ = merge_angle_ > 0.0 ? contact::merge_cosine(merge_angle_) : 2.0;
}

void FixWallGranFacetMerge::init() {
  FixWallGran::init();
  if (!is_mesh_wall()) return;
  if (cos_merge_ <= 1.0 && atom->shapetype_flag) {
    error->all(FLERR, "fix wall/gran: facet_merge_angle supports spheres only (this atom style "
                      "has convex/concave shapes); use facet_merge_angle 0");
  }
  if (logged_ || comm->me != 0) return;
  logged_ = true;
  char line[320];
  if (cos_merge_ <= 1.0) {
    std::snprintf(line, sizeof line,
                  "fix wall/gran (erodem): facet edges merged: a particle's simultaneous contacts "
                  "with one wall mesh whose normals lie within %g deg of the deepest are one "
                  "contact, the deepest (facet_merge_angle %g; 0 = LIGGGHTS' stock contacts)\n",
                  merge_angle_, merge_angle_);
  } else {
    std::snprintf(line, sizeof line,
                  "fix wall/gran (erodem): facet_merge_angle 0: every facet contact resolved "
                  "(LIGGGHTS' stock mesh contacts)\n");
  }
  if (screen) std::fputs(line, screen);
  if (logfile) std::fputs(line, logfile);
}

void FixWallGranFacetMerge::post_force_mesh(int vflag) {
  if (cos_merge_ > 1.0) {
    FixWallGran::post_force_mesh(vflag);
    return;
  }
  for (int iMesh = 0; iMesh < n_FixMesh_; ++iMesh) {
    LAMMPS_NS::FixMeshSurface* fix_mesh = FixMesh_list_[iMesh];
    if (fix_mesh->meshMulticontactData() != nullptr) {
      error->all(FLERR, "fix wall/gran: facet_merge_angle does not combine with the multicontact "
                        "surface model (it sums over every facet contact); use "
                        "facet_merge_angle 0");
    }
    FixContactHistoryMesh* history = fix_mesh->contactHistory();
    if (history) history->markAllContacts();
    // The stock loop points these at the current mesh's containers; the contact model uses them.
    if (store_force_contact_) fix_wallforce_contact_ = fix_mesh->meshforceContact();
    if (store_force_contact_stress_) fix_wallforce_contact_stress_ = fix_mesh->meshforceContactStress();
    fix_store_multicontact_data_ = nullptr;
    atom_type_wall_ = fix_mesh->atomTypeWall();

    collect_candidates(iMesh);
    // Per particle, in a rank-independent order of its contacts (merge_facet_contacts sorts).
    std::stable_sort(candidates_.begin(), candidates_.end(),
                     [](const Candidate& a, const Candidate& b) { return a.particle < b.particle; });
    for (std::size_t first = 0; first < candidates_.size();) {
      std::size_t last = first;
      while (last < candidates_.size() && candidates_[last].particle == candidates_[first].particle)
        ++last;
      resolve_particle(iMesh, &candidates_[first], static_cast<int>(last - first));
      first = last;
    }
    if (history) history->cleanUpContacts();
  }
}

void FixWallGranFacetMerge::collect_candidates(int iMesh) {
  // Same tests as the stock loop: closest point by barycentric case (face, active edge or
  // corner), kept if intersecting or within the contact distance (cohesion models).
  TriMesh* mesh = FixMesh_list_[iMesh]->triMesh();
  LAMMPS_NS::FixNeighlistMesh* neighbours = FixMesh_list_[iMesh]->meshNeighlist();
  const int nlocal = atom->nlocal;
  const int n_tri = mesh->sizeLocal() + mesh->sizeGhost();
  const double close_factor = neighbor->contactDistanceFactor - 1.0;
  double* radius = atom->radius;
  candidates_.clear();
  for (int iTri = 0; iTri < n_tri; ++iTri) {
    for (int iPart : neighbours->get_contact_list(iTri)) {
      if (iPart >= nlocal) continue;
      Candidate c;
      c.particle = iPart;
      c.triangle = iTri;
      const double radi = radius ? radius[iPart] : r0_;
      c.deltan = mesh->resolveTriSphereContactBary(iPart, iTri, radi, x_[iPart], c.delta, c.bary,
                                                   c.barysign, true);
      if (c.deltan > cutneighmax_) continue;
      if (c.deltan <= 0.0 || (radius && c.deltan < close_factor * radius[iPart]))
        candidates_.push_back(c);
    }
  }
}

void FixWallGranFacetMerge::resolve_particle(int iMesh, const Candidate* first, int n) {
  TriMesh* mesh = FixMesh_list_[iMesh]->triMesh();
  FixContactHistoryMesh* history = FixMesh_list_[iMesh]->contactHistory();
  const int ip = first->particle;

  facets_.clear();
  for (int k = 0; k < n; ++k) {
    const double* d = first[k].delta; // centre -> wall: the normal is its opposite
    const double minus_d[3] = {-d[0], -d[1], -d[2]};
    facets_.push_back({mesh->id(first[k].triangle), -first[k].deltan, unit_or_zero(minus_d)});
  }
  contact::merge_facet_contacts(facets_, cos_merge_, resolved_as_);

  // The particle's contacts of the previous step that no resolved contact continues by its own
  // triangle: candidates for handing their history on. Their normal is this step's contact normal
  // if the triangle is still a candidate, else the facet normal turned towards the particle.
  previous_slot_.clear();
  previous_normal_.clear();
  if (history) {
    for (int s = 0; s < history->nneighs(ip); ++s) {
      const int id = history->partner(ip, s);
      if (id < 0) continue;
      bool resolved_here = false, candidate = false;
      Vec3 normal{0.0, 0.0, 0.0};
      for (int k = 0; k < n; ++k) {
        if (facets_[k].triangle != id) continue;
        candidate = true;
        normal = facets_[k].normal;
        resolved_here = resolved_as_[k] == k;
      }
      if (resolved_here) continue;
      if (!candidate) {
        const int local = mesh->map(id, 0);
        if (local < 0) continue;
        double sn[3], node0[3];
        mesh->surfaceNorm(local, sn);
        mesh->node(local, 0, node0);
        const double* x = x_[ip];
        const double side = (x[0] - node0[0]) * sn[0] + (x[1] - node0[1]) * sn[1] +
                            (x[2] - node0[2]) * sn[2];
        const double s_sign = side >= 0.0 ? 1.0 : -1.0;
        normal = {s_sign * sn[0], s_sign * sn[1], s_sign * sn[2]};
      }
      previous_slot_.push_back(s);
      previous_normal_.push_back(normal);
    }
  }
  previous_free_.assign(previous_slot_.size(), true);

  // Resolve deepest first (the order merge_facet_contacts used), so that the deepest contact has
  // the first pick of an earlier contact's history.
  resolved_.clear();
  for (int k = 0; k < n; ++k)
    if (resolved_as_[k] == k) resolved_.push_back(k);
  std::sort(resolved_.begin(), resolved_.end(),
            [&](int a, int b) { return contact::deeper_first(facets_[a], facets_[b]); });

  for (int k : resolved_) {
    const Candidate& c = first[k];
    double* contact_history = nullptr;
    if (history) {
      bool existed = false;
      for (int s = 0; s < history->nneighs(ip) && !existed; ++s)
        existed = history->partner(ip, s) == facets_[k].triangle;
      int predecessor = -1;
      if (!existed) {
        predecessor = contact::continued_contact(facets_[k].normal, previous_normal_,
                                                 previous_free_, cos_merge_);
        if (predecessor >= 0) previous_free_[predecessor] = false;
      }
      if (!history->handleContact(ip, facets_[k].triangle, contact_history, c.deltan <= 0.0,
                                  c.barysign == kFaceContact))
        continue; // a coplanar neighbour (LIGGGHTS' curvature) was handled already
      if (predecessor >= 0 && contact_history != nullptr) {
        const double* from = history->contacthistory(ip, previous_slot_[predecessor]);
        std::copy(from, from + dnum(), contact_history);
      }
    }
    resolve(iMesh, c, contact_history);
  }
}

void FixWallGranFacetMerge::resolve(int iMesh, const Candidate& c, double* history) {
  // One contact through the stock contact model, with the inputs the stock loop gives it.
  LAMMPS_NS::FixMeshSurface* fix_mesh = FixMesh_list_[iMesh];
  TriMesh* mesh = fix_mesh->triMesh();
  double v_wall[3] = {0.0, 0.0, 0.0};
  auto* v_mesh = mesh->prop().getElementProperty<LAMMPS_NS::MultiVectorContainer<double, 3, 3>>("v");
  if (v_mesh) {
    double*** v = v_mesh->begin();
    for (int d = 0; d < 3; ++d)
      v_wall[d] = c.bary[0] * v[c.triangle][0][d] + c.bary[1] * v[c.triangle][1][d] +
                  c.bary[2] * v[c.triangle][2][d];
  }
  LIGGGHTS::ContactModels::SurfacesIntersectData& s = sidata_;
  s.is_wall = true;
  s.radi = atom->radius ? atom->radius[c.particle] : r0_;
  s.i = c.particle;
  s.mesh = mesh;
  s.fix_mesh = fix_mesh;
  s.contact_history = history;
  s.deltan = -c.deltan;
  for (int d = 0; d < 3; ++d) s.delta[d] = -c.delta[d];
  impl->compute_force(this, s, c.deltan <= 0.0, v_wall, fix_mesh, iMesh, mesh, c.triangle);
}

} // namespace erodem::plugins
