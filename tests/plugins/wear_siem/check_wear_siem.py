#!/usr/bin/python3
"""Checks of `fix wear/siem` (liggghts_plugins/fix_wear_siem.*, docs/fix_wear_siem.md), by ctest.

Every case runs erodem on spheres of 2 mm (2500 kg/m3) hitting the flat 8-triangle strip strip.stl
(z = 0, normal +z) with `fix wall/gran model hooke/stiffness tangential history`, no gas, and
compares with values obtained independently: reference_contact.py (the same linear
spring-dashpot + Coulomb law integrated on its own at a 10x finer step), analytic results
(restitution of the damped oscillator; Coulomb sliding under gravity), or another erodem run
(ranks, restart).

  oblique    E_shear of one oblique impact (sticking and gross-sliding cases) vs the reference, 1 %;
             W = E_shear/(k p) in the CSV and thermo; impacts = 1; unchanged when compute
             wall/gran/local re-evaluates the contacts or the mesh has LIGGGHTS' stress module;
             within 2 % at a 20x coarser step.
  normal     head-on impact: E_shear < 1e-12 J; rebound ratio = analytic e(gamma_n) within 1 %.
  conditions eq. 28's conditions: rolling without slip gives E_shear ~ 0 while sliding under
             gravity gives the analytic Coulomb work; a spinning sphere hitting head-on slips, but
             F_ct . v > 0 drops ~99 % of that slip work (as in the reference); after a particle
             leaves the wall E_shear stays; a sphere bouncing twice counts 2 impacts.
  touched    several spheres on chosen triangles: E_shear, W and impacts nonzero exactly on them;
             dump mesh/gran/VTK writes the siem_* fields with the CSV values.
  window     `start`: impacts before it count nothing, one under way at it counts its remaining
             shear energy but no impact; rate over [start, t]; two meshes in one fix (floor and
             roof), one CSV and one impacts file each, thermo totals over both.
  mpi        a row of impacts, mesh across the 2-rank boundary (one contact on a ghost triangle):
             per-triangle E_shear equal on 1 and 2 ranks within 1e-9, impacts identical; the
             2-rank mesh dump holds every triangle once; a sphere that changes rank in mid-contact
             keeps its contact state (one impact, same E_shear).
  restart    run split by write_restart/read_restart (contact under way at the split) equals the
             straight run per triangle within 1e-9 (E_shear) and exactly (impacts).
  lifecycle  `unfix` of the fix between runs and defining it again (also replacing it by ID):
             no crash, the wall keeps working, accumulation restarts from zero.
  errors     bad input: unknown mesh, missing/negative flow_pressure, mesh not used by wall/gran,
             unknown keyword, `impacts` without a value, without '*', without `every`, a
             keyword twice: one clear error line each (the keyword table's wording, naming the
             keyword, the bad value and what is allowed), the last line of the output, no crash.
  slide_edge a sphere sliding under gravity across the edge between two coplanar triangles in
             one contact: one impact; E_shear summed over the triangles = the analytic Coulomb
             work at every output, across the crossing; each triangle holds its share.
  two_facets a sphere in the valley of vgroove.stl touches two planes at once: each contact's
             E_shear vs the reference integrating both contacts (1 % at dt = 1e-8 s, 2 % at
             2e-7 s, where one force record per particle and mesh gave +6 %); one impact; the
             same on 2 ranks (rank change in mid-contact) and across a restart in mid-contact.
  impacts    `impacts PATTERN`: spheres fired at 30 and 60 deg (no gravity, so the velocity at
             first contact is the initial one): one row each with speed, normal and tangential
             speed and angle equal to the analytic values (1e-9), contact point on the strip
             plane, the first contact step at the analytic touch time, the triangle whose wear
             row counts the impact; an impact before `start` gives no row; rows per file add up
             to the wear CSV's impacts; disjoint windows.
  impacts_mpi   spheres hitting at staggered times on both sides of the 2-rank boundary (one on a
             ghost triangle, one crossing the boundary in flight, one in mid-contact): impacts
             files of 1 and 2 ranks identical line by line.
  impacts_restart  run split by write_restart/read_restart between two impacts files: the rows
             recorded before the split are carried by the restart file, files equal the
             straight run's.
"""
import argparse
import csv
import math
import os
import shutil
import subprocess
import sys
import tempfile

import reference_contact as ref

HERE = os.path.dirname(os.path.abspath(__file__))
from liggghts_log import MPI_ENV, thermo

MESH = os.path.join(HERE, "strip.stl")

# Particle and contact (kn/kt in the paper's ratio 2100:600, scaled up so that overlaps stay
# below 0.5 % of the radius and the lever arm is unambiguous).
RADIUS = 1.0e-3          # m
DENSITY = 2500.0         # kg/m3
MASS = DENSITY * 4.0 / 3.0 * math.pi * RADIUS ** 3
KN = 2.1e6               # N/m
KT = 6.0e5               # N/m
MU = 0.3                 # -
E_REST = 0.8             # -
GAMMA_N = ref.damping_per_mass(E_REST, KN, MASS)  # 1/s
DT = 1.0e-8              # s, ~1400 steps per contact
H_REF = 1.0e-9           # s, reference step
FLOW_PRESSURE = 1.0e9    # Pa
K_SIEM = 4.0
WALL_DENSITY = 2700.0    # kg/m3
GAP = 1.0e-7             # m, initial gap between sphere and wall
# Triangle centroids of strip.stl (x, y) [m], by global triangle id.
CENTROIDS = [(-0.025 + 0.01 * (i // 2) + (0.00667 if i % 2 == 0 else 0.00333),
              -0.00167 if i % 2 == 0 else 0.00167) for i in range(8)]

failures = []
workdirs = []  # removed at the end unless a check failed


def new_workdir(prefix):
    path = tempfile.mkdtemp(prefix=prefix)
    workdirs.append(path)
    return path


def check(ok, message):
    print(("ok   " if ok else "FAIL ") + message)
    if not ok:
        failures.append(message)


def rel(a, b):
    return abs(a - b) / max(abs(b), 1e-300)


# --- running erodem ---------------------------------------------------------------------------

def write_data(path, spheres):
    """spheres: list of (x, y, z, vx, vy, vz, wx, wy, wz)."""
    with open(path, "w") as f:
        f.write("LIGGGHTS data: fix wear/siem test spheres (SI)\n\n%d atoms\n1 atom types\n"
                "-0.03 0.03 xlo xhi\n-0.01 0.01 ylo yhi\n-0.005 0.01 zlo zhi\n\nAtoms\n\n"
                % len(spheres))
        for i, s in enumerate(spheres, start=1):
            f.write("%d 1 %.17g %.17g %.17g %.17g %.17g\n"
                    % (i, 2 * RADIUS, DENSITY, s[0], s[1], s[2]))
        f.write("\nVelocities\n\n")
        for i, s in enumerate(spheres, start=1):
            f.write("%d %s\n" % (i, " ".join("%.17g" % c for c in s[3:9])))


def setup_lines(procs=1, gravity=0.0, mu=MU, dt=DT, mesh=MESH):
    """Everything up to (not including) the wear fix, for a new run from data.lmp."""
    return f"""atom_style granular
atom_modify map array
boundary f f f
newton off
communicate single vel yes
units si
processors {procs} 1 1
read_data data.lmp
neighbor 0.0005 bin
neigh_modify delay 0
""" + contact_lines(gravity, mu, dt, mesh)


def contact_lines(gravity=0.0, mu=MU, dt=DT, mesh=MESH):
    return f"""fix m1 all property/global kn peratomtypepair 1 {KN!r}
fix m2 all property/global kt peratomtypepair 1 {KT!r}
fix m3 all property/global gamman peratomtypepair 1 {GAMMA_N!r}
fix m4 all property/global gammat peratomtypepair 1 0.0
fix m5 all property/global coefficientFriction peratomtypepair 1 {mu!r}
pair_style gran model hooke/stiffness tangential history
pair_coeff * *
timestep {dt!r}
fix wall all mesh/surface file {mesh} type 1
fix wg all wall/gran model hooke/stiffness tangential history mesh n_meshes 1 meshes wall
fix grav all gravity {gravity!r} vector 0 0 -1
"""


WEAR_FIX = (f"fix wear all wear/siem mesh wall flow_pressure {FLOW_PRESSURE!r} k {K_SIEM!r} "
            f"wall_density {WALL_DENSITY!r} file wear_*.csv every {{every}}\n")
IMPACTS_OPTION = " impacts impacts_*.csv"
IMPACTS_HEADER = ["time_s", "particle", "tri", "x_m", "y_m", "z_m", "nx", "ny", "nz", "vx_m_s",
                  "vy_m_s", "vz_m_s", "speed_m_s", "normal_speed_m_s", "tangential_speed_m_s",
                  "angle_deg", "radius_m", "weight"]


def wear_fix(every, impacts=False, start=None):
    line = WEAR_FIX.format(every=every)
    if start is not None:
        line = line.replace(" file ", f" start {start!r} file ")
    return line.replace("\n", IMPACTS_OPTION + "\n") if impacts else line

TAIL = """fix integr all nve/sphere
variable vx1 equal vx[1]
variable vz1 equal vz[1]
variable wy1 equal omegay[1]
thermo_style custom step time f_wear f_wear[1] f_wear[2] f_wear[3] v_vx1 v_vz1 v_wy1
thermo_modify format float %.15g
thermo {thermo}
run {steps}
"""


def run_erodem(args, workdir, script, procs=1, expect_fail=False):
    path = os.path.join(workdir, "in.case")
    with open(path, "w") as f:
        f.write(script)
    cmd = [args.erodem, "-in", "in.case", "-log", "log.case", "-echo", "screen"]
    if procs > 1:
        cmd = [args.mpirun, "-np", str(procs)] + cmd
    # errors="replace": LIGGGHTS-PUBLIC's random "tip of the day" after an ERROR line is freed
    # memory (erodem suppresses it: liggghts_plugins/error_without_tips.cpp); stay lenient.
    proc = subprocess.run(cmd, cwd=workdir, env=dict(os.environ, **MPI_ENV), capture_output=True,
                          text=True, errors="replace", timeout=300)
    if not expect_fail and proc.returncode != 0:
        sys.exit("FAIL: erodem exited %d in %s\n%s%s" % (proc.returncode, workdir,
                                                        proc.stdout[-3000:], proc.stderr[-3000:]))
    return proc


def thermo_rows(workdir):
    return thermo(os.path.join(workdir, "log.case"))[1]


def read_csv(path):
    """(metadata dict, rows as dicts of floats) of a wear/siem CSV file."""
    meta, header, rows = {}, None, []
    with open(path) as f:
        for line in f:
            s = line.strip()
            if s.startswith("#"):
                if "=" in s:
                    k, v = s[1:].split("=", 1)
                    meta[k.strip()] = v.strip()
            elif header is None:
                header = next(csv.reader([s]))
            elif s:
                rows.append({k: float(v) for k, v in zip(header, next(csv.reader([s])))})
    return meta, header, rows


def run_case(args, spheres, steps, every=None, procs=1, gravity=0.0, mu=MU, thermo=100, extra="",
             dt=DT, impacts=False, start=None, mesh=MESH):
    """Runs a fresh case; returns (workdir, final CSV (meta, header, rows), thermo rows)."""
    every = every or steps
    workdir = new_workdir("wear_siem_")
    write_data(os.path.join(workdir, "data.lmp"), spheres)
    script = (setup_lines(procs, gravity, mu, dt, mesh) + wear_fix(every, impacts, start) + extra
              + TAIL.format(thermo=thermo, steps=steps))
    run_erodem(args, workdir, script, procs)
    return workdir, read_csv(os.path.join(workdir, "wear_%d.csv" % steps)), thermo_rows(workdir)


def sphere_at(tri, vx, vz, wy=0.0, vy=0.0, z=None):
    cx, cy = CENTROIDS[tri]
    return (cx, cy, RADIUS + GAP if z is None else z, vx, vy, vz, 0.0, wy, 0.0)


def reference(v0, w0=(0.0, 0.0, 0.0), t_end=2.0e-5, gravity=0.0, z0=None, mu=MU, h=H_REF,
              t_start=0.0):
    return ref.simulate([0.0, 0.0, RADIUS + GAP if z0 is None else z0], list(v0), list(w0), RADIUS,
                        DENSITY, KN, KT, GAMMA_N, mu, t_end, h, gravity=gravity, t_start=t_start)


# --- checks ----------------------------------------------------------------------------------

def check_oblique(args):
    steps = 2000  # 20 us: approach (1e-7 m gap), contact of ~14 us, flight
    for label, vx, vz in (("sticking (45 deg)", 1.0, -1.0), ("gross sliding (9.5 deg)", 3.0, -0.5)):
        r_fine = reference((vx, 0.0, vz), t_end=steps * DT)
        r_half = reference((vx, 0.0, vz), t_end=steps * DT, h=H_REF / 2)
        check(rel(r_fine["E_shear"], r_half["E_shear"]) < 1e-3,
              f"{label}: reference converged (dt vs dt/2: {r_fine['E_shear']:.6e} vs "
              f"{r_half['E_shear']:.6e} J)")
        check(r_fine["max_overlap"] < 5e-3 * RADIUS, f"{label}: overlap "
              f"{r_fine['max_overlap'] / RADIUS:.2%} of R, lever arm unambiguous")
        workdir_of_run, (meta, header, rows), thermo = run_case(args, [sphere_at(0, vx, vz)],
                                                                steps)
        e_fix = rows[0]["E_shear_J"]
        check(rel(e_fix, r_fine["E_shear"]) < 0.01,
              f"{label}: E_shear {e_fix:.6e} J vs reference {r_fine['E_shear']:.6e} J "
              f"({rel(e_fix, r_fine['E_shear']):.3%})")
        w_expected = e_fix / (K_SIEM * FLOW_PRESSURE)
        check(rel(rows[0]["W_m3"], w_expected) < 1e-8, f"{label}: W_m3 = E_shear/(k p)")
        window = float(meta["window_end_s"]) - float(meta["window_start_s"])
        rate = w_expected / (rows[0]["area_m2"] * window)
        check(rel(rows[0]["rate_m_s"], rate) < 1e-8 and
              rel(rows[0]["mass_rate_kg_m2_s"], WALL_DENSITY * rate) < 1e-8,
              f"{label}: rate = W/(A window), mass rate = rho rate")
        check(rows[0]["impacts"] == 1, f"{label}: impacts = {rows[0]['impacts']:g} (1 expected)")
        last = thermo[-1]
        check(rel(last[2], e_fix) < 1e-9 and rel(last[3], e_fix) < 1e-9 and
              rel(last[4], w_expected) < 1e-8 and last[5] == 1,
              f"{label}: thermo f_wear, f_wear[1..3] = total E, W, impacts")
        check(rel(last[6], r_fine["v"][0]) < 0.01, f"{label}: rebound vx {last[6]:.5f} vs "
              f"reference {r_fine['v'][0]:.5f} m/s")
        check(header == ["tri", "cx_m", "cy_m", "cz_m", "nx", "ny", "nz", "area_m2", "E_shear_J",
                         "W_m3", "impacts", "rate_m_s", "mass_rate_kg_m2_s"],
              f"{label}: CSV columns")
        with open(os.path.join(workdir_of_run, "wear_%d.csv" % steps)) as f:
            first = f.readline().rstrip("\n")
        check(first == "# schema: erodem.wear_siem.triangles 2",
              f"{label}: first line of the wear CSV is its schema line ({first!r})")
        # compute wall/gran/local re-evaluates every contact (with zero force) when it is invoked:
        # those passes must not count.
        local = ("compute cwl all wall/gran/local id force\n"
                 "dump dl all local 50 contacts_*.txt c_cwl[1] c_cwl[2] c_cwl[3] c_cwl[4]\n")
        _, (_, _, rows_cwl), _ = run_case(args, [sphere_at(0, vx, vz)], steps, extra=local)
        check(rows_cwl[0]["E_shear_J"] == e_fix and rows_cwl[0]["impacts"] == 1,
              f"{label}: same E_shear and impacts with compute wall/gran/local every 50 steps")
        # With LIGGGHTS' stress module on the same mesh (it negates the force in place): ours
        # runs before it and still sees the force on the particle.
        workdir = new_workdir("wear_siem_stress_")
        write_data(os.path.join(workdir, "data.lmp"), [sphere_at(0, vx, vz)])
        script = (setup_lines().replace("fix wall all mesh/surface file",
                                        "fix wall all mesh/surface/stress file")
                  + WEAR_FIX.format(every=steps) + TAIL.format(thermo=100, steps=steps))
        run_erodem(args, workdir, script)
        rows_s = read_csv(os.path.join(workdir, "wear_%d.csv" % steps))[2]
        check(rows_s[0]["E_shear_J"] == e_fix, f"{label}: same E_shear with mesh/surface/stress")
        # A production-like step (70 per contact): the per-step force is the mean of two steps'
        # (trapezoidal rule), so E_shear stays close (F(n+1) alone gave +7 % at 45 degrees).
        coarse = 20.0 * DT
        _, (_, _, rows_c), _ = run_case(args, [sphere_at(0, vx, vz)], steps // 20, dt=coarse)
        err = rel(rows_c[0]["E_shear_J"], r_fine["E_shear"])
        check(err < 0.02, f"{label}: dt = {coarse:.0e} s (~70 steps per contact): E_shear "
              f"{rows_c[0]['E_shear_J']:.6e} J vs reference ({err:.2%}, 2 % allowed)")


def check_normal(args):
    steps = 2000
    _, (_, _, rows), thermo = run_case(args, [sphere_at(2, 0.0, -1.0)], steps)
    e_total = sum(r["E_shear_J"] for r in rows)
    check(e_total < 1e-12, f"normal impact: E_shear = {e_total:.3e} J (< 1e-12 expected)")
    ratio = thermo[-1][7] / 1.0
    expected = ref.restitution(GAMMA_N, KN, MASS)
    check(rel(ratio, expected) < 0.01, f"normal impact: rebound ratio {ratio:.5f} vs analytic "
          f"e = {expected:.5f} (damped oscillator)")
    check(sum(r["impacts"] for r in rows) == 1, "normal impact: one impact")


def check_conditions(args):
    g = 9.81
    settle = RADIUS - MASS * g / KN  # static overlap m g / k_n
    steps = 10000  # 0.1 ms of rolling or sliding
    t = steps * DT
    # Rolling without slip: v_t = v - w R = 0 at the contact, so no shear energy.
    _, (_, _, roll), _ = run_case(args, [sphere_at(0, 1.0, 0.0, wy=1.0 / RADIUS, z=settle)], steps,
                                  gravity=g)
    # Sliding (no spin) under gravity: Coulomb friction mu m g against a slip speed that falls
    # as v_s(t) = v0 - (1 + m R^2/I) mu g t = v0 - 3.5 mu g t: E = mu m g (v0 t - 1.75 mu g t^2).
    _, (_, _, slide), _ = run_case(args, [sphere_at(0, 1.0, 0.0, z=settle)], steps, gravity=g)
    e_roll, e_slide = roll[0]["E_shear_J"], slide[0]["E_shear_J"]
    e_analytic = MU * MASS * g * (1.0 * t - 1.75 * MU * g * t * t)
    check(rel(e_slide, e_analytic) < 0.01, f"sliding under gravity: E_shear {e_slide:.6e} J vs "
          f"analytic mu m g (v0 t - 1.75 mu g t^2) = {e_analytic:.6e} J")
    check(e_roll < 1e-6 * e_slide, f"rolling without slip: E_shear {e_roll:.3e} J "
          f"(< 1e-6 of the sliding case {e_slide:.3e} J)")
    # Spinning sphere, head-on: friction brakes the spin and drives the centre along F_ct, so
    # F_ct . v > 0 for most of the contact and eq. 28 drops that slip work (the reference, with
    # only the first condition, would count it).
    w_spin = 1000.0
    r_spin = reference((0.0, 0.0, -1.0), (0.0, w_spin, 0.0), t_end=2000 * DT)
    _, (_, _, spin), _ = run_case(args, [sphere_at(2, 0.0, -1.0, wy=w_spin)], 2000)
    e_spin = spin[2]["E_shear_J"]
    check(r_spin["E_shear"] < 0.1 * r_spin["E_slip_only"],
          f"spinning head-on impact, reference: eq. 28 E_shear {r_spin['E_shear']:.3e} J, "
          f"with F_ct . v_t < 0 alone {r_spin['E_slip_only']:.3e} J")
    check(abs(e_spin - r_spin["E_shear"]) < 0.01 * r_spin["E_slip_only"],
          f"spinning head-on impact: E_shear {e_spin:.3e} J vs reference {r_spin['E_shear']:.3e} J "
          f"(F_ct . v < 0 applied; without it {r_spin['E_slip_only']:.3e} J)")
    # Leaving the wall: the CSV written mid-flight (after the contact) equals the final one.
    # Bouncing under strong gravity (1e4 m/s2): contacts that begin = impacts.
    g_bounce = 1.0e4
    steps_b = 25000  # contact ~14 us, flight 2 * 0.8 m/s / g = 160 us, second contact
    r_b = reference((0.5, 0.0, -1.0), t_end=steps_b * DT, gravity=g_bounce)
    workdir, (_, _, bounce), _ = run_case(args, [sphere_at(2, 0.5, -1.0)], steps_b, every=1000,
                                          gravity=g_bounce)
    check(bounce[2]["impacts"] == r_b["impacts"] and r_b["impacts"] == 2,
          f"bouncing sphere: impacts {bounce[2]['impacts']:g}, reference contacts "
          f"{r_b['impacts']} (2 expected)")
    _, _, after_first = read_csv(os.path.join(workdir, "wear_%d.csv" % 4000))
    _, _, later = read_csv(os.path.join(workdir, "wear_%d.csv" % 10000))
    check(after_first[2]["E_shear_J"] > 0 and after_first[2]["E_shear_J"] == later[2]["E_shear_J"],
          "particle left the wall: E_shear unchanged in flight "
          f"({after_first[2]['E_shear_J']:.6e} J at 40 us and 100 us)")
    check(rel(bounce[2]["E_shear_J"], r_b["E_shear"]) < 0.01,
          f"bouncing sphere: E_shear {bounce[2]['E_shear_J']:.6e} J vs reference "
          f"{r_b['E_shear']:.6e} J (two impacts)")


def vtk_cell_fields(path):
    """Cell-data arrays {name: [values]} of a legacy ASCII VTK file (dump mesh/gran/VTK)."""
    with open(path) as f:
        words = f.read().split()
    fields, i = {}, words.index("CELL_DATA") + 1
    n_cells = int(words[i])
    while i < len(words):
        if words[i] == "FIELD":
            n_arrays, i = int(words[i + 2]), i + 3
            for _ in range(n_arrays):
                name, ncomp, ntup = words[i], int(words[i + 1]), int(words[i + 2])
                fields[name] = [float(w) for w in words[i + 4:i + 4 + ncomp * ntup]]
                i += 4 + ncomp * ntup
        else:
            i += 1
    return n_cells, fields


def check_touched(args):
    hit = {1: (1.0, -1.0), 4: (2.0, -1.0), 7: (0.5, -1.5)}
    spheres = [sphere_at(t, vx, vz) for t, (vx, vz) in hit.items()]
    dump = ("dump dm all mesh/gran/VTK 2000 mesh_*.vtk siem_energy siem_volume siem_impacts "
            "siem_rate siem_mass_rate wall\n")
    workdir, (_, _, rows), _ = run_case(args, spheres, 2000, extra=dump)
    # The stock mesh dump writes the per-triangle fields (one rank: cells in STL order).
    n_cells, cells = vtk_cell_fields(os.path.join(workdir, "mesh_2000.vtk"))
    names = {"siem_energy": "E_shear_J", "siem_volume": "W_m3", "siem_impacts": "impacts",
             "siem_rate": "rate_m_s", "siem_mass_rate": "mass_rate_kg_m2_s"}
    check(n_cells == 8 and all(n in cells and len(cells[n]) == 8 for n in names),
          f"dump mesh/gran/VTK wrote {', '.join(sorted(cells))} for 8 triangles")
    check(all(abs(cells[n][int(r["tri"])] - r[c]) <= 1e-6 * abs(r[c]) for n, c in names.items()
              if n in cells for r in rows), "VTK cell values = CSV values")
    for r in rows:
        tri = int(r["tri"])
        if tri in hit:
            check(r["E_shear_J"] > 1e-8 and r["W_m3"] > 0 and r["impacts"] == 1,
                  f"touched triangle {tri}: E_shear {r['E_shear_J']:.3e} J, 1 impact")
        else:
            check(r["E_shear_J"] == 0 and r["W_m3"] == 0 and r["impacts"] == 0,
                  f"untouched triangle {tri}: E_shear {r['E_shear_J']:g}, impacts {r['impacts']:g}")
    for tri, (vx, vz) in hit.items():
        r_ref = reference((vx, 0.0, vz))
        row = next(r for r in rows if int(r["tri"]) == tri)
        err = rel(row["E_shear_J"], r_ref["E_shear"])
        check(err < 0.01, f"triangle {tri}: E_shear vs reference ({err:.3%})")


def check_window(args):
    start, steps = 3.0e-5, 10000  # window [30 us, 100 us]
    roof_z = 0.006  # second mesh: the strip moved up 6 mm (contact from below, normal -z)
    early = sphere_at(0, 1.0, -1.0)                                # floor, contact 0..14 us
    late = sphere_at(6, 1.0, -1.0, z=RADIUS + 5.0e-5)              # floor, from 50 us
    across = sphere_at(4, 2.0, -1.0, z=RADIUS + 2.5e-5)            # floor, 25..39 us
    cx, cy = CENTROIDS[3]
    up = (cx, cy, roof_z - RADIUS - 4.0e-5, 1.5, 0.0, 1.0, 0.0, 0.0, 0.0)  # roof, from 40 us
    workdir = new_workdir("wear_siem_window_")
    write_data(os.path.join(workdir, "data.lmp"), [early, late, across, up])
    script = setup_lines().replace(
        "mesh n_meshes 1 meshes wall",
        f"mesh n_meshes 2 meshes wall roof") .replace(
        "fix wg all wall/gran",
        f"fix roof all mesh/surface file {MESH} type 1 move 0 0 {roof_z!r}\nfix wg all wall/gran")
    script += (f"fix wear all wear/siem mesh wall roof flow_pressure {FLOW_PRESSURE!r} start "
               f"{start!r} file wear_*.csv every {steps}{IMPACTS_OPTION}\n"
               + TAIL.format(thermo=1000, steps=steps))
    run_erodem(args, workdir, script)
    meta_f, _, floor = read_csv(os.path.join(workdir, "wear_%d_wall.csv" % steps))
    meta_r, _, roof = read_csv(os.path.join(workdir, "wear_%d_roof.csv" % steps))
    floor, roof = by_tri(floor), by_tri(roof)
    check(meta_f["mesh"] == "wall" and meta_r["mesh"] == "roof", "one CSV per mesh, named by id")
    # Impacts files: also one per mesh, named like the wear files; the impacts after start are
    # the floor's sphere 2 (triangle 6) and the roof's sphere 4 (triangle 3).
    meta_if, _, imp_floor = read_csv(os.path.join(workdir, "impacts_%d_wall.csv" % steps))
    meta_ir, _, imp_roof = read_csv(os.path.join(workdir, "impacts_%d_roof.csv" % steps))
    check(meta_if["mesh"] == "wall" and meta_ir["mesh"] == "roof" and
          [(int(r["particle"]), int(r["tri"])) for r in imp_floor] == [(2, 6)] and
          [(int(r["particle"]), int(r["tri"])) for r in imp_roof] == [(4, 3)] and
          abs(imp_roof[0]["nz"] - 1.0) < 1e-12,
          "two meshes: one impacts file each (floor: sphere 2 on triangle 6; roof: sphere 4 on "
          "triangle 3, n = +z)")
    check(float(meta_f["window_start_s"]) == start and
          rel(float(meta_f["window_end_s"]), steps * DT) < 1e-9, "window [start, t] in the header")
    check(floor[0]["E_shear_J"] == 0 and floor[0]["impacts"] == 0,
          "impact before start: nothing counted")
    r_late = reference((1.0, 0.0, -1.0), t_end=steps * DT, z0=RADIUS + 5.0e-5)
    check(rel(floor[6]["E_shear_J"], r_late["E_shear"]) < 0.01 and floor[6]["impacts"] == 1,
          f"impact after start: E_shear {floor[6]['E_shear_J']:.6e} J vs reference "
          f"{r_late['E_shear']:.6e} J, 1 impact")
    r_across = reference((2.0, 0.0, -1.0), t_end=steps * DT, z0=RADIUS + 2.5e-5, t_start=start)
    r_across_all = reference((2.0, 0.0, -1.0), t_end=steps * DT, z0=RADIUS + 2.5e-5)
    check(rel(floor[4]["E_shear_J"], r_across["E_shear"]) < 0.01 and floor[4]["impacts"] == 0 and
          r_across["E_shear"] < 0.9 * r_across_all["E_shear"],
          f"contact under way at start: E_shear {floor[4]['E_shear_J']:.6e} J vs reference after "
          f"start {r_across['E_shear']:.6e} J (whole contact {r_across_all['E_shear']:.6e}), "
          "no impact")
    r_up = reference((1.5, 0.0, -1.0), t_end=steps * DT, z0=RADIUS + 4.0e-5)  # mirror image
    check(rel(roof[3]["E_shear_J"], r_up["E_shear"]) < 0.01 and roof[3]["impacts"] == 1 and
          sum(r["impacts"] for r in roof.values()) == 1,
          f"second mesh (roof): E_shear {roof[3]['E_shear_J']:.6e} J vs reference "
          f"{r_up['E_shear']:.6e} J")
    window = steps * DT - start
    row = floor[6]
    check(rel(row["rate_m_s"], row["W_m3"] / (row["area_m2"] * window)) < 1e-8,
          "rate_m_s = W/(area (t - start))")
    check(meta_f["wall_density_kg_m3"] == "nan" and math.isnan(row["mass_rate_kg_m2_s"]),
          "no wall_density: mass rate nan")
    total = sum(r["E_shear_J"] for r in floor.values()) + sum(r["E_shear_J"] for r in roof.values())
    last = thermo_rows(workdir)[-1]
    check(rel(last[3], total) < 1e-9 and last[5] == 2, "thermo totals over both meshes")


def row_of_impacts():
    """One sphere per triangle with different velocities, plus one on rank 0's side of x = 0
    hitting triangle 4 (centroid x > 0, owned by rank 1): a contact on a ghost triangle."""
    spheres = [sphere_at(t, 0.5 + 0.25 * t, -1.0 - 0.1 * t, wy=50.0 * t) for t in range(8)]
    spheres.append((-0.002, -0.004, RADIUS + 3 * GAP, 1.5, 0.3, -1.2, 0.0, 0.0, 0.0))
    return spheres


def by_tri(rows):
    return {int(r["tri"]): r for r in rows}


def check_mpi(args):
    spheres = row_of_impacts()
    dump = "dump dm all mesh/gran/VTK 2000 mesh_*.vtk siem_energy siem_impacts wall\n"
    _, (_, _, one), t1 = run_case(args, spheres, 2000)
    workdir, (_, _, two), t2 = run_case(args, spheres, 2000, procs=2, extra=dump)
    n_cells, cells = vtk_cell_fields(os.path.join(workdir, "mesh_2000.vtk"))
    pairs = zip(sorted(cells["siem_energy"]), sorted(r["E_shear_J"] for r in two))
    check(n_cells == 8 and all(abs(a - b) <= 1e-8 * b for a, b in pairs) and
          sorted(cells["siem_impacts"]) == sorted(r["impacts"] for r in two),
          "2 ranks: mesh dump holds each triangle once (owned copies) with the CSV values")
    with open(os.path.join(workdir, "log.case")) as f:
        log = f.read()
    check("2 by 1 by 1 MPI processor grid" in log, "2-rank run has a 2 x 1 x 1 grid")
    a, b = by_tri(one), by_tri(two)
    check(sorted(a) == list(range(8)) and sorted(b) == list(range(8)),
          "both runs list triangles 0..7 once")
    for tri in range(8):
        check(rel(b[tri]["E_shear_J"], a[tri]["E_shear_J"]) < 1e-9 and
              b[tri]["impacts"] == a[tri]["impacts"],
              f"triangle {tri}: E_shear 1 rank {a[tri]['E_shear_J']:.9e}, 2 ranks "
              f"{b[tri]['E_shear_J']:.9e} J; impacts {a[tri]['impacts']:g}/{b[tri]['impacts']:g}")
    check(a[4]["impacts"] == 2, "triangle 4 got both of its impacts (one via the ghost copy)")
    check(rel(t2[-1][3], t1[-1][3]) < 1e-9 and t2[-1][5] == t1[-1][5] == 9,
          "thermo totals equal on 1 and 2 ranks, 9 impacts")
    # A sphere that crosses the rank boundary x = 0 while in contact (re-neighbouring, hence
    # migration, every step): its contact state migrates with it, still one impact.
    crossing = [(-2.0e-5, -0.004, RADIUS + GAP, 3.0, 0.0, -1.0, 0.0, 0.0, 0.0)]
    every_step = "neigh_modify every 1 delay 0 check no\n"
    _, (_, _, c1), _ = run_case(args, crossing, 2000, extra=every_step)
    _, (_, _, c2), _ = run_case(args, crossing, 2000, procs=2, extra=every_step)
    e1, e2 = by_tri(c1)[4], by_tri(c2)[4]
    check(e1["E_shear_J"] > 0 and rel(e2["E_shear_J"], e1["E_shear_J"]) < 1e-9 and
          e1["impacts"] == e2["impacts"] == 1,
          f"sphere migrating to the other rank mid-contact: E_shear {e1['E_shear_J']:.9e} / "
          f"{e2['E_shear_J']:.9e} J, impacts {e1['impacts']:g}/{e2['impacts']:g}")


def check_restart(args):
    spheres = row_of_impacts()
    steps, split = 2000, 700  # at step 700 the spheres are in contact
    _, (_, _, straight), _ = run_case(args, spheres, steps, every=100)
    workdir = new_workdir("wear_siem_restart_")
    write_data(os.path.join(workdir, "data.lmp"), spheres)
    first = (setup_lines() + WEAR_FIX.format(every=100) + TAIL.format(thermo=100, steps=split)
             + "write_restart mid.restart\n")
    run_erodem(args, workdir, first)
    _, _, at_split = read_csv(os.path.join(workdir, "wear_%d.csv" % split))
    check(any(0 < r["E_shear_J"] for r in at_split), "restart: wear accumulated before the split")
    second = ("atom_style granular\natom_modify map array\nboundary f f f\nnewton off\n"
              "communicate single vel yes\nunits si\nread_restart mid.restart\n"
              "neighbor 0.0005 bin\nneigh_modify delay 0\n" + contact_lines()
              + WEAR_FIX.format(every=100) + TAIL.format(thermo=100, steps=steps - split))
    proc = run_erodem(args, workdir, second)
    check("Resetting global state of Fix wear Style wear/siem" in proc.stdout,
          "restart: fix wear/siem read its restart data")
    a = by_tri(straight)
    b = by_tri(read_csv(os.path.join(workdir, "wear_%d.csv" % steps))[2])
    for tri in range(8):
        check(rel(b[tri]["E_shear_J"], a[tri]["E_shear_J"]) < 1e-9 and
              b[tri]["impacts"] == a[tri]["impacts"],
              f"triangle {tri}: E_shear straight {a[tri]['E_shear_J']:.9e}, restarted "
              f"{b[tri]['E_shear_J']:.9e} J; impacts {a[tri]['impacts']:g}/{b[tri]['impacts']:g}")


def check_lifecycle(args):
    # Sphere 1 hits triangle 0 at once; sphere 2 (triangle 6) only after 60 us.
    spheres = [sphere_at(0, 1.0, -1.0), sphere_at(6, 1.0, -1.0, z=RADIUS + 6.0e-5)]
    workdir = new_workdir("wear_siem_life_")
    write_data(os.path.join(workdir, "data.lmp"), spheres)
    wear = WEAR_FIX.format(every=1000)
    script = (setup_lines() + wear + TAIL.format(thermo=1000, steps=2000)
              + "thermo_style custom step time\nunfix wear\nrun 1000\n" + wear + "run 1000\n"
              + wear + "run 6000\n")
    proc = run_erodem(args, workdir, script)
    check("Loop time" in proc.stdout and proc.stdout.count("Loop time") == 4,
          "four runs around unfix / re-definition / replacement completed")
    _, _, first = read_csv(os.path.join(workdir, "wear_2000.csv"))
    _, _, last = read_csv(os.path.join(workdir, "wear_10000.csv"))
    first, last = by_tri(first), by_tri(last)
    r_late = reference((1.0, 0.0, -1.0), t_end=1.0e-4, z0=RADIUS + 6.0e-5)
    check(first[0]["E_shear_J"] > 0 and first[6]["impacts"] == 0,
          "before unfix: triangle 0 worn")
    check(last[0]["E_shear_J"] == 0 and last[0]["impacts"] == 0 and
          rel(last[6]["E_shear_J"], r_late["E_shear"]) < 0.01 and last[6]["impacts"] == 1,
          f"after re-definition: only the later impact ({last[6]['E_shear_J']:.6e} J vs reference "
          f"{r_late['E_shear']:.6e} J), earlier wear gone with the old fix")


def impacts_files(workdir):
    """{step: (meta, header, rows)} of the impacts_*.csv files in a run directory."""
    files = {}
    for name in os.listdir(workdir):
        if name.startswith("impacts_") and name.endswith(".csv"):
            files[int(name[len("impacts_"):-len(".csv")])] = read_csv(os.path.join(workdir, name))
    return files


def check_impacts(args):
    start, steps, every = 3.0e-5, 10000, 2500  # window [30 us, 100 us], files every 25 us
    # (tag, triangle, impact angle [deg], speed [m/s], share of the tangential speed along y,
    # gap [m]); no gravity: the sphere flies straight until it touches at t = gap / |v_z|.
    shots = [(1, 0, 45.0, 1.4142135623730951, 0.0, GAP),   # touches at 0.1 us, before start
             (2, 3, 30.0, 2.0, 0.0, 5.0e-5),              # touches at 50 us
             (3, 5, 60.0, 1.5, 0.6, 8.0e-5)]              # touches at 61.6 us, slides along x, y
    spheres, expect = [], {}
    for tag, tri, angle, speed, y_share, gap in shots:
        a = math.radians(angle)
        vn, vt = speed * math.sin(a), speed * math.cos(a)
        vx, vy, vz = vt * math.sqrt(1.0 - y_share ** 2), vt * y_share, -vn
        spheres.append(sphere_at(tri, vx, vz, vy=vy, z=RADIUS + gap))
        expect[tag] = dict(tri=tri, angle=angle, speed=speed, vn=vn, vt=vt, v=(vx, vy, vz),
                           x0=spheres[-1][:3], t_touch=gap / vn)
    workdir, (_, _, wear), _ = run_case(args, spheres, steps, every=every, impacts=True,
                                        start=start)
    files = impacts_files(workdir)
    check(sorted(files) == list(range(every, steps + 1, every)),
          f"one impacts file per wear file: steps {sorted(files)}")
    meta, header, _ = files[steps]
    with open(os.path.join(workdir, "impacts_%d.csv" % steps)) as f:
        schema, title = f.readline().rstrip("\n"), f.readline().strip()
    check(schema == "# schema: erodem.wear_siem.impacts 3" and
          title == "# erodem fix wear/siem impacts: one row per particle-wall impact (a contact "
          "that begins)" and header == IMPACTS_HEADER and meta["mesh"] == "wall",
          "impacts file: schema line first, then the title line, mesh line and header row as "
          "documented")
    # Windows: a file before `start` is empty with window_end_s = window_start_s; after it the
    # files tile [start, end] without overlap.
    previous_end = start
    for step, (meta, _, rows) in sorted(files.items()):
        t = step * DT
        w0, w1 = float(meta["window_start_s"]), float(meta["window_end_s"])
        check(rel(w1, t) < 1e-12 and rel(float(meta["time"]), t) < 1e-12 and
              int(meta["impacts"]) == len(rows), f"file {step}: window end = time = {t:.6g} s, "
              f"'impacts = {meta['impacts']}' = {len(rows)} rows")
        if t <= start:
            check(w0 == w1 and not rows, f"file {step} (before start): empty, window_start_s = "
                  f"window_end_s = {w0:.6g}")
        else:
            check(rel(w0, previous_end) < 1e-12 and all(w0 < r["time_s"] <= w1 for r in rows),
                  f"file {step}: window ({w0:.6g}, {w1:.6g}] s follows the previous one, rows "
                  "inside it")
            previous_end = w1
        # Cumulative wear CSV of the same step vs the rows of all impacts files up to it.
        wear_rows = read_csv(os.path.join(workdir, "wear_%d.csv" % step))[2]
        n_rows = sum(len(f[2]) for s2, f in files.items() if s2 <= step)
        n_wear = sum(r["impacts"] for r in wear_rows)
        check(n_rows == n_wear, f"up to step {step}: {n_rows} impact rows, wear CSV counts "
              f"{n_wear:g} impacts")
    rows = [r for _, (_, _, rr) in sorted(files.items()) for r in rr]
    check(sorted(int(r["particle"]) for r in rows) == [2, 3],
          "one row per impact after start (spheres 2 and 3), none for the impact before start")
    wear = by_tri(wear)
    for r in rows:
        e = expect[int(r["particle"])]
        label = f"sphere {int(r['particle'])} ({e['angle']:g} deg)"
        # Analytic values from the initial velocity (no force acts before the contact).
        check(rel(r["speed_m_s"], e["speed"]) < 1e-9 and rel(r["normal_speed_m_s"], e["vn"]) < 1e-9
              and rel(r["tangential_speed_m_s"], e["vt"]) < 1e-9
              and rel(r["angle_deg"], e["angle"]) < 1e-9,
              f"{label}: speed {r['speed_m_s']:.12g}, normal {r['normal_speed_m_s']:.12g}, "
              f"tangential {r['tangential_speed_m_s']:.12g} m/s, angle {r['angle_deg']:.12g} deg "
              f"vs analytic {e['speed']:.12g}, {e['vn']:.12g}, {e['vt']:.12g}, {e['angle']:g}")
        check(all(rel(r[k], v) < 1e-9 for k, v in zip(("vx_m_s", "vy_m_s", "vz_m_s"), e["v"])),
              f"{label}: velocity components = initial velocity")
        check(abs(r["nx"]) < 1e-12 and abs(r["ny"]) < 1e-12 and abs(r["nz"] + 1.0) < 1e-12,
              f"{label}: n = (0, 0, -1), into the wall")
        # First contact step: the first step ending at or after the touch time gap/v_n.
        check(e["t_touch"] <= r["time_s"] < e["t_touch"] + DT * (1 + 1e-6),
              f"{label}: first contact at {r['time_s']:.9g} s, touch at {e['t_touch']:.9g} s "
              "(within one step)")
        x0 = e["x0"]
        at = [x0[i] + e["v"][i] * r["time_s"] for i in range(2)]
        check(abs(r["z_m"]) <= e["vn"] * DT and abs(r["x_m"] - at[0]) < 1e-12
              and abs(r["y_m"] - at[1]) < 1e-12,
              f"{label}: contact point ({r['x_m']:.9g}, {r['y_m']:.9g}, {r['z_m']:.3g}) under "
              f"the centre, on the plane z = 0 within one step's overlap ({e['vn'] * DT:.2g} m)")
        check(rel(r["radius_m"], RADIUS) < 1e-12, f"{label}: radius_m = {r['radius_m']:g}")
        check(r["weight"] == 1.0, f"{label}: weight = {r['weight']:g} (no coarse graining)")
        check(int(r["tri"]) == e["tri"] and wear[e["tri"]]["impacts"] == 1,
              f"{label}: tri {int(r['tri'])} = the triangle whose wear row has impacts = 1")


def staggered_impacts():
    """Spheres touching at 0.1 to 17.6 us on both sides of x = 0 (the 2-rank boundary): one per
    triangle (triangle t at 0.1 + 2.5 t us), one on rank 0's side hitting triangle 4 (owned by
    rank 1: a ghost triangle there), one crossing x = 0 in flight before it touches, one
    crossing in mid-contact."""
    spheres = [sphere_at(t, 0.5 + 0.25 * t, -1.0 - 0.1 * t, wy=50.0 * t, vy=0.05 * (t - 3),
                         z=RADIUS + GAP + 2.5e-6 * t * (1.0 + 0.1 * t)) for t in range(8)]
    spheres.append((-0.002, -0.004, RADIUS + 3 * GAP, 1.5, 0.3, -1.2, 0.0, 0.0, 0.0))
    spheres.append((-2.0e-5, 0.003, RADIUS + 1.0e-5, 3.0, 0.0, -1.0, 0.0, 0.0, 0.0))
    spheres.append((-2.0e-5, -0.003, RADIUS + GAP, 3.0, 0.0, -1.0, 0.0, 0.0, 0.0))
    return spheres


def file_lines(workdir, step):
    with open(os.path.join(workdir, "impacts_%d.csv" % step)) as f:
        return f.read().splitlines()


def check_impacts_mpi(args):
    spheres = staggered_impacts()
    steps, every = 2000, 500
    every_step = "neigh_modify every 1 delay 0 check no\n"  # migration whenever a sphere crosses
    one, _, _ = run_case(args, spheres, steps, every=every, impacts=True, extra=every_step)
    two, _, _ = run_case(args, spheres, steps, every=every, procs=2, impacts=True,
                         extra=every_step)
    with open(os.path.join(two, "log.case")) as f:
        check("2 by 1 by 1 MPI processor grid" in f.read(), "2-rank run has a 2 x 1 x 1 grid")
    rows = [r for _, (_, _, rr) in sorted(impacts_files(one).items()) for r in rr]
    check(len(rows) == len(spheres) and sorted(int(r["particle"]) for r in rows)
          == list(range(1, len(spheres) + 1)), f"{len(rows)} rows, one per sphere")
    check(len({r["time_s"] for r in rows}) > 4, "impacts spread over several steps and files")
    ghost = [r for r in rows if int(r["particle"]) == 9]
    check(ghost and int(ghost[0]["tri"]) == 4, "the sphere from rank 0's side hit triangle 4")
    for step in range(every, steps + 1, every):
        a, b = file_lines(one, step), file_lines(two, step)
        check(a == b, f"impacts_{step}.csv: 1 and 2 ranks identical ({len(a) - 9} rows)")


def check_impacts_restart(args):
    spheres = staggered_impacts()[:8]
    steps, split, every = 2000, 1200, 500  # impacts between 1000 and 1200 are pending at split
    straight, _, _ = run_case(args, spheres, steps, every=every, impacts=True)
    workdir = new_workdir("wear_siem_impacts_restart_")
    write_data(os.path.join(workdir, "data.lmp"), spheres)
    first = (setup_lines() + wear_fix(every, impacts=True) + TAIL.format(thermo=100, steps=split)
             + "write_restart mid.restart\n")
    run_erodem(args, workdir, first)
    second = ("atom_style granular\natom_modify map array\nboundary f f f\nnewton off\n"
              "communicate single vel yes\nunits si\nread_restart mid.restart\n"
              "neighbor 0.0005 bin\nneigh_modify delay 0\n" + contact_lines()
              + wear_fix(every, impacts=True) + TAIL.format(thermo=100, steps=steps - split))
    proc = run_erodem(args, workdir, second)
    # LIGGGHTS 3.8's read_restart starts the clock at 0 at the restart step (docs/dem_stage.md):
    # the restarted run's times are the straight run's plus this offset, which the fix applies
    # to the rows it carried over (and says so in a warning).
    t_split = next(row[1] for row in thermo_rows(workdir) if row[0] == split)  # second log
    offset = t_split - split * DT
    check(offset == 0.0 or "impact times carried over from before the restart are shifted" in
          proc.stdout, f"clock after the restart: {t_split:g} s at step {split} (offset "
          f"{offset:g} s; warned if nonzero)")
    straight_files, restarted_files = impacts_files(straight), impacts_files(workdir)
    pending = [r for r in straight_files[1500][2] if r["time_s"] <= split * DT]
    check(len(pending) > 0, f"{len(pending)} impact(s) between the last file before the split "
          "and the split, carried by the restart file")
    for step in range(every, steps + 1, every):
        (ma, _, a), (mb, _, b) = straight_files[step], restarted_files[step]
        shift = offset if step > split else 0.0
        # The first window after the split starts at the shifted last file's time, but not
        # before `start` (0 here), which the restarted run compares with its own clock.
        expected = {k: float(ma[k]) + shift for k in ("window_start_s", "window_end_s", "time")}
        expected["window_start_s"] = max(expected["window_start_s"], 0.0)
        same_meta = all(abs(float(mb[k]) - v) < 1e-15 for k, v in expected.items())
        same_rows = len(a) == len(b) and all(
            abs(rb["time_s"] - ra["time_s"] - shift) < 1e-15 and
            all(rb[k] == ra[k] for k in IMPACTS_HEADER[1:]) for ra, rb in zip(a, b))
        check(same_meta and same_rows and int(mb["impacts"]) == len(b),
              f"impacts_{step}.csv: restarted run = straight run ({len(a)} rows; times "
              f"{shift:+g} s)")


def check_slide_edge(args):
    """A sphere sliding under gravity across the edge between triangles 1 and 0 (the strip's
    diagonal y = x + 0.02, coplanar) during one contact: one impact; E_shear, summed over the
    triangles, follows the analytic Coulomb work E(t) = mu m g (v0 t - 1.75 mu g t^2) at every
    output, across the crossing; triangle 1 holds E(t_cross) and triangle 0 the rest."""
    g, v0 = 9.81, 1.0
    settle = RADIUS - MASS * g / KN  # resting on the wall: static overlap m g / k_n
    steps, every = 10000, 1000
    y0 = 0.002
    x_cross = y0 - 0.02               # the diagonal at y0
    x0 = x_cross - 5.0e-5             # 50 um before it: crosses after ~50 us of 100 us
    workdir, (_, _, rows), _ = run_case(args, [(x0, y0, settle, v0, 0.0, 0.0, 0.0, 0.0, 0.0)],
                                        steps, every=every, gravity=g, impacts=True)

    def coulomb_work(t):
        return MU * MASS * g * (v0 * t - 1.75 * MU * g * t * t)

    # Centre position x(t) = x0 + v0 t - mu g t^2 / 2 (friction decelerates the centre by mu g).
    a = MU * g
    t_cross = (v0 - math.sqrt(v0 * v0 - 2.0 * a * (x_cross - x0))) / a
    tri = by_tri(rows)
    check(rel(tri[1]["E_shear_J"], coulomb_work(t_cross)) < 0.01,
          f"before the edge (triangle 1): E_shear {tri[1]['E_shear_J']:.6e} J vs analytic "
          f"E(t_cross = {t_cross * 1e6:.2f} us) = {coulomb_work(t_cross):.6e} J")
    e_after = coulomb_work(steps * DT) - coulomb_work(t_cross)
    check(rel(tri[0]["E_shear_J"], e_after) < 0.01,
          f"after the edge (triangle 0): E_shear {tri[0]['E_shear_J']:.6e} J vs analytic "
          f"{e_after:.6e} J")
    check(all(r["E_shear_J"] == 0 for r in rows if int(r["tri"]) not in (0, 1)),
          "no other triangle touched")
    worst = 0.0
    for step in range(every, steps + 1, every):
        total = sum(r["E_shear_J"] for r in read_csv(os.path.join(workdir, "wear_%d.csv"
                                                                   % step))[2])
        worst = max(worst, rel(total, coulomb_work(step * DT)))
    check(worst < 0.01, f"E_shear summed over the triangles = analytic E(t) at every output "
          f"({steps // every} outputs, the crossing between the 5th and 6th): worst "
          f"{worst:.3%}")
    impact_rows = [r for _, (_, _, rr) in sorted(impacts_files(workdir).items()) for r in rr]
    n_wear = sum(r["impacts"] for r in rows)
    check(len(impact_rows) == 1 and n_wear == 1 and int(impact_rows[0]["tri"]) == 1,
          f"one impact for the whole slide ({len(impact_rows)} impact rows, wear CSV counts "
          f"{n_wear:g}), on triangle 1 where it began")


VGROOVE = os.path.join(HERE, "vgroove.stl")


def check_two_facets(args):
    """A sphere fired into the valley of vgroove.stl (two planes at +-45 deg about the x axis)
    touches both planes at once, one contact each (triangles 0 and 2). Each contact's E_shear vs
    the reference integrating the two contacts separately (reference_contact.simulate_planes):
    within 1 % at dt = 1e-8 s, within 2 % at 20 x that (70 steps per contact), where the
    trapezoid rule needs each contact's own previous force (one record per particle and mesh
    falls back to F(n+1) alone there, +7 % at 45 deg)."""
    s = 1.0 / math.sqrt(2.0)
    planes = [((0.0, 0.0, 0.0), (0.0, -s, s)), ((0.0, 0.0, 0.0), (0.0, s, s))]
    z0 = (RADIUS + GAP) / s  # the same gap to both planes
    v0 = (1.0, 0.0, -1.0)
    # Starts 5 um before x = 0, the 2-rank boundary: it changes rank in mid-contact (~14 um).
    sphere = (-5.0e-6, 0.0, z0) + v0 + (0.0, 0.0, 0.0)
    steps = 2000
    r_ref = ref.simulate_planes([0.0, 0.0, z0], list(v0), [0.0, 0.0, 0.0], RADIUS, DENSITY, KN,
                                KT, GAMMA_N, MU, steps * DT, H_REF, planes)
    check(r_ref["impacts"] == [1, 1] and r_ref["E_shear"][0] > 0 and
          rel(r_ref["E_shear"][0], r_ref["E_shear"][1]) < 1e-9,
          f"reference: one contact with each plane, E_shear {r_ref['E_shear'][0]:.6e} J each "
          "(mirror images)")
    for label, dt, tol in (("dt = 1e-8 s", DT, 0.01), ("dt = 2e-7 s", 20 * DT, 0.02)):
        _, (_, _, rows), _ = run_case(args, [sphere], int(round(steps * DT / dt)), dt=dt,
                                      mesh=VGROOVE)
        tri = by_tri(rows)
        for t, k in ((0, 0), (2, 1)):
            err = rel(tri[t]["E_shear_J"], r_ref["E_shear"][k])
            check(err < tol, f"{label}: triangle {t} (plane {'AB'[k]}): E_shear "
                  f"{tri[t]['E_shear_J']:.6e} J vs reference {r_ref['E_shear'][k]:.6e} J "
                  f"({err:.2%}, {tol:.0%} allowed)")
        n_impacts = sum(r["impacts"] for r in rows)
        check(n_impacts == 1 and tri[1]["E_shear_J"] == 0 and tri[3]["E_shear_J"] == 0,
              f"{label}: one impact (one contact episode with the wall: {n_impacts:g}), "
              "triangles 1 and 3 untouched")
    # The per-contact records migrate and restart: at the coarse step (where they matter most)
    # a 2-rank run, the sphere changing rank in mid-contact, and a run split by a restart in
    # mid-contact equal the 1-rank straight run.
    dt, n = 20 * DT, steps // 20
    every_step = "neigh_modify every 1 delay 0 check no\n"  # migrate as soon as it crosses
    _, (_, _, one), _ = run_case(args, [sphere], n, dt=dt, mesh=VGROOVE, extra=every_step)
    _, (_, _, two), _ = run_case(args, [sphere], n, dt=dt, mesh=VGROOVE, extra=every_step,
                                 procs=2)
    workdir = new_workdir("wear_siem_vgroove_restart_")
    write_data(os.path.join(workdir, "data.lmp"), [sphere])
    split = 40  # 8 us: both contacts under way
    run_erodem(args, workdir, setup_lines(dt=dt, mesh=VGROOVE) + wear_fix(n)
               + TAIL.format(thermo=10, steps=split) + "write_restart mid.restart\n")
    run_erodem(args, workdir, "atom_style granular\natom_modify map array\nboundary f f f\n"
               "newton off\ncommunicate single vel yes\nunits si\nread_restart mid.restart\n"
               "neighbor 0.0005 bin\nneigh_modify delay 0\n" + contact_lines(dt=dt, mesh=VGROOVE)
               + wear_fix(n) + TAIL.format(thermo=10, steps=n - split))
    restarted = read_csv(os.path.join(workdir, "wear_%d.csv" % n))[2]
    a = by_tri(one)
    for label, rows in (("2 ranks", two), ("restart at 8 us", restarted)):
        b = by_tri(rows)
        check(all(rel(b[t]["E_shear_J"], a[t]["E_shear_J"]) < 1e-9 for t in (0, 2)) and
              all(b[t]["impacts"] == a[t]["impacts"] for t in range(4)),
              f"dt = 2e-7 s, {label}: E_shear {b[0]['E_shear_J']:.9e} / {b[2]['E_shear_J']:.9e} J "
              f"= 1 rank straight {a[0]['E_shear_J']:.9e} / {a[2]['E_shear_J']:.9e} J")


def check_errors(args):
    base = setup_lines()
    cases = [
        ("unknown mesh id", "fix wear all wear/siem mesh nosuch flow_pressure 1e9\n",
         "mesh 'nosuch' not found"),
        ("missing flow_pressure", "fix wear all wear/siem mesh wall k 4\n",
         "keyword 'flow_pressure' is required"),
        ("negative flow_pressure", "fix wear all wear/siem mesh wall flow_pressure -5\n",
         "flow_pressure '-5' invalid; must be a number > 0 [Pa]"),
        ("zero flow_pressure", "fix wear all wear/siem mesh wall flow_pressure 0\n",
         "flow_pressure '0' invalid; must be a number > 0 [Pa]"),
        ("flow_pressure not a number", "fix wear all wear/siem mesh wall flow_pressure abc\n",
         "flow_pressure 'abc' invalid; must be a number > 0 [Pa]"),
        ("mesh not used by wall/gran",
         f"fix inlet all mesh/surface file {MESH} type 1 move 0 0 0.005\n"
         "fix wear all wear/siem mesh inlet flow_pressure 1e9\n",
         "mesh 'inlet' is not a wall mesh"),
        ("not a mesh fix", "fix wear all wear/siem mesh grav flow_pressure 1e9\n",
         "'grav' is a fix gravity, not a fix mesh/surface"),
        ("unknown keyword", "fix wear all wear/siem mesh wall flow_pressure 1e9 colour red\n",
         "unknown keyword 'colour'; valid: mesh, flow_pressure, k, start, wall_density, file, "
         "impacts"),
        ("impacts without a value",
         "fix wear all wear/siem mesh wall flow_pressure 1e9 file a.csv every 10 impacts\n",
         "keyword 'impacts' needs a value; must be a file name pattern with exactly one '*'"),
        ("impacts followed by a keyword",
         "fix wear all wear/siem mesh wall flow_pressure 1e9 impacts file a.csv every 10\n",
         "keyword 'impacts' needs a value; must be a file name pattern with exactly one '*'"),
        ("impacts pattern without *",
         "fix wear all wear/siem mesh wall flow_pressure 1e9 file a.csv every 10 impacts i.csv\n",
         "impacts 'i.csv' invalid; must be a file name pattern with exactly one '*'"),
        ("impacts pattern with two *",
         "fix wear all wear/siem mesh wall flow_pressure 1e9 file a.csv every 10 impacts i*_*.csv\n",
         "impacts 'i*_*.csv' invalid; must be a file name pattern with exactly one '*'"),
        ("impacts without every",
         "fix wear all wear/siem mesh wall flow_pressure 1e9 impacts i_*.csv\n",
         "'impacts' needs 'file PATH every N'"),
        ("file without every", "fix wear all wear/siem mesh wall flow_pressure 1e9 file a.csv\n",
         "keyword 'file' takes file PATH every N; missing 'every'"),
        ("file every 0", "fix wear all wear/siem mesh wall flow_pressure 1e9 file a.csv every 0\n",
         "file N '0' invalid; must be an integer >= 1"),
        ("k not positive", "fix wear all wear/siem mesh wall flow_pressure 1e9 k 0\n",
         "k '0' invalid; must be a number > 0"),
        ("no mesh", "fix wear all wear/siem flow_pressure 1e9\n",
         "keyword 'mesh' is required: mesh MESHID [MESHID ...]"),
        ("keyword twice", "fix wear all wear/siem mesh wall flow_pressure 1e9 k 4 k 5\n",
         "keyword 'k' given twice"),
        ("start negative", "fix wear all wear/siem mesh wall flow_pressure 1e9 start -1\n",
         "start '-1' invalid; must be a number >= 0 [s]"),
        ("two fixes on one mesh", "fix wear all wear/siem mesh wall flow_pressure 1e9\n"
         "fix wear2 all wear/siem mesh wall flow_pressure 1e9\n",
         "mesh 'wall' already has a fix wear/siem"),
    ]
    for label, line, expected in cases:
        workdir = new_workdir("wear_siem_err_")
        write_data(os.path.join(workdir, "data.lmp"), [sphere_at(0, 1.0, -1.0)])
        proc = run_erodem(args, workdir, base + line + "run 0\n", expect_fail=True)
        out = proc.stdout + proc.stderr
        errors = [l for l in out.splitlines() if l.startswith("ERROR")]
        check(proc.returncode != 0 and len(errors) == 1
              and proc.stdout.splitlines()[-1] == errors[0]
              and "fix wear/siem: " + expected in errors[0]
              and "Segmentation" not in out and "signal" not in out.lower(),
              f"{label}: {errors[0] if errors else 'no ERROR line'}")


CHECKS = {"oblique": check_oblique, "normal": check_normal, "conditions": check_conditions,
          "touched": check_touched, "window": check_window, "mpi": check_mpi,
          "restart": check_restart, "lifecycle": check_lifecycle,
          "errors": check_errors, "impacts": check_impacts, "impacts_mpi": check_impacts_mpi,
          "impacts_restart": check_impacts_restart, "slide_edge": check_slide_edge,
          "two_facets": check_two_facets}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("check", choices=sorted(CHECKS))
    parser.add_argument("--erodem", required=True)
    parser.add_argument("--mpirun", default="mpirun")
    args = parser.parse_args()
    CHECKS[args.check](args)
    if failures:
        sys.exit("%d check(s) failed; run directories kept: %s"
                 % (len(failures), " ".join(workdirs)))
    for path in workdirs:
        shutil.rmtree(path, ignore_errors=True)


if __name__ == "__main__":
    main()
