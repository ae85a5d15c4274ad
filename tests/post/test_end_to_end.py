"""End to end: erodem-case mesh -> erodem (`fix wear/siem`) -> erodem-post, against geometry.

Spheres fly straight along +x (no gas, no gravity) into the default U-bend of erodem-case. A
centre moving on the line (s, y0, z0) first touches the wall where its distance from the axis
circle (centre c = (0, R, 0)) equals a - r (a pipe radius, r sphere radius):
    rho = R + sqrt((a - r)^2 - z0^2),  s = sqrt(rho^2 - (R - y0)^2),  theta = atan2(s, R - y0)
and the contact point, on the normal through the axis circle, has that same bend angle. Each
sphere starts SPEED * T before its contact point, so all first contacts happen at t = T; the run
stops MARGIN later, long before a rebound can cross the pipe. The wear files must then hold exactly
one impact per sphere, in the 3-degree bin of its analytic theta (the default mesh has 3-degree
stations, so a triangle's centroid bin is its contact bin), and nothing on the legs.
"""

import json
import math
import os
import shutil
import subprocess
import tempfile
import unittest

import numpy as np

from erodem.post.post import post_case, read_csv_table
from erodem_gas.environment import FOAM_MPI_ENV as MPI_ENV  # OpenFOAM + MPI, the one definition
from require import require_tools, require_programs

SPEED = 10.0          # m/s along +x
T_HIT = 1.0e-3        # s, time of every first contact
MARGIN = 1.0e-4       # s after T_HIT (a rebound moves ~1 mm: no second contact)
DT = 2.0e-7           # s; contact time pi sqrt(m/kn) = 7e-6 s
RADIUS = 1.0e-3       # m
DENSITY = 2500.0      # kg/m3

LIGGGHTS_INPUT = """atom_style granular
atom_modify map array sort 0 0
boundary f f f
newton off
communicate single vel yes
units si
read_data data.lmp
neighbor 0.002 bin
neigh_modify delay 0
fix m1 all property/global kn peratomtypepair 1 2.1e6
fix m2 all property/global kt peratomtypepair 1 6.0e5
fix m3 all property/global gamman peratomtypepair 1 1000.0
fix m4 all property/global gammat peratomtypepair 1 0.0
fix m5 all property/global coefficientFriction peratomtypepair 1 0.3
pair_style gran model hooke/stiffness tangential history
pair_coeff * *
timestep {dt!r}
fix wall all mesh/surface file geometry/wall.stl type 1
fix wg all wall/gran model hooke/stiffness tangential history mesh n_meshes 1 meshes wall
fix wear all wear/siem mesh wall flow_pressure 1e9 k 4 wall_density 2700 file dem/wear_*.csv every {steps}
fix integr all nve/sphere
run {steps}
"""


def first_contact_theta(y0, z0, R, a):
    rho = R + math.sqrt((a - RADIUS) ** 2 - z0 ** 2)
    s = math.sqrt(rho ** 2 - (R - y0) ** 2)
    return s, math.degrees(math.atan2(s, R - y0))


class BallisticUBend(unittest.TestCase):
    def setUp(self):
        require_tools("erodem", "erodem-case")
        require_programs("blockMesh")
        self.bin = os.environ["ERODEM_BIN"]
        self.tmp = tempfile.mkdtemp(prefix="post_e2e_")

    def tearDown(self):
        if not getattr(self, "keep", False):
            shutil.rmtree(self.tmp, ignore_errors=True)

    def run_cmd(self, args, cwd):
        r = subprocess.run(args, cwd=cwd, env=dict(os.environ, **MPI_ENV), capture_output=True,
                           text=True, errors="replace", timeout=600)
        if r.returncode != 0:
            self.keep = True
            self.fail(f"{args[0]} failed ({r.returncode}) in {cwd}:\n{r.stdout[-2000:]}"
                      f"{r.stderr[-2000:]}")
        return r

    def test_first_impacts_land_in_their_analytic_bins(self):
        case = os.path.join(self.tmp, "case")
        self.run_cmd([os.path.join(self.bin, "erodem-case"), "new", "ubend", case], self.tmp)
        self.run_cmd([os.path.join(self.bin, "erodem-case"), "run", case, "--until", "mesh"],
                     self.tmp)
        with open(os.path.join(case, "geometry", "bend.json")) as f:
            bend = json.load(f)
        R, a = bend["bend_radius"], 0.5 * bend["diameter"]
        self.assertEqual(bend["start_tangent"], [1.0, 0.0, 0.0])     # frame of this test

        # Centres across the section, kept away from 3-degree bin edges by > 0.3 deg so that a
        # flat facet's offset from the torus cannot move the contact to the next station.
        # The contact's circumferential angle is phi = asin(z0 / (a - r)): z0 = 0 hits the extrados
        # line (phi = 0, inside the 30-deg band); z0 = -0.4 and 0.5 x lim give about -23 and
        # +29 deg, outside it (and outside the 11.25-deg mesh cells that touch the band).
        spheres, expect, expect_extr = [], np.zeros(60, dtype=int), np.zeros(60, dtype=int)
        lim = a - 1.5 * RADIUS
        for y0 in np.linspace(-0.8 * lim, lim, 10):
            for z0 in (-0.4 * lim, 0.0, 0.5 * lim):
                if y0 * y0 + z0 * z0 > lim * lim:
                    continue
                s, theta = first_contact_theta(y0, z0, R, a)
                if min(theta % 3.0, 3.0 - theta % 3.0) < 0.3:
                    continue
                spheres.append((s - SPEED * T_HIT, y0, z0))
                expect[int(theta // 3.0)] += 1
                expect_extr[int(theta // 3.0)] += z0 == 0.0
        self.assertGreater(len(spheres), 15)
        self.assertTrue(np.all(np.array(spheres)[:, 0] > -0.8))       # inside the inlet leg

        os.makedirs(os.path.join(case, "dem"), exist_ok=True)
        with open(os.path.join(case, "data.lmp"), "w") as f:
            f.write(f"ballistic spheres\n\n{len(spheres)} atoms\n1 atom types\n"
                    "-0.85 0.2 xlo xhi\n-0.03 0.3 ylo yhi\n-0.03 0.03 zlo zhi\n\nAtoms\n\n")
            for i, p in enumerate(spheres, start=1):
                f.write(f"{i} 1 {2 * RADIUS!r} {DENSITY!r} {p[0]!r} {p[1]!r} {p[2]!r}\n")
            f.write("\nVelocities\n\n")
            for i in range(1, len(spheres) + 1):
                f.write(f"{i} {SPEED!r} 0 0 0 0 0\n")
        steps = int(round((T_HIT + MARGIN) / DT))
        with open(os.path.join(case, "in.ballistic"), "w") as f:
            f.write(LIGGGHTS_INPUT.format(dt=DT, steps=steps))
        self.run_cmd([os.path.join(self.bin, "erodem"), "-in", "in.ballistic", "-log",
                      "log.ballistic", "-echo", "none"], case)   # -screen none crashes 3.8

        summary = post_case(case)
        _, cv = read_csv_table(os.path.join(case, "post", "wear_vs_angle.csv"))
        _, lg = read_csv_table(os.path.join(case, "post", "wear_legs.csv"))
        got = cv["wall_impacts"].astype(int)
        if not np.array_equal(got, expect):
            self.keep = True
        np.testing.assert_array_equal(got, expect, err_msg=f"impacts per bin; case in {case}")
        np.testing.assert_array_equal(cv["extrados_impacts"].astype(int), expect_extr)
        self.assertEqual(summary["impacts"], len(spheres))
        self.assertEqual(float(np.sum(lg["wall_W_m3"])), 0.0)
        # Oblique sliding impacts with friction 0.3 remove material: SIEM wear in the bend.
        self.assertGreater(summary["bend_wear_rate_m3_s"], 0.0)


if __name__ == "__main__":
    unittest.main()
