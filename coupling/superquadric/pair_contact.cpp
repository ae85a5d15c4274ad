// Superquadric pair contact geometry: see pair_contact.h.
#include "superquadric/pair_contact.h"

#include <array>
#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

namespace erodem::superquadric {
namespace {

struct Body {
  const Shape& s;
  Mat3 R;  // body -> world
  Vec3 x;
};

Vec3 world_support(const Body& b, const Vec3& m) {
  return b.x + b.R * support_point(b.s, b.R.transpose() * m);
}

// f(n) = h_A(n) + h_B(-n) for a unit n, and the R^3 gradient s_A(n) - s_B(-n) of its
// degree-one homogeneous extension (Danskin: the gradient of a support function is the support
// point).
struct Eval {
  double f;
  Vec3 grad, sa, sb;
};
Eval evaluate(const Body& A, const Body& B, const Vec3& n) {
  Eval e;
  e.sa = world_support(A, n);
  e.sb = world_support(B, -n);
  e.grad = e.sa - e.sb;
  e.f = n.dot(e.grad);
  return e;
}

// Gradient of phi(u) = f(normalize(n0 + u1 t1 + u2 t2)) at u.
Eigen::Vector2d grad_u(const Body& A, const Body& B, const Vec3& n0, const Vec3& t1, const Vec3& t2,
                       const Eigen::Vector2d& u) {
  const Vec3 v = n0 + u[0] * t1 + u[1] * t2;
  const double len = v.norm();
  const Vec3 n = v / len;
  const Eval e = evaluate(A, B, n);
  const Vec3 gt = (e.grad - e.grad.dot(n) * n) / len;
  return {gt.dot(t1), gt.dot(t2)};
}

Vec3 normal_at(const Vec3& n0, const Vec3& t1, const Vec3& t2, const Eigen::Vector2d& u) {
  return (n0 + u[0] * t1 + u[1] * t2).normalized();
}

} // namespace

PairContact pair_contact(const Shape& a, const Pose& pa, const Shape& b, const Pose& pb,
                         const Vec3& warm_normal) {
  const Body A{a, pa.q.normalized().toRotationMatrix(), pa.x};
  const Body B{b, pb.q.normalized().toRotationMatrix(), pb.x};
  const double scale = std::max({a.a, a.b, a.c, b.a, b.b, b.c});
  PairContact out;

  // Separating-axis screen on the line of centres, the six body axes and their nine cross
  // products (the axes that separate box-like bodies): one negative f proves the pair apart.
  const Vec3 d = pb.x - pa.x;
  std::array<Vec3, 16> axes;
  int na = 0;
  if (d.norm() > 0) axes[na++] = d.normalized();
  for (int i = 0; i < 3; ++i) axes[na++] = A.R.col(i), axes[na++] = B.R.col(i);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const Vec3 c = A.R.col(i).cross(B.R.col(j));
      if (c.norm() > 1e-6 && na < 16) axes[na++] = c.normalized();
    }
  Vec3 best_axis = Vec3::Zero();
  double best_f = 1e300;
  for (int k = 0; k < na; ++k)
    for (double sign : {1.0, -1.0}) {
      const double f = evaluate(A, B, sign * axes[k]).f;
      if (f < 0) return out;
      if (f < best_f) best_f = f, best_axis = sign * axes[k];
    }

  // Minimise f on the unit sphere: Newton in the tangent plane with a finite-difference Hessian
  // of the analytic gradient, backtracking on f, re-centred on every accepted point.
  // Start from the previous normal if there is one (continuity of the contact across steps),
  // else from the lowest of the screened axes: f may have several local minima on the sphere
  // (elongated bodies side by side), and the screen's best is nearer the global one than the
  // line of centres alone.
  Vec3 n = warm_normal.norm() > 0 ? Vec3(warm_normal.normalized()) : best_axis;
  Eval cur = evaluate(A, B, n);
  const double gtol = 1e-13 * scale;
  for (int it = 0; it < 200; ++it) {
    out.iterations = it + 1;
    if (cur.f < 0) return out;  // separated along n
    const Vec3 t1 = n.unitOrthogonal(), t2 = n.cross(t1);
    const Eigen::Vector2d zero(0, 0);
    const Eigen::Vector2d g = grad_u(A, B, n, t1, t2, zero);
    // Converged when the gradient's tangential part is round-off of its size (s_A - s_B parallel
    // to n to ~1e-12 rad).
    if (g.norm() < gtol || g.norm() < 1e-12 * cur.grad.norm()) break;
    const double h = 1e-7;
    Eigen::Matrix2d H;
    H.col(0) = (grad_u(A, B, n, t1, t2, Eigen::Vector2d(h, 0)) - g) / h;
    H.col(1) = (grad_u(A, B, n, t1, t2, Eigen::Vector2d(0, h)) - g) / h;
    H = 0.5 * (H + H.transpose()).eval();
    Eigen::Vector2d step;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(H);
    if (eig.eigenvalues().minCoeff() > 1e-12 * std::abs(cur.f + scale)) {
      step = -H.ldlt().solve(g);
    } else {
      // Not convex here (deep overlaps of elongated bodies start there): steepest descent,
      // from the largest step the chart allows, backtracked below.
      step = -g * (0.5 / g.norm());
    }
    const double max_step = 0.5;  // radians: keep the tangent-plane chart honest
    if (step.norm() > max_step) step *= max_step / step.norm();
    bool accepted = false;
    for (int ls = 0; ls < 40; ++ls) {
      const Vec3 trial = normal_at(n, t1, t2, step);
      const Eval e = evaluate(A, B, trial);
      if (e.f <= cur.f + 1e-4 * g.dot(step)) {
        n = trial, cur = e, accepted = true;
        break;
      }
      step *= 0.5;
    }
    if (!accepted || step.norm() < 1e-15) break;
  }
  if (!(cur.f > 0)) return out;
  out.touching = true;
  out.overlap = cur.f;
  out.normal = n;
  out.point = 0.5 * (cur.sa + cur.sb);
  return out;
}

} // namespace erodem::superquadric
