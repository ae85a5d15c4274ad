#!/usr/bin/python3
"""Whole-run checks of `fix cfd/frozen` on superquadric particles (`drag holzer_sommerfeld`).

Each check writes a field with make_box_field (U = U0 + G y e_x, exactly interpolated), a small
LIGGGHTS input, runs erodem and compares with values computed here from the Hoelzer & Sommerfeld
(2008) correlation written out again in this file, with the ellipsoid's geometry in closed form
(not by calling erodem's libraries):
  C_D = 8/(Re sqrt phi_par) + 16/(Re sqrt phi) + 3/(sqrt(Re) phi^0.75)
        + 0.42 10^(0.4 (-log10 phi)^0.2) / phi_perp,
  F = pi/8 rho_f C_D d_v^2 |u| u,  Re = rho_f d_v |u| / mu_f,  d_v = 2 (a b c)^(1/3),
  phi = pi d_v^2 / S (S: Legendre's elliptic-integral form for the triaxial ellipsoid's surface),
  phi_perp = (pi d_v^2/4) / A(u_b), A(n) = pi a b c sqrt(sum n_i^2 / a_i^2) (the shadow normal to
  n), u_b = R^T u/|u| the slip's direction in the body frame (R from the quaternion),
  phi_par = (pi d_v^2/4) / (S/2 - mean of A over the directions normal to u_b) (averaged here on
  4096 directions: the integrand is smooth and periodic, so the midpoint rule is exact to
  round-off).

  orientations  a triaxial ellipsoid at rest in uniform gas, 3 orientations (quat X Y Z ANGLE):
                the step-0 drag equals the hand value at that orientation (1e-9) and is along the
                slip; the 3 forces differ (the orientation is used).
  blocky        a rounded cube (n1 = n2 = 4, a = b = c), 2 orientations: the step-0 drag against
                the correlation with the body's volume (Jaklic's beta-function form), surface
                (quadrature of its graph), shadows (shoelace over projected support points of the
                support function (sum |a_i d_i|^q)^(1/q)), to 2e-3 (erodem tabulates the
                shadow of blocky bodies).
  sphere_limit  a = b = c, n1 = n2 = 2 superquadric (nve/superquadric) against atom_style sphere
                (nve/sphere) of the same diameter and density, both drag holzer_sommerfeld with lift,
                Magnus, buoyancy and torque in shear flow, spinning: trajectory, spin and the force
                outputs equal to 1e-9 relative; the step-0 drag equals 24/Re + 3/sqrt(Re) + 0.42.
  settling      a tilted oblate spheroid in still gas under gravity (all forces on): terminal
                velocity against the root (bisection here) of
                (rho_p - rho_f) g V = pi/8 rho_f C_D d_v^2 v^2 at its fixed orientation, and it
                falls straight down (the drag is along the slip, the orientation does not change).
  mpi           a spinning triaxial ellipsoid and a spinning blocky body (n = 4, the tabulated
                shadow) dragged across the boundary between 2 ranks: the same dump (x, v, omega,
                quaternion) as on 1 rank, to 1e-10.
  restart       run N + restart + run N = run N + run N (1e-12) with `every 7`, a spinning
                ellipsoid in shear flow.
  errors        bad input names the keyword/value and what is allowed: sphere laws on
                superquadrics, a misspelt law name, a stray value after holzer_sommerfeld.
"""
import argparse
import math
import os
import sys
import tempfile

import numpy as np
from scipy.integrate import dblquad
from scipy.special import ellipeinc, ellipkinc, gamma

from cfd_frozen_checks import MU_F, RHO_F, make_field, run_erodem, thermo_table

BOX = (0, 0.01, 0, 0.01, 0, 0.01)
FIELD_BOX = (-0.001, -0.001, -0.001, 0.011, 0.011, 0.011)


# --- independent references ---------------------------------------------------------------------

def holzer_sommerfeld_cd(re, phi, phi_perp, phi_par):
    newton = 0.42 * 10 ** (0.4 * max(0.0, -math.log10(phi)) ** 0.2)
    return (8 / (re * math.sqrt(phi_par)) + 16 / (re * math.sqrt(phi)) +
            3 / (math.sqrt(re) * phi ** 0.75) + newton / phi_perp)


def ellipsoid_area(a, b, c):
    """Surface of the ellipsoid (Legendre's form with incomplete elliptic integrals)."""
    a, b, c = sorted((a, b, c), reverse=True)
    if a == c:
        return 4 * math.pi * a * a
    phi = math.acos(c / a)
    m = a * a * (b * b - c * c) / (b * b * (a * a - c * c))
    s = math.sin(phi)
    return 2 * math.pi * c * c + 2 * math.pi * a * b / s * (ellipeinc(phi, m) * s * s +
                                                           ellipkinc(phi, m) * (1 - s * s))


def shadow(a, b, c, n):
    n = np.asarray(n, float) / np.linalg.norm(n)
    return math.pi * a * b * c * math.sqrt((n[0] / a) ** 2 + (n[1] / b) ** 2 + (n[2] / c) ** 2)


def quaternion(axis, angle_deg):
    """(w, x, y, z) of `set ... quat X Y Z ANGLE`: rotation by ANGLE degrees about the axis."""
    axis = np.asarray(axis, float) / np.linalg.norm(axis)
    h = math.radians(angle_deg) / 2
    return np.array([math.cos(h)] + list(math.sin(h) * axis))


def rotation(q):
    w, x, y, z = q
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def sphericities(axes, u_body):
    a, b, c = axes
    dv = 2 * (a * b * c) ** (1 / 3)
    ref = math.pi * dv * dv / 4
    area = ellipsoid_area(a, b, c)
    w = np.asarray(u_body, float) / np.linalg.norm(u_body)
    e1 = np.cross(w, [1.0, 0, 0] if abs(w[0]) < 0.9 else [0, 1.0, 0])
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(w, e1)
    psi = math.pi * (np.arange(4096) + 0.5) / 4096
    mean = np.mean([shadow(a, b, c, math.cos(p) * e1 + math.sin(p) * e2) for p in psi])
    return dv, min(1.0, math.pi * dv * dv / area), ref / shadow(a, b, c, w), ref / (area / 2 - mean)


def drag_force(axes, q, slip):
    """Hoelzer-Sommerfeld drag [N] on the ellipsoid of half-axes axes, orientation q, in slip."""
    slip = np.asarray(slip, float)
    u = np.linalg.norm(slip)
    dv, phi, phi_perp, phi_par = sphericities(axes, rotation(q).T @ slip)
    re = RHO_F * dv * u / MU_F
    return math.pi / 8 * RHO_F * holzer_sommerfeld_cd(re, phi, phi_perp, phi_par) * dv * dv * u * slip


# The blocky body |x/a|^n + |y/a|^n + |z/a|^n <= 1 (n1 = n2 = n, a = b = c), from its support
# function h(d) = (sum |a_i d_i|^q)^(1/q), q = n/(n-1) (the dual norm), without erodem's geometry.

def cube_volume(a, n):
    """Jaklic et al. (2000) eq. 2.60 with e1 = e2 = 2/n."""
    e = 2.0 / n
    beta = lambda x, y: gamma(x) * gamma(y) / gamma(x + y)
    return 2 * a ** 3 * e * e * beta(e / 2 + 1, e) * beta(e / 2, e / 2)


def cube_area(a, n):
    """Surface: 48 times the graph z(x, y) over the part of an octant where z is the largest
    coordinate and y <= x (smooth there: z >= 3^(-1/n)), by adaptive quadrature."""
    def integrand(y, x):
        z = (1 - x ** n - y ** n) ** (1 / n)
        zx, zy = -x ** (n - 1) * z ** (1 - n), -y ** (n - 1) * z ** (1 - n)
        return math.sqrt(1 + zx * zx + zy * zy)
    val, _ = dblquad(integrand, 0, 0.5 ** (1 / n), 0,
                     lambda x: min(x, (1 - 2 * x ** n) ** (1 / n)), epsabs=1e-13, epsrel=1e-12)
    return 48 * val * a * a


def cube_shadow(a, n, u, m=20000):
    """Area of the shadow normal to u: shoelace over the projected support points s(e) of the
    in-plane directions e (the shadow's boundary), m of them (chord error ~1e-8)."""
    u = np.asarray(u, float) / np.linalg.norm(u)
    e1 = np.cross(u, [1.0, 0, 0] if abs(u[0]) < 0.9 else [0, 1.0, 0])
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(u, e1)
    th = 2 * math.pi * np.arange(m) / m
    d = np.outer(np.cos(th), e1) + np.outer(np.sin(th), e2)
    q = n / (n - 1.0)
    ad = np.abs(a * d)
    h = np.sum(ad ** q, axis=1) ** (1 / q)
    pts = a * np.sign(d) * ad ** (q - 1) / (h ** (q - 1))[:, None]
    x, y = pts @ e1, pts @ e2
    return 0.5 * abs(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))


def cube_drag_force(a, n, q, slip, samples=180):
    slip = np.asarray(slip, float)
    u = np.linalg.norm(slip)
    w = rotation(q).T @ slip / u
    dv = (6 * cube_volume(a, n) / math.pi) ** (1 / 3)
    area, ref = cube_area(a, n), math.pi * dv * dv / 4
    e1 = np.cross(w, [1.0, 0, 0] if abs(w[0]) < 0.9 else [0, 1.0, 0])
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(w, e1)
    psi = math.pi * (np.arange(samples) + 0.5) / samples
    mean = np.mean([cube_shadow(a, n, math.cos(p) * e1 + math.sin(p) * e2, 4000) for p in psi])
    phi, phi_perp, phi_par = min(1.0, 4 * ref / area), ref / cube_shadow(a, n, w), \
        ref / (area / 2 - mean)
    re = RHO_F * dv * u / MU_F
    cd = holzer_sommerfeld_cd(re, phi, phi_perp, phi_par)
    return math.pi / 8 * RHO_F * cd * dv * dv * u * slip, (phi, phi_perp, phi_par)


# --- inputs -------------------------------------------------------------------------------------

def script(particles, fix_line, steps, thermo_every, style="superquadric", box=BOX,
           boundary="p p p", dt=1e-5, gravity=None, thermo="step f_cfd[1] f_cfd[2] f_cfd[3]",
           extra=(), runs=1, read_restart=None, write_restart=None):
    """particles: [(x, y, z, shape dict)] with shape {'axes', 'blockiness', 'quat', 'v', 'omega',
    'rho'} (superquadric) or {'d', 'v', 'omega', 'rho'} (sphere); with read_restart they come
    from that file instead."""
    if read_restart:
        lines = ["atom_modify map array sort 0 0", "read_restart %s" % read_restart, "newton off",
                 "communicate single vel yes", "neighbor 0.001 bin", "neigh_modify delay 0",
                 "timestep %r" % dt]
        particles = []
    else:
        lines = ["atom_style %s" % style, "atom_modify map array sort 0 0",
                 "boundary %s" % boundary, "newton off", "units si", "communicate single vel yes",
                 "region box block %r %r %r %r %r %r units box" % tuple(box), "create_box 1 box",
                 "neighbor 0.001 bin", "neigh_modify delay 0", "timestep %r" % dt]
    for k, (x, y, z, p) in enumerate(particles, start=1):
        lines.append("create_atoms 1 single %r %r %r units box" % (x, y, z))
        if style == "superquadric":
            lines.append("set atom %d shape %r %r %r blockiness %r %r density %r" %
                         ((k,) + tuple(p["axes"]) + tuple(p.get("blockiness", (2, 2))) +
                          (p["rho"],)))
            if "quat" in p:
                lines.append("set atom %d quat %r %r %r %r" % ((k,) + tuple(p["quat"])))
        else:
            lines.append("set atom %d diameter %r density %r" % (k, p["d"], p["rho"]))
        lines.append("velocity all set %r %r %r units box" % tuple(p.get("v", (0, 0, 0)))
                     if len(particles) == 1 else
                     "set atom %d vx %r vy %r vz %r" % ((k,) + tuple(p.get("v", (0, 0, 0)))))
        if "omega" in p:
            lines.append("set atom %d omegax %r omegay %r omegaz %r" % ((k,) + tuple(p["omega"])))
    if gravity is not None:
        lines.append("fix gravi all gravity %r vector 0 0 -1" % gravity)
    lines += [fix_line,
              "fix integr all %s" % ("nve/superquadric" if style == "superquadric" else "nve/sphere")]
    lines += ["variable x equal x[1]", "variable vx equal vx[1]", "variable vy equal vy[1]",
              "variable vz equal vz[1]", "variable wx equal omegax[1]",
              "variable wz equal omegaz[1]",
              "thermo_style custom %s" % thermo, "thermo_modify format float %22.15e norm no",
              "thermo %d" % thermo_every] + list(extra) + ["run %d" % steps] * runs
    if write_restart:
        lines.append("write_restart %s" % write_restart)
    return "\n".join(lines) + "\n"


def fix(field, keywords="drag holzer_sommerfeld"):
    return "fix cfd all cfd/frozen file %s %s" % (field, keywords)


# --- checks -------------------------------------------------------------------------------------

def check_orientations(args, tmp):
    axes, rho_p, U = (150e-6, 100e-6, 60e-6), 2500.0, (5.0, 0.0, 0.0)
    field = make_field(args, tmp, "uniform.h5", FIELD_BOX, u=U)
    forces = []
    for k, (axis, angle) in enumerate((((1, 0, 0), 0.0), ((0, 0, 1), 90.0), ((1, 2, 2), 40.0))):
        p = {"axes": axes, "quat": tuple(axis) + (angle,), "rho": rho_p}
        text = script([(0.005, 0.005, 0.005, p)],
                      fix(field, "drag holzer_sommerfeld lift off magnus off torque off "
                                 "buoyancy no"), 0, 1)
        _, log = run_erodem(args, tmp, text, "orient%d" % k)
        t = thermo_table(log)
        got = np.array([t["cfd[%d]" % i][0] for i in (1, 2, 3)])
        want = drag_force(axes, quaternion(axis, angle), U)
        err = np.linalg.norm(got - want) / np.linalg.norm(want)
        across = np.linalg.norm(np.cross(got, U)) / (np.linalg.norm(got) * np.linalg.norm(U))
        if err > 1e-9 or across > 1e-12:
            sys.exit("FAIL orientations: quat %s %s: drag %s N, hand %s N (%.2e), %.1e off the slip"
                     % (axis, angle, got, want, err, across))
        forces.append(got[0])
        print("OK orientation quat %s %g deg: drag %.6e N, hand %.6e N (%.1e relative), along the "
              "slip to %.0e" % (axis, angle, got[0], want[0], err, across))
    if (max(forces) - min(forces)) / max(forces) < 0.05:
        sys.exit("FAIL orientations: the forces %s hardly depend on the orientation" % forces)


def check_blocky(args, tmp):
    # A rounded cube (n1 = n2 = 4, a = b = c): its descriptors come from erodem's tables (shadow
    # within 2e-3 of exact for n = 4, docs/physics.md), so 2e-3 here.
    a, n, rho_p, U = 80e-6, 4.0, 2500.0, (5.0, 0.0, 0.0)
    field = make_field(args, tmp, "uniform.h5", FIELD_BOX, u=U)
    for k, (axis, angle) in enumerate((((1, 0, 0), 0.0), ((1, 1, 1), 25.0))):
        p = {"axes": (a, a, a), "blockiness": (n, n), "quat": tuple(axis) + (angle,),
             "rho": rho_p}
        text = script([(0.005, 0.005, 0.005, p)],
                      fix(field, "drag holzer_sommerfeld lift off magnus off torque off "
                                 "buoyancy no"), 0, 1)
        _, log = run_erodem(args, tmp, text, "blocky%d" % k)
        t = thermo_table(log)
        got = np.array([t["cfd[%d]" % i][0] for i in (1, 2, 3)])
        want, phis = cube_drag_force(a, n, quaternion(axis, angle), U)
        err = np.linalg.norm(got - want) / np.linalg.norm(want)
        if err > 2e-3:
            sys.exit("FAIL blocky: quat %s %s: drag %s N, hand %s N (%.2e; phi, phi_perp, phi_par "
                     "%s)" % (axis, angle, got, want, err, phis))
        print("OK blocky n = 4, quat %s %g deg: drag %.6e N, reference %.6e N (%.1e relative; "
              "phi %.5f, phi_perp %.5f, phi_par %.5f)" % ((axis, angle, got[0], want[0], err)
                                                           + tuple(phis)))


def sphere_limit_input(style, field, steps):
    r, rho_p = 75e-6, 2650.0
    p = {"axes": (r, r, r), "d": 2 * r, "rho": rho_p, "v": (1.0, -0.5, 0.3),
         "omega": (200.0, -100.0, 3000.0)}
    return script([(0.005, 0.004, 0.005, p)], fix(field), steps, 10, style=style, dt=2e-5,
                  gravity=9.81,
                  thermo="step v_x v_vx v_vy v_vz v_wx v_wz f_cfd[1] f_cfd[2] f_cfd[3] f_cfd[4] "
                         "f_cfd[5] f_cfd[6]")


def check_sphere_limit(args, tmp):
    field = make_field(args, tmp, "shear.h5", FIELD_BOX, u=(2.0, 0.0, 0.0), shear=300.0)
    steps = 2000
    _, log_sq = run_erodem(args, tmp, sphere_limit_input("superquadric", field, steps), "sq")
    _, log_sp = run_erodem(args, tmp, sphere_limit_input("sphere", field, steps), "sphere")
    sq, sp = thermo_table(log_sq), thermo_table(log_sp)
    if len(sq["Step"]) != steps // 10 + 1 or sq["Step"] != sp["Step"]:
        sys.exit("FAIL sphere_limit: thermo rows %d vs %d" % (len(sq["Step"]), len(sp["Step"])))
    worst, where = 0.0, ""
    for key in sq:
        scale = max(abs(v) for v in sp[key]) or 1.0
        for a, b in zip(sq[key], sp[key]):
            if abs(a - b) / scale > worst:
                worst, where = abs(a - b) / scale, key
    # Step 0: slip (2 + 300 * 0.004 - 1, 0.5, -0.3) m/s on the 150 um sphere.
    slip = np.array([2.0 + 300.0 * 0.004 - 1.0, 0.5, -0.3])
    u = np.linalg.norm(slip)
    re = RHO_F * 150e-6 * u / MU_F
    cd = 24 / re + 3 / math.sqrt(re) + 0.42
    want = math.pi / 8 * RHO_F * cd * 150e-6 ** 2 * u * slip
    got = np.array([sp["cfd[%d]" % i][0] for i in (1, 2, 3)])
    err0 = np.linalg.norm(got - want) / np.linalg.norm(want)
    moved = abs(sq["vx"][-1] - sq["vx"][0]) / abs(sq["vx"][0])
    if worst > 1e-9 or err0 > 1e-9 or moved < 0.1:
        sys.exit("FAIL sphere_limit: superquadric vs sphere differ by %.2e (in %s), step-0 drag off "
                 "the sphere curve by %.2e, vx changed by %.2f" % (worst, where, err0, moved))
    print("OK sphere_limit: %d steps, superquadric = sphere to %.1e of each column's scale (worst "
          "%s); step-0 drag = 24/Re + 3/sqrt(Re) + 0.42 at Re %.2f to %.1e"
          % (steps, worst, where or "-", re, err0))


def check_settling(args, tmp):
    axes, rho_p, g = (100e-6, 100e-6, 50e-6), 2650.0, 9.81
    q_in = ((1, 0, 0), 30.0)
    p = {"axes": axes, "quat": tuple(q_in[0]) + (q_in[1],), "rho": rho_p}
    field = make_field(args, tmp, "still.h5", FIELD_BOX)
    text = script([(0.005, 0.005, 0.005, p)], fix(field), 15000, 500, dt=1e-4, gravity=g,
                  thermo="step time v_vx v_vy v_vz f_cfd[3]")
    _, log = run_erodem(args, tmp, text, "settling")
    t = thermo_table(log)
    # Slip +z (the gas is still, the particle falls), in the body frame R^T e_z.
    dv, phi, phi_perp, phi_par = sphericities(axes, rotation(quaternion(*q_in)).T @ [0, 0, 1.0])
    volume = math.pi * dv ** 3 / 6

    def imbalance(v):
        re = RHO_F * dv * v / MU_F
        return ((rho_p - RHO_F) * g * volume -
                math.pi / 8 * RHO_F * holzer_sommerfeld_cd(re, phi, phi_perp, phi_par) * dv * dv * v * v)

    lo, hi = 1e-6, 100.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if imbalance(mid) > 0 else (lo, mid)
    v_t = 0.5 * (lo + hi)
    measured = -t["vz"][-1]
    err = abs(measured - v_t) / v_t
    sideways = max(abs(x) for x in t["vx"] + t["vy"]) / v_t
    steady = abs(t["vz"][-1] - t["vz"][-2]) / v_t
    if err > 1e-6 or steady > 1e-8 or sideways > 1e-12:
        sys.exit("FAIL settling: %.8f m/s vs the balance's root %.8f m/s (%.2e), steady %.1e, "
                 "sideways %.1e" % (measured, v_t, err, steady, sideways))
    print("OK settling: oblate 2:2:1 tilted 30 deg settles at %.8f m/s, balance root %.8f m/s "
          "(Re %.2f, phi %.5f, phi_perp %.5f, phi_par %.5f): %.1e relative, straight down to %.0e"
          % (measured, v_t, RHO_F * dv * v_t / MU_F, phi, phi_perp, phi_par, err, sideways))


DUMP_COLUMNS = "id x y z vx vy vz omegax omegay omegaz quat1 quat2 quat3 quat4".split()


def read_dump(path):
    frames, lines, i = [], open(path).read().splitlines(), 0
    while i < len(lines):
        if lines[i].startswith("ITEM: TIMESTEP"):
            n = int(lines[i + 3])
            rows = sorted([float(w) for w in l.split()] for l in lines[i + 9:i + 9 + n])
            frames.append(rows)
            i += 9 + n
        else:
            i += 1
    return np.array(frames)


def check_mpi(args, tmp):
    box = (0, 0.02, 0, 0.01, 0, 0.01)   # longest in x: 2 ranks split at x = 0.01
    field = make_field(args, tmp, "uniform.h5", (-0.001, -0.001, -0.001, 0.021, 0.011, 0.011),
                       cells=(6, 3, 3), u=(1.0, 0, 0.02), shear=50.0)
    particles = [(0.0085, 0.004, 0.005, {"axes": (150e-6, 100e-6, 60e-6), "quat": (1, 2, 2, 40),
                                         "rho": 2500.0, "v": (0.5, 0, 0),
                                         "omega": (300.0, 200.0, -500.0)}),
                 (0.0085, 0.006, 0.005, {"axes": (100e-6, 80e-6, 80e-6), "blockiness": (4, 4),
                                         "quat": (0, 1, 1, 30), "rho": 2500.0, "v": (0.5, 0, 0),
                                         "omega": (-100.0, 400.0, 250.0)})]
    fmt = " ".join(["%d"] + ["%.17g"] * (len(DUMP_COLUMNS) - 1))
    dumps = []
    for np_ in (1, 2):
        extra = ["dump d all custom 100 %s/dump.mpi%d %s" % (tmp, np_, " ".join(DUMP_COLUMNS)),
                 'dump_modify d sort id format "%s"' % fmt]
        text = script(particles, fix(field), 3000, 100, box=box, dt=2e-6, extra=extra,
                      gravity=9.81, thermo="step v_x f_cfd[1] f_cfd[2] f_cfd[3]")
        _, log = run_erodem(args, tmp, text, "mpi%d" % np_, np=np_)
        if np_ == 2 and "2 by 1 by 1 MPI processor grid" not in open(log).read():
            sys.exit("FAIL mpi: expected a 2 by 1 by 1 processor grid")
        dumps.append(read_dump(os.path.join(tmp, "dump.mpi%d" % np_)))
    one, two = dumps
    xs = one[:, :, 1]
    if not (xs.min() < 0.01 < xs.max()) or one.shape != two.shape:
        sys.exit("FAIL mpi: the particles did not cross x = 0.01 m (x %.4f-%.4f) or the dumps "
                 "differ in shape %s %s" % (xs.min(), xs.max(), one.shape, two.shape))
    turned = np.max(np.abs(one[-1, :, 10:] - one[0, :, 10:]))
    scale = np.maximum(np.max(np.abs(one), axis=0), 1e-300)
    worst = float(np.max(np.abs(one - two) / scale))
    if worst > 1e-10 or turned < 0.01:
        sys.exit("FAIL mpi: 1 vs 2 ranks differ by %.2e (quaternions turned by %.3f)"
                 % (worst, turned))
    print("OK mpi: ellipsoid and blocky body cross x = 0.01 m (x %.4f -> %.4f), turning; 1 and 2 "
          "ranks agree to %.1e" % (xs.min(), xs.max(), worst))


def check_restart(args, tmp):
    # run N + write_restart + (new process) read_restart + run N equals run N + run N in one
    # process, with `every 7` (held forces) and N = 500 not a multiple of 7, for a spinning
    # ellipsoid in shear flow (its orientation, and so its drag, changes all the time).
    field = make_field(args, tmp, "shear.h5", FIELD_BOX, u=(1.0, 0, 0), shear=100.0)
    p = {"axes": (150e-6, 100e-6, 60e-6), "quat": (1, 2, 2, 40), "rho": 2500.0, "v": (0.2, 0, 0),
         "omega": (300.0, 200.0, -500.0)}
    n = 500
    common = dict(particles=[(0.003, 0.005, 0.005, p)], fix_line=fix(field, "drag "
                  "holzer_sommerfeld every 7"), steps=n, thermo_every=n, dt=1e-5, gravity=9.81,
                  thermo="step v_x v_vx v_vy v_vz v_wx v_wz f_cfd[1] f_cfd[2] f_cfd[3] f_cfd[4]")
    _, log_full = run_erodem(args, tmp, script(runs=2, **common), "restart_full")
    restart = os.path.join(tmp, "half.restart")
    run_erodem(args, tmp, script(write_restart=restart, **common), "restart_a")
    _, log_b = run_erodem(args, tmp, script(read_restart=restart, **common), "restart_b")
    full, second = thermo_table(log_full), thermo_table(log_b)
    a = [full[k][-1] for k in full]
    b = [second[k][-1] for k in second]
    worst = max(abs(x - y) / max(abs(x), 1e-300) for x, y in zip(a, b))
    turned = abs(full["wx"][-1] - full["wx"][0]) / abs(full["wx"][0])
    if full["Step"][-1] != 2 * n or worst > 1e-12 or turned < 1e-3:
        sys.exit("FAIL restart: run N + run N %s vs N + restart + N %s (worst %.3e)" % (a, b, worst))
    print("OK restart (every 7): N + restart + N = N + N steps to %.1e relative" % worst)


def check_errors(args, tmp):
    field = make_field(args, tmp, "good.h5", FIELD_BOX)
    p = {"axes": (1e-4, 8e-5, 5e-5), "rho": 2500.0}
    cases = [
        ("superquadric", "", ["drag difelice is a sphere law; atom_style superquadric needs drag "
                              "holzer_sommerfeld (or drag off)"]),
        ("superquadric", "drag schiller_naumann",
         ["drag schiller_naumann is a sphere law; atom_style superquadric needs drag "
          "holzer_sommerfeld"]),
        ("superquadric", "drag hoelzer_sommerfeld",
         ["drag 'hoelzer_sommerfeld' unknown; valid: difelice, schiller_naumann, holzer_sommerfeld, "
          "off"]),
        ("sphere", "drag holzer_sommerfeld 0.8", ["unknown keyword '0.8'"]),
        ("superquadric", "drag holzer_sommerfeld phi 0.9", ["unknown keyword 'phi'"]),
    ]
    for i, (style, keywords, expected) in enumerate(cases):
        q = dict(p, d=1e-4)
        text = script([(0.005, 0.005, 0.005, q)], fix(field, keywords + " buoyancy no"), 1, 1,
                      style=style)
        proc, log = run_erodem(args, tmp, text, "error%d" % i, check=False)
        out = open(log, errors="replace").read() if os.path.exists(log) else ""
        errors = [l for l in (out + proc.stdout + proc.stderr).splitlines() if "ERROR" in l]
        if proc.returncode == 0 or not errors or not all(e in errors[0] for e in expected):
            sys.exit("FAIL errors: %s, 'fix cfd/frozen ... %s': exit %d, error line %r, expected %r"
                     % (style, keywords, proc.returncode, errors[:1], expected))
        print("OK error (%s): %s" % (style, errors[0].strip()))


CHECKS = {"orientations": check_orientations, "blocky": check_blocky, "sphere_limit": check_sphere_limit,
          "settling": check_settling, "mpi": check_mpi, "restart": check_restart,
          "errors": check_errors}


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("check", choices=sorted(CHECKS))
    p.add_argument("--erodem", required=True)
    p.add_argument("--make-field", required=True, dest="make_field")
    p.add_argument("--mpirun", default="mpirun")
    args = p.parse_args()
    args.erodem = os.path.abspath(args.erodem)
    args.make_field = os.path.abspath(args.make_field)
    with tempfile.TemporaryDirectory() as tmp:
        CHECKS[args.check](args, tmp)


if __name__ == "__main__":
    main()
