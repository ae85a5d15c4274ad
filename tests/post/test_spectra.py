"""erodem-impact-spectra: impact files -> speed/angle histograms per extrados zone (paper Fig. 10).

The impacts are placed by hand on the wall of the default U-bend (R = 3.25 D, D = 0.041 m) at
chosen bend angles theta and circumferential angles phi, with chosen speeds and angles, so the
counts per zone and bin, the rates per second and the means follow by hand (written out in each
test). Wall points are built here from the bend description (not with erodem_gas.bend):
    p = c + R e(theta) + a (cos(phi) e(theta) + sin(phi) n),
    e(theta) = cos(theta) e0 + sin(theta) t0
"""

import math
import os
import subprocess
import tempfile
import unittest

import numpy as np

import fixtures as fx
from erodem.post import PostError
from erodem.post.impacts import COLUMNS as ALL_COLUMNS
from erodem.post.impacts import read_impact_csv
from erodem.post.post import read_csv_table
from erodem.post.spectra import impact_spectra, write_spectra
from require import require_tools

BEND = fx.default_bend()
COLUMNS = ALL_COLUMNS[:-1]   # version 1-2 files: no `weight` column (version 3: test_parcel_weights)
R, A = BEND["bend_radius"], 0.5 * BEND["diameter"]


def wall_point(theta_deg, phi_deg, R=R):
    """(point, unit normal into the wall) in the default frame: c = (0, R, 0), e0 = -y, t0 = +x."""
    th, ph = math.radians(theta_deg), math.radians(phi_deg)
    e = np.array([math.sin(th), -math.cos(th), 0.0])
    out = math.cos(ph) * e + math.sin(ph) * np.array([0.0, 0.0, 1.0])
    return np.array([0.0, R, 0.0]) + R * e + A * out, out


def impact_row(theta_deg, phi_deg, speed, angle_deg, t=1.0, pid=1, point=None, R=R):
    """One row of the impact CSV with v split into normal (angle) and tangential parts."""
    p, n = wall_point(theta_deg, phi_deg, R) if point is None else (np.asarray(point), np.array(
        [0.0, -1.0, 0.0]))
    tang = np.cross(n, [0.0, 0.0, 1.0]) if abs(n[2]) < 0.9 else np.array([1.0, 0.0, 0.0])
    tang /= np.linalg.norm(tang)
    vn, vt = speed * math.sin(math.radians(angle_deg)), speed * math.cos(math.radians(angle_deg))
    v = vn * n + vt * tang
    return [t, pid, 0, *p, *n, *v, speed, vn, vt, angle_deg, 1e-4]


def write_impacts(path, rows, t0, t1, mesh="wall", impacts_line=True, header=COLUMNS,
                  keep_time=False):
    """An impact file; the rows' time_s is set to the window's middle unless keep_time."""
    if not keep_time:
        rows = [[0.5 * (t0 + t1)] + list(r[1:]) for r in rows]
    with open(path, "w") as f:
        f.write(f"# mesh = {mesh}\n# window_start_s = {t0}\n# window_end_s = {t1}\n"
                f"# time = {t1}\n")
        if impacts_line:
            f.write(f"# impacts = {len(rows)}\n")
        f.write("# units: s, m, m/s, deg\n" + ",".join(header) + "\n")
        for r in rows:
            f.write(",".join(f"{v:.12g}" for v in r[:len(header)]) + "\n")


def zone(result, run, k):
    return result["runs"][run]["zones"][k]


class Spectra(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        d = cls.tmp.name
        cls.bend_json = os.path.join(d, "bend.json")
        fx.write_bend_json(cls.bend_json, BEND)
        cls.a = os.path.join(d, "impacts_a.csv")      # window [1.0, 1.5] s
        write_impacts(cls.a, [
            impact_row(30.0, 0.0, 10.0, 30.0),        # zone 1, band
            impact_row(45.0, 10.0, 12.0, 62.0),       # zone 1, band (|phi| = 10 <= 15)
            impact_row(45.0, 40.0, 7.0, 12.0),        # zone 1, outside the band
            impact_row(100.0, -14.0, 3.2, 90.0),      # zone 2, band, head-on (last angle bin)
            impact_row(70.0, 0.0, 5.0, 20.0),         # between zones 1 and 2: no zone
            impact_row(0, 0, 9.0, 80.0, point=[-0.1, -A, 0.0]),   # inlet leg: not in the bend
        ], 1.0, 1.5)
        cls.b = os.path.join(d, "impacts_b.csv")      # window [1.5, 2.5] s
        write_impacts(cls.b, [impact_row(179.0, 0.0, 4.5, 45.0),      # zone 3
                              impact_row(20.0, 0.0, 10.0, 0.0)], 1.5, 2.5)   # zone 1 lower edge
        cls.c = os.path.join(d, "impacts_c.csv")      # window [2.5, 3.0] s, no impact
        write_impacts(cls.c, [], 2.5, 3.0)
        cls.fill = os.path.join(d, "impacts_fill.csv")  # fill time: skipped
        write_impacts(cls.fill, [], 0.0, 0.0)
        cls.res = impact_spectra([("all", [cls.fill, cls.a, cls.b, cls.c]), ("b only", [cls.b])],
                                 cls.bend_json, quiet=True)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_counts_and_rates_per_zone(self):
        # Window of "all" = 0.5 + 1.0 + 0.5 s = 2 s (fill file skipped). Band impacts: zone 1 at
        # 30, 45 (phi 10), 20 deg -> 3, 1.5 per s; zone 2 one (100 deg) 0.5/s; zone 3 one 0.5/s.
        r = self.res["runs"][0]
        self.assertEqual((r["window_s"], r["sub_windows"], r["impacts_total"]), (2.0, 3, 8))
        self.assertEqual(r["impacts_in_bend"], 7)
        self.assertEqual([z["impacts"] for z in r["zones"]], [3, 1, 1])
        np.testing.assert_allclose([z["impacts_per_s"] for z in r["zones"]], [1.5, 0.5, 0.5])
        # Batch means over the 3 sub-windows (0.5, 1, 0.5 s): zone 1 holds 2, 1, 0 impacts ->
        # rates 4, 1, 0 /s, mean 5/3, sample variance ((7/3)^2 + (2/3)^2 + (5/3)^2) / 2 = 13/3,
        # s.e. sqrt(13/3) / sqrt(3) = sqrt(13) / 3. One window ("b only"): no s.e.
        self.assertAlmostEqual(r["zones"][0]["impacts_per_s_sem"], math.sqrt(13.0) / 3.0)
        self.assertTrue(math.isnan(self.res["runs"][1]["zones"][0]["impacts_per_s_sem"]))
        # "b only": window 1 s, zone 1 holds the 20-deg impact, zone 3 the 179-deg one.
        b = self.res["runs"][1]
        self.assertEqual(b["window_s"], 1.0)
        self.assertEqual([z["impacts_per_s"] for z in b["zones"]], [1.0, 0.0, 1.0])
        self.assertTrue(math.isnan(zone(self.res, 1, 1)["mean_speed_m_s"]))

    def test_means_and_medians(self):
        z = zone(self.res, 0, 0)          # speeds 10, 12, 10 m/s at 30, 62, 0 deg
        self.assertAlmostEqual(z["mean_speed_m_s"], 32.0 / 3)
        self.assertAlmostEqual(z["median_speed_m_s"], 10.0)
        self.assertAlmostEqual(z["mean_angle_deg"], 92.0 / 3)
        self.assertAlmostEqual(z["median_angle_deg"], 30.0)
        # normal speed v sin(angle): 10 sin 30 = 5, 12 sin 62, 0
        self.assertAlmostEqual(z["mean_normal_speed_m_s"],
                               (5.0 + 12.0 * math.sin(math.radians(62.0))) / 3)

    def test_histogram_bins(self):
        # Speed bins of 1 m/s from 0 to one bin above the fastest zone impact (12 m/s) -> 13 bins.
        se = self.res["speed_edges_m_s"]
        self.assertEqual((len(se), se[-1]), (14, 13.0))
        self.assertEqual(len(self.res["angle_edges_deg"]), 19)     # 0..90 deg in 5-deg bins
        z1 = zone(self.res, 0, 0)
        self.assertEqual(np.nonzero(z1["speed"]["impacts"])[0].tolist(), [10, 12])
        self.assertEqual(z1["speed"]["impacts"][10], 2)
        np.testing.assert_allclose(z1["speed"]["impacts_per_s"][10], 1.0)   # 2 impacts / 2 s
        np.testing.assert_allclose(z1["speed"]["fraction"][12], 1.0 / 3)
        self.assertEqual(np.nonzero(z1["angle"]["impacts"])[0].tolist(), [0, 6, 12])  # 0, 30, 62
        z2 = zone(self.res, 0, 1)
        self.assertEqual(np.nonzero(z2["angle"]["impacts"])[0].tolist(), [17])   # 90 -> [85, 90]
        self.assertEqual(np.nonzero(zone(self.res, 0, 2)["angle"]["impacts"])[0].tolist(), [9])
        for z in self.res["runs"][0]["zones"]:
            self.assertEqual(sum(z["speed"]["impacts"]), z["impacts"])
            self.assertEqual(z["speed"]["outside"], 0)

    def test_whole_wall_and_band_width(self):
        # --wall adds the phi = 40 impact to zone 1; a 10-deg band (|phi| <= 5) keeps only the
        # phi = 0 impacts (30 and 20 deg) there and drops the phi = -14 one from zone 2.
        w = impact_spectra([("all", [self.a, self.b, self.c])], self.bend_json, wall=True,
                           quiet=True)
        self.assertEqual([z["impacts"] for z in w["runs"][0]["zones"]], [4, 1, 1])
        self.assertIsNone(w["band_deg"])
        n = impact_spectra([("all", [self.a, self.b])], self.bend_json, band_deg=10.0, quiet=True)
        self.assertEqual([z["impacts"] for z in n["runs"][0]["zones"]], [2, 0, 1])

    def test_custom_zones_and_bins(self):
        # One zone 0-180 deg (the whole bend, band): 30, 45, 100, 70, 179, 20 deg -> 6 impacts.
        res = impact_spectra([("all", [self.a, self.b])], self.bend_json, zones=[(0, 180)],
                             speed_bin_m_s=5.0, speed_max_m_s=10.0, angle_bin_deg=30.0,
                             quiet=True)
        z = res["runs"][0]["zones"][0]
        self.assertEqual(z["impacts"], 6)
        # speeds 10, 12, 3.2, 5, 4.5, 10 over [0, 5), [5, 10]: 3.2, 4.5 | 5, 10, 10; 12 outside
        self.assertEqual(z["speed"]["impacts"], [2, 3])
        self.assertEqual(z["speed"]["outside"], 1)
        # angles 30, 62, 90, 20, 45, 0 over [0, 30), [30, 60), [60, 90]
        self.assertEqual(z["angle"]["impacts"], [2, 2, 2])
        # touching zones share nothing: 0-45 and 45-180 split the 45-deg impact once
        t = impact_spectra([("all", [self.a, self.b])], self.bend_json, zones=[(0, 45), (45, 180)],
                           quiet=True)
        self.assertEqual([z["impacts"] for z in t["runs"][0]["zones"]], [2, 4])

    def test_output_files(self):
        out = os.path.join(self.tmp.name, "out")
        write_spectra(self.res, out, "spec")
        _, cols = read_csv_table(os.path.join(out, "spec.csv"))
        runs, zones, qs = (np.array(cols[k]) for k in ("run", "zone", "quantity"))
        sel = (runs == "all") & (zones == "zone 1") & (qs == "speed")
        self.assertEqual(int(sel.sum()), 13)
        np.testing.assert_allclose(cols["bin_lo"][sel][10], 10.0)
        np.testing.assert_allclose(cols["impacts_per_s"][sel][10], 1.0)
        sel = (runs == "b only") & (zones == "zone 3") & (qs == "angle")
        self.assertEqual(int(sel.sum()), 18)
        np.testing.assert_allclose(cols["fraction"][sel][9], 1.0)
        _, s = read_csv_table(os.path.join(out, "spec_summary.csv"))
        self.assertEqual(s["run"], ["all"] * 3 + ["b only"] * 3)
        np.testing.assert_allclose(s["impacts_per_s"], [1.5, 0.5, 0.5, 1.0, 0.0, 1.0])
        np.testing.assert_allclose(s["window_s"], [2, 2, 2, 1, 1, 1])
        np.testing.assert_allclose(s["sub_windows"], [3, 3, 3, 1, 1, 1])
        self.assertAlmostEqual(s["impacts_per_s_sem"][0], math.sqrt(13.0) / 3.0, places=9)
        np.testing.assert_allclose(s["theta_lo_deg"][:3], [20, 80, 150])
        with open(os.path.join(out, "spec.png"), "rb") as fh:
            self.assertEqual(fh.read(4), b"\x89PNG")


class BadInput(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.d = self.tmp.name
        self.bj = os.path.join(self.d, "bend.json")
        fx.write_bend_json(self.bj, BEND)

    def tearDown(self):
        self.tmp.cleanup()

    def path(self, name):
        return os.path.join(self.d, name)

    def test_reader_errors(self):
        p = self.path("x.csv")
        write_impacts(p, [impact_row(30, 0, 1, 10)], 0, 1, header=COLUMNS[:-2])
        with self.assertRaisesRegex(PostError, r"x\.csv:7: header lacks column\(s\) angle_deg"):
            read_impact_csv(p)
        row = impact_row(30, 0, 1, 10)
        row[12] = float("nan")
        write_impacts(p, [row], 0, 1)
        with self.assertRaisesRegex(PostError, r"x\.csv:8: speed_m_s = 'nan' is not finite"):
            read_impact_csv(p)
        write_impacts(p, [impact_row(30, 0, 1, 10)], 1.0, 1.0)
        with self.assertRaisesRegex(PostError, "window_end_s = 1.0 <= window_start_s = 1.0 but "
                                               "the file has 1 impact rows"):
            read_impact_csv(p)
        with open(p, "w") as f:
            f.write("# window_end_s = 1\n" + ",".join(COLUMNS) + "\n")
        with self.assertRaisesRegex(PostError, "no '# window_start_s = ...' comment line"):
            read_impact_csv(p)
        write_impacts(p, [impact_row(30, 0, 1, 10)] * 2, 0, 1)
        with open(p) as f:
            text = f.read().replace("# impacts = 2", "# impacts = 3")
        with open(p, "w") as f:
            f.write(text)
        with self.assertRaisesRegex(PostError, r"'# impacts = 3' but 2 rows"):
            read_impact_csv(p)
        # a receding contact (v.n < 0: fix wear/siem writes it signed) is left out and counted
        row = impact_row(30, 0, 1, 10)
        row[13] = -0.5
        row[15] = -3.0
        write_impacts(p, [row, impact_row(30, 0, 1, 10)], 0, 1)
        got = read_impact_csv(p)
        self.assertEqual((len(got), got.receding), (1, 1))
        self.assertAlmostEqual(float(got.normal_speed[0]), math.sin(math.radians(10.0)), places=10)
        row = impact_row(30, 0, 1, 10)
        row[12] = -1.0
        write_impacts(p, [row], 0, 1)
        with self.assertRaisesRegex(PostError, r"speed_m_s = -1 must not be negative"):
            read_impact_csv(p)
        # the window is (start, end]: an impact at the start time belongs to the previous file
        write_impacts(p, [impact_row(30, 0, 1, 10, t=2.0)], 2.0, 3.0, keep_time=True)
        with self.assertRaisesRegex(PostError, r"x\.csv:8: time_s = 2 lies outside the file's "
                                               r"window \(2, 3\] s"):
            read_impact_csv(p)
        write_impacts(p, [impact_row(30, 0, 1, 10, t=3.0)], 2.0, 3.0, keep_time=True)
        self.assertEqual(len(read_impact_csv(p)), 1)

    def test_schema_line(self):
        # version 2 of the fix's impact CSV starts with `# schema: erodem.wear_siem.impacts 2`;
        # without it a file is version 1; the layout is the same
        p = self.path("x.csv")
        rows = [impact_row(30, 0, 1, 10), impact_row(60, 20, 2, 30)]
        write_impacts(p, rows, 0, 1)
        v1 = read_impact_csv(p)
        with open(p) as f:
            text = f.read()
        for first, error in (("# schema: erodem.wear_siem.impacts 2", None),
                             ("# schema: erodem.wear_siem.impacts 1", None),
                             ("# schema: erodem.wear_siem.triangles 2",
                              r"x\.csv:1: schema 'erodem.wear_siem.triangles' is not "
                              r"'erodem.wear_siem.impacts'"),
                             ("# schema: erodem.wear_siem.impacts 3", None),
                             ("# schema: erodem.wear_siem.impacts 4",
                              r"x\.csv:1: erodem.wear_siem.impacts version 4 is not one this "
                              r"erodem reads \(1 to 3\)")):
            with open(p, "w") as f:
                f.write(first + "\n" + text)
            if error:
                with self.assertRaisesRegex(PostError, error):
                    read_impact_csv(p)
                continue
            got = read_impact_csv(p)
            np.testing.assert_array_equal(got.point, v1.point)
            np.testing.assert_array_equal(got.speed, v1.speed)
            np.testing.assert_array_equal(got.angle, v1.angle)
            self.assertEqual((got.window_start, got.window_end), (v1.window_start, v1.window_end))

    def test_parcel_weights(self):
        """Version 3 rows carry `weight` (alpha^3 per parcel of coarse graining): a parcel of
        alpha 3 (weight 27) and an original (1) in zone 1 count 28 impacts over 2 rows, 28 per s
        in a 1 s window, one speed bin holding 27 and one 1; the mean speed is the originals':
        (27 x 10 + 1 x 4) / 28 m/s. A weight below 1 is refused by name."""
        p = self.path("w.csv")
        rows = [impact_row(30.0, 0.0, 10.0, 30.0) + [27.0], impact_row(40.0, 0.0, 4.0, 30.0) + [1.0]]
        write_impacts(p, rows, 0.0, 1.0, header=ALL_COLUMNS)
        with open(p) as f:
            text = f.read()
        with open(p, "w") as f:
            f.write("# schema: erodem.wear_siem.impacts 3\n" + text)
        bend = os.path.join(self.tmp.name, "bend.json")
        fx.write_bend_json(bend, BEND)
        z = zone(impact_spectra([("w", [p])], bend, quiet=True), 0, 0)
        self.assertEqual((z["impacts"], z["rows"]), (28, 2))
        self.assertAlmostEqual(z["impacts_per_s"], 28.0)
        self.assertEqual(sorted(v for v in z["speed"]["impacts"] if v), [1, 27])
        self.assertAlmostEqual(z["mean_speed_m_s"], (27 * 10.0 + 4.0) / 28)
        with open(p, "w") as f:
            f.write(text.replace(",27\n", ",0.5\n"))
        with self.assertRaisesRegex(PostError, r"w\.csv:\d+: weight = 0.5 must be >= 1"):
            read_impact_csv(p)

    def test_run_errors(self):
        a, b, f = self.path("a.csv"), self.path("b.csv"), self.path("fill.csv")
        write_impacts(a, [impact_row(30, 0, 1, 10)], 0.0, 1.0)
        write_impacts(b, [impact_row(30, 0, 1, 10)], 0.5, 2.0)
        write_impacts(f, [], 0.0, 0.0)
        with self.assertRaisesRegex(PostError, r"a\.csv \[0\.0, 1\.0\] s and .*b\.csv .* overlap"):
            impact_spectra([("r", [a, b])], self.bj, quiet=True)
        with self.assertRaisesRegex(PostError, "no impact file with a window"):
            impact_spectra([("r", [f])], self.bj, quiet=True)
        with self.assertRaisesRegex(PostError, "zone 3 = 150-200 deg ends beyond the bend angle"):
            impact_spectra([("r", [a])], self.bj, zones=[(20, 60), (80, 130), (150, 200)])
        with self.assertRaisesRegex(PostError, "need --bend BEND_JSON"):
            impact_spectra([("r", [a])])
        with self.assertRaisesRegex(PostError, "no impact files dem/impacts_"):
            impact_spectra([("r", self.d)])

    def make_case(self, name, bend, rows, t0=0.0, t1=1.0):
        case = self.path(name)
        os.makedirs(os.path.join(case, "geometry"))
        os.makedirs(os.path.join(case, "dem"))
        fx.write_bend_json(os.path.join(case, "geometry", "bend.json"), bend)
        write_impacts(os.path.join(case, "dem", "impacts_1.csv"), rows, t0, t1)
        return case

    def test_each_case_uses_its_own_bend(self):
        # Case "wide" has R' = 0.3 m: its extrados impact at 45 deg, the point
        # ((R' + a) sin 45, R' - (R' + a) cos 45) = (0.2266, 0.0734) m, lies on the default bend
        # (R = 0.13325) at atan2(0.2266, R - 0.0734) = 75.2 deg, in no zone; read with its own
        # bend.json it is in zone 1. A 90-degree elbow cannot be compared on bend angles.
        a = self.make_case("a", BEND, [impact_row(105, 0, 5, 30)])
        wide = self.make_case("wide", fx.default_bend(R=0.3), [impact_row(45, 0, 5, 30, R=0.3)])
        res = impact_spectra([("a", a), ("wide", wide)], quiet=True)
        self.assertEqual([z["impacts"] for z in res["runs"][0]["zones"]], [0, 1, 0])
        self.assertEqual([z["impacts"] for z in res["runs"][1]["zones"]], [1, 0, 0])
        p = wall_point(45, 0, 0.3)[0]
        self.assertAlmostEqual(math.degrees(math.atan2(p[0], R - p[1])), 75.2, delta=0.05)
        forced = impact_spectra([("wide", wide)], self.bj, quiet=True)   # --bend overrides
        self.assertEqual([z["impacts"] for z in forced["runs"][0]["zones"]], [0, 0, 0])
        elbow = self.make_case("elbow", fx.default_bend(angle=90.0), [impact_row(35, 0, 5, 30)])
        with self.assertRaisesRegex(PostError, r"different angles \[90.0, 180.0\] deg"):
            impact_spectra([("a", a), ("elbow", elbow)], zones=[(20, 60)], quiet=True)

    def test_command_case_dir_and_errors(self):
        require_tools("erodem-impact-spectra")
        tool = os.path.join(os.environ["ERODEM_BIN"], "erodem-impact-spectra")
        case = self.path("case")
        os.makedirs(os.path.join(case, "geometry"))
        os.makedirs(os.path.join(case, "dem"))
        fx.write_bend_json(os.path.join(case, "geometry", "bend.json"), BEND)
        write_impacts(os.path.join(case, "dem", "impacts_0.csv"), [], 0.0, 0.0)   # fill: skipped
        write_impacts(os.path.join(case, "dem", "impacts_100.csv"),
                      [impact_row(35, 0, 8, 40), impact_row(105, 0, 6, 20)], 0.5, 0.75)
        out = self.path("out")
        r = subprocess.run([tool, "--run", "case run", case, "--out", out, "-q"],
                           capture_output=True, text=True, timeout=120)
        self.assertEqual(r.returncode, 0, r.stderr)
        _, s = read_csv_table(os.path.join(out, "impact_spectra_summary.csv"))
        np.testing.assert_allclose(s["impacts_per_s"], [4.0, 4.0, 0.0])   # 1 impact / 0.25 s
        np.testing.assert_allclose(s["mean_speed_m_s"][:2], [8.0, 6.0])
        bad = os.path.join(case, "dem", "impacts_200.csv")
        write_impacts(bad, [impact_row(35, 0, 8, 40)], 0.75, 1.0, header=COLUMNS[:5])
        r = subprocess.run([tool, "--run", "case run", case, "--out", out, "-q"],
                           capture_output=True, text=True, timeout=120)
        self.assertEqual(r.returncode, 2)
        self.assertEqual(len(r.stderr.strip().splitlines()), 1, r.stderr)
        self.assertRegex(r.stderr, r"^erodem-impact-spectra: error: .*impacts_200\.csv:.*lacks "
                                   r"column\(s\) z_m, speed_m_s")
        r = subprocess.run([tool, "--run", "x", self.path("none.csv"), "--bend", self.bj],
                           capture_output=True, text=True, timeout=120)
        self.assertEqual(r.returncode, 2)
        self.assertIn("none.csv: cannot read impact file", r.stderr)


if __name__ == "__main__":
    unittest.main()
