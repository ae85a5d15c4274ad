#!/usr/bin/python3
"""Checks of coarse graining through erodem (`coarsegraining`, the parcel contact law in pair gran
and fix wall/gran, particletemplate/sphere and set diameter with the originals' sizes, fix
cfd/frozen with the per-type alpha; docs/command_coarsegraining.md), by ctest.

A parcel of alpha^3 originals has diameter alpha d and the originals' density. Every script below
gives the ORIGINALS' sizes and contact law (as a LIGGGHTS-PFM script does) and lets erodem scale.
References are independent of erodem's code: the textbook contact integration of
tests/plugins/wear_siem/reference_contact.py, the analytic damped oscillator, dimensional analysis
(a parcel impact is one original impact stretched alpha times in length and time), conservation
laws, and other erodem runs (ranks, restart).

  contact_law   one wall impact (sticking 45 deg, gross sliding 9.5 deg) at alpha = 3 vs the
                original, friction unchanged: the impacts file's row weight 27 (parcel) and 1; rebound velocity equal (1e-4), contact time ratio
                alpha (one step), impulse ratio alpha^3, E_shear ratio alpha^3 (0.5 %); the
                original's E_shear vs the reference (1 %); the log's table of the parcel law; the
                set diameter of the original gives the parcel's mass alpha^3 m.
  hertz         model hertz (E, nu, e, f_s unchanged, nothing scaled): the same ratios as
                contact_law (rebound 1e-3, contact time alpha, E_shear alpha^3 at 0.5 %).
  restitution   head-on wall impact at alpha = 3: rebound ratio = the set e = 0.80 (analytic,
                0.5 %); without erodem's damping scaling it would be ~0.5 (shown by the reference).
  friction      `friction sqrt_alpha`: parcel/original E_shear ratio = the reference's ratio at
                f_s/sqrt(alpha) (1 %), in gross sliding (about alpha^2.5) and in stick-slip.
  pair          two parcels colliding obliquely vs two originals with the same velocities:
                velocities after equal (1e-4), momentum conserved (1e-12), normal relative
                velocity ratio = e (1 %), parcel kinetic energy lost = alpha^3 x the originals'.
  free_flight   a parcel and an original released with the same velocity in the same frozen
                field (drag, Saffman lift, buoyancy, gravity) follow the same trajectory (1e-9).
  spin          after a wall impact the parcel spins at 1/alpha of the original (surface speed
                kept, 1e-3); in gas with Magnus lift and fluid torque, a parcel with that spin and
                an original keep the same trajectory and spin ratio (1e-9), the parcel's Magnus
                lift alpha^3 the original's: fix cfd/frozen evaluates the originals' spin alpha
                omega_p, torque alpha^4 (coarse_graining.h).
  collisions    an elastic granular gas of the same kg as originals and as parcels (alpha 2, 3):
                collisions per particle and s ratio 1/alpha (20 %, statistical), printed.
  insertion     particletemplate/sphere given the original's radius inserts parcels of radius
                alpha r; the same mass of feed is alpha^3 fewer particles.
  mpi           the wall impacts on 2 ranks (the wall across the rank boundary) equal 1 rank.
  restart       a run split by write_restart/read_restart in mid-contact equals the straight run
                (1e-6; the original's restart deviates as much).
  restart_alpha a restart file written at alpha 3 on 2 ranks, resumed on 2 ranks: another alpha,
                no coarsegraining command or another friction rule refused by name, the same
                alpha runs and writes the record on; an originals' file is warned about.
  errors        bad input refused by name: alpha < 1, not the first command, per_type with too few
                values, two parcel alphas in one contact, create_atoms and
                rolling friction under coarse graining; model_check warn runs them with a warning.
"""
import argparse
import glob
import math
import os
import shutil
import subprocess
import sys
import tempfile

# reference_contact (tests/plugins/wear_siem) and liggghts_log (tests/plugins) come from the
# PYTHONPATH the ctest registration sets.
import reference_contact as ref
from liggghts_log import MPI_ENV, thermo

HERE = os.path.dirname(os.path.abspath(__file__))

STRIP = os.path.join(HERE, "..", "wear_siem", "strip.stl")

# The originals (wear_siem's test sphere: kn/kt in the paper's ratio, scaled so overlaps stay small).
RADIUS = 1.0e-3
DENSITY = 2500.0
MASS = DENSITY * 4.0 / 3.0 * math.pi * RADIUS ** 3
KN, KT, MU, E_REST = 2.1e6, 6.0e5, 0.3, 0.8
GAMMA_WALL = ref.damping_per_mass(E_REST, KN, MASS)        # 1/s, m_eff = m
GAMMA_PAIR = ref.damping_per_mass(E_REST, KN, 0.5 * MASS)  # 1/s, m_eff = m/2
ALPHA = 3.0
DT = 1.0e-8
GAP = 1.0e-7

failures = []
workdirs = []  # removed at the end unless a check failed


def check(ok, message):
    print(("ok   " if ok else "FAIL ") + message)
    if not ok:
        failures.append(message)


def rel(a, b):
    return abs(a - b) / max(abs(b), 1e-300)


def run_erodem(args, script, procs=1, expect_fail=False, files=()):
    workdir = tempfile.mkdtemp(prefix="cg_")
    workdirs.append(workdir)
    for name, text in files:
        with open(os.path.join(workdir, name), "w") as f:
            f.write(text)
    with open(os.path.join(workdir, "in.case"), "w") as f:
        f.write(script)
    cmd = [args.erodem, "-in", "in.case", "-log", "log.case"]
    if procs > 1:
        cmd = [args.mpirun, "-np", str(procs)] + cmd
    proc = subprocess.run(cmd, cwd=workdir, env=dict(os.environ, **MPI_ENV), capture_output=True,
                          text=True, errors="replace", timeout=300)
    if not expect_fail and proc.returncode != 0:
        sys.exit("FAIL: erodem exited %d in %s\n%s%s" % (proc.returncode, workdir,
                                                        proc.stdout[-3000:], proc.stderr[-3000:]))
    return workdir, proc


def data_file(spheres, radius, ntypes=1, box=(-0.03, 0.03, -0.01, 0.01, -0.005, 0.012)):
    """spheres: (x, y, z, vx, vy, vz); sphere i has type min(i, ntypes)."""
    lines = ["LIGGGHTS data: coarse-graining test spheres (SI)", "", "%d atoms" % len(spheres),
             "%d atom types" % ntypes, "%r %r xlo xhi" % box[0:2], "%r %r ylo yhi" % box[2:4],
             "%r %r zlo zhi" % box[4:6], "", "Atoms", ""]
    lines += ["%d %d %r %r %r %r %r" % (i, min(i, ntypes), 2 * radius, DENSITY, s[0], s[1], s[2])
              for i, s in enumerate(spheres, start=1)]
    lines += ["", "Velocities", ""]
    lines += ["%d %r %r %r %r %r %r" % ((i,) + tuple(s[3:6]) + tuple((list(s[6:9]) + [0, 0, 0])[:3]))
              for i, s in enumerate(spheres, start=1)]
    return "\n".join(lines) + "\n"


def head(alpha, extra_cg=""):
    return (f"coarsegraining {alpha!r}{extra_cg}\n" if alpha != 1.0 else "") + """atom_style granular
atom_modify map array
boundary f f f
newton off
communicate single vel yes
units si
"""


CONTACT = f"""fix m1 all property/global kn peratomtypepair 1 {KN!r}
fix m2 all property/global kt peratomtypepair 1 {KT!r}
fix m3 all property/global gamman peratomtypepair 1 {{gamman!r}}
fix m4 all property/global gammat peratomtypepair 1 0.0
fix m5 all property/global coefficientFriction peratomtypepair 1 {MU!r}
pair_style gran model hooke/stiffness tangential history
pair_coeff * *
timestep {DT!r}
"""

# Hertz with the Young's modulus of quartz sand (peak overlap 0.3 % of R at 1.4 m/s): LIGGGHTS'
# model hertz, which erodem leaves unscaled (its stiffness and damping follow from R and m).
HERTZ = f"""hard_particles yes
fix m1 all property/global youngsModulus peratomtype 7.0e10
fix m2 all property/global poissonsRatio peratomtype 0.25
fix m3 all property/global coefficientRestitution peratomtypepair 1 {E_REST!r}
fix m5 all property/global coefficientFriction peratomtypepair 1 {MU!r}
pair_style gran model hertz tangential history
pair_coeff * *
timestep {DT!r}
"""

WALL = f"""fix wall all mesh/surface file {STRIP} type 1
fix wg all wall/gran model hooke/stiffness tangential history mesh n_meshes 1 meshes wall
fix wear all wear/siem mesh wall flow_pressure 1e9 file wear_*.csv every {{steps}} impacts impacts_*.csv
"""

TAIL = """fix integr all nve/sphere
variable vx1 equal vx[1]
variable vz1 equal vz[1]
variable z1 equal z[1]
variable m1 equal mass[1]
variable wy1 equal omegay[1]
thermo_style custom step time f_wear v_vx1 v_vz1 v_z1 v_m1 v_wy1
thermo_modify format float %.15g
thermo 1
run {steps}
"""


def wall_impact(args, alpha, vx, vz, extra_cg="", procs=1, split=None, hertz=False):
    """One sphere of the ORIGINAL's size (set diameter) hitting strip.stl at (vx, vz); the script
    is the same for every alpha apart from the coarsegraining line. Returns (log rows, workdir)."""
    steps = int(round(alpha * 2500))  # approach, contact (~14 us x alpha), flight
    z0 = alpha * RADIUS + GAP
    spheres = [(-0.01833, -0.00167, z0, vx, 0.0, vz)]
    setup = (head(alpha, extra_cg) + f"processors {procs} 1 1\nread_data data.lmp\n"
             f"set type 1 diameter {2 * RADIUS!r}\n"
             f"neighbor {0.5 * alpha * RADIUS!r} bin\nneigh_modify delay 0\n"
             + CONTACT.format(gamman=GAMMA_WALL) + WALL.format(steps=steps))
    if hertz:
        setup = setup.replace(CONTACT.format(gamman=GAMMA_WALL), HERTZ).replace(
            "wall/gran model hooke/stiffness", "wall/gran model hertz")
    files = [("data.lmp", data_file(spheres, RADIUS))]
    if split is None:
        workdir, proc = run_erodem(args, setup + TAIL.format(steps=steps), procs, files=files)
        return thermo(os.path.join(workdir, "log.case"))[1], workdir, proc
    first = setup + TAIL.format(steps=split) + "write_restart split.restart\n"
    workdir, _ = run_erodem(args, first, procs, files=files)
    second = (head(alpha, extra_cg) + "atom_modify map array\nread_restart split.restart\n"
              "newton off\ncommunicate single vel yes\n"
              f"neighbor {0.5 * alpha * RADIUS!r} bin\nneigh_modify delay 0\n"
              + CONTACT.format(gamman=GAMMA_WALL).replace("pair_style gran", "pair_style gran")
              + WALL.format(steps=steps - split) + TAIL.format(steps=steps - split))
    second = second.replace("atom_style granular\n", "").replace("boundary f f f\n", "") \
                   .replace("units si\n", "")
    with open(os.path.join(workdir, "in.second"), "w") as f:
        f.write(second)
    cmd = [args.erodem, "-in", "in.second", "-log", "log.second"]
    if procs > 1:
        cmd = [args.mpirun, "-np", str(procs)] + cmd
    proc = subprocess.run(cmd, cwd=workdir, env=dict(os.environ, **MPI_ENV), capture_output=True,
                          text=True, errors="replace", timeout=300)
    if proc.returncode != 0:
        sys.exit("FAIL: resumed run exited %d\n%s" % (proc.returncode, proc.stdout[-3000:]))
    return thermo(os.path.join(workdir, "log.second"))[1], workdir, proc


def impact_summary(rows, alpha):
    """Rebound velocity, contact time (steps with overlap > 0), E_shear, mass of a wall impact."""
    radius = alpha * RADIUS
    touching = [r for r in rows if r[5] < radius]
    last = rows[-1]
    return {"vx": last[3], "vz": last[4], "contact_steps": len(touching), "E": last[2],
            "m": last[6], "wy": last[7]}


def reference_impact(alpha, vx, vz, mu, kn, kt, gamma_n, t_end, h=1.0e-9):
    return ref.simulate([0.0, 0.0, alpha * RADIUS + GAP], [vx, 0.0, vz], [0.0, 0.0, 0.0],
                        alpha * RADIUS, DENSITY, kn, kt, gamma_n, mu, t_end, h)


IMPACTS = (("sticking (45 deg)", 1.0, -1.0), ("gross sliding (9.5 deg)", 3.0, -0.5))


def impact_weights(workdir):
    """The `weight` column of the run's impacts files (fix wear/siem ... impacts)."""
    from erodem.post.impacts import read_impacts
    files = sorted(glob.glob(os.path.join(workdir, "impacts_*.csv")))
    return list(read_impacts(files, quiet=True).weight) if files else []


def check_contact_law(args):
    for label, vx, vz in IMPACTS:
        rows_o, dir_o, _ = wall_impact(args, 1.0, vx, vz)
        rows_p, dir_p, proc = wall_impact(args, ALPHA, vx, vz)
        w_o, w_p = impact_weights(dir_o), impact_weights(dir_p)
        check(w_o == [1.0] and w_p == [ALPHA ** 3],
              f"{label}: the impact row carries the weight alpha^3: parcel {w_p}, original {w_o}")
        o, p = impact_summary(rows_o, 1.0), impact_summary(rows_p, ALPHA)
        check(rel(p["m"], ALPHA ** 3 * MASS) < 1e-9,
              f"{label}: set diameter of the original gives the parcel mass alpha^3 m "
              f"({p['m']:.6e} kg)")
        check(rel(p["vx"], o["vx"]) < 1e-4 and rel(p["vz"], o["vz"]) < 1e-4,
              f"{label}: rebound equal: parcel ({p['vx']:.6f}, {p['vz']:.6f}), original "
              f"({o['vx']:.6f}, {o['vz']:.6f}) m/s")
        check(abs(p["contact_steps"] - ALPHA * o["contact_steps"]) <= 1.5,
              f"{label}: contact time ratio {p['contact_steps'] / o['contact_steps']:.4f} "
              f"(alpha = {ALPHA:g}; {p['contact_steps']} vs {o['contact_steps']} steps)")
        impulse_o = MASS * math.hypot(o["vx"] - vx, o["vz"] - vz)
        impulse_p = p["m"] * math.hypot(p["vx"] - vx, p["vz"] - vz)
        check(rel(impulse_p / impulse_o, ALPHA ** 3) < 1e-3,
              f"{label}: impulse ratio {impulse_p / impulse_o:.4f} (alpha^3 = {ALPHA ** 3:g})")
        check(rel(p["E"] / o["E"], ALPHA ** 3) < 5e-3,
              f"{label}: E_shear ratio {p['E'] / o['E']:.4f} (alpha^3 = {ALPHA ** 3:g}); "
              f"original {o['E']:.6e} J, parcel {p['E']:.6e} J")
        r = reference_impact(1.0, vx, vz, MU, KN, KT, GAMMA_WALL, 2500 * DT)
        check(rel(o["E"], r["E_shear"]) < 0.01,
              f"{label}: original's E_shear vs the reference integration ({rel(o['E'], r['E_shear']):.3%})")
        log = proc.stdout
        table = [l.strip() for l in log.splitlines() if l.startswith("  ")]
        want = ["kn 1-1: 2.1e+06 -> 6.3e+06 N/m (alpha 3)",
                "kt 1-1: 600000 -> 1.8e+06 N/m (alpha 3)",
                "gamman 1-1: %.6g -> %.6g 1/s (alpha 3)" % (GAMMA_WALL, GAMMA_WALL / 3),
                "coefficientFriction 1-1: 0.3 -> 0.3 - (alpha 3)"]
        check(all(w in table for w in want),
              f"{label}: the log's table of the parcel law: " + "; ".join(
                  l for l in table if "->" in l))


def check_hertz(args):
    """model hertz with E, nu, e, f_s unchanged: nothing to scale, the parcel's impact is the
    original's magnified (Hertz: k ~ E sqrt(R delta) ~ alpha at delta ~ alpha)."""
    for label, vx, vz in IMPACTS:
        o = impact_summary(wall_impact(args, 1.0, vx, vz, hertz=True)[0], 1.0)
        rows_p, _, proc = wall_impact(args, ALPHA, vx, vz, hertz=True)
        p = impact_summary(rows_p, ALPHA)
        check(rel(p["vx"], o["vx"]) < 1e-3 and rel(p["vz"], o["vz"]) < 1e-3,
              f"hertz, {label}: rebound equal: parcel ({p['vx']:.6f}, {p['vz']:.6f}), original "
              f"({o['vx']:.6f}, {o['vz']:.6f}) m/s")
        check(abs(p["contact_steps"] - ALPHA * o["contact_steps"]) <= 3,
              f"hertz, {label}: contact time ratio {p['contact_steps'] / o['contact_steps']:.4f}")
        check(rel(p["E"] / o["E"], ALPHA ** 3) < 5e-3,
              f"hertz, {label}: E_shear ratio {p['E'] / o['E']:.4f} (alpha^3 = {ALPHA ** 3:g})")
        check("coefficientFriction 1-1: 0.3 -> 0.3 - (alpha 3)" in proc.stdout and
              "kn 1-1" not in proc.stdout,
              f"hertz, {label}: only the friction is in the log's parcel law (nothing else to scale)")


def check_restitution(args):
    rows, _, _ = wall_impact(args, ALPHA, 0.0, -1.0)
    p = impact_summary(rows, ALPHA)
    check(rel(p["vz"], E_REST) < 5e-3, f"head-on impact at alpha 3: rebound ratio {p['vz']:.5f} "
          f"(set e = {E_REST})")
    # What the parcel would get with the original's gamman unscaled (mass-specific), analytic:
    m_p = ALPHA ** 3 * MASS
    e_unscaled = ref.restitution(GAMMA_WALL, ALPHA * KN, m_p)
    e_scaled = ref.restitution(GAMMA_WALL / ALPHA, ALPHA * KN, m_p)
    check(rel(e_scaled, E_REST) < 1e-9 and e_unscaled < 0.6,
          f"analytic: gamman / alpha keeps e = {e_scaled:.4f}; the original's gamman would give "
          f"{e_unscaled:.3f}")


def check_friction(args):
    for label, vx, vz in IMPACTS:
        rows_o, _, _ = wall_impact(args, 1.0, vx, vz)
        rows_p, _, proc = wall_impact(args, ALPHA, vx, vz, extra_cg=" friction sqrt_alpha")
        o, p = impact_summary(rows_o, 1.0), impact_summary(rows_p, ALPHA)
        mu_p = MU / math.sqrt(ALPHA)
        r_o = reference_impact(1.0, vx, vz, MU, KN, KT, GAMMA_WALL, 2500 * DT)
        r_p = reference_impact(ALPHA, vx, vz, mu_p, ALPHA * KN, ALPHA * KT, GAMMA_WALL / ALPHA,
                               ALPHA * 2500 * DT, h=ALPHA * 1.0e-9)
        ratio, ratio_ref = p["E"] / o["E"], r_p["E_shear"] / r_o["E_shear"]
        check(rel(ratio, ratio_ref) < 0.01,
              f"{label}, f_s/sqrt(alpha): E_shear ratio {ratio:.4f} vs the reference's "
              f"{ratio_ref:.4f} (alpha^2.5 = {ALPHA ** 2.5:.4f}, alpha^3 = {ALPHA ** 3:g})")
        check("coefficientFriction 1-1: 0.3 -> %.6g -" % mu_p in proc.stdout,
              f"{label}: the log gives friction 0.3 -> {mu_p:.6g}")


def pair_run(args, alpha, offset):
    """Two spheres approaching along x at 1 m/s each, centres offset in y by offset x R, with the
    time step alpha x DT: the parcels' run is then the originals' one stretched alpha times."""
    r = alpha * RADIUS
    spheres = [(-1.05 * r, 0.0, 0.005, 1.0, 0.0, 0.0), (1.05 * r, offset * r, 0.005, -1.0, 0.0, 0.0)]
    steps = 10000
    script = (head(alpha) + "read_data data.lmp\n"
              f"set type 1 diameter {2 * RADIUS!r}\n"
              f"neighbor {0.5 * r!r} bin\nneigh_modify delay 0\n"
              + CONTACT.format(gamman=GAMMA_PAIR).replace(f"timestep {DT!r}",
                                                           f"timestep {alpha * DT!r}") +
              """fix integr all nve/sphere
variable px equal mass[1]*vx[1]+mass[2]*vx[2]
variable py equal mass[1]*vy[1]+mass[2]*vy[2]
variable a equal vx[1]
variable b equal vy[1]
variable c equal vx[2]
variable d equal vy[2]
variable e equal x[2]-x[1]
variable f equal y[2]-y[1]
thermo_style custom step v_px v_py ke
thermo_modify format float %.15g norm no
thermo {steps}
run {steps}
print "V1 ${{a}} ${{b}} V2 ${{c}} ${{d}} X ${{e}} ${{f}}"
""".format(steps=steps))
    workdir, proc = run_erodem(args, script, files=[("data.lmp", data_file(
        spheres, RADIUS, box=(-0.02, 0.02, -0.02, 0.02, 0.0, 0.01)))])
    rows = thermo(os.path.join(workdir, "log.case"))[1]
    words = next(l for l in proc.stdout.splitlines() if l.startswith("V1 ")).split()
    return rows, [float(w) for w in (words[1], words[2], words[4], words[5], words[7], words[8])]


def check_pair(args):
    rows_o, v_o = pair_run(args, 1.0, 0.6)
    rows_p, v_p = pair_run(args, ALPHA, 0.6)
    worst = max(abs(a - b) for a, b in zip(v_p[:4], v_o[:4]))
    check(worst < 1e-9, "oblique pair collision: velocities after equal to %.1e m/s: parcels %s, "
          "originals %s" % (worst, ["%.6f" % x for x in v_p[:4]], ["%.6f" % x for x in v_o[:4]]))
    m_p = ALPHA ** 3 * MASS
    check(abs(rows_p[-1][1]) < 1e-12 * m_p and abs(rows_p[-1][2]) < 1e-12 * m_p,
          f"pair collision: parcels' momentum conserved ({rows_p[-1][1]:.2e}, {rows_p[-1][2]:.2e})")
    lost_o = rows_o[0][3] - rows_o[-1][3]
    lost_p = rows_p[0][3] - rows_p[-1][3]
    check(lost_o > 0 and rel(lost_p / lost_o, ALPHA ** 3) < 1e-9,
          f"pair collision: kinetic energy lost, parcels / originals = {lost_p / lost_o:.9f} "
          f"(alpha^3 = {ALPHA ** 3:g}: what alpha^3 pairs of originals lose)")
    _, v_h = pair_run(args, ALPHA, 0.0)
    e = (v_h[2] - v_h[0]) / 2.0
    check(rel(e, E_REST) < 5e-3, f"head-on parcel collision: restitution {e:.5f} (set e = {E_REST}, "
          "gamman from m_eff = m/2)")


def check_free_flight(args):
    tmp = tempfile.mkdtemp(prefix="cg_field_")
    workdirs.append(tmp)
    field = os.path.join(tmp, "shear.h5")
    subprocess.run([args.make_field, field, "--box", "-0.001", "-0.001", "-0.001", "0.021",
                    "0.011", "0.011", "--cells", "3", "3", "3", "--U", "5", "0", "0", "--shear",
                    "200", "--rho", "1.2", "--nu", "1.5e-5"], check=True, capture_output=True)
    d = 100e-6
    traj = {}
    for alpha in (1.0, ALPHA):
        spheres = [(0.002, 0.004, 0.005, 0.0, 0.3, 0.2)]
        script = (head(alpha) + "read_data data.lmp\n"
                  f"set type 1 diameter {d!r}\n"
                  "neighbor 0.002 bin\nneigh_modify delay 0\n"
                  + CONTACT.format(gamman=GAMMA_WALL).replace(f"timestep {DT!r}", "timestep 1e-5")
                  + f"fix cfd all cfd/frozen file {field} lift saffman_mei buoyancy yes\n"
                  "fix grav all gravity 9.81 vector 0 0 -1\n"
                  """fix integr all nve/sphere
variable x1 equal x[1]
variable y1 equal y[1]
variable z1 equal z[1]
variable vx1 equal vx[1]
thermo_style custom step v_x1 v_y1 v_z1 v_vx1
thermo_modify format float %.17g
thermo 100
run 1000
""")
        box = (-0.001, 0.021, -0.001, 0.011, -0.001, 0.011)
        workdir, _ = run_erodem(args, script, files=[("data.lmp", data_file(spheres, d / 2, box=box))])
        traj[alpha] = thermo(os.path.join(workdir, "log.case"))[1]
    worst = max(0.0 if p == o else rel(p, o)
                for rp, ro in zip(traj[ALPHA], traj[1.0]) for p, o in zip(rp[1:], ro[1:]))
    moved = traj[1.0][-1][1] - traj[1.0][0][1]
    check(len(traj[ALPHA]) == len(traj[1.0]) == 11 and worst < 1e-9 and moved > 1e-3 and
          all(r[1] != 0 for r in traj[ALPHA]),
          f"free flight: parcel and original trajectories agree to {worst:.1e} (1e-9 allowed) "
          f"over {moved * 1000:.2f} mm")


def check_spin(args):
    # 1. The impact: a parcel leaves the wall with 1/alpha of the originals' spin (surface speed
    # kept), the convention fix cfd/frozen builds on.
    label, vx, vz = IMPACTS[0]
    o = impact_summary(wall_impact(args, 1.0, vx, vz)[0], 1.0)
    p = impact_summary(wall_impact(args, ALPHA, vx, vz)[0], ALPHA)
    check(abs(o["wy"]) > 10 and rel(ALPHA * p["wy"], o["wy"]) < 1e-3,
          f"{label}: spin after the impact: parcel {p['wy']:.4f} rad/s = original "
          f"{o['wy']:.4f} / alpha (ratio {o['wy'] / p['wy']:.5f})")
    # 2. After the impact, in uniform gas with drag, Magnus lift and fluid torque: the parcel
    # (spin omega / alpha) and the original (spin omega) keep the same trajectory and the spin
    # ratio; the parcel's Magnus lift is alpha^3 the original's (thermo f_cfd[4-6]: no vorticity,
    # so no Saffman lift).
    tmp = tempfile.mkdtemp(prefix="cg_field_")
    workdirs.append(tmp)
    field = os.path.join(tmp, "uniform.h5")
    subprocess.run([args.make_field, field, "--box", "-0.001", "-0.001", "-0.001", "0.021",
                    "0.011", "0.011", "--cells", "3", "3", "3", "--U", "5", "0", "0", "--shear",
                    "0", "--rho", "1.2", "--nu", "1.5e-5"], check=True, capture_output=True)
    d, w0 = 150e-6, o["wy"] * RADIUS / 75e-6   # the impact's surface speed on a 150 um original
    runs = {}
    for alpha in (1.0, ALPHA):
        spheres = [(0.002, 0.005, 0.005, o["vx"], 0.0, o["vz"], 0.0, w0 / alpha, 0.0)]
        script = (head(alpha) + "read_data data.lmp\n"
                  f"set type 1 diameter {d!r}\n"
                  "neighbor 0.002 bin\nneigh_modify delay 0\n"
                  + CONTACT.format(gamman=GAMMA_WALL).replace(f"timestep {DT!r}", "timestep 1e-6")
                  + f"fix cfd all cfd/frozen file {field} lift off magnus oesterle_dinh buoyancy no\n"
                  """fix integr all nve/sphere
variable x1 equal x[1]
variable z1 equal z[1]
variable wy1 equal omegay[1]
thermo_style custom step v_x1 v_z1 v_wy1 f_cfd[4] f_cfd[6]
thermo_modify format float %.17g
thermo 200
run 2000
""")
        box = (-0.001, 0.021, -0.001, 0.011, -0.001, 0.011)
        workdir, _ = run_erodem(args, script, files=[("data.lmp", data_file(spheres, d / 2, box=box))])
        runs[alpha] = thermo(os.path.join(workdir, "log.case"))[1]
    ro, rp = runs[1.0], runs[ALPHA]
    traj = max(max(rel(a[1], b[1]), rel(a[2], b[2])) for a, b in zip(rp, ro))
    spin = max(rel(ALPHA * a[3], b[3]) for a, b in zip(rp, ro))
    magnus = max(rel(a[5], ALPHA ** 3 * b[5]) for a, b in zip(rp, ro))
    decay = ro[-1][3] / ro[0][3]
    check(len(rp) == len(ro) == 11 and traj < 1e-9 and spin < 1e-9 and decay < 0.999,
          f"after the impact, in gas: trajectory equal to {traj:.1e}, spin ratio alpha to "
          f"{spin:.1e} while the spin relaxes to {decay:.4f} of its value")
    check(magnus < 1e-9 and abs(ro[0][5]) > 0,
          f"Magnus lift of the parcel = alpha^3 x the original's ({rp[0][5]:.4e} vs "
          f"{ro[0][5]:.4e} N, to {magnus:.1e})")


def check_collisions(args):
    """Particle-particle collisions of the same kg of solids as originals and as parcels: an
    elastic, frictionless granular gas (1 % solids by volume in a 50 mm periodic box, 1 mm
    originals, velocities uniform in [-1, 1] m/s). Collisions/s = the time-averaged number of
    contacts over the pair contact time (each contact lasts t_c = alpha pi sqrt(m/(2 k)) at e = 1).
    Kinetic theory: per particle n sigma <v_rel> with n ~ 1/alpha^3 and sigma ~ alpha^2, so a
    parcel collides 1/alpha as often as an original; per kg, parcel collisions fall as alpha^-4."""
    d, rho, kn, box, phi = 1.0e-3, 2650.0, 2100.0, 0.05, 0.01
    m0 = rho * math.pi / 6 * d ** 3
    per_particle = {}
    for alpha, t_run in ((1.0, 0.05), (2.0, 0.1), (3.0, 0.2)):
        tc = alpha * math.pi * math.sqrt(0.5 * m0 / kn)
        dt, steps = tc / 25, int(round(t_run / (tc / 25)))
        script = (head(alpha).replace("boundary f f f", "boundary p p p") + f"""region box block 0 {box} 0 {box} 0 {box} units box
create_box 1 box
neighbor {0.5 * d} bin
neigh_modify delay 0
fix m1 all property/global kn peratomtypepair 1 {kn}
fix m2 all property/global kt peratomtypepair 1 {kn}
fix m3 all property/global gamman peratomtypepair 1 0.0
fix m4 all property/global gammat peratomtypepair 1 0.0
fix m5 all property/global coefficientFriction peratomtypepair 1 0.0
pair_style gran model hooke/stiffness tangential history
pair_coeff * *
timestep {dt!r}
fix pts all particletemplate/sphere 15485863 atom_type 1 density constant {rho} radius constant {0.5 * d}
fix pdd all particledistribution/discrete 32452843 1 pts 1.0
fix ins all insert/pack seed 49979687 distributiontemplate pdd insert_every once overlapcheck yes all_in yes vel uniform 0 0 0 1 1 1 region box mass_in_region {phi * box ** 3 * rho!r}
fix integr all nve/sphere
compute cn all contact/atom
compute csum all reduce sum c_cn
variable csum equal c_csum
fix acc all ave/time 1 {steps} {steps} v_csum
run 1
run {steps}
variable n equal count(all)
variable m equal mass(all)
variable c equal f_acc
print "RESULT ${{n}} ${{m}} ${{c}}"
""")
        _, proc = run_erodem(args, script)
        w = next(l for l in proc.stdout.splitlines() if l.startswith("RESULT ")).split()
        n, mass, contacts = float(w[1]), float(w[2]), 0.5 * float(w[3])  # each contact twice
        rate = contacts / tc
        per_particle[alpha] = 2 * rate / n
        print(f"     alpha {alpha:g}: {int(n)} particles ({mass * 1000:.3f} g): {rate:.4g} "
              f"collisions/s, {rate / mass:.4g} per kg and s, {per_particle[alpha]:.2f} per "
              "particle and s")
    for alpha in (2.0, 3.0):
        ratio = per_particle[alpha] / per_particle[1.0]
        # statistical error: ~200 parcel collisions at alpha 3 (7 %)
        check(abs(ratio * alpha - 1.0) < 0.2,
              f"collisions per particle and s, alpha {alpha:g} / originals = {ratio:.3f} "
              f"(1/alpha = {1 / alpha:.3f}: per kg of feed a parcel flow collides 1/alpha as "
              "often, counted in originals' mass)")


def check_insertion(args):
    counts = {}
    for alpha in (1.0, 2.0):
        script = (head(alpha) + """region box block -0.01 0.01 -0.01 0.01 0 0.02 units box
create_box 1 box
neighbor 0.0005 bin
""" + CONTACT.format(gamman=GAMMA_WALL) + f"""fix pts all particletemplate/sphere 15485863 atom_type 1 density constant {DENSITY!r} radius constant 0.0005
fix pdd all particledistribution/discrete 32452843 1 pts 1.0
fix ins all insert/pack seed 49979687 distributiontemplate pdd insert_every once overlapcheck yes all_in yes region box mass_in_region 0.0006
fix integr all nve/sphere
compute rad all property/atom radius
compute rmax all reduce max c_rad
compute rmin all reduce min c_rad
variable mtot equal mass(all)
variable n equal count(all)
variable rmax equal c_rmax
variable rmin equal c_rmin
thermo_style custom step atoms v_rmax v_rmin v_mtot
run 1
print "COUNT ${{n}} ${{rmax}} ${{rmin}} ${{mtot}}"
""")
        _, proc = run_erodem(args, script)
        words = next(l for l in proc.stdout.splitlines() if l.startswith("COUNT ")).split()
        counts[alpha] = [0.0] + [float(w) for w in words[1:]]
    o, p = counts[1.0], counts[2.0]
    check(rel(p[2], 2.0 * 0.0005) < 1e-12 and rel(p[3], 2.0 * 0.0005) < 1e-12,
          f"insertion: parcels of radius {p[2]:.6g} m from the original's 0.0005 m (alpha 2)")
    m_parcel = DENSITY * 4 / 3 * math.pi * (2 * 0.0005) ** 3
    check(p[1] == round(0.0006 / m_parcel) and o[1] == round(0.0006 / (m_parcel / 8)),
          f"insertion: the same 0.6 g feed is {int(o[1])} originals and {int(p[1])} parcels "
          f"(ratio {o[1] / p[1]:.3f}, alpha^3 = 8)")


def check_mpi(args):
    for label, vx, vz in IMPACTS:
        rows_1, _, _ = wall_impact(args, ALPHA, vx, vz)
        rows_2, _, _ = wall_impact(args, ALPHA, vx, vz, procs=2)
        a, b = impact_summary(rows_1, ALPHA), impact_summary(rows_2, ALPHA)
        check(all(rel(a[k], b[k]) < 1e-9 for k in ("vx", "vz", "E")),
              f"{label}: 2 ranks = 1 rank (E_shear {b['E']:.9e} vs {a['E']:.9e} J)")


def restart_deviation(args, alpha, vx, vz):
    rows, _, _ = wall_impact(args, alpha, vx, vz)
    touch = next(i for i, r in enumerate(rows) if r[5] < alpha * RADIUS)
    split = int(rows[touch][0]) + 300  # in mid-contact
    rows_s, _, _ = wall_impact(args, alpha, vx, vz, split=split)
    a, b = impact_summary(rows, alpha), rows_s[-1]
    return max(rel(b[2], a["E"]), rel(b[3], a["vx"]), rel(b[4], a["vz"])), split


def check_restart(args):
    # The restarted run is not bit-identical even for the original (LIGGGHTS' wall contact after
    # read_restart, ~1e-7 here): the parcel must do no worse, and the coarsegraining command in the
    # resumed script must give the same parcel law (else the rebound would differ by ~1e-1).
    for label, vx, vz in IMPACTS:
        dev_o, _ = restart_deviation(args, 1.0, vx, vz)
        dev_p, split = restart_deviation(args, ALPHA, vx, vz)
        check(dev_p < 1e-6 and dev_p <= max(dev_o, 1e-9) * 10,
              f"{label}: restart in mid-contact (step {split}): parcel's E_shear and rebound "
              f"within {dev_p:.1e} of the straight run (original: {dev_o:.1e})")


def resume(args, workdir, alpha, extra_cg="", procs=2, steps=50, restart="split.restart",
           write=None):
    """The second script of a split run: `coarsegraining` for alpha (none for 1), read_restart,
    the same contact law and wall, `steps` steps (and write_restart `write`). Returns proc."""
    text = (head(alpha, extra_cg) + f"atom_modify map array\nread_restart {restart}\n"
            "newton off\ncommunicate single vel yes\n"
            f"neighbor {0.5 * max(alpha, ALPHA) * RADIUS!r} bin\nneigh_modify delay 0\n"
            + CONTACT.format(gamman=GAMMA_WALL) + WALL.format(steps=steps)
            + TAIL.format(steps=steps) + (f"write_restart {write}\n" if write else ""))
    text = text.replace("atom_style granular\n", "").replace("boundary f f f\n", "") \
               .replace("units si\n", "")
    with open(os.path.join(workdir, "in.resume"), "w") as f:
        f.write(text)
    cmd = [args.erodem, "-in", "in.resume", "-log", "log.resume"]
    if procs > 1:
        cmd = [args.mpirun, "-np", str(procs)] + cmd
    return subprocess.run(cmd, cwd=workdir, env=dict(os.environ, **MPI_ENV), capture_output=True,
                          text=True, errors="replace", timeout=300)


def first_error(proc):
    lines = [l for l in (proc.stdout + proc.stderr).splitlines() if l.strip()]
    return next((l for l in lines if l.startswith("ERROR")), "")


def check_restart_alpha(args):
    """A restart file written at alpha 3 (2 ranks) carries alpha and the friction rule: resumed
    on 2 ranks, another alpha, no coarsegraining command, or another friction rule are refused by
    name; the same alpha runs (and its own restart carries the record on); a file written without
    coarse graining gets a warning under coarsegraining."""
    vx, vz = IMPACTS[0][1], IMPACTS[0][2]
    # split before the impact: the restart is written after 300 steps of approach
    _, workdir, _ = wall_impact(args, ALPHA, vx, vz, procs=2, split=300)
    for alpha, extra, words, label in (
            (2.0, "", ["coarsegraining", "alpha per type 3", "gives 2"], "another alpha"),
            (1.0, "", ["coarsegraining", "alpha per type 3", "no coarsegraining command"],
             "no coarsegraining command"),
            (ALPHA, " friction sqrt_alpha", ["coarsegraining", "friction unchanged",
                                             "friction sqrt_alpha"], "another friction rule")):
        proc = resume(args, workdir, alpha, extra)
        err = first_error(proc)
        check(proc.returncode != 0 and all(w in err for w in words),
              f"restart at alpha 3, resumed with {label} on 2 ranks: refused: {err}")
    proc = resume(args, workdir, ALPHA, write="again.restart")
    check(proc.returncode == 0 and "Resetting global state of Fix erodem_coarsegraining" in
          proc.stdout, f"resumed with alpha 3 on 2 ranks: runs, the record read (exit "
          f"{proc.returncode})")
    proc = resume(args, workdir, 2.0, restart="again.restart")
    check(proc.returncode != 0 and "alpha per type 3" in first_error(proc),
          "the resumed run's own restart file carries alpha 3 on: " + first_error(proc))
    # originals' restart (no record) under coarsegraining 3: warned, not refused
    _, workdir_o, _ = wall_impact(args, 1.0, vx, vz, procs=2, split=300)
    proc = resume(args, workdir_o, ALPHA)
    check(proc.returncode == 0 and "holds no coarse-graining record" in proc.stdout,
          f"a restart file without a record, resumed with coarsegraining 3: warned (exit "
          f"{proc.returncode})")


def expect_error(args, script, words, label, files=()):
    workdir, proc = run_erodem(args, script, expect_fail=True, files=files)
    lines = [l for l in (proc.stdout + proc.stderr).splitlines() if l.strip()]
    err = next((l for l in lines if l.startswith("ERROR")), "")
    check(proc.returncode != 0 and all(w in err for w in words),
          f"{label}: {err or '(no error line; exit %d)' % proc.returncode}")


def check_errors(args):
    box = "region box block -0.01 0.01 -0.01 0.01 0 0.02 units box\ncreate_box 1 box\n"
    expect_error(args, "coarsegraining 0.5\n", ["coarsegraining", "'0.5'", ">= 1"], "alpha < 1")
    expect_error(args, "coarsegraining abc\n", ["coarsegraining", "'abc'"], "alpha not a number")
    expect_error(args, "units si\n" + box + "coarsegraining 2\n",
                 ["coarsegraining", "first command"], "coarsegraining after the box")
    expect_error(args, "coarsegraining 2 friction half\n", ["coarsegraining", "friction", "half",
                                                           "sqrt_alpha"], "unknown friction rule")
    data = data_file([(0.0, 0.0, 0.005, 0, 0, 0), (0.005, 0.0, 0.005, 0, 0, 0)], RADIUS, ntypes=2)
    two = lambda v: f"{v!r} {v!r} {v!r} {v!r}"  # noqa: E731
    contact2 = f"""fix m1 all property/global kn peratomtypepair 2 {two(KN)}
fix m2 all property/global kt peratomtypepair 2 {two(KT)}
fix m3 all property/global gamman peratomtypepair 2 {two(GAMMA_WALL)}
fix m4 all property/global gammat peratomtypepair 2 {two(0.0)}
fix m5 all property/global coefficientFriction peratomtypepair 2 {two(MU)}
pair_style gran model hooke/stiffness tangential history
pair_coeff * *
timestep 1e-8
run 1
"""
    expect_error(args, "coarsegraining per_type 3\n" + head(1.0) + "read_data data.lmp\n"
                 + contact2, ["coarsegraining per_type", "1 values for 2 atom types"],
                 "per_type: a type without alpha", files=[("data.lmp", data)])
    expect_error(args, "coarsegraining per_type 3 2\n" + head(1.0) + "read_data data.lmp\n"
                 + contact2, ["coarsegraining per_type", "types 1 and 2", "alpha 3 and 2"],
                 "two parcel alphas in one contact", files=[("data.lmp", data)])
    expect_error(args, "coarsegraining 2\n" + head(1.0) + box + "create_atoms 1 single 0 0 0.01\n",
                 ["coarsegraining", "create_atoms", "model_check warn"], "create_atoms refused")
    rolling = CONTACT.format(gamman=GAMMA_WALL).replace(
        "tangential history\n", "tangential history rolling_friction epsd2\n").replace(
        "pair_coeff", "fix m6 all property/global coefficientRollingFriction peratomtypepair 1 0.1\n"
                      "pair_coeff") + "run 1\n"
    one = data_file([(0.0, 0.0, 0.005, 0, 0, 0)], RADIUS)
    expect_error(args, "coarsegraining 2\n" + head(1.0) + "read_data data.lmp\n" + rolling,
                 ["coarsegraining", "epsd2", "coefficientRollingFriction", "rolling friction"],
                 "rolling friction refused", files=[("data.lmp", one)])
    _, proc = run_erodem(args, "coarsegraining 2 model_check warn\n" + head(1.0) +
                         "read_data data.lmp\n" + rolling, files=[("data.lmp", one)])
    check("WARNING" in proc.stdout and "running it unscaled (model_check warn)" in proc.stdout,
          "model_check warn: rolling friction runs, with a warning")


CHECKS = {name[len("check_"):]: f for name, f in globals().items() if name.startswith("check_")
          and callable(f) and name != "check"}


def main():
    p = argparse.ArgumentParser()
    p.add_argument("check", choices=sorted(CHECKS))
    p.add_argument("--erodem", required=True)
    p.add_argument("--mpirun", default="mpirun")
    p.add_argument("--make-field")
    args = p.parse_args()
    CHECKS[args.check](args)
    if failures:
        sys.exit("%d check(s) failed (work directories kept: %s)" % (len(failures), " ".join(workdirs)))
    for path in workdirs:
        shutil.rmtree(path, ignore_errors=True)


if __name__ == "__main__":
    main()
