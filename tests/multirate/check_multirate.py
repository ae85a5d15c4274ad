#!/usr/bin/python3
"""Checks of `fix multirate` (liggghts_plugins/fix_multirate.*, docs/fix_multirate.md), by ctest.

Spheres of 2 mm (2500 kg/m3) with the linear spring-dashpot + Coulomb wall law of the fix
wear/siem tests (hooke/stiffness, tangential history), no gas, hit flat mesh walls: the 8-triangle
strip (tests/plugins/wear_siem/strip.stl, z = 0) or a closed 12-triangle box written here. Each
case runs the fixed path (timestep dt_c, fix nve/sphere, fix wall/gran's own force pass) and the
multirate path (timestep N dt_c, fix multirate substeps N) and compares, or compares with the
independent integration of the same law in tests/plugins/wear_siem/reference_contact.py.

  single     one sphere at several speeds, angles and spins (with and without gravity: the free
             flight is ballistic, so the long steps are exact and the grids align): rebound
             velocity, spin, E_shear and impacts equal to the fixed path within 1e-6 (relative,
             with a floor of 1e-9 of the speed); against the reference integration (h = 1e-9 s)
             within 1 % at dt_c = 1e-8 s; at an N whose sub-step is not the fixed run's (N = 37)
             within 2 %; most particle-steps are long ones (the sub-stepping is local).
  missed     60 spheres on random ballistic paths in the box for 3 ms (about 200 wall impacts,
             faces, edges and corners): the same impacts per triangle as the fixed path, E_shear
             per triangle and every sphere's final position and velocity within 1e-6; no sphere
             lost (mass balance: count and total mass unchanged); particle-steps at least 5x
             fewer.
  mpi        the box case on 2 ranks (spheres change rank, contacts on ghost triangles) equals the
             1-rank multirate run: positions and velocities within 1e-9, impacts per triangle
             identical, E_shear per triangle within 1e-9.
  restart    a single oblique impact split by write_restart / read_restart in mid-contact: final
             velocity, spin, E_shear within 1e-9 of the straight multirate run and one impact
             (the contact history and the stored wall force survive the restart file); a
             restart with another N is refused.
  errors     bad input refused with one line naming the keyword or combination: missing wall or
             substeps, unknown wall ID, a wall that is not wall/gran, substeps 0, unknown keyword,
             fix nve/sphere on the same atoms, pair_style gran, facet_merge_angle 0, the fix
             defined before gravity, a_max exceeded (parcels and superquadrics:
             check_multirate_shapes.py).
"""
import argparse
import math
import os
import random
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
WEAR_TESTS = os.path.join(HERE, "..", "plugins", "wear_siem")
# tests/plugins/wear_siem is on PYTHONPATH (tests/multirate/CMakeLists.txt)
import reference_contact as ref  # noqa: E402
from liggghts_log import MPI_ENV  # noqa: E402

STRIP = os.path.join(WEAR_TESTS, "strip.stl")

RADIUS = 1.0e-3          # m
DENSITY = 2500.0         # kg/m3
MASS = DENSITY * 4.0 / 3.0 * math.pi * RADIUS ** 3
KN = 2.1e6               # N/m
KT = 6.0e5               # N/m
MU = 0.3
E_REST = 0.8
GAMMA_N = ref.damping_per_mass(E_REST, KN, MASS)  # 1/s
FLOW_PRESSURE = 1.0e9    # Pa
BOX_HALF = 0.006         # m, half side of the box mesh

failures = []
workdirs = []


def check(ok, message):
    print(("ok   " if ok else "FAIL ") + message)
    if not ok:
        failures.append(message)


def rel(a, b, floor=1e-300):
    return abs(a - b) / max(abs(b), floor)


def new_workdir(prefix):
    path = tempfile.mkdtemp(prefix=prefix)
    workdirs.append(path)
    return path


def write_box_stl(path, h=BOX_HALF):
    """A closed cube [-h, h]^3 of 12 triangles (normals inwards)."""
    c = [(x, y, z) for x in (-h, h) for y in (-h, h) for z in (-h, h)]
    idx = lambda x, y, z: (x > 0) * 4 + (y > 0) * 2 + (z > 0)  # noqa: E731
    faces = []
    for axis in range(3):
        for side in (-h, h):
            quad = []
            for a in (-h, h):
                for b in (-h, h):
                    p = [0, 0, 0]
                    p[axis] = side
                    p[(axis + 1) % 3], p[(axis + 2) % 3] = a, b
                    quad.append(tuple(p))
            q = [c[idx(*p)] for p in quad]
            faces += [(q[0], q[1], q[3]), (q[0], q[3], q[2])]
    with open(path, "w") as f:
        f.write("solid box\n")
        for tri in faces:
            f.write("facet normal 0 0 0\nouter loop\n")
            for p in tri:
                f.write("vertex %.17g %.17g %.17g\n" % p)
            f.write("endloop\nendfacet\n")
        f.write("endsolid box\n")


def write_data(path, spheres, box):
    lo, hi = box
    with open(path, "w") as f:
        f.write("LIGGGHTS data: fix multirate test spheres (SI)\n\n%d atoms\n1 atom types\n"
                "%r %r xlo xhi\n%r %r ylo yhi\n%r %r zlo zhi\n\nAtoms\n\n"
                % (len(spheres), lo[0], hi[0], lo[1], hi[1], lo[2], hi[2]))
        for i, s in enumerate(spheres, start=1):
            f.write("%d 1 %.17g %.17g %.17g %.17g %.17g\n"
                    % (i, 2 * RADIUS, DENSITY, s[0], s[1], s[2]))
        f.write("\nVelocities\n\n")
        for i, s in enumerate(spheres, start=1):
            f.write("%d %s\n" % (i, " ".join("%.17g" % c for c in s[3:9])))


STRIP_BOX = ((-0.03, -0.01, -0.005), (0.03, 0.01, 0.01))
CUBE_BOX = ((-0.0075, -0.0075, -0.0075), (0.0075, 0.0075, 0.0075))


def head(procs=1, restart=None, data="data.lmp"):
    s = ("atom_style granular\natom_modify map array sort 0 0\nboundary f f f\nnewton off\n"
         "communicate single vel yes\nunits si\n")
    s += f"processors {procs} 1 1\n"
    s += f"read_restart {restart}\n" if restart else f"read_data {data}\n"
    return s + "neighbor 0.001 bin\nneigh_modify delay 0\n"


def body(mesh, dt, gravity, substeps=None, pair="pair_style none", wall_extra="", every=None,
         integrator=None, before_grav=""):
    s = f"""fix m1 all property/global kn peratomtypepair 1 {KN!r}
fix m2 all property/global kt peratomtypepair 1 {KT!r}
fix m3 all property/global gamman peratomtypepair 1 {GAMMA_N!r}
fix m4 all property/global gammat peratomtypepair 1 0.0
fix m5 all property/global coefficientFriction peratomtypepair 1 {MU!r}
{pair}
{"pair_coeff * *" if pair.startswith("pair_style gran") else ""}
timestep {dt!r}
fix wall all mesh/surface file {mesh} type 1
fix wg all wall/gran model hooke/stiffness tangential history mesh n_meshes 1 meshes wall{wall_extra}
{before_grav}fix grav all gravity {gravity!r} vector 0 0 -1
fix wear all wear/siem mesh wall flow_pressure {FLOW_PRESSURE!r} k 4.0 file wear_*.csv every {every}
"""
    if integrator is not None:
        s += integrator + "\n"
    elif substeps is None:
        s += "fix integr all nve/sphere\n"
    else:
        s += f"fix integr all multirate wall wg substeps {substeps}\n"
    return s


def tail(steps, multirate):
    s = "thermo_style custom step time f_wear[1] f_wear[2]" + (
        " f_integr[1] f_integr[2] f_integr[3]" if multirate else "") + "\n"
    s += "thermo_modify format float %.15g\n"
    s += f"thermo {steps}\nrun {steps}\n"
    fmt = "%d" + " %.17g" * 10
    s += ("write_dump all custom final.dump id mass x y z vx vy vz omegax omegay omegaz "
          f'modify sort id format "{fmt}"\n')
    return s


def run_erodem(args, workdir, script, procs=1, expect_fail=False):
    with open(os.path.join(workdir, "in.case"), "w") as f:
        f.write(script)
    cmd = [args.erodem, "-in", "in.case", "-log", "log.case", "-echo", "screen"]
    if procs > 1:
        cmd = [args.mpirun, "-np", str(procs)] + cmd
    proc = subprocess.run(cmd, cwd=workdir, env=dict(os.environ, **MPI_ENV), capture_output=True,
                          text=True, errors="replace", timeout=300)
    if not expect_fail and proc.returncode != 0:
        sys.exit("FAIL: erodem exited %d in %s\n%s%s" % (proc.returncode, workdir,
                                                        proc.stdout[-3000:], proc.stderr[-3000:]))
    return proc


def read_dump(workdir):
    rows = {}
    with open(os.path.join(workdir, "final.dump")) as f:
        lines = f.read().splitlines()
    start = next(i for i, l in enumerate(lines) if l.startswith("ITEM: ATOMS"))
    cols = lines[start].split()[2:]
    for l in lines[start + 1:]:
        vals = dict(zip(cols, map(float, l.split())))
        rows[int(vals["id"])] = vals
    return rows


def read_wear(workdir, step):
    """{triangle id: (E_shear, impacts)} of the wear CSV at `step`."""
    out, header = {}, None
    with open(os.path.join(workdir, "wear_%d.csv" % step)) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            words = line.strip().split(",")
            if header is None:
                header = words
                continue
            row = dict(zip(header, map(float, words)))
            out[int(row["tri"])] = (row["E_shear_J"], row["impacts"])
    return out


def multirate_counts(workdir):
    for line in open(os.path.join(workdir, "log.case")):
        if line.startswith("fix multirate") and "particle-steps of" in line:
            w = line.replace(",", " ").replace(";", " ").split()
            long_ = float(w[w.index("long") - 1])
            sub = float(w[w.index("sub-stepped") - 1])
            fixed = float(w[w.index("fixed") + 1])
            taken = float(w[w.index("multirate", 3) + 1])
            return long_, sub, fixed, taken
    return None


def run_pair(args, spheres, box, mesh, dt_c, n, steps_c, gravity=0.0, procs=1, tag="run"):
    """(fixed workdir, multirate workdir) of the same case; steps_c fixed steps (multiple of n)."""
    out = []
    for substeps in (None, n):
        w = new_workdir(f"multirate_{tag}_")
        write_data(os.path.join(w, "data.lmp"), spheres, box)
        dt = dt_c if substeps is None else dt_c * n
        steps = steps_c if substeps is None else steps_c // n
        script = head(procs) + body(mesh, dt, gravity, substeps, every=steps) + tail(
            steps, substeps is not None)
        run_erodem(args, w, script, procs)
        out.append((w, steps))
    return out


def compare_states(a, b, tol, label):
    worst = 0.0
    for i in a:
        speed = math.sqrt(a[i]["vx"] ** 2 + a[i]["vy"] ** 2 + a[i]["vz"] ** 2)
        for k in ("vx", "vy", "vz"):
            worst = max(worst, abs(a[i][k] - b[i][k]) / max(speed, 1e-9))
        for k in ("x", "y", "z"):
            worst = max(worst, abs(a[i][k] - b[i][k]) / RADIUS)
        for k in ("omegax", "omegay", "omegaz"):
            worst = max(worst, abs(a[i][k] - b[i][k]) / max(speed / RADIUS, 1e-9))
    check(worst < tol, f"{label}: largest difference of positions (per R), velocities (per speed) "
          f"and spins (per speed/R) {worst:.2e} < {tol:g}")


# --- checks ------------------------------------------------------------------------------------

SINGLE_CASES = [
    # label, speed, angle to the wall [deg], spin omega_y [1/s], gravity [m/s2]
    ("head-on 1 m/s", 1.0, 90.0, 0.0, 0.0),
    ("45 deg 2 m/s (sticking)", 2.0, 45.0, 0.0, 0.0),
    ("9.5 deg 3 m/s (gross sliding)", 3.0, 9.5, 0.0, 9.81),
    ("30 deg 1.5 m/s, back-spin", 1.5, 30.0, -800.0, 9.81),
]
GAP0 = 1.2e-5          # m, initial gap: a few long steps before the contact
DT_C = 1.0e-8          # s
N_SUB = 50
STEPS_C = 4000         # 40 us: flight, contact of ~14 us, flight


def single_sphere(speed, angle, spin):
    a = math.radians(angle)
    return (-0.0183, -0.00167, RADIUS + GAP0, speed * math.cos(a), 0.0, -speed * math.sin(a),
            0.0, spin, 0.0)


def check_single(args):
    for label, speed, angle, spin, g in SINGLE_CASES:
        s = single_sphere(speed, angle, spin)
        (wf, nf), (wm, nm) = run_pair(args, [s], STRIP_BOX, STRIP, DT_C, N_SUB, STEPS_C, g,
                                      tag="single")
        a, b = read_dump(wf)[1], read_dump(wm)[1]
        ef, em = read_wear(wf, nf), read_wear(wm, nm)
        e_fixed = sum(e for e, _ in ef.values())
        e_multi = sum(e for e, _ in em.values())
        imp_f = sum(i for _, i in ef.values())
        imp_m = sum(i for _, i in em.values())
        for k in ("vx", "vz", "omegay"):
            scale = speed if k != "omegay" else speed / RADIUS
            check(abs(a[k] - b[k]) <= 1e-6 * max(abs(a[k]), 1e-3 * scale),
                  f"{label}: {k} fixed {a[k]:.12g}, multirate {b[k]:.12g} (1e-6)")
        check(e_fixed > 0 or angle == 90.0, f"{label}: E_shear {e_fixed:.6e} J (a contact)")
        check(abs(e_multi - e_fixed) <= 1e-6 * max(e_fixed, 1e-18),
              f"{label}: E_shear fixed {e_fixed:.12e}, multirate {e_multi:.12e} J (1e-6)")
        check(imp_f == imp_m == 1, f"{label}: impacts fixed {imp_f:g}, multirate {imp_m:g} (1)")
        long_, sub, fixed_ps, taken = multirate_counts(wm)
        check(long_ > 0 and sub > 0 and taken < fixed_ps,
              f"{label}: {long_:g} long steps, {sub:g} sub-stepped steps, particle-steps "
              f"{taken:g} against {fixed_ps:g} fixed")
        r = ref.simulate([0.0, 0.0, s[2]], list(s[3:6]), list(s[6:9]), RADIUS, DENSITY, KN, KT,
                         GAMMA_N, MU, STEPS_C * DT_C, 1e-9, gravity=g)
        for k, rv in (("vx", r["v"][0]), ("vz", r["v"][2]), ("omegay", r["w"][1])):
            scale = speed if k != "omegay" else speed / RADIUS
            check(abs(b[k] - rv) <= 0.01 * max(abs(rv), 0.02 * scale),
                  f"{label}: {k} multirate {b[k]:.6g}, reference {rv:.6g} (1 %)")
        # Head-on: E_shear is roundoff of a zero tangential force; compare against 1e-12 of the
        # kinetic energy there.
        floor = 1e-12 * 0.5 * MASS * speed ** 2
        check(abs(e_multi - r["E_shear"]) <= max(0.01 * r["E_shear"], floor),
              f"{label}: E_shear multirate {e_multi:.6e}, reference {r['E_shear']:.6e} (1 %)")
    # A sub-step that is not the fixed run's: N = 37 at the same global step.
    label, speed, angle, spin, g = SINGLE_CASES[1]
    s = single_sphere(speed, angle, spin)
    w = new_workdir("multirate_n37_")
    write_data(os.path.join(w, "data.lmp"), [s], STRIP_BOX)
    steps = STEPS_C // N_SUB
    run_erodem(args, w, head() + body(STRIP, DT_C * N_SUB, g, 37, every=steps) + tail(steps, True))
    b = read_dump(w)[1]
    e = sum(x for x, _ in read_wear(w, steps).values())
    r = ref.simulate([0.0, 0.0, s[2]], list(s[3:6]), list(s[6:9]), RADIUS, DENSITY, KN, KT,
                     GAMMA_N, MU, STEPS_C * DT_C, 1e-9, gravity=g)
    check(abs(b["vx"] - r["v"][0]) < 0.02 * speed and abs(b["vz"] - r["v"][2]) < 0.02 * speed,
          f"N = 37: rebound ({b['vx']:.5g}, {b['vz']:.5g}) vs reference ({r['v'][0]:.5g}, "
          f"{r['v'][2]:.5g}) m/s (2 % of the speed)")
    check(rel(e, r["E_shear"]) < 0.02, f"N = 37: E_shear {e:.5e} vs reference "
          f"{r['E_shear']:.5e} J (2 %)")


def box_spheres(count=60, seed=4242):
    rng = random.Random(seed)
    out = []
    lim = BOX_HALF - 1.5 * RADIUS
    while len(out) < count:
        x = [rng.uniform(-lim, lim) for _ in range(3)]
        speed = rng.uniform(2.0, 8.0)
        d = [rng.gauss(0, 1) for _ in range(3)]
        n = math.sqrt(sum(c * c for c in d))
        v = [speed * c / n for c in d]
        w = [rng.uniform(-500, 500) for _ in range(3)]
        out.append(tuple(x + v + w))
    return out


BOX_DT_C = 1.0e-7
BOX_N = 50
BOX_STEPS_C = 30000    # 3 ms


def box_case(args, procs_multirate=1):
    w0 = new_workdir("multirate_boxmesh_")
    mesh = os.path.join(w0, "box.stl")
    write_box_stl(mesh)
    return run_pair(args, box_spheres(), CUBE_BOX, mesh, BOX_DT_C, BOX_N, BOX_STEPS_C, 0.0,
                    procs=procs_multirate, tag="box"), mesh


def check_missed(args):
    ((wf, nf), (wm, nm)), _ = box_case(args)
    ef, em = read_wear(wf, nf), read_wear(wm, nm)
    total_f = sum(i for _, i in ef.values())
    total_m = sum(i for _, i in em.values())
    check(total_f > 100, f"fixed path: {total_f:g} wall impacts in 3 ms (enough to test)")
    check(all(ef[t][1] == em[t][1] for t in ef),
          f"impacts per triangle equal: fixed {total_f:g}, multirate {total_m:g}")
    worst = max(abs(em[t][0] - ef[t][0]) / max(ef[t][0], 1e-18) for t in ef if ef[t][0] > 0)
    check(worst < 1e-6, f"E_shear per triangle: largest relative difference {worst:.2e} (1e-6)")
    a, b = read_dump(wf), read_dump(wm)
    mass = sum(r["mass"] for r in b.values())
    check(len(a) == len(b) == 60 and abs(mass - 60 * MASS) < 1e-12 * 60 * MASS,
          f"mass balance: {len(b)} spheres of 60, total mass {mass:.9e} kg (60 m = {60 * MASS:.9e})")
    compare_states(a, b, 1e-6, "box, 60 random paths")
    long_, sub, fixed_ps, taken = multirate_counts(wm)
    check(fixed_ps / taken > 5, f"particle-steps: fixed {fixed_ps:g}, multirate {taken:g} "
          f"({fixed_ps / taken:.1f}x fewer; {sub / (long_ + sub):.1%} of the global particle-steps "
          "sub-stepped)")


def check_mpi(args):
    w0 = new_workdir("multirate_boxmesh_")
    mesh = os.path.join(w0, "box.stl")
    write_box_stl(mesh)
    runs = []
    steps = BOX_STEPS_C // BOX_N
    for procs in (1, 2):
        w = new_workdir(f"multirate_np{procs}_")
        write_data(os.path.join(w, "data.lmp"), box_spheres(), CUBE_BOX)
        run_erodem(args, w, head(procs) + body(mesh, BOX_DT_C * BOX_N, 0.0, BOX_N, every=steps)
                   + tail(steps, True), procs)
        runs.append(w)
    grid = open(os.path.join(runs[1], "log.case")).read()
    check("2 by 1 by 1 MPI processor grid" in grid, "the second run has 2 ranks (2 by 1 by 1)")
    e1, e2 = read_wear(runs[0], steps), read_wear(runs[1], steps)
    check(all(e1[t][1] == e2[t][1] for t in e1),
          f"impacts per triangle equal on 1 and 2 ranks ({sum(i for _, i in e1.values()):g})")
    worst = max(abs(e2[t][0] - e1[t][0]) / max(e1[t][0], 1e-18) for t in e1 if e1[t][0] > 0)
    check(worst < 1e-9, f"E_shear per triangle, 1 vs 2 ranks: largest difference {worst:.2e}")
    compare_states(read_dump(runs[0]), read_dump(runs[1]), 1e-9, "1 vs 2 ranks")


def check_restart(args):
    label, speed, angle, spin, g = SINGLE_CASES[3]
    s = single_sphere(speed, angle, spin)
    steps = STEPS_C // N_SUB
    split = 45  # contact from about global step 33 to 61
    straight = new_workdir("multirate_straight_")
    write_data(os.path.join(straight, "data.lmp"), [s], STRIP_BOX)
    run_erodem(args, straight, head() + body(STRIP, DT_C * N_SUB, g, N_SUB, every=steps)
               + tail(steps, True))
    w = new_workdir("multirate_restart_")
    write_data(os.path.join(w, "data.lmp"), [s], STRIP_BOX)
    first = head() + body(STRIP, DT_C * N_SUB, g, N_SUB, every=split) + (
        f"run {split}\nwrite_restart mid.restart\n")
    run_erodem(args, w, first)
    e_split = sum(e for e, _ in read_wear(w, split).values())
    check(e_split > 0, f"restart: the contact is under way at the split (E_shear {e_split:.3e} J)")
    second = head(restart="mid.restart") + body(STRIP, DT_C * N_SUB, g, N_SUB,
                                                every=steps) + tail(steps - split, True)
    run_erodem(args, w, second.replace(f"run {steps - split}", f"run {steps - split}"))
    a, b = read_dump(straight)[1], read_dump(w)[1]
    for k in ("vx", "vz", "omegay"):
        check(abs(a[k] - b[k]) <= 1e-9 * max(abs(a[k]), 1e-3),
              f"restart: {k} straight {a[k]:.12g}, restarted {b[k]:.12g}")
    ea = sum(e for e, _ in read_wear(straight, steps).values())
    eb = read_wear(w, steps)
    check(rel(sum(e for e, _ in eb.values()), ea) < 1e-9 and sum(i for _, i in eb.values()) == 1,
          f"restart: E_shear straight {ea:.12e}, restarted {sum(e for e, _ in eb.values()):.12e}"
          f" J; impacts {sum(i for _, i in eb.values()):g} (1)")
    bad = head(restart="mid.restart") + body(STRIP, DT_C * N_SUB, g, 25, every=steps) + tail(
        10, True)
    proc = run_erodem(args, w, bad, expect_fail=True)
    check(proc.returncode != 0 and "substeps 25 differs from the restart file's 50" in proc.stdout,
          "restart with another N refused: " + last_error(proc))


def last_error(proc):
    # LIGGGHTS' own lines ("ERROR: ...", "ERROR on proc N: ..."), not Open MPI's
    # "ORTE_ERROR_LOG" that a singleton's MPI_Abort sometimes appends
    lines = [l for l in (proc.stdout + proc.stderr).splitlines() if l.startswith("ERROR")]
    return lines[-1] if lines else "(no ERROR line)"


def check_errors(args):
    w = new_workdir("multirate_errors_")
    write_data(os.path.join(w, "data.lmp"), [single_sphere(1.0, 90.0, 0.0)], STRIP_BOX)
    dt = DT_C * N_SUB
    base = dict(mesh=STRIP, dt=dt, gravity=0.0, every=10)
    cases = [
        ("no wall", dict(integrator="fix integr all multirate substeps 5"),
         "fix multirate: keyword 'wall'"),
        ("no substeps", dict(integrator="fix integr all multirate wall wg"),
         "fix multirate: keyword 'substeps'"),
        ("unknown wall", dict(integrator="fix integr all multirate wall nowall substeps 5"),
         "wall 'nowall': no fix with this ID"),
        ("not a wall", dict(integrator="fix integr all multirate wall grav substeps 5"),
         "wall 'grav' is a fix gravity"),
        ("substeps 0", dict(integrator="fix integr all multirate wall wg substeps 0"),
         "substeps"),
        ("unknown keyword", dict(integrator="fix integr all multirate wall wg substeps 5 skin 1"),
         "'skin'"),
        ("also nve/sphere", dict(integrator="fix nve all nve/sphere\n"
                                            "fix integr all multirate wall wg substeps 5"),
         "also integrates these particles"),
        ("pair gran", dict(substeps=5, pair="pair_style gran model hooke/stiffness tangential "
                                            "history"), "pair_style none"),
        ("merge off", dict(substeps=5, wall_extra=" facet_merge_angle 0"), "facet_merge_angle 0"),
        ("before gravity", dict(integrator="", before_grav="fix integr all multirate wall wg "
                                                          "substeps 5\n"),
         "is defined after this fix"),
        ("a_max", dict(integrator="fix integr all multirate wall wg substeps 5 a_max 1",
                       gravity=9.81), "above a_max"),
    ]
    for label, kw, expected in cases:
        opts = dict(base, **kw)
        script = head() + body(**opts) + "run 10\n"
        proc = run_erodem(args, w, script, expect_fail=True)
        err = last_error(proc)
        check(proc.returncode != 0 and expected in err, f"{label}: {err}")


CHECKS = {"single": check_single, "missed": check_missed, "mpi": check_mpi,
          "restart": check_restart, "errors": check_errors}


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("check", choices=sorted(CHECKS))
    p.add_argument("--erodem", required=True)
    p.add_argument("--mpirun", default="mpirun")
    args = p.parse_args()
    CHECKS[args.check](args)
    if failures:
        print("%d check(s) failed; work directories kept: %s" % (len(failures), " ".join(workdirs)))
        sys.exit(1)
    for w in workdirs:
        shutil.rmtree(w, ignore_errors=True)


if __name__ == "__main__":
    main()
