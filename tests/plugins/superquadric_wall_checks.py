#!/usr/bin/python3
"""Whole-run checks of superquadric particles in `fix wall/gran ... surface superquadric`
(liggghts_plugins/fix_wall_gran_facet_merge.*, superquadric_wall.h, surface_model_superquadric.*;
docs/fix_wall_gran.md "Superquadric particles", docs/gran_surface_superquadric.md).

Each check writes a LIGGGHTS input, runs erodem, and compares its dump with values obtained here
independently (closed forms, or an integration of the same contact law written in this file):

  sphere_limit  a = b = c, n1 = n2 = 2 superquadric against atom_style sphere, same input otherwise,
                on a flat mesh wall: normal and oblique impacts with spin, hooke/stiffness with
                tangential history and hertz with tangential history: x, v, omega, the contact force
                and fix wear/siem's energy per triangle equal to 1e-9 relative.
  rest          oblate ellipsoid (a = b = 2c) flat on a mesh wall and on a primitive zplane under
                gravity (hooke/stiffness): the centre rests at c - m g / k_n (the half-axis c, not
                the bounding radius).
  rocking       the same body released with a 1.5 degree tilt: rolling without slip (high friction)
                rocks at Omega^2 = g (a^2 - c^2) / (c [(a^2 + c^2)/5 + c^2]), frictionless at
                Omega^2 = 5 g (a^2 - c^2) / (c (a^2 + c^2)) (small-amplitude rigid-body results:
                centre height sqrt(c^2 cos^2 + a^2 sin^2) of the tilted body, kinetic energy about
                the contact point, resp. about the centre). 0.5 %: the finite amplitude lengthens
                the period by O(tilt^2), measured 0.6-0.8 % at 3 degrees, 0.17-0.21 % at 1.5.
  impacts       normal and oblique impacts of a triaxial ellipsoid at several orientations on a mesh
                wall against an independent integration here of the same law (rigid body with
                quaternion, ellipsoid support point in closed form, hooke/stiffness: k_n overlap +
                gamma_n m v_n, tangential spring with Coulomb limit): rebound velocity, spin and
                fix wear/siem's shear energy (with the superquadric's contact normal); the
                centred normal impact rebounds at the restitution e set through gamma_n
                (damped-oscillator closed form, Ting & Corkum 1992).
  edges         elastic, frictionless impacts on the convex edge of a roof (two facets at 120 deg)
                and on the apex of a pyramid (four facets): contacts with an edge and a corner of
                the mesh; the kinetic energy (translation + rotation) after the contact is not
                larger than before.
  mpi           several ellipsoids hitting a mesh wall across the boundary between 2 ranks: the same
                dump as on 1 rank.
  restart       run N + write_restart + read_restart + run N = run 2N, with contacts under way at the
                restart (tangential history carried over).
  overlap       an overlap beyond half the smallest half-axis is warned about once, naming the
                particle, and the run's largest overlap / smallest half-axis is logged (hand value).
  errors        bad input refused with a message naming it.
"""
import argparse
import math
import os
import shutil
import subprocess
import sys
import tempfile

import numpy as np

from liggghts_log import MPI_ENV

COLUMNS = "id x y z vx vy vz omegax omegay omegaz fx fy fz".split()
DENSITY = 2500.0


# --- running erodem ---------------------------------------------------------------------------------

def run(args, workdir, script, name, procs=1, expect_fail=False):
    path = os.path.join(workdir, "in." + name)
    with open(path, "w") as f:
        f.write(script)
    log = os.path.join(workdir, "log." + name)
    cmd = ([args.mpirun, "-np", str(procs)] if procs > 1 else []) + [
        args.erodem, "-in", path, "-log", log]
    proc = subprocess.run(cmd, cwd=workdir, env=dict(os.environ, **MPI_ENV), capture_output=True,
                          text=True, timeout=600)
    text = (open(log, errors="replace").read() if os.path.exists(log) else "") + proc.stdout + \
        proc.stderr
    if expect_fail:
        return proc.returncode, text
    if proc.returncode != 0:
        sys.exit("FAIL: %s exited %d\n%s" % (" ".join(cmd), proc.returncode, text[-3000:]))
    return proc.returncode, text


def read_dump(path):
    """{step: {column: array over atoms sorted by id}}."""
    frames, lines, i = {}, open(path).read().splitlines(), 0
    while i < len(lines):
        if lines[i].startswith("ITEM: TIMESTEP"):
            step, n = int(lines[i + 1]), int(lines[i + 3])
            cols = lines[i + 8].split()[2:]
            rows = np.array([[float(w) for w in l.split()] for l in lines[i + 9:i + 9 + n]])
            if n:
                rows = rows[np.argsort(rows[:, 0])]
            frames[step] = {c: (rows[:, k] if n else np.array([])) for k, c in enumerate(cols)}
            i += 9 + n
        else:
            i += 1
    return frames


def write_stl(path, triangles):
    with open(path, "w") as f:
        f.write("solid wall\n")
        for t in triangles:
            a, b, c = (np.asarray(p, float) for p in t)
            n = np.cross(b - a, c - a)
            n /= np.linalg.norm(n)
            f.write("facet normal %.17g %.17g %.17g\nouter loop\n" % tuple(n))
            for p in (a, b, c):
                f.write("vertex %.17g %.17g %.17g\n" % tuple(p))
            f.write("endloop\nendfacet\n")
        f.write("endsolid wall\n")


def flat_floor(half=0.01, n=4):
    """z = 0, |x|, |y| <= half, n x n squares of two triangles (normals +z)."""
    xs = np.linspace(-half, half, n + 1)
    tris = []
    for i in range(n):
        for j in range(n):
            p00, p10 = (xs[i], xs[j], 0.0), (xs[i + 1], xs[j], 0.0)
            p01, p11 = (xs[i], xs[j + 1], 0.0), (xs[i + 1], xs[j + 1], 0.0)
            tris += [(p00, p10, p11), (p00, p11, p01)]
    return tris


def header(style, box=(-0.01, 0.01, -0.01, 0.01, -0.005, 0.01), procs=None, types=2):
    lines = ["atom_style %s" % style, "atom_modify map array sort 0 0", "boundary f f f",
             "newton off", "units si", "communicate single vel yes"]
    if procs:
        lines.append("processors %s" % procs)
    lines += ["region box block %r %r %r %r %r %r units box" % tuple(box),
              "create_box %d box" % types, "neighbor 0.0005 bin", "neigh_modify delay 0"]
    return lines


def hooke_props(kn, kt, gamman, mu, gammat=0.0):
    def pair(v):
        return "peratomtypepair 2 %r %r %r %r" % (v, v, v, v)
    return ["fix m1 all property/global kn " + pair(kn),
            "fix m2 all property/global kt " + pair(kt),
            "fix m3 all property/global gamman " + pair(gamman),
            "fix m4 all property/global gammat " + pair(gammat),
            "fix m5 all property/global coefficientFriction " + pair(mu)]


def hertz_props(young, poisson, e, mu):
    return ["fix m1 all property/global youngsModulus peratomtype %r %r" % (young, young),
            "fix m2 all property/global poissonsRatio peratomtype %r %r" % (poisson, poisson),
            "fix m3 all property/global coefficientRestitution peratomtypepair 2 %r %r %r %r"
            % (e, e, e, e),
            "fix m4 all property/global coefficientFriction peratomtypepair 2 %r %r %r %r"
            % (mu, mu, mu, mu)]


def particle_lines(i, x, shape=None, radius=None, quat=None, v=(0, 0, 0), w=(0, 0, 0)):
    """One particle: superquadric (shape = (a, b, c[, n1, n2])) or sphere (radius)."""
    lines = ["create_atoms 1 single %r %r %r units box" % tuple(x)]
    if shape is not None:
        a, b, c = shape[:3]
        n1, n2 = (shape[3], shape[4]) if len(shape) > 3 else (2.0, 2.0)
        lines.append("set atom %d shape %r %r %r blockiness %r %r density %r"
                     % (i, a, b, c, n1, n2, DENSITY))
        if quat is not None:
            # `set ... quat X Y Z ANGLE`: axis and angle [deg] of the body -> world rotation
            half = math.acos(max(-1.0, min(1.0, quat[0])))
            if half > 0.0:
                axis = tuple(c / math.sin(half) for c in quat[1:])
                lines.append("set atom %d quat %r %r %r %r"
                             % ((i,) + axis + (math.degrees(2.0 * half),)))
    else:
        lines.append("set atom %d diameter %r density %r" % (i, 2 * radius, DENSITY))
    lines.append("set atom %d vx %r vy %r vz %r" % ((i,) + tuple(v)))
    lines.append("set atom %d omegax %r omegay %r omegaz %r" % ((i,) + tuple(w)))
    return lines


def dump_lines(every, name, columns=COLUMNS):
    fmt = " ".join(["%d"] + ["%.17g"] * (len(columns) - 1))
    return ["dump d all custom %d dump.%s %s" % (every, name, " ".join(columns)),
            "dump_modify d sort id format \"%s\"" % fmt]


failures = []


def check(ok, message):
    print(("ok   " if ok else "FAIL ") + message)
    if not ok:
        failures.append(message)


def ellipsoid_mass(a, b, c):
    return DENSITY * 4.0 / 3.0 * math.pi * a * b * c


def damping_per_mass(e, k, m):
    """gamma_n [1/s] for restitution e of a linear spring-dashpot (Ting & Corkum 1992)."""
    ln_e = math.log(e)
    return -2.0 * ln_e * math.sqrt(m * k / (ln_e ** 2 + math.pi ** 2)) / m


def quat_axis_angle(axis, angle_deg):
    axis = np.asarray(axis, float) / np.linalg.norm(axis)
    h = 0.5 * math.radians(angle_deg)
    return (math.cos(h),) + tuple(math.sin(h) * axis)


# --- sphere limit -----------------------------------------------------------------------------------

def check_sphere_limit(args, tmp):
    write_stl(os.path.join(tmp, "floor.stl"), flat_floor())
    r = 5e-4
    m = ellipsoid_mass(r, r, r)
    kn, kt = 2.0e3, 6.0e2
    law = {
        "hooke": (hooke_props(kn, kt, damping_per_mass(0.8, kn, m), 0.3),
                  "model hooke/stiffness tangential history", 2e-6),
        "hertz": (hertz_props(5e6, 0.3, 0.8, 0.3), "model hertz tangential history", 2e-6)}
    impacts = {"normal": ((0.0, 0.0, -0.5), (0.0, 0.0, 0.0)),
               "oblique": ((0.4, -0.2, -0.5), (300.0, -150.0, 80.0))}
    for lname, (props, model, dt) in law.items():
        for iname, (v, w) in impacts.items():
            results = {}
            for style in ("sphere", "superquadric"):
                name = "%s_%s_%s" % (lname, iname, style)
                shape = (r, r, r) if style == "superquadric" else None
                surface = " surface superquadric" if style == "superquadric" else ""
                # The gap is not a whole number of steps: a first contact at an overlap of
                # rounding size would make hertz's damping (~ overlap^(1/4)) ill-conditioned.
                lines = header(style) + props + particle_lines(
                    1, (0.0011, -0.0007, r + 2.37e-5), shape=shape, radius=r, v=v, w=w)
                lines += ["fix wall all mesh/surface file floor.stl type 2",
                          "fix wg all wall/gran %s%s mesh n_meshes 1 meshes wall" % (model, surface),
                          "fix integr all %s" % ("nve/superquadric" if shape else "nve/sphere"),
                          "timestep %r" % dt,
                          "fix wear all wear/siem mesh wall flow_pressure 1e9 k 4 file "
                          "wear_%s_*.csv every 800" % name]
                lines += dump_lines(20, name) + ["run 800"]
                run(args, tmp, "\n".join(lines) + "\n", name)
                frames = read_dump(os.path.join(tmp, "dump." + name))
                energy = read_wear_energy(os.path.join(tmp, "wear_%s_800.csv" % name))
                results[style] = (frames, energy)
            (fs, es), (fq, eq) = results["sphere"], results["superquadric"]
            worst = 0.0
            for col in COLUMNS[1:]:
                scale = max(max(abs(fs[s][col][0]) for s in fs), 1e-300)
                for s in fs:
                    worst = max(worst, abs(fq[s][col][0] - fs[s][col][0]) / scale)
            touched = max(abs(fs[s]["fz"][0]) for s in fs) > 0.0
            check(touched and worst < 1e-9,
                  "sphere_limit %s %s: superquadric a=b=c vs atom_style sphere, x/v/omega/force "
                  "worst relative difference %.2e (< 1e-9)" % (lname, iname, worst))
            # A normal impact has no shear energy: rounding-level values there are compared
            # against a millionth of the impact's kinetic energy.
            e_scale = max(max(abs(e) for e in es.values()), 1e-300)
            e_kin = 0.5 * m * float(np.dot(v, v))
            e_worst = max(abs(eq[k] - es[k]) for k in es) / max(e_scale, 1e-6 * e_kin)
            check(set(es) == set(eq) and (iname == "normal" or e_scale > 1e-300) and e_worst < 1e-9,
                  "sphere_limit %s %s: SIEM energy per triangle equal (max %.3e J, worst relative "
                  "%.2e)" % (lname, iname, e_scale, e_worst))


def read_wear_energy(path):
    header, out = None, {}
    for line in open(path):
        s = line.strip()
        if not s or s.startswith("#"):
            continue
        words = s.split(",")
        if header is None:
            header = words
            continue
        row = dict(zip(header, words))
        out[int(float(row["tri"]))] = float(row["E_shear_J"])
    return out


# --- rest height and rocking -------------------------------------------------------------------------

A_OBL, C_OBL = 1.0e-3, 0.5e-3


def rest_script(wall, kn, kt, mu, gamman, z0, quat, steps, every, dt, name):
    lines = header("superquadric") + hooke_props(kn, kt, gamman, mu)
    lines += particle_lines(1, (0.0, 0.0, z0), shape=(A_OBL, A_OBL, C_OBL), quat=quat)
    if wall == "mesh":
        lines += ["fix wall all mesh/surface file floor.stl type 2",
                  "fix wg all wall/gran model hooke/stiffness tangential history surface "
                  "superquadric mesh n_meshes 1 meshes wall"]
    else:
        lines += ["fix wg all wall/gran model hooke/stiffness tangential history surface "
                  "superquadric primitive type 2 zplane 0.0"]
    lines += ["fix grav all gravity 9.81 vector 0 0 -1", "fix integr all nve/superquadric",
              "timestep %r" % dt]
    lines += dump_lines(every, name, COLUMNS + ["quat1", "quat2", "quat3", "quat4"])
    lines += ["run %d" % steps]
    return "\n".join(lines) + "\n"


def check_rest(args, tmp):
    write_stl(os.path.join(tmp, "floor.stl"), flat_floor())
    m = ellipsoid_mass(A_OBL, A_OBL, C_OBL)
    kn = 100.0
    expected = C_OBL - m * 9.81 / kn
    for wall in ("mesh", "zplane"):
        name = "rest_" + wall
        run(args, tmp, rest_script(wall, kn, kn, 0.5, 2000.0, C_OBL + 1e-6, None, 20000, 1000,
                                   1e-5, name), name)
        last = read_dump(os.path.join(tmp, "dump." + name))[20000]
        z = last["z"][0]
        check(abs(z - expected) < 1e-6 * C_OBL and abs(z - (C_OBL - 0.0)) > 1e-7,
              "rest %s: centre height %.12g m, c - m g / k_n = %.12g m (bounding radius would give "
              "%.3g)" % (wall, z, expected, A_OBL))


def zero_crossing_period(t, y):
    cross = [t[k] - y[k] * (t[k + 1] - t[k]) / (y[k + 1] - y[k])
             for k in range(len(y) - 1) if y[k] < 0.0 <= y[k + 1]]
    return (cross[-1] - cross[0]) / (len(cross) - 1), len(cross)


def check_rocking(args, tmp):
    write_stl(os.path.join(tmp, "floor.stl"), flat_floor())
    g, a, c = 9.81, A_OBL, C_OBL
    m = ellipsoid_mass(a, a, c)
    kn = 1.0e4
    tilt = 1.5
    th = math.radians(tilt)
    z0 = math.sqrt(c * c * math.cos(th) ** 2 + a * a * math.sin(th) ** 2) - m * g / kn
    cases = {"rolling": (2.0, g * (a * a - c * c) / (c * ((a * a + c * c) / 5.0 + c * c))),
             "frictionless": (0.0, 5.0 * g * (a * a - c * c) / (c * (a * a + c * c)))}
    dt = 2e-6
    for cname, (mu, omega2) in cases.items():
        name = "rock_" + cname
        period_ref = 2.0 * math.pi / math.sqrt(omega2)
        steps = int(3.3 * period_ref / dt)
        run(args, tmp, rest_script("mesh", kn, kn, mu, 0.5 * damping_per_mass(0.5, kn, m), z0,
                                   quat_axis_angle((1, 0, 0), tilt), steps, 10, dt, name), name)
        frames = read_dump(os.path.join(tmp, "dump." + name))
        steps_sorted = sorted(frames)
        t = np.array([s * dt for s in steps_sorted])
        wx = np.array([frames[s]["omegax"][0] for s in steps_sorted])
        period, n = zero_crossing_period(t, wx)
        err = abs(period - period_ref) / period_ref
        check(n >= 3 and err < 5e-3,
              "rocking %s: period %.5g s over %d cycles, rigid-body small-amplitude %.5g s "
              "(relative %.2e < 5e-3)" % (cname, period, n - 1, period_ref, err))


# --- impacts against an independent integration ----------------------------------------------------

def rotation(q):
    w, x, y, z = q
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def quat_mul(p, q):
    w1, x1, y1, z1 = p
    w2, x2, y2, z2 = q
    return np.array([w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2, w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
                     w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2, w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2])


def reference_impact(axes, quat, x0, v0, w0, kn, kt, gamman, mu, dt, steps):
    """Ellipsoid on the plane z = 0 (normal +z): rigid body (angular momentum, quaternion) with the
    contact law integrated by velocity Verlet (kick-drift-kick); the contact point is the body's
    deepest point (support point along -z: A^2 d / sqrt(d^T A^2 d) in the body frame) moved up by
    half the overlap. Returns v, omega at the end and the SIEM shear energy (docs/model.md eq. 28,
    sign convention of docs/fix_wear_siem.md): dE = -F_t . v_t dt while F_t . v_t < 0 and
    F_t . v < 0, F_t the tangential contact force on the particle, v_t the tangential velocity of
    the wall point under the contact point (centre + r_c + overlap/2 n)."""
    a = np.asarray(axes, float)
    m = ellipsoid_mass(*a)
    inertia = m / 5.0 * np.array([a[1] ** 2 + a[2] ** 2, a[0] ** 2 + a[2] ** 2, a[0] ** 2 + a[1] ** 2])
    x, v = np.array(x0, float), np.array(v0, float)
    q = np.array(quat, float) / np.linalg.norm(quat)
    L = rotation(q) @ (inertia * (rotation(q).T @ np.array(w0, float)))
    n = np.array([0.0, 0.0, 1.0])
    shear = np.zeros(3)
    e_shear = 0.0

    def omega_of(q, L):
        R = rotation(q)
        return R @ ((R.T @ L) / inertia)

    def force(x, v, q, L, update):
        nonlocal shear
        R = rotation(q)
        d = R.T @ (-n)
        s_body = a * a * d / math.sqrt(np.dot(a * a * d, d))
        s = x + R @ s_body
        overlap = -s[2]
        if overlap <= 0.0:
            shear[:] = 0.0
            return np.zeros(3), np.zeros(3)
        r_c = s + 0.5 * overlap * n - x
        vc = v + np.cross(omega_of(q, L), r_c)
        vn = np.dot(vc, n)
        vt = vc - vn * n
        fn = kn * overlap - gamman * m * vn
        sh = shear + vt * dt if update else shear.copy()
        sh -= np.dot(sh, n) * n
        ft = -kt * sh
        if np.linalg.norm(ft) > mu * abs(fn):
            ft = ft * (mu * abs(fn) / np.linalg.norm(ft)) if np.linalg.norm(sh) > 0 else 0 * ft
            sh = -ft / kt
        if update:
            nonlocal e_shear
            shear = sh
            lever = r_c + 0.5 * overlap * n
            vw = v + np.cross(omega_of(q, L), lever)
            vwt = vw - np.dot(vw, n) * n
            if np.dot(ft, vwt) < 0.0 and np.dot(ft, v) < 0.0:
                e_shear -= np.dot(ft, vwt) * dt
        f = fn * n + ft
        return f, np.cross(r_c, f)

    f, tq = force(x, v, q, L, False)
    for _ in range(steps):
        v += 0.5 * dt * f / m
        L += 0.5 * dt * tq
        x += dt * v
        w = omega_of(q, L)
        # q advances by the rotation omega dt (exact for the frozen omega of the step)
        ang = np.linalg.norm(w) * dt
        if ang > 0:
            axis = w / np.linalg.norm(w)
            q = quat_mul(np.concatenate([[math.cos(ang / 2)], math.sin(ang / 2) * axis]), q)
            q /= np.linalg.norm(q)
        f, tq = force(x, v, q, L, True)
        v += 0.5 * dt * f / m
        L += 0.5 * dt * tq
    return v, omega_of(q, L), e_shear


def check_impacts(args, tmp):
    write_stl(os.path.join(tmp, "floor.stl"), flat_floor())
    axes = (6e-4, 4e-4, 2.5e-4)
    m = ellipsoid_mass(*axes)
    kn, kt, mu, e = 2.0e3, 1.5e3, 0.3, 0.7
    gamman = damping_per_mass(e, kn, m)
    dt, steps = 1e-7, 4000       # the contact lasts ~ pi sqrt(m/kn) = 4.5e-5 s = 450 steps
    cases = [("centred_normal", None, (0.0, 0.0, -0.5), (0, 0, 0)),
             ("tilted_normal", quat_axis_angle((1, 0, 0), 30.0), (0.0, 0.0, -0.5), (0, 0, 0)),
             ("tilted_oblique", quat_axis_angle((1, 1, 0), 45.0), (0.35, -0.15, -0.5), (0, 0, 0)),
             ("spinning_oblique", quat_axis_angle((0, 1, 2), 70.0), (-0.2, 0.3, -0.4),
              (400.0, -200.0, 900.0))]
    for cname, quat, v0, w0 in cases:
        q = quat if quat is not None else (1.0, 0.0, 0.0, 0.0)
        R = rotation(q)
        d = R.T @ np.array([0.0, 0.0, -1.0])
        a2 = np.asarray(axes) ** 2
        lowest = -(R @ (a2 * d / math.sqrt(np.dot(a2 * d, d))))[2]
        x0 = (0.0013, -0.0004, lowest + 1e-6)
        lines = header("superquadric") + hooke_props(kn, kt, gamman, mu)
        lines += particle_lines(1, x0, shape=axes, quat=quat, v=v0, w=w0)
        lines += ["fix wall all mesh/surface file floor.stl type 2",
                  "fix wg all wall/gran model hooke/stiffness tangential history surface "
                  "superquadric mesh n_meshes 1 meshes wall",
                  "fix integr all nve/superquadric", "timestep %r" % dt,
                  "fix wear all wear/siem mesh wall flow_pressure 1e9 k 4 file wear_%s_*.csv "
                  "every %d" % (cname, steps)]
        lines += dump_lines(steps, cname) + ["run %d" % steps]
        run(args, tmp, "\n".join(lines) + "\n", cname)
        e_run = sum(read_wear_energy(os.path.join(tmp, "wear_%s_%d.csv" % (cname, steps))).values())
        last = read_dump(os.path.join(tmp, "dump." + cname))[steps]
        v = np.array([last[k][0] for k in ("vx", "vy", "vz")])
        w = np.array([last[k][0] for k in ("omegax", "omegay", "omegaz")])
        v_ref, w_ref, e_ref = reference_impact(axes, q, x0, v0, w0, kn, kt, gamman, mu, dt / 4,
                                               4 * steps)
        v_scale = np.linalg.norm(v0)
        w_scale = max(np.linalg.norm(w_ref), v_scale / min(axes) * 0.01)
        dv = np.linalg.norm(v - v_ref) / v_scale
        dw = np.linalg.norm(w - w_ref) / w_scale
        check(dv < 2e-3 and dw < 5e-3,
              "impacts %s: rebound v %s vs reference %s (|dv|/|v0| %.1e < 2e-3), omega %s vs %s "
              "(relative %.1e < 5e-3)" % (cname, np.round(v, 5), np.round(v_ref, 5), dv,
                                           np.round(w, 2), np.round(w_ref, 2), dw))
        e_kin = 0.5 * m * float(np.dot(v0, v0))
        check(abs(e_run - e_ref) < 1e-2 * max(e_ref, 1e-3 * e_kin),
              "impacts %s: fix wear/siem E_shear %.4e J vs reference %.4e J (1e-2 of it, or of "
              "1e-3 of the impact energy %.2e J)" % (cname, e_run, e_ref, e_kin))
        if cname == "centred_normal":
            e_n = -v[2] / v0[2]
            check(abs(e_n - e) < 2e-3 and np.linalg.norm(w) < 1e-6,
                  "impacts centred normal: restitution %.5f, set %.3f; no spin (|omega| %.1e)"
                  % (e_n, e, np.linalg.norm(w)))


# --- edges and corners --------------------------------------------------------------------------------

def roof(half=0.005, angle_deg=120.0):
    """Two facets meeting at the ridge y = 0, z = 0 (along x), falling off at (180-angle)/2 each."""
    s = math.tan(math.radians(0.5 * (180.0 - angle_deg)))
    p = [(-half, 0.0, 0.0), (half, 0.0, 0.0), (half, -half, -half * s), (-half, -half, -half * s),
         (half, half, -half * s), (-half, half, -half * s)]
    return [(p[0], p[3], p[2]), (p[0], p[2], p[1]), (p[0], p[1], p[4]), (p[0], p[4], p[5])]


def pyramid(half=0.005, drop=0.002):
    apex = (0.0, 0.0, 0.0)
    base = [(-half, -half, -drop), (half, -half, -drop), (half, half, -drop), (-half, half, -drop)]
    return [(apex, base[k], base[(k + 1) % 4]) for k in range(4)]


def kinetic_energy(frame, axes):
    m = ellipsoid_mass(*axes)
    a = np.asarray(axes)
    inertia = m / 5.0 * np.array([a[1] ** 2 + a[2] ** 2, a[0] ** 2 + a[2] ** 2, a[0] ** 2 + a[1] ** 2])
    v = np.array([frame[k][0] for k in ("vx", "vy", "vz")])
    w = np.array([frame[k][0] for k in ("omegax", "omegay", "omegaz")])
    q = [frame["quat%d" % k][0] for k in range(1, 5)]
    wb = rotation(q).T @ w
    return 0.5 * m * v @ v + 0.5 * np.sum(inertia * wb * wb)


def check_edges(args, tmp):
    axes = (6e-4, 4e-4, 2.5e-4)
    kn = 2.0e3
    dt, steps = 1e-7, 6000
    cols = COLUMNS + ["quat1", "quat2", "quat3", "quat4"]
    for gname, tris in (("edge", roof()), ("corner", pyramid())):
        write_stl(os.path.join(tmp, gname + ".stl"), tris)
        for quat in (quat_axis_angle((0, 1, 0), 90.0), quat_axis_angle((1, 2, 3), 40.0)):
            name = "%s_%d" % (gname, int(round(2 * math.degrees(math.acos(quat[0])))))
            R = rotation(quat)
            d = R.T @ np.array([0.0, 0.0, -1.0])
            a2 = np.asarray(axes) ** 2
            lowest = -(R @ (a2 * d / math.sqrt(np.dot(a2 * d, d))))[2]
            x0 = (0.00005, 0.00003, lowest + 1e-5)
            lines = header("superquadric") + hooke_props(kn, kn, 0.0, 0.0)
            lines += particle_lines(1, x0, shape=axes, quat=quat, v=(0.05, -0.02, -0.5),
                                    w=(100.0, 0.0, -50.0))
            lines += ["fix wall all mesh/surface file %s.stl type 2 curvature 1e-5" % gname,
                      "fix wg all wall/gran model hooke/stiffness tangential no_history surface "
                      "superquadric mesh n_meshes 1 meshes wall",
                      "fix integr all nve/superquadric", "timestep %r" % dt]
            lines += dump_lines(50, name, cols) + ["run %d" % steps]
            run(args, tmp, "\n".join(lines) + "\n", name)
            frames = read_dump(os.path.join(tmp, "dump." + name))
            e0 = kinetic_energy(frames[0], axes)
            e1 = kinetic_energy(frames[steps], axes)
            touched = max(abs(frames[s]["fz"][0]) for s in frames) > 0.0
            vz_after = frames[steps]["vz"][0]
            check(touched and vz_after > 0.0 and e1 <= e0 * (1.0 + 1e-4),
                  "edges %s: elastic frictionless contact, kinetic energy after / before = "
                  "%.6f (no gain: <= 1 + 1e-4), rebounds (vz %.3g m/s)" % (name, e1 / e0, vz_after))


# --- MPI and restart -----------------------------------------------------------------------------------

def many_ellipsoids(kn, kt, gamman, mu):
    """Six ellipsoids of different shapes and orientations falling onto the floor near x = 0."""
    out = []
    for i in range(6):
        shape = (6e-4 - 5e-5 * i, 4e-4, 2.5e-4 + 2e-5 * i, 2.0 + 0.5 * (i % 3), 2.0 + 0.7 * (i % 2))
        x = (-0.0025 + 0.001 * i, 0.0008 * ((-1) ** i), 7e-4 + 1e-4 * i)
        quat = quat_axis_angle((1, i, 2), 17.0 * i + 5)
        out += particle_lines(i + 1, x, shape=shape, quat=quat,
                              v=(0.3 * ((-1) ** i), 0.1 * i, -0.6), w=(50.0 * i, -30.0, 20.0))
    return header("superquadric") + hooke_props(kn, kt, gamman, mu) + out


def check_mpi(args, tmp):
    write_stl(os.path.join(tmp, "floor.stl"), flat_floor())
    dumps = {}
    for procs in (1, 2):
        name = "mpi%d" % procs
        lines = many_ellipsoids(2.0e3, 1.5e3, 300.0, 0.3)
        lines.insert(6, "processors 2 1 1" if procs == 2 else "processors 1 1 1")
        lines += ["fix wall all mesh/surface file floor.stl type 2",
                  "fix wg all wall/gran model hooke/stiffness tangential history surface "
                  "superquadric mesh n_meshes 1 meshes wall",
                  "fix grav all gravity 9.81 vector 0 0 -1",
                  "fix integr all nve/superquadric", "timestep 1e-6"]
        lines += dump_lines(200, name) + ["run 3000"]
        run(args, tmp, "\n".join(lines) + "\n", name, procs=procs)
        dumps[procs] = read_dump(os.path.join(tmp, "dump." + name))
    worst, touched = 0.0, False
    for s in dumps[1]:
        for col in COLUMNS[1:]:
            scale = max(np.max(np.abs(dumps[1][s][col])), 1e-300)
            worst = max(worst, np.max(np.abs(dumps[2][s][col] - dumps[1][s][col])) / scale)
        touched = touched or np.max(np.abs(dumps[1][s]["fz"])) > 0.0
    crossed = len({np.sign(x) for s in dumps[1] for x in dumps[1][s]["x"]}) == 2
    check(touched and crossed and worst < 1e-12,
          "mpi: 2 ranks (particles on both sides of x = 0) vs 1 rank, worst relative difference "
          "%.2e (< 1e-12)" % worst)


def check_restart(args, tmp):
    write_stl(os.path.join(tmp, "floor.stl"), flat_floor())
    common = ["fix wall all mesh/surface file floor.stl type 2",
              "fix wg all wall/gran model hooke/stiffness tangential history surface superquadric "
              "mesh n_meshes 1 meshes wall",
              "fix grav all gravity 9.81 vector 0 0 -1",
              "fix integr all nve/superquadric", "timestep 1e-6"]
    n = 1500
    lines = many_ellipsoids(2.0e3, 1.5e3, 300.0, 0.3) + common
    run(args, tmp, "\n".join(lines + dump_lines(2 * n, "full") + ["run %d" % (2 * n)]) + "\n",
        "full")
    run(args, tmp, "\n".join(lines + ["run %d" % n, "write_restart sq.restart"]) + "\n", "first")
    second = ["atom_style superquadric", "atom_modify map array sort 0 0", "boundary f f f",
              "newton off", "units si", "communicate single vel yes", "read_restart sq.restart",
              "neighbor 0.0005 bin", "neigh_modify delay 0"] + hooke_props(2.0e3, 1.5e3, 300.0, 0.3)
    second += common + dump_lines(n, "second") + ["run %d" % n]
    run(args, tmp, "\n".join(second) + "\n", "second")
    full = read_dump(os.path.join(tmp, "dump.full"))[2 * n]
    resumed = read_dump(os.path.join(tmp, "dump.second"))[2 * n]
    worst = 0.0
    for col in COLUMNS[1:]:
        scale = max(np.max(np.abs(full[col])), 1e-300)
        worst = max(worst, np.max(np.abs(resumed[col] - full[col])) / scale)
    in_contact = np.max(np.abs(full["fz"])) > 0.0
    check(in_contact and worst < 1e-12,
          "restart: run %d + write/read_restart + run %d = run %d (contacts at the restart), worst "
          "relative difference %.2e (< 1e-12)" % (n, n, 2 * n, worst))


# --- overlap warning ---------------------------------------------------------------------------------

def check_overlap(args, tmp):
    write_stl(os.path.join(tmp, "floor.stl"), flat_floor())
    axes = (6e-4, 4e-4, 2.5e-4)
    m = ellipsoid_mass(*axes)
    kn, v = 5.0, 0.5           # soft: elastic peak overlap v sqrt(m/kn) = 0.71 c
    lines = header("superquadric") + hooke_props(kn, kn, 0.0, 0.0)
    lines += particle_lines(1, (0.0, 0.0, axes[2] + 1e-6), shape=axes, v=(0.0, 0.0, -v))
    lines += ["fix wall all mesh/surface file floor.stl type 2",
              "fix wg all wall/gran model hooke/stiffness tangential history surface superquadric "
              "mesh n_meshes 1 meshes wall", "fix integr all nve/superquadric", "timestep 1e-6",
              "run 3000"]
    _, text = run(args, tmp, "\n".join(lines) + "\n", "overlap")
    peak = v * math.sqrt(m / kn) / axes[2]
    warned = [l for l in text.splitlines() if "WARNING" in l and "superquadric particle 1 " in l]
    logged = [l for l in text.splitlines() if "largest superquadric wall overlap" in l]
    value = float(logged[0].split("run:")[1].split()[0]) if logged else float("nan")
    check(len(warned) >= 1 and len({w for w in warned}) == 1,
          "overlap: warned once naming particle 1 (%d warning line(s))" % len(warned))
    check(abs(value - peak) < 5e-3 * peak,
          "overlap: logged largest overlap / c = %.4g, elastic v sqrt(m/k_n)/c = %.4g" % (value, peak))


# --- errors ------------------------------------------------------------------------------------------

def check_errors(args, tmp):
    write_stl(os.path.join(tmp, "floor.stl"), flat_floor())
    base = header("superquadric") + hooke_props(1e3, 1e3, 0.0, 0.3) + particle_lines(
        1, (0.0, 0.0, 0.001), shape=(6e-4, 4e-4, 2.5e-4))
    mesh = ["fix wall all mesh/surface file floor.stl type 2"]
    cases = [
        ("no_surface", base + mesh + ["fix wg all wall/gran model hooke/stiffness tangential "
                                      "history mesh n_meshes 1 meshes wall"],
         ["needs `surface superquadric`"]),
        ("sphere_atoms", header("sphere") + hooke_props(1e3, 1e3, 0.0, 0.3) + mesh + [
            "fix wg all wall/gran model hooke/stiffness tangential history surface superquadric "
            "mesh n_meshes 1 meshes wall"], ["surface superquadric needs atom_style superquadric"]),
        ("cohesion", base + mesh + ["fix m6 all property/global cohesionEnergyDensity "
                                    "peratomtypepair 2 1 1 1 1",
                                    "fix wg all wall/gran model hooke/stiffness tangential history "
                                    "cohesion sjkr surface superquadric mesh n_meshes 1 meshes wall"],
         ["does not support cohesion sjkr", "allowed:"]),
        ("normal_model", base + mesh + ["fix wg all wall/gran model hooke/hysteresis tangential "
                                        "history surface superquadric mesh n_meshes 1 meshes wall"],
         ["does not support model hooke/hysteresis"]),
        ("cylinder", base + ["fix wg all wall/gran model hooke/stiffness tangential history "
                             "surface superquadric primitive type 2 zcylinder 0.005 0 0"],
         ["primitive wall zcylinder", "allowed: xplane, yplane, zplane"]),
        ("curvature", base + mesh + ["fix wg all wall/gran model hooke/stiffness tangential history "
                                     "surface superquadric curvatureLimitFactor 1 mesh n_meshes 1 "
                                     "meshes wall"],
         ["curvatureLimitFactor 1 is not supported"]),
        ("mean_curvature", base + mesh + ["fix wg all wall/gran model hooke/stiffness tangential "
                                          "history surface superquadric meanCurvature yes mesh "
                                          "n_meshes 1 meshes wall"],
         ["meanCurvature yes is not supported"]),
    ]
    for cname, lines, needles in cases:
        rc, text = run(args, tmp, "\n".join(lines + ["run 1"]) + "\n", "err_" + cname,
                       expect_fail=True)
        found = [n for n in needles if n in text]
        check(rc != 0 and len(found) == len(needles),
              "errors %s: refused (exit %d) with a message naming it (%s)"
              % (cname, rc, "; ".join(needles)))


CHECKS = {"sphere_limit": check_sphere_limit, "rest": check_rest, "rocking": check_rocking,
          "impacts": check_impacts, "edges": check_edges, "mpi": check_mpi,
          "restart": check_restart, "overlap": check_overlap, "errors": check_errors}


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("check", choices=sorted(CHECKS))
    p.add_argument("--erodem", required=True)
    p.add_argument("--mpirun", default="mpirun")
    p.add_argument("--keep", action="store_true")
    args = p.parse_args()
    tmp = tempfile.mkdtemp(prefix="sqwall_%s_" % args.check)
    CHECKS[args.check](args, tmp)
    if failures:
        print("kept %s" % tmp)
        sys.exit("FAIL: %d check(s) failed" % len(failures))
    if not args.keep:
        shutil.rmtree(tmp, ignore_errors=True)
    else:
        print("kept %s" % tmp)


if __name__ == "__main__":
    main()
