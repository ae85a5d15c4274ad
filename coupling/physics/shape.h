// Shape descriptors of ellipsoidal particles for the non-spherical drag (Hoelzer & Sommerfeld 2008,
// docs/model.md eq. 14) and same-mass shapes (paper Fig. 12): volume-equivalent diameter, exact spheroid
// surface area, sphericity phi, crosswise sphericity phi_perp and lengthwise sphericity phi_par as
// functions of aspect ratio and orientation to the flow. Derivations and tests: docs/physics.md.
//
// Conventions: a spheroid has half-axes (a, a, c), c along its symmetry axis; aspect ratio
// AR = c/a (> 1 prolate, < 1 oblate). Directions are unit vectors in the particle's body frame.
// Lengths in m, areas in m2. Not on the per-step path of spheres; cheap enough for it anyway.
#pragma once

#include "physics/vec3.h"

namespace erodem::physics {

// Diameter of the sphere of the given volume [m3]: (6 V / pi)^(1/3).
double volume_equivalent_diameter(double volume);

// Volume of the ellipsoid with half-axes a, b, c: 4/3 pi a b c.
double ellipsoid_volume(double a, double b, double c);

// Exact surface area of the spheroid (a, a, c) (prolate: asin form, oblate: atanh form).
double spheroid_surface_area(double a, double c);

// Area of the ellipsoid's shadow on a plane normal to unit direction n (body frame):
// pi a b c sqrt((n_x/a)^2 + (n_y/b)^2 + (n_z/c)^2).
double ellipsoid_projected_area(double a, double b, double c, const Vec3& n);

// Mean projected area over all viewing directions normal to the flow direction n (the
// "longitudinal" cross-section of Hoelzer & Sommerfeld), in closed form with an elliptic integral.
double ellipsoid_mean_longitudinal_area(double a, double b, double c, const Vec3& n);

// Complete elliptic integral of the second kind E(m), parameter m = k^2 in [0, 1] (AGM).
double elliptic_e(double m);

// Half-axes (a, a, c) of the spheroid of aspect ratio c/a with the volume of a sphere of
// diameter d (same mass at equal density).
Vec3 spheroid_half_axes_same_volume(double d, double aspect_ratio);

// Sphericity of a spheroid: surface of the volume-equivalent sphere / actual surface.
double spheroid_sphericity(double aspect_ratio);

// Crosswise sphericity: cross-section of the volume-equivalent sphere / area projected normal to
// the flow; cos_axis_flow = cosine of the angle between symmetry axis and flow (1: axial flow).
double spheroid_crosswise_sphericity(double aspect_ratio, double cos_axis_flow);

// Lengthwise sphericity: cross-section of the volume-equivalent sphere / (half the surface minus
// the mean longitudinal projected area) (Hoelzer & Sommerfeld 2008).
double spheroid_lengthwise_sphericity(double aspect_ratio, double cos_axis_flow);

} // namespace erodem::physics
