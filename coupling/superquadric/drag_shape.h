// Shape descriptors of a superquadric for the Hoelzer-Sommerfeld drag (docs/model.md eq. 14):
// the volume-equivalent diameter, the sphericity phi from the exact volume and an accurate
// surface area, and - per orientation - the crosswise sphericity phi_perp (from the area projected
// normal to the slip) and the lengthwise phi_par (from half the surface minus the mean area
// projected along directions normal to the slip).
//
// Built once per particle shape: spheres get phi = phi_perp = phi_par = 1 exactly (the term
// (-log phi)^0.2 has an infinite slope at phi = 1, so round-off must not leave a sphere at
// 0.9999), ellipsoids their closed-form shadows, other superquadrics a table of the shadow area
// over the octant of body-frame directions (the body is symmetric in its three planes), 25 x 25
// nodes, bilinear: within 2e-3 of the exact shadow for n <= 4 and 1e-2 for n = 10
// (tests/superquadric; 2-10 s to build on the reference machine). phi is clamped to <= 1.
#pragma once

#include <vector>

#include "superquadric/superquadric.h"

namespace erodem::superquadric {

class DragShape {
 public:
  explicit DragShape(const Shape& s);

  double volume() const { return volume_; }
  double surface_area() const { return area_; }
  double equivalent_diameter() const { return dv_; }
  double sphericity() const { return phi_; }

  // u: slip direction in the body frame (any length > 0).
  double projected_area(const Vec3& u) const;
  double crosswise_sphericity(const Vec3& u) const;
  double lengthwise_sphericity(const Vec3& u) const;

 private:
  Shape s_;
  enum class Kind { Sphere, Ellipsoid, Tabulated } kind_;
  double volume_ = 0, area_ = 0, dv_ = 0, phi_ = 1;
  static constexpr int kNodes = 25;  // per octant angle
  std::vector<double> table_;        // shadow area at (theta_i, phi_j), row-major
};

} // namespace erodem::superquadric
