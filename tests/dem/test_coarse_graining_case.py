"""The case tool's coarse graining (particles.coarse_graining = alpha, dem.cg_friction): the dem
stage's script, a study sweep over alpha, and a small U-bend of parcels through every stage.

Script (no run): the `coarsegraining` line comes before the box (also when resuming); every
size and contact value in the script is the originals' (LIGGGHTS scales them); the time step is
the parcel's contact time over steps_per_contact, checked against the damped-oscillator contact
time of the parcel law computed here (k x alpha, mass x alpha^3, damping for the same e), which is
alpha times the original's; the feed is the same kg/s; the skin is dem.skin at every alpha
(`neighbor` dem.skin / alpha, which LIGGGHTS scales by alpha). Study: a sweep over alpha with
both friction rules has distinct runs, one shared alpha = 1 run and the same mass flow in every
run; the equal-impacts profile's windows grow as alpha^3. Run: a small U-bend of alpha = 2
parcels on 2 ranks balances (inserted = in flight + out + lost, exactly, counted independently),
feeds mass flow x time within two batches and counts each particle at alpha^3 originals' mass.
"""
import math
import os
import shutil
import tempfile
import unittest

import dem_util as du

from erodem.case import dem_script, params, study
from require import require_tools, require_programs

BEND = {"inlet_normal": [-1.0, 0.0, 0.0], "outlet_normal": [-1.0, 0.0, 0.0], "diameter": 0.041}
BOUNDS = ([0.0, -0.1, -0.03], [0.9, 0.1, 0.03])


def values(**sets):
    v = {p.key: p.default for p in params.PARAMS}
    v.update({k.replace("__", "."): x for k, x in sets.items()})
    return v


def line_with(text, start):
    return next(l for l in text.splitlines() if l.startswith(start))


class CoarseGrainingScript(unittest.TestCase):
    def test_command_first_and_originals_values(self):
        v1, v3 = values(), values(particles__coarse_graining=3.0)
        s1, s3 = dem_script.build(v1, BEND, BOUNDS), dem_script.build(v3, BEND, BOUNDS)
        self.assertNotIn("coarsegraining", s1)
        lines = s3.splitlines()
        i_cg = next(i for i, l in enumerate(lines) if l.startswith("coarsegraining "))
        i_box = next(i for i, l in enumerate(lines) if l.startswith(("atom_style", "region")))
        self.assertLess(i_cg, i_box)
        self.assertTrue(lines[i_cg].startswith("coarsegraining 3.0 ") and
                        "friction" not in lines[i_cg], lines[i_cg])
        # (`neighbor` is not: the run's skin stays dem.skin, test_skin_is_the_runs_at_every_alpha)
        for start in ("fix m1 ", "fix m2 ", "fix m3 ", "fix m5 ", "fix pts "):
            self.assertEqual(line_with(s1, start).split("#")[0], line_with(s3, start).split("#")[0],
                             f"'{start}' must give the originals' values")
        # same kg/s: the feed of insert/stream is a mass rate
        self.assertIn(f"massrate {v3['particles.mass_flow']!r}", s3)
        s3f = dem_script.build(values(particles__coarse_graining=3.0, dem__cg_friction=1),
                               BEND, BOUNDS)
        self.assertTrue(line_with(s3f, "coarsegraining ").startswith(
            "coarsegraining 3.0 friction sqrt_alpha"))
        resume = dem_script.build(v3, BEND, BOUNDS, resume_step=1000).splitlines()
        self.assertLess(next(i for i, l in enumerate(resume) if l.startswith("coarsegraining ")),
                        next(i for i, l in enumerate(resume) if l.startswith("read_restart")))

    def test_time_step_from_the_parcels_contact_time(self):
        for alpha in (2.0, 3.0):
            v = values(particles__coarse_graining=alpha)
            m = v["particles.density"] * math.pi / 6 * v["particles.diameter"] ** 3
            k, e = v["dem.kn"], v["dem.restitution"]
            # the parcel: mass alpha^3 m, stiffness alpha k, damping for the same e
            mp, kp = alpha ** 3 * m, alpha * k
            ln_e = math.log(e)
            eta = -2 * ln_e * math.sqrt(mp * kp / (ln_e ** 2 + math.pi ** 2))
            tc = math.pi / math.sqrt(kp / mp - (eta / (2 * mp)) ** 2)
            c1, c = dem_script.contact_settings(values()), dem_script.contact_settings(v)
            self.assertAlmostEqual(c["contact_time"] / tc, 1.0, delta=1e-12)
            self.assertAlmostEqual(c["contact_time"] / c1["contact_time"], alpha, delta=1e-12)
            self.assertAlmostEqual(c["dt"], tc / v["dem.steps_per_contact"], delta=1e-12 * tc)
            self.assertAlmostEqual(c["parcel_mass"], mp, delta=1e-12 * mp)

    def test_skin_is_the_runs_at_every_alpha(self):
        """Fixed path: `neighbor` dem.skin / alpha, which LIGGGHTS multiplies by alpha, so the
        run's skin is dem.skin at every alpha (a parcel's mesh lists no wider than an
        original's); the box grows only by the parcels' longer insertion extrusion and its
        counting surface keeps the same inset."""
        v1, v3 = values(), values(particles__coarse_graining=3.0)
        self.assertEqual(dem_script.neighbor_skin(v1), v1["dem.skin"])
        self.assertAlmostEqual(dem_script.neighbor_skin(v3), v1["dem.skin"] / 3.0, delta=1e-18)
        self.assertAlmostEqual(dem_script.skin(v3), v1["dem.skin"], delta=1e-18)
        s3 = dem_script.build(v3, BEND, BOUNDS)
        self.assertEqual(float(line_with(s3, "neighbor ").split()[1]), v1["dem.skin"] / 3.0)
        lo1, _ = dem_script.box_extent(v1, BOUNDS)
        lo3, _ = dem_script.box_extent(v3, BOUNDS)
        grow = (lo1[0] - lo3[0])
        extra_extrusion = dem_script.insertion_extrusion(v3) - dem_script.insertion_extrusion(v1)
        self.assertAlmostEqual(grow, extra_extrusion, delta=1e-12)
        self.assertAlmostEqual(dem_script.box_face_inset(v3), dem_script.box_face_inset(v1),
                               delta=1e-15)

    def test_superquadric_parcels(self):
        """A prolate ellipsoid at alpha 2 is accepted; its template line gives the originals'
        half-axes (fix particletemplate/superquadric scales them by alpha, tested in
        plugins_particletemplate_coarse_graining) and the time step is alpha x the originals'."""
        from erodem.case import stage_dem
        shape = dict(particles__shape="prolate", particles__aspect_ratio=2.0,
                     particles__drag="holzer_sommerfeld")
        v1, v2 = values(**shape), values(particles__coarse_graining=2.0, **shape)
        stage_dem.check_values(v2)
        s1, s2 = dem_script.build(v1, BEND, BOUNDS), dem_script.build(v2, BEND, BOUNDS)
        self.assertTrue(line_with(s2, "coarsegraining ").startswith("coarsegraining 2.0"))
        self.assertEqual(line_with(s1, "fix pts ").split("#")[0],
                         line_with(s2, "fix pts ").split("#")[0])
        self.assertIn("particletemplate/superquadric", line_with(s2, "fix pts "))
        c1, c2 = dem_script.contact_settings(v1), dem_script.contact_settings(v2)
        self.assertAlmostEqual(c2["dt"] / c1["dt"], 2.0, delta=1e-12)

    def test_study_sweeps_alpha(self):
        here = os.path.dirname(os.path.abspath(__file__))
        path = os.path.join(here, "..", "..", "cases", "ubend", "coarse_graining.toml")
        s = study.expand(path, "quick")
        names = [r["name"] for r in s["runs"]]
        self.assertEqual(names, ["d150_u30.48", "d150_u30.48_cg2", "d150_u30.48_cg3",
                                 "d150_u30.48_cg2_fsqrt", "d150_u30.48_cg3_fsqrt"])
        self.assertEqual(len({r["mass_flow_kg_s"] for r in s["runs"]}), 1)
        self.assertEqual([sw["runs"][0] for sw in s["sweeps"]], ["d150_u30.48"] * 2)

    def test_equal_impacts_windows_grow_as_alpha_cubed(self):
        """Profile equal-impacts: the same kg/s is alpha^3 fewer parcels per second, so the
        window is 0.1 s x alpha^3 (0.1, 0.8, 2.7 s); fill, output interval and feed are the quick
        profile's, and the alpha = 1 run is the quick profile's run (the same case values)."""
        here = os.path.dirname(os.path.abspath(__file__))
        path = os.path.join(here, "..", "..", "cases", "ubend", "coarse_graining.toml")
        quick, equal = study.expand(path, "quick"), study.expand(path, "equal-impacts")
        want = {1.0: 0.1, 2.0: 0.8, 3.0: 2.7}
        q = {r["name"]: r for r in quick["runs"]}
        self.assertEqual([r["name"] for r in equal["runs"]], list(q))
        for r in equal["runs"]:
            self.assertEqual(r["wear_time_s"], want[r["coarse_graining"]], r["name"])
            for k in ("fill_time_s", "mass_flow_kg_s", "cg_friction"):
                self.assertEqual(r[k], q[r["name"]][k], (r["name"], k))
            self.assertIn("dem.output_interval=0.01", r["sets"])
        self.assertEqual(quick["runs"][0]["sets"], equal["runs"][0]["sets"])

    def test_bad_alpha_named(self):
        for text in ("particles.coarse_graining=0.5", "dem.cg_friction=2"):
            with self.assertRaises(params.CaseError) as e:
                params.parse_set(text)
            self.assertIn(text.split("=")[0], str(e.exception))
        from erodem.case import stage_dem
        with self.assertRaises(params.CaseError) as e:   # 10 x 1.5 mm parcels in a 41 mm pipe
            stage_dem.check_values(values(particles__diameter=1.5e-3,
                                          particles__coarse_graining=10.0))
        self.assertIn("particles.coarse_graining", str(e.exception))


class CoarseGrainingRun(unittest.TestCase):
    ALPHA = 2.0

    @classmethod
    def setUpClass(cls):
        require_tools("erodem", "erodem-case", "foam2h5")
        require_programs("blockMesh")
        cls.tmp = tempfile.mkdtemp(prefix="dem_cg_")
        cls.case = os.path.join(cls.tmp, "case")
        # 250 um originals as parcels of 500 um: the small U-bend's particles and time step
        du.new_case(cls.case, du.SMALL_UBEND_SETS + ["particles.diameter=250e-6",
                                                     f"particles.coarse_graining={cls.ALPHA}"],
                    cls.tmp)
        cls.rc, cls.out = du.case_tool("run", "case", "--np", "2", cwd=cls.tmp)

    @classmethod
    def tearDownClass(cls):
        if cls.rc == 0:
            shutil.rmtree(cls.tmp, ignore_errors=True)

    def test_mass_balance_with_parcels(self):
        import json
        self.assertEqual(self.rc, 0, self.out[-3000:])
        with open(os.path.join(self.case, "dem", "mass_balance.json"), encoding="utf-8") as f:
            b = json.load(f)
        v = du.params_of(self.case)
        m_orig = v["particles.density"] * math.pi / 6 * v["particles.diameter"] ** 3
        m = b["particle_mass_kg"]
        self.assertAlmostEqual(m / (self.ALPHA ** 3 * m_orig), 1.0, delta=1e-12)
        n_in, n_fl = b["inserted"]["particles"], b["in_flight"]["particles"]
        n_out, n_lost = b["out_through_outlet"]["particles"], b["lost"]["particles"]
        print(f"parcels of alpha {self.ALPHA:g}: inserted {n_in} = in flight {n_fl} + out {n_out} "
              f"+ lost {n_lost}; {b['inserted']['mass_kg']:.4e} kg in")
        self.assertEqual(n_in, n_fl + n_out + n_lost)
        self.assertEqual(n_lost, 0)
        self.assertTrue(b["balanced"])
        self.assertGreater(n_out, 0)
        # kg in = mass flow x run time within two batches (of 2 parcels each)
        run_time = v["dem.fill_time"] + v["dem.wear_time"]
        self.assertLess(abs(b["inserted"]["mass_kg"] - v["particles.mass_flow"] * run_time), 4 * m)
        # the parcels' mass out = parcels x parcel mass (LIGGGHTS' own mass sum)
        self.assertAlmostEqual(b["out_through_outlet"]["mass_kg"] / (n_out * m), 1.0, delta=1e-9)
        with open(os.path.join(self.case, "dem", "log.dem"), encoding="utf-8") as f:
            log = f.read()
        self.assertIn("coarsegraining: parcel contact law", log)
        self.assertIn("kn 1-2: 2100 -> 4200 N/m (alpha 2)", log)


if __name__ == "__main__":
    unittest.main()
