// Contact geometry of a superquadric particle with one wall triangle: overlap, contact normal and
// contact point for face, edge and corner contacts. The geometry half of the wall contact kernel
// for superquadrics (the force law and SIEM accumulation take these three numbers, as for spheres).
//
// Face: the particle's deepest point below the triangle's plane is the support point along the
// inward wall normal; when it projects inside the triangle, the overlap is its depth.
// Edge: the point of the edge segment deepest inside the body (minimum of the body's gauge
// (F + 1)^(1/n1), a convex function along a line); the contact normal is the body's outward normal
// there, made perpendicular to the edge, and the overlap is the distance along it to the surface.
// Corner: the same with the vertex. For a sphere every case reduces to the closest-point contact
// (overlap r - distance), which the tests check.
// Edges and corners that a neighbouring, (nearly) coplanar facet resolves as a face contact are
// passed in as inactive, as LIGGGHTS' mesh does, so that a particle resting on a flat patch made
// of several triangles feels one contact.
#pragma once

#include <array>

#include "superquadric/superquadric.h"

namespace erodem::superquadric {

using Quat = Eigen::Quaterniond;

struct Pose {
  Vec3 x;  // centre [m], world frame
  Quat q;  // body -> world rotation (unit)
};

struct Triangle {
  std::array<Vec3, 3> v;  // vertices [m], world frame
  Vec3 n;                 // unit normal, pointing to the side the particle is on
  std::array<bool, 3> edge_active{true, true, true};    // edge i joins v[i] and v[(i+1)%3]
  std::array<bool, 3> corner_active{true, true, true};  // corner i is v[i]
};

enum class ContactKind { None, Face, Edge, Corner };

struct WallContact {
  ContactKind kind = ContactKind::None;
  double overlap = 0;          // [m], > 0 in contact
  Vec3 normal = Vec3::Zero();  // unit, from the wall towards the particle, world frame
  Vec3 point = Vec3::Zero();   // contact point [m], world frame: midway through the overlap
};

// The contact of the particle with the triangle, or kind None (overlap <= 0 everywhere).
WallContact triangle_contact(const Shape& s, const Pose& pose, const Triangle& tri);

} // namespace erodem::superquadric
