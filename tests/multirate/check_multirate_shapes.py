#!/usr/bin/python3
"""Checks of `fix multirate` with coarse-grain parcels and superquadrics (liggghts_plugins/
fix_multirate.*, multirate_rotation.*; docs/fix_multirate.md), by ctest.

Each case runs the fixed path (timestep dt_c, fix nve/sphere or nve/superquadric, fix wall/gran's
own force pass) and the multirate path (timestep N dt_c, fix multirate substeps N) on the same
input and compares them, or compares with an independent integration of the same contact law
(tests/plugins/wear_siem/reference_contact.py for spheres, reference_impact of
tests/plugins/superquadric_wall_checks.py for ellipsoids: neither uses erodem's code).

  parcel          `coarsegraining 2`: a parcel (original 0.5 mm, parcel radius 1 mm) fired at the
                  strip wall at the four speeds, angles and spins of check_multirate.py's single
                  check: rebound velocity, spin, E_shear and the impacts file's row (weight
                  alpha^3 = 8, speed, angle, time) equal to the fixed path within 1e-6; rebound
                  and E_shear against the reference integration of the parcel's law (k alpha,
                  gamma / alpha per unit mass: docs/command_coarsegraining.md) within 1 %.
  parcel_box      60 parcels on random ballistic paths in the closed box (3 ms): impacts per
                  triangle equal to the fixed path, E_shear per triangle and final states within
                  1e-6, weight 8 on every impact row.
  ellipsoid       a triaxial ellipsoid (0.6 x 0.4 x 0.25 mm) at a flat mesh wall at four
                  orientations, speeds and spins (the tilted ones land on one end and rock onto
                  the other: two impacts), sub-stepped from the start until its bounding sphere
                  clears the wall, then long steps: rebound velocity and angular momentum (both
                  exactly conserved in the free flight that follows), E_shear and impacts equal to
                  the fixed path within 1e-6; omega and the orientation within 1e-4 (the long
                  steps rotate the body by splitting steps of up to Dt where the fixed path takes
                  N: measured up to 1.8e-7); v, omega against the independent rigid-body
                  integration within the tolerance of superquadric_wall_checks.py (2e-3 of |v0|,
                  5e-3 of omega), E_shear within 2 % (measured 0 - 1.1 %: the rocking second
                  impact doubles the discretisation's 0.5 % of the single impact).
  ellipsoid_box   30 ellipsoids of random orientation and spin on random paths in the box (3 ms):
                  41 impacts, the same per triangle as the fixed path; total E_shear within 1e-3
                  (measured 2.7e-5), per triangle within 1e-2 (measured 9.1e-4: the long steps'
                  free rotation changes the orientation at the next impact slightly, and an
                  ellipsoid's impact depends sharply on it).
"""
import argparse
import math
import os
import random
import shutil
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
import check_multirate as cm  # noqa: E402  (beside this script: scripts, dumps, wear files, checks)
import reference_contact as ref  # noqa: E402  (tests/plugins/wear_siem, on PYTHONPATH)
import superquadric_wall_checks as sqw  # noqa: E402  (tests/plugins, on PYTHONPATH)

check = cm.check

# --- parcels ---------------------------------------------------------------------------------------

ALPHA = 2.0
R_ORIG = cm.RADIUS / ALPHA                                   # the original's radius [m]
M_ORIG = cm.DENSITY * 4.0 / 3.0 * math.pi * R_ORIG ** 3
GAMMA_ORIG = ref.damping_per_mass(cm.E_REST, cm.KN, M_ORIG)  # the originals' law (e = 0.8)


def parcel_script(procs, mesh, dt, gravity, substeps, every, steps):
    """check_multirate.py's case with `coarsegraining 2` first and the originals' law; the data
    file holds the parcels (read_data sizes are the parcels': docs/command_coarsegraining.md)."""
    body = cm.body(mesh, dt, gravity, substeps, every=every).replace(
        f"gamman peratomtypepair 1 {cm.GAMMA_N!r}", f"gamman peratomtypepair 1 {GAMMA_ORIG!r}")
    body = body.replace(f"file wear_*.csv every {every}\n",
                        f"file wear_*.csv every {every} impacts imp_*.csv\n")
    return "coarsegraining 2\n" + cm.head(procs) + body + cm.tail(steps, substeps is not None)


def run_parcel_pair(args, spheres, box, mesh, dt_c, n, steps_c, gravity=0.0, tag="parcel"):
    out = []
    for substeps in (None, n):
        w = cm.new_workdir(f"multirate_{tag}_")
        cm.write_data(os.path.join(w, "data.lmp"), spheres, box)
        dt = dt_c if substeps is None else dt_c * n
        steps = steps_c if substeps is None else steps_c // n
        cm.run_erodem(args, w, parcel_script(1, mesh, dt, gravity, substeps, steps, steps))
        out.append((w, steps))
    return out


def read_impacts(workdir, step):
    rows, header = [], None
    with open(os.path.join(workdir, "imp_%d.csv" % step)) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            words = line.strip().split(",")
            if header is None:
                header = words
                continue
            rows.append(dict(zip(header, map(float, words))))
    return rows


def compare_impacts(fixed, multi, label):
    keys = ("time_s", "tri", "speed_m_s", "angle_deg", "radius_m", "weight")
    fixed = sorted(fixed, key=lambda r: (r["particle"], r["time_s"]))
    multi = sorted(multi, key=lambda r: (r["particle"], r["time_s"]))
    same = len(fixed) == len(multi) > 0 and all(
        abs(a[k] - b[k]) <= 1e-6 * max(abs(a[k]), 1e-12) for a, b in zip(fixed, multi) for k in keys)
    weights = {r["weight"] for r in multi}
    check(same and weights == {ALPHA ** 3},
          f"{label}: {len(multi)} impact rows (fixed {len(fixed)}) equal in time, triangle, speed, "
          f"angle, radius, weight (1e-6); weights {sorted(weights)} (alpha^3 = {ALPHA ** 3:g})")


# The first contact should not begin at a gap of rounding size (a step that ends exactly at the
# wall): a gap that is no whole number of steps at any of the cases' normal speeds.
PARCEL_GAP0 = 1.2345e-5  # m


def check_parcel(args):
    for label, speed, angle, spin, g in cm.SINGLE_CASES:
        s = list(cm.single_sphere(speed, angle, spin))
        s[2] = cm.RADIUS + PARCEL_GAP0
        (wf, nf), (wm, nm) = run_parcel_pair(args, [s], cm.STRIP_BOX, cm.STRIP, 2 * cm.DT_C,
                                             cm.N_SUB, cm.STEPS_C, g)
        label = "parcel " + label
        a, b = cm.read_dump(wf)[1], cm.read_dump(wm)[1]
        check(abs(b["mass"] - cm.MASS) < 1e-12 * cm.MASS,
              f"{label}: parcel mass {b['mass']:.6e} kg = alpha^3 m_original {cm.MASS:.6e}")
        ef, em = cm.read_wear(wf, nf), cm.read_wear(wm, nm)
        e_fixed = sum(e for e, _ in ef.values())
        e_multi = sum(e for e, _ in em.values())
        for k in ("vx", "vz", "omegay"):
            scale = speed if k != "omegay" else speed / cm.RADIUS
            check(abs(a[k] - b[k]) <= 1e-6 * max(abs(a[k]), 1e-3 * scale),
                  f"{label}: {k} fixed {a[k]:.12g}, multirate {b[k]:.12g} (1e-6)")
        check(abs(e_multi - e_fixed) <= 1e-6 * max(e_fixed, 1e-18) and (e_fixed > 0 or angle == 90),
              f"{label}: E_shear fixed {e_fixed:.12e}, multirate {e_multi:.12e} J (1e-6)")
        compare_impacts(read_impacts(wf, nf), read_impacts(wm, nm), label)
        long_, sub, fixed_ps, taken = cm.multirate_counts(wm)
        check(long_ > 0 and sub > 0, f"{label}: {long_:g} long steps, {sub:g} sub-stepped")
        # The parcel's own law: k alpha, gamma_n / alpha per unit mass (cg_contact_law).
        r = ref.simulate([0.0, 0.0, s[2]], list(s[3:6]), list(s[6:9]), cm.RADIUS, cm.DENSITY,
                         ALPHA * cm.KN, ALPHA * cm.KT, GAMMA_ORIG / ALPHA, cm.MU,
                         cm.STEPS_C * 2 * cm.DT_C, 2e-9, gravity=g)
        for k, rv in (("vx", r["v"][0]), ("vz", r["v"][2]), ("omegay", r["w"][1])):
            scale = speed if k != "omegay" else speed / cm.RADIUS
            check(abs(b[k] - rv) <= 0.01 * max(abs(rv), 0.02 * scale),
                  f"{label}: {k} multirate {b[k]:.6g}, reference (parcel law) {rv:.6g} (1 %)")
        floor = 1e-12 * 0.5 * cm.MASS * speed ** 2
        check(abs(e_multi - r["E_shear"]) <= max(0.01 * r["E_shear"], floor),
              f"{label}: E_shear multirate {e_multi:.6e}, reference {r['E_shear']:.6e} J (1 %)")


def check_parcel_box(args):
    w0 = cm.new_workdir("multirate_boxmesh_")
    mesh = os.path.join(w0, "box.stl")
    cm.write_box_stl(mesh)
    (wf, nf), (wm, nm) = run_parcel_pair(args, cm.box_spheres(), cm.CUBE_BOX, mesh, cm.BOX_DT_C,
                                         cm.BOX_N, cm.BOX_STEPS_C, tag="parcelbox")
    ef, em = cm.read_wear(wf, nf), cm.read_wear(wm, nm)
    total_f = sum(i for _, i in ef.values())
    total_m = sum(i for _, i in em.values())
    check(total_f > 100 and all(ef[t][1] == em[t][1] for t in ef),
          f"parcel box: impacts per triangle equal: fixed {total_f:g}, multirate {total_m:g}")
    worst = max(abs(em[t][0] - ef[t][0]) / max(ef[t][0], 1e-18) for t in ef if ef[t][0] > 0)
    check(worst < 1e-6, f"parcel box: E_shear per triangle, largest relative difference "
          f"{worst:.2e} (1e-6)")
    cm.compare_states(cm.read_dump(wf), cm.read_dump(wm), 1e-6, "parcel box, 60 random paths")
    weights = {r["weight"] for r in read_impacts(wm, nm)}
    check(weights == {ALPHA ** 3}, f"parcel box: impact weights {sorted(weights)} (alpha^3)")


# --- ellipsoids ------------------------------------------------------------------------------------

AXES = (6e-4, 4e-4, 2.5e-4)
SQ_KN, SQ_KT, SQ_MU, SQ_E = 2.0e4, 1.5e4, 0.3, 0.7
SQ_DT_C = 1e-7          # the contact lasts ~ pi sqrt(m/kn) = 1.8e-5 s = 176 steps
SQ_N = 50
SQ_STEPS_C = 8000       # 0.8 ms: contact, then the bounding sphere clears the wall
SQ_COLUMNS = sqw.COLUMNS + ["quat1", "quat2", "quat3", "quat4", "angmomx", "angmomy", "angmomz"]
SQ_CASES = [
    # label, orientation (axis, angle deg) or None, v0 [m/s], omega0 [1/s]; each starts 1 um
    # above the wall, its bounding sphere already across it (sub-stepped until it clears)
    ("centred normal 1 m/s", None, (0.0, 0.0, -1.0), (0, 0, 0)),
    ("tilted 30 deg normal 1.5 m/s", ((1, 0, 0), 30.0), (0.0, 0.0, -1.5), (0, 0, 0)),
    ("tilted 20 deg oblique", ((1, 1, 0), 20.0), (0.4, -0.2, -1.5), (0, 0, 0)),
    ("spinning oblique", ((0, 1, 2), 15.0), (-0.3, 0.4, -1.5), (400.0, -200.0, 900.0)),
]


def sq_lowest(quat):
    R = sqw.rotation(quat)
    d = R.T @ np.array([0.0, 0.0, -1.0])
    a2 = np.asarray(AXES) ** 2
    return -(R @ (a2 * d / math.sqrt(np.dot(a2 * d, d))))[2]


def sq_script(lines_particles, mesh, dt, substeps, steps, gravity, name, box=None, kn=SQ_KN):
    m = sqw.ellipsoid_mass(*AXES)
    lines = sqw.header("superquadric", **({"box": box} if box else {}))
    lines += sqw.hooke_props(kn, kn * SQ_KT / SQ_KN, sqw.damping_per_mass(SQ_E, kn, m), SQ_MU)
    lines += lines_particles
    lines += [f"fix wall all mesh/surface file {mesh} type 2",
              "fix wg all wall/gran model hooke/stiffness tangential history surface superquadric "
              "mesh n_meshes 1 meshes wall",
              f"fix grav all gravity {gravity!r} vector 0 0 -1",
              f"fix wear all wear/siem mesh wall flow_pressure 1e9 k 4 file wear_{name}_*.csv "
              f"every {steps}"]
    lines.append("fix integr all nve/superquadric" if substeps is None else
                 f"fix integr all multirate wall wg substeps {substeps}")
    lines += [f"timestep {dt!r}"] + sqw.dump_lines(steps, name, SQ_COLUMNS) + [f"run {steps}"]
    return "\n".join(lines) + "\n"


def run_sq_pair(args, particles, mesh, gravity, steps_c, tag, box=None, kn=SQ_KN):
    """(fixed frame, multirate frame, fixed wear, multirate wear, multirate workdir)."""
    out = []
    for substeps in (None, SQ_N):
        w = cm.new_workdir(f"multirate_{tag}_")
        dt = SQ_DT_C if substeps is None else SQ_DT_C * SQ_N
        steps = steps_c if substeps is None else steps_c // SQ_N
        name = "fixed" if substeps is None else "multirate"
        sqw.run(args, w, sq_script(particles, mesh, dt, substeps, steps, gravity, name, box, kn),
                name)
        frame = sqw.read_dump(os.path.join(w, "dump." + name))[steps]
        wear = read_sq_wear(w, name, steps)
        out.append((frame, wear, w))
    return out


def read_sq_wear(workdir, name, step):
    out, header = {}, None
    for line in open(os.path.join(workdir, f"wear_{name}_{step}.csv")):
        if line.startswith("#") or not line.strip():
            continue
        words = line.strip().split(",")
        if header is None:
            header = words
            continue
        row = dict(zip(header, map(float, words)))
        out[int(row["tri"])] = (row["E_shear_J"], row["impacts"])
    return out


def multirate_counts_in(workdir, name):
    shutil.copy(os.path.join(workdir, "log." + name), os.path.join(workdir, "log.case"))
    return cm.multirate_counts(workdir)


def check_ellipsoid(args):
    w0 = cm.new_workdir("multirate_floor_")
    floor = os.path.join(w0, "floor.stl")
    sqw.write_stl(floor, sqw.flat_floor())
    m = sqw.ellipsoid_mass(*AXES)
    for label, orient, v0, w0_ in SQ_CASES:
        q = sqw.quat_axis_angle(*orient) if orient else (1.0, 0.0, 0.0, 0.0)
        x0 = (0.0013, -0.0004, sq_lowest(q) + 1e-6)
        particles = sqw.particle_lines(1, x0, shape=AXES, quat=q if orient else None, v=v0, w=w0_)
        (a, ef, _), (b, em, wm) = run_sq_pair(args, particles, floor, 0.0, SQ_STEPS_C, "sq")
        label = "ellipsoid " + label
        speed = float(np.linalg.norm(v0))
        l_scale = max(np.linalg.norm([a[k][0] for k in ("angmomx", "angmomy", "angmomz")]),
                      1e-3 * m * speed * min(AXES))
        for k in ("vx", "vy", "vz"):
            check(abs(a[k][0] - b[k][0]) <= 1e-6 * max(abs(a[k][0]), 1e-3 * speed),
                  f"{label}: {k} fixed {a[k][0]:.12g}, multirate {b[k][0]:.12g} (1e-6)")
        worst_l = max(abs(a[k][0] - b[k][0]) for k in ("angmomx", "angmomy", "angmomz")) / l_scale
        check(worst_l <= 1e-6, f"{label}: angular momentum fixed vs multirate, largest difference "
              f"{worst_l:.2e} of |L| (1e-6)")
        w_scale = max(np.linalg.norm([a[k][0] for k in ("omegax", "omegay", "omegaz")]),
                      1e-3 * speed / min(AXES))
        worst_w = max(abs(a[k][0] - b[k][0]) for k in ("omegax", "omegay", "omegaz")) / w_scale
        worst_q = max(abs(a[f"quat{k}"][0] - b[f"quat{k}"][0]) for k in range(1, 5))
        check(worst_w < 1e-4 and worst_q < 1e-4,
              f"{label}: omega fixed vs multirate {worst_w:.2e} of |omega|, quaternion "
              f"{worst_q:.2e} (1e-4: the long steps' rotation after the contact)")
        e_fixed = sum(e for e, _ in ef.values())
        e_multi = sum(e for e, _ in em.values())
        imp_f = sum(i for _, i in ef.values())
        imp_m = sum(i for _, i in em.values())
        e_kin = 0.5 * m * speed ** 2
        # A tilted body lands on one end and rocks onto the other: two impacts there.
        check(abs(e_multi - e_fixed) <= 1e-6 * max(e_fixed, 1e-9 * e_kin) and imp_f == imp_m >= 1,
              f"{label}: E_shear fixed {e_fixed:.12e}, multirate {e_multi:.12e} J (1e-6); "
              f"impacts {imp_f:g}, {imp_m:g} (equal)")
        long_, sub, fixed_ps, taken = multirate_counts_in(wm, "multirate")
        check(long_ > 0 and sub > 0, f"{label}: {long_:g} long steps, {sub:g} sub-stepped")
        v_ref, w_ref, e_ref = sqw.reference_impact(
            AXES, q, x0, v0, w0_, SQ_KN, SQ_KT, sqw.damping_per_mass(SQ_E, SQ_KN, m), SQ_MU,
            SQ_DT_C / 2, 2 * SQ_STEPS_C)
        v = np.array([b[k][0] for k in ("vx", "vy", "vz")])
        w = np.array([b[k][0] for k in ("omegax", "omegay", "omegaz")])
        dv = np.linalg.norm(v - v_ref) / speed
        dw = np.linalg.norm(w - w_ref) / max(np.linalg.norm(w_ref), speed / min(AXES) * 0.01)
        check(dv < 2e-3 and dw < 5e-3,
              f"{label}: multirate v {np.round(v, 5)} vs reference {np.round(v_ref, 5)} "
              f"(|dv|/|v0| {dv:.1e} < 2e-3), omega relative {dw:.1e} (< 5e-3)")
        check(abs(e_multi - e_ref) < 2e-2 * max(e_ref, 1e-3 * e_kin),
              f"{label}: E_shear multirate {e_multi:.4e} J vs reference {e_ref:.4e} J (2 %)")


BOX_KN = 2.0e5  # N/m: overlaps below 6 % of the smallest half-axis at 4 m/s; t_c = 110 dt_c


def box_ellipsoids(count=30, seed=777):
    rng = random.Random(seed)
    lines = []
    lim = cm.BOX_HALF - 1.5 * max(AXES)
    for i in range(1, count + 1):
        x = [rng.uniform(-lim, lim) for _ in range(3)]
        speed = rng.uniform(1.0, 4.0)
        d = [rng.gauss(0, 1) for _ in range(3)]
        n = math.sqrt(sum(c * c for c in d))
        v = [speed * c / n for c in d]
        w = [rng.uniform(-2000, 2000) for _ in range(3)]
        axis = [rng.gauss(0, 1) for _ in range(3)]
        q = sqw.quat_axis_angle(axis, rng.uniform(5.0, 175.0))
        lines += sqw.particle_lines(i, x, shape=AXES, quat=q, v=v, w=w)
    return lines


def check_ellipsoid_box(args):
    w0 = cm.new_workdir("multirate_boxmesh_")
    mesh = os.path.join(w0, "box.stl")
    cm.write_box_stl(mesh)
    box = tuple(c for pair in zip(*cm.CUBE_BOX) for c in pair)
    (a, ef, _), (b, em, wm) = run_sq_pair(args, box_ellipsoids(), mesh, 0.0, 30000, "sqbox", box,
                                           kn=BOX_KN)
    total_f = sum(i for _, i in ef.values())
    total_m = sum(i for _, i in em.values())
    check(total_f > 40 and all(ef[t][1] == em[t][1] for t in ef),
          f"ellipsoid box: impacts per triangle equal: fixed {total_f:g}, multirate {total_m:g}")
    e_f = sum(e for e, _ in ef.values())
    e_m = sum(e for e, _ in em.values())
    check(abs(e_m - e_f) < 1e-3 * e_f, f"ellipsoid box: total E_shear fixed {e_f:.6e}, "
          f"multirate {e_m:.6e} J (1e-3)")
    worst = max(abs(em[t][0] - ef[t][0]) / max(ef[t][0], 1e-18) for t in ef if ef[t][0] > 0)
    check(worst < 1e-2, f"ellipsoid box: E_shear per triangle, largest relative difference "
          f"{worst:.2e} (1e-2)")
    rotations = [l for l in open(os.path.join(wm, "log.multirate")) if "rotation in the long steps" in l]
    print("     " + (rotations[0].strip() if rotations else "(no rotation line)"))
    check(len(b["id"]) == len(a["id"]) == 30, f"ellipsoid box: {len(b['id'])} of 30 ellipsoids")
    long_, sub, fixed_ps, taken = multirate_counts_in(wm, "multirate")
    check(fixed_ps / taken > 3, f"ellipsoid box: particle-steps fixed {fixed_ps:g}, multirate "
          f"{taken:g} ({fixed_ps / taken:.1f}x fewer)")


CHECKS = {"parcel": check_parcel, "parcel_box": check_parcel_box, "ellipsoid": check_ellipsoid,
          "ellipsoid_box": check_ellipsoid_box}


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("check", choices=sorted(CHECKS))
    p.add_argument("--erodem", required=True)
    p.add_argument("--mpirun", default="mpirun")
    args = p.parse_args()
    CHECKS[args.check](args)
    if cm.failures:
        print("%d check(s) failed; work directories kept: %s"
              % (len(cm.failures), " ".join(cm.workdirs)))
        sys.exit(1)
    for w in cm.workdirs:
        shutil.rmtree(w, ignore_errors=True)


if __name__ == "__main__":
    main()
