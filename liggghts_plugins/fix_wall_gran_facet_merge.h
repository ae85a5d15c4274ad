// `fix ID group wall/gran ... [facet_merge_angle DEG]`: LIGGGHTS' granular wall with erodem's
// facet-edge policy on mesh walls (docs/fix_wall_gran.md). erodem registers it under LIGGGHTS' own
// name, so every `fix ... wall/gran` script gets the policy; `facet_merge_angle 0` is the stock
// fix exactly (its own post_force_mesh runs).
//
// Why: a smooth wall meshed as flat facets has valley edges; a sphere there overlaps two facets
// and the stock loop resolves both, i.e. twice k_n and gamma_n (measured on the generated pipe
// wall: contact time -29 %, e 0.72 instead of 0.80). LIGGGHTS' mesh keyword `curvature` does not
// fix it: it only skips a new face contact when a "coplanar" neighbour was handled earlier in the
// same step's triangle order, so the result depends on the triangle numbering and keeps the first
// facet rather than the deepest (docs/fix_wall_gran.md, "LIGGGHTS' curvature").
//
// What changes: post_force_mesh first collects every particle's candidate facet contacts of a
// mesh (the stock closest-point test, resolveTriSphereContactBary), then resolves per particle
// only those that contact::merge_facet_contacts keeps (the deepest of each group of normals
// within the merge angle), each through the stock contact model (impl->compute_force), so every
// LIGGGHTS contact model and every mesh module (fix wear/siem's, stress) sees one contact per
// smooth wall. When the deepest facet of a merged contact changes (a particle sliding or rolling
// across an edge), the new facet's contact takes over the history (tangential spring) of the
// previous step's contact with the nearest normal (contact::continued_contact).
//
// Superquadric particles (atom_style superquadric with `surface superquadric`,
// docs/fix_wall_gran.md "Superquadric particles"): the candidates of a mesh come from the same mesh
// neighbour list (built on the bounding radius), their geometry from superquadric::triangle_contact
// (face, active edge, active corner: overlap, normal, contact point); merging and history hand-over
// are the sphere policy's; each kept contact goes through the SuperquadricWall adapter
// (superquadric_wall.h) instead of LIGGGHTS' sphere adapter. Primitive xplane/yplane/zplane walls:
// the deepest point is the support point along the inward wall normal. Overlaps beyond half the
// smallest half-axis are warned about once per run; the run's largest overlap / smallest half-axis
// is logged at its end.
//
// State: none of its own; the contact history is LIGGGHTS' (fix contacthistory/mesh: migrates
// with the particles, in restart files). Primitive walls with spheres are untouched.
#pragma once

#include <vector>

#include "contact/facet_merge.h"
#include "fix_wall_gran.h"

namespace erodem::plugins {

class ISuperquadricWall;
struct SuperquadricWallContact;

class FixWallGranFacetMerge : public LAMMPS_NS::FixWallGran {
public:
  // Facet merge angle when the keyword is not given [deg] (docs/fix_wall_gran.md, "Default").
  static constexpr double kDefaultMergeAngle = 30.0;

  FixWallGranFacetMerge(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg);

  void init() override;
  void setup(int vflag) override;
  void post_run() override;

  // The unit normal (wall -> particle) of the superquadric contact being resolved, for the mesh
  // modules (fix wear/siem), whose callback only gets the lever arm; nullptr for spheres and
  // outside a contact.
  const double* superquadric_contact_normal() const { return current_normal_; }

  // fix multirate (docs/fix_multirate.md) takes over this wall's mesh contacts: post_force_mesh
  // then resolves none, and fix multirate calls resolve_particle_contacts per particle and
  // contact sub-step instead (spheres, parcels and superquadrics; facet merging on).
  void delegate_mesh_contacts() { delegated_ = true; }
  bool merges_facets() const { return cos_merge_ <= 1.0; }
  // Local particle ip's contacts with the listed local (owned or ghost) triangles of mesh iMesh,
  // resolved as post_force_mesh resolves them: the same candidate test, merge, history hand-over,
  // contact model (impl) and mesh modules (fix wear/siem). The particle's history entries with
  // this mesh that no contact continued are deleted, as the stock clean-up does every step.
  void resolve_particle_contacts(int iMesh, int ip, const int* triangles, int n_triangles);

protected:
  void post_force_mesh(int vflag) override;
  void post_force_primitive(int vflag) override;

private:
  // The fix's arguments without `facet_merge_angle DEG` (which the stock parser would reject),
  // kept alive while the base class parses them.
  struct StrippedArgs {
    std::vector<char*> argv;
    double merge_angle = kDefaultMergeAngle;
    bool given = false;
    const char* bad_value = nullptr; // non-numeric or missing value, reported after construction
  };
  static StrippedArgs strip_merge_keyword(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg);
  // `surface superquadric` with a model combination outside superquadric_gran_styles.h: refused
  // by name before LIGGGHTS' own parser would fall back to its stub.
  static void refuse_unsupported_superquadric_models(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg);
  FixWallGranFacetMerge(LAMMPS_NS::LAMMPS* lmp, StrippedArgs&& args);

  // One candidate contact of a particle with a triangle of the current mesh.
  struct Candidate {
    int particle;  // local atom index
    int triangle;  // local (owned or ghost) triangle index
    double deltan; // distance - radius [m] (< 0: overlap)
    double delta[3]; // centre -> closest point [m]
    double bary[3];
    int barysign;  // 7: face contact
    // Superquadrics only (triangle_contact): normal wall -> particle, centre -> contact point.
    double normal[3];
    double r_c[3];
  };
  // Local indices (ascending) of the mesh's triangles whose neighbour list is not empty: the
  // per-step loops visit these only, in the stock loop's triangle order. Rebuilt when LIGGGHTS
  // rebuilds its neighbour lists (a new neighbor->ncalls), and in setup.
  const std::vector<int>& listed_triangles(int iMesh);
  void collect_candidates(int iMesh);
  // The stock closest-point test of particle iPart against triangle iTri; true if a contact
  // (intersecting, or close for cohesion models) and `c` filled.
  bool sphere_candidate(LAMMPS_NS::TriMesh* mesh, int iPart, int iTri, Candidate& c) const;
  // Sets the per-mesh pointers the contact model reads (the stock loop sets them per mesh).
  void select_mesh(int iMesh);
  void collect_superquadric_candidates(int iMesh);
  // triangle_contact of superquadric iPart with triangle iTri, after the bounding-sphere test;
  // true if they overlap and `c` filled.
  bool superquadric_candidate(LAMMPS_NS::TriMesh* mesh, int iPart, int iTri, Candidate& c) const;
  void resolve_particle(int iMesh, const Candidate* first, int n);
  static void wall_velocity(LAMMPS_NS::TriMesh* mesh, const Candidate& c, double* v_wall);
  void resolve(int iMesh, const Candidate& c, double* history);
  void resolve_superquadric(int iMesh, const Candidate& c, double* history);
  void post_force_superquadric_plane();
  // Overlap bookkeeping of superquadric contacts (warning, end-of-run log).
  void note_overlap(int ip, double overlap);

  bool superquadric_ = false;              // atom_style superquadric (and surface superquadric)
  ISuperquadricWall* superquadric_wall_ = nullptr;  // impl, when surface superquadric
  int plane_dim_ = -1;                     // primitive xplane/yplane/zplane: 0/1/2
  const double* current_normal_ = nullptr;
  double largest_overlap_ratio_ = 0.0;     // this run, this rank: overlap / smallest half-axis
  int largest_overlap_tag_ = 0;
  bool overlap_warned_ = false;

  double merge_angle_;     // [deg]; 0: off
  double cos_merge_;       // > 1 when off
  bool logged_ = false;
  bool delegated_ = false; // mesh contacts resolved by fix multirate

  struct ListedTriangles {
    long long built_at = -1; // neighbor->ncalls when built; -1: to be rebuilt
    std::vector<int> triangles;
  };
  std::vector<ListedTriangles> listed_; // per mesh

  // Scratch, reused every step.
  std::vector<Candidate> candidates_;
  std::vector<erodem::contact::FacetContact> facets_;
  std::vector<int> resolved_as_;
  std::vector<int> resolved_;
  std::vector<int> previous_slot_;
  std::vector<erodem::contact::Vec3> previous_normal_;
  std::vector<bool> previous_free_;
  // One contact's data for the contact model, reused like the stock loop's.
  LIGGGHTS::ContactModels::SurfacesIntersectData sidata_;
};

} // namespace erodem::plugins
