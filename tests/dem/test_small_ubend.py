"""A small U-bend through every stage (mesh, cfd, export, dem, post) in CI, and its mass balance.

Coarse and short so that it fits the fast suite: mesh.scale 0.3, 0.1 m legs, R/D 1.5, 150
SIMPLE iterations; 500 um sand (contact time and so the time step 5.9x those of 150 um) fed at
20 m/s into 30.48 m/s air, 0.05 s of feeding + wear. The path through the pipe is
0.1 + pi 1.5 D + 0.1 = 0.39 m; the bend slows the particles to 5-10 m/s (seen in a particle
dump at 15 m/s feed: none had left after 0.03 s), so the first ones leave after ~0.03-0.04 s. Checks: particles leave (mass out > 0), the balance
inserted = in flight + out + lost holds exactly with lost = 0, the inserted mass equals the mass
flow times the run time within one insertion batch, wear lands in the bend and the post stage
writes its outputs; a second run resumes nothing (up to date).
"""
import glob
import json
import os
import unittest

import dem_util as du

SETS = du.SMALL_UBEND_SETS + ["cfd.report_every=50", "dem.finnie=1e-9"]
MASS_FLOW = 0.000208   # kg/s (template default, paper Table 1)
RUN_TIME = 0.05        # s


class SmallUBend(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        if not du.have_tools("erodem", "erodem-case", "foam2h5"):
            raise unittest.SkipTest("ERODEM_BIN with erodem, erodem-case, foam2h5 and blockMesh needed")
        cls.tmp = du.new_tmp("dem_small_")
        cls.case = os.path.join(cls.tmp, "case")
        du.new_case(cls.case, SETS, cls.tmp)
        # A relative case path, as a user types it: every stage (foam2h5 and erodem run in
        # subdirectories) must still find the case.
        cls.rc, cls.out = du.case_tool("run", "case", "--np", "2", cwd=cls.tmp)
        cls.keep = cls.rc != 0

    @classmethod
    def tearDownClass(cls):
        if not cls.keep:
            du.shutil.rmtree(cls.tmp, ignore_errors=True)

    def load(self, rel):
        with open(os.path.join(self.case, rel), encoding="utf-8") as f:
            return json.load(f)

    def test_stages_ran_and_printed_progress(self):
        self.assertEqual(self.rc, 0, self.out[-3000:])
        self.assertRegex(self.out, r"time step [0-9.e-]+ s = particle-wall contact time")
        self.assertRegex(self.out, r"t = [0-9.]+ / 0.05 s, \d+ in flight, out ")
        self.assertIn("mass balance at t =", self.out)
        with open(os.path.join(self.case, "dem", "in.dem"), encoding="utf-8") as f:
            self.assertRegex(f.read(), r"cfd/frozen file ../field.h5 every 50 ")

    def test_particles_leave_and_mass_balance_holds(self):
        self.assertEqual(self.rc, 0, self.out[-3000:])
        b = self.load("dem/mass_balance.json")
        n_in, n_fl = b["inserted"]["particles"], b["in_flight"]["particles"]
        n_out, n_lost = b["out_through_outlet"]["particles"], b["lost"]["particles"]
        print(f"inserted {n_in} = in flight {n_fl} + out {n_out} + lost {n_lost}")
        self.assertGreater(n_out, 0, "no particle crossed the bend and left")
        self.assertGreater(b["out_through_outlet"]["mass_kg"], 0.0)
        self.assertEqual(n_lost, 0)
        self.assertEqual(n_in, n_fl + n_out + n_lost)
        self.assertTrue(b["balanced"])
        # out mass = particles x particle mass (LIGGGHTS' own mass sum vs count)
        self.assertAlmostEqual(b["out_through_outlet"]["mass_kg"] / (n_out * b["particle_mass_kg"]),
                               1.0, delta=1e-9)
        # the feed: mass flow x run time, to within two insertion batches (the stage makes a
        # batch hold 2 particles when 1e-4 s of feed holds fewer: 500 um here)
        m = b["particle_mass_kg"]
        self.assertLess(abs(b["inserted"]["mass_kg"] - MASS_FLOW * RUN_TIME), 4 * m)

    def test_post_outputs_and_wear_in_the_bend(self):
        self.assertEqual(self.rc, 0, self.out[-3000:])
        s = self.load("post/summary.json")
        for f in ("wear_vs_angle.png", "wall_map.png", "wear_vs_angle.csv"):
            self.assertTrue(os.path.isfile(os.path.join(self.case, "post", f)), f)
        self.assertGreater(s["bend_wear_rate_m3_s"], 0.0)

    def test_finnie_recorded_beside_siem(self):
        # dem.finnie > 0 puts LIGGGHTS' own Finnie wear on the same wall: the last wall dump
        # carries its `wear` field next to SIEM's, both positive on the triangles that were hit.
        self.assertEqual(self.rc, 0, self.out[-3000:])
        from erodem.post.vtkdump import read_vtk_dump
        dumps = sorted(glob.glob(os.path.join(self.case, "dem", "wall_*.vtk")),
                       key=lambda p: int(os.path.basename(p)[5:-4]))
        self.assertTrue(dumps, "no wall dump")
        finnie = read_vtk_dump(dumps[-1], "wear", kind="depth", window=(0.0, 1.0))
        siem = read_vtk_dump(dumps[-1], "siem_volume", kind="volume", window=(0.0, 1.0))
        self.assertGreater(finnie.W.sum(), 0.0)
        self.assertGreater(siem.W.sum(), 0.0)
        self.assertGreater(((finnie.W > 0) & (siem.W > 0)).sum(), 0)

    def test_second_run_is_up_to_date(self):
        self.assertEqual(self.rc, 0, self.out[-3000:])
        rc, out = du.case_tool("run", self.case, cwd=self.tmp)
        self.assertEqual(rc, 0, out)
        self.assertIn("[dem] up to date, skipped", out)
        self.assertIn("[post] up to date, skipped", out)

    def test_stage_inputs_are_the_sections_each_stage_reads(self):
        # A new particle size or wear window must keep the mesh and the gas solve (the study
        # shares one gas field per geometry and gas velocity); a new gas velocity redoes them.
        self.assertEqual(self.rc, 0, self.out[-3000:])
        from erodem.case import stages
        from erodem.case.params import load_case
        values = load_case(os.path.join(self.case, "case.toml"))
        fresh = {s.name: stages.is_up_to_date(self.case, s, values) for s in stages.STAGES}
        self.assertEqual(set(fresh.values()), {True}, fresh)
        for key, new, stale in (("particles.diameter", 400e-6, {"dem", "post"}),
                                ("dem.wear_time", 0.05, {"dem", "post"}),
                                ("gas.velocity", 15.24, {"mesh", "cfd", "export"})):
            changed = dict(values, **{key: new})
            got = {s.name for s in stages.STAGES if not stages.is_up_to_date(self.case, s, changed)}
            self.assertEqual(got, stale, key)


if __name__ == "__main__":
    unittest.main()
