// Superquadric geometry: see superquadric.h for conventions and sources.
#include "superquadric/superquadric.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "physics/constants.h"

namespace erodem::superquadric {
namespace {

constexpr double kPi = erodem::physics::kPi;

double sgn(double v) { return v > 0 ? 1.0 : (v < 0 ? -1.0 : 0.0); }

// Euler's beta function B(x, y) = Gamma(x) Gamma(y) / Gamma(x + y), through log-gamma so that the
// small epsilons of blocky shapes do not overflow Gamma.
double beta(double x, double y) { return std::exp(std::lgamma(x) + std::lgamma(y) - std::lgamma(x + y)); }

// The in-plane part S = |x/a|^n2 + |y/b|^n2 of the shape function.
double in_plane(const Shape& s, const Vec3& x) {
  return std::pow(std::abs(x[0] / s.a), s.n2) + std::pow(std::abs(x[1] / s.b), s.n2);
}

// Gauss-Legendre nodes and weights on [-1, 1] (Newton on the Legendre recurrence; exact to
// round-off for the orders used here).
struct GaussRule {
  std::vector<double> x, w;
};
GaussRule gauss_legendre(int n) {
  GaussRule g{std::vector<double>(n), std::vector<double>(n)};
  for (int i = 0; i < n; ++i) {
    double z = std::cos(kPi * (i + 0.75) / (n + 0.5));
    double dp = 0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1, p1 = z;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2 * k - 1) * z * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (z * p1 - p0) / (z * z - 1);
      const double dz = p1 / dp;
      z -= dz;
      if (std::abs(dz) < 1e-16) break;
    }
    g.x[i] = z;
    g.w[i] = 2 / ((1 - z * z) * dp * dp);
  }
  return g;
}
const GaussRule& rule8() {
  static const GaussRule g = gauss_legendre(8);
  return g;
}

// Integrates f(theta, phi) * sin(theta) over the octant theta, phi in [0, pi/2] with panels x
// panels composite 8-point Gauss cells.
template <class F> double octant_integral(F&& f, int panels) {
  const GaussRule& g = rule8();
  const double h = 0.5 * kPi / panels;
  double sum = 0;
  for (int it = 0; it < panels; ++it)
    for (int ig = 0; ig < 8; ++ig) {
      const double th = h * (it + 0.5 * (g.x[ig] + 1));
      const double wt = 0.5 * h * g.w[ig] * std::sin(th);
      for (int ip = 0; ip < panels; ++ip)
        for (int jg = 0; jg < 8; ++jg) {
          const double ph = h * (ip + 0.5 * (g.x[jg] + 1));
          sum += wt * 0.5 * h * g.w[jg] * f(th, ph);
        }
    }
  return sum;
}

// Doubles the panel count until two successive results agree to 1e-12 relative (or 256 panels).
template <class F> double converged_octant_integral(F&& f) {
  double prev = octant_integral(f, 4);
  for (int panels = 8; panels <= 256; panels *= 2) {
    const double next = octant_integral(f, panels);
    if (std::abs(next - prev) <= 1e-12 * std::abs(next)) return next;
    prev = next;
  }
  return prev;
}

Vec3 direction(double theta, double phi) {
  return {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
}

} // namespace

const char* shape_error(const Shape& s) {
  if (!(s.a > 0) || !(s.b > 0) || !(s.c > 0)) return "half-axes a, b, c must be > 0";
  if (!(s.n1 >= 2) || !(s.n2 >= 2)) return "blockiness n1, n2 must be >= 2 (convex, smooth)";
  if (!std::isfinite(s.a + s.b + s.c + s.n1 + s.n2)) return "shape parameters must be finite";
  return "";
}

bool is_ellipsoid(const Shape& s) { return s.n1 == 2 && s.n2 == 2; }

double inside_outside(const Shape& s, const Vec3& x) {
  return std::pow(in_plane(s, x), s.n1 / s.n2) + std::pow(std::abs(x[2] / s.c), s.n1) - 1;
}

Vec3 gradient(const Shape& s, const Vec3& x) {
  const double S = in_plane(s, x);
  Vec3 g = Vec3::Zero();
  if (S > 0) {
    // dF/dx = n1 S^(n1/n2 - 1) |x/a|^(n2-1) sgn(x) / a; at S = 0 the limit is 0 because n1 >= 2.
    const double f = s.n1 * std::pow(S, s.n1 / s.n2 - 1);
    g[0] = f * std::pow(std::abs(x[0] / s.a), s.n2 - 1) * sgn(x[0]) / s.a;
    g[1] = f * std::pow(std::abs(x[1] / s.b), s.n2 - 1) * sgn(x[1]) / s.b;
  }
  g[2] = s.n1 * std::pow(std::abs(x[2] / s.c), s.n1 - 1) * sgn(x[2]) / s.c;
  return g;
}

Mat3 hessian(const Shape& s, const Vec3& x) {
  Mat3 h = Mat3::Zero();
  const double S = in_plane(s, x);
  const double q = s.n1 / s.n2;
  const double u = std::abs(x[0] / s.a), v = std::abs(x[1] / s.b);
  if (S > 0) {
    // F = S^q + ..., so F_ij = q (q-1) S^(q-2) S_i S_j + q S^(q-1) S_ij (i, j in x, y).
    const double Sx = s.n2 * std::pow(u, s.n2 - 1) * sgn(x[0]) / s.a;
    const double Sy = s.n2 * std::pow(v, s.n2 - 1) * sgn(x[1]) / s.b;
    const double Sxx = s.n2 * (s.n2 - 1) * std::pow(u, s.n2 - 2) / (s.a * s.a);
    const double Syy = s.n2 * (s.n2 - 1) * std::pow(v, s.n2 - 2) / (s.b * s.b);
    const double c1 = q * (q - 1) * std::pow(S, q - 2), c2 = q * std::pow(S, q - 1);
    h(0, 0) = c1 * Sx * Sx + c2 * Sxx;
    h(1, 1) = c1 * Sy * Sy + c2 * Syy;
    h(0, 1) = h(1, 0) = c1 * Sx * Sy;
  } else if (s.n1 == 2) {
    // On the z axis the in-plane part is (superellipse norm)^2: finite only for n1 = 2; take its
    // value along the axes (the Hessian only guides Newton steps).
    h(0, 0) = 2 / (s.a * s.a);
    h(1, 1) = 2 / (s.b * s.b);
  }
  h(2, 2) = s.n1 * (s.n1 - 1) * std::pow(std::abs(x[2] / s.c), s.n1 - 2) / (s.c * s.c);
  return h;
}

double radius_along(const Shape& s, const Vec3& u) {
  return std::pow(inside_outside(s, u) + 1, -1 / s.n1);
}

Vec3 support_point(const Shape& s, const Vec3& d) {
  // grad F = lambda d with X = |x/a|, Y = |y/b|, Z = |z/c| gives (derivation in
  // docs/physics.md, "Superquadric geometry"): X = t p^(1/(n2-1)), Y = t q^(1/(n2-1)),
  // Z = t (P^(n1/n2 - 1) r)^(1/(n1-1)) with p = a|d_x|, q = b|d_y|, r = c|d_z|,
  // P = p^(n2/(n2-1)) + q^(n2/(n2-1)), and t from F = 0.
  const double p = s.a * std::abs(d[0]), q = s.b * std::abs(d[1]), r = s.c * std::abs(d[2]);
  const double e2 = 1 / (s.n2 - 1), e1 = 1 / (s.n1 - 1);
  const double P = std::pow(p, s.n2 * e2) + std::pow(q, s.n2 * e2);
  if (!(P > 0)) return {0, 0, s.c * (d[2] >= 0 ? 1 : -1)};
  const double zfac = std::pow(std::pow(P, s.n1 / s.n2 - 1) * r, e1);
  const double t = std::pow(std::pow(P, s.n1 / s.n2) + std::pow(zfac, s.n1), -1 / s.n1);
  return {s.a * t * std::pow(p, e2) * sgn(d[0]), s.b * t * std::pow(q, e2) * sgn(d[1]),
          s.c * t * zfac * sgn(d[2])};
}

double volume(const Shape& s) {
  // V = 2 a b c e1 e2 B(e1/2 + 1, e1) B(e2/2, e2/2), e_i = 2 / n_i (Jaklic et al. 2000, eq. 2.60).
  const double e1 = 2 / s.n1, e2 = 2 / s.n2;
  return 2 * s.a * s.b * s.c * e1 * e2 * beta(e1 / 2 + 1, e1) * beta(e2 / 2, e2 / 2);
}

Vec3 inertia_per_density(const Shape& s) {
  // Jaklic et al. 2000, eqs. 2.62-2.64 (principal moments about the body axes).
  const double e1 = 2 / s.n1, e2 = 2 / s.n2;
  const double k = 0.5 * s.a * s.b * s.c * e1 * e2;
  const double in_plane_term = beta(1.5 * e2, 0.5 * e2) * beta(0.5 * e1, 2 * e1 + 1);
  const double axial_term = 4 * beta(0.5 * e2, 0.5 * e2 + 1) * beta(1.5 * e1, e1 + 1);
  return {k * (s.b * s.b * in_plane_term + s.c * s.c * axial_term),
          k * (s.a * s.a * in_plane_term + s.c * s.c * axial_term),
          k * (s.a * s.a + s.b * s.b) * in_plane_term};
}

double bounding_radius(const Shape& s) {
  if (is_ellipsoid(s)) return std::max({s.a, s.b, s.c}) * (1 + 1e-12);
  // The farthest surface point lies in the octant (the body is symmetric in each coordinate
  // plane): a coarse scan of the ray radius, then a zooming scan around the best ray.
  double best = 0, bt = 0, bp = 0;
  const int n = 128;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) {
      const double th = 0.5 * kPi * i / n, ph = 0.5 * kPi * j / n;
      const double r = radius_along(s, direction(th, ph));
      if (r > best) best = r, bt = th, bp = ph;
    }
  double span = 0.5 * kPi / n;
  for (int level = 0; level < 12; ++level) {
    const double ct = bt, cp = bp;
    for (int i = -10; i <= 10; ++i)
      for (int j = -10; j <= 10; ++j) {
        const double th = std::clamp(ct + span * i / 10, 0.0, 0.5 * kPi);
        const double ph = std::clamp(cp + span * j / 10, 0.0, 0.5 * kPi);
        const double r = radius_along(s, direction(th, ph));
        if (r > best) best = r, bt = th, bp = ph;
      }
    span /= 5;
  }
  return best * (1 + 1e-9);  // round up: a detection radius must never be short of the body
}

double surface_area(const Shape& s) {
  // dS = r^3 |grad F| / n1 dOmega on the surface point x = r(u) u (F + 1 homogeneous of degree
  // n1, so x . grad F = n1 there); eight octants.
  auto dS = [&s](double th, double ph) {
    const Vec3 u = direction(th, ph);
    const double r = radius_along(s, u);
    return r * r * r * gradient(s, r * u).norm() / s.n1;
  };
  return 8 * converged_octant_integral(dS);
}

double projected_area(const Shape& s, const Vec3& u) {
  // The shadow on the plane normal to u is a convex region whose boundary point with outward
  // normal e (e in that plane) is the projection of support_point(e). Its area is a fan of
  // triangles from the centre over boundary points plus, on each chord, the cap estimated as
  // 4/3 of the triangle to the arc's midpoint (Archimedes' parabola quadrature), refined
  // adaptively until a segment's estimate agrees with its two halves'.
  // Where e has a zero body component the support point moves as |e_i|^(1/(n-1)) (an infinite
  // slope on the near-flat sides of blocky bodies, where a rounding error of 1e-16 in e moves
  // the point by 1e-2 of the body): the circle of directions is cut at the directions w x axis_i,
  // built so that their i-th component is exactly zero, each arc is walked from its nearer end
  // by an angle delta = (B - A) g(t), g(t) = t^k / (t^k + (1-t)^k), k = max(n1, n2) - 1 (the point
  // is then smooth in t), and neighbouring arcs share their end points exactly.
  const Vec3 w = u.normalized();
  const Vec3 e1 = w.unitOrthogonal(), e2 = w.cross(e1);
  using P2 = Eigen::Vector2d;
  auto cross2 = [](const P2& a, const P2& b) { return a[0] * b[1] - a[1] * b[0]; };
  auto estimate = [&](const P2& p0, const P2& pm, const P2& p1) {
    return 0.5 * cross2(p0, p1) + 4.0 / 3.0 * std::abs(0.5 * cross2(pm - p0, p1 - p0));
  };
  auto project = [&](const Vec3& d) {
    const Vec3 p = support_point(s, d);
    return P2(p.dot(e1), p.dot(e2));
  };
  struct Cut { double angle; Vec3 dir; };
  std::vector<Cut> cuts;
  for (int i = 0; i < 3; ++i) {
    const Vec3 c = w.cross(Vec3::Unit(i));
    if (c.norm() < 1e-12) continue;  // viewing along this axis: no zero crossing on the circle
    for (const Vec3& d : {Vec3(c.normalized()), Vec3(-c.normalized())})
      cuts.push_back({std::atan2(d.dot(e2), d.dot(e1)), d});
  }
  std::sort(cuts.begin(), cuts.end(), [](const Cut& x, const Cut& y) { return x.angle < y.angle; });
  cuts.push_back({cuts.front().angle + 2 * kPi, cuts.front().dir});
  const double k = std::max(s.n1, s.n2) - 1;
  const double r = std::max({s.a, s.b, s.c});
  const double tol = 1e-14 * r * r;  // per segment
  double area = 0;
  struct Seg { double t0, t1; P2 p0, pm, p1; int depth; };
  std::vector<Seg> stack;
  for (std::size_t arc = 0; arc + 1 < cuts.size(); ++arc) {
    const Cut& A = cuts[arc];
    const Cut& B = cuts[arc + 1];
    const double span = B.angle - A.angle;
    if (span < 1e-15) continue;
    const P2 pa = project(A.dir), pb = project(B.dir);
    auto boundary = [&](double t) {
      if (t <= 0) return pa;
      if (t >= 1) return pb;
      const double near = std::min(t, 1 - t);
      const double delta = span * std::pow(near, k) / (std::pow(t, k) + std::pow(1 - t, k));
      const Vec3 d = t <= 0.5 ? Vec3(std::cos(delta) * A.dir + std::sin(delta) * w.cross(A.dir))
                              : Vec3(std::cos(delta) * B.dir - std::sin(delta) * w.cross(B.dir));
      return project(d);
    };
    const int start = 16;
    for (int j = start - 1; j >= 0; --j) {
      const double a0 = double(j) / start, a1 = double(j + 1) / start;
      stack.push_back({a0, a1, boundary(a0), boundary(0.5 * (a0 + a1)), boundary(a1), 0});
    }
    while (!stack.empty()) {
      const Seg g = stack.back();
      stack.pop_back();
      const double mid = 0.5 * (g.t0 + g.t1);
      const P2 q0 = boundary(0.5 * (g.t0 + mid)), q1 = boundary(0.5 * (mid + g.t1));
      const double whole = estimate(g.p0, g.pm, g.p1);
      const double halves = estimate(g.p0, q0, g.pm) + estimate(g.pm, q1, g.p1);
      if (std::abs(whole - halves) <= tol || g.depth >= 30) {
        area += halves;
        continue;
      }
      stack.push_back({mid, g.t1, g.pm, q1, g.p1, g.depth + 1});
      stack.push_back({g.t0, mid, g.p0, q0, g.pm, g.depth + 1});
    }
  }
  return area;
}

} // namespace erodem::superquadric
