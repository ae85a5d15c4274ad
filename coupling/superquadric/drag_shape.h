// Shape descriptors of a superquadric for the Hoelzer-Sommerfeld drag (docs/model.md eq. 14):
// the volume-equivalent diameter, the sphericity phi from the exact volume and an accurate
// surface area, and - per orientation - the crosswise sphericity phi_perp (from the area projected
// normal to the slip) and the lengthwise phi_par (from half the surface minus the mean area
// projected along directions normal to the slip).
//
// Built once per particle shape: spheres get phi = phi_perp = phi_par = 1 exactly (the term
// (-log phi)^0.2 has an infinite slope at phi = 1, so round-off must not leave a sphere at
// 0.9999), ellipsoids their closed-form shadows (and the elliptic-integral mean shadow for
// phi_par), other superquadrics a table of the shadow area over the octant of body-frame
// directions (the body is symmetric in its three planes), 25 x 25 nodes, bilinear: within 2e-3 of
// the exact shadow for n <= 4 and 1e-2 for n = 10 (tests/superquadric; 2-10 s to build on the
// reference machine), and a second table of the mean shadow normal to each node direction (from
// the first, 64 directions), so that a per-step phi_par costs two table look-ups.
// phi is clamped to <= 1.
#pragma once

#include <map>
#include <memory>
#include <tuple>
#include <vector>

#include "physics/drag.h"
#include "superquadric/superquadric.h"

namespace erodem::superquadric {

// The three sphericities of Hoelzer & Sommerfeld (2008) at one orientation to the slip.
struct Sphericities {
  double phi = 1;       // surface of the volume-equivalent sphere / surface
  double phi_perp = 1;  // crosswise: pi d_v^2/4 / shadow normal to the slip
  double phi_par = 1;   // lengthwise: pi d_v^2/4 / (surface/2 - mean shadow viewed normal to the slip)
};

class DragShape {
 public:
  explicit DragShape(const Shape& s);

  double volume() const { return volume_; }
  double surface_area() const { return area_; }
  double equivalent_diameter() const { return dv_; }
  double sphericity() const { return phi_; }
  // The phi-only factors of eq. 14 (physics/drag.h), computed once with the shape.
  const physics::HoelzerSommerfeldShapeTerms& hoelzer_sommerfeld_terms() const { return terms_; }

  // u: slip direction in the body frame (any length > 0).
  double projected_area(const Vec3& u) const;
  // Mean shadow over the viewing directions normal to u (Hoelzer & Sommerfeld's longitudinal one).
  double mean_longitudinal_area(const Vec3& u) const;
  double crosswise_sphericity(const Vec3& u) const;
  double lengthwise_sphericity(const Vec3& u) const;
  Sphericities sphericities(const Vec3& u) const;

 private:
  // Bilinear look-up of a table over the octant angles of |u|.
  double interpolate(const std::vector<double>& table, const Vec3& u) const;

  Shape s_;
  enum class Kind { Sphere, Ellipsoid, Tabulated } kind_;
  double volume_ = 0, area_ = 0, dv_ = 0, phi_ = 1;
  physics::HoelzerSommerfeldShapeTerms terms_{};
  static constexpr int kNodes = 25;  // per octant angle
  std::vector<double> shadow_;       // shadow area at (theta_i, phi_j), row-major
  std::vector<double> longitudinal_; // mean shadow normal to (theta_i, phi_j)
};

// Hoelzer-Sommerfeld drag force [N] (docs/model.md eq. 14, physics/drag.h) on a body of this shape
// with orientation body_to_world (unit) in the world-frame slip u_f - v [m/s]: Re on d_v, the
// sphericities at the slip's body-frame direction, C_D on pi d_v^2 / 4. The correlation gives a
// magnitude only, so the force is along the slip (no shape-induced side force). alpha is the
// coarse-graining ratio (physics/coarse_graining.h).
Vec3 hoelzer_sommerfeld_drag_force(const DragShape& shape, const Eigen::Quaterniond& body_to_world,
                                   const Vec3& slip, double rho_f, double mu_f, double alpha = 1.0);

// The DragShape of every distinct shape met so far, built on first use (a blocky body's takes
// seconds, an ellipsoid's microseconds), so a particle loop looks its shape up instead of
// rebuilding it. Keyed by the exact half-axes and blockiness. References stay valid while the
// table lives.
class DragShapeTable {
 public:
  const DragShape& get(const Shape& s);
  std::size_t size() const { return shapes_.size(); }

 private:
  using Key = std::tuple<double, double, double, double, double>;
  std::map<Key, std::unique_ptr<DragShape>> shapes_;
  Key last_key_{};                     // consecutive particles mostly share a shape
  const DragShape* last_ = nullptr;
};

}  // namespace erodem::superquadric
