#!/usr/bin/python3
"""fix insert/sample (docs/fix_insert_sample.md): spheres fed through a face with states drawn from
a sample file. Free flight (no force, no contact), so every particle keeps the state it was given.

Checks (one per ctest):
  distribution  the inserted states against the sample: each inserted particle is one sample row
                mapped into the face's frame (here axis +y, e1 +z, e2 = +x: a frame unlike the
                sample's), to 1e-9; their distribution per column equals the sample's (two-sample
                Kolmogorov-Smirnov test, scipy.stats.ks_2samp, p > 1e-3 for every column)
  massrate      the mass fed by time t against M t (each step's count within one particle mass,
                since the schedule feeds particle k at (mass before k + m_k/2) / M), and the
                particle count against M t / m for one diameter
  mpi           2 ranks (the box cut across the face and along the flow) = 1 rank: the same ids
                with the same states, to 1e-12
  restart       write_restart half-way, read_restart, the rest: the same particles and states as
                the straight run (counts from the file, no particle twice)
  errors        missing file, wrong columns, a sphere outside the face, e1 not normal to axis,
                ua <= 0: each one error line naming it
"""
import argparse
import math
import os
import random
import subprocess
import sys
import tempfile

from liggghts_log import MPI_ENV, thermo

COLUMNS = "x1,x2,ua,u1,u2,wa,w1,w2,diameter"
RHO = 2650.0
R_FACE = 0.01
DT = 1e-5
CENTRE = (0.02, 0.0, 0.03)    # face centre; axis +y into the box, e1 +z, e2 = y x z = +x
AXIS, E1, E2 = (0, 1, 0), (0, 0, 1), (1, 0, 0)
BOX = (-0.03, 0.07, -0.001, 0.35, -0.01, 0.07)   # xlo xhi ylo yhi zlo zhi


def run(cmd, cwd, check=True):
    proc = subprocess.run(cmd, cwd=cwd, env=dict(os.environ, **MPI_ENV), capture_output=True,
                          text=True, timeout=300)
    if check and proc.returncode != 0:
        sys.exit("FAIL: %s exited %d\n%s\n%s" % (" ".join(cmd), proc.returncode, proc.stdout[-3000:],
                                                proc.stderr[-3000:]))
    return proc


def make_sample(path, n=400, seed=5, diameters=(150e-6,)):
    """n rows: positions uniform over the disc, velocities and spins from distinct distributions
    (so that a swapped column would fail the KS test)."""
    rng = random.Random(seed)
    rows = []
    while len(rows) < n:
        d = rng.choice(diameters)
        x1, x2 = rng.uniform(-1, 1) * R_FACE, rng.uniform(-1, 1) * R_FACE
        if math.hypot(x1, x2) + d / 2 > R_FACE:
            continue
        rows.append((x1, x2, rng.gauss(20.0, 3.0), rng.uniform(-2, 2), rng.gauss(0.5, 1.0),
                     rng.gauss(0, 300), rng.uniform(0, 900), rng.expovariate(1 / 200.0), d))
    with open(path, "w") as f:
        f.write("# test sample\n" + COLUMNS + "\n")
        for r in rows:
            f.write(",".join(repr(x) for x in r) + "\n")
    return rows


def script(sample, steps, massrate, extra="", restart_at=None, read=None, every=1, procs=None,
           dump=False, thermo_every=100):
    v = lambda t: " ".join(repr(float(x)) for x in t)
    L = []
    if read:
        L += ["atom_modify map array sort 0 0", "read_restart " + read]
    else:
        L += ["atom_style granular", "atom_modify map array sort 0 0", "boundary f f f",
              "newton off", "communicate single vel yes", "units si"]
        if procs:
            L.append("processors " + procs)
        L += ["region box block %s units box" % v(BOX), "create_box 1 box"]
    L += ["neighbor 0.001 bin", "neigh_modify delay 0",
          "fix m1 all property/global kn peratomtypepair 1 1000",
          "fix m2 all property/global kt peratomtypepair 1 300",
          "fix m3 all property/global gamman peratomtypepair 1 0",
          "fix m4 all property/global gammat peratomtypepair 1 0",
          "fix m5 all property/global coefficientFriction peratomtypepair 1 0.3",
          "pair_style none", "timestep %r" % DT,
          "fix ins all insert/sample file %s massrate %r seed 7 centre %s axis %s e1 %s radius %r "
          "density %r every %d%s" % (sample, massrate, v(CENTRE), v(AXIS), v(E1), R_FACE, RHO,
                                     every, extra),
          "fix integr all nve/sphere",
          "variable n equal f_ins[1]", "variable m equal f_ins[2]",
          "thermo_style custom step atoms v_n v_m", "thermo %d" % thermo_every,
          "thermo_modify norm no lost ignore"]
    fmt = " ".join(["%d"] + ["%.17g"] * 10)
    if dump:   # on the insertion steps, full precision: a particle's first row is its inserted state
        L += ["dump d all custom %d dump.txt id x y z vx vy vz omegax omegay omegaz radius mass"
              % every,
              'dump_modify d sort id format "%s"' % " ".join(["%d"] + ["%.17g"] * 11)]
    if restart_at:
        L += ["run %d" % restart_at, "write_restart half.restart"]
    else:
        L += ["run %d" % steps, "write_dump all custom final.txt id x y z vx vy vz omegax omegay "
              'omegaz radius modify sort id format "%s"' % fmt]
    return "\n".join(L) + "\n"


def run_erodem(args, tmp, text, name, np=1, check=True):
    d = os.path.join(tmp, name)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, "in.test"), "w") as f:
        f.write(text)
    cmd = ([args.mpirun, "-np", str(np)] if np > 1 else []) + \
          [args.erodem, "-in", "in.test", "-log", "log.test", "-screen", "none"]
    proc = run(cmd, d, check)
    return proc, d


def first_states(path):
    """{id: (step, row)} of each particle's first appearance in a dump (its inserted state)."""
    first, step, lines = {}, None, open(path).read().splitlines()
    i = 0
    while i < len(lines):
        if lines[i].startswith("ITEM: TIMESTEP"):
            step = int(lines[i + 1])
        elif lines[i].startswith("ITEM: NUMBER OF ATOMS"):
            n = int(lines[i + 1])
        elif lines[i].startswith("ITEM: ATOMS"):
            for row in lines[i + 1:i + 1 + n]:
                w = [float(x) for x in row.split()]
                first.setdefault(int(w[0]), (step, w[1:]))
            i += n
        i += 1
    return first


def final_states(path):
    lines = open(path).read().splitlines()
    start = next(i for i, l in enumerate(lines) if l.startswith("ITEM: ATOMS")) + 1
    return {int(float(l.split()[0])): [float(x) for x in l.split()[1:]] for l in lines[start:]}


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def in_sample_frame(row):
    """(x1, x2, ua, u1, u2, wa, w1, w2, d) of a dumped row (x y z vx vy vz wx wy wz r m), the
    position taken back to the face along the velocity (free flight since the crossing)."""
    x = [row[i] - CENTRE[i] for i in range(3)]
    u, w = row[3:6], row[6:9]
    lag = dot(x, AXIS) / dot(u, AXIS)
    x0 = [x[i] - u[i] * lag for i in range(3)]
    return (dot(x0, E1), dot(x0, E2), dot(u, AXIS), dot(u, E1), dot(u, E2),
            dot(w, AXIS), dot(w, E1), dot(w, E2), 2 * row[9]), lag


def check_distribution(args, tmp):
    from scipy.stats import ks_2samp
    sample = make_sample(os.path.join(tmp, "sample.csv"))
    m = RHO * math.pi / 6 * 150e-6 ** 3
    steps = 600
    rate = 1000 * m / (steps * DT)   # 1000 particles over the run
    _, d = run_erodem(args, tmp, script(os.path.join(tmp, "sample.csv"), steps, rate, every=3, dump=True),
                      "dist")
    got = [in_sample_frame(row) for _, row in first_states(os.path.join(d, "dump.txt")).values()]
    if not 950 <= len(got) <= 1001:
        sys.exit("FAIL distribution: %d particles inserted, expected ~1000" % len(got))
    worst = 0.0
    for g, lag in got:
        if not -1e-12 <= lag <= 3 * DT * (1 + 1e-9):
            sys.exit("FAIL distribution: a particle %g s past the face (every 3: <= 3 dt)" % lag)
        err = min(max(abs(a - b) / (1 + abs(b)) for a, b in zip(g, r)) for r in sample)
        worst = max(worst, err)
    if worst > 1e-9:
        sys.exit("FAIL distribution: an inserted state is no sample row (relative error %g)" % worst)
    for j, name in enumerate(COLUMNS.split(",")[:8]):
        p = ks_2samp([g[j] for g, _ in got], [r[j] for r in sample]).pvalue
        print("KS %-3s p = %.3f" % (name, p))
        if p < 1e-3:
            sys.exit("FAIL distribution: column %s of the inserted states differs from the sample "
                     "(KS p = %g)" % (name, p))
    print("OK distribution: %d particles, each a sample row (max rel. error %.1e)" % (len(got), worst))


def check_massrate(args, tmp):
    make_sample(os.path.join(tmp, "sample.csv"), diameters=(100e-6, 150e-6, 200e-6))
    rate = 3e-5   # kg/s
    steps = 1000
    _, d = run_erodem(args, tmp, script(os.path.join(tmp, "sample.csv"), steps, rate, thermo_every=1),
                      "rate")
    header, rows = thermo(os.path.join(d, "log.test"))
    col = {h: i for i, h in enumerate(header)}
    m_max = RHO * math.pi / 6 * 200e-6 ** 3
    worst = 0.0
    for r in rows:
        t = r[col["Step"]] * DT
        err = abs(r[col["m"]] - rate * t)
        worst = max(worst, err)
        if err > m_max:
            sys.exit("FAIL massrate: %g kg fed by t = %g s, expected %g (one particle: %g kg)"
                     % (r[col["m"]], t, rate * t, m_max))
        if int(r[col["Atoms"]]) != int(r[col["n"]]):
            sys.exit("FAIL massrate: %d atoms but %d counted inserted" % (r[col["Atoms"]], r[col["n"]]))
    print("OK massrate: fed mass within %.2g kg (%.2f particle masses) of M t over %d steps, "
          "%d particles" % (worst, worst / m_max, steps, rows[-1][col["n"]]))
    # one diameter: the count is M t / m within one
    make_sample(os.path.join(tmp, "one.csv"))
    m = RHO * math.pi / 6 * 150e-6 ** 3
    _, d = run_erodem(args, tmp, script(os.path.join(tmp, "one.csv"), 500, rate), "count")
    header, rows = thermo(os.path.join(d, "log.test"))
    n = rows[-1][header.index("n")]
    expect = rate * 500 * DT / m
    if abs(n - expect) > 1.0:
        sys.exit("FAIL massrate: %d particles in %g s, expected %.2f" % (n, 500 * DT, expect))
    print("OK count: %d particles, M t / m = %.2f" % (n, expect))


def compare(a, b, what, tol=1e-12):
    if sorted(a) != sorted(b):
        sys.exit("FAIL %s: ids differ (%d vs %d particles)" % (what, len(a), len(b)))
    worst = max(abs(x - y) / (1 + abs(y)) for k in a for x, y in zip(a[k], b[k]))
    if worst > tol:
        sys.exit("FAIL %s: states differ by %g" % (what, worst))
    return worst


def check_mpi(args, tmp):
    sample = os.path.join(tmp, "sample.csv")
    make_sample(sample)
    m = RHO * math.pi / 6 * 150e-6 ** 3
    rate = 300 * m / (300 * DT)
    _, d1 = run_erodem(args, tmp, script(sample, 300, rate, every=2), "np1")
    _, d2 = run_erodem(args, tmp, script(sample, 300, rate, every=2, procs="2 1 1"), "np2x", np=2)
    _, d3 = run_erodem(args, tmp, script(sample, 300, rate, every=2, procs="1 2 1"), "np2y", np=2)
    a = final_states(os.path.join(d1, "final.txt"))
    w2 = compare(final_states(os.path.join(d2, "final.txt")), a, "mpi (2 ranks across the face)")
    w3 = compare(final_states(os.path.join(d3, "final.txt")), a, "mpi (2 ranks along the flow)")
    print("OK mpi: %d particles, 2 ranks = 1 rank (max rel. difference %.1e, %.1e)"
          % (len(a), w2, w3))


def check_restart(args, tmp):
    sample = os.path.join(tmp, "sample.csv")
    make_sample(sample, diameters=(100e-6, 150e-6))
    rate = 1e-4
    _, ds = run_erodem(args, tmp, script(sample, 600, rate, every=4), "straight")
    _, dh = run_erodem(args, tmp, script(sample, 600, rate, every=4, restart_at=302), "half")
    rest = script(sample, 600 - 302, rate, every=4, read=os.path.join(dh, "half.restart"))
    _, dr = run_erodem(args, tmp, rest, "rest")
    a = final_states(os.path.join(ds, "final.txt"))
    w = compare(final_states(os.path.join(dr, "final.txt")), a, "restart")
    print("OK restart: %d particles after write_restart/read_restart = straight run (%.1e)"
          % (len(a), w))


def check_errors(args, tmp):
    good = os.path.join(tmp, "sample.csv")
    make_sample(good)
    bad_cols = os.path.join(tmp, "cols.csv")
    with open(bad_cols, "w") as f:
        f.write("x1,x2,ua,u1,u2,diameter\n0,0,1,0,0,1e-4\n")
    outside = os.path.join(tmp, "outside.csv")
    with open(outside, "w") as f:
        f.write(COLUMNS + "\n0,0,1,0,0,0,0,0,1e-4\n0.00996,0,1,0,0,0,0,0,1e-4\n")
    backward = os.path.join(tmp, "backward.csv")
    with open(backward, "w") as f:
        f.write(COLUMNS + "\n0,0,-1,0,0,0,0,0,1e-4\n")
    missing = os.path.join(tmp, "no_such_sample.csv")
    base = script(good, 10, 1e-5)
    ins = next(l for l in base.splitlines() if l.startswith("fix ins"))
    cases = [
        (ins.replace(good, missing), ["file '%s' cannot be opened" % missing]),
        (ins.replace(good, bad_cols), ["columns 'x1,x2,ua,u1,u2,diameter'", "expected exactly '%s'" % COLUMNS]),
        (ins.replace(good, outside), ["line 3", "outside the face (radius 0.010000 m)"]),
        (ins.replace(good, backward), ["line 2", "ua > 0"]),
        (ins.replace("e1 0.0 0.0 1.0", "e1 0.0 1.0 1.0"), ["e1 must be normal to axis"]),
        (ins.replace(" seed 7", ""), ["keyword 'seed' is required"]),
        (ins.replace("massrate", "massrat"), ["unknown keyword 'massrat'"]),
    ]
    for i, (line, expected) in enumerate(cases):
        proc, d = run_erodem(args, tmp, base.replace(ins, line), "error%d" % i, check=False)
        log = os.path.join(d, "log.test")
        text = open(log, errors="replace").read() if os.path.exists(log) else ""
        errors = [l for l in (text + proc.stdout + proc.stderr).splitlines() if "ERROR" in l]
        if proc.returncode == 0 or not errors or not all(e in errors[0] for e in expected) \
                or "insert/sample" not in errors[0]:
            sys.exit("FAIL errors: %r: exit %d, error line %r, expected %r"
                     % (line, proc.returncode, errors[:1], expected))
        print("OK error: %s" % errors[0].strip())


CHECKS = {"distribution": check_distribution, "massrate": check_massrate, "mpi": check_mpi,
          "restart": check_restart, "errors": check_errors}


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("check", choices=sorted(CHECKS))
    p.add_argument("--erodem", required=True)
    p.add_argument("--mpirun", default="mpirun")
    args = p.parse_args()
    args.erodem = os.path.abspath(args.erodem)
    with tempfile.TemporaryDirectory() as tmp:
        CHECKS[args.check](args, tmp)


if __name__ == "__main__":
    main()
