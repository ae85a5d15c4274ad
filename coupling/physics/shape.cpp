// Ellipsoid and spheroid shape descriptors (see shape.h; derivations in docs/physics.md).
#include "physics/shape.h"

#include <cmath>

#include "physics/constants.h"

namespace erodem::physics {

namespace {

constexpr double kOneThird = 1.0 / 3.0;
// Below this eccentricity the asin(e)/e and atanh(e)/e of the area formulas are replaced by their
// series 1 + e^2/6 and 1 + e^2/3 (error O(e^4) < 1e-16 here) to avoid 0/0 at the sphere.
constexpr double kSmallEccentricity = 1e-4;
constexpr int kAgmMaxIterations = 64;
constexpr double kAgmTolerance = 1e-9;

Vec3 normalized(const Vec3& v) {
  return (1.0 / norm(v)) * v;
}

} // namespace

double volume_equivalent_diameter(double volume) {
  return std::cbrt(6.0 * volume / kPi);
}

double ellipsoid_volume(double a, double b, double c) {
  return 4.0 * kOneThird * kPi * a * b * c;
}

// Surface of revolution of x = a sin t, z = c cos t, integrated in closed form.
double spheroid_surface_area(double a, double c) {
  if (c >= a) { // prolate (or sphere): S = 2 pi a^2 (1 + c/(a e) asin e), e^2 = 1 - a^2/c^2
    const double e = std::sqrt(1.0 - (a * a) / (c * c));
    const double asin_over_e = e < kSmallEccentricity ? 1.0 + e * e / 6.0 : std::asin(e) / e;
    return 2.0 * kPi * a * a * (1.0 + (c / a) * asin_over_e);
  }
  // oblate: S = 2 pi a^2 (1 + (1 - e^2)/e atanh e), e^2 = 1 - c^2/a^2
  const double e = std::sqrt(1.0 - (c * c) / (a * a));
  const double atanh_over_e = e < kSmallEccentricity ? 1.0 + e * e / 3.0 : std::atanh(e) / e;
  return 2.0 * kPi * a * a * (1.0 + (1.0 - e * e) * atanh_over_e);
}

// The shadow of x^T M x <= 1 (M = diag(1/a^2, 1/b^2, 1/c^2)) along n is an ellipse of area
// pi sqrt(det M^-1 n^T M n) = pi a b c sqrt(n^T M n).
double ellipsoid_projected_area(double a, double b, double c, const Vec3& n) {
  const double q = (n[0] / a) * (n[0] / a) + (n[1] / b) * (n[1] / b) + (n[2] / c) * (n[2] / c);
  return kPi * a * b * c * std::sqrt(q);
}

// For viewing directions m(psi) = cos psi e1 + sin psi e2 normal to n, m^T M m is a quadratic form
// with eigenvalues l1 >= l2; the mean of its square root over psi is (2/pi) sqrt(l1) E(1 - l2/l1).
double ellipsoid_mean_longitudinal_area(double a, double b, double c, const Vec3& n) {
  // Helper axis: the body axis least aligned with n, so e1 is well conditioned.
  int k = 0;
  for (int i = 1; i < 3; ++i)
    if (std::fabs(n[i]) < std::fabs(n[k])) k = i;
  Vec3 t{0.0, 0.0, 0.0};
  t[k] = 1.0;
  const Vec3 e1 = normalized(cross(n, t));
  const Vec3 e2 = normalized(cross(n, e1));
  const Vec3 m_diag{1.0 / (a * a), 1.0 / (b * b), 1.0 / (c * c)};
  auto form = [&](const Vec3& u, const Vec3& v) {
    return m_diag[0] * u[0] * v[0] + m_diag[1] * u[1] * v[1] + m_diag[2] * u[2] * v[2];
  };
  const double q11 = form(e1, e1), q22 = form(e2, e2), q12 = form(e1, e2);
  const double mean = 0.5 * (q11 + q22);
  const double half_diff = std::sqrt(0.25 * (q11 - q22) * (q11 - q22) + q12 * q12);
  const double l1 = mean + half_diff;
  const double l2 = std::fmax(0.0, mean - half_diff);
  const double mean_sqrt = 2.0 / kPi * std::sqrt(l1) * elliptic_e(1.0 - l2 / l1);
  return kPi * a * b * c * mean_sqrt;
}

// Arithmetic-geometric mean: E(m) = K(m) (1 - sum_n 2^(n-1) c_n^2), K = pi / (2 AGM(1, sqrt(1-m))),
// c_0^2 = m, c_(n+1) = (a_n - b_n)/2 (Abramowitz & Stegun 17.6).
double elliptic_e(double m) {
  if (m >= 1.0) return 1.0;
  double a = 1.0, b = std::sqrt(1.0 - m);
  double sum = 0.5 * m;
  double weight = 1.0;
  for (int i = 0; i < kAgmMaxIterations; ++i) {
    const double c = 0.5 * (a - b);
    const double a_next = 0.5 * (a + b);
    b = std::sqrt(a * b);
    a = a_next;
    sum += weight * c * c;
    weight *= 2.0;
    // Quadratic convergence: once c < 1e-9 a the next c is < 1e-18 a. Stopping here (not at c = 0)
    // also keeps round-off noise in a - b from being amplified by the doubling weights.
    if (c < kAgmTolerance * a) break;
  }
  return kPi / (2.0 * a) * (1.0 - sum);
}

Vec3 spheroid_half_axes_same_volume(double d, double aspect_ratio) {
  const double a = 0.5 * d / std::cbrt(aspect_ratio); // a^2 c = (d/2)^3 with c = AR a
  return {a, a, aspect_ratio * a};
}

// All sphericities are scale free: evaluated for the spheroid with a = 1, c = AR.
double spheroid_sphericity(double aspect_ratio) {
  const double r_v = std::cbrt(aspect_ratio); // (a^2 c)^(1/3)
  return 4.0 * kPi * r_v * r_v / spheroid_surface_area(1.0, aspect_ratio);
}

namespace {
Vec3 flow_direction(double cos_axis_flow) {
  const double c = std::fmax(-1.0, std::fmin(1.0, cos_axis_flow));
  return {std::sqrt(1.0 - c * c), 0.0, c};
}
} // namespace

double spheroid_crosswise_sphericity(double aspect_ratio, double cos_axis_flow) {
  const double r_v = std::cbrt(aspect_ratio);
  const Vec3 n = flow_direction(cos_axis_flow);
  return kPi * r_v * r_v / ellipsoid_projected_area(1.0, 1.0, aspect_ratio, n);
}

double spheroid_lengthwise_sphericity(double aspect_ratio, double cos_axis_flow) {
  const double r_v = std::cbrt(aspect_ratio);
  const Vec3 n = flow_direction(cos_axis_flow);
  const double longitudinal = ellipsoid_mean_longitudinal_area(1.0, 1.0, aspect_ratio, n);
  return kPi * r_v * r_v / (0.5 * spheroid_surface_area(1.0, aspect_ratio) - longitudinal);
}

} // namespace erodem::physics
