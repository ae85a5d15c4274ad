// The 3-vector of erodem, std::array<double, 3>, and its arithmetic: the physics correlations,
// the frozen field (erodem::field::Vec3 is this type), foam2h5 and the plugin styles all use it,
// so sampled gas values pass straight into the correlations (only coupling/superquadric works on
// Eigen vectors, for its linear algebra). Header-only, inline, no
// allocation: these run per particle per step. std::array lives in namespace std, so
// argument-dependent lookup does not find these operators: code outside erodem::physics brings
// them in with using-declarations (`using erodem::physics::operator+;` ...).
#pragma once

#include <array>
#include <cmath>

namespace erodem::physics {

using Vec3 = std::array<double, 3>;

inline constexpr Vec3 operator+(const Vec3& a, const Vec3& b) {
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
inline constexpr Vec3 operator-(const Vec3& a, const Vec3& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
inline constexpr Vec3 operator*(double s, const Vec3& a) {
  return {s * a[0], s * a[1], s * a[2]};
}
inline constexpr double dot(const Vec3& a, const Vec3& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
inline constexpr Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double norm(const Vec3& a) {
  return std::sqrt(dot(a, a));
}

} // namespace erodem::physics
