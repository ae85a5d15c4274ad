// fix wall/gran with the facet-edge policy (fix_wall_gran_facet_merge.h, docs/fix_wall_gran.md).
#include "fix_wall_gran_facet_merge.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include <mpi.h>

#include "atom.h"
#include "comm.h"
#include "contact_models.h"
#include "error.h"
#include "fix_contact_history_mesh.h"
#include "fix_mesh_surface.h"
#include "fix_neighlist_mesh.h"
#include "fix_property_atom.h"
#include "force.h"
#include "neighbor.h"
#include "primitive_wall.h"
#include "private_access.h"
#include "superquadric/triangle_contact.h"
#include "superquadric_gran_styles.h"
#include "superquadric_wall.h"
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

// Overlap above which a superquadric contact is warned about, as a fraction of the smallest
// half-axis: beyond it the contact point is deep inside the body and the force law's sphere
// picture no longer describes the contact (docs/fix_wall_gran.md).
constexpr double kOverlapWarnFraction = 0.5;

constexpr const char* kPrimitiveNames[] = {"xplane", "yplane", "zplane",
                                           "xcylinder", "ycylinder", "zcylinder"};

superquadric::Shape shape_of(const LAMMPS_NS::Atom* atom, int i) {
  return {atom->shape[i][0], atom->shape[i][1], atom->shape[i][2], atom->blockiness[i][0],
          atom->blockiness[i][1]};
}

superquadric::Pose pose_of(const LAMMPS_NS::Atom* atom, const double* x, int i) {
  const double* q = atom->quaternion[i]; // (w, x, y, z), body -> world
  return {superquadric::Vec3(x[0], x[1], x[2]),
          superquadric::Quat(q[0], q[1], q[2], q[3]).normalized()};
}

// Barycentric coordinates of p's projection onto the triangle (a, b, c) (for the wall velocity).
void barycentric(const superquadric::Vec3& a, const superquadric::Vec3& b,
                 const superquadric::Vec3& c, const superquadric::Vec3& p, double* bary) {
  const superquadric::Vec3 e0 = b - a, e1 = c - a, d = p - a;
  const double d00 = e0.dot(e0), d01 = e0.dot(e1), d11 = e1.dot(e1);
  const double d20 = d.dot(e0), d21 = d.dot(e1);
  const double den = d00 * d11 - d01 * d01;
  const double v = den > 0.0 ? (d11 * d20 - d01 * d21) / den : 0.0;
  const double w = den > 0.0 ? (d00 * d21 - d01 * d20) / den : 0.0;
  bary[0] = 1.0 - v - w;
  bary[1] = v;
  bary[2] = w;
}

} // namespace

void FixWallGranFacetMerge::refuse_unsupported_superquadric_models(LAMMPS_NS::LAMMPS* lmp,
                                                                   int narg, char** arg) {
  // The model keywords, in LIGGGHTS' fixed order, start at `model`.
  int at = -1;
  bool superquadric = false;
  for (int i = 3; i < narg; ++i) {
    if (at < 0 && std::strcmp(arg[i], "model") == 0) at = i;
    if (std::strcmp(arg[i], "surface") == 0 && i + 1 < narg &&
        std::strcmp(arg[i + 1], "superquadric") == 0)
      superquadric = true;
  }
  if (at < 0 || !superquadric) return;
  int n = narg - at;
  char** p = arg + at;
  const int64_t hash =
      LIGGGHTS::ContactModels::Factory::select(n, p, lmp->force->custom_contact_models);
  if (hash < 0) return; // an unknown model name: LIGGGHTS' own parser reports it
  const char* part = unsupported_superquadric_part(hash);
  if (part == nullptr) return;
  std::string given = "off";
  for (int i = at; i + 1 < narg; ++i)
    if (std::strcmp(arg[i], part) == 0) given = arg[i + 1];
  const std::string msg = std::string("fix wall/gran: surface superquadric does not support ") +
                          part + " " + given + "; allowed: " + kSuperquadricModelsAllowed;
  lmp->error->all(FLERR, msg.c_str());
}

FixWallGranFacetMerge::StrippedArgs FixWallGranFacetMerge::strip_merge_keyword(
    LAMMPS_NS::LAMMPS* lmp, int narg, char** arg) {
  refuse_unsupported_superquadric_models(lmp, narg, arg);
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
    : FixWallGranFacetMerge(lmp, strip_merge_keyword(lmp, narg, arg)) {}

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

  // Superquadrics: only through surface superquadric's adapter (the stock sphere adapter would
  // treat them as their bounding spheres); `surface superquadric` on spheres is refused by the
  // surface model itself (surface_model_superquadric.cpp).
  superquadric_wall_ = dynamic_cast<ISuperquadricWall*>(impl);
  superquadric_ = atom->superquadric_flag != 0;
  if (superquadric_ && superquadric_wall_ == nullptr)
    error->all(FLERR, "fix wall/gran: atom_style superquadric needs `surface superquadric` after "
                      "the contact model (e.g. model hertz tangential history surface "
                      "superquadric); without it the particles would be their bounding spheres");
  if (superquadric_ && !is_mesh_wall()) {
    const char* kind = nullptr;
    for (int i = 3; i < static_cast<int>(args.argv.size()) && kind == nullptr; ++i)
      for (int k = 0; k < 6; ++k)
        if (std::strcmp(args.argv[i], kPrimitiveNames[k]) == 0) {
          kind = kPrimitiveNames[k];
          plane_dim_ = k < 3 ? k : -1;
        }
    if (plane_dim_ < 0) {
      const std::string msg = std::string("fix wall/gran: primitive wall ") +
                              (kind ? kind : "?") +
                              " does not support superquadric particles; allowed: xplane, "
                              "yplane, zplane (or a mesh wall)";
      error->all(FLERR, msg.c_str());
    }
  }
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

void FixWallGranFacetMerge::setup(int vflag) {
  // The overlap statistics are per run.
  largest_overlap_ratio_ = 0.0;
  largest_overlap_tag_ = 0;
  overlap_warned_ = false;
  // Scan again after a run's setup: fix neighlist/mesh may rebuild its lists there.
  listed_.clear();
  FixWallGran::setup(vflag);
}

void FixWallGranFacetMerge::post_run() {
  FixWallGran::post_run();
  if (!superquadric_) return;
  struct {
    double ratio;
    int tag;
  } mine{largest_overlap_ratio_, largest_overlap_tag_}, all{0.0, 0};
  MPI_Allreduce(&mine, &all, 1, MPI_DOUBLE_INT, MPI_MAXLOC, world);
  if (comm->me != 0) return;
  char line[320];
  if (all.ratio > 0.0)
    std::snprintf(line, sizeof line,
                  "fix wall/gran %s (erodem): largest superquadric wall overlap of the run: %.4g "
                  "of the smallest half-axis (particle %d)\n",
                  id, all.ratio, all.tag);
  else
    std::snprintf(line, sizeof line,
                  "fix wall/gran %s (erodem): no superquadric wall contact in this run\n", id);
  if (screen) std::fputs(line, screen);
  if (logfile) std::fputs(line, logfile);
}

void FixWallGranFacetMerge::note_overlap(int ip, double overlap) {
  const double* a = atom->shape[ip];
  const double smallest = std::min(a[0], std::min(a[1], a[2]));
  const double ratio = overlap / smallest;
  if (ratio > largest_overlap_ratio_) {
    largest_overlap_ratio_ = ratio;
    largest_overlap_tag_ = atom->tag[ip];
  }
  if (ratio <= kOverlapWarnFraction || overlap_warned_) return;
  overlap_warned_ = true;
  char msg[400];
  std::snprintf(msg, sizeof msg,
                "fix wall/gran: superquadric particle %d overlaps the wall by %g m = %.3g of its "
                "smallest half-axis %g m (more than %g: k_n soft or the time step large for this "
                "shape; warned once per run and rank)",
                atom->tag[ip], overlap, ratio, smallest, kOverlapWarnFraction);
  if (screen != nullptr) {
    error->warning(FLERR, msg);
  } else {
    std::fprintf(stderr, "WARNING: %s\n", msg); // ranks > 0 have no screen
  }
}

void FixWallGranFacetMerge::post_force_primitive(int vflag) {
  if (!superquadric_) {
    FixWallGran::post_force_primitive(vflag);
    return;
  }
  post_force_superquadric_plane();
}

void FixWallGranFacetMerge::post_force_superquadric_plane() {
  // xplane/yplane/zplane at coordinate p along axis plane_dim_: the body's deepest point below it
  // is its support point along the inward normal -n (n: wall -> particle).
  double** c_history = dnum() > 0 ? fix_history_primitive_->array_atom : nullptr;
  double v_wall[3] = {0.0, 0.0, 0.0};
  if (shear_) v_wall[shearDim_] = vshear_;
  int* list = nullptr;
  const int n_neigh = primitiveWall_->getNeighbors(list);
  const int d = plane_dim_;
  for (int k = 0; k < n_neigh; ++k) {
    const int ip = list[k];
    if (!(atom->mask[ip] & groupbit)) continue;
    double delta[3] = {0.0, 0.0, 0.0};
    primitiveWall_->resolveContact(x_[ip], 0.0, delta);
    const double plane = x_[ip][d] + delta[d];
    const double side = x_[ip][d] > plane ? 1.0 : -1.0;
    superquadric::Vec3 n = superquadric::Vec3::Zero();
    n[d] = side;
    const superquadric::Shape shape = shape_of(atom, ip);
    const superquadric::Pose pose = pose_of(atom, x_[ip], ip);
    const superquadric::Vec3 deepest =
        pose.x + pose.q * superquadric::support_point(shape, pose.q.conjugate() * (-n));
    const double overlap = side * (plane - deepest[d]);
    if (!(overlap > 0.0)) {
      if (c_history) std::fill(c_history[ip], c_history[ip] + dnum(), 0.0);
      continue;
    }
    SuperquadricWallContact contact;
    for (int j = 0; j < 3; ++j) {
      contact.n[j] = n[j];
      contact.r_c[j] = deepest[j] + 0.5 * overlap * n[j] - x_[ip][j];
    }
    contact.overlap = overlap;
    LIGGGHTS::ContactModels::SurfacesIntersectData& s = sidata_;
    s.is_wall = true;
    s.i = ip;
    s.mesh = nullptr;
    s.fix_mesh = nullptr;
    s.contact_history = c_history ? c_history[ip] : nullptr;
    current_normal_ = contact.n;
    superquadric_wall_->compute_superquadric_force(this, s, contact, v_wall, nullptr, 0, nullptr, 0);
    current_normal_ = nullptr;
    note_overlap(ip, overlap);
  }
}

void FixWallGranFacetMerge::select_mesh(int iMesh) {
  // The stock loop points these at the current mesh's containers; the contact model uses them.
  LAMMPS_NS::FixMeshSurface* fix_mesh = FixMesh_list_[iMesh];
  if (store_force_contact_) fix_wallforce_contact_ = fix_mesh->meshforceContact();
  if (store_force_contact_stress_) fix_wallforce_contact_stress_ = fix_mesh->meshforceContactStress();
  fix_store_multicontact_data_ = nullptr;
  atom_type_wall_ = fix_mesh->atomTypeWall();
}

void FixWallGranFacetMerge::post_force_mesh(int vflag) {
  if (delegated_) return; // fix multirate resolves them (resolve_particle_contacts)
  if (cos_merge_ > 1.0 && !superquadric_) {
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
    select_mesh(iMesh);

    if (superquadric_)
      collect_superquadric_candidates(iMesh);
    else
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

const std::vector<int>& FixWallGranFacetMerge::listed_triangles(int iMesh) {
  // The stock loop visits every owned and ghost triangle each step to find the few with
  // particles in their list; that pass, not the contacts, was the largest part of a step with a
  // handful of particles in flight (docs/fix_wall_gran.md, "Cost per step"). The lists change
  // only when LIGGGHTS rebuilds them (fix neighlist/mesh, in the pre_force of a step with a
  // neighbour build, or in setup), and so does the mesh's triangle numbering (border exchange).
  if (listed_.size() != static_cast<std::size_t>(n_FixMesh_)) listed_.assign(n_FixMesh_, {});
  ListedTriangles& listed = listed_[iMesh];
  if (listed.built_at == neighbor->ncalls) return listed.triangles;
  TriMesh* mesh = FixMesh_list_[iMesh]->triMesh();
  LAMMPS_NS::FixNeighlistMesh* neighbours = FixMesh_list_[iMesh]->meshNeighlist();
  const int n_tri = mesh->sizeLocal() + mesh->sizeGhost();
  listed.triangles.clear();
  for (int iTri = 0; iTri < n_tri; ++iTri)
    if (!neighbours->get_contact_list(iTri).empty()) listed.triangles.push_back(iTri);
  listed.built_at = neighbor->ncalls;
  return listed.triangles;
}

void FixWallGranFacetMerge::collect_candidates(int iMesh) {
  // Same tests as the stock loop: closest point by barycentric case (face, active edge or
  // corner), kept if intersecting or within the contact distance (cohesion models).
  TriMesh* mesh = FixMesh_list_[iMesh]->triMesh();
  LAMMPS_NS::FixNeighlistMesh* neighbours = FixMesh_list_[iMesh]->meshNeighlist();
  const int nlocal = atom->nlocal;
  candidates_.clear();
  for (const int iTri : listed_triangles(iMesh)) {
    for (int iPart : neighbours->get_contact_list(iTri)) {
      if (iPart >= nlocal) continue;
      Candidate c;
      if (sphere_candidate(mesh, iPart, iTri, c)) candidates_.push_back(c);
    }
  }
}

bool FixWallGranFacetMerge::sphere_candidate(TriMesh* mesh, int iPart, int iTri,
                                             Candidate& c) const {
  const double close_factor = neighbor->contactDistanceFactor - 1.0;
  double* radius = atom->radius;
  c.particle = iPart;
  c.triangle = iTri;
  const double radi = radius ? radius[iPart] : r0_;
  // The triangle lies in its plane, so the centre's distance to it is at least the distance to
  // the plane. Most listed pairs are a particle up to a skin away from the wall, which one dot
  // product rejects here instead of the closest-point search below. Only pairs that search would
  // reject too are dropped (a margin of 1e-6 r covers the round-off of both): results are
  // unchanged bit for bit (docs/fix_wall_gran.md, "Cost per step").
  const double accept = (radius && close_factor > 0.0) ? close_factor * radi : 0.0;
  double normal[3], node0[3];
  mesh->surfaceNorm(iTri, normal);
  mesh->node(iTri, 0, node0);
  const double plane = std::fabs(normal[0] * (x_[iPart][0] - node0[0]) +
                                 normal[1] * (x_[iPart][1] - node0[1]) +
                                 normal[2] * (x_[iPart][2] - node0[2]));
  if (plane - radi > accept + 1e-6 * radi) return false;
  c.deltan = mesh->resolveTriSphereContactBary(iPart, iTri, radi, x_[iPart], c.delta, c.bary,
                                               c.barysign, true);
  if (c.deltan > cutneighmax_) return false;
  if (!(c.deltan <= 0.0 || (radius && c.deltan < close_factor * radius[iPart]))) return false;
  const double minus_d[3] = {-c.delta[0], -c.delta[1], -c.delta[2]};
  const Vec3 n = unit_or_zero(minus_d); // centre -> wall: the normal is its opposite
  for (int d = 0; d < 3; ++d) c.normal[d] = n[d];
  return true;
}

void FixWallGranFacetMerge::resolve_particle_contacts(int iMesh, int ip, const int* triangles,
                                                      int n_triangles) {
  TriMesh* mesh = FixMesh_list_[iMesh]->triMesh();
  FixContactHistoryMesh* history = FixMesh_list_[iMesh]->contactHistory();
  // The per-particle form of markAllContacts: every entry of ip is to be deleted unless a
  // contact below continues it (handleContact marks it kept).
  if (history) private_access::clear_keep_flags(*history, ip);
  select_mesh(iMesh);
  candidates_.clear();
  for (int k = 0; k < n_triangles; ++k) {
    Candidate c;
    const bool touches = superquadric_ ? superquadric_candidate(mesh, ip, triangles[k], c)
                                       : sphere_candidate(mesh, ip, triangles[k], c);
    if (touches) candidates_.push_back(c);
  }
  if (!candidates_.empty())
    resolve_particle(iMesh, candidates_.data(), static_cast<int>(candidates_.size()));
  if (history) history->cleanUpContacts(ip, ip + 1);
}

void FixWallGranFacetMerge::collect_superquadric_candidates(int iMesh) {
  TriMesh* mesh = FixMesh_list_[iMesh]->triMesh();
  LAMMPS_NS::FixNeighlistMesh* neighbours = FixMesh_list_[iMesh]->meshNeighlist();
  const int nlocal = atom->nlocal;
  candidates_.clear();
  for (const int iTri : listed_triangles(iMesh)) {
    for (int iPart : neighbours->get_contact_list(iTri)) {
      if (iPart >= nlocal) continue;
      Candidate c;
      if (superquadric_candidate(mesh, iPart, iTri, c)) candidates_.push_back(c);
    }
  }
}

bool FixWallGranFacetMerge::superquadric_candidate(TriMesh* mesh, int iPart, int iTri,
                                                   Candidate& c) const {
  // The mesh neighbour list holds the particles whose bounding sphere (atom radius) is near a
  // triangle; a bounding sphere that does not reach the triangle cannot touch it, which spares
  // the superquadric geometry most candidates.
  c.particle = iPart;
  c.triangle = iTri;
  const double bound = mesh->resolveTriSphereContactBary(
      iPart, iTri, atom->radius[iPart], x_[iPart], c.delta, c.bary, c.barysign, false);
  if (bound > 0.0) return false;
  superquadric::Triangle tri;
  double node[3], sn[3];
  for (int k = 0; k < 3; ++k) {
    mesh->node(iTri, k, node);
    tri.v[k] = superquadric::Vec3(node[0], node[1], node[2]);
    tri.edge_active[k] = mesh->edgeActive(iTri, k);
    tri.corner_active[k] = mesh->cornerActive(iTri, k);
  }
  mesh->surfaceNorm(iTri, sn);
  const superquadric::Vec3 normal(sn[0], sn[1], sn[2]);
  const superquadric::Vec3 x(x_[iPart][0], x_[iPart][1], x_[iPart][2]);
  tri.n = (x - tri.v[0]).dot(normal) >= 0.0 ? normal : superquadric::Vec3(-normal);
  const superquadric::WallContact wc =
      superquadric::triangle_contact(shape_of(atom, iPart), pose_of(atom, x_[iPart], iPart), tri);
  if (wc.kind == superquadric::ContactKind::None || !(wc.overlap > 0.0)) return false;
  c.deltan = -wc.overlap;
  c.barysign = wc.kind == superquadric::ContactKind::Face ? kFaceContact : 0;
  for (int d = 0; d < 3; ++d) {
    c.normal[d] = wc.normal[d];
    c.r_c[d] = wc.point[d] - x[d];
  }
  barycentric(tri.v[0], tri.v[1], tri.v[2], wc.point, c.bary);
  return true;
}

void FixWallGranFacetMerge::resolve_particle(int iMesh, const Candidate* first, int n) {
  TriMesh* mesh = FixMesh_list_[iMesh]->triMesh();
  FixContactHistoryMesh* history = FixMesh_list_[iMesh]->contactHistory();
  const int ip = first->particle;

  facets_.clear();
  for (int k = 0; k < n; ++k) {
    const double* nk = first[k].normal;
    facets_.push_back({mesh->id(first[k].triangle), -first[k].deltan, {nk[0], nk[1], nk[2]}});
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
    if (superquadric_)
      resolve_superquadric(iMesh, c, contact_history);
    else
      resolve(iMesh, c, contact_history);
  }
}

void FixWallGranFacetMerge::wall_velocity(TriMesh* mesh, const Candidate& c, double* v_wall) {
  // The mesh's node velocities (moving meshes) interpolated at the contact; 0 for a fixed mesh.
  v_wall[0] = v_wall[1] = v_wall[2] = 0.0;
  auto* v_mesh = mesh->prop().getElementProperty<LAMMPS_NS::MultiVectorContainer<double, 3, 3>>("v");
  if (!v_mesh) return;
  double*** v = v_mesh->begin();
  for (int d = 0; d < 3; ++d)
    v_wall[d] = c.bary[0] * v[c.triangle][0][d] + c.bary[1] * v[c.triangle][1][d] +
                c.bary[2] * v[c.triangle][2][d];
}

void FixWallGranFacetMerge::resolve(int iMesh, const Candidate& c, double* history) {
  // One contact through the stock contact model, with the inputs the stock loop gives it.
  LAMMPS_NS::FixMeshSurface* fix_mesh = FixMesh_list_[iMesh];
  TriMesh* mesh = fix_mesh->triMesh();
  double v_wall[3];
  wall_velocity(mesh, c, v_wall);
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

void FixWallGranFacetMerge::resolve_superquadric(int iMesh, const Candidate& c, double* history) {
  // One contact through the surface superquadric adapter, with triangle_contact's geometry.
  LAMMPS_NS::FixMeshSurface* fix_mesh = FixMesh_list_[iMesh];
  TriMesh* mesh = fix_mesh->triMesh();
  double v_wall[3];
  wall_velocity(mesh, c, v_wall);
  SuperquadricWallContact contact;
  for (int d = 0; d < 3; ++d) {
    contact.n[d] = c.normal[d];
    contact.r_c[d] = c.r_c[d];
  }
  contact.overlap = -c.deltan;
  LIGGGHTS::ContactModels::SurfacesIntersectData& s = sidata_;
  s.is_wall = true;
  s.i = c.particle;
  s.mesh = mesh;
  s.fix_mesh = fix_mesh;
  s.contact_history = history;
  current_normal_ = contact.n;
  superquadric_wall_->compute_superquadric_force(this, s, contact, v_wall, fix_mesh, iMesh, mesh,
                                                 c.triangle);
  current_normal_ = nullptr;
  note_overlap(c.particle, contact.overlap);
}

} // namespace erodem::plugins
