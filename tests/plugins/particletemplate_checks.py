#!/usr/bin/python3
"""Whole-run checks of fix particletemplate/superquadric (with fix particledistribution/discrete,
fix insert/pack and fix insert/stream) and compute erotate/superquadric.

Each check writes a small LIGGGHTS input, runs erodem, reads `dump custom` output or the log and
compares it with values computed here, independently of erodem's geometry library:

  properties   three templates in one distribution (an ellipsoid, a cube-like and an asymmetric
               blocky body) inserted by insert/pack with `omega constant`: per particle the shape
               and blockiness as given, mass = density x volume (ellipsoid: 4/3 pi a b c; blocky:
               the beta-function volume of Jaklic, Leonardis & Solina 2000, eq. 2.60), principal
               inertia read back as L_body / omega_body (ellipsoid: m (b^2 + c^2) / 5 ...; blocky:
               Jaklic eq. 2.63), the bounding radius (ellipsoid: largest half-axis; cube-like
               a 3^(1/2 - 1/n); asymmetric: the farthest surface point found here by a grid
               search over directions), a unit quaternion, and every template inserted.
  orientation  `orientation random`: 3000 bodies; for a uniform (Haar) distribution on SO(3) the
               space-z component of each body axis is uniform on [-1, 1] and the rotation angle
               has the CDF (t - sin t)/pi (Miles, Biometrika 52, 636, 1965). Kolmogorov-Smirnov
               tests at a false-alarm rate of 1e-3 each (4 tests: at most 4e-3 together; the
               seeds are fixed, so the outcome is reproducible). `orientation constant` gives the
               quaternion given, `orientation template` the body frame = space frame.
  massflow     insert/stream of an ellipsoid at `massrate R`: the inserted mass (f_ins[2]) equals
               the sum of the dumped masses, and R times the time covered by the insertions
               within the rounding of the batches (a template that reported the bounding sphere's
               mass would be 5.6 times off).
  mpi          insert/pack on 2 ranks: particles land on both, every one with its template's
               shape, mass and inertia; then they drift across the rank boundary and keep them.
  restart      insert/stream run N + write_restart + read_restart + run N = run 2N (the inserted
               bodies' shapes, orientations, angular momenta, positions; insertion continues).
  erotate      compute erotate/superquadric against the hand value 1/2 sum_k I_k w_k^2 (body
               frame) of two spinning ellipsoids (one in a group of its own), on 1 and 2 ranks.
  errors       bad input is refused with a message naming the keyword, value or style.
  coarse_graining  `coarsegraining 2` first, the same templates (the originals' half-axes):
               every body inserted is a parcel with half-axes 2 a, 2 b, 2 c and the template's
               blockiness, mass 8 x the original's, inertia 32 x and bounding radius 2 x (the
               references above at the doubled half-axes; mass ratio 8 by dimensional analysis),
               and the log names the parcel's scaling.
"""
import argparse
import math
import os
import sys
import tempfile

import numpy as np

from superquadric_checks import body_vectors, rotation, run, sq_inertia, sq_volume

COLUMNS = ("id type x y z vx vy vz shapex shapey shapez blockiness1 blockiness2 quat1 quat2 quat3 "
           "quat4 omegax omegay omegaz angmomx angmomy angmomz mass radius").split()
DENSITY = 2500.0
# (template id, half-axes [m], blockiness): ellipsoid, cube-like (closed-form bounding radius),
# asymmetric blocky body
TEMPLATES = [("pts1", (3e-4, 2e-4, 1e-4), (2.0, 2.0)),
             ("pts2", (2e-4, 2e-4, 2e-4), (4.0, 4.0)),
             ("pts3", (3e-4, 2e-4, 1.5e-4), (3.0, 5.0))]
SEEDS = (15485863, 15485867, 32452843, 32452867, 49979687, 49979693)


def run_input(exe, args, tmp, script, name, np_=1, check=True):
    """Runs the script; returns (process, log + output). The screen stays on: LIGGGHTS 3.8's
    insert/pack (Region::reset_random) writes to it unchecked and crashes under `-screen none`."""
    path = os.path.join(tmp, "in." + name)
    with open(path, "w") as f:
        f.write(script)
    log = os.path.join(tmp, "log." + name)
    cmd = ([args.mpirun, "-np", str(np_)] if np_ > 1 else []) + [exe, "-in", path, "-log", log]
    proc = run(cmd, tmp, check)
    text = open(log, errors="replace").read() if os.path.exists(log) else ""
    return proc, text + proc.stdout + proc.stderr


def read_dump(path):
    """{step: {column: np.array over atoms sorted by id}}; frames may be empty (before insertion)."""
    frames, lines, i = {}, open(path).read().splitlines(), 0
    while i < len(lines):
        if lines[i].startswith("ITEM: TIMESTEP"):
            step, n = int(lines[i + 1]), int(lines[i + 3])
            cols = lines[i + 8].split()[2:]
            rows = np.array([[float(w) for w in l.split()] for l in lines[i + 9:i + 9 + n]])
            rows = rows.reshape(n, len(cols))
            rows = rows[np.argsort(rows[:, 0])]
            frames[step] = {c: rows[:, k] for k, c in enumerate(cols)}
            i += 9 + n
        else:
            i += 1
    return frames


def header(box=(0.0, 0.01, 0.0, 0.01, 0.0, 0.01), procs=None, style="superquadric"):
    lines = ["atom_style %s" % style, "atom_modify map array sort 0 0", "boundary f f f",
             "newton off", "units si", "communicate single vel yes"]
    if procs:
        lines.append("processors %s" % procs)
    lines += ["region box block %r %r %r %r %r %r units box" % tuple(box), "create_box 1 box",
              "neighbor 0.0005 bin", "neigh_modify delay 0"]
    return lines


def template_line(name, shape, block, seed, density=DENSITY):
    return ("fix %s all particletemplate/superquadric %d atom_type 1 density constant %r "
            "shape constant %r %r %r blockiness constant %r %r volume_limit 1e-15"
            % ((name, seed, density) + tuple(shape) + tuple(block)))


def dump_lines(every, name):
    fmt = " ".join(["%d", "%d"] + ["%.17g"] * (len(COLUMNS) - 2))
    return ["dump d all custom %d dump.%s %s" % (every, name, " ".join(COLUMNS)),
            "dump_modify d sort id format \"%s\"" % fmt]


def pack_script(name, templates, n, orientation="random", omega=(40.0, -70.0, 110.0),
                vel=(0.0, 0.0, 0.0), procs=None, steps=0, region=(0.0005, 0.0095)):
    lines = header(procs=procs)
    for k, (tid, shape, block) in enumerate(templates):
        lines.append(template_line(tid, shape, block, SEEDS[k]))
    weights = " ".join("%s %r" % (t[0], 1.0 / len(templates)) for t in templates)
    lines += ["fix pdd all particledistribution/discrete %d %d %s" % (SEEDS[4], len(templates),
                                                                      weights),
              "region ins block %r %r %r %r %r %r units box" % (region * 3),
              # LIGGGHTS wants the general keywords first, then those of insert/pack
              "fix ins all insert/pack seed %d distributiontemplate pdd insert_every once "
              "overlapcheck yes all_in yes vel constant %r %r %r omega constant %r %r %r "
              "orientation %s region ins particles_in_region %d" % (
                  (SEEDS[5],) + tuple(vel) + tuple(omega) + (orientation, n)),
              "fix integr all nve/superquadric", "timestep 1e-6"]
    # dump.NAME: the particles as inserted (step 1); dump.NAME_end: after `steps` more steps
    lines += ["run 1"] + dump_lines(1, name) + ["run 0", "undump d"]
    if steps:
        lines += dump_lines(steps, name + "_end") + ["run %d" % steps]
    return "\n".join(lines) + "\n"


# --- independent references -----------------------------------------------------------------------

def bounding_radius_search(a, b, c, n1, n2):
    """The farthest surface point: r(u) = (F(u) + 1)^(-1/n1) over unit directions u in the first
    octant (the body is symmetric), on a grid refined three times around its best point."""
    def radius(theta, phi):
        u = (np.sin(theta) * np.cos(phi), np.sin(theta) * np.sin(phi), np.cos(theta))
        f1 = (np.abs(u[0] / a) ** n2 + np.abs(u[1] / b) ** n2) ** (n1 / n2) + np.abs(u[2] / c) ** n1
        return f1 ** (-1.0 / n1)
    lo_t, hi_t, lo_p, hi_p = 0.0, math.pi / 2, 0.0, math.pi / 2
    best = 0.0
    for _ in range(4):
        t, p = np.meshgrid(np.linspace(lo_t, hi_t, 401), np.linspace(lo_p, hi_p, 401))
        r = radius(t, p)
        k = np.unravel_index(np.argmax(r), r.shape)
        best = max(best, float(r[k]))
        dt, dp = (hi_t - lo_t) / 40, (hi_p - lo_p) / 40
        lo_t, hi_t = max(0.0, t[k] - dt), min(math.pi / 2, t[k] + dt)
        lo_p, hi_p = max(0.0, p[k] - dp), min(math.pi / 2, p[k] + dp)
    return best


def reference_radius(a, b, c, n1, n2):
    if n1 == n2 == 2:
        return max(a, b, c)
    if a == b == c and n1 == n2:
        return a * 3 ** (0.5 - 1.0 / n1)
    return bounding_radius_search(a, b, c, n1, n2)


def reference_inertia(a, b, c, n1, n2, rho):
    if n1 == n2 == 2:   # ellipsoid, closed form
        m = rho * 4.0 / 3.0 * math.pi * a * b * c
        return np.array([m * (b * b + c * c), m * (a * a + c * c), m * (a * a + b * b)]) / 5.0
    return sq_inertia(a, b, c, n1, n2, rho)


def reference_volume(a, b, c, n1, n2):
    if n1 == n2 == 2:
        return 4.0 / 3.0 * math.pi * a * b * c
    return sq_volume(a, b, c, n1, n2)


def ks_pvalue(samples, cdf):
    """Kolmogorov-Smirnov: statistic D and the asymptotic p-value
    P(D sqrt(n) > x) = 2 sum_k (-1)^(k-1) exp(-2 k^2 x^2) (with Stephens' small-n correction)."""
    x = np.sort(np.asarray(samples))
    n = len(x)
    f = cdf(x)
    d = max(float(np.max(np.arange(1, n + 1) / n - f)), float(np.max(f - np.arange(n) / n)))
    lam = (math.sqrt(n) + 0.12 + 0.11 / math.sqrt(n)) * d
    p = 2.0 * sum((-1) ** (k - 1) * math.exp(-2.0 * k * k * lam * lam) for k in range(1, 101))
    return d, min(1.0, max(0.0, p))


def which_template(frame, i, templates):
    for k, (_, shape, block) in enumerate(templates):
        if (abs(frame["shapex"][i] - shape[0]) < 1e-15 and abs(frame["shapey"][i] - shape[1]) < 1e-15
                and abs(frame["shapez"][i] - shape[2]) < 1e-15
                and frame["blockiness1"][i] == block[0] and frame["blockiness2"][i] == block[1]):
            return k
    return -1


def property_deviations(frame, templates, rho=DENSITY):
    """Worst relative deviation per property over all atoms of the frame, and the template
    counts. Fails on an atom whose shape is no template's."""
    refs = []
    for _, (a, b, c), (n1, n2) in templates:
        refs.append({"mass": rho * reference_volume(a, b, c, n1, n2),
                     "inertia": reference_inertia(a, b, c, n1, n2, rho),
                     "radius": reference_radius(a, b, c, n1, n2)})
    worst = {"mass": 0.0, "inertia": 0.0, "radius": 0.0, "quat_norm": 0.0}
    counts = [0] * len(templates)
    for i in range(len(frame["id"])):
        k = which_template(frame, i, templates)
        if k < 0:
            sys.exit("FAIL: atom %d has shape %r, no template's" % (frame["id"][i], [
                frame[c][i] for c in ("shapex", "shapey", "shapez", "blockiness1", "blockiness2")]))
        counts[k] += 1
        ref = refs[k]
        worst["mass"] = max(worst["mass"], abs(frame["mass"][i] / ref["mass"] - 1))
        worst["radius"] = max(worst["radius"], abs(frame["radius"][i] / ref["radius"] - 1))
        q = np.array([frame["quat%d" % j][i] for j in range(1, 5)])
        worst["quat_norm"] = max(worst["quat_norm"], abs(float(np.linalg.norm(q)) - 1))
        w_body = body_vectors(frame, "omega", i)
        l_body = body_vectors(frame, "angmom", i)
        # components of omega near zero in the body frame carry no information on that moment
        usable = np.abs(w_body) > 1e-3 * np.linalg.norm(w_body)
        if usable.any():
            ratio = (l_body[usable] / w_body[usable]) / ref["inertia"][usable]
            worst["inertia"] = max(worst["inertia"], float(np.max(np.abs(ratio - 1))))
    return worst, counts


# --- checks ------------------------------------------------------------------------------------------

LIMITS = {"mass": 1e-12, "inertia": 1e-8, "radius": 2e-6, "quat_norm": 1e-14}


def check_properties(args, tmp):
    n = 120
    run_input(args.erodem, args, tmp, pack_script("properties", TEMPLATES, n), "properties")
    frame = read_dump(os.path.join(tmp, "dump.properties"))
    frame = frame[max(frame)]
    worst, counts = property_deviations(frame, TEMPLATES)
    if len(frame["id"]) != n or min(counts) == 0:
        sys.exit("FAIL properties: %d atoms inserted (%s per template), expected %d, all templates"
                 % (len(frame["id"]), counts, n))
    bad = {k: v for k, v in worst.items() if v > LIMITS[k]}
    if bad:
        sys.exit("FAIL properties: deviations %s over limits %s" % (bad, LIMITS))
    print("OK properties: %d atoms (%s per template); worst relative deviations %s"
          % (n, counts, ", ".join("%s %.1e" % kv for kv in sorted(worst.items()))))


KS_ALPHA = 1e-3


def check_orientation(args, tmp):
    small = [("pts1", (4e-5, 2.5e-5, 1.5e-5), (2.0, 2.0))]
    n = 3000
    run_input(args.erodem, args, tmp, pack_script("orient", small, n, region=(0.0, 0.01)), "orient")
    frames = read_dump(os.path.join(tmp, "dump.orient"))
    f = frames[max(frames)]
    if len(f["id"]) != n:
        sys.exit("FAIL orientation: %d atoms inserted, expected %d" % (len(f["id"]), n))
    quats = np.column_stack([f["quat%d" % j] for j in range(1, 5)])
    mats = np.array([rotation(q) for q in quats])
    tests = {}
    for axis, name in enumerate("xyz"):
        tests["body %s axis, space z" % name] = ks_pvalue(mats[:, 2, axis], lambda x: (x + 1) / 2)
    angle = 2.0 * np.arccos(np.clip(np.abs(quats[:, 0]), 0.0, 1.0))
    tests["rotation angle"] = ks_pvalue(angle, lambda t: (t - np.sin(t)) / math.pi)
    failed = {k: v for k, v in tests.items() if v[1] < KS_ALPHA}
    if failed:
        sys.exit("FAIL orientation: KS p-values below %g: %s" % (KS_ALPHA, failed))
    print("OK orientation random: %d bodies, KS D / p: %s" % (n, "; ".join(
        "%s %.4f / %.3f" % (k, d, p) for k, (d, p) in tests.items())))

    # orientation constant Q and template (body frame = space frame)
    q0 = np.array([0.8, 0.2, -0.4, 0.4])
    q0 /= np.linalg.norm(q0)
    for mode, expected in (("constant %r %r %r %r" % tuple(q0), q0),
                           ("template", np.array([1.0, 0.0, 0.0, 0.0]))):
        name = mode.split()[0]
        run_input(args.erodem, args, tmp, pack_script(name, TEMPLATES[:1], 20, orientation=mode),
                  name)
        frames = read_dump(os.path.join(tmp, "dump." + name))
        g = frames[max(frames)]
        got = np.column_stack([g["quat%d" % j] for j in range(1, 5)])
        dev = float(np.max(np.abs(got - expected)))
        if len(g["id"]) != 20 or dev > 1e-12:
            sys.exit("FAIL orientation %s: %d atoms, quaternion deviation %.1e from %r"
                     % (name, len(g["id"]), dev, expected))
        print("OK orientation %s: all 20 quaternions = %s (deviation %.1e)"
              % (name, np.array2string(expected, precision=4), dev))


FACE_STL = """solid face
  facet normal 1 0 0
    outer loop
      vertex 0.004 0.001 0.001
      vertex 0.004 0.009 0.001
      vertex 0.004 0.009 0.009
    endloop
  endfacet
  facet normal 1 0 0
    outer loop
      vertex 0.004 0.001 0.001
      vertex 0.004 0.009 0.009
      vertex 0.004 0.001 0.009
    endloop
  endfacet
endsolid face
"""


def stream_script(name, massrate, speed, extrude, dt, steps, shape, block, read_restart=None,
                  write_restart=None):
    if read_restart:
        lines = ["atom_modify map array sort 0 0", "read_restart %s" % read_restart, "newton off",
                 "communicate single vel yes", "neighbor 0.0005 bin", "neigh_modify delay 0"]
    else:
        lines = header(box=(0.0, 0.04, 0.0, 0.01, 0.0, 0.01))
    lines += [template_line("pts1", shape, block, SEEDS[0]),
              "fix pdd all particledistribution/discrete %d 1 pts1 1.0" % SEEDS[4],
              "fix face all mesh/surface/planar file face.stl type 1",
              "fix ins all insert/stream seed %d distributiontemplate pdd mass 1.0 massrate %r "
              "overlapcheck yes all_in yes vel constant %r 0 0 orientation random "
              "insertion_face face extrude_length %r" % (SEEDS[5], massrate, speed, extrude),
              "fix integr all nve/superquadric", "timestep %r" % dt,
              "variable m atom mass", "compute msum all reduce sum v_m", "variable m_in equal f_ins[2]",
              "thermo_style custom step atoms c_msum v_m_in", "thermo_modify format float %.17g",
              "thermo %d" % steps]
    lines += dump_lines(steps, name) + ["run %d upto" % steps if read_restart else "run %d" % steps]
    if write_restart:
        lines.append("write_restart %s" % write_restart)
    return "\n".join(lines) + "\n"


def last_thermo(text):
    rows, inside = [], False
    for line in text.splitlines():
        w = line.split()
        if w[:1] == ["Step"]:
            inside = True
        elif line.startswith("Loop time"):
            inside = False
        elif inside and w:
            try:
                rows.append([float(x) for x in w])
            except ValueError:
                pass
    return rows[-1]


def check_massflow(args, tmp):
    with open(os.path.join(tmp, "face.stl"), "w") as f:
        f.write(FACE_STL)
    shape, block = (3e-4, 2e-4, 1e-4), (2.0, 2.0)
    m = DENSITY * reference_volume(*shape, *block)
    speed, extrude, dt = 0.25, 0.0015, 1e-5
    period = extrude / speed                  # LIGGGHTS inserts once per extrude / v
    massrate = 10.5 * m / period              # 10.5 particles a batch
    steps = 12000                             # 0.12 s: batches at 0, 0.006, ..., 0.114 s
    _, text = run_input(args.erodem, args, tmp, stream_script("stream", massrate, speed, extrude,
                                                              dt, steps, shape, block), "stream")
    step, natoms, msum, m_in = last_thermo(text)
    frames = read_dump(os.path.join(tmp, "dump.stream"))
    masses = frames[max(frames)]["mass"]
    batches = int(steps * dt / period + 1e-9) + 1 if (steps * dt) % period > 1e-12 else \
        int(round(steps * dt / period))
    expected = massrate * batches * period
    if abs(msum / m_in - 1) > 1e-12 or abs(masses.sum() / m_in - 1) > 1e-12:
        sys.exit("FAIL massflow: inserted mass %r kg vs summed atom masses %r (thermo), %r (dump)"
                 % (m_in, msum, masses.sum()))
    if np.max(np.abs(masses / m - 1)) > 1e-12:
        sys.exit("FAIL massflow: particle masses differ from rho x 4/3 pi a b c = %r" % m)
    # LIGGGHTS' own figure: particles per batch = massrate x period / massexpect
    text = open(os.path.join(tmp, "log.stream")).read()   # the log alone (no screen copy)
    per_batch = [float(line.split()[4]) for line in text.splitlines()
                 if line.startswith("INFO: Particle insertion ins:") and "particles every" in line]
    if not per_batch or abs(per_batch[0] / 10.5 - 1) > 1e-6:
        sys.exit("FAIL massflow: LIGGGHTS inserts %s particles a batch, expected 10.5 (massrate x "
                 "period / particle mass)" % per_batch)
    counts = [int(line.split()[5]) for line in text.splitlines()
              if line.startswith("INFO: Particle insertion ins: inserted")]
    if len(counts) != batches or any(c not in (10, 11) for c in counts):
        sys.exit("FAIL massflow: batches of %s particles, expected %d batches of 10 or 11"
                 % (counts, batches))
    # the half particle of each batch is drawn at random (Bernoulli 1/2): over 20 batches the
    # total has a standard deviation of sqrt(20)/2 = 2.2 particles; allow 7 (3.1 s.d., a false
    # alarm rate of 0.2 %; the seeds are fixed, so the outcome is reproducible)
    if abs(m_in - expected) > 7 * m:
        sys.exit("FAIL massflow: %r kg inserted in %d batches, massrate x time = %r kg (%.2f "
                 "particles off)" % (m_in, batches, expected, (m_in - expected) / m))
    print("OK massflow: %d particles = %.6g kg inserted in %d batches, massrate x time %.6g kg "
          "(%.2f particles off), masses = rho 4/3 pi abc" % (natoms, m_in, batches, expected,
                                                             (m_in - expected) / m))


def check_mpi(args, tmp):
    n = 120
    script = pack_script("mpi", TEMPLATES, n, vel=(0.5, 0.0, 0.0), procs="2 1 1", steps=3000,
                         region=(0.0005, 0.0075))
    _, text = run_input(args.erodem, args, tmp, script, "mpi", np_=2)
    if "2 by 1 by 1" not in text:
        sys.exit("FAIL mpi: expected a 2 by 1 by 1 processor grid")
    first = read_dump(os.path.join(tmp, "dump.mpi"))[1]
    last = read_dump(os.path.join(tmp, "dump.mpi_end"))[3000]
    on_rank1 = int(np.sum(first["x"] > 0.005))
    crossed = int(np.sum((first["x"] < 0.005) & (last["x"] > 0.005)))
    if len(first["id"]) != n or on_rank1 == 0 or on_rank1 == n or crossed == 0:
        sys.exit("FAIL mpi: %d atoms (expected %d), %d inserted on rank 1, %d crossed x = 0.005"
                 % (len(first["id"]), n, on_rank1, crossed))
    for label, frame in (("inserted", first), ("after migration", last)):
        worst, _ = property_deviations(frame, TEMPLATES)
        bad = {k: v for k, v in worst.items() if v > LIMITS[k]}
        if bad:
            sys.exit("FAIL mpi %s: deviations %s over limits %s" % (label, bad, LIMITS))
    print("OK mpi: %d atoms, %d inserted by rank 1, %d migrated to it; shapes, masses, inertia, "
          "radii as the templates'" % (n, on_rank1, crossed))


def check_restart(args, tmp):
    with open(os.path.join(tmp, "face.stl"), "w") as f:
        f.write(FACE_STL)
    shape, block = (3e-4, 2e-4, 1.5e-4), (3.0, 5.0)
    m = DENSITY * reference_volume(*shape, *block)
    speed, extrude, dt = 1.0, 0.003, 1e-5
    # a whole number per batch: LIGGGHTS 3.8 does not carry a batch's fractional particle over a
    # restart (particletemplate/sphere alike), so 4.5 a batch would differ by rounding alone
    massrate = 4.0 * m / (extrude / speed)
    common = (massrate, speed, extrude, dt)
    run_input(args.erodem, args, tmp, stream_script("whole", *common, 2000, shape, block), "whole")
    run_input(args.erodem, args, tmp, stream_script("first", *common, 1000, shape, block,
                                                    write_restart="half.restart"), "first")
    run_input(args.erodem, args, tmp, stream_script("second", *common, 2000, shape, block,
                                                    read_restart="half.restart"), "second")
    whole = read_dump(os.path.join(tmp, "dump.whole"))[2000]
    second = read_dump(os.path.join(tmp, "dump.second"))[2000]
    n_restart = len(read_dump(os.path.join(tmp, "dump.first"))[1000]["id"])
    if len(whole["id"]) != len(second["id"]) or len(whole["id"]) <= n_restart:
        sys.exit("FAIL restart: %d atoms continued vs %d uninterrupted, %d at the restart "
                 "(insertion must go on)" % (len(second["id"]), len(whole["id"]), n_restart))
    # The bodies present at the restart continue exactly. Those inserted after it sit elsewhere:
    # LIGGGHTS 3.8's insert/stream does not restore its position draws over a restart (the same
    # with particletemplate/sphere), so for them only the template's properties are checked.
    old = whole["id"] <= n_restart
    worst = 0.0
    for col in COLUMNS:
        scale = max(1e-300, float(np.max(np.abs(whole[col][old]))))
        worst = max(worst, float(np.max(np.abs(second[col][old] - whole[col][old]))) / scale)
    if worst > 1e-12:
        sys.exit("FAIL restart: continued run differs from the uninterrupted one by %.1e" % worst)
    templates = [("pts1", shape, block)]
    dev, _ = property_deviations(second, templates)
    bad = {k: v for k, v in dev.items() if v > LIMITS[k]}
    if bad:
        sys.exit("FAIL restart: bodies after the restart deviate %s over limits %s" % (bad, LIMITS))
    print("OK restart: the %d bodies present at step 1000 continue as in the uninterrupted run "
          "(max deviation %.1e); %d inserted after the restart with the template's properties"
          % (n_restart, worst, len(second["id"]) - n_restart))


def erotate_script(name, procs=None):
    lines = header(procs=procs)
    bodies = [((4e-4, 2e-4, 1e-4), (0.002, 0.005, 0.005), "1 2 3 50", (30.0, -20.0, 70.0)),
              ((3e-4, 3e-4, 1.5e-4), (0.008, 0.005, 0.005), "0 1 0 90", (0.0, 0.0, 100.0))]
    for k, (shape, pos, quat, omega) in enumerate(bodies):
        lines += ["create_atoms 1 single %r %r %r units box" % pos,
                  "set atom %d shape %r %r %r blockiness 2 2 density %r quat %s "
                  "omegax %r omegay %r omegaz %r" % ((k + 1,) + shape + (DENSITY, quat) + omega)]
    lines += ["group second id 2", "fix integr all nve/superquadric", "timestep 1e-6",
              "compute rke all erotate/superquadric", "compute rke2 second erotate/superquadric",
              "thermo_style custom step c_rke c_rke2", "thermo_modify format float %.17g",
              "thermo 10", "run 20"]
    return "\n".join(lines) + "\n", bodies


def hand_energy(shape, quat_text, omega):
    a, b, c = shape
    m = DENSITY * 4.0 / 3.0 * math.pi * a * b * c
    inertia = np.array([b * b + c * c, a * a + c * c, a * a + b * b]) * m / 5.0
    x, y, z, angle = (float(w) for w in quat_text.split())
    axis = np.array([x, y, z]) / math.sqrt(x * x + y * y + z * z)
    half = math.radians(angle) / 2.0
    q = np.concatenate([[math.cos(half)], math.sin(half) * axis])
    w_body = rotation(q).T @ np.array(omega)
    return 0.5 * float(np.sum(inertia * w_body ** 2))


def check_erotate(args, tmp):
    for procs, np_ in ((None, 1), ("2 1 1", 2)):
        script, bodies = erotate_script("erotate", procs)
        _, text = run_input(args.erodem, args, tmp, script, "erotate%d" % np_, np_=np_)
        rows = []
        inside = False
        for line in text.splitlines():
            w = line.split()
            if w[:1] == ["Step"]:
                inside = True
            elif line.startswith("Loop time"):
                inside = False
            elif inside and len(w) == 3:
                rows.append([float(v) for v in w])
        e = [hand_energy(s, q, w) for s, _, q, w in bodies]
        if not rows:
            sys.exit("FAIL erotate: no thermo rows\n" + text[-2000:])
        for step, total, second in rows:
            # torque-free: the energy stays (symplectic integrator, to about 1e-10 in 20 steps)
            if abs(total / sum(e) - 1) > 1e-9 or abs(second / e[1] - 1) > 1e-9:
                sys.exit("FAIL erotate (%d ranks): step %d: c_rke %r, c_rke2 %r vs hand %r, %r"
                         % (np_, step, total, second, sum(e), e[1]))
        print("OK erotate (%d rank%s): %.10g J (both), %.10g J (group second) = hand values %.10g, "
              "%.10g" % (np_, "s" if np_ > 1 else "", rows[0][1], rows[0][2], sum(e), e[1]))


def check_errors(args, tmp):
    base = header()
    good = ("fix pts all particletemplate/superquadric 15485863 atom_type 1 density constant 2500 "
            "shape constant 3e-4 2e-4 1e-4 blockiness constant 2 2")
    cases = [
        (good.replace("blockiness constant 2 2", "blockiness constant 1.5 2"),
         "blockiness N1 '1.5' invalid"),
        (good.replace("3e-4 2e-4 1e-4", "3e-4 -2e-4 1e-4"), "shape B '-2e-4' invalid"),
        (good.replace("shape constant", "shape gaussian"), "shape 'gaussian' is not supported"),
        (good.replace("blockiness constant 2 2", "blockiness 4 4"), "blockiness: expected 'constant'"),
        (good + " size constant 3e-4", "keyword 'size' (LIGGGHTS-PUBLIC) is not supported"),
        (good + " colour red", "unknown keyword 'colour'"),
        (good.replace("density constant 2500 ", ""), "keyword 'density' is required"),
        ("fix pts all particletemplate/superquadric", "needs a seed"),
        ("fix pts all particletemplate/superquadric 15485863 atom_type 1 density constant 2500 "
         "shape constant 1e-6 1e-6 1e-6\nfix pdd all particledistribution/discrete 32452843 1 pts 1.0",
         "is below volume_limit"),
        ("compute rke all erotate/superquadric extra", "compute erotate/superquadric: unknown "
                                                       "keyword 'extra'"),
    ]
    sphere = header(style="sphere")
    cases_sphere = [(good, "fix particletemplate/superquadric: needs atom_style superquadric "
                           "(this run has atom_style sphere)"),
                    ("compute rke all erotate/superquadric\nrun 0",
                     "compute erotate/superquadric: needs atom_style superquadric")]
    for k, (lines, (cmd, expected)) in enumerate([(base, c) for c in cases] +
                                                  [(sphere, c) for c in cases_sphere]):
        script = "\n".join(lines + [cmd]) + "\n"
        proc, text = run_input(args.erodem, args, tmp, script, "err%d" % k, check=False)
        if proc.returncode == 0 or expected not in text:
            sys.exit("FAIL errors: %r\nexpected a failure with %r, got exit %d:\n%s"
                     % (cmd, expected, proc.returncode, text[-1500:]))
    print("OK errors: %d bad inputs refused by name" % (len(cases) + len(cases_sphere)))


def check_coarse_graining(args, tmp):
    alpha, n = 2.0, 30
    script = "coarsegraining %r\n" % alpha + pack_script("cg", TEMPLATES, n)
    _, text = run_input(args.erodem, args, tmp, script, "cg")
    frame = read_dump(os.path.join(tmp, "dump.cg"))
    frame = frame[max(frame)]
    parcels = [(tid, tuple(alpha * x for x in shape), block) for tid, shape, block in TEMPLATES]
    worst, counts = property_deviations(frame, parcels)   # exits on a body of no parcel's shape
    originals = [rf for _, (a, b, c), (n1, n2) in TEMPLATES
                 for rf in [DENSITY * reference_volume(a, b, c, n1, n2)]]
    ratio = [DENSITY * reference_volume(*(alpha * x for x in s), *bl) / m
             for (_, s, bl), m in zip(TEMPLATES, originals)]
    bad = {k: v for k, v in worst.items() if v > LIMITS[k]}
    if len(frame["id"]) != n or min(counts) == 0 or bad:
        sys.exit("FAIL coarse_graining: %d bodies (%s per template), deviations %s over %s"
                 % (len(frame["id"]), counts, bad, LIMITS))
    if any(abs(r / alpha ** 3 - 1) > 1e-12 for r in ratio) or "(parcel: alpha 2 x the original's)" \
            not in text:
        sys.exit("FAIL coarse_graining: reference mass ratios %s, or the log does not name the "
                 "parcel's scaling" % ratio)
    print("OK coarse_graining: %d parcels (%s per template) with half-axes 2 x the originals', "
          "mass 8 x (reference ratios %s), worst relative deviations %s"
          % (n, counts, ["%.12g" % r for r in ratio],
             ", ".join("%s %.1e" % kv for kv in sorted(worst.items()))))


CHECKS = {"properties": check_properties, "orientation": check_orientation,
          "massflow": check_massflow, "mpi": check_mpi, "restart": check_restart,
          "erotate": check_erotate, "errors": check_errors,
          "coarse_graining": check_coarse_graining}


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("check", choices=sorted(CHECKS))
    p.add_argument("--erodem", required=True)
    p.add_argument("--mpirun", default="mpirun")
    p.add_argument("--keep", action="store_true", help="keep the run directory")
    args = p.parse_args()
    tmp = tempfile.mkdtemp(prefix="erodem_pt_")
    CHECKS[args.check](args, tmp)
    if not args.keep:
        import shutil
        shutil.rmtree(tmp, ignore_errors=True)
    else:
        print("kept", tmp)


if __name__ == "__main__":
    main()
