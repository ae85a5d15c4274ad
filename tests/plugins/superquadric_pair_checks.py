#!/usr/bin/python3
"""Whole-run checks of `pair_style gran ... surface superquadric` (docs/pair_gran.md).

Each check writes a small LIGGGHTS input, runs erodem, reads `dump custom` output and compares it
with values computed here, independently of erodem's geometry library:

  sphere    sphere limit: two a = b = c, n1 = n2 = 2 superquadrics under `surface superquadric`
            against the same two bodies as atom_style sphere under the stock pair, head-on and
            oblique with spin, hertz and hooke/stiffness with tangential history: positions,
            velocities, omega and forces agree to 1e-9 relative at every dumped step.
  headon    two aligned prolate ellipsoids meeting tip to tip along their long axis (hertz,
            e = 0.5): the rebound ratio of the relative velocity against an RK4 integration,
            written here, of LIGGGHTS' hertz law m* d'' = -(kn(d) d + gn(d) d') with the
            volume-equivalent radii (Di Renzo & Di Maio, Chem. Eng. Sci. 59 (2004) 525, the
            formulas of LIGGGHTS' normal_model_hertz); no spin appears.
  conserve  off-centre and oblique collisions of two rotated ellipsoids (hertz, tangential
            history with friction; e = 1 and e = 0.6): total linear momentum constant to
            round-off, total angular momentum about the origin (sum of x × m v + L) constant, and
            with e = 1 no kinetic energy (translation + rotation) gained.
  spin      a frictionless sphere hits a tilted prolate ellipsoid off its centre (hertz, e = 0.9):
            the ellipsoid's spin and both bodies' velocities after the impact against a rigid-body
            RK4 integration written here (sphere-ellipsoid overlap from the closest point on the
            ellipsoid, force through the contact point midway through the overlap, Euler's
            equations for the ellipsoid).
  mpi       ellipsoids colliding across the boundary between 2 ranks: the same dump as on 1 rank.
  restart   run N (a contact in progress at step N) + write_restart + read_restart + run N = run 2N
            (tangential history and the warm-start normal of the pair carried over; e = 1, since
            LIGGGHTS' first force after a restart sees the full-step velocity, not the half-step one,
            so damping differs across any restart, the stock sphere pair's too).
  overlap   an overlap beyond half the smallest half-axis is warned about once per run.
  errors    bad input refused with a message naming it: `surface superquadric` on atom_style
            sphere, atom_style superquadric without it, a model combination not offered.
  tutorial  LIGGGHTS' own Tutorials_public/superquadric/in.particle_particle (liggghts-doc), run
            unchanged: the aligned head-on case rebounds at the restitution it sets (against the
            RK4 of the hertz law), the tilted blocky case conserves momentum and gains no energy.
"""
import argparse
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import unittest

import numpy as np

from liggghts_log import MPI_ENV
from superquadric_checks import read_dump, rotation, run_input, sq_inertia, sq_volume

BOX = (-0.02, 0.02, -0.02, 0.02, -0.02, 0.02)   # m
COLUMNS = ("id x y z vx vy vz fx fy fz omegax omegay omegaz tqx tqy tqz angmomx angmomy angmomz "
           "mass").split()
SPHERE_COLUMNS = [c for c in COLUMNS if not c.startswith("angmom")]
Y, NU = 5.0e6, 0.3          # Young's modulus [Pa], Poisson's ratio
RHO = 2500.0                # kg/m3


def materials(e, mu, kn=None):
    lines = ["fix m1 all property/global youngsModulus peratomtype %r" % Y,
             "fix m2 all property/global poissonsRatio peratomtype %r" % NU,
             "fix m3 all property/global coefficientRestitution peratomtypepair 1 %r" % e,
             "fix m4 all property/global coefficientFriction peratomtypepair 1 %r" % mu]
    if kn is not None:   # hooke/stiffness
        lines += ["fix m5 all property/global kn peratomtypepair 1 %r" % kn,
                  "fix m6 all property/global kt peratomtypepair 1 %r" % (0.8 * kn),
                  "fix m7 all property/global gamman peratomtypepair 1 %r" % 2e-3,
                  "fix m8 all property/global gammat peratomtypepair 1 %r" % 1e-3]
    return lines


def header(style, procs=None):
    lines = ["atom_style %s" % style, "atom_modify map array sort 0 0", "boundary f f f",
             "newton off", "units si", "communicate single vel yes"]
    if procs:
        lines.append("processors %s" % procs)
    lines += ["region box block %r %r %r %r %r %r units box" % BOX, "create_box 1 box",
              "neighbor 0.001 bin", "neigh_modify delay 0"]
    return lines


def body_lines(k, body, style):
    """create_atoms + set for body k (1-based): dict x, v, omega, and shape/block/quat or r."""
    x, v, w = body["x"], body["v"], body.get("omega", (0, 0, 0))
    lines = ["create_atoms 1 single %r %r %r units box" % tuple(x)]
    if style == "sphere":
        geo = "diameter %r density %r" % (2 * body["r"], RHO)
    else:
        a, b, c = body.get("shape", (body.get("r"),) * 3)
        n1, n2 = body.get("block", (2, 2))
        geo = "shape %r %r %r blockiness %r %r density %r" % (a, b, c, n1, n2, RHO)
        if "quat" in body:
            geo += " quat %r %r %r %r" % tuple(body["quat"])
    lines.append("set atom %d %s vx %r vy %r vz %r omegax %r omegay %r omegaz %r"
                 % ((k, geo) + tuple(v) + tuple(w)))
    return lines


def pair_line(model, style):
    return "pair_style gran %s%s" % (model, " surface superquadric" if style != "sphere" else "")


def script(name, style, bodies, model, mat, dt, steps, every, procs=None, extra=()):
    lines = header(style, procs) + mat + [pair_line(model, style), "pair_coeff * *",
                                          "timestep %r" % dt]
    for k, body in enumerate(bodies, 1):
        lines += body_lines(k, body, style)
    lines.append("fix integr all %s" % ("nve/sphere" if style == "sphere" else "nve/superquadric"))
    cols = SPHERE_COLUMNS if style == "sphere" else COLUMNS
    fmt = " ".join(["%d"] + ["%.17g"] * (len(cols) - 1))
    lines += ["dump d all custom %d dump.%s %s" % (every, name, " ".join(cols)),
              "dump_modify d sort id format \"%s\"" % fmt]
    lines += list(extra) + ["run %d" % steps]
    return "\n".join(lines) + "\n"


def run_case(args, tmp, name, *a, np_=1, **kw):
    run_input(args.erodem, args, tmp, script(name, *a, **kw), name, np_=np_)
    return read_dump(os.path.join(tmp, "dump." + name))


def vec(frame, name, k):
    return np.array([frame[name + c][k] for c in "xyz"])


def worst_relative(frames_a, frames_b, columns, scales):
    """Largest |a - b| / scale over steps, atoms and the columns (scale per column prefix)."""
    worst = {}
    for step in frames_a:
        for col in columns:
            key = col.rstrip("xyz") if col not in ("x", "y", "z") else "x"
            d = float(np.max(np.abs(frames_a[step][col] - frames_b[step][col]))) / scales[key]
            worst[key] = max(worst.get(key, 0.0), d)
    return worst


# --- LIGGGHTS' hertz law, written out (normal_model_hertz.h; Di Renzo & Di Maio 2004) ----------------

def hertz_constants(r1, r2, m1, m2, e, young=Y, poisson=NU):
    y_eff = 1.0 / (2 * (1 - poisson * poisson) / young)
    r_eff = r1 * r2 / (r1 + r2)
    m_eff = m1 * m2 / (m1 + m2)
    beta = math.log(e) / math.sqrt(math.log(e) ** 2 + math.pi ** 2)
    return y_eff, r_eff, m_eff, beta


def hertz_force(delta, ddelta, y_eff, r_eff, m_eff, beta):
    """Normal force [N] at overlap delta > 0 and overlap rate ddelta (> 0 approaching)."""
    sq = math.sqrt(r_eff * delta)
    kn = 4.0 / 3.0 * y_eff * sq
    gn = -2.0 * math.sqrt(5.0 / 6.0) * beta * math.sqrt(2.0 * y_eff * sq * m_eff)
    return kn * delta + gn * ddelta


def hertz_restitution(r1, r2, m1, m2, e, v_in, dt, young=Y, poisson=NU):
    """Rebound ratio of a head-on impact at relative speed v_in: RK4 of m* d'' = -F(d, d')."""
    consts = hertz_constants(r1, r2, m1, m2, e, young, poisson)
    m_eff = consts[2]

    def rhs(s):
        d, dd = s
        return np.array([dd, -hertz_force(max(d, 0.0), dd, *consts) / m_eff])

    s = np.array([0.0, v_in])
    while True:
        k1 = rhs(s)
        k2 = rhs(s + 0.5 * dt * k1)
        k3 = rhs(s + 0.5 * dt * k2)
        k4 = rhs(s + dt * k3)
        nxt = s + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        if nxt[0] < 0:   # out of contact: the rate at d = 0 by linear interpolation
            f = s[0] / (s[0] - nxt[0])
            return -(s[1] + f * (nxt[1] - s[1])) / v_in
        s = nxt


# --- checks ------------------------------------------------------------------------------------------

def check_sphere(args, tmp):
    r1, r2 = 1.0e-3, 0.7e-3
    cases = {
        "headon": [dict(x=(-0.0025, 0, 0), v=(0.5, 0, 0), r=r1),
                   dict(x=(0.0025, 0, 0), v=(-0.5, 0, 0), r=r2)],
        "oblique": [dict(x=(-0.0025, 0.0004, -0.0002), v=(0.5, 0.1, 0), omega=(0, 30, 200), r=r1),
                    dict(x=(0.0025, -0.0003, 0.0002), v=(-0.5, 0, 0.05), omega=(100, 0, -50),
                         r=r2)],
    }
    models = {"hertz": ("model hertz tangential history", materials(0.7, 0.4)),
              "hooke_stiffness": ("model hooke/stiffness tangential history",
                                  materials(0.7, 0.4, kn=2000.0))}
    dt, steps, every = 2e-6, 3000, 25
    report = []
    for cname, bodies in cases.items():
        for mname, (model, mat) in models.items():
            name = "%s_%s" % (cname, mname)
            ref = run_case(args, tmp, name + "_sphere", "sphere", bodies, model, mat, dt, steps, every)
            got = run_case(args, tmp, name + "_sq", "superquadric", bodies, model, mat, dt, steps,
                           every)
            # The impact must happen, or the comparison is empty.
            v_end = ref[max(ref)]["vx"][0]
            if not v_end < 0.3:
                sys.exit("FAIL sphere %s: no collision (vx of body 1 at the end %r)" % (name, v_end))
            f_scale = max(float(np.max(np.abs(ref[s]["fx"]))) for s in ref) or 1.0
            t_scale = max(float(np.max(np.abs(ref[s]["tqy"]) + np.abs(ref[s]["tqz"]))) for s in ref)
            w_scale = max(float(np.max(np.abs(ref[s]["omegaz"]) + np.abs(ref[s]["omegay"])))
                          for s in ref)
            scales = {"x": 0.005, "v": 0.5, "f": f_scale, "omega": max(w_scale, 1.0),
                      "tq": max(t_scale, 1e-30), "mass": ref[0]["mass"][0], "id": 1.0}
            worst = worst_relative(ref, got, SPHERE_COLUMNS, scales)
            bad = {k: v for k, v in worst.items() if v > 1e-9}
            if bad:
                sys.exit("FAIL sphere %s: superquadric vs sphere path differs: %s" % (name, bad))
            report.append("%s %.0e" % (name, max(worst.values())))
    print("OK sphere: superquadric = sphere path to (worst relative) %s" % ", ".join(report))


def ellipsoid_pair(gap, speed):
    """Two aligned 1:1:2 prolate ellipsoids tip to tip along z."""
    a, c = 1.0e-3, 2.0e-3
    return [dict(x=(0, 0, -c - gap), v=(0, 0, speed), shape=(a, a, c)),
            dict(x=(0, 0, c + gap), v=(0, 0, -speed), shape=(a, a, c))], a, c


def check_headon(args, tmp):
    e, speed = 0.5, 0.2
    bodies, a, c = ellipsoid_pair(2e-4, speed)
    dt, steps = 1e-7, 30000
    frames = run_case(args, tmp, "headon", "superquadric", bodies, "model hertz tangential history",
                      materials(e, 0.5), dt, steps, 100)
    last = frames[max(frames)]
    v_rel_out = last["vz"][1] - last["vz"][0]
    if abs(last["x"][0]) > 1e-15 or not v_rel_out > 0:
        sys.exit("FAIL headon: no rebound along the axis (v_rel after %r)" % v_rel_out)
    ratio = v_rel_out / (2 * speed)
    m = RHO * sq_volume(a, a, c, 2, 2)
    r_eq = (a * a * c) ** (1.0 / 3.0)
    ref = hertz_restitution(r_eq, r_eq, m, m, e, 2 * speed, 1e-8)
    spin = max(float(np.max(np.abs(vec(last, "omega", k)))) for k in range(2))
    lateral = max(abs(last["vx"][k]) + abs(last["vy"][k]) for k in range(2))
    if abs(ratio / ref - 1) > 2e-4 or spin > 1e-9 or lateral > 1e-12:
        sys.exit("FAIL headon: rebound ratio %.6f vs RK4 of the hertz law %.6f (e set %.2f); "
                 "spin %.1e rad/s, lateral speed %.1e m/s" % (ratio, ref, e, spin, lateral))
    print("OK headon: rebound ratio %.6f vs RK4 of the hertz law %.6f (rel %.1e; e set %.2f); "
          "spin %.0e rad/s" % (ratio, ref, abs(ratio / ref - 1), e, spin))


def totals(frame):
    """Total momentum, angular momentum about the origin, kinetic energy (trans + rot)."""
    p, l, ke = np.zeros(3), np.zeros(3), 0.0
    for k in range(len(frame["id"])):
        m = frame["mass"][k]
        x = np.array([frame[c][k] for c in ("x", "y", "z")])
        v = vec(frame, "v", k)
        w = vec(frame, "omega", k)
        lk = vec(frame, "angmom", k)
        p += m * v
        l += m * np.cross(x, v) + lk
        ke += 0.5 * m * v.dot(v) + 0.5 * w.dot(lk)
    return p, l, ke


def check_conserve(args, tmp):
    a, b, c = 1.2e-3, 0.8e-3, 0.5e-3
    bodies = [dict(x=(-0.003, 0.0006, 0.0002), v=(0.6, 0.05, 0.0), omega=(10, -40, 80),
                   shape=(a, b, c), quat=(1, 2, 3, 35)),
              dict(x=(0.003, -0.0004, -0.0003), v=(-0.5, 0.0, 0.08), omega=(-60, 20, 0),
                   shape=(c, a, b), block=(3, 2.5), quat=(0, 1, 1, 70))]
    dt, steps, every = 1e-6, 12000, 200
    out = []
    for e, mu in ((1.0, 0.0), (1.0, 0.5), (0.6, 0.5)):
        name = "conserve_e%g_mu%g" % (e, mu)
        frames = run_case(args, tmp, name, "superquadric", bodies, "model hertz tangential history",
                          materials(e, mu), dt, steps, every)
        steps_ = sorted(frames)
        p0, l0, ke0 = totals(frames[steps_[0]])
        worst_l = 0.0
        ke_max = ke0
        for s in steps_:
            p, l, ke = totals(frames[s])
            worst_l = max(worst_l, float(np.max(np.abs(l - l0))) / np.linalg.norm(l0))
            ke_max = max(ke_max, ke)
        p_end, l_end, ke_end = totals(frames[steps_[-1]])
        spin_change = np.linalg.norm(vec(frames[steps_[-1]], "omega", 0) -
                                     vec(frames[steps_[0]], "omega", 0))
        p_scale = sum(frames[steps_[0]]["mass"][k] * np.linalg.norm(vec(frames[steps_[0]], "v", k))
                      for k in range(2))
        dp = max(float(np.max(np.abs(totals(frames[s])[0] - p0))) for s in steps_) / p_scale
        if spin_change < 1.0:
            sys.exit("FAIL conserve %s: no collision (spin of body 1 changed by %.2e rad/s)"
                     % (name, spin_change))
        gain = ke_max / ke0 - 1
        # Elastic and frictionless: the energy comes back (to the integrator's O(dt^2) in contact).
        elastic_off = abs(ke_end / ke0 - 1) if (e == 1.0 and mu == 0.0) else 0.0
        if (dp > 1e-13 or worst_l > 1e-11 or (e == 1.0 and gain > 1e-6) or elastic_off > 1e-5
                or (e < 1 and ke_end >= ke0)):
            sys.exit("FAIL conserve %s: momentum drift %.1e (of sum m|v|), angular momentum drift "
                     "%.1e, kinetic energy max/start - 1 = %.1e, end/start %.8f"
                     % (name, dp, worst_l, gain, ke_end / ke0))
        out.append("e=%g mu=%g: momentum %.0e, angular momentum %.0e, energy max/start-1 %.0e, "
                   "end/start - 1 %.1e" % (e, mu, dp, worst_l, gain, ke_end / ke0 - 1))
    print("OK conserve: " + "; ".join(out))


# --- independent rigid-body integration: sphere on ellipsoid -----------------------------------------

def closest_on_ellipsoid(p, axes):
    """Closest surface point of the ellipsoid sum (y_i/a_i)^2 = 1 to an outside point p (body
    frame): y_i = p_i a_i^2 / (a_i^2 + t), t >= 0 the root of sum (p_i a_i / (a_i^2 + t))^2 = 1."""
    a2 = axes * axes
    t = 0.0
    for _ in range(100):
        q = p * axes / (a2 + t)
        g = q.dot(q) - 1.0
        dg = -2.0 * np.sum(q * q / (a2 + t))
        step = g / dg
        t -= step
        if abs(step) < 1e-16 * (1.0 + abs(t)):
            break
    return p * a2 / (a2 + t)


def rigid_body_reference(ell, sph, e, t_end, dt):
    """RK4 of a sphere and an ellipsoid under LIGGGHTS' hertz normal force (no friction)."""
    axes = np.array(ell["shape"])
    m_e = RHO * 4.0 / 3.0 * math.pi * np.prod(axes)
    i_e = sq_inertia(axes[0], axes[1], axes[2], 2, 2, RHO)
    r_s = sph["r"]
    m_s = RHO * 4.0 / 3.0 * math.pi * r_s ** 3
    consts = hertz_constants(np.prod(axes) ** (1.0 / 3.0), r_s, m_e, m_s, e)
    ax, ay, az, ang = ell["quat"]
    u = np.array([ax, ay, az], float) / math.sqrt(ax * ax + ay * ay + az * az)
    half = math.radians(ang) / 2
    q0 = np.concatenate([[math.cos(half)], math.sin(half) * u])
    r0 = rotation(q0)
    l0 = r0 @ (i_e * (r0.T @ np.array(ell.get("omega", (0, 0, 0)), float)))
    # state: x_e, v_e, q_e, L_e, x_s, v_s
    s = np.concatenate([ell["x"], ell["v"], q0, l0, sph["x"], sph["v"]]).astype(float)

    def omega_of(q, l):
        r = rotation(q / np.linalg.norm(q))
        return r @ ((r.T @ l) / i_e)

    def rhs(s):
        xe, ve, q, l, xs, vs = s[0:3], s[3:6], s[6:10], s[10:13], s[13:16], s[16:19]
        qn = q / np.linalg.norm(q)
        r = rotation(qn)
        w = omega_of(q, l)
        f_e, t_e = np.zeros(3), np.zeros(3)
        p = r.T @ (xs - xe)
        if np.linalg.norm(p) < axes.max() + r_s and np.sum((p / axes) ** 2) > 1.0:
            y = closest_on_ellipsoid(p, axes)
            d = np.linalg.norm(p - y)
            delta = r_s - d
            if delta > 0:
                n = r @ ((p - y) / d)                     # from the ellipsoid to the sphere
                point = xe + r @ y - 0.5 * delta * n      # midway through the overlap
                v_rel = (vs - (ve + np.cross(w, point - xe))).dot(n)   # > 0 separating
                fn = hertz_force(delta, -v_rel, *consts)
                f_e = -fn * n
                t_e = np.cross(point - xe, f_e)
        wq = np.concatenate([[0.0], w])
        dq = 0.5 * quat_mul(wq, qn)
        return np.concatenate([ve, f_e / m_e, dq, t_e, vs, -f_e / m_s])

    for _ in range(int(round(t_end / dt))):
        k1 = rhs(s)
        k2 = rhs(s + 0.5 * dt * k1)
        k3 = rhs(s + 0.5 * dt * k2)
        k4 = rhs(s + dt * k3)
        s = s + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    return s[3:6], omega_of(s[6:10], s[10:13]), s[16:19], s


def quat_mul(a, b):
    w1, x1, y1, z1 = a
    w2, x2, y2, z2 = b
    return np.array([w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2, w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
                     w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2, w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2])


def check_spin(args, tmp):
    e = 0.9
    ell = dict(x=(0.0, 0.0, 0.0), v=(0.0, 0.0, 0.0), shape=(0.6e-3, 0.6e-3, 1.5e-3),
               quat=(0, 1, 0, 40))
    sph = dict(x=(-0.0022, 0.0, 0.0006), v=(0.8, 0.0, 0.0), r=0.5e-3)
    dt, steps = 2e-7, 10000        # 2 ms: the impact and well after
    frames = run_case(args, tmp, "spin", "superquadric", [ell, sph],
                      "model hertz tangential history", materials(e, 0.0), dt, steps, steps)
    last = frames[steps]
    v_e, w_e, v_s = vec(last, "v", 0), vec(last, "omega", 0), vec(last, "v", 1)
    v_e_ref, w_e_ref, v_s_ref, _ = rigid_body_reference(ell, sph, e, steps * dt, dt / 2)
    v0 = np.linalg.norm(sph["v"])
    w_scale = v0 / ell["shape"][2]
    if np.linalg.norm(w_e_ref) < 0.05 * w_scale:
        sys.exit("FAIL spin: the reference impact makes no spin (%.3g rad/s): test setup" %
                 np.linalg.norm(w_e_ref))
    dv = max(np.linalg.norm(v_e - v_e_ref), np.linalg.norm(v_s - v_s_ref)) / v0
    dw = np.linalg.norm(w_e - w_e_ref) / np.linalg.norm(w_e_ref)
    if dv > 2e-4 or dw > 2e-4:
        sys.exit("FAIL spin: after the impact v_ell %s (ref %s), v_sphere %s (ref %s), omega_ell %s "
                 "(ref %s): velocity off by %.1e of v0, spin by %.1e" % (v_e, v_e_ref, v_s, v_s_ref,
                                                                         w_e, w_e_ref, dv, dw))
    print("OK spin: ellipsoid spin %s rad/s vs rigid-body RK4 %s (rel %.1e), velocities within %.1e "
          "of the impact speed" % (np.round(w_e, 4), np.round(w_e_ref, 4), dw, dv))


def crowd():
    """Six bodies, three pairs colliding across x = 0 (the boundary of `processors 2 1 1`)."""
    out = []
    for k, (y, z) in enumerate(((-0.008, 0.0), (0.0, 0.004), (0.008, -0.004))):
        out.append(dict(x=(-0.0025, y, z), v=(0.4, 0.02 * k, 0.0), omega=(5.0 * k, 20, -10),
                        shape=(1.0e-3, 0.7e-3, 0.5e-3), block=(2 + k, 2), quat=(1, k, 2, 20 + 15 * k)))
        out.append(dict(x=(0.0025, y + 0.0003, z - 0.0002), v=(-0.4, 0.0, 0.01), omega=(0, -15, 30),
                        shape=(0.8e-3, 0.8e-3, 0.6e-3), block=(2, 3), quat=(0, 1, k, 50)))
    return out


def check_mpi(args, tmp):
    dt, steps, every = 1e-6, 12000, 400
    model, mat = "model hertz tangential history", materials(0.7, 0.5)
    one = run_case(args, tmp, "mpi1", "superquadric", crowd(), model, mat, dt, steps, every,
                   procs="1 1 1")
    two = run_case(args, tmp, "mpi2", "superquadric", crowd(), model, mat, dt, steps, every,
                   procs="2 1 1", np_=2)
    w_change = np.linalg.norm(vec(one[steps], "omega", 0) - vec(one[0], "omega", 0))
    if w_change < 1.0:
        sys.exit("FAIL mpi: no collision (spin change %.2e rad/s)" % w_change)
    scales = {"x": 0.005, "v": 0.4, "f": 1.0, "omega": 100.0, "tq": 1e-3, "angmom": 1e-9,
              "mass": one[0]["mass"][0], "id": 1.0}
    worst = worst_relative(one, two, COLUMNS, scales)
    if max(worst.values()) > 1e-12:
        sys.exit("FAIL mpi: 1 vs 2 ranks differ: %s" % worst)
    print("OK mpi: 1 and 2 ranks agree to %.0e (worst scaled difference)" % max(worst.values()))


def check_restart(args, tmp):
    a, b, c = 1.2e-3, 0.8e-3, 0.5e-3
    bodies = [dict(x=(-0.0015, 0.0003, 0.0), v=(0.3, 0.0, 0.0), omega=(0, 0, 40), shape=(a, b, c),
                   quat=(1, 1, 0, 30)),
              dict(x=(0.0015, -0.0002, 0.0001), v=(-0.3, 0.0, 0.0), shape=(a, b, c),
                   quat=(0, 0, 1, 60))]
    # e = 1: no velocity-dependent force. Velocity Verlet computes the force of step N with the
    # half-step velocity, the first force after read_restart with the full-step one, so a damped
    # contact across a restart differs by design (the stock sphere pair too); elastic forces and the
    # tangential spring (history) do not.
    model, mat = "model hertz tangential history", materials(1.0, 0.5)
    dt, half, every = 1e-6, 2500, 100   # the contact lasts from step ~2380 to ~2620
    full = run_case(args, tmp, "rs_full", "superquadric", bodies, model, mat, dt, 2 * half, every)
    # The first half, writing the restart file at its end.
    lines = script("rs_a", "superquadric", bodies, model, mat, dt, half, every).replace(
        "run %d\n" % half, "run %d\nwrite_restart rs.restart\n" % half)
    run_input(args.erodem, args, tmp, lines, "rs_a")
    # Contact must be in progress at the restart point, or the history is not tested.
    f_mid = read_dump(os.path.join(tmp, "dump.rs_a"))[half]
    if np.linalg.norm(vec(f_mid, "f", 0)) == 0.0:
        sys.exit("FAIL restart: no contact at the restart step (test setup)")
    second = "\n".join(["atom_modify map array sort 0 0", "read_restart rs.restart",
                        "newton off", "communicate single vel yes", "neighbor 0.001 bin",
                        "neigh_modify delay 0"] + mat + [pair_line(model, "superquadric"),
                        "pair_coeff * *", "timestep %r" % dt, "fix integr all nve/superquadric",
                        "dump d all custom %d dump.rs_b %s" % (every, " ".join(COLUMNS)),
                        "dump_modify d sort id format \"%s\"" % " ".join(
                            ["%d"] + ["%.17g"] * (len(COLUMNS) - 1)),
                        "run %d" % half]) + "\n"
    run_input(args.erodem, args, tmp, second, "rs_b")
    resumed = read_dump(os.path.join(tmp, "dump.rs_b"))
    scales = {"x": 0.003, "v": 0.3, "f": max(np.linalg.norm(vec(f_mid, "f", 0)), 1e-30),
              "omega": 100.0, "tq": 1e-4, "angmom": 1e-9, "mass": full[0]["mass"][0], "id": 1.0}
    common = {s: full[s] for s in resumed if s in full and s > half}
    worst = worst_relative(common, {s: resumed[s] for s in common}, COLUMNS, scales)
    if not common or max(worst.values()) > 1e-10:
        sys.exit("FAIL restart: run N + restart + run N differs from run 2N: %s" % worst)
    print("OK restart: contact across the restart, resumed run = uninterrupted run to %.0e"
          % max(worst.values()))


def check_errors(args, tmp):
    body = [dict(x=(0, 0, 0), v=(0, 0, 0), r=1e-3)]
    mat = materials(0.7, 0.5)
    cases = [
        ("sphere style", header("sphere") + mat + [
            "pair_style gran model hertz tangential history surface superquadric", "pair_coeff * *"]
         + body_lines(1, body[0], "sphere") + ["run 1"],
         "surface superquadric needs atom_style superquadric"),
        ("no surface", header("superquadric") + mat + [
            "pair_style gran model hertz tangential history", "pair_coeff * *"]
         + body_lines(1, body[0], "superquadric") + ["fix i all nve/superquadric", "run 1"],
         "atom_style superquadric needs 'surface superquadric'"),
        ("combination", header("superquadric") + mat + [
            "fix m9 all property/global cohesionEnergyDensity peratomtypepair 1 1000",
            "pair_style gran model hertz tangential history cohesion sjkr surface superquadric",
            "pair_coeff * *"] + body_lines(1, body[0], "superquadric") + ["run 1"],
         "the 'cohesion' model given is not supported with surface superquadric; allowed: model hooke"),
    ]
    for what, lines, expected in cases:
        proc, text = run_input(args.erodem, args, tmp, "\n".join(lines) + "\n", "err", check=False)
        if proc.returncode == 0 or expected not in text:
            sys.exit("FAIL errors (%s): exit %d, expected message %r in:\n%s"
                     % (what, proc.returncode, expected, text[-1500:]))
    print("OK errors: %d bad inputs refused by name" % len(cases))


# --- LIGGGHTS' own superquadric tutorial, unchanged ----------------------------------------------------

TUTORIAL = ("/usr/share/doc/liggghts/examples/LIGGGHTS/Tutorials_public/superquadric/"
            "in.particle_particle")


def read_vtk(path):
    """A legacy ASCII POLYDATA file of `dump custom/vtk`: {field: array (atoms, ncomp)} by id,
    the points as 'x'."""
    words = open(path).read().split()
    out, k = {}, words.index("POINTS")
    n = int(words[k + 1])
    out["x"] = np.array(words[k + 3:k + 3 + 3 * n], float).reshape(n, 3)
    k = words.index("FieldData") + 2
    while k < len(words) and words[k] not in ("TENSOR", "VECTORS", "SCALARS"):
        name, ncomp, ntup = words[k], int(words[k + 1]), int(words[k + 2])
        out[name] = np.array(words[k + 4:k + 4 + ncomp * ntup], float).reshape(ntup, ncomp)
        k += 4 + ncomp * ntup
    order = np.argsort(out["id"][:, 0])
    return {key: val[order] for key, val in out.items()}


def thermo_rows(log):
    """(step, rke, kin_e) of the tutorial's thermo output (columns step atoms c_rke c_kin_e ...)."""
    rows, inside = [], False
    for line in open(log, errors="replace"):
        w = line.split()
        if w[:2] == ["Step", "Atoms"]:
            inside = True
        elif inside and len(w) == 7 and w[0].isdigit():
            rows.append((int(w[0]), float(w[2]), float(w[3])))
        else:
            inside = False
    return rows


def run_tutorial(args, tmp, b1, b2, angle):
    work = os.path.join(tmp, "tut_%g_%g_%g" % (b1, b2, angle))
    os.makedirs(work)
    shutil.copy(TUTORIAL, work)
    cmd = [os.path.abspath(args.erodem), "-in", "in.particle_particle", "-var", "blockiness1", str(b1), "-var",
           "blockiness2", str(b2), "-var", "angle", str(angle), "-log", "log.tut", "-screen", "none"]
    proc = subprocess.run(cmd, cwd=work, env=dict(os.environ, **MPI_ENV), capture_output=True,
                          text=True, timeout=600)
    log = os.path.join(work, "log.tut")
    if proc.returncode != 0:
        sys.exit("FAIL tutorial: erodem -in in.particle_particle (blockiness %g %g, angle %g) exited "
                 "%d\n%s" % (b1, b2, angle, proc.returncode,
                             (open(log).read() if os.path.exists(log) else "")[-2000:] + proc.stderr))
    dumps = {}
    for name in os.listdir(os.path.join(work, "post")):
        m = re.fullmatch(r"dump(\d+)\.superq\.vtk", name)
        if m:
            dumps[int(m.group(1))] = read_vtk(os.path.join(work, "post", name))
    return dumps, thermo_rows(log)


def check_tutorial(args, tmp):
    """LIGGGHTS' examples/LIGGGHTS/Tutorials_public/superquadric/in.particle_particle from the
    liggghts-doc package, run unchanged: two 2 x 2 x 4 mm bodies (hertz, tangential history,
    rolling_friction epsd2, surface superquadric, primitive walls), approaching at +-0.1 m/s along
    their long axis; the pair collides once near t = 0.36 s and no wall is reached within the run.
    Aligned ellipsoids (blockiness 2 2, angle 0): the rebound ratio is the restitution set for
    the pair (0.5) as the RK4 of the hertz law gives it, to 2e-3 (the script's dt = 1e-5 s is about
    1/60 of the contact; measured 1.1e-3), and no spin. Tilted blocky bodies (4 4, 10 degrees): total
    momentum and angular momentum about the origin conserved, kinetic energy (c_kin_e + c_rke of
    the script's thermo) never above its start, and spin made by the off-axis contact."""
    from require import require   # tests/support, on PYTHONPATH from the ctest registration
    try:
        require(os.path.exists(TUTORIAL), "%s missing: apt-get install liggghts-doc "
                                          "(scripts/install-deps.sh)" % TUTORIAL)
    except unittest.SkipTest as skip:
        print("SKIP tutorial: %s" % skip)
        sys.exit(77)
    young, poisson, e_pp, rho = 1e7, 0.3, 0.5, 2500.0   # the script's values (Yp, 0.3, cf_pp)
    a, c, v0 = 0.002, 0.004, 0.1
    dumps, thermo = run_tutorial(args, tmp, 2, 2, 0)
    last = dumps[max(dumps)]
    ratio = (last["v"][1, 2] - last["v"][0, 2]) / (2 * v0)   # approach: -2 v0
    m = rho * sq_volume(a, a, c, 2, 2)
    r_eq = (a * a * c) ** (1.0 / 3.0)
    ref = hertz_restitution(r_eq, r_eq, m, m, e_pp, 2 * v0, 1e-8, young, poisson)
    rke_max = max(r[1] for r in thermo)
    if abs(ratio / ref - 1) > 2e-3 or rke_max > 1e-20 or abs(last["mass"][0, 0] / m - 1) > 1e-11:
        sys.exit("FAIL tutorial aligned: rebound ratio %.6f vs RK4 of the hertz law %.6f (e set %g); "
                 "rotational energy up to %.2e J; mass %r vs %r" % (ratio, ref, e_pp, rke_max,
                                                                   last["mass"][0, 0], m))
    report = ["aligned: rebound %.5f vs hertz RK4 %.5f (rel %.1e), no spin" % (
        ratio, ref, abs(ratio / ref - 1))]

    dumps, thermo = run_tutorial(args, tmp, 4, 4, 10)
    steps = sorted(dumps)
    first = dumps[steps[0]]
    masses = first["mass"][:, 0]
    p0 = (masses[:, None] * first["v"]).sum(axis=0)
    l0 = sum(masses[k] * np.cross(first["x"][k], first["v"][k]) + first["angmom"][k]
             for k in range(2))
    p_scale, l_scale = masses.sum() * v0, masses.sum() * v0 * 0.05
    dp = max(float(np.max(np.abs((dumps[s]["mass"][:, 0][:, None] * dumps[s]["v"]).sum(axis=0)
                                 - p0))) for s in steps) / p_scale
    dl = max(float(np.max(np.abs(sum(dumps[s]["mass"][k, 0] * np.cross(dumps[s]["x"][k],
                                                                       dumps[s]["v"][k])
                                     + dumps[s]["angmom"][k] for k in range(2)) - l0)))
             for s in steps) / l_scale
    energy = [r[1] + r[2] for r in thermo]
    gain = max(energy) / energy[0] - 1
    spin = thermo[-1][1]
    lowest = min(float(np.min(dumps[s]["x"][:, 2])) for s in steps)
    if dp > 1e-12 or dl > 1e-10 or gain > 1e-9 or not spin > 0 or not lowest > c:
        sys.exit("FAIL tutorial tilted: momentum drift %.1e, angular momentum drift %.1e (scaled), "
                 "energy max/start - 1 = %.1e, final rotational energy %.2e J, lowest z %.4f m"
                 % (dp, dl, gain, spin, lowest))
    report.append("tilted blocky: momentum %.0e, angular momentum %.0e, energy max/start-1 %.0e, "
                  "end/start %.3f, rotational energy %.2e J" % (dp, dl, gain, energy[-1] / energy[0],
                                                                spin))
    print("OK tutorial (in.particle_particle unchanged): " + "; ".join(report))


def check_overlap(args, tmp):
    """A hard head-on impact of two oblate bodies on a soft spring: the peak overlap, from the
    undamped spring, v_rel sqrt(m*/k_n)-like, exceeds half the smallest half-axis c;
    the pair warns once (naming both particles and the ratio)."""
    a, c = 1.0e-3, 0.3e-3
    bodies = [dict(x=(0, 0, -c - 1e-5), v=(0, 0, 1.5), shape=(a, a, c)),
              dict(x=(0, 0, c + 1e-5), v=(0, 0, -1.5), shape=(a, a, c))]
    text = script("overlap", "superquadric", bodies, "model hooke/stiffness tangential history",
                  materials(0.9, 0.5, kn=200.0), 1e-6, 400, 400)
    proc, out = run_input(args.erodem, args, tmp, text, "overlap")
    lines = [l for l in out.splitlines() if "WARNING" in l and "overlap by" in l]
    log = open(os.path.join(tmp, "log.overlap")).read()
    in_log = [l for l in log.splitlines() if "WARNING" in l and "overlap by" in l]
    if len(in_log) != 1 or "particles 1 and 2" not in in_log[0] or "smallest half-axis" not in in_log[0]:
        sys.exit("FAIL overlap: expected one warning naming particles 1 and 2 in the log, got:\n%s"
                 % "\n".join(in_log or lines))
    print("OK overlap: " + in_log[0].strip())


CHECKS = {"tutorial": check_tutorial, "overlap": check_overlap, "sphere": check_sphere, "headon": check_headon, "conserve": check_conserve,
          "spin": check_spin, "mpi": check_mpi, "restart": check_restart, "errors": check_errors}


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("check", choices=sorted(CHECKS))
    parser.add_argument("--erodem", required=True)
    parser.add_argument("--liggghts", help="unused; accepted like the other check scripts")
    parser.add_argument("--mpirun", default="mpirun")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        CHECKS[args.check](args, tmp)


if __name__ == "__main__":
    main()
