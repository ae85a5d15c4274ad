// Drag shape descriptors of a superquadric: see drag_shape.h.
#include "superquadric/drag_shape.h"

#include <algorithm>
#include <cmath>

#include "physics/constants.h"
#include "physics/shape.h"

namespace erodem::superquadric {
namespace {
constexpr double kPi = erodem::physics::kPi;
// Directions normal to u averaged for the tabulated mean shadow (a half circle: A(v) = A(-v)).
constexpr int kLongitudinalSamples = 64;

Vec3 octant_direction(double theta, double phi) {
  return {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
}
}  // namespace

DragShape::DragShape(const Shape& s) : s_(s) {
  volume_ = erodem::superquadric::volume(s);
  dv_ = std::cbrt(6 * volume_ / kPi);
  if (is_ellipsoid(s) && s.a == s.b && s.b == s.c) {
    kind_ = Kind::Sphere;
    volume_ = 4.0 / 3.0 * kPi * s.a * s.a * s.a;
    dv_ = 2 * s.a;
    area_ = 4 * kPi * s.a * s.a;
    phi_ = 1;
    terms_ = physics::hoelzer_sommerfeld_shape_terms(phi_);
    return;
  }
  if (is_ellipsoid(s)) {
    kind_ = Kind::Ellipsoid;
    // Spheroids in closed form (about whichever axis is the odd one), general ellipsoids by
    // quadrature.
    if (s.a == s.b) area_ = physics::spheroid_surface_area(s.a, s.c);
    else if (s.b == s.c) area_ = physics::spheroid_surface_area(s.b, s.a);
    else if (s.a == s.c) area_ = physics::spheroid_surface_area(s.a, s.b);
    else area_ = erodem::superquadric::surface_area(s);
  } else {
    kind_ = Kind::Tabulated;
    area_ = erodem::superquadric::surface_area(s);
    shadow_.resize(kNodes * kNodes);
    for (int i = 0; i < kNodes; ++i)
      for (int j = 0; j < kNodes; ++j)
        shadow_[i * kNodes + j] = erodem::superquadric::projected_area(
            s, octant_direction(0.5 * kPi * i / (kNodes - 1), 0.5 * kPi * j / (kNodes - 1)));
    // The mean shadow normal to a direction depends on |u_x|, |u_y|, |u_z| only (the set of
    // directions normal to a reflected u is the reflected set), so it is tabulated on the same
    // nodes, from the shadow table.
    longitudinal_.resize(kNodes * kNodes);
    for (int i = 0; i < kNodes; ++i)
      for (int j = 0; j < kNodes; ++j) {
        const Vec3 w = octant_direction(0.5 * kPi * i / (kNodes - 1), 0.5 * kPi * j / (kNodes - 1));
        const Vec3 e1 = w.unitOrthogonal(), e2 = w.cross(e1);
        double mean = 0;
        for (int k = 0; k < kLongitudinalSamples; ++k) {
          const double psi = kPi * (k + 0.5) / kLongitudinalSamples;
          mean += interpolate(shadow_, std::cos(psi) * e1 + std::sin(psi) * e2);
        }
        longitudinal_[i * kNodes + j] = mean / kLongitudinalSamples;
      }
  }
  phi_ = std::min(1.0, kPi * dv_ * dv_ / area_);
  terms_ = physics::hoelzer_sommerfeld_shape_terms(phi_);
}

double DragShape::interpolate(const std::vector<double>& table, const Vec3& u) const {
  const Vec3 w = u.normalized();
  // Octant angles of |w|, then bilinear interpolation in the node grid.
  const double th = std::acos(std::min(1.0, std::abs(w[2])));
  const double ph = std::atan2(std::abs(w[1]), std::abs(w[0]));
  const double x = th / (0.5 * kPi) * (kNodes - 1), y = ph / (0.5 * kPi) * (kNodes - 1);
  const int i = std::min(kNodes - 2, int(x)), j = std::min(kNodes - 2, int(y));
  const double fx = x - i, fy = y - j;
  auto at = [&table](int r, int c) { return table[r * kNodes + c]; };
  return (1 - fx) * ((1 - fy) * at(i, j) + fy * at(i, j + 1)) +
         fx * ((1 - fy) * at(i + 1, j) + fy * at(i + 1, j + 1));
}

double DragShape::projected_area(const Vec3& u) const {
  switch (kind_) {
    case Kind::Sphere:
      return kPi * s_.a * s_.a;
    case Kind::Ellipsoid: {
      const Vec3 w = u.normalized();
      return kPi * s_.a * s_.b * s_.c *
             std::sqrt(w[0] * w[0] / (s_.a * s_.a) + w[1] * w[1] / (s_.b * s_.b) +
                       w[2] * w[2] / (s_.c * s_.c));
    }
    case Kind::Tabulated:
      break;
  }
  return interpolate(shadow_, u);
}

double DragShape::mean_longitudinal_area(const Vec3& u) const {
  switch (kind_) {
    case Kind::Sphere:
      return kPi * s_.a * s_.a;
    case Kind::Ellipsoid: {
      const Vec3 w = u.normalized();
      return physics::ellipsoid_mean_longitudinal_area(s_.a, s_.b, s_.c, {w[0], w[1], w[2]});
    }
    case Kind::Tabulated:
      break;
  }
  return interpolate(longitudinal_, u);
}

double DragShape::crosswise_sphericity(const Vec3& u) const {
  if (kind_ == Kind::Sphere) return 1;
  return 0.25 * kPi * dv_ * dv_ / projected_area(u);
}

double DragShape::lengthwise_sphericity(const Vec3& u) const {
  if (kind_ == Kind::Sphere) return 1;
  return 0.25 * kPi * dv_ * dv_ / (0.5 * area_ - mean_longitudinal_area(u));
}

Sphericities DragShape::sphericities(const Vec3& u) const {
  return {phi_, crosswise_sphericity(u), lengthwise_sphericity(u)};
}

Vec3 hoelzer_sommerfeld_drag_force(const DragShape& shape, const Eigen::Quaterniond& body_to_world,
                                   const Vec3& slip, double rho_f, double mu_f, double alpha) {
  if (slip.squaredNorm() == 0.0) return Vec3::Zero();
  const Sphericities s = shape.sphericities(body_to_world.conjugate() * slip);
  const physics::Vec3 f = physics::hoelzer_sommerfeld_drag_force(
      {slip[0], slip[1], slip[2]}, shape.equivalent_diameter(), rho_f, mu_f,
      shape.hoelzer_sommerfeld_terms(), s.phi_perp, s.phi_par, alpha);
  return {f[0], f[1], f[2]};
}

const DragShape& DragShapeTable::get(const Shape& s) {
  const Key key{s.a, s.b, s.c, s.n1, s.n2};
  if (last_ && key == last_key_) return *last_;
  auto& entry = shapes_[key];
  if (!entry) entry = std::make_unique<DragShape>(s);
  last_key_ = key;
  last_ = entry.get();
  return *last_;
}

}  // namespace erodem::superquadric
