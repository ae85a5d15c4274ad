#!/usr/bin/python3
"""Whole-run checks of `fix cfd/frozen` with single particles in synthetic linear gas fields.

Each check writes a field with make_box_field (U = U0 + G y e_x, exactly interpolated), a small
LIGGGHTS input, runs erodem and compares the particle's motion with a solution computed here, from
the correlations written out again in this file (not by calling erodem's physics library):

  relax_stokes      sphere at rest in uniform gas, Re < 1: v(t) = U (1 - exp(-t/tau)),
                    tau = rho_p d^2 / (18 mu) (Stokes 1851); also the total drag output equals
                    3 pi mu d (U - v), and the per-atom output (dump custom f_ID[..]) the total.
  relax_schiller    same at Re ~ 70 with drag schiller_naumann: RK4 solution of
                    dv/dt = 3/4 rho_f/rho_p C_D(Re)/d |U - v| (U - v),
                    C_D = 24/Re (1 + 0.15 Re^0.687) (Schiller & Naumann 1933).
  settling          still gas, fix gravity, default keywords: terminal velocity = root (bisection)
                    of (rho_p - rho_f) g pi d^3/6 = pi/8 rho_f C_D(Re) d^2 v^2 with Di Felice's C_D
                    (24/Re for Re <= 1, (0.63 + 4.8/sqrt Re)^2 above; Dallavalle 1948).
  outside           particle outside the gas mesh: sees still gas (documented wall state), so its
                    velocity decays as v0 exp(-t/tau); the fix counts it (f_ID[7], f_ID[8]).
  shear_lift        step-0 lift on a particle at rest in simple shear: Saffman-Mei formula
                    (Saffman 1965, Mei 1992) written out here, pointing towards the faster gas.
  magnus            step-0 lift on a spinning particle moving through still gas: Oesterle & Bui
                    Dinh (1998) written out here, along omega x v.
  spin_decay        spinning particle in still gas, Re_r < 32: omega0 exp(-60 mu t / (rho_p d^2))
                    (Rubinow & Keller 1961 torque -pi mu d^3 omega, sphere inertia m d^2/10).
  mpi               a particle dragged across the boundary between 2 ranks follows the same
                    trajectory as on 1 rank (to 1e-10 relative).
  restart           run N + write_restart + read_restart + run N = run N + run N (1e-12), with
                    the outside-mesh counter carried over.
  every_relax       `every 10` (forces evaluated every 10th step, held in between) at Re ~ 70:
                    still within 0.5 % of the RK4 solution of the continuous drag ODE (the hold
                    lags the force by ~4.5 dt = 0.24 % of tau here, 200x the U-bend's N dt/tau);
                    the per-atom drag is constant within each 10-step window and changes at its
                    start (the hold is real).
  every_mpi         `every 7`: the mpi check (held forces migrate with the particle).
  every_restart     `every 7`: the restart check with N = 500 (not a multiple of 7).
  errors            bad input: each error message names the keyword/value/file and what is allowed.
  corrupt_file      a truncated field.h5: the full output of erodem is LIGGGHTS' start-up lines
                    and ONE error line naming the style and the file, nothing on stderr, exit 1,
                    also when rand() is forced to 1 (LD_PRELOAD rand_returns_one.c), which makes
                    the stock liggghts print its "tip of the day" line of freed memory after
                    every error (shown here on a stock error; erodem suppresses it,
                    liggghts_plugins/error_without_tips.cpp).
(The keyword table of docs/fix_cfd_frozen.md vs the code's: style_keywords_doc.py.)

Tolerances: 0.5 % of the velocity scale (issue 3); measured deviations are printed.
"""
import argparse
import math
import os
import subprocess
import sys
import tempfile

from liggghts_log import MPI_ENV, thermo

TOL = 0.005  # 0.5 %
NEIGHBOR_SKIN = 2e-3  # m

# Air at 20 C (the field file carries rho and nu; mu = rho nu).
RHO_F = 1.2        # kg/m3
NU_F = 1.5e-5      # m2/s
MU_F = RHO_F * NU_F  # Pa s


def run(cmd, cwd, check=True):
    proc = subprocess.run(cmd, cwd=cwd, env=dict(os.environ, **MPI_ENV), capture_output=True,
                          text=True, timeout=300)
    if check and proc.returncode != 0:
        sys.exit("FAIL: %s exited %d\n%s\n%s" % (" ".join(cmd), proc.returncode, proc.stdout[-3000:],
                                                proc.stderr[-3000:]))
    return proc


def thermo_table(log_path):
    """{column name: [values]} of the (single) thermo table of a LIGGGHTS log."""
    header, rows = thermo(log_path)
    return {name: [r[i] for r in rows] for i, name in enumerate(header)}


def read_dump(path):
    """[(step, [values of the single atom])] of a LIGGGHTS dump custom file."""
    out, lines = [], open(path).read().splitlines()
    for i, line in enumerate(lines):
        if line.startswith("ITEM: TIMESTEP"):
            step = float(lines[i + 1])
        elif line.startswith("ITEM: ATOMS"):
            out.append((step, [float(w) for w in lines[i + 1].split()]))
    return out


def make_field(args, tmp, name, box, cells=(3, 3, 3), u=(0, 0, 0), shear=0.0, extra=()):
    path = os.path.join(tmp, name)
    cmd = [args.make_field, path, "--box"] + [repr(b) for b in box] + ["--cells"] + \
          [str(c) for c in cells] + ["--U"] + [repr(x) for x in u] + \
          ["--shear", repr(shear), "--rho", repr(RHO_F), "--nu", repr(NU_F)] + list(extra)
    run(cmd, tmp)
    return path


def input_script(box, boundary, atom_xyz, d, rho_p, dt, steps, every, fix_line, vel=(0, 0, 0),
                 gravity=None, thermo="step time v_x v_vx v_vy v_vz f_cfd[1] f_cfd[7] f_cfd[8]",
                 omega=None, extra=(), read_restart=None, write_restart=None, runs=1):
    """A one-particle LIGGGHTS input; with read_restart the particle comes from that file."""
    if read_restart:
        lines = ["atom_modify map array", "read_restart %s" % read_restart, "newton off"]
    else:
        lines = [
            "atom_style granular", "atom_modify map array", "boundary %s" % boundary,
            "newton off", "units si",
            "region box block %r %r %r %r %r %r units box" % tuple(box), "create_box 1 box",
        ]
    lines += [
        "communicate single vel yes",
        # A large skin: one particle, and few bins make neighbour builds cheap.
        "neighbor %r bin" % NEIGHBOR_SKIN, "neigh_modify delay 0",
        "fix m1 all property/global youngsModulus peratomtype 5.e6",
        "fix m2 all property/global poissonsRatio peratomtype 0.45",
        "fix m3 all property/global coefficientRestitution peratomtypepair 1 0.8",
        "fix m4 all property/global coefficientFriction peratomtypepair 1 0.5",
        "pair_style gran model hertz tangential history", "pair_coeff * *",
        "timestep %r" % dt,
    ]
    if not read_restart:
        lines += [
            "create_atoms 1 single %r %r %r units box" % tuple(atom_xyz),
            "set group all density %r diameter %r" % (rho_p, d),
            "velocity all set %r %r %r units box" % tuple(vel),
        ]
        if omega is not None:
            lines.append("set atom 1 omegax %r omegay %r omegaz %r" % tuple(omega))
    if gravity is not None:
        lines.append("fix gravi all gravity %r vector 0 0 -1" % gravity)
    lines += [
        fix_line,
        "fix integr all nve/sphere",
        "variable x equal x[1]", "variable vx equal vx[1]", "variable vy equal vy[1]",
        "variable vz equal vz[1]", "variable wz equal omegaz[1]",
        "thermo_style custom %s" % thermo,
        "thermo_modify format float %22.15e norm no",
        "thermo %d" % every,
    ] + list(extra) + ["run %d" % steps] * runs
    if write_restart:
        lines.append("write_restart %s" % write_restart)
    return "\n".join(lines) + "\n"


def run_erodem(args, tmp, script, name, np=1, check=True):
    path = os.path.join(tmp, "in." + name)
    with open(path, "w") as f:
        f.write(script)
    log = os.path.join(tmp, "log." + name)
    cmd = ([args.mpirun, "-np", str(np)] if np > 1 else []) + \
          [args.erodem, "-in", path, "-log", log, "-screen", "none"]
    proc = run(cmd, tmp, check)
    return proc, log


def stokes_tau(rho_p, d):
    return rho_p * d * d / (18.0 * MU_F)


# --- checks ----------------------------------------------------------------------------------------

def check_relax_stokes(args, tmp):
    d, rho_p, U = 100e-6, 2500.0, 0.1   # Re at full slip = 0.8 < 1: Stokes drag throughout
    box = (0, 0.01, 0, 0.01, 0, 0.01)
    field = make_field(args, tmp, "uniform.h5", (-0.001, -0.001, -0.001, 0.011, 0.011, 0.011),
                       u=(U, 0, 0))
    script = input_script(box, "p p p", (0.005, 0.005, 0.005), d, rho_p, 1e-4, 3000, 100,
                          "fix cfd all cfd/frozen file %s buoyancy no" % field,
                          thermo="step time v_vx f_cfd[1] f_cfd[4] f_cfd[7]",
                          extra=["dump d all custom 500 %s/dump.cfd id vx f_cfd[1] f_cfd[4] "
                                 "f_cfd[13]" % tmp,
                                 'dump_modify d format "%d %.15e %.15e %.15e %.15e"'])
    _, log = run_erodem(args, tmp, script, "relax_stokes")
    t = thermo_table(log)
    # Per-atom output (dump custom f_ID[1], [4], [13]) of the single particle = the global sums.
    dumped = read_dump(os.path.join(tmp, "dump.cfd"))
    by_step = dict(zip(t["Step"], t["cfd[1]"]))
    if len(dumped) != 7 or any(abs(row[2] - by_step[step]) > 1e-12 * abs(by_step[step]) or
                               row[3] != 0 or row[4] != 0 for step, row in dumped):
        sys.exit("FAIL relax_stokes: per-atom drag/lift/outside %s vs thermo drag %s"
                 % (dumped, by_step))
    tau = stokes_tau(rho_p, d)
    worst_v = max(abs(v - U * (1 - math.exp(-s / tau))) / U for s, v in zip(t["Time"], t["vx"]))
    # Drag output vs Stokes drag at the printed velocity (the fix saw the half-step velocity, so
    # this comparison carries an O(dt/tau) = 0.13 % offset; well inside 0.5 %).
    f_scale = 3 * math.pi * MU_F * d * U
    worst_f = max(abs(f - 3 * math.pi * MU_F * d * (U - v)) / f_scale
                  for f, v in zip(t["cfd[1]"], t["vx"]))
    if worst_v > TOL or worst_f > TOL or max(t["cfd[7]"]) != 0 or max(map(abs, t["cfd[4]"])) != 0:
        sys.exit("FAIL relax_stokes: velocity off by %.3e U, drag off by %.3e, outside %s, lift %s"
                 % (worst_v, worst_f, max(t["cfd[7]"]), max(map(abs, t["cfd[4]"]))))
    print("OK relax_stokes: v(t) within %.2e U of U(1-exp(-t/tau)), tau = %.5f s; drag within %.2e"
          % (worst_v, tau, worst_f))


def schiller_naumann_cd(re):
    return 24.0 / re * (1 + 0.15 * re ** 0.687) if re < 1000 else 0.44


def check_relax_schiller(args, tmp, hold=1):
    d, rho_p, U = 100e-6, 2500.0, 10.0   # Re at full slip = 80
    box = (0, 0.01, 0, 0.01, 0, 0.01)
    field = make_field(args, tmp, "uniform.h5", (-0.001, -0.001, -0.001, 0.011, 0.011, 0.011),
                       u=(U, 0, 0))
    dt, steps, every = 1e-5, 8000, 200
    extra = []
    if hold > 1:  # per-atom drag every step, to see the hold windows
        extra = ["dump d all custom 1 %s/dump.hold id f_cfd[1]" % tmp,
                 'dump_modify d format "%d %.17e"']
    script = input_script(box, "p p p", (0.005, 0.005, 0.005), d, rho_p, dt, steps, every,
                          "fix cfd all cfd/frozen file %s drag schiller_naumann buoyancy no "
                          "every %d" % (field, hold), thermo="step time v_vx", extra=extra)
    _, log = run_erodem(args, tmp, script, "relax_schiller_every%d" % hold)
    t = thermo_table(log)

    def accel(v):
        slip = U - v
        if slip == 0:
            return 0.0
        re = RHO_F * d * abs(slip) / MU_F
        return 0.75 * RHO_F / rho_p * schiller_naumann_cd(re) / d * abs(slip) * slip

    sub = 2  # RK4 steps per time step (RK4 error ~ (dt/tau)^4: negligible)
    h, v, ref = dt / sub, 0.0, {}
    for n in range(steps * sub + 1):
        if n % (every * sub) == 0:
            ref[n // sub] = v
        k1 = accel(v)
        k2 = accel(v + 0.5 * h * k1)
        k3 = accel(v + 0.5 * h * k2)
        k4 = accel(v + h * k3)
        v += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    if hold > 1:
        # steps 0..hold-1 hold the setup's evaluation, hold..2 hold-1 that of step hold, ...
        drag = [row[1] for _, row in read_dump(os.path.join(tmp, "dump.hold"))[:3 * hold]]
        windows = [drag[k * hold:(k + 1) * hold] for k in range(3)]
        if len(drag) < 3 * hold or any(len(set(w)) != 1 for w in windows) or \
                len({w[0] for w in windows}) != 3:
            sys.exit("FAIL every_relax: per-atom drag not held constant within each %d-step "
                     "window / not re-evaluated at its start: %s" % (hold, drag))
    worst = max(abs(vx - ref[int(step)]) / U for step, vx in zip(t["Step"], t["vx"]))
    name = "relax_schiller" if hold == 1 else "every_relax (every %d)" % hold
    if worst > TOL or t["vx"][-1] < 0.8 * U:
        sys.exit("FAIL %s: off the RK4 solution by %.3e U (final v %.4f of %.1f m/s)"
                 % (name, worst, t["vx"][-1], U))
    print("OK %s: within %.2e U of the RK4 solution (v: 0 -> %.4f m/s)"
          % (name, worst, t["vx"][-1]))


def difelice_cd(re):
    return 24.0 / re if re <= 1 else (0.63 + 4.8 / math.sqrt(re)) ** 2


def check_settling(args, tmp):
    d, rho_p, g = 150e-6, 2650.0, 9.81
    box = (0, 0.01, 0, 0.01, 0, 0.01)
    field = make_field(args, tmp, "still.h5", (-0.001, -0.001, -0.001, 0.011, 0.011, 0.011))
    script = input_script(box, "p p p", (0.005, 0.005, 0.005), d, rho_p, 1e-4, 15000, 500,
                          "fix cfd all cfd/frozen file %s" % field, gravity=g,
                          thermo="step time v_vx v_vz f_cfd[1] f_cfd[3] f_cfd[7]")
    _, log = run_erodem(args, tmp, script, "settling")
    t = thermo_table(log)

    def imbalance(v):  # net downward force at settling speed v
        re = RHO_F * d * v / MU_F
        weight = (rho_p - RHO_F) * g * math.pi * d ** 3 / 6
        return weight - math.pi / 8 * RHO_F * difelice_cd(re) * d * d * v * v

    lo, hi = 1e-6, 100.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if imbalance(mid) > 0 else (lo, mid)
    v_t = 0.5 * (lo + hi)
    measured = -t["vz"][-1]
    err = abs(measured - v_t) / v_t
    steady = abs(t["vz"][-1] - t["vz"][-2]) / v_t
    if err > TOL or steady > 1e-4 or abs(t["vx"][-1]) > 1e-9 * v_t:
        sys.exit("FAIL settling: %.6f m/s vs drag balance %.6f m/s (%.3e), steady %.1e, vx %.1e"
                 % (measured, v_t, err, steady, t["vx"][-1]))
    print("OK settling: terminal %.6f m/s, drag-balance root %.6f m/s (Re %.2f): %.2e relative"
          % (measured, v_t, RHO_F * d * v_t / MU_F, err))


def check_outside(args, tmp):
    d, rho_p, v0 = 100e-6, 2500.0, 0.05
    box = (0, 0.01, 0, 0.01, 0, 0.01)
    # Gas (moving fast, 5 m/s along x) only in x > 6 mm; the particle stays at x = 2 mm.
    field = make_field(args, tmp, "half.h5", (0.006, -0.001, -0.001, 0.011, 0.011, 0.011),
                       u=(5.0, 0, 0))
    steps, dt = 2000, 1e-4
    script = input_script(box, "f p f", (0.002, 0.005, 0.005), d, rho_p, dt, steps, 100,
                          "fix cfd all cfd/frozen file %s buoyancy no" % field, vel=(0, v0, 0),
                          thermo="step time v_x v_vx v_vy f_cfd[7] f_cfd[8]")
    _, log = run_erodem(args, tmp, script, "outside")
    t = thermo_table(log)
    tau = stokes_tau(rho_p, d)
    worst = max(abs(v - v0 * math.exp(-s / tau)) / v0 for s, v in zip(t["Time"], t["vy"]))
    if worst > TOL or max(map(abs, t["vx"])) > 0 or set(t["cfd[7]"]) != {1.0} \
            or t["cfd[8]"][-1] != steps:
        sys.exit("FAIL outside: vy off exp decay by %.3e v0, vx %s, outside %s, particle-steps %s"
                 % (worst, max(map(abs, t["vx"])), set(t["cfd[7]"]), t["cfd[8]"][-1]))
    print("OK outside: still-gas decay within %.2e v0, counted outside every step (%d particle-steps)"
          % (worst, t["cfd[8]"][-1]))


def check_mpi(args, tmp, hold=1):
    d, rho_p, U = 100e-6, 2500.0, 0.2
    box = (0, 0.02, 0, 0.01, 0, 0.01)   # longest in x: 2 ranks split at x = 0.01
    field = make_field(args, tmp, "uniform.h5", (-0.001, -0.001, -0.001, 0.021, 0.011, 0.011),
                       cells=(6, 3, 3), u=(U, 0, 0.02), shear=5.0)
    script = input_script(box, "p p p", (0.004, 0.005, 0.005), d, rho_p, 1e-4, 1500, 100,
                          "fix cfd all cfd/frozen file %s buoyancy no every %d" % (field, hold),
                          thermo="step time v_x v_vx v_vy v_vz f_cfd[1] f_cfd[4] f_cfd[5]")
    _, log1 = run_erodem(args, tmp, script, "mpi1")
    _, log2 = run_erodem(args, tmp, script, "mpi2", np=2)
    name = "mpi" if hold == 1 else "every_mpi (every %d)" % hold
    if "2 by 1 by 1 MPI processor grid" not in open(log2).read():
        sys.exit("FAIL mpi: expected a 2 by 1 by 1 processor grid")
    t1, t2 = thermo_table(log1), thermo_table(log2)
    xs = t1["x"]
    if not (min(xs) < 0.01 < max(xs)):
        sys.exit("FAIL mpi: the particle did not cross x = 0.01 m (x from %.4f to %.4f)"
                 % (min(xs), max(xs)))
    worst = 0.0
    for key in t1:
        for a, b in zip(t1[key], t2[key]):
            worst = max(worst, abs(a - b) / max(abs(a), 1e-300))
    if worst > 1e-10 or len(t1["Step"]) != len(t2["Step"]):
        sys.exit("FAIL mpi: 2-rank trajectory differs by %.3e relative" % worst)
    print("OK %s: crossing x = 0.01 m (x %.4f -> %.4f), 1 and 2 ranks agree to %.1e"
          % (name, xs[0], xs[-1], worst))


def check_errors(args, tmp):
    box = (0, 0.01, 0, 0.01, 0, 0.01)
    good = make_field(args, tmp, "good.h5", (-0.001, -0.001, -0.001, 0.011, 0.011, 0.011))
    novort = make_field(args, tmp, "novort.h5", (-0.001, -0.001, -0.001, 0.011, 0.011, 0.011),
                        extra=["--no-vorticity"])
    missing = os.path.join(tmp, "no_such_field.h5")
    cases = [
        ("file %s dragg difelice" % good, ["unknown keyword 'dragg'", "valid: file, drag"]),
        ("file %s drag difelic" % good,
         ["drag 'difelic' unknown; valid: difelice, schiller_naumann, holzer_sommerfeld, off"]),
        ("file %s lift" % good, ["keyword 'lift' needs a value; valid: saffman_mei, off"]),
        ("file %s mu -1.8e-5" % good, ["mu '-1.8e-5' invalid; must be a number > 0 [Pa s]"]),
        ("file %s drag off drag difelice" % good, ["keyword 'drag' given twice"]),
        ("file %s every 0" % good, ["every '0' invalid; must be an integer >= 1"]),
        ("file %s every 2.5" % good, ["every '2.5' invalid; must be an integer >= 1"]),
        ("drag off", ["keyword 'file' is required"]),
        ("file %s" % missing, [missing]),
        ("file %s" % novort, ["lift saffman_mei needs the gas vorticity", novort]),
        ("file %s buoyancy yes lift off magnus off torque off" % good,
         ["buoyancy yes takes g from exactly one fix gravity (0 defined)"]),
    ]
    for i, (keywords, expected) in enumerate(cases):
        script = input_script(box, "p p p", (0.005, 0.005, 0.005), 1e-4, 2500.0, 1e-4, 10, 10,
                              "fix cfd all cfd/frozen " + keywords)
        proc, log = run_erodem(args, tmp, script, "error%d" % i, check=False)
        text = open(log, errors="replace").read() if os.path.exists(log) else ""
        errors = [l for l in (text + proc.stdout + proc.stderr).splitlines() if "ERROR" in l]
        if proc.returncode == 0 or not errors or not all(e in errors[0] for e in expected):
            sys.exit("FAIL errors: 'fix cfd all cfd/frozen %s': exit %d, error line %r, expected %r"
                     % (keywords, proc.returncode, errors[:1], expected))
        print("OK error: %s" % errors[0].strip())


def saffman_mei_lift(slip, vort, d):
    """Saffman (1965) lift with Mei's (1992) correction, written out (docs/model.md eqs. 15-19)."""
    u, w = norm(slip), norm(vort)
    re = RHO_F * d * u / MU_F
    beta = d * w / (2 * u)
    c = ((1 - 0.3314 * math.sqrt(beta)) * math.exp(-re / 10) + 0.3314 * math.sqrt(beta)
         if re <= 40 else 0.0524 * math.sqrt(beta * re))
    k = 1.615 * d * d * math.sqrt(RHO_F * MU_F / w) * c
    return [k * x for x in cross(slip, vort)]


def oesterle_dinh_lift(slip, rot, d):
    """Magnus lift of Oesterle & Bui Dinh (1998), written out (docs/model.md eqs. 20-23)."""
    re_p = RHO_F * d * norm(slip) / MU_F
    re_r = RHO_F * d * d * norm(rot) / MU_F
    c_im = 0.45 + (re_r / re_p - 0.45) * math.exp(-0.05684 * re_r ** 0.4 * re_p ** 0.3)
    k = math.pi / 8 * RHO_F * d ** 3 * (re_p / re_r) * c_im
    return [k * x for x in cross(rot, slip)]


def norm(a):
    return math.sqrt(sum(x * x for x in a))


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def step0_forces(args, tmp, name, field, fix_keywords, vel=(0, 0, 0), omega=None, d=100e-6):
    """The fix's total force components [drag xyz, lift xyz] on one particle at step 0."""
    box = (0, 0.01, 0, 0.01, 0, 0.01)
    script = input_script(box, "p p p", (0.005, 0.005, 0.005), d, 2500.0, 1e-6, 0, 1,
                          "fix cfd all cfd/frozen file %s %s" % (field, fix_keywords), vel=vel,
                          omega=omega,
                          thermo="step f_cfd[1] f_cfd[2] f_cfd[3] f_cfd[4] f_cfd[5] f_cfd[6]")
    _, log = run_erodem(args, tmp, script, name)
    t = thermo_table(log)
    return [t["cfd[%d]" % i][0] for i in range(1, 7)]


def check_shear_lift(args, tmp):
    # Simple shear U = G y e_x, G = 200 1/s: U = 1 m/s at the particle (y = 5 mm), at rest.
    # A particle lagging the gas in shear is lifted towards the faster gas: +y.
    d, G = 100e-6, 200.0
    field = make_field(args, tmp, "shear.h5", (-0.001, -0.001, -0.001, 0.011, 0.011, 0.011),
                       shear=G)
    f = step0_forces(args, tmp, "shear_lift", field, "magnus off buoyancy no", d=d)
    expected = saffman_mei_lift([G * 0.005, 0, 0], [0, 0, -G], d)
    err = norm([a - b for a, b in zip(f[3:], expected)]) / norm(expected)
    if f[4] <= 0 or err > TOL:
        sys.exit("FAIL shear_lift: lift %s N, expected %s N (Saffman-Mei): %.3e" % (f[3:], expected, err))
    print("OK shear_lift: Saffman-Mei lift %.4e N along +y (towards faster gas), %.2e from the formula"
          % (f[4], err))


def check_magnus(args, tmp):
    # Still gas; the particle moves along +x at 1 m/s spinning about +z at 1000 rad/s: the Magnus
    # force points along omega x v = +y.
    d = 100e-6
    field = make_field(args, tmp, "still.h5", (-0.001, -0.001, -0.001, 0.011, 0.011, 0.011))
    f = step0_forces(args, tmp, "magnus", field, "buoyancy no", vel=(1.0, 0, 0),
                     omega=(0, 0, 1000.0), d=d)
    expected = oesterle_dinh_lift([-1.0, 0, 0], [0, 0, -1000.0], d)
    err = norm([a - b for a, b in zip(f[3:], expected)]) / norm(expected)
    if f[4] <= 0 or err > TOL:
        sys.exit("FAIL magnus: lift %s N, expected %s N (Oesterle-Dinh): %.3e" % (f[3:], expected, err))
    print("OK magnus: Magnus lift %.4e N along +y = omega x v, %.2e from the formula" % (f[4], err))


def check_spin_decay(args, tmp):
    # Spinning sphere at rest in still gas, Re_r = rho d^2 omega / mu <= 6.7 (Rubinow & Keller 1961:
    # T = -pi mu d^3 omega), solid-sphere inertia m d^2/10: omega(t) = omega0 exp(-60 mu t/(rho_p d^2)).
    d, rho_p, w0 = 100e-6, 2500.0, 1.0e4
    box = (0, 0.01, 0, 0.01, 0, 0.01)
    field = make_field(args, tmp, "still.h5", (-0.001, -0.001, -0.001, 0.011, 0.011, 0.011))
    script = input_script(box, "p p p", (0.005, 0.005, 0.005), d, rho_p, 1e-4, 500, 50,
                          "fix cfd all cfd/frozen file %s buoyancy no" % field, omega=(0, 0, w0),
                          thermo="step time v_wz v_vx v_vy")
    _, log = run_erodem(args, tmp, script, "spin_decay")
    t = thermo_table(log)
    rate = 60 * MU_F / (rho_p * d * d)
    worst = max(abs(w - w0 * math.exp(-rate * s)) / w0 for s, w in zip(t["Time"], t["wz"]))
    if worst > TOL or t["wz"][-1] > 0.5 * w0 or max(map(abs, t["vx"] + t["vy"])) != 0:
        sys.exit("FAIL spin_decay: omega off exp(-%.2f t) by %.3e omega0 (final %.1f rad/s)"
                 % (rate, worst, t["wz"][-1]))
    print("OK spin_decay: omega(t) within %.2e omega0 of exp(-t 60 mu/(rho_p d^2)), rate %.2f 1/s"
          % (worst, rate))


def check_restart(args, tmp, hold=1):
    # `run N` + write_restart + (new process) read_restart + `run N` equals `run N` + `run N` in one
    # process: the particle starts outside the gas mesh (counted), enters it and is carried by
    # uniform flow + shear with spin. (Both differ from one `run 2N` by ~1e-7: every run's setup
    # evaluates the velocity-dependent forces at the full-step velocity, a LIGGGHTS property.)
    d, rho_p = 100e-6, 2500.0
    box = (0, 0.02, 0, 0.01, 0, 0.01)
    field = make_field(args, tmp, "part.h5", (0.006, -0.001, -0.001, 0.021, 0.011, 0.011),
                       cells=(5, 3, 3), u=(0.05, 0, 0), shear=20.0)
    n = 500
    fix = "fix cfd all cfd/frozen file %s buoyancy no every %d" % (field, hold)
    common = dict(box=box, boundary="f p p", atom_xyz=(0.004, 0.005, 0.005), d=d, rho_p=rho_p,
                  dt=1e-4, every=n, fix_line=fix, vel=(0.1, 0, 0), steps=n,
                  thermo="step v_x v_vx v_vy v_wz f_cfd[4] f_cfd[5] f_cfd[7] f_cfd[8]")
    _, log_full = run_erodem(args, tmp, input_script(runs=2, **common), "restart_full")
    restart = os.path.join(tmp, "half.restart")
    run_erodem(args, tmp, input_script(write_restart=restart, **common), "restart_a")
    _, log_b = run_erodem(args, tmp, input_script(read_restart=restart, **common), "restart_b")
    full, second = thermo_table(log_full), thermo_table(log_b)
    a = [full[k][-1] for k in full]
    b = [second[k][-1] for k in second]
    worst = max(abs(x - y) / max(abs(x), 1e-300) for x, y in zip(a, b))
    if full["Step"][-1] != 2 * n or full["cfd[8]"][-1] <= 0 or full["x"][-1] < 0.006 \
            or worst > 1e-12:
        sys.exit("FAIL restart: run N + run N %s vs N + restart + N %s (worst %.3e)" % (a, b, worst))
    print(("OK restart" if hold == 1 else "OK every_restart (every %d)" % hold) +
          ": N + restart + N = N + N steps (%.1e relative); %d particle-steps outside "
          "before entering the gas" % (worst, full["cfd[8]"][-1]))


def check_corrupt_file(args, tmp):
    """The full output of a run whose field file is truncated: one error line, nothing after it."""
    good = make_field(args, tmp, "whole.h5", (-0.001, -0.001, -0.001, 0.011, 0.011, 0.011))
    data = open(good, "rb").read()
    truncated = os.path.join(tmp, "truncated.h5")
    # Past the superblock (the file is recognised as HDF5) but cut: H5Fopen fails.
    with open(truncated, "wb") as f:
        f.write(data[:len(data) * 3 // 4])
    script = ("atom_style granular\natom_modify map array\nboundary p p p\nnewton off\n"
              "units si\nregion box block 0 0.01 0 0.01 0 0.01 units box\ncreate_box 1 box\n"
              "fix cfd all cfd/frozen file truncated.h5\n")
    with open(os.path.join(tmp, "in.corrupt"), "w") as f:
        f.write(script)
    expected_error = ("ERROR: fix cfd/frozen: truncated.h5: cannot open HDF5 file (truncated or "
                      "corrupt?)")
    forced = dict(os.environ, **MPI_ENV, LD_PRELOAD=args.rand_shim)

    def output(cmd, env):
        proc = subprocess.run(cmd, cwd=tmp, env=env, capture_output=True, timeout=120)
        return proc.returncode, proc.stdout.decode("utf-8", "replace"), \
            proc.stderr.decode("utf-8", "replace")

    # The shim works: stock liggghts on a stock error prints the extra line with it.
    stock_in = os.path.join(tmp, "in.stock_error")
    with open(stock_in, "w") as f:
        f.write("units si\nfix 1 all no_such_style\n")
    rc, out, err = output([args.liggghts, "-in", stock_in, "-log", "none"], forced)
    lines = out.splitlines()
    at = [i for i, l in enumerate(lines) if l.startswith("ERROR")]
    if rc == 0 or len(at) != 1 or at[0] + 1 >= len(lines):
        sys.exit("FAIL corrupt_file: with rand() = 1 stock liggghts should print a line after its "
                 "ERROR line (the shim does not reach LIGGGHTS' tip of the day); got %r" % out)
    print("OK: stock liggghts with rand() = 1 prints after its error line: %r"
          % lines[at[0] + 1][:40])

    for label, env in (("normal", dict(os.environ, **MPI_ENV)), ("rand() = 1", forced)):
        for attempt in range(3):
            rc, out, err = output([args.erodem, "-in", "in.corrupt", "-log", "none"], env)
            lines = out.splitlines()
            errors = [l for l in lines if "ERROR" in l]
            ok = (rc == 1 and err == "" and len(errors) == 1 and lines[-1] == errors[0]
                  and errors[0].startswith(expected_error) and lines[0].startswith("LIGGGHTS (")
                  and len(lines) == 4)
            if not ok:
                sys.exit("FAIL corrupt_file (%s): exit %d, stdout %r, stderr %r; expected the "
                         "start-up lines and one last line %r..." % (label, rc, out, err,
                                                                     expected_error))
        print("OK corrupt_file (%s, 3 runs): exit 1, stderr empty, stdout ends with the one "
              "error line: %s" % (label, errors[0]))


CHECKS = {"relax_stokes": check_relax_stokes, "relax_schiller": check_relax_schiller,
          "every_relax": lambda a, t: check_relax_schiller(a, t, hold=10),
          "every_mpi": lambda a, t: check_mpi(a, t, hold=7),
          "every_restart": lambda a, t: check_restart(a, t, hold=7),
          "settling": check_settling, "outside": check_outside, "mpi": check_mpi,
          "errors": check_errors, "shear_lift": check_shear_lift, "magnus": check_magnus,
          "spin_decay": check_spin_decay, "restart": check_restart,
          "corrupt_file": check_corrupt_file}


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("check", choices=sorted(CHECKS))
    p.add_argument("--erodem", required=True)
    p.add_argument("--make-field", required=True, dest="make_field")
    p.add_argument("--mpirun", default="mpirun")
    p.add_argument("--liggghts", default="/usr/bin/liggghts")
    p.add_argument("--rand-shim", dest="rand_shim", help="rand_returns_one.so (corrupt_file)")
    args = p.parse_args()
    args.erodem = os.path.abspath(args.erodem)
    args.make_field = os.path.abspath(args.make_field)
    with tempfile.TemporaryDirectory() as tmp:
        CHECKS[args.check](args, tmp)


if __name__ == "__main__":
    main()
