// Facet-edge policy of mesh walls: which of a particle's simultaneous facet contacts with one wall
// mesh are resolved (first brick of the one contact kernel, DESIGN.md; docs/fix_wall_gran.md).
//
// A smooth wall (the pipe) is meshed as flat facets. A particle in the valley between two facets
// overlaps both; resolving both doubles the normal stiffness and damping (contact time 1/sqrt(2),
// e 0.72 instead of 0.80 on the generated pipe wall). Contacts whose unit normals lie within the
// merge angle of each other are therefore one contact of one smooth wall, and only the deepest is
// resolved: for a chordal facetisation (corners on the smooth surface, facets inside it) the
// deepest facet overlap is the overlap with the faceted solid (the nearest facet plane) and, of
// all the candidate overlaps, the one closest to the smooth wall's; max() of the facet overlaps is
// continuous when the particle crosses an edge, so the force magnitude does not jump. Contacts at
// normals further apart (a genuine edge or corner of the geometry, e.g. 90 degrees) stay separate.
//
// Plain functions on small arrays (a particle touches a handful of facets at most); no LIGGGHTS.
#pragma once

#include <vector>

#include "physics/vec3.h"

namespace erodem::contact {

using physics::Vec3;

// One candidate contact of a particle with one facet of a wall mesh.
struct FacetContact {
  int triangle;   // global triangle id: breaks ties of equal overlap, the same on every rank
  double overlap; // [m], radius - distance to the facet; > 0 when intersecting
  Vec3 normal;    // unit contact normal, from the wall to the particle centre
};

// cos(angle) for an angle in degrees, the form the functions below take the merge angle in.
double merge_cosine(double merge_angle_deg);

// For every candidate, the index of the candidate it is resolved as (its own index for a
// resolved contact). Candidates are visited deepest first (ties: lower triangle id first); a
// candidate whose normal is within the merge angle (dot >= cos_merge) of an already resolved
// candidate's normal merges into the first such, otherwise it is resolved itself. The angle is
// measured to the resolved (deepest) contact, not to any member, so a group never spreads wider
// than the merge angle. cos_merge > 1 (or merging off) resolves every candidate.
// `resolved_as` is resized to candidates.size().
void merge_facet_contacts(const std::vector<FacetContact>& candidates, double cos_merge,
                          std::vector<int>& resolved_as);

// The order in which candidates are merged and resolved: deeper first; equal overlaps by lower
// triangle id, so the choice does not depend on the order in which a rank lists its triangles.
bool deeper_first(const FacetContact& a, const FacetContact& b);

// The contacts to resolve (indices into candidates), deepest first.
std::vector<int> resolved_contacts(const std::vector<FacetContact>& candidates, double cos_merge);

// Which earlier contact a resolved contact continues, when its facet is new: the one whose normal
// is closest to `normal`, if within the merge angle, among the `available` ones (normals of the
// particle's contacts with this mesh in the previous step); -1 if none. The merged contact keeps
// that contact's history (tangential spring) when the deepest facet changes under a sliding or
// rolling particle.
int continued_contact(const Vec3& normal, const std::vector<Vec3>& previous_normals,
                      const std::vector<bool>& available, double cos_merge);

} // namespace erodem::contact
