#!/usr/bin/python3
"""Checks of erodem's `fix wall/gran` facet-edge policy (liggghts_plugins/fix_wall_gran_facet_merge.*,
docs/fix_wall_gran.md), run by ctest.

A 150 um sand sphere (paper Table 1: k_n 2100 N/m, k_t 600 N/m, e 0.8, friction 0.3; the dem stage's
contact lines, dt = t_c/50) at 10 m/s, no gas, no gravity, on a small faceted pipe wall like the
generated one (facet_geometry.py: R = 20.5 mm, 32 facets around, alpha = 11.25 deg between
neighbouring normals) or on a genuine 90-degree corner. Contact time from the zero crossings of the
overlap with the faceted solid (computed here from the STL), restitution from the normal velocity,
E_shear from fix wear/siem.

  impacts   (a) a facet's interior, (b) the valley edge between two facets, (c) a vertex; normal and
            45 deg along the edge. (a) matches the damped oscillator (t_c, e; 1 %). (b) and (c)
            match (a) up to the facets' tilt against the path: contact time x 1/cos(alpha/2)
            (0.3 %), e^cos(alpha/2) (1 %), E_shear of the oblique impact within 4 % and of the normal
            one < 0.5 % of the oblique's; no kinetic energy gained. With facet_merge_angle 0 (the
            stock loop) the edge contact is 29 % shorter - what the policy removes.
  crossing  an oblique impact across the edge (30 and 60 deg, starting on either facet) and its
            mirror image give the same rebound to 1e-9 (the stock loop: different, through edge
            activity and the order of triangles); one contact; no energy gained.
  corner    a sphere driven at 45 deg into a 90-degree corner (floor + wall) bounces off both:
            each velocity component reverses with the analytic e (1 %), as with merging off.
  mpi       an edge impact whose sphere changes rank in mid-contact, so that the second half of the
            contact is on triangles that are ghosts on its new rank: 2 ranks equal 1 rank
            (velocity 1e-10, E_shear 1e-9).
  restart   the 45-degree edge impact split by write_restart/read_restart in mid-contact ends
            within 3x the velocity difference that LIGGGHTS' own restart leaves on a facet (~1e-5
            of the speed): the merged contact's history is LIGGGHTS' and is restored.
  stock     facet_merge_angle 0: thermo identical to Debian's liggghts on the edge impact.
  errors    bad facet_merge_angle values and the keyword on a primitive wall: one clear error each.
"""
import argparse
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile

import numpy as np

import facet_geometry as fg
from liggghts_log import MPI_ENV, thermo  # tests/plugins (PYTHONPATH of the ctest registration)

HERE = os.path.dirname(os.path.abspath(__file__))

DIAMETER, DENSITY = 150e-6, 2650.0          # m, kg/m3 (Table 1)
RADIUS = 0.5 * DIAMETER
MASS = DENSITY * math.pi / 6.0 * DIAMETER ** 3
KN, KT, E_REST, MU = 2100.0, 600.0, 0.8, 0.3  # N/m, N/m, -, - (Table 1; friction as the stage)
LN_E = math.log(E_REST)
ETA = -2.0 * LN_E * math.sqrt(MASS * KN / (LN_E ** 2 + math.pi ** 2))  # Ting & Corkum 1992
T_C = math.pi / math.sqrt(KN / MASS - (ETA / (2.0 * MASS)) ** 2)       # damped oscillator
DT = T_C / 50.0                              # the dem stage's step
SPEED = 10.0                                 # m/s
GAP_STEPS = 20.5                             # flight before contact (half a step: no knife edge)
PIPE_R, N_AROUND = 20.5e-3, 32               # the default pipe, 11.25 deg between facets
HALF_ALPHA = math.pi / N_AROUND
X_NODES = [-6e-3, -2e-3, 2e-3, 6e-3]          # axial corners: vertices on the bottom at x = +-2 mm
CYLINDER = fg.faceted_cylinder(PIPE_R, N_AROUND, X_NODES)
CORNER = fg.corner_walls(4e-3)
BOTTOM = np.array([0.0, 0.0, -PIPE_R])
UP = np.array([0.0, 0.0, 1.0])

failures = []
workdirs = []


def check(ok, message):
    print(("ok   " if ok else "FAIL ") + message)
    if not ok:
        failures.append(message)


def rel(a, b):
    return abs(a - b) / max(abs(b), 1e-300)


SCRIPT = """atom_style granular
atom_modify map array
boundary f f f
newton off
communicate single vel yes
units si
processors {procs} 1 1
{start}
neighbor 0.001 bin
neigh_modify delay 0
fix m1 all property/global kn peratomtypepair 2 {kn!r} {kn!r} {kn!r} {kn!r}
fix m2 all property/global kt peratomtypepair 2 {kt!r} {kt!r} {kt!r} {kt!r}
fix m3 all property/global gamman peratomtypepair 2 {g!r} {g!r} {g!r} {g!r}
fix m4 all property/global gammat peratomtypepair 2 0.0 0.0 0.0 0.0
fix m5 all property/global coefficientFriction peratomtypepair 2 {mu!r} {mu!r} {mu!r} {mu!r}
pair_style gran model hooke/stiffness tangential history
pair_coeff * *
timestep {dt!r}
fix wall all mesh/surface file wall.stl type 2
fix walls all wall/gran model hooke/stiffness tangential history mesh n_meshes 1 meshes wall{wallkw}
{wear}fix integr all nve/sphere
variable t equal time
variable x1 equal x[1]
variable y1 equal y[1]
variable z1 equal z[1]
variable u1 equal vx[1]
variable v1 equal vy[1]
variable w1 equal vz[1]
fix hist all print 1 "${{t}} ${{x1}} ${{y1}} ${{z1}} ${{u1}} ${{v1}} ${{w1}}" file {hist} screen no
thermo_style custom step atoms v_x1 v_y1 v_z1 v_u1 v_v1 v_w1
thermo_modify format float %22.15e
thermo 10
run {steps}
{tail}"""

WEAR = "fix wear all wear/siem mesh wall flow_pressure 1e9 k 4.0 file wear_*.csv every {steps}\n"


def run(args, triangles, pos, vel, steps, wallkw="", procs=1, exe=None, wear=True, box=None,
        tail="", start=None, expect_fail=False, workdir=None):
    """One sphere; returns (workdir, t, x [n,3], v [n,3], E_shear total or None, process)."""
    workdir = workdir or tempfile.mkdtemp(prefix="facet_edges_")
    workdirs.append(workdir)
    fg.write_stl(os.path.join(workdir, "wall.stl"), triangles)
    lo, hi = box or ((-0.008, -0.022, -0.022), (0.008, 0.022, 0.022))
    with open(os.path.join(workdir, "data.lmp"), "w") as f:
        f.write(f"facet edge test sphere\n\n1 atoms\n2 atom types\n{lo[0]!r} {hi[0]!r} xlo xhi\n"
                f"{lo[1]!r} {hi[1]!r} ylo yhi\n{lo[2]!r} {hi[2]!r} zlo zhi\n\nAtoms\n\n"
                f"1 1 {DIAMETER!r} {DENSITY!r} {pos[0]!r} {pos[1]!r} {pos[2]!r}\n\nVelocities\n\n"
                f"1 {vel[0]!r} {vel[1]!r} {vel[2]!r} 0 0 0\n")
    script = SCRIPT.format(procs=procs, start=start or "read_data data.lmp", kn=KN, kt=KT,
                           g=ETA / MASS, mu=MU, dt=DT, wallkw=wallkw,
                           wear=WEAR.format(steps=steps) if wear else "", hist="hist.txt",
                           steps=steps, tail=tail)
    with open(os.path.join(workdir, "in.case"), "w") as f:
        f.write(script)
    cmd = [exe or args.erodem, "-in", "in.case", "-log", "log.case", "-echo", "screen"]
    if procs > 1:
        cmd = [args.mpirun, "-np", str(procs)] + cmd
    proc = subprocess.run(cmd, cwd=workdir, env=dict(os.environ, **MPI_ENV), capture_output=True,
                          text=True, errors="replace", timeout=300)
    if expect_fail:
        return workdir, None, None, None, None, proc
    if proc.returncode != 0:
        sys.exit("FAIL: erodem exited %d in %s\n%s%s" % (proc.returncode, workdir,
                                                        proc.stdout[-3000:], proc.stderr[-3000:]))
    h = np.loadtxt(os.path.join(workdir, "hist.txt"), ndmin=2)
    e_shear = energy(os.path.join(workdir, f"wear_{steps}.csv")) if wear else None
    return workdir, h[:, 0], h[:, 1:4], h[:, 4:7], e_shear, proc


def energy(path):
    rows = [l.strip() for l in open(path) if l.strip() and not l.startswith("#")]
    col = rows[0].split(",").index("E_shear_J")
    return sum(float(r.split(",")[col]) for r in rows[1:])


def contact_window(t, x, triangles):
    """(contact time, number of separate contacts) from the overlap with the faceted solid."""
    ov = fg.overlap(x, RADIUS, triangles)
    inside = np.where(ov > 0)[0]
    if len(inside) < 10:
        return 0.0, 0
    a, b = inside[0], inside[-1]
    t0 = t[a - 1] + (t[a] - t[a - 1]) * -ov[a - 1] / (ov[a] - ov[a - 1])
    t1 = t[b] + (t[b + 1] - t[b]) * ov[b] / (ov[b] - ov[b + 1])
    return t1 - t0, 1 + int(np.count_nonzero(np.diff(inside) > 1))


def shot(target, normal, vel):
    """Start position from which the sphere, flying with vel, touches the wall point `target`
    (unit normal `normal` into the pipe) after GAP_STEPS steps."""
    return target + normal * RADIUS - np.asarray(vel) * GAP_STEPS * DT


def interior_facet():
    """Centroid and unit normal (into the pipe) of a triangle of the facet beside the bottom."""
    tri = CYLINDER[2 * (0 * (len(X_NODES) - 1) + 1)]  # facet k = 0, middle axial segment
    c = tri.mean(axis=0)
    n = np.cross(tri[1] - tri[0], tri[2] - tri[0])
    n /= np.linalg.norm(n)
    return c, (n if n @ c < 0 else -n)


def impact(args, target, normal, oblique_deg, tangent, wallkw="", **kw):
    vel = SPEED * (-math.cos(math.radians(oblique_deg)) * normal +
                   math.sin(math.radians(oblique_deg)) * np.asarray(tangent))
    steps = int(2 * GAP_STEPS + 3 * 50)
    wd, t, x, v, es, _ = run(args, CYLINDER, shot(target, normal, vel), vel, steps, wallkw, **kw)
    tc, n_contacts = contact_window(t, x, CYLINDER)
    e = -(v[-1] @ normal) / (v[0] @ normal)
    return {"tc": tc, "contacts": n_contacts, "e": e, "v": v[-1], "v0": v[0], "E": es,
            "ke_ratio": (v[-1] @ v[-1]) / (v[0] @ v[0]), "t": t, "x": x}


# --- checks ----------------------------------------------------------------------------------

def check_impacts(args):
    c_int, n_int = interior_facet()
    along = np.array([1.0, 0.0, 0.0])  # the edge's direction (pipe axis)
    targets = {"interior": (c_int, n_int), "edge": (BOTTOM + [0.5e-3, 0, 0], UP),
               "vertex": (BOTTOM + [2e-3, 0, 0], UP)}
    res = {(name, obl): impact(args, p, n, obl, along) for name, (p, n) in targets.items()
           for obl in (0.0, 45.0)}
    a0, a45 = res[("interior", 0.0)], res[("interior", 45.0)]
    check(rel(a0["tc"], T_C) < 0.01 and rel(a0["e"], E_REST) < 0.01,
          f"interior, normal: t_c {a0['tc']:.5e} s vs {T_C:.5e} s (damped oscillator), e "
          f"{a0['e']:.5f} vs {E_REST}")
    check(a45["E"] > 0, f"interior, 45 deg: E_shear {a45['E']:.5e} J")
    tilt = 1.0 / math.cos(HALF_ALPHA)
    e_tilt = E_REST ** math.cos(HALF_ALPHA) / E_REST
    for name in ("edge", "vertex"):
        for obl in (0.0, 45.0):
            r, a = res[(name, obl)], res[("interior", obl)]
            label = f"{name}, {obl:g} deg"
            check(r["contacts"] == 1 and abs(r["tc"] / a["tc"] / tilt - 1.0) < 0.003,
                  f"{label}: contact {r['tc']:.5e} s = interior x {r['tc'] / a['tc']:.5f} "
                  f"(1/cos(alpha/2) = {tilt:.5f}, 0.3 %)")
            check(abs(r["e"] / a["e"] / e_tilt - 1.0) < 0.01,
                  f"{label}: e {r['e']:.5f} vs interior {a['e']:.5f} x {e_tilt:.5f} (1 %)")
            check(r["ke_ratio"] <= 1.0, f"{label}: kinetic energy after/before {r['ke_ratio']:.4f}")
        r = res[(name, 45.0)]
        check(rel(r["E"], a45["E"]) < 0.04,
              f"{name}, 45 deg: E_shear {r['E']:.5e} J vs interior {a45['E']:.5e} J "
              f"({rel(r['E'], a45['E']):.2%}, 4 % allowed)")
        check(abs(r["v"][0] / a45["v"][0] - 1.0) < 0.03,
              f"{name}, 45 deg: tangential rebound {r['v'][0]:.4f} vs interior "
              f"{a45['v'][0]:.4f} m/s (3 %)")
        r0 = res[(name, 0.0)]
        check(r0["E"] < 0.005 * a45["E"],
              f"{name}, normal: E_shear {r0['E']:.3e} J < 0.5 % of the oblique impact's")
    stock = impact(args, BOTTOM + [0.5e-3, 0, 0], UP, 0.0, along, wallkw=" facet_merge_angle 0")
    check(stock["tc"] < 0.75 * a0["tc"] and stock["e"] < 0.75,
          f"facet_merge_angle 0 (stock): edge contact {stock['tc']:.5e} s, e {stock['e']:.5f} "
          "(two facets resolved: stiffer)")


def check_crossing(args):
    along_y = np.array([0.0, 1.0, 0.0])
    for obl in (30.0, 60.0):
        for aim in (0.0, -10e-6, -20e-6):
            fwd = impact(args, BOTTOM + [0.5e-3, aim, 0], UP, obl, along_y)
            mirror = impact(args, BOTTOM + [0.5e-3, -aim, 0], UP, obl, -along_y)
            mv = mirror["v"] * [1, -1, 1]
            label = f"crossing at {obl:g} deg, aimed {aim * 1e6:+.0f} um from the edge"
            check(np.max(np.abs(fwd["v"] - mv)) < 1e-9 * SPEED and rel(mirror["E"], fwd["E"]) < 1e-9,
                  f"{label}: mirror image rebounds alike (v {fwd['v'][1]:.6f} / "
                  f"{mv[1]:.6f} m/s, E_shear {fwd['E']:.6e} / {mirror['E']:.6e} J)")
            check(fwd["contacts"] == 1 and fwd["ke_ratio"] <= 1.0,
                  f"{label}: one contact, kinetic energy after/before {fwd['ke_ratio']:.4f}")


def check_corner(args):
    # corner along y at x = z = 0; the sphere comes in along (-1, 0, -1)/sqrt 2 and touches
    # both walls at the same step
    vel = SPEED * np.array([-1.0, 0.0, -1.0]) / math.sqrt(2.0)
    pos = np.array([RADIUS, 0.0, RADIUS]) - vel * GAP_STEPS * DT
    steps = int(2 * GAP_STEPS + 3 * 50)
    box = ((-0.001, -0.003, -0.001), (0.005, 0.003, 0.005))
    out = {}
    for kw in ("", " facet_merge_angle 0"):
        _, t, x, v, es, _ = run(args, CORNER, pos, vel, steps, kw, box=box)
        out[kw] = v[-1]
        ex, ez = -v[-1][0] / vel[0], -v[-1][2] / vel[2]
        label = "90-degree corner" + (" (merging off)" if kw else "")
        check(rel(ex, E_REST) < 0.01 and rel(ez, E_REST) < 0.01,
              f"{label}: each wall returns its component with e: {ex:.5f} (x), {ez:.5f} (z) vs "
              f"{E_REST} (damped oscillator)")
        check(v[-1] @ v[-1] <= vel @ vel, f"{label}: no energy gained "
              f"({(v[-1] @ v[-1]) / (vel @ vel):.4f} of the kinetic energy)")
    check(np.max(np.abs(out[""] - out[" facet_merge_angle 0"])) < 1e-12 * SPEED,
          "90-degree corner: the same with and without merging (90 deg > the merge angle)")


def edge_run(args, procs):
    # 45 degrees along -x onto the bottom edge: starts at x = -0.977 mm, on rank 1 of a 2-rank
    # split at x = -1 mm, and crosses to rank 0 in mid-contact. The facets it presses on (axial
    # segment [-1.5, 2] mm of check_mpi's mesh) have their triangle centroids at x > -1 mm:
    # owned by rank 1, ghosts on rank 0, where the second half of the contact is computed.
    along = np.array([-1.0, 0.0, 0.0])
    vel = SPEED * (-math.cos(math.radians(45)) * UP + math.sin(math.radians(45)) * along)
    target = BOTTOM + [-0.99e-3, 0, 0]
    box = ((-0.007, -0.022, -0.022), (0.005, 0.022, 0.022))  # 2 ranks: split at x = -1 mm
    steps = int(2 * GAP_STEPS + 3 * 50)
    return run(args, CYLINDER, shot(target, UP, vel), vel, steps, procs=procs, box=box)


def check_mpi(args):
    X = [-6e-3, -1.5e-3, 2e-3, 6e-3]  # see edge_run: the touched triangles are owned by rank 1
    global CYLINDER
    saved, CYLINDER = CYLINDER, fg.faceted_cylinder(PIPE_R, N_AROUND, X)
    try:
        _, t1, x1, v1, e1, _ = edge_run(args, 1)
        _, t2, x2, v2, e2, p2 = edge_run(args, 2)
    finally:
        CYLINDER = saved
    check("2 by 1 by 1 MPI processor grid" in p2.stdout, "2 ranks along x")
    check(np.max(np.abs(v2 - v1)) < 1e-10 * SPEED and rel(e2, e1) < 1e-9,
          f"2 ranks = 1 rank: velocity difference {np.max(np.abs(v2 - v1)):.2e} m/s, E_shear "
          f"{e2:.9e} / {e1:.9e} J")
    check(x1[0, 0] > -1e-3 and x1[-1, 0] < -1e-3,
          f"the sphere changed rank in contact (x {x1[0, 0] * 1e3:.3f} -> {x1[-1, 0] * 1e3:.3f} mm)")


def restart_error(args, target, normal, wallkw):
    """Largest velocity difference between a straight run and the same run split by
    write_restart / read_restart half-way through the contact of a 45-degree impact."""
    vel = SPEED * (-math.cos(math.radians(45)) * normal + math.sin(math.radians(45)) *
                   np.array([-1.0, 0.0, 0.0]))
    steps = int(2 * GAP_STEPS + 3 * 50)
    pos = shot(target, normal, vel)
    _, t, x, v, e, _ = run(args, CYLINDER, pos, vel, steps, wallkw)
    split = int(np.where(fg.overlap(x, RADIUS, CYLINDER) > 0)[0][0]) + 25
    wd = tempfile.mkdtemp(prefix="facet_edges_restart_")
    run(args, CYLINDER, pos, vel, split, wallkw, tail="write_restart mid.restart\n", workdir=wd)
    _, _, _, v2, _, _ = run(args, CYLINDER, pos, vel, steps - split, wallkw, workdir=wd,
                            start="read_restart mid.restart")
    return float(np.max(np.abs(v2[-1] - v[-1])))


def check_restart(args):
    # LIGGGHTS' own restart in mid-contact is not exact (~1e-5 of the speed on a plain facet,
    # stock loop; the restarted run's setup force pass): the merged contact at an edge, whose
    # history is LIGGGHTS' contact history too, must come back as well as that. Losing the
    # tangential spring at the split would change the rebound by percents.
    c_int, n_int = interior_facet()
    stock = restart_error(args, c_int, n_int, " facet_merge_angle 0")
    edge = restart_error(args, BOTTOM + [-0.99e-3, 0, 0], UP, "")
    check(stock < 1e-4 * SPEED and edge < 3.0 * stock,
          f"restart in mid-contact: edge (merged) run within {edge:.2e} m/s of the straight run; "
          f"a facet's (stock loop) within {stock:.2e} m/s")


def check_stock(args):
    vel = SPEED * -UP
    pos = shot(BOTTOM + [0.5e-3, 0, 0], UP, vel)
    rows = {}
    for name, exe in (("erodem", args.erodem), ("liggghts", args.liggghts)):
        wd, *_ = run(args, CYLINDER, pos, vel, 100, " facet_merge_angle 0" if name == "erodem"
                     else "", exe=exe, wear=False)
        rows[name] = thermo(os.path.join(wd, "log.case"))[1]
    moved = rows["liggghts"][0][7] != rows["liggghts"][-1][7]
    check(moved and rows["erodem"] == rows["liggghts"],
          f"facet_merge_angle 0: {len(rows['erodem'])} thermo rows identical to liggghts "
          f"(vz {rows['liggghts'][0][7]:.4f} -> {rows['liggghts'][-1][7]:.4f} m/s)")


def check_errors(args):
    vel = SPEED * -UP
    pos = shot(BOTTOM, UP, vel)
    cases = [(" facet_merge_angle abc", "facet_merge_angle needs a number, got 'abc'"),
             (" facet_merge_angle", "facet_merge_angle needs a number, got ''"),
             (" facet_merge_angle -1", "facet_merge_angle -1 is out of range"),
             (" facet_merge_angle 90", "facet_merge_angle 90 is out of range")]
    for kw, expected in cases:
        *_, proc = run(args, CYLINDER, pos, vel, 10, kw, expect_fail=True, wear=False)
        out = proc.stdout + proc.stderr
        check(proc.returncode != 0 and expected in out and "allowed: 0 (off" in out,
              f"`{kw.strip()}`: error '{expected} ... allowed: ...'")
    wd = tempfile.mkdtemp(prefix="facet_edges_prim_")
    workdirs.append(wd)
    with open(os.path.join(wd, "in.case"), "w") as f:
        f.write("atom_style granular\nunits si\nregion b block 0 1 0 1 0 1\ncreate_box 1 b\n"
                "fix m1 all property/global kn peratomtypepair 1 1.0\n"
                "fix m2 all property/global kt peratomtypepair 1 1.0\n"
                "fix m3 all property/global gamman peratomtypepair 1 1.0\n"
                "fix m4 all property/global gammat peratomtypepair 1 1.0\n"
                "pair_style gran model hooke/stiffness\npair_coeff * *\n"
                "fix w all wall/gran model hooke/stiffness primitive type 1 zplane 0.0 "
                "facet_merge_angle 30\n")
    proc = subprocess.run([args.erodem, "-in", "in.case", "-log", "none"], cwd=wd,
                          env=dict(os.environ, **MPI_ENV), capture_output=True, text=True,
                          errors="replace", timeout=60)
    check(proc.returncode != 0 and "applies to mesh walls" in proc.stdout + proc.stderr,
          "facet_merge_angle on a primitive wall: error 'applies to mesh walls'")


CHECKS = {"impacts": check_impacts, "crossing": check_crossing, "corner": check_corner,
          "mpi": check_mpi, "restart": check_restart, "stock": check_stock, "errors": check_errors}


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("check", choices=sorted(CHECKS))
    p.add_argument("--erodem", required=True)
    p.add_argument("--liggghts", default="/usr/bin/liggghts")
    p.add_argument("--mpirun", default="mpirun")
    args = p.parse_args()
    args.erodem = os.path.abspath(args.erodem)
    CHECKS[args.check](args)
    if failures:
        print(f"{len(failures)} check(s) failed; work directories kept: {' '.join(workdirs)}")
        sys.exit(1)
    for d in workdirs:
        shutil.rmtree(d, ignore_errors=True)


if __name__ == "__main__":
    main()
