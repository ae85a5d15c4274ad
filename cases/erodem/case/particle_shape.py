"""Particle shapes of the dem stage: [particles] shape, aspect_ratio, blockiness (docs/erodem_case.md).

Every shape has the volume, hence the mass, of the sphere of particles.diameter (d): the shape
study compares shapes at the same mass (docs/physics.md "Particle shapes of the case tool").
The body is axisymmetric about its z axis, half-axes a = b (equatorial) and c = aspect_ratio x a:

  sphere        a = b = c = d/2 (aspect_ratio and blockiness unused)
  prolate       ellipsoid, aspect_ratio = c/a > 1: a = (d/2) aspect_ratio^(-1/3)
  oblate        ellipsoid, aspect_ratio = c/a < 1: the same formula
  superquadric  blockiness n1 (along z), n2 (equatorial) >= 2, any aspect_ratio:
                a = (V / (aspect_ratio f(n1, n2)))^(1/3), V = pi d^3 / 6, with the volume
                V = a b c f(n1, n2) of Jaklic, Leonardis & Solina (Segmentation and Recovery of
                Superquadrics, 2000, eq. 2.60), f = 2 e1 e2 B(e1/2 + 1, e1) B(e2/2, e2/2),
                e1 = 2/n1, e2 = 2/n2 (f = 4 pi / 3 for n1 = n2 = 2).

Python twin of the volume and bounding radius of coupling/superquadric/superquadric.h for the
script generator (the time step, skin and box come from them); the simulation itself uses the C++
library through fix particletemplate/superquadric.
"""
import math

SHAPES = ("sphere", "prolate", "oblate", "superquadric")


def _beta(x, y):
    return math.gamma(x) * math.gamma(y) / math.gamma(x + y)


def volume_factor(n1, n2):
    """f(n1, n2) = V / (a b c) of a superquadric (Jaklic et al. 2000, eq. 2.60)."""
    e1, e2 = 2.0 / n1, 2.0 / n2
    return 2.0 * e1 * e2 * _beta(e1 / 2.0 + 1.0, e1) * _beta(e2 / 2.0, e2 / 2.0)


def is_sphere(v):
    return v["particles.shape"] == "sphere"


def blockiness(v):
    """(n1, n2): the superquadric's, 2 2 for the ellipsoids and the sphere."""
    return tuple(v["particles.blockiness"]) if v["particles.shape"] == "superquadric" else (2.0, 2.0)


def half_axes(v):
    """(a, b, c) [m] of the body with the volume of the sphere of particles.diameter."""
    d = v["particles.diameter"]
    if is_sphere(v):
        return (0.5 * d,) * 3
    ratio = v["particles.aspect_ratio"]
    n1, n2 = blockiness(v)
    sphere_volume = math.pi / 6.0 * d ** 3
    a = (sphere_volume / (ratio * volume_factor(n1, n2))) ** (1.0 / 3.0)
    return a, a, ratio * a


def volume(v):
    """[m^3] from the half-axes (equals pi d^3 / 6 by construction; spheres: that formula
    itself, so that their time step stays bit for bit what it was)."""
    if is_sphere(v):
        return math.pi / 6.0 * v["particles.diameter"] ** 3
    a, b, c = half_axes(v)
    return a * b * c * volume_factor(*blockiness(v))


def mass(v):
    """[kg] of one particle: density x the shape's volume (spheres: in the order of
    dem_script.sphere_mass, bit for bit the mass the stage always used)."""
    if is_sphere(v):
        return v["particles.density"] * math.pi / 6.0 * v["particles.diameter"] ** 3
    return v["particles.density"] * volume(v)


def bounding_radius(v):
    """[m] the farthest surface point from the centre: a sphere's or ellipsoid's largest half-axis;
    for a blocky body the maximum of r(u) = (F(u) + 1)^(-1/n1) over directions u, which for
    a = b lies in the x-z plane (angle t from z), found on a grid refined around its best point."""
    a, b, c = half_axes(v)
    n1, n2 = blockiness(v)
    if n1 == 2.0 and n2 == 2.0:
        return max(a, c)
    # equatorial direction (cos p, sin p): |cos p|^n2 + |sin p|^n2 is smallest at p = 45 deg for
    # n2 > 2 (the equatorial corner), so the farthest point lies in that vertical plane
    eq = (2.0 * (math.sqrt(0.5) / a) ** n2) ** (1.0 / n2)   # (|x/a|^n2 + |y/b|^n2)^(1/n2) at p = 45

    def r(t):
        f = (math.sin(t) * eq) ** n1 + (math.cos(t) / c) ** n1
        return f ** (-1.0 / n1)
    lo, hi, best = 0.0, 0.5 * math.pi, 0.0
    for _ in range(6):
        ts = [lo + (hi - lo) * k / 200.0 for k in range(201)]
        k = max(range(201), key=lambda i: r(ts[i]))
        best = max(best, r(ts[k]))
        step = (hi - lo) / 200.0
        lo, hi = max(0.0, ts[k] - step), min(0.5 * math.pi, ts[k] + step)
    return best


def bounding_diameter(v):
    return v["particles.diameter"] if is_sphere(v) else 2.0 * bounding_radius(v)


def describe(v):
    """One line for the script's comments: 'prolate 2:1:1 ellipsoid, half-axes 59.5 59.5 119 um'."""
    if is_sphere(v):
        return f"{v['particles.diameter'] * 1e6:g} um sphere"
    a, _, c = half_axes(v)
    n1, n2 = blockiness(v)
    kind = (f"superquadric n1 {n1:g} n2 {n2:g}" if v["particles.shape"] == "superquadric"
            else f"{v['particles.shape']} ellipsoid")
    return (f"{kind}, c/a = {v['particles.aspect_ratio']:g}, half-axes {a * 1e6:.4g} {a * 1e6:.4g} "
            f"{c * 1e6:.4g} um (the volume of the {v['particles.diameter'] * 1e6:g} um sphere)")


def check(v):
    """Cross-key checks of the shape keys; returns an error text naming the keys, or None."""
    shape, ratio = v["particles.shape"], v["particles.aspect_ratio"]
    if shape == "prolate" and not ratio > 1.0:
        return (f"particles.aspect_ratio = {ratio!r}: a prolate ellipsoid needs c/a > 1 "
                "(particles.shape = prolate; e.g. 2)")
    if shape == "oblate" and not ratio < 1.0:
        return (f"particles.aspect_ratio = {ratio!r}: an oblate ellipsoid needs c/a < 1 "
                "(particles.shape = oblate; e.g. 0.7071)")
    return None
