// Superquadric particle geometry (Barr 1981; docs/model.md eq. 29) in the particle's body frame:
//   F(x) = (|x/a|^n2 + |y/b|^n2)^(n1/n2) + |z/c|^n1 - 1,   F < 0 inside, 0 on the surface.
// Half-axes a, b, c [m]; blockiness n1 (along z) and n2 (in the x-y plane), both >= 2 so the body
// is convex and F is twice differentiable (the contact Newton solves need the Hessian).
// n1 = n2 = 2 is an ellipsoid.
//
// Mass properties in closed form (Jaklic, Leonardis & Solina, "Segmentation and Recovery of
// Superquadrics", 2000, ch. 2, beta-function forms); surface integrals (area, projected area) by
// composite Gauss-Legendre quadrature over the body's radial parametrisation, which is smooth for
// n >= 2 (the signed-power parametrisation of the book is not: its derivatives blow up at the
// edges of blocky bodies). Eigen carries the small linear algebra; nothing here knows LIGGGHTS.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace erodem::superquadric {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

struct Shape {
  double a = 0, b = 0, c = 0;  // half-axes along body x, y, z [m]
  double n1 = 2, n2 = 2;       // blockiness: n1 for z, n2 in the x-y plane [-]
};

// Empty when the shape is valid; otherwise what is wrong, naming the parameter and the limit.
const char* shape_error(const Shape& s);

bool is_ellipsoid(const Shape& s);

// F(x) (dimensionless), its gradient [1/m] and Hessian [1/m^2], x in the body frame [m].
double inside_outside(const Shape& s, const Vec3& x);
Vec3 gradient(const Shape& s, const Vec3& x);
Mat3 hessian(const Shape& s, const Vec3& x);

// The surface point on the ray from the centre along unit direction u: F + 1 is homogeneous of
// degree n1, so r(u) = (F(u) + 1)^(-1/n1).
double radius_along(const Shape& s, const Vec3& u);

// Support point: the surface point farthest along direction d (not necessarily unit), i.e. where
// the outward normal is parallel to d. Closed form from grad F = lambda d.
Vec3 support_point(const Shape& s, const Vec3& d);

// Volume [m3] and principal moments of inertia per unit density [m5] (body axes x, y, z).
double volume(const Shape& s);
Vec3 inertia_per_density(const Shape& s);

// Radius of the smallest centred sphere holding the body [m]: the farthest surface point, found
// to about 1e-12 relative and rounded up by 1e-9, so contact detection on it is conservative.
double bounding_radius(const Shape& s);

// Surface area [m2] (spheroids: 1e-12 relative against the closed form; blocky bodies up to
// n = 10 checked to 2e-5 against an independent triangulation). 0.1-0.5 s a call: once per shape.
double surface_area(const Shape& s);

// Area of the body's shadow on a plane normal to the direction u (body frame) [m2], to about
// 1e-12 relative: the silhouette traced through support points (2-7 ms a call on the reference
// machine, so a drag law tabulates it per shape rather than calling it per step).
double projected_area(const Shape& s, const Vec3& u);

} // namespace erodem::superquadric
