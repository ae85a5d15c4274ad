#!/usr/bin/python3
"""Whole-run checks of atom_style superquadric, its `set` keywords and fix nve/superquadric.

Each check writes a small LIGGGHTS input, runs erodem, reads `dump custom` output and compares it
with values computed here, independently of erodem's geometry library:

  binding       `atom_style superquadric` reaches erodem's AtomVec (the Atom::new_avec interposition
                of liggghts_plugins/atom_style_interposition.cpp): erodem runs it and dumps shapes,
                stock `liggghts` rejects it ("Invalid atom style"), and erodem still forwards every
                other style (atom_style sphere: radius and mass as set).
  dump          dump custom columns shapex/y/z, blockiness1/2, quat1..4, mass, radius for an
                ellipsoid and a blocky body: mass = density x volume with the beta-function volume of
                Jaklic, Leonardis & Solina (2000, eq. 2.60), the principal inertia (Jaklic eq. 2.63,
                read back as L_body / omega_body), the bounding radius (ellipsoid: largest half-axis;
                cube-like n1 = n2 = n, a = b = c: a 3^(1/2 - 1/n) on the diagonal), and the
                quaternion of `quat X Y Z ANGLE` = (cos(ANGLE/2), sin(ANGLE/2) axis).
  top           torque-free symmetric top (prolate spheroid, I1 = I2 != I3), schemes split, 0, 1, 2: in
                the body frame (omega1, omega2) turns at (I3 - I1) omega3 / I1 (Goldstein, Classical
                Mechanics, 3rd ed., sec. 5.6), omega3 and the space-frame angular momentum stay.
  flip          asymmetric ellipsoid spun near its intermediate axis (Dzhanibekov effect): body-frame
                omega against an RK4 integration of Euler's equations written here (step dt/4),
                the flip times (sign changes of omega2) and the whole body-frame history.
  mpi           4 particles of different shapes, moving and spinning across the boundary between 2
                ranks, and 2 colliding across it under pair gran ... surface superquadric (the
                force on each uses its partner's ghost copy): the same dump (shape, mass, quaternion,
                omega, angmom, x) as on 1 rank.
  restart       run N + write_restart + read_restart + run N = run 2N (shape, orientation, angular
                momentum carried over), and write_data + read_data gives back shapes and densities.
  errors        bad input is refused with a message naming the keyword, value or style.
"""
import argparse
import math
import os
import subprocess
import sys
import tempfile

import numpy as np

from liggghts_log import MPI_ENV

BOX = (0.0, 0.01, 0.0, 0.01, 0.0, 0.01)   # m
COLUMNS = ("id x y z vx vy vz shapex shapey shapez blockiness1 blockiness2 quat1 quat2 quat3 quat4 "
           "omegax omegay omegaz angmomx angmomy angmomz mass radius").split()


def run(cmd, cwd, check=True):
    proc = subprocess.run(cmd, cwd=cwd, env=dict(os.environ, **MPI_ENV), capture_output=True,
                          text=True, timeout=300)
    if check and proc.returncode != 0:
        sys.exit("FAIL: %s exited %d\n%s\n%s" % (" ".join(cmd), proc.returncode, proc.stdout[-3000:],
                                                proc.stderr[-3000:]))
    return proc


def run_input(exe, args, tmp, script, name, np_=1, check=True):
    path = os.path.join(tmp, "in." + name)
    with open(path, "w") as f:
        f.write(script)
    log = os.path.join(tmp, "log." + name)
    cmd = ([args.mpirun, "-np", str(np_)] if np_ > 1 else []) + [exe, "-in", path, "-log", log,
                                                               "-screen", "none"]
    proc = run(cmd, tmp, check)
    text = open(log, errors="replace").read() if os.path.exists(log) else ""
    return proc, text + proc.stdout + proc.stderr


def header(style="superquadric", box=BOX, boundary="p p p", procs=None):
    lines = ["atom_style %s" % style, "atom_modify map array sort 0 0", "boundary %s" % boundary,
             "newton off", "units si", "communicate single vel yes"]
    if procs:
        lines.append("processors %s" % procs)
    lines += ["region box block %r %r %r %r %r %r units box" % tuple(box), "create_box 1 box",
              "neighbor 0.001 bin", "neigh_modify delay 0"]
    return lines


def dump_lines(every, name):
    fmt = " ".join(["%d"] + ["%.17g"] * (len(COLUMNS) - 1))
    return ["dump d all custom %d dump.%s %s" % (every, name, " ".join(COLUMNS)),
            "dump_modify d sort id format \"%s\"" % fmt]


def read_dump(path):
    """{step: {column: np.array over atoms sorted by id}}."""
    frames, lines, i = {}, open(path).read().splitlines(), 0
    while i < len(lines):
        if lines[i].startswith("ITEM: TIMESTEP"):
            step = int(lines[i + 1])
            n = int(lines[i + 3])
            cols = lines[i + 8].split()[2:]
            rows = np.array([[float(w) for w in l.split()] for l in lines[i + 9:i + 9 + n]])
            rows = rows[np.argsort(rows[:, 0])]
            frames[step] = {c: rows[:, k] for k, c in enumerate(cols)}
            i += 9 + n
        else:
            i += 1
    return frames


# --- independent references -----------------------------------------------------------------------

def beta(x, y):
    return math.gamma(x) * math.gamma(y) / math.gamma(x + y)


def sq_volume(a, b, c, n1, n2):
    """Jaklic et al. (2000) eq. 2.60 with eps1 = 2/n1 (z), eps2 = 2/n2 (x-y plane)."""
    e1, e2 = 2.0 / n1, 2.0 / n2
    return 2 * a * b * c * e1 * e2 * beta(e1 / 2 + 1, e1) * beta(e2 / 2, e2 / 2)


def sq_inertia(a, b, c, n1, n2, rho):
    """Principal moments (Jaklic et al. 2000, eq. 2.63)."""
    e1, e2 = 2.0 / n1, 2.0 / n2
    k = 0.5 * a * b * c * e1 * e2 * rho
    p = beta(1.5 * e2, 0.5 * e2) * beta(0.5 * e1, 2 * e1 + 1)
    q = 4 * beta(0.5 * e2, 0.5 * e2 + 1) * beta(1.5 * e1, e1 + 1)
    return np.array([k * (b * b * p + c * c * q), k * (a * a * p + c * c * q), k * (a * a + b * b) * p])


def rotation(q):
    """Body-to-space rotation of the unit quaternion (w, x, y, z)."""
    w, x, y, z = q
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def body_vectors(frame, name, atom=0):
    """Body-frame components of a dumped space-frame vector (name = omega or angmom)."""
    q = [frame["quat%d" % k][atom] for k in range(1, 5)]
    v = np.array([frame[name + c][atom] for c in "xyz"])
    return rotation(q).T @ v


def euler_rhs(w, inertia):
    i1, i2, i3 = inertia
    return np.array([(i2 - i3) / i1 * w[1] * w[2], (i3 - i1) / i2 * w[2] * w[0],
                     (i1 - i2) / i3 * w[0] * w[1]])


def rk4_euler(w0, inertia, dt, nsteps, every):
    """Torque-free Euler equations, classical RK4; returns omega_body every `every` steps."""
    w, out = np.array(w0, float), [np.array(w0, float)]
    for n in range(1, nsteps + 1):
        k1 = euler_rhs(w, inertia)
        k2 = euler_rhs(w + 0.5 * dt * k1, inertia)
        k3 = euler_rhs(w + 0.5 * dt * k2, inertia)
        k4 = euler_rhs(w + dt * k3, inertia)
        w = w + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        if n % every == 0:
            out.append(w.copy())
    return np.array(out)


def sign_changes(t, y):
    """Times where y changes sign (linear interpolation)."""
    out = []
    for k in range(len(y) - 1):
        if y[k] == 0 or y[k] * y[k + 1] < 0:
            out.append(t[k] + (t[k + 1] - t[k]) * y[k] / (y[k] - y[k + 1]))
    return out


# --- checks ------------------------------------------------------------------------------------------

def spin_script(name, shape, blockiness, rho, omega, dt, steps, every, scheme=None, quat=None,
                fix_extra=""):
    lines = header() + ["create_atoms 1 single 0.005 0.005 0.005 units box",
                        "set atom 1 shape %r %r %r blockiness %r %r density %r" % (
                            tuple(shape) + tuple(blockiness) + (rho,))]
    if quat:
        lines.append("set atom 1 quat %r %r %r %r" % tuple(quat))
    lines.append("set atom 1 omegax %r omegay %r omegaz %r" % tuple(omega))
    lines += ["timestep %r" % dt,
              "fix integr all nve/superquadric" + ("" if scheme is None else
                                                   " integration_scheme %s" % scheme) + fix_extra]
    lines += dump_lines(every, name) + ["run %d" % steps]
    return "\n".join(lines) + "\n"


def check_binding(args, tmp):
    script = spin_script("binding", (1e-3, 5e-4, 2.5e-4), (2, 2), 2500.0, (0, 0, 0), 1e-5, 0, 1)
    _, text = run_input(args.erodem, args, tmp, script, "binding")
    frame = read_dump(os.path.join(tmp, "dump.binding"))[0]
    if abs(frame["shapex"][0] - 1e-3) > 1e-18 or abs(frame["shapez"][0] - 2.5e-4) > 1e-18:
        sys.exit("FAIL binding: dumped shape %r, expected 1e-3 .. 2.5e-4" % frame["shapex"])
    proc, text = run_input(args.liggghts, args, tmp, script, "binding_stock", check=False)
    if proc.returncode == 0 or "Invalid atom style" not in text:
        sys.exit("FAIL binding: stock liggghts accepted atom_style superquadric (exit %d)"
                 % proc.returncode)
    sphere = "\n".join(header("sphere") + [
        "create_atoms 1 single 0.005 0.005 0.005 units box",
        "set atom 1 diameter 0.001 density 2500",
        "dump d all custom 1 dump.sphere id mass radius",
        "dump_modify d format \"%d %.17g %.17g\"", "run 0"]) + "\n"
    run_input(args.erodem, args, tmp, sphere, "sphere")
    f = read_dump(os.path.join(tmp, "dump.sphere"))[0]
    mass = 2500.0 * math.pi / 6 * 1e-9
    if abs(f["radius"][0] - 5e-4) > 1e-18 or abs(f["mass"][0] / mass - 1) > 1e-12:
        sys.exit("FAIL binding: atom_style sphere through erodem: radius %r mass %r (expected 5e-4, "
                 "%r)" % (f["radius"][0], f["mass"][0], mass))
    print("OK binding: erodem runs atom_style superquadric, liggghts rejects it, sphere forwarded")


def check_dump(args, tmp):
    rho = 2500.0
    bodies = [((1e-3, 6e-4, 3e-4), (2.0, 2.0)), ((5e-4, 5e-4, 5e-4), (4.0, 4.0)),
              ((8e-4, 4e-4, 6e-4), (5.0, 3.0))]
    omega = (30.0, -20.0, 50.0)
    lines = header()
    for k, (shape, block) in enumerate(bodies):
        lines += ["create_atoms 1 single %r 0.005 0.005 units box" % (0.002 + 0.003 * k),
                  "set atom %d shape %r %r %r blockiness %r %r density %r quat 1 2 2 40 "
                  "omegax %r omegay %r omegaz %r" % ((k + 1,) + shape + block + (rho,) + omega)]
    lines += ["timestep 1e-6", "fix integr all nve/superquadric"] + dump_lines(1, "dump") + ["run 0"]
    run_input(args.erodem, args, tmp, "\n".join(lines) + "\n", "dump")
    f = read_dump(os.path.join(tmp, "dump.dump"))[0]
    missing = [c for c in COLUMNS if c not in f]
    if missing:
        sys.exit("FAIL dump: columns %s missing" % missing)
    half = math.radians(20.0)
    q_ref = np.array([math.cos(half)] + [math.sin(half) * c / 3.0 for c in (1, 2, 2)])
    worst = {}
    for k, ((a, b, c), (n1, n2)) in enumerate(bodies):
        got = dict((col, f[col][k]) for col in f)
        rel = lambda x, ref: abs(x / ref - 1)
        worst["shape"] = max(worst.get("shape", 0), rel(got["shapex"], a), rel(got["shapey"], b),
                             rel(got["shapez"], c))
        worst["blockiness"] = max(worst.get("blockiness", 0), rel(got["blockiness1"], n1),
                                  rel(got["blockiness2"], n2))
        worst["mass"] = max(worst.get("mass", 0), rel(got["mass"], rho * sq_volume(a, b, c, n1, n2)))
        q = np.array([got["quat%d" % j] for j in range(1, 5)])
        worst["quat"] = max(worst.get("quat", 0), float(np.max(np.abs(q - q_ref))))
        w_body = body_vectors(f, "omega", k)
        l_body = body_vectors(f, "angmom", k)
        worst["inertia"] = max(worst.get("inertia", 0), float(np.max(np.abs(
            (l_body / w_body) / sq_inertia(a, b, c, n1, n2, rho) - 1))))
        if n1 == n2 == 2:
            r_ref = max(a, b, c)
        elif a == b == c and n1 == n2:
            r_ref = a * 3 ** (0.5 - 1.0 / n1)
        else:
            r_ref = None
        if r_ref is not None:
            # bounding_radius rounds up by 1e-9 relative so contact detection stays conservative.
            worst["radius"] = max(worst.get("radius", 0), rel(got["radius"], r_ref))
    limits = {"shape": 1e-15, "blockiness": 1e-15, "mass": 1e-12, "quat": 1e-15, "inertia": 1e-9,
              "radius": 2e-9}
    bad = {k: v for k, v in worst.items() if v > limits[k]}
    if bad:
        sys.exit("FAIL dump: deviations %s over limits %s" % (bad, limits))
    print("OK dump: columns present; worst relative deviations %s"
          % ", ".join("%s %.1e" % kv for kv in sorted(worst.items())))


def check_top(args, tmp):
    a, c, rho = 4e-4, 1e-3, 2500.0          # prolate spheroid, symmetry axis = body z
    w3, wt = 200.0, 20.0                      # rad/s about the axis and across it
    inertia = sq_inertia(a, a, c, 2, 2, rho)
    rate = (inertia[2] - inertia[0]) * w3 / inertia[0]   # body-frame precession, rad/s (< 0 here)
    dt, steps, every = 2e-6, 20000, 100       # |omega| dt = 4e-4; about 3.5 precession turns
    for scheme in ("split", 0, 1, 2):
        name = "top%s" % scheme
        run_input(args.erodem, args, tmp, spin_script(name, (a, a, c), (2, 2), rho, (wt, 0.0, w3),
                                                      dt, steps, every, scheme), name)
        frames = read_dump(os.path.join(tmp, "dump." + name))
        t = np.array(sorted(frames)) * dt
        wb = np.array([body_vectors(frames[s], "omega") for s in sorted(frames)])
        phase = np.unwrap(np.arctan2(wb[:, 1], wb[:, 0]))
        fitted = np.polyfit(t, phase, 1)[0]
        l_space = np.array([[frames[s]["angmom" + x][0] for x in "xyz"] for s in sorted(frames)])
        l_drift = np.max(np.abs(l_space - l_space[0])) / np.linalg.norm(l_space[0])
        w3_drift = np.max(np.abs(wb[:, 2] / w3 - 1))
        err = abs(fitted / rate - 1)
        # Schemes split, 0 and 1 keep |L| to round-off; the predictor-corrector 2 to ~1e-8 here.
        if err > 1e-6 or l_drift > (1e-7 if scheme == 2 else 1e-10) or w3_drift > 1e-8:
            sys.exit("FAIL top scheme %s: precession %.6f rad/s vs (I3-I1) w3/I1 = %.6f (rel %.1e), "
                     "L drift %.1e, omega3 drift %.1e" % (scheme, fitted, rate, err, l_drift,
                                                          w3_drift))
        print("OK top scheme %s: precession %.6f rad/s vs (I3-I1) w3/I1 = %.6f (rel %.1e); "
              "L drift %.1e, omega3 drift %.1e" % (scheme, fitted, rate, err, l_drift, w3_drift))


def check_flip(args, tmp):
    a, b, c, rho = 1e-3, 7e-4, 4e-4, 2500.0   # I1 < I2 < I3: body y is the intermediate axis
    w0 = np.array([0.1, 100.0, 0.1])          # rad/s, 1e-3 off the intermediate axis
    inertia = sq_inertia(a, b, c, 2, 2, rho)
    dt, steps, every = 1e-5, 80000, 40       # 0.8 s: two flips of body y
    run_input(args.erodem, args, tmp, spin_script("flip", (a, b, c), (2, 2), rho, tuple(w0), dt,
                                                  steps, every), "flip")
    frames = read_dump(os.path.join(tmp, "dump.flip"))
    t = np.array(sorted(frames)) * dt
    wb = np.array([body_vectors(frames[s], "omega") for s in sorted(frames)])
    ref = rk4_euler(w0, inertia, dt / 4, steps * 4, every * 4)   # RK4 error ~ (|w| dt/4)^4
    flips, flips_ref = sign_changes(t, wb[:, 1]), sign_changes(t, ref[:, 1])
    if len(flips_ref) < 2 or len(flips) != len(flips_ref):
        sys.exit("FAIL flip: omega2 changes sign at %s s, RK4 reference at %s s" % (flips, flips_ref))
    flip_err = max(abs(x - y) for x, y in zip(flips, flips_ref)) / flips_ref[0]
    # Whole history up to the second flip, relative to |omega|.
    upto = t <= flips_ref[1]
    hist_err = np.max(np.abs(wb[upto] - ref[upto])) / np.linalg.norm(w0)
    if flip_err > 1e-5 or hist_err > 1e-4:
        sys.exit("FAIL flip: flip times %s vs RK4 %s (rel %.1e), history deviation %.1e of |omega|"
                 % (flips, flips_ref, flip_err, hist_err))
    print("OK flip: omega2 flips at %s s, RK4 %s s (worst %.1e of the first); body omega within "
          "%.1e of |omega| to the second flip" % (["%.5f" % x for x in flips],
                                                 ["%.5f" % x for x in flips_ref], flip_err,
                                                 hist_err))


# Two more bodies on a head-on course across x = 0.005 (z = 8 mm, clear of the 4 others): with
# pair gran (surface superquadric: the true shapes) each rank's force uses the other rank's ghost
# copy of the partner (shape, orientation, mass), so a wrong border exchange changes the rebound.
COLLIDING = [(0.0040, 0.3, (5e-4, 3e-4, 3e-4), (2, 2), (0, 40, 0), "0 0 1 20"),
             (0.0060, -0.3, (3e-4, 3e-4, 3e-4), (4, 4), (0, 0, -30), "1 0 0 45")]
PAIR_GRAN = ["fix m1 all property/global youngsModulus peratomtype 5.e6",
             "fix m2 all property/global poissonsRatio peratomtype 0.45",
             "fix m3 all property/global coefficientRestitution peratomtypepair 1 0.8",
             "fix m4 all property/global coefficientFriction peratomtypepair 1 0.5",
             "pair_style gran model hertz tangential history surface superquadric",
             "pair_coeff * *"]


def moving_script(name, steps, procs=None, read_restart=None, write_restart=None, write_data=None,
                  collide=False):
    """4 particles of different shapes crossing x = 0.005 (the 2-rank boundary) while spinning;
    with collide, also the COLLIDING pair under pair gran."""
    if read_restart:
        lines = ["atom_modify map array sort 0 0", "read_restart %s" % read_restart,
                 "neighbor 0.001 bin", "neigh_modify delay 0", "communicate single vel yes"]
    else:
        lines = header(procs=procs)
        bodies = [(0.0040, 0.3, (6e-4, 3e-4, 2e-4), (2, 2), (50, 10, 80), "1 0 0 30"),
                  (0.0060, -0.3, (3e-4, 3e-4, 5e-4), (4, 3), (-40, 60, 5), "0 1 1 60"),
                  (0.0045, 0.2, (4e-4, 2e-4, 2e-4), (6, 2), (0, 0, 120), "1 1 1 90"),
                  (0.0055, -0.25, (2e-4, 5e-4, 3e-4), (2, 5), (90, -30, 20), "0 0 1 10")]
        for k, (x, vx, shape, block, w, quat) in enumerate(bodies):
            lines += ["create_atoms 1 single %r %r 0.005 units box" % (x, 0.002 + 0.002 * k),
                      "set atom %d shape %r %r %r blockiness %r %r density 2500 quat %s "
                      "omegax %r omegay %r omegaz %r vx %r vy 0.05" % (
                          (k + 1,) + shape + block + (quat,) + w + (vx,))]
        if collide:
            for k, (x, vx, shape, block, w, quat) in enumerate(COLLIDING):
                lines += ["create_atoms 1 single %r 0.005 0.008 units box" % x,
                          "set atom %d shape %r %r %r blockiness %r %r density 2500 quat %s "
                          "omegax %r omegay %r omegaz %r vx %r" % (
                              (k + 5,) + shape + block + (quat,) + w + (vx,))]
            lines += PAIR_GRAN
    lines += ["timestep 2e-6", "fix integr all nve/superquadric"] + dump_lines(250, name)
    lines.append("run %d" % steps)
    if write_restart:
        lines.append("write_restart %s" % write_restart)
    if write_data:
        lines.append("write_data %s" % write_data)
    return "\n".join(lines) + "\n"


def compare(f1, f2, columns=COLUMNS):
    worst = 0.0
    for col in columns:
        scale = max(np.max(np.abs(f1[col])), 1e-300)
        worst = max(worst, float(np.max(np.abs(f1[col] - f2[col]))) / scale)
    return worst


def check_mpi(args, tmp):
    steps = 5000   # 0.01 s: every particle crosses x = 0.005 (|vx| >= 0.2 m/s, start 0.5-1 mm away)
    run_input(args.erodem, args, tmp, moving_script("mpi1", steps, collide=True), "mpi1")
    _, text = run_input(args.erodem, args, tmp, moving_script("mpi2", steps, procs="2 1 1",
                                                              collide=True), "mpi2", np_=2)
    if "2 by 1 by 1 MPI processor grid" not in text:
        sys.exit("FAIL mpi: expected a 2 by 1 by 1 processor grid")
    d1, d2 = read_dump(os.path.join(tmp, "dump.mpi1")), read_dump(os.path.join(tmp, "dump.mpi2"))
    first, last = d1[0], d1[max(d1)]
    crossed = np.sign(first["x"][:4] - 0.005) != np.sign(last["x"][:4] - 0.005)
    if not crossed.all():
        sys.exit("FAIL mpi: not every particle crossed x = 0.005 (x %s -> %s)"
                 % (first["x"][:4], last["x"][:4]))
    if not (np.sign(first["vx"][4:]) != np.sign(last["vx"][4:])).all():
        sys.exit("FAIL mpi: the colliding pair did not rebound (vx %s -> %s)"
                 % (first["vx"][4:], last["vx"][4:]))
    if sorted(d1) != sorted(d2):
        sys.exit("FAIL mpi: dumped steps differ")
    # Newton off: on 2 ranks each rank evaluates the pair force itself (round-off only).
    worst = max(compare(d1[s], d2[s]) for s in d1)
    if worst > 1e-10:
        sys.exit("FAIL mpi: 2-rank dump differs from 1-rank by %.1e relative" % worst)
    print("OK mpi: 4 particles crossed the rank boundary, a pair collided across it (vx %s -> %s); "
          "1 and 2 ranks agree to %.1e (all %d columns, %d frames)"
          % (first["vx"][4:], last["vx"][4:], worst, len(COLUMNS), len(d1)))


def check_restart(args, tmp):
    n = 2500
    run_input(args.erodem, args, tmp, moving_script("whole", 2 * n), "whole")
    run_input(args.erodem, args, tmp, moving_script("first", n, write_restart="half.restart",
                                                    write_data="half.data"), "first")
    run_input(args.erodem, args, tmp, moving_script("second", n, read_restart="half.restart"),
              "second")
    whole = read_dump(os.path.join(tmp, "dump.whole"))
    second = read_dump(os.path.join(tmp, "dump.second"))
    worst = max(compare(whole[s], second[s]) for s in second)
    if sorted(second) != [s for s in sorted(whole) if s >= n] or worst > 1e-13:
        sys.exit("FAIL restart: continued run differs from the uninterrupted one by %.1e relative "
                 "(steps %s vs %s)" % (worst, sorted(second)[:3], sorted(whole)[:3]))
    # write_data / read_data: shapes, blockiness, densities (mass), positions come back.
    script = "\n".join(["atom_style superquadric", "atom_modify map array sort 0 0",
                        "units si", "read_data half.data", "neighbor 0.001 bin",
                        "timestep 2e-6"] + dump_lines(1, "data") + ["run 0"]) + "\n"
    run_input(args.erodem, args, tmp, script, "data")
    data = read_dump(os.path.join(tmp, "dump.data"))[0]
    cols = ["x", "y", "z", "shapex", "shapey", "shapez", "blockiness1", "blockiness2", "mass",
            "radius", "vx", "vy", "vz", "omegax", "omegay", "omegaz"]
    data_worst = compare(whole[n], data, cols)
    if data_worst > 1e-12:
        sys.exit("FAIL restart: write_data + read_data changed %s by %.1e" % (cols, data_worst))
    print("OK restart: read_restart + run %d = run %d to %.1e relative; write_data/read_data "
          "keeps shapes, masses, velocities to %.1e" % (n, 2 * n, worst, data_worst))


def check_errors(args, tmp):
    sq_atom = header() + ["create_atoms 1 single 0.005 0.005 0.005 units box"]
    sphere_atom = header("sphere") + ["create_atoms 1 single 0.005 0.005 0.005 units box"]
    fix = ["timestep 1e-6", "fix integr all nve/superquadric", "run 1"]
    good = "set atom 1 shape 1e-3 5e-4 5e-4 blockiness 2 2 density 2500"
    cases = [
        (sq_atom + ["set atom 1 shape 1e-3 5e-4 5e-4 blockiness 1.5 2"],
         ["blockiness '1.5' invalid", ">= 2"]),
        (sq_atom + ["set atom 1 shape 1e-3 -5e-4 5e-4"], ["shape '-5e-4' invalid", "> 0"]),
        (sq_atom + ["set atom 1 shape 1e-3 0 5e-4"], ["shape '0' invalid"]),
        (sq_atom + ["set atom 1 density 0"], ["density '0' invalid", "> 0"]),
        (sq_atom + ["set atom 1 shape 1e-3 5e-4"], ["'shape' needs 3 values"]),
        (sq_atom + ["set atom 1 diameter 1e-3"],
         ["keyword 'diameter' is not available with atom_style superquadric"]),
        (sq_atom + ["set atom 1 quat 0 0 0 30"], ["quat", "axis", "zero"]),
        (sphere_atom + ["set atom 1 shape 1e-3 5e-4 5e-4"],
         ["keyword 'shape' needs atom_style superquadric", "atom_style sphere"]),
        (sphere_atom + ["set atom 1 blockiness 3 3"],
         ["keyword 'blockiness' needs atom_style superquadric", "atom_style sphere"]),
        (sphere_atom + ["set atom 1 quat 0 0 1 30"], ["keyword 'quat' needs atom_style superquadric"]),
        (sphere_atom + ["set atom 1 diameter 1e-3 density 2500"] + fix,
         ["fix nve/superquadric: needs atom_style superquadric", "atom_style sphere"]),
        (sq_atom + [good, "timestep 1e-6", "fix integr all nve/superquadric integration_scheme 4"],
         ["integration_scheme '4' invalid", "valid: 0"]),
        (sq_atom + [good, "timestep 1e-6", "fix integr all nve/superquadric scheme 1"],
         ["unknown keyword 'scheme'", "valid: integration_scheme"]),
        (sq_atom + [good, "fix gas all cfd/frozen file field.h5"],
         ["fix cfd/frozen: drag difelice is a sphere law; atom_style superquadric needs drag "
          "holzer_sommerfeld"]),
    ]
    for k, (lines, expected) in enumerate(cases):
        proc, text = run_input(args.erodem, args, tmp, "\n".join(lines) + "\n", "error%d" % k,
                               check=False)
        errors = [l for l in text.splitlines() if "ERROR" in l]
        if proc.returncode == 0 or not errors or not all(e in errors[0] for e in expected):
            sys.exit("FAIL errors: %r: exit %d, error line %r, expected %r"
                     % (lines[-1], proc.returncode, errors[:1], expected))
        print("OK error: %s" % errors[0].strip())


CHECKS = {"binding": check_binding, "dump": check_dump, "top": check_top, "flip": check_flip,
          "mpi": check_mpi, "restart": check_restart, "errors": check_errors}


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("check", choices=sorted(CHECKS))
    p.add_argument("--erodem", required=True)
    p.add_argument("--liggghts", default="/usr/bin/liggghts")
    p.add_argument("--mpirun", default="mpirun")
    args = p.parse_args()
    args.erodem = os.path.abspath(args.erodem)
    with tempfile.TemporaryDirectory() as tmp:
        CHECKS[args.check](args, tmp)


if __name__ == "__main__":
    main()
