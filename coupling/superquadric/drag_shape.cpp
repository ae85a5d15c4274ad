// Drag shape descriptors of a superquadric: see drag_shape.h.
#include "superquadric/drag_shape.h"

#include <algorithm>
#include <cmath>

#include "physics/constants.h"
#include "physics/shape.h"

namespace erodem::superquadric {
namespace {
constexpr double kPi = erodem::physics::kPi;
}

DragShape::DragShape(const Shape& s) : s_(s) {
  volume_ = erodem::superquadric::volume(s);
  dv_ = std::cbrt(6 * volume_ / kPi);
  if (is_ellipsoid(s) && s.a == s.b && s.b == s.c) {
    kind_ = Kind::Sphere;
    volume_ = 4.0 / 3.0 * kPi * s.a * s.a * s.a;
    dv_ = 2 * s.a;
    area_ = 4 * kPi * s.a * s.a;
    phi_ = 1;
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
    table_.resize(kNodes * kNodes);
    for (int i = 0; i < kNodes; ++i)
      for (int j = 0; j < kNodes; ++j) {
        const double th = 0.5 * kPi * i / (kNodes - 1), ph = 0.5 * kPi * j / (kNodes - 1);
        const Vec3 u(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
        table_[i * kNodes + j] = erodem::superquadric::projected_area(s, u);
      }
  }
  phi_ = std::min(1.0, kPi * dv_ * dv_ / area_);
}

double DragShape::projected_area(const Vec3& u) const {
  const Vec3 w = u.normalized();
  switch (kind_) {
    case Kind::Sphere:
      return kPi * s_.a * s_.a;
    case Kind::Ellipsoid:
      return kPi * s_.a * s_.b * s_.c *
             std::sqrt(w[0] * w[0] / (s_.a * s_.a) + w[1] * w[1] / (s_.b * s_.b) + w[2] * w[2] / (s_.c * s_.c));
    case Kind::Tabulated:
      break;
  }
  // Octant angles of |w|, then bilinear interpolation in the node grid.
  const double th = std::acos(std::min(1.0, std::abs(w[2])));
  const double ph = std::atan2(std::abs(w[1]), std::abs(w[0]));
  const double x = th / (0.5 * kPi) * (kNodes - 1), y = ph / (0.5 * kPi) * (kNodes - 1);
  const int i = std::min(kNodes - 2, int(x)), j = std::min(kNodes - 2, int(y));
  const double fx = x - i, fy = y - j;
  auto at = [this](int r, int c) { return table_[r * kNodes + c]; };
  return (1 - fx) * ((1 - fy) * at(i, j) + fy * at(i, j + 1)) + fx * ((1 - fy) * at(i + 1, j) + fy * at(i + 1, j + 1));
}

double DragShape::crosswise_sphericity(const Vec3& u) const {
  if (kind_ == Kind::Sphere) return 1;
  return 0.25 * kPi * dv_ * dv_ / projected_area(u);
}

double DragShape::lengthwise_sphericity(const Vec3& u) const {
  if (kind_ == Kind::Sphere) return 1;
  // Mean shadow over the directions normal to u (a half circle suffices: A(v) = A(-v)).
  const Vec3 w = u.normalized();
  const Vec3 e1 = w.unitOrthogonal(), e2 = w.cross(e1);
  constexpr int kSamples = 64;
  double mean = 0;
  for (int k = 0; k < kSamples; ++k) {
    const double psi = kPi * (k + 0.5) / kSamples;
    mean += projected_area(std::cos(psi) * e1 + std::sin(psi) * e2);
  }
  mean /= kSamples;
  return 0.25 * kPi * dv_ * dv_ / (0.5 * area_ - mean);
}

} // namespace erodem::superquadric
