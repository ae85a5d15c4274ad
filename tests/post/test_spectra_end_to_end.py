"""End to end: erodem (`fix wear/siem ... impacts`, `dump custom`) -> erodem-impact-spectra and
erodem-tracks on erodem-case's default U-bend, against geometry.

The ballistic set-up of test_end_to_end.py (spheres flying straight along +x at SPEED, no gas, no
gravity, every first contact at t = T_HIT, the run stopped before any rebound lands), with the
per-impact output and a particle dump added. Each sphere on the line (s, y0, z0) first touches
the wall at bend angle theta = atan2(s, R - y0) (test_end_to_end.first_contact_theta), moving at
SPEED along +x; the unit normal into the wall at the contact is that of the pipe tube there,
    n = (centre - q) / |centre - q|,  q = c + R (sin theta, -cos theta, 0) the axis point,
so the impact angle is asin(n_x) (v = SPEED x-hat: normal speed SPEED n_x). The wall is faceted
(3-degree stations x 11.25-degree cells), so the contact normal may tilt from the tube's by up to
half a cell (5.6 deg); the angle is compared within 6 deg, the bend angle of the contact point
within 0.3 deg (the margin the spheres keep from the 3-degree stations).
"""

import json
import math
import os
import shutil
import subprocess
import tempfile
import unittest

import numpy as np

import test_end_to_end as e2e
from erodem.post.impacts import read_impacts
from erodem.post.spectra import impact_spectra
from erodem.post.tracks import particle_tracks

DUMP_EVERY = 500      # steps between particle snapshots (1e-4 s)


class BallisticSpectraAndTracks(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.bin = os.environ.get("ERODEM_BIN")
        for tool in ("erodem", "erodem-case"):
            if not cls.bin or not os.path.isfile(os.path.join(cls.bin, tool)):
                raise unittest.SkipTest(f"ERODEM_BIN with {tool} not set")
        if shutil.which("blockMesh") is None:
            raise unittest.SkipTest("OpenFOAM's blockMesh not on PATH")
        cls.tmp = tempfile.mkdtemp(prefix="post_spectra_e2e_")
        cls.case = case = os.path.join(cls.tmp, "case")
        cls.run_cmd([os.path.join(cls.bin, "erodem-case"), "new", "ubend", case], cls.tmp)
        cls.run_cmd([os.path.join(cls.bin, "erodem-case"), "run", case, "--until", "mesh"],
                    cls.tmp)
        with open(os.path.join(case, "geometry", "bend.json")) as f:
            cls.bend = json.load(f)
        R, a = cls.bend["bend_radius"], 0.5 * cls.bend["diameter"]
        r = e2e.RADIUS
        lim = a - 1.5 * r
        cls.spheres = []            # (x0, y0, z0, theta, contact point, normal)
        for y0 in np.linspace(-0.8 * lim, lim, 10):
            for z0 in (-0.4 * lim, 0.0, 0.5 * lim):
                if y0 * y0 + z0 * z0 > lim * lim:
                    continue
                s, theta = e2e.first_contact_theta(y0, z0, R, a)
                if min(theta % 3.0, 3.0 - theta % 3.0) < 0.3:
                    continue
                th = math.radians(theta)
                centre = np.array([s, y0, z0])
                q = np.array([R * math.sin(th), R - R * math.cos(th), 0.0])
                n = (centre - q) / np.linalg.norm(centre - q)
                cls.spheres.append((s - e2e.SPEED * e2e.T_HIT, y0, z0, theta, centre + r * n, n))
        os.makedirs(os.path.join(case, "dem"), exist_ok=True)
        with open(os.path.join(case, "data.lmp"), "w") as f:
            f.write(f"ballistic spheres\n\n{len(cls.spheres)} atoms\n1 atom types\n"
                    "-0.85 0.2 xlo xhi\n-0.03 0.3 ylo yhi\n-0.03 0.03 zlo zhi\n\nAtoms\n\n")
            for i, sp in enumerate(cls.spheres, start=1):
                f.write(f"{i} 1 {2 * r!r} {e2e.DENSITY!r} {sp[0]!r} {sp[1]!r} {sp[2]!r}\n")
            f.write("\nVelocities\n\n")
            for i in range(1, len(cls.spheres) + 1):
                f.write(f"{i} {e2e.SPEED!r} 0 0 0 0 0\n")
        cls.steps = int(round((e2e.T_HIT + e2e.MARGIN) / e2e.DT))
        script = e2e.LIGGGHTS_INPUT.format(dt=e2e.DT, steps=cls.steps)
        wear_line = f"file dem/wear_*.csv every {cls.steps}"
        assert wear_line in script
        script = script.replace(wear_line, wear_line + " impacts dem/impacts_*.csv")
        # one file holding every snapshot (the many-timesteps-per-file form of dump custom)
        run_line = f"run {cls.steps}"
        assert run_line in script
        script = script.replace(run_line, f"dump dp all custom {DUMP_EVERY} "
                                          f"dem/particles_all.txt id x y z vx vy vz radius\n"
                                          + run_line)
        with open(os.path.join(case, "in.ballistic"), "w") as f:
            f.write(script)
        cls.run_cmd([os.path.join(cls.bin, "erodem"), "-in", "in.ballistic", "-log",
                     "log.ballistic", "-echo", "none"], case)

    @classmethod
    def tearDownClass(cls):
        if hasattr(cls, "tmp") and not getattr(cls, "keep", False):
            shutil.rmtree(cls.tmp, ignore_errors=True)

    @classmethod
    def run_cmd(cls, args, cwd):
        r = subprocess.run(args, cwd=cwd, env=dict(os.environ, **e2e.MPI_ENV),
                           capture_output=True, text=True, errors="replace", timeout=600)
        if r.returncode != 0:
            cls.keep = True
            raise AssertionError(f"{args[0]} failed ({r.returncode}) in {cwd}:\n"
                                 f"{r.stdout[-2000:]}{r.stderr[-2000:]}")
        return r

    def test_each_impact_matches_its_sphere(self):
        import glob
        imp = read_impacts(sorted(glob.glob(os.path.join(self.case, "dem", "impacts_*.csv"))),
                           quiet=True)
        self.assertEqual(len(imp), len(self.spheres))
        self.assertAlmostEqual(imp.duration, self.steps * e2e.DT, places=12)
        for k in range(len(imp)):
            i = int(imp.particle[k]) - 1                      # atom tags 1..N in sphere order
            x0, y0, z0, theta, point, n = self.spheres[i]
            got_theta = math.degrees(math.atan2(imp.point[k, 0],
                                                self.bend["bend_radius"] - imp.point[k, 1]))
            self.assertLess(abs(got_theta - theta), 0.3, f"sphere {i + 1}")
            self.assertAlmostEqual(imp.speed[k], e2e.SPEED, delta=0.01 * e2e.SPEED)
            self.assertLess(abs(imp.angle[k] - math.degrees(math.asin(n[0]))), 6.0,
                            f"sphere {i + 1}: angle {imp.angle[k]:.2f} deg")

    def test_zone_counts_and_rates(self):
        # Zones with edges on 3-degree stations (the spheres keep 0.3 deg from them): 9-21, 21-42.
        # In the 30-degree band only the z0 = 0 spheres (phi = 0) count; --wall counts all.
        res = impact_spectra([("ballistic", self.case)], zones=[(9, 21), (21, 42)], quiet=True)
        wall = impact_spectra([("ballistic", self.case)], zones=[(9, 21), (21, 42)], wall=True,
                              quiet=True)
        thetas = np.array([s[3] for s in self.spheres])
        on_line = np.array([s[2] == 0.0 for s in self.spheres])
        window = self.steps * e2e.DT
        for k, (lo, hi) in enumerate(((9, 21), (21, 42))):
            inz = (thetas >= lo) & (thetas < hi)
            band = res["runs"][0]["zones"][k]
            self.assertEqual(band["impacts"], int(np.sum(inz & on_line)))
            self.assertEqual(wall["runs"][0]["zones"][k]["impacts"], int(np.sum(inz)))
            self.assertAlmostEqual(band["impacts_per_s"] * window, band["impacts"], places=9)
        self.assertEqual(sum(z["impacts"] for z in wall["runs"][0]["zones"]), len(self.spheres))

    def test_tracks_of_the_dump(self):
        # Before T_HIT every sphere flies at SPEED along +x: x = x0 + SPEED step DT, |v| = SPEED.
        res = particle_tracks([("ballistic", [os.path.join(self.case, "dem",
                                                           "particles_all.txt")])],
                              self.case + "/geometry/bend.json", n=len(self.spheres),
                              dt=e2e.DT)
        r = res["runs"][0]
        self.assertEqual(r["snapshots"], self.steps // DUMP_EVERY + 1)
        self.assertEqual(r["tracks_total"], len(self.spheres))
        for t in r["tracks"]:
            x0, y0, z0 = self.spheres[t["particle"] - 1][:3]
            step = np.array(t["step"])
            before = step * e2e.DT < e2e.T_HIT - 1e-9
            xyz = np.array(t["xyz_m"])
            np.testing.assert_allclose(xyz[before, 0], x0 + e2e.SPEED * step[before] * e2e.DT,
                                       atol=1e-6)           # dump precision ~6 digits
            np.testing.assert_allclose(xyz[before, 1:], [[y0, z0]] * int(before.sum()), atol=1e-6)
            np.testing.assert_allclose(np.array(t["speed_m_s"])[before], e2e.SPEED, rtol=1e-5)


if __name__ == "__main__":
    unittest.main()
