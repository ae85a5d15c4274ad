#!/usr/bin/python3
"""Benchmark (not a test): cost of fix cfd/frozen per particle-step.

Runs N dilute 150 um sand spheres (a simple-cubic lattice, no contacts to speak of) in a periodic
10 cm box through a synthetic 20^3-cell gas field (5 m/s + shear 50 1/s), with and without the fix
(all forces on, and drag only), on 1 and 2 ranks, and prints particle-steps per second and the
fix's share. The box has no mesh walls, so the step without the fix is cheaper than a U-bend step:
the overhead printed here is an upper bound for a wall-bounded case with the same particles.

  PYTHONPATH=flowfield_export tests/plugins/bench_cfd_frozen.py --erodem build/bin/erodem \
      --make-field build/bin/make_box_field [--steps 2000]     (PYTHONPATH: the MPI environment)
"""
import argparse
import os
import re
import subprocess
import tempfile

from liggghts_log import MPI_ENV

INPUT = """atom_style granular
atom_modify map array
boundary p p p
newton off
communicate single vel yes
units si
region box block 0 0.1 0 0.1 0 0.1 units box
create_box 1 box
neighbor 0.001 bin
neigh_modify delay 0
fix m1 all property/global youngsModulus peratomtype 5.e6
fix m2 all property/global poissonsRatio peratomtype 0.45
fix m3 all property/global coefficientRestitution peratomtypepair 1 0.8
fix m4 all property/global coefficientFriction peratomtypepair 1 0.5
pair_style gran model hertz tangential history
pair_coeff * *
timestep 1e-5
lattice sc {spacing}
create_atoms 1 box
set group all density 2650 diameter 150e-6
velocity all set 5 0 0 units box
fix gravi all gravity 9.81 vector 0 0 -1
{fix}
fix integr all nve/sphere
thermo {steps}
run {steps}
"""


def loop_time(args, tmp, fix, np):
    path = os.path.join(tmp, "in.bench")
    with open(path, "w") as f:
        f.write(INPUT.format(spacing=args.spacing, fix=fix, steps=args.steps))
    cmd = ([args.mpirun, "-np", str(np)] if np > 1 else []) + [args.erodem, "-in", path,
                                                               "-log", "none"]
    out = subprocess.run(cmd, cwd=tmp, env=dict(os.environ, **MPI_ENV), capture_output=True,
                         text=True, check=True).stdout
    m = re.search(r"Loop time of (\S+) on \d+ procs for (\d+) steps with (\d+) atoms", out)
    return float(m.group(1)), int(m.group(2)) * int(m.group(3))


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--erodem", required=True)
    p.add_argument("--make-field", required=True, dest="make_field")
    p.add_argument("--mpirun", default="mpirun")
    p.add_argument("--steps", type=int, default=2000)
    p.add_argument("--spacing", type=float, default=0.005, help="lattice spacing [m] (8000 atoms)")
    args = p.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        subprocess.run([os.path.abspath(args.make_field), os.path.join(tmp, "f.h5"), "--box",
                        "-0.001", "-0.001", "-0.001", "0.101", "0.101", "0.101", "--cells", "20",
                        "20", "20", "--U", "5", "0", "0", "--shear", "50"], check=True)
        args.erodem = os.path.abspath(args.erodem)
        variants = [("no gas forces", ""),
                    ("cfd/frozen drag only",
                     "fix cfd all cfd/frozen file f.h5 lift off magnus off torque off buoyancy no"),
                    ("cfd/frozen all forces", "fix cfd all cfd/frozen file f.h5")]
        print("%-24s %5s %14s %12s" % ("variant", "ranks", "p-steps/s", "ns/p-step"))
        for np in (1, 2):
            base = None
            for name, fix in variants:
                t, work = loop_time(args, tmp, fix, np)
                ns = 1e9 * t * np / work  # core-ns per particle-step
                extra = "" if base is None else "  (+%.0f %% over no gas forces)" % (
                    100 * (ns - base) / base)
                base = ns if base is None else base
                print("%-24s %5d %14.3e %12.1f%s" % (name, np, work / t, ns, extra))


if __name__ == "__main__":
    main()
