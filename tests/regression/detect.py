#!/usr/bin/python3
"""Change detectors: whole-style outputs of short fixed runs against reference outputs stored here.

They stand beside, never instead of, the independent tests (tests/plugins: analytic solutions,
an independent contact integration): those say whether a style is right, these say whether its
output changed at all, so that an unintended change shows even where no independent value exists.

  wear_siem   fix wear/siem, per-triangle output (E_shear_J, W_m3, impacts, rate_m_s,
              mass_rate_kg_m2_s) of the row of nine impacts on the 8-triangle strip of
              tests/plugins/wear_siem (its `mpi` case: one sphere per triangle, one contact on a
              ghost triangle), 2000 steps of 1e-8 s. Reference: wear_siem_row.csv.
  cfd_frozen  fix cfd/frozen, per-particle drag, Saffman lift, Magnus lift and torque (the 12
              force columns of its per-atom output) at step 0 on 12 particles at fixed points,
              each with its own size, velocity and spin, in the uniform flow + simple shear box
              field of tests/plugins/make_box_field, on both sides of the 2-rank boundary.
              Reference: cfd_frozen_points.csv.

A value matches when |new - ref| <= tolerance x max|ref| of its column (a column holds one
quantity of one scale, so entries near zero do not demand exact zeros). Only numeric columns are
compared, by name; comment lines (metadata, schema lines) are ignored. The tolerance is written
in each reference file's header: the spread between the 1-rank and the 2-rank run of the same
fixture, measured when the file was made (x SPREAD_FACTOR, at least TOL_FLOOR: where both are
bitwise equal, as on the machine that made the files, round-off of another compiler or libm
still passes). fix wear/siem writes 10 significant digits, so its file resolves 1e-10.

  detect.py CHECK --erodem ERODEM --mpirun MPIRUN [--make-field MAKE_BOX_FIELD]
      (with tests/plugins, tests/plugins/wear_siem, cases and flowfield_export on PYTHONPATH,
      as ctest sets them)
      compares a 1-rank run with the reference; exit 1 and the differing values on a change.
      It also checks that the comparison catches a change: the reference with one value moved
      by 10 tolerances must be reported.
  detect.py CHECK --update ...
      reruns the fixture on 1 and 2 ranks, measures the spread, rewrites the reference with a
      header naming the commit, machine (uname -m, nproc), date, tolerance and how it was
      measured. Do this only for an intended change of the style's output, and say why in the
      commit that carries the new reference.
"""
import argparse
import datetime
import os
import platform
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
SPREAD_FACTOR = 10.0
TOL_FLOOR = 1e-12


# --- the two fixtures -------------------------------------------------------------------------

def wear_siem_run(args, procs):
    """{tri: {column: value}} of the row-of-impacts case, final wear CSV."""
    import check_wear_siem as ws   # tests/plugins/wear_siem, on PYTHONPATH (ctest sets it)
    steps = 2000
    workdir, _, _ = ws.run_case(args, ws.row_of_impacts(), steps, procs=procs)
    table = read_table(os.path.join(workdir, f"wear_{steps}.csv"), key="tri")
    shutil.rmtree(workdir, ignore_errors=True)
    return table


# 12 particles: (x, y, z) [m], (vx, vy, vz) [m/s], (wx, wy, wz) [1/s], diameter [m]. The gas at a
# point is U = (U0x + G y, 0, U0z) with G = 300 1/s; slips from 0.05 to 8 m/s give particle
# Reynolds numbers from about 0.2 to 150 (both branches of Di Felice's drag), spins up to 5e4 1/s.
CFD_POINTS = [
    ((0.002, 0.002, 0.003), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0), 60e-6),
    ((0.003, 0.008, 0.006), (1.0, 0.5, 0.0), (0.0, 0.0, 2.0e3), 100e-6),
    ((0.004, 0.005, 0.002), (-2.0, 0.0, 1.0), (1.0e3, 0.0, 0.0), 150e-6),
    ((0.006, 0.001, 0.009), (3.0, -1.0, 0.5), (0.0, 5.0e4, 0.0), 250e-6),
    ((0.007, 0.009, 0.004), (2.8, 0.0, 0.3), (0.0, 0.0, 0.0), 300e-6),
    ((0.009, 0.004, 0.007), (0.5, 2.0, -1.0), (3.0e3, -2.0e3, 1.0e3), 200e-6),
    ((0.011, 0.006, 0.005), (5.0, 0.0, 0.0), (0.0, 0.0, -1.0e4), 150e-6),
    ((0.012, 0.002, 0.001), (0.0, 0.0, -3.0), (0.0, 0.0, 0.0), 100e-6),
    ((0.014, 0.007, 0.008), (-4.0, 1.0, 0.0), (0.0, 2.0e4, 0.0), 250e-6),
    ((0.016, 0.003, 0.006), (2.0, 0.0, 0.3), (5.0e2, 5.0e2, 5.0e2), 60e-6),
    ((0.018, 0.009, 0.002), (1.5, -0.5, 2.0), (0.0, 0.0, 0.0), 200e-6),
    ((0.019, 0.005, 0.009), (3.5, 0.2, 0.1), (-1.0e4, 0.0, 0.0), 300e-6),
]
CFD_COLUMNS = ["drag_x_N", "drag_y_N", "drag_z_N", "saffman_x_N", "saffman_y_N", "saffman_z_N",
               "magnus_x_N", "magnus_y_N", "magnus_z_N", "torque_x_N_m", "torque_y_N_m",
               "torque_z_N_m"]


def cfd_frozen_run(args, procs):
    """{particle id: {column: value}} of the fixed-point case at step 0."""
    work = tempfile.mkdtemp(prefix="detect_cfd_")
    field = os.path.join(work, "shear.h5")
    run([args.make_field, field, "--box", "-0.001", "-0.001", "-0.001", "0.021", "0.011", "0.011",
         "--cells", "6", "3", "3", "--U", "2.0", "0", "0.3", "--shear", "300", "--rho", "1.2",
         "--nu", "1.5e-5"], work)
    lines = ["atom_style granular", "atom_modify map array", "boundary f f f", "newton off",
             "communicate single vel yes", "units si", f"processors {procs} 1 1",
             "region box block 0 0.02 0 0.01 0 0.01 units box", "create_box 1 box",
             "neighbor 0.001 bin", "neigh_modify delay 0",
             "fix m1 all property/global youngsModulus peratomtype 5.e6",
             "fix m2 all property/global poissonsRatio peratomtype 0.45",
             "fix m3 all property/global coefficientRestitution peratomtypepair 1 0.8",
             "fix m4 all property/global coefficientFriction peratomtypepair 1 0.5",
             "pair_style gran model hertz tangential history", "pair_coeff * *",
             "timestep 1e-6"]
    for i, (x, v, w, d) in enumerate(CFD_POINTS, start=1):
        lines += ["create_atoms 1 single %r %r %r units box" % x,
                  "set atom %d density 2650 diameter %r" % (i, d),
                  "set atom %d vx %r vy %r vz %r" % ((i,) + v),
                  "set atom %d omegax %r omegay %r omegaz %r" % ((i,) + w)]
    cols = " ".join(f"f_cfd[{k}]" for k in range(1, 13))
    lines += ["fix grav all gravity 9.81 vector 0 0 -1",
              "fix cfd all cfd/frozen file shear.h5",
              f"dump forces all custom 1 forces.txt id {cols}",
              "dump_modify forces sort id format \"%d" + " %.17g" * 12 + "\"",
              "run 0"]
    with open(os.path.join(work, "in.points"), "w") as f:
        f.write("\n".join(lines) + "\n")
    cmd = ([args.mpirun, "-np", str(procs)] if procs > 1 else []) + \
        [args.erodem, "-in", "in.points", "-log", "log.points", "-screen", "none"]
    run(cmd, work)
    with open(os.path.join(work, "forces.txt")) as f:
        text = f.read().split("ITEM: ATOMS")[-1].splitlines()[1:]
    out = {}
    for line in text:
        w = line.split()
        if w:
            out[int(w[0])] = dict(zip(CFD_COLUMNS, (float(x) for x in w[1:])))
    if len(out) != len(CFD_POINTS):
        sys.exit(f"FAIL cfd_frozen: {len(out)} particles in the dump, {len(CFD_POINTS)} created")
    shutil.rmtree(work, ignore_errors=True)
    return out


CHECKS = {
    "wear_siem": ("wear_siem_row.csv", "tri", wear_siem_run),
    "cfd_frozen": ("cfd_frozen_points.csv", "particle", cfd_frozen_run),
}


# --- tables, comparison, header ---------------------------------------------------------------

def run(cmd, cwd):
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
               OMPI_MCA_btl_vader_single_copy_mechanism="none",
               OMPI_MCA_rmaps_base_oversubscribe="1")
    p = subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True, errors="replace",
                       timeout=300)
    if p.returncode != 0:
        sys.exit(f"FAIL: {' '.join(cmd)} exited {p.returncode} in {cwd}\n"
                 f"{p.stdout[-2000:]}{p.stderr[-2000:]}")


def _number(s):
    try:
        return float(s)
    except ValueError:
        return None


def read_table(path, key):
    """{key value: {numeric column: value}} of a CSV with '#' comment lines; a column is kept
    when every entry of it is a number."""
    header, rows = None, []
    with open(path, encoding="utf-8") as f:
        for line in f:
            s = line.strip()
            if not s or s.startswith("#"):
                continue
            if header is None:
                header = s.split(",")
            else:
                rows.append(dict(zip(header, s.split(","))))
    numeric = [c for c in header if all(_number(r[c]) is not None for r in rows)]
    return {int(float(r[key])): {c: float(r[c]) for c in numeric if c != key} for r in rows}


def read_tolerance(path):
    with open(path, encoding="utf-8") as f:
        for line in f:
            if line.startswith("# tolerance_rel ="):
                return float(line.split("=", 1)[1].split()[0])
    sys.exit(f"FAIL: {path} has no '# tolerance_rel = ' line")


def differences(new, ref, tol):
    """Lines naming every value of `new` off `ref` by more than tol x column max, and every
    row or column present in one and not the other."""
    out = []
    if sorted(new) != sorted(ref):
        out.append(f"rows differ: new {sorted(new)}, reference {sorted(ref)}")
    cols = sorted({c for r in ref.values() for c in r})
    for c in cols:
        scale = max(abs(r[c]) for r in ref.values())
        for k in sorted(set(new) & set(ref)):
            if c not in new[k]:
                out.append(f"column {c} missing in the new output")
                break
            if abs(new[k][c] - ref[k][c]) > tol * scale:
                out.append(f"row {k} {c}: new {new[k][c]:.17g}, reference {ref[k][c]:.17g} "
                           f"(|diff| {abs(new[k][c] - ref[k][c]):.3g} > {tol:.3g} x {scale:.3g})")
    return out


def spread(a, b):
    """Largest |a - b| / column max over all values (the 1-vs-2-rank spread)."""
    worst = 0.0
    for c in sorted({c for r in a.values() for c in r}):
        scale = max(abs(r[c]) for r in a.values())
        if scale > 0:
            worst = max(worst, max(abs(a[k][c] - b[k][c]) for k in a) / scale)
    return worst


def git_commit():
    try:
        p = subprocess.run(["git", "-C", HERE, "describe", "--always", "--dirty", "--abbrev=12"],
                           capture_output=True, text=True, timeout=10)
        return p.stdout.strip() or "unknown"
    except OSError:
        return "unknown"


def write_reference(path, check, key, table, measured, tol):
    cols = sorted({c for r in table.values() for c in r}, key=lambda c: list(
        next(iter(table.values()))).index(c))
    with open(path, "w", encoding="utf-8") as f:
        f.write(f"# erodem change detector reference: tests/regression/detect.py {check}\n"
                f"# commit = {git_commit()} (the tree that produced it)\n"
                f"# machine = {platform.machine()}, nproc {os.cpu_count()}\n"
                f"# date = {datetime.datetime.now(datetime.timezone.utc):%Y-%m-%dT%H:%M}Z\n"
                f"# tolerance_rel = {tol:.3g}  (|new - ref| <= tol x max|ref| of the column)\n"
                f"# tolerance_from = 1-rank vs 2-rank runs of this fixture differ by at most "
                f"{measured:.3g} x column max; tol = max({SPREAD_FACTOR:g} x that, "
                f"{TOL_FLOOR:g})\n"
                f"# regenerate = PYTHONPATH=tests/plugins:tests/plugins/wear_siem:cases:flowfield_export "
                f"tests/regression/detect.py {check} --update --erodem build/bin/erodem "
                f"--mpirun mpirun --make-field build/bin/make_box_field\n")
        f.write(",".join([key] + cols) + "\n")
        for k in sorted(table):
            f.write(",".join([str(k)] + [repr(table[k][c]) for c in cols]) + "\n")


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("check", choices=sorted(CHECKS))
    p.add_argument("--erodem", required=True)
    p.add_argument("--mpirun", default="mpirun")
    p.add_argument("--make-field", dest="make_field", help="make_box_field (cfd_frozen only)")
    p.add_argument("--update", action="store_true",
                   help="rerun on 1 and 2 ranks and rewrite the reference file")
    args = p.parse_args()
    args.erodem = os.path.abspath(args.erodem)
    if args.make_field:
        args.make_field = os.path.abspath(args.make_field)
    elif args.check == "cfd_frozen":
        p.error("cfd_frozen needs --make-field")
    name, key, fixture = CHECKS[args.check]
    path = os.path.join(HERE, name)
    one = fixture(args, 1)
    if args.update:
        two = fixture(args, 2)
        measured = spread(one, two)
        tol = max(SPREAD_FACTOR * measured, TOL_FLOOR)
        write_reference(path, args.check, key, one, measured, tol)
        print(f"wrote {path}: 1-vs-2-rank spread {measured:.3g}, tolerance {tol:.3g}")
        return 0
    ref, tol = read_table(path, key), read_tolerance(path)
    # the comparison must be able to fail: one value moved by 10 tolerances is reported
    k0 = sorted(ref)[0]
    c0 = max(ref[k0], key=lambda c: abs(ref[k0][c]))
    moved = {k: dict(r) for k, r in ref.items()}
    moved[k0][c0] += 10 * tol * max(abs(r[c0]) for r in ref.values())
    if not differences(moved, ref, tol):
        sys.exit(f"FAIL {args.check}: a value moved by 10 tolerances was not reported")
    diff = differences(one, ref, tol)
    n = sum(len(r) for r in ref.values())
    if diff:
        print(f"FAIL {args.check}: output differs from {name} (tolerance {tol:.3g}):")
        print("\n".join("  " + d for d in diff[:40]))
        print(f"An intended change? Regenerate with --update (see {name}'s header) and say why.")
        return 1
    print(f"OK {args.check}: {n} values of {len(ref)} rows equal {name} within {tol:.3g} x "
          f"column max (largest deviation {spread(one, ref):.3g})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
