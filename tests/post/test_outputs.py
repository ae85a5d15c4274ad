"""Files written by post_case / erodem-post, erodem-compare and erodem-total-wear.

A synthetic case (fixtures: bend.json + two sub-window wear files of a U-bend whose extrados rate
is a known step pattern) is post-processed; the CSVs behind the figures must hold the known bin
values, the summary the known totals and peaks, and every figure must be a PNG. The commands are
also run through their build/bin wrappers when ERODEM_BIN is set (ctest sets it).
"""

import json
import math
import os
import subprocess
import tempfile
import unittest

import numpy as np

import fixtures as fx
from erodem.post import PostError
from erodem.post.compare import compare
from erodem.post.post import post_case, post_files, read_csv_table
from erodem.post.totals import totals

RHO = 2700.0
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def zone_rate(theta, phi, scale):
    """Extrados (|phi| < 15) wear in 3-deg cells at 33-36 deg (3 units), 105-108 (2) and
    171-174 (1), background 0.1 units everywhere on the bend; 1 unit = scale m/s."""
    r = np.full(len(theta), 0.1)
    ext = np.abs(phi) < 15
    for lo, h in ((33, 3.0), (105, 2.0), (171, 1.0)):
        r[ext & (theta > lo) & (theta < lo + 3)] = h
    return r * scale


def make_case(root, scale=1e-10, wobble=0.2):
    """Case dir with two sub-windows [1, 2] s and [2, 3] s of rates scale*(1 -+ wobble)*pattern."""
    bend = fx.default_bend(L_in=0.123, L_out=0.123)
    os.makedirs(os.path.join(root, "geometry"))
    os.makedirs(os.path.join(root, "dem"))
    fx.write_bend_json(os.path.join(root, "geometry", "bend.json"), bend)
    m = fx.wall_mesh(bend, n_theta=60, n_phi=24, n_leg=3)
    c, n, a = fx.triangle_props(m["vertices"])
    th = np.where(m["part"] == "bend", m["coord"], -1.0)
    rate = np.where(m["part"] == "bend", zone_rate(th, m["phi_deg"], scale), 0.05 * scale)
    for k, f in enumerate((1 - wobble, 1 + wobble)):
        fx.write_wear_csv(os.path.join(root, "dem", f"wear_{k}.csv"), c, n, a, f * rate * a,
                          t0=1.0 + k, t1=2.0 + k, rho=RHO)
    return m, a, rate


class PostCase(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.case = os.path.join(cls.tmp.name, "case")
        cls.m, cls.a, cls.rate = make_case(cls.case)
        cls.summary = post_case(cls.case)
        cls.out = os.path.join(cls.case, "post")

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_files_and_pngs(self):
        for f in ("wear_vs_angle.csv", "wear_vs_angle.png", "wear_legs.csv", "wear_along_pipe.png",
                  "wall_map.csv", "wall_map.png", "peaks.csv", "summary.json"):
            self.assertTrue(os.path.isfile(os.path.join(self.out, f)), f)
        for f in ("wear_vs_angle.png", "wear_along_pipe.png", "wall_map.png"):
            with open(os.path.join(self.out, f), "rb") as fh:
                self.assertEqual(fh.read(8), PNG_MAGIC, f)

    def test_extrados_curve_csv_holds_the_known_rates(self):
        meta, cols = read_csv_table(os.path.join(self.out, "wear_vs_angle.csv"))
        expect = np.full(60, 0.1e-10)
        expect[[11, 35, 57]] = [3e-10, 2e-10, 1e-10]   # bins [33,36), [105,108), [171,174)
        np.testing.assert_allclose(cols["extrados_rate_m_s"], expect, rtol=1e-9)
        np.testing.assert_allclose(cols["extrados_mass_rate_kg_m2_s"], RHO * expect, rtol=1e-9)
        # Sub-window rates are (1 -+ 0.2) x rate: standard error |0.4 rate| / 2 = 0.2 rate.
        np.testing.assert_allclose(cols["extrados_rate_sem_m_s"], 0.2 * expect, rtol=1e-6)
        self.assertEqual(meta["sub_windows"], "2")
        self.assertEqual(meta["window_s"], "2")
        for name in ("theta_lo_deg", "extrados_area_m2", "wall_rate_m_s", "wall_W_m3"):
            self.assertIn(name, cols)

    def test_map_csv_matches_the_binned_values(self):
        _, mp = read_csv_table(os.path.join(self.out, "wall_map.csv"))
        _, cv = read_csv_table(os.path.join(self.out, "wear_vs_angle.csv"))
        # Re-bin the map cells: summing W and area over phi gives back the wall curve, and
        # over |phi| <= 15 the extrados curve.
        for band, col in ((180.0, "wall_rate_m_s"), (15.0, "extrados_rate_m_s")):
            sel = (mp["phi_lo_deg"] >= -band - 1e-9) & (mp["phi_hi_deg"] <= band + 1e-9)
            W = np.bincount(((mp["theta_lo_deg"][sel]) / 3).round().astype(int),
                            weights=mp["W_m3"][sel], minlength=60)
            A = np.bincount(((mp["theta_lo_deg"][sel]) / 3).round().astype(int),
                            weights=mp["area_m2"][sel], minlength=60)
            np.testing.assert_allclose(W / (A * 2.0), cv[col], rtol=1e-9)
        self.assertEqual(len(mp["rate_m_s"]), 60 * 36)   # 3 deg x 10 deg cells

    def test_legs_csv(self):
        _, lg = read_csv_table(os.path.join(self.out, "wear_legs.csv"))
        legs = np.array(lg["leg"])
        self.assertEqual(set(legs), {"inlet", "outlet"})
        np.testing.assert_allclose(lg["wall_rate_m_s"], 0.05e-10, rtol=1e-9)
        self.assertTrue(np.all(lg["s_hi_m"][legs == "inlet"] <= 1e-12))
        self.assertTrue(np.all(lg["s_lo_m"][legs == "outlet"] >= -1e-12))
        self.assertEqual(int(np.sum(legs == "inlet")), 3)   # 0.123 m / 0.041 m

    def test_summary_totals_and_peaks(self):
        s = self.summary
        ring = self.a * self.rate                       # m3/s per triangle (mean of 0.8, 1.2)
        self.assertAlmostEqual(s["total_wear_rate_m3_s"] / ring.sum(), 1.0, places=9)
        self.assertAlmostEqual(s["total_wear_rate_kg_s"] / (RHO * ring.sum()), 1.0, places=9)
        bend = self.m["part"] == "bend"
        self.assertAlmostEqual(s["bend_wear_rate_m3_s"] / ring[bend].sum(), 1.0, places=9)
        self.assertAlmostEqual(s["total_wear_rate_sem_m3_s"] / (0.2 * ring.sum()), 1.0, places=6)
        self.assertEqual([round(p["theta_deg"], 6) for p in s["peaks"]], [34.5, 106.5, 172.5])
        self.assertAlmostEqual(s["peaks"][0]["rate_m_s"] / 3e-10, 1.0, places=9)
        _, pk = read_csv_table(os.path.join(self.out, "peaks.csv"))
        np.testing.assert_allclose(pk["theta_deg"], [34.5, 106.5, 172.5])
        with open(os.path.join(self.out, "summary.json")) as f:
            self.assertEqual(json.load(f)["peaks"][1]["theta_deg"], 106.5)

    def test_missing_case_inputs(self):
        with self.assertRaisesRegex(PostError, "no wear files"):
            os.makedirs(os.path.join(self.tmp.name, "empty"), exist_ok=True)
            post_case(os.path.join(self.tmp.name, "empty"))
        with self.assertRaisesRegex(PostError, "not a case directory"):
            post_case(os.path.join(self.tmp.name, "nowhere"))


class Elbow(unittest.TestCase):
    def test_90_degree_elbow_with_penetration_per_mass(self):
        # Validation-case measure (Chen et al. 2004): penetration per particle mass, m/kg =
        # rate (m/s) / particle mass flow (kg/s). Uniform 4e-10 m/s at 2.08e-4 kg/s (docs/model.md)
        # -> 4e-10 / 2.08e-4 = 1.923e-6 m/kg in every bin; 90 / 3 = 30 bins.
        with tempfile.TemporaryDirectory() as d:
            bend = fx.default_bend(R=0.0381, angle=90.0, D=0.0254, L_in=0.05, L_out=0.05)
            bj = os.path.join(d, "bend.json")
            fx.write_bend_json(bj, bend)
            m = fx.wall_mesh(bend, n_theta=30, n_phi=12, n_leg=2)
            c, n, a = fx.triangle_props(m["vertices"])
            wf = os.path.join(d, "wear.csv")
            fx.write_wear_csv(wf, c, n, a, 4e-10 * a * 3.0, t0=1.0, t1=4.0)
            s = post_files([wf], bj, os.path.join(d, "post"), mass_flow=2.08e-4)
            _, cols = read_csv_table(os.path.join(d, "post", "wear_vs_angle.csv"))
            self.assertEqual(len(cols["theta_mid_deg"]), 30)
            np.testing.assert_allclose(cols["extrados_penetration_per_mass_m_kg"],
                                       4e-10 / 2.08e-4, rtol=1e-9)
            self.assertEqual(s["particle_mass_flow_kg_s"], 2.08e-4)
            self.assertTrue(os.path.isfile(os.path.join(d, "post", "wear_per_mass_vs_angle.png")))
            with self.assertRaisesRegex(PostError, "mass flow = -1.0 kg/s must be positive"):
                post_files([wf], bj, os.path.join(d, "post"), mass_flow=-1.0)


class Comparisons(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.cases = {}
        for u, scale in ((15.24, 0.5e-10), (30.48, 1e-10), (45.72, 2e-10)):
            d = os.path.join(cls.tmp.name, f"u{u}")
            m, a, rate = make_case(d, scale=scale)
            cls.cases[u] = (d, a, rate, scale)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_compare_csv_holds_each_runs_curve(self):
        out = os.path.join(self.tmp.name, "cmp")
        runs = [(f"{u} m/s", [d]) for u, (d, *_ ) in self.cases.items()]
        compare(runs, out)
        _, cols = read_csv_table(os.path.join(out, "compare_extrados.csv"))
        for u, (d, a, rate, scale) in self.cases.items():
            expect = np.full(60, 0.1 * scale)
            expect[[11, 35, 57]] = [3 * scale, 2 * scale, scale]
            np.testing.assert_allclose(cols[f"{u}_m_s_rate_m_s"], expect, rtol=1e-9)
            np.testing.assert_allclose(cols[f"{u}_m_s_rate_sem_m_s"], 0.2 * expect, rtol=1e-6)
        _, pk = read_csv_table(os.path.join(out, "compare_extrados_peaks.csv"))
        self.assertEqual(len(pk["rank"]), 9)
        with open(os.path.join(out, "compare_extrados.png"), "rb") as fh:
            self.assertEqual(fh.read(8), PNG_MAGIC)

    def test_compare_accepts_post_csv(self):
        d = self.cases[30.48][0]
        post_case(d)
        out = os.path.join(self.tmp.name, "cmp2")
        compare([("from csv", [os.path.join(d, "post", "wear_vs_angle.csv")]), ("raw", [d])], out)
        _, cols = read_csv_table(os.path.join(out, "compare_extrados.csv"))
        np.testing.assert_allclose(cols["from_csv_rate_m_s"], cols["raw_rate_m_s"], rtol=1e-9)
        np.testing.assert_allclose(cols["from_csv_rate_sem_m_s"], cols["raw_rate_sem_m_s"],
                                   rtol=1e-9)

    def test_compare_normalized_shapes(self):
        # Runs differing only by a factor (0.5, 1, 2) have identical normalized curves: 1 at the
        # zone-1 bin, 2/3 at zone 2, 1/3 at zone 3, 0.1/3 elsewhere.
        out = os.path.join(self.tmp.name, "cmpn")
        compare([(f"u{u}", [d]) for u, (d, *_ ) in self.cases.items()], out, normalize=True)
        _, cols = read_csv_table(os.path.join(out, "compare_extrados.csv"))
        expect = np.full(60, 0.1 / 3)
        expect[[11, 35, 57]] = [1.0, 2 / 3, 1 / 3]
        for u in self.cases:
            np.testing.assert_allclose(cols[f"u{u}_rate_rel"], expect, rtol=1e-9)
            np.testing.assert_allclose(cols[f"u{u}_rate_sem_rel"], 0.2 * expect, rtol=1e-6)

    def test_compare_maps_hold_each_runs_map(self):
        from erodem.post.compare import compare_maps
        d = self.cases[45.72][0]
        post_case(d)
        out = os.path.join(self.tmp.name, "maps")
        compare_maps([("raw", [d]), ("csv", [os.path.join(d, "post", "wear_vs_angle.csv")])], out)
        _, mp = read_csv_table(os.path.join(out, "compare_extrados_maps.csv"))
        _, ref = read_csv_table(os.path.join(d, "post", "wall_map.csv"))
        run = np.array(mp["run"])
        for label in ("raw", "csv"):
            np.testing.assert_allclose(mp["rate_m_s"][run == label], ref["rate_m_s"], rtol=1e-9)
            np.testing.assert_allclose(mp["phi_lo_deg"][run == label], ref["phi_lo_deg"])
        # The zone-1 extrados cells (theta 33-36, |phi| < 15) carry 3 x 2e-10 m/s.
        cell = (ref["theta_lo_deg"] == 33) & (np.abs(ref["phi_lo_deg"] + 5) <= 6)
        np.testing.assert_allclose(ref["rate_m_s"][cell], 6e-10, rtol=1e-9)
        with open(os.path.join(out, "compare_extrados_maps.png"), "rb") as fh:
            self.assertEqual(fh.read(8), PNG_MAGIC)

    def test_compare_rejects_different_bins(self):
        d = self.cases[30.48][0]
        with self.assertRaisesRegex(PostError, "bins differ"):
            from erodem.post.runs import extrados_curve  # noqa: F401
            post_case(d, out_dir=os.path.join(self.tmp.name, "p6"), bin_deg=6.0)
            compare([("a", [d]), ("b", [os.path.join(self.tmp.name, "p6", "wear_vs_angle.csv")])],
                    os.path.join(self.tmp.name, "cmp3"))

    def test_totals_csv(self):
        out = os.path.join(self.tmp.name, "tot")
        totals([("", u, [d]) for u, (d, *_ ) in self.cases.items()], out, mass=True)
        _, cols = read_csv_table(os.path.join(out, "total_wear_vs_velocity.csv"))
        np.testing.assert_allclose(cols["gas_velocity_m_s"], [15.24, 30.48, 45.72])
        for j, (u, (d, a, rate, scale)) in enumerate(sorted(self.cases.items())):
            self.assertAlmostEqual(cols["total_wear_rate_m3_s"][j] / np.sum(a * rate), 1, places=9)
            self.assertAlmostEqual(cols["total_wear_rate_kg_s"][j] / (RHO * np.sum(a * rate)), 1,
                                   places=9)
            self.assertAlmostEqual(cols["total_wear_rate_sem_m3_s"][j] / (0.2 * np.sum(a * rate)),
                                   1, places=6)
        with open(os.path.join(out, "total_wear_vs_velocity.png"), "rb") as fh:
            self.assertEqual(fh.read(8), PNG_MAGIC)


class Commands(unittest.TestCase):
    """The build/bin wrappers: exit status, one-line errors, outputs."""

    def setUp(self):
        self.bin = os.environ.get("ERODEM_BIN")
        if not self.bin or not os.path.isfile(os.path.join(self.bin, "erodem-post")):
            self.skipTest("ERODEM_BIN with erodem-post not set (the ctest registration sets it)")
        self.tmp = tempfile.TemporaryDirectory()

    def tearDown(self):
        self.tmp.cleanup()

    def run_tool(self, *args):
        return subprocess.run([os.path.join(self.bin, args[0])] + list(args[1:]),
                              capture_output=True, text=True, encoding="utf-8", timeout=120)

    def test_post_case_and_errors(self):
        case = os.path.join(self.tmp.name, "case")
        make_case(case)
        r = self.run_tool("erodem-post", case)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("peak 1: theta = 34.5 deg", r.stdout)
        self.assertTrue(os.path.isfile(os.path.join(case, "post", "summary.json")))
        bad = os.path.join(self.tmp.name, "bad.csv")
        fx.write_wear_csv(bad, np.zeros((1, 3)), np.ones((1, 3)), np.ones(1), np.zeros(1),
                          columns=[c for c in fx.HEADER.split(",") if c != "area_m2"])
        r = self.run_tool("erodem-post", "--bend", os.path.join(case, "geometry", "bend.json"),
                          "--out", self.tmp.name, bad)
        self.assertEqual(r.returncode, 2)
        self.assertIn("area_m2", r.stderr)
        self.assertEqual(len(r.stderr.strip().splitlines()), 1)
        r = self.run_tool("erodem-post", bad)
        self.assertEqual(r.returncode, 2)
        self.assertIn("--bend BEND_JSON is required", r.stderr)

    def test_help_of_every_command(self):
        for tool in ("erodem-post", "erodem-compare", "erodem-total-wear"):
            r = self.run_tool(tool, "--help")
            self.assertEqual(r.returncode, 0, tool)
            self.assertIn(f"usage: {tool}", r.stdout)

    def test_total_wear_bad_velocity(self):
        r = self.run_tool("erodem-total-wear", "--point", "fast", self.tmp.name)
        self.assertEqual(r.returncode, 2)
        self.assertIn("gas velocity 'fast' is not a number", r.stderr)


if __name__ == "__main__":
    unittest.main()
