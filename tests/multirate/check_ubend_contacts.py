#!/usr/bin/python3
"""No wall contact missed by `fix multirate` on the generated U-bend wall (issue 12, "Checks it must
pass"), by ctest (a small count) and once by hand with the full count (docs/multirate.md):

  PYTHONPATH=cases:flowfield_export:tests/dem:benchmarks/multirate \
    tests/multirate/check_ubend_contacts.py --erodem BIN/erodem --case-tool BIN/erodem-case
                          [--count 100000] [--np N] [--seed S] [--keep DIR]
  (from the repository root; ctest sets the same PYTHONPATH)

One default U-bend case is made and meshed (erodem-case new ubend; run --until mesh: its
geometry/wall.stl, 10,240 triangles). COUNT spheres of the default grain (150 um sand) start at
random points within 2 mm of the wall - uniform in bend angle over the bend and in the last / first
0.1 m of the two legs, uniform in the circumferential angle, the surface gap to the faceted wall
log-uniform in [1 um, 2 mm] (placed from the axis, then moved along the radius by the gap to the
facets themselves, measured with benchmarks/multirate/near_wall_fraction.py's WallDistance; starts
that would overlap the wall are drawn again), so that grazing and near-wall starts are frequent -
with random velocities (direction uniform on the sphere, speed uniform in [1, 40] m/s), no gas,
gravity on: ballistic paths, most of which reach the wall within the run. Every sphere flies alone
(pair_style none in both runs: the trajectories do not interact, so COUNT spheres are COUNT
independent trajectories). The contact lines (materials, fix wall/gran) are the dem stage's own
for each stepping method (erodem-case's generator, tests/dem/dem_util.contact_block); both runs
last the same simulated time, RUN_FREE_STEPS free-flight steps:
  fixed      timestep dt_c = t_c / 50, fix nve/sphere;
  multirate  timestep N dt_c (dem.free_flight_step), fix multirate substeps N.
`fix wear/siem ... impacts` writes one row per contact that begins (particle, triangle, time, normal
speed). A contact counts if its largest overlap is above THRESHOLD (1e-3 of the radius), computed
from the normal impact speed v_n with the damped linear oscillator (Table 1 k_n, e; textbook, the
expressions of tests/dem/test_contact_calibration.py):
  delta_max = (v_n / w0) exp(-(beta / w_d) atan2(w_d, beta)),  beta = eta / 2m,
  w0 = sqrt(k_n / m),  w_d = sqrt(w0^2 - beta^2),  eta = -2 ln e sqrt(m k_n / (ln^2 e + pi^2)).
Passes if every fixed-path contact above the threshold has a multirate contact of the same particle
on the same triangle in the same contact step (|dt| < dt_c / 2) - none missed - and no multirate
contact above the threshold lacks its fixed one; the first contact of every particle matched the
same way; and the multirate run took fewer particle-steps than the fixed one.
"""
import argparse
import glob
import math
import os
import random
import shutil
import subprocess
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
# tests/dem and benchmarks/multirate come on PYTHONPATH (tests/multirate/CMakeLists.txt)
import dem_util as du  # noqa: E402  (the dem stage's contact block of a case)
from near_wall_fraction import WallDistance  # noqa: E402  (gap to the facets themselves)
from erodem_gas.polymesh import read_stl_vertices  # noqa: E402
from erodem_gas.bend import Bend  # noqa: E402
from erodem.case import dem_script  # noqa: E402

KN = 2100.0                # N/m, paper Table 1 (the ubend template's dem.kn)
E_REST = 0.8               # -, paper Table 1 (dem.restitution)
DIAMETER = 150e-6          # m, template particles.diameter
DENSITY = 2650.0           # kg/m3, template particles.density
MASS = DENSITY * math.pi / 6.0 * DIAMETER ** 3
RADIUS = 0.5 * DIAMETER
THRESHOLD = 1e-3 * RADIUS  # m, largest overlap above which a contact must not be missed
SAG = 0.2e-3               # m, bound on how far the facets lie inside the circle of diameter D
GAP_RANGE = (1.0e-6, 2.0e-3)   # m, initial surface gap: log-uniform in this range
SPEED = (1.0, 40.0)        # m/s, range of the initial speed
LEG_PART = 0.1             # m of each leg next to the bend in which spheres start
RUN_FREE_STEPS = 20        # free-flight steps of the run (20 x 2e-5 s = 0.4 ms)

SCRIPT = """atom_style granular
atom_modify map array sort 0 0
boundary f f f
newton off
communicate single vel yes
units si
processors {procs} 1 1
read_data spheres.data
neighbor {skin} bin
neigh_modify delay 0
{dt_line}
{contact}
fix grav all gravity 9.81 vector 0 0 -1
{integrator}
fix wear all wear/siem mesh wall flow_pressure 1e9 k 4.0 file wear_*.csv every {steps} impacts impacts_*.csv
thermo_style custom step time atoms f_wear[2]
thermo_modify lost ignore norm no
thermo {steps}
run {steps}
"""


def max_overlap(vn):
    """Largest overlap [m] of a wall contact of normal speed vn (damped linear oscillator)."""
    ln_e = math.log(E_REST)
    eta = -2.0 * ln_e * math.sqrt(MASS * KN / (ln_e ** 2 + math.pi ** 2))
    beta = eta / (2.0 * MASS)
    w0 = math.sqrt(KN / MASS)
    wd = math.sqrt(w0 * w0 - beta * beta)
    return vn / w0 * math.exp(-(beta / wd) * math.atan2(wd, beta))


def start_states(bend, wall, count, seed):
    """count (position, velocity) pairs near the wall (module docstring); wall: WallDistance."""
    rng = random.Random(seed)
    arc = bend.radius * bend.angle
    total = arc + 2 * LEG_PART
    rho_safe = 0.5 * bend.diameter - SAG - RADIUS   # the sphere clears every facet inside this
    out = []
    while len(out) < count:
        batch = []
        for _ in range(min(4096, 2 * (count - len(out)))):
            s = rng.uniform(0.0, total)
            if s < LEG_PART:                        # inlet leg, the part next to the bend
                axis, tangent = np.array([s - LEG_PART, 0.0, 0.0]), np.array([1.0, 0.0, 0.0])
            elif s < LEG_PART + arc:
                axis, tangent = bend.axis_at_bend((s - LEG_PART) / bend.radius)
            else:                                   # outlet leg
                p_end, t_end = bend.end
                axis, tangent = p_end + (s - LEG_PART - arc) * t_end, t_end
            phi = rng.uniform(-math.pi, math.pi)
            gap = math.exp(rng.uniform(*map(math.log, GAP_RANGE)))
            inner = Bend.section_point(axis, tangent, phi, rho_safe - gap)
            outward = Bend.section_point(axis, tangent, phi, 1.0) - axis
            u = np.array([rng.gauss(0.0, 1.0) for _ in range(3)])
            vel = rng.uniform(*SPEED) * u / np.linalg.norm(u)
            batch.append((inner, outward, gap, vel))
        pts = np.array([b[0] for b in batch])
        d, _ = wall(pts)
        # move out along the radius by the excess of the facet gap over the wanted gap
        moved = pts + np.array([b[1] for b in batch]) * (d - RADIUS - np.array(
            [b[2] for b in batch]))[:, None]
        d2, _ = wall(moved)
        for b, p, g in zip(batch, moved, d2 - RADIUS):
            if g > 0.1 * GAP_RANGE[0] and len(out) < count:
                out.append((p, b[3], g))
    return out


def write_data(path, states, lo, hi):
    with open(path, "w") as f:
        f.write(f"U-bend ballistic spheres\n\n{len(states)} atoms\n2 atom types\n"
                f"{lo[0]!r} {hi[0]!r} xlo xhi\n{lo[1]!r} {hi[1]!r} ylo yhi\n"
                f"{lo[2]!r} {hi[2]!r} zlo zhi\n\nAtoms\n\n")
        for i, (p, _, _) in enumerate(states, 1):
            f.write(f"{i} 1 {DIAMETER!r} {DENSITY!r} {p[0]!r} {p[1]!r} {p[2]!r}\n")
        f.write("\nVelocities\n\n")
        for i, (_, u, _) in enumerate(states, 1):
            f.write(f"{i} {u[0]!r} {u[1]!r} {u[2]!r} 0 0 0\n")


def read_impacts(workdir):
    """[(particle, tri, time, normal speed)] of the run's impacts files."""
    rows = []
    for path in sorted(glob.glob(os.path.join(workdir, "impacts_*.csv"))):
        header = None
        for line in open(path):
            if line.startswith("#") or not line.strip():
                continue
            words = line.strip().split(",")
            if header is None:
                header = {w: i for i, w in enumerate(words)}
                continue
            rows.append((int(words[header["particle"]]), int(words[header["tri"]]),
                         float(words[header["time_s"]]), float(words[header["normal_speed_m_s"]])))
    return rows


def particle_steps(workdir):
    """(taken, fixed-equivalent) particle-steps from fix multirate's summary line."""
    for line in open(os.path.join(workdir, "log.case")):
        if line.startswith("fix multirate") and "particle-steps of" in line:
            w = line.replace(",", " ").replace(";", " ").split()
            return float(w[w.index("multirate", 3) + 1]), float(w[w.index("fixed") + 1])
    return None


def match(a, b, dt_c):
    """Rows of a without a row of b of the same particle and triangle in the same step."""
    by = {}
    for p, t, time, _ in b:
        by.setdefault((p, t), []).append(time)
    return [r for r in a if not any(abs(x - r[2]) < 0.5 * dt_c for x in by.get((r[0], r[1]), []))]


def first_contacts(rows):
    first = {}
    for r in sorted(rows, key=lambda r: r[2]):
        first.setdefault(r[0], r)
    return first


def parse(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--erodem", required=True)
    ap.add_argument("--case-tool", required=True)
    ap.add_argument("--mpirun", default="mpirun")
    ap.add_argument("--count", type=int, default=2000)
    ap.add_argument("--np", type=int, default=1, help="MPI ranks of the multirate run")
    ap.add_argument("--seed", type=int, default=20261217)
    ap.add_argument("--keep", help="work directory to keep (default: a temporary one, removed)")
    args = ap.parse_args(argv)
    args.erodem, args.case_tool = map(os.path.abspath, (args.erodem, args.case_tool))
    return args


def run_check(args):
    """The check (module docstring); returns the list of failed checks (printed as it goes)."""
    os.environ.setdefault("ERODEM_BIN", os.path.dirname(os.path.abspath(args.case_tool)))
    tmp = os.path.abspath(args.keep) if args.keep else tempfile.mkdtemp(prefix="mr_ubend_")
    os.makedirs(tmp, exist_ok=True)
    case = os.path.join(tmp, "case")
    if not os.path.isfile(os.path.join(case, "geometry", "wall.stl")):
        for cmd in (["new", "ubend", case, "--force"], ["run", case, "--until", "mesh"]):
            rc, out = du.run([args.case_tool, *cmd], tmp)
            if rc != 0:
                raise RuntimeError(f"erodem-case {cmd[0]} exited {rc}:\n{out[-2000:]}")
    values = du.params_of(case)
    bend = Bend.from_params(values)
    verts = read_stl_vertices(os.path.join(case, "geometry", "wall.stl"))
    states = start_states(bend, WallDistance(verts), args.count, args.seed)
    gaps = np.array([g for _, _, g in states])
    print(f"{len(states)} starts, surface gap {gaps.min():.3g} - {gaps.max():.3g} m "
          f"(median {np.median(gaps):.3g} m, {np.mean(gaps < 1e-4):.0%} below 0.1 mm)")
    lo = verts.reshape(-1, 3).min(axis=0) - 0.005
    hi = verts.reshape(-1, 3).max(axis=0) + 0.005

    runs, failures = {}, []
    for method in ("fixed", "multirate"):
        _, dt_line, contact = du.contact_block(case, {"dem.stepping": method, "dem.gas": 0})
        dt = float(dt_line.split()[3])
        if method == "fixed":
            dt_c = dt
            # the same trajectories as the multirate run: no particle-particle contacts
            contact = "\n".join("pair_style none" if l.startswith("pair_style") else l
                                for l in contact.splitlines() if not l.startswith("pair_coeff"))
            n_sub, integrator, procs = 1, "fix integr all nve/sphere", 1
        else:
            n_sub = int(round(dt / dt_c))
            integrator = f"fix integr all multirate wall walls substeps {n_sub}"
            procs = args.np
        steps = RUN_FREE_STEPS * int(round(values["dem.free_flight_step"] / dt_c)) // n_sub
        w = os.path.join(tmp, method)
        shutil.rmtree(w, ignore_errors=True)
        os.makedirs(w)
        shutil.copy(os.path.join(case, "geometry", "wall.stl"), w)
        write_data(os.path.join(w, "spheres.data"), states, lo, hi)
        contact = contact.replace("../geometry/wall.stl", "wall.stl")
        # the dem stage's skin (under multirate at least 8 free-flight reaches: dem_script)
        skin = dem_script.neighbor_skin(dict(values, **{"dem.stepping": method}))
        script = SCRIPT.format(procs=procs, skin=repr(skin),
                               dt_line=dt_line, contact=contact, integrator=integrator,
                               steps=steps)
        with open(os.path.join(w, "in.case"), "w") as f:
            f.write(script)
        cmd = [args.erodem, "-in", "in.case", "-log", "log.case", "-echo", "none"]
        if procs > 1:
            cmd = [args.mpirun, "-np", str(procs)] + cmd
        rc, out = du.run(cmd, w, timeout=7200)
        if rc != 0:
            raise RuntimeError(f"erodem ({method}) exited {rc} in {w}:\n{out[-3000:]}")
        runs[method] = (w, steps, read_impacts(w))
        print(f"{method}: {steps} steps of {dt:.6g} s, {len(runs[method][2])} impacts")

    fixed, multi = runs["fixed"][2], runs["multirate"][2]
    big = lambda rows: [r for r in rows if max_overlap(r[3]) > THRESHOLD]  # noqa: E731
    fixed_big, multi_big = big(fixed), big(multi)
    missed = match(fixed_big, multi, dt_c)
    extra = match(multi_big, fixed, dt_c)
    f_first, m_first = first_contacts(fixed), first_contacts(multi)
    first_missed = [r for p, r in f_first.items() if max_overlap(r[3]) > THRESHOLD
                    and not (p in m_first and m_first[p][1] == r[1]
                             and abs(m_first[p][2] - r[2]) < 0.5 * dt_c)]
    vn_min = min((r[3] for r in fixed_big), default=math.nan)

    def check(ok, msg):
        print(("ok   " if ok else "FAIL ") + msg)
        if not ok:
            failures.append(msg)

    print(f"{args.count} trajectories, {len(set(r[0] for r in fixed))} of them touch the wall; "
          f"threshold: largest overlap > {THRESHOLD:.3g} m (normal speed > "
          f"{THRESHOLD / max_overlap(1.0):.3g} m/s)")
    check(len(fixed_big) >= 0.3 * args.count,
          f"fixed path: {len(fixed_big)} contacts above the threshold (at least 0.3 per "
          f"trajectory: the check sees contacts; smallest normal speed {vn_min:.3g} m/s)")
    check(not missed, f"multirate missed {len(missed)} of the {len(fixed_big)} fixed-path contacts "
          "above the threshold" + (f", e.g. {missed[:3]}" if missed else ""))
    check(not extra, f"multirate has {len(extra)} contacts above the threshold that the fixed path "
          "lacks" + (f", e.g. {extra[:3]}" if extra else ""))
    check(not first_missed, f"first contact of a particle: {len(first_missed)} of "
          f"{sum(max_overlap(r[3]) > THRESHOLD for r in f_first.values())} differ (particle, "
          "triangle, step)")
    ps = particle_steps(runs["multirate"][0])
    check(ps is not None and ps[0] < ps[1],
          f"particle-steps multirate {ps[0]:.4g} against fixed {ps[1]:.4g}" if ps else
          "fix multirate printed no particle-step summary")
    if not args.keep and not failures:
        shutil.rmtree(tmp, ignore_errors=True)
    if failures:
        print(f"{len(failures)} check(s) failed; work directory {tmp}")
    return failures


def main():
    try:
        failures = run_check(parse())
    except RuntimeError as e:
        sys.exit(f"FAIL: {e}")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
