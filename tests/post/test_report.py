"""erodem-report on synthetic studies whose wear is known in closed form (report_fixtures.py).

Main study: a size sweep (60-250 um at 30.48 m/s) and a velocity sweep (15.24-45.72 m/s at
150 um) sharing the base run d150_u30.48, with Gaussian extrados zones at chosen angles and
heights (heights fall with size and rise with velocity as the paper says, docs/model.md findings 2
and 3; zone 1 > zone 2 > zone 3, finding 1). The base run is fed 2.5 times less (rate_scale
2.5) and its zone 1 drifts during the window (sub-window factors 0.8, 0.8, 1.2, 1.2), so the
first half of the window has 0.8 of the whole window's zone-1 rate: relative change 0.2.
Expected numbers are computed here from the fixture formulas, not taken from the code.
Further studies contradict one finding each and must flip its verdict.
"""

import json
import os
import re
import subprocess
import sys
import tempfile
import unittest

import numpy as np

import report_fixtures as rf
from erodem.post import PostError
from erodem.post.post import post_case, read_csv_table
from erodem.post.report import make_report, main

REPO = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"
MID = np.arange(60) * 3.0 + 1.5
NOMINAL = 0.000208
SIZES = (60, 100, 150, 200, 250)
SPEEDS = (15.24, 30.48, 45.72)
ZONE1_MU = {15.24: 43.5, 30.48: 34.5, 45.72: 31.5}   # bin centres; "clearly later" at 15.24
ZONES = ((20, 60), (80, 130), (150, 180))
DRIFT = [0.8, 0.8, 1.2, 1.2]


def zones_for(d_um, u):
    """(mu, h, sigma) per zone at the paper's mass flow: heights ~ (150/d) (u/30.48)^2, zone 3
    falling faster with size."""
    s = (150.0 / d_um) * (u / 30.48) ** 2
    return [(ZONE1_MU[u], 3e-9 * s, 6.0), (103.5, 2e-9 * s, 8.0),
            (172.5, 1e-9 * s * (150.0 / d_um) ** 0.5, 5.0)]


def bg_for(d_um, u):
    return rf.BG * (150.0 / d_um) * (u / 30.48) ** 2


def run_spec(d_um, u):
    name = f"d{d_um}_u{u:g}"
    base = d_um == 150 and u == 30.48
    return {"name": name, "d": d_um * 1e-6, "u": u,
            "mass_flow": NOMINAL / 2.5 if base else NOMINAL, "base": base}


def factors_for(spec, zones):
    f = rf.flat_factors(zones)
    if spec["base"]:
        f[0] = DRIFT
    return f


def build_main(root, with_post=True):
    specs = [run_spec(d, 30.48) for d in SIZES] + [run_spec(150, u) for u in (15.24, 45.72)]
    for s in specs:
        d_um, u = round(s["d"] * 1e6), s["u"]
        case = os.path.join(root, "runs", s["name"])
        rf.write_case(case, zones_for(d_um, u), factors_for(s, zones_for(d_um, u)),
                      scale=NOMINAL / s["mass_flow"], bg=bg_for(d_um, u),
                      elapsed=100.0 * (1 + d_um / 100.0))
        if with_post:
            post_case(case)
    rf.write_gas(os.path.join(root, "gas", "u30"))
    sweeps = [{"name": "size", "title": "particle size at 30.48 m/s", "vary": "diameter_m",
               "runs": [f"d{d}_u30.48" for d in SIZES]},
              {"name": "velocity", "title": "gas velocity at 150 um", "vary": "gas_velocity_m_s",
               "runs": [f"d150_u{u:g}" for u in SPEEDS]}]
    checks = [{"name": "feed", "title": "feed check", "runs": ["d150_u30.48", "d100_u30.48"]}]
    rf.write_study(root, specs, sweeps, checks)
    return {s["name"]: s for s in specs}


def expected_zone_peak(zones, bg, zone):
    lo, hi = zone
    m = (MID >= lo) & (MID <= hi)
    y = rf.extrados_rate(MID[m], zones, bg=bg)
    j = int(np.argmax(y))
    return MID[m][j], y[j]


def verdict_of(verdicts, k):
    return next(v for v in verdicts if v.finding == k)


class ZoneFinder(unittest.TestCase):
    """erodem.post.report_zones on binned curves with known peaks (no files)."""

    def curve(self, y, sem=None, W=None, area=None):
        from erodem.post.binning import Curve
        edges = np.arange(61) * 3.0
        area = np.ones(60) if area is None else area
        return Curve(edges=edges, area=area, count=np.ones(60), W=y * area if W is None else W,
                     impacts=np.zeros(60), rate=y, mass_rate=y * 2700, rate_sem=sem)

    def test_three_known_peaks(self):
        from erodem.post.report_zones import zone_stats
        y = 1e-11 + rf.extrados_rate(MID, [(37.5, 3e-10, 6), (109.5, 2e-10, 8),
                                           (172.5, 1e-10, 4)], bg=0.0)
        zs = zone_stats(self.curve(y, sem=0.1 * y), duration=1.0, scale=2.0)
        self.assertEqual([z.peak_deg for z in zs], [37.5, 109.5, 172.5])
        for z, h in zip(zs, (3e-10, 2e-10, 1e-10)):
            self.assertAlmostEqual(z.peak / (2 * (h + 1e-11)), 1.0, places=6)
            self.assertAlmostEqual(z.peak_sem / z.peak, 0.1, places=9)
            self.assertTrue(z.real_peak)

    def test_shoulder_is_not_a_real_peak(self):
        # one broad peak at 70 deg: zone 1 (20-60) holds only its rising flank, largest at the
        # zone's last bin 58.5 deg; zone 2's maximum is its first bin (the falling flank)
        from erodem.post.report_zones import zone_stats
        y = rf.extrados_rate(MID, [(70.5, 1e-9, 10)], bg=1e-12)
        zs = zone_stats(self.curve(y), duration=1.0)
        self.assertEqual(zs[0].peak_deg, 58.5)
        self.assertFalse(zs[0].real_peak)
        self.assertEqual(zs[1].peak_deg, 82.5)
        self.assertFalse(zs[1].real_peak)
        self.assertTrue(np.isnan(zs[0].peak_sem))

    def test_zone_mean_is_area_weighted(self):
        from erodem.post.report_zones import zone_stats
        y = np.zeros(60)
        y[[10, 11]] = [1.0, 4.0]              # bins [30, 33) and [33, 36), zone 1
        area = np.ones(60)
        area[11] = 3.0
        zs = zone_stats(self.curve(y, area=area), duration=2.0)
        # sum W / (sum area * T): W = rate * area * T -> (1*1 + 4*3) / (zone area)
        zone_area = np.sum(area[(MID >= 20) & (MID <= 60)])
        self.assertAlmostEqual(zs[0].mean, (1 + 12) / zone_area / 2.0 * 1.0, places=12)


class ThermoLog(unittest.TestCase):
    def test_inflight_column_over_two_runs_with_info_lines(self):
        from erodem.post.report_run import thermo_column
        with tempfile.TemporaryDirectory() as d:
            p = os.path.join(d, "log.dem")
            with open(p, "w") as f:
                f.write("Step Time v_inflight CPU\n0 0 0 0\nINFO: inserted 8\n10 1e-5 8 0.1\n"
                        "Loop time of 1 on 2 procs\n1 2 3 4\n"        # not a thermo row
                        "Step Time v_inflight CPU\n10 1e-5 8 0.1\n20 2e-5 16 0.2\n"
                        "WARNING: 1 2 3\n")
            self.assertEqual(thermo_column(p), [0.0, 8.0, 8.0, 16.0])
            self.assertEqual(thermo_column(os.path.join(d, "none.log")), [])


class MainStudy(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.root = cls.tmp.name
        cls.specs = build_main(cls.root)
        cls.md_path, cls.verdicts = make_report(cls.root)
        cls.out = os.path.join(cls.root, "report")
        with open(cls.md_path, encoding="utf-8") as f:
            cls.md = f.read()
        _, cls.runs = read_csv_table(os.path.join(cls.out, "runs.csv"))
        cls.runs_meta, _ = read_csv_table(os.path.join(cls.out, "runs.csv"))

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def row(self, run, zone):
        i = [k for k, (r, z) in enumerate(zip(self.runs["run"], self.runs["zone"]))
             if r == run and int(z) == zone]
        self.assertEqual(len(i), 1)
        return {k: v[i[0]] for k, v in self.runs.items()}

    def test_zone_peaks_at_the_known_angles_and_values(self):
        for name, s in self.specs.items():
            d_um, u = round(s["d"] * 1e6), s["u"]
            for k, zone in enumerate(ZONES, start=1):
                ang, val = expected_zone_peak(zones_for(d_um, u), bg_for(d_um, u), zone)
                r = self.row(name, k)
                self.assertAlmostEqual(r["peak_deg"], ang, places=9, msg=f"{name} zone {k}")
                # rates are at the paper's mass flow: the base run's files hold val / 2.5
                self.assertAlmostEqual(r["peak_rate_m_s"] / val, 1.0, places=6,
                                       msg=f"{name} zone {k}")
                self.assertEqual(r["real_peak"], 1.0)

    def test_rate_scale_applied_and_stated(self):
        base = self.row("d150_u30.48", 1)
        self.assertAlmostEqual(base["rate_scale"], 2.5, places=9)
        # total at the paper's mass flow = sum(rate * area) of the known rates (mean over 4
        # sub-windows), although the base run's files hold 1/2.5 of it
        s = self.specs["d150_u30.48"]
        zones = zones_for(150, 30.48)
        per_k, a = rf.rate_arrays(zones, factors_for(s, zones), bg_for(150, 30.48))
        sub_totals = per_k @ a
        self.assertAlmostEqual(base["total_wear_rate_m3_s"] / sub_totals.mean(), 1.0, places=6)
        self.assertAlmostEqual(base["total_wear_rate_sem_m3_s"] / rf.sem4(sub_totals), 1.0,
                               places=5)
        self.assertIn("rate_scale", self.runs_meta["scaling"])
        for f in ("fig07_size_extrados.csv", "fig09b_total_wear_vs_velocity.csv",
                  "fig06_wall_maps_size.csv", "runs.csv"):
            meta, _ = read_csv_table(os.path.join(self.out, f))
            self.assertIn("rate_scale", meta.get("scaling", ""), f)
        self.assertIn("paper's mass flow", self.md)

    def test_zone_peak_standard_error_is_batch_means(self):
        # base run, zone 1 peak bin: sub-window rates h f_k + bg f'_k (known factors)
        zones = zones_for(150, 30.48)
        bg = bg_for(150, 30.48)
        ang, _ = expected_zone_peak(zones, bg, ZONES[0])
        f = factors_for(self.specs["d150_u30.48"], zones)
        subs = [rf.extrados_rate(np.array([ang]), zones, k, f, bg)[0] for k in range(4)]
        self.assertAlmostEqual(self.row("d150_u30.48", 1)["peak_rate_sem_m_s"] / rf.sem4(subs),
                               1.0, places=6)

    def test_convergence_equals_the_known_drift(self):
        _, c = read_csv_table(os.path.join(self.out, "convergence.csv"))
        sel = [i for i, r in enumerate(c["run"]) if r == "d150_u30.48"]
        self.assertEqual(len(sel), 3)
        zones = zones_for(150, 30.48)
        bg = bg_for(150, 30.48)
        for i in sel:
            z = int(c["zone"][i])
            self.assertAlmostEqual(c["half_window_s"][i], 2 * rf.DT, places=9)
            self.assertAlmostEqual(c["full_window_s"][i], 4 * rf.DT, places=9)
            ang, val = expected_zone_peak(zones, bg, ZONES[z - 1])
            if z == 1:
                # half = first two sub-windows: 0.8 h + bg (bg factors 0.97, 1.03 average 1)
                h = zones[0][1] * rf.gauss(ang, zones[0][0], zones[0][2])
                half = 0.8 * h + bg + (val - h - bg)
                self.assertAlmostEqual(c["peak_rel_change"][i], (val - half) / val, places=6)
                self.assertGreater(c["peak_rel_change"][i], 0.15)
            else:
                self.assertAlmostEqual(c["peak_rel_change"][i], 0.0, places=6)
                self.assertAlmostEqual(c["zone_mean_rel_change"][i], 0.0, places=6)
        # a run without drift: nothing moves
        other = [i for i, r in enumerate(c["run"]) if r == "d60_u30.48"]
        self.assertTrue(np.allclose(c["peak_rel_change"][other], 0.0, atol=1e-9))
        per_k, a = rf.rate_arrays(zones, factors_for(self.specs["d150_u30.48"], zones), bg)
        t = per_k @ a
        self.assertAlmostEqual(c["total_rel_change"][sel[0]],
                               (t.mean() - t[:2].mean()) / t.mean(), places=6)
        self.assertIn("(zone 1 peak value, run d150_u30.48)", self.md)

    def test_findings_supported(self):
        for k in (1, 2, 3):
            self.assertEqual(verdict_of(self.verdicts, k).verdict, "supported", k)
            self.assertIn(f"**Finding {k}: supported.**", self.md)
        self.assertEqual(set(verdict_of(self.verdicts, 1).per_run.values()), {"supported"})
        with open(os.path.join(self.out, "findings.json")) as f:
            self.assertEqual([v["verdict"] for v in json.load(f)], ["supported"] * 3)

    def test_markdown_links_exist_and_every_png_has_its_csv(self):
        links = re.findall(r"\]\(([^)]+)\)", self.md)
        self.assertTrue(links)
        for link in links:
            self.assertTrue(os.path.isfile(os.path.join(self.out, link)), link)
        pngs = [f for f in os.listdir(self.out) if f.endswith(".png")]
        for name in ("fig06_wall_maps_size", "fig06_wall_maps_velocity", "fig07_size_extrados",
                     "fig09a_velocity_extrados", "fig09b_total_wear_vs_velocity",
                     "fig09c_total_wear_vs_size", "run_time", "check_feed"):
            self.assertIn(f"{name}.png", pngs)
        for p in pngs:
            with open(os.path.join(self.out, p), "rb") as fh:
                self.assertEqual(fh.read(8), PNG_MAGIC, p)
            self.assertTrue(os.path.isfile(os.path.join(self.out, p[:-4] + ".csv")), p)
            self.assertIn(f"]({p})", self.md)

    def test_check_compares_the_scaled_runs(self):
        # feed check: d100 against d150 (fed 2.5 x less, scaled back): the zone-1 peaks are
        # 4.5e-9 vs 3e-9 (+ background) at the paper's feed, far apart -> "differs"
        line = [ln for ln in self.md.splitlines() if ln.startswith("- feed (feed check)")]
        self.assertEqual(len(line), 1)
        self.assertIn("d100_u30.48 vs d150_u30.48: zone-1 peak", line[0])
        self.assertIn("differs by more than 2 s.e.", line[0])
        zones = zones_for(100, 30.48)
        _, v100 = expected_zone_peak(zones, bg_for(100, 30.48), ZONES[0])
        _, v150 = expected_zone_peak(zones_for(150, 30.48), bg_for(150, 30.48), ZONES[0])
        self.assertIn(f"({100 * (v100 / v150 - 1):+.1f} %;", line[0])

    def test_unrecorded_figures_are_said(self):
        # the fixture runs have no impact files and no particle dumps
        self.assertIn("fig10_impact_spectra_size", self.md)
        self.assertIn("fig08_tracks", self.md)
        self.assertGreaterEqual(self.md.count("not recorded"), 3)

    def test_extrados_figure_csv_holds_scaled_curves(self):
        _, c = read_csv_table(os.path.join(self.out, "fig07_size_extrados.csv"))
        zones = zones_for(150, 30.48)
        expect = rf.extrados_rate(MID, zones, bg=bg_for(150, 30.48))
        self.assertTrue(np.allclose(c["d150_u30.48_rate_m_s"], expect, rtol=1e-6))

    def test_run_time(self):
        _, t = read_csv_table(os.path.join(self.out, "run_time.csv"))
        i = t["run"].index("d150_u30.48")
        # elapsed 250 s, 2 ranks, 1000 steps of 1e-6 s, thermo inflight 0,100,200,300 -> 150
        self.assertAlmostEqual(t["core_s_per_simulated_s"][i], 250 * 2 / 1e-3, places=6)
        self.assertAlmostEqual(t["mean_in_flight"][i], 150.0)
        self.assertAlmostEqual(t["core_s_per_particle_step"][i], 250 * 2 / (1000 * 150),
                               places=12)
        self.assertIn("| u30 | 5 | 900 | 6 |", self.md)
        # paper run: 1/300 core-s per particle-step x 11 s / 1e-6 s x 300 in flight (largest
        # thermo value) x rate_scale 2.5, in core-hours
        self.assertAlmostEqual(t["peak_in_flight"][i], 300.0)
        self.assertAlmostEqual(t["paper_run_core_h_estimate"][i] / (11e6 * 2.5 / 3600), 1.0,
                               places=9)
        # gas 911 s; dem 160 + 200 + 250 + 300 + 350 + 250 + 250 = 1760 s; post 7 x 1.5 s
        self.assertIn("gas stages 911 s (34 %)", self.md)
        self.assertIn("dem 1760 s (66 %) for 7 run(s); post 10 s (0 %)", self.md)

    def test_report_header(self):
        self.assertIn("# erodem study report: synthetic", self.md)
        self.assertIn("fill_time = 0.15", self.md)
        self.assertIn(f"{os.cpu_count()} cores", self.md)
        self.assertIn(os.uname().release, self.md)


class Flips(unittest.TestCase):
    """Studies whose data contradict a finding: its verdict must change."""

    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.root = self.tmp.name

    def tearDown(self):
        self.tmp.cleanup()

    def study(self, runs, sweeps, checks=()):
        specs = []
        for name, d_um, u, zones, bg in runs:
            rf.write_case(os.path.join(self.root, "runs", name), zones, bg=bg)
            specs.append({"name": name, "d": d_um * 1e-6, "u": u, "mass_flow": NOMINAL})
        rf.write_study(self.root, specs, sweeps, checks)
        return make_report(self.root, os.path.join(self.root, "out"))

    def test_wear_increasing_with_size_is_not_f2(self):
        runs = [(f"d{d}", d, 30.48, [(34.5, 3e-9 * d / 150, 6), (103.5, 2e-9 * d / 150, 8),
                                      (172.5, 1e-9 * d / 150, 5)], rf.BG * d / 150)
                for d in (60, 150, 250)]
        md, v = self.study(runs, [{"name": "size", "vary": "diameter_m",
                                   "runs": ["d60", "d150", "d250"]}])
        self.assertEqual(verdict_of(v, 2).verdict, "not supported")
        self.assertEqual(verdict_of(v, 1).verdict, "supported")
        self.assertTrue(verdict_of(v, 3).verdict.startswith("not decided"))
        self.assertIn("missing runs: no sweep varying gas_velocity_m_s",
                      verdict_of(v, 3).reasons[0])

    def test_zone_order_reversed_is_not_f1_and_ties_are_partly(self):
        reversed_ = [(34.5, 1e-9, 6), (103.5, 3e-9, 8), (172.5, 0.5e-9, 5)]
        tie = [(34.5, 3e-9, 6), (103.5, 1e-9, 8), (172.5, 1e-9, 5)]
        md, v = self.study([("rev", 150, 30.48, reversed_, rf.BG),
                            ("tie", 150, 30.48, tie, rf.BG)], [])
        f1 = verdict_of(v, 1)
        self.assertEqual(f1.per_run, {"rev": "not supported", "tie": "partly supported"})
        self.assertEqual(f1.verdict, "not supported")   # base run = the first run

    def test_missing_zone_peak(self):
        # no zone 3 at all: its zone maximum is the background, no real peak -> partly
        zones = [(34.5, 3e-9, 6), (103.5, 2e-9, 8)]
        md, v = self.study([("two", 150, 30.48, zones, rf.BG)], [])
        self.assertEqual(verdict_of(v, 1).per_run["two"], "partly supported")
        self.assertIn("zone 3 peak", verdict_of(v, 1).reasons[0])
        self.assertIn("no peak found", verdict_of(v, 1).reasons[0])

    def test_velocity_angle_rule(self):
        # zone-1 peak at the same angle for every velocity: angle rule fails; totals rise
        runs = [(f"u{u:g}", 150, u, [(34.5, 3e-9 * u / 30, 6), (103.5, 2e-9 * u / 30, 8),
                                     (172.5, 1e-9 * u / 30, 5)], rf.BG * u / 30)
                for u in SPEEDS]
        md, v = self.study(runs, [{"name": "velocity", "vary": "gas_velocity_m_s",
                                   "runs": [r[0] for r in runs]}])
        f3 = verdict_of(v, 3)
        self.assertEqual(f3.verdict, "partly supported")
        self.assertIn("lowest velocity later than every other by >= 1 bin: no", f3.reasons[-1])

    def test_bad_optional_data_is_a_note_not_a_failure(self):
        z = [(34.5, 3e-9, 6), (103.5, 2e-9, 8), (172.5, 1e-9, 5)]
        md_path, v = self.study([("a", 150, 30.48, z, rf.BG)],
                                [{"name": "velocity", "vary": "gas_velocity_m_s", "runs": ["a"]}])
        with open(os.path.join(self.root, "runs", "a", "dem", "impacts_1.csv"), "w") as f:
            f.write("# window_start_s = 0.1\n# window_end_s = 0.2\nnot,an,impact,header\n1,2,3,4\n")
        md_path, v = make_report(self.root, os.path.join(self.root, "out"))
        with open(md_path) as f:
            md = f.read()
        self.assertRegex(md, r"fig10_impact_spectra_velocity: .*\n\nnot drawn: .*impacts_1.csv")
        self.assertEqual(verdict_of(v, 1).verdict, "supported")

    def test_single_wear_file_is_at_most_partly(self):
        # only the last cumulative dump: no sub-windows, no standard errors, no half window
        runs = [(f"d{d}", d, 30.48, [(34.5, 3e-9 * 150 / d, 6), (103.5, 2e-9 * 150 / d, 8),
                                      (172.5, 1e-9 * 150 / d, 5)], rf.BG * 150 / d)
                for d in (100, 200)]
        for name, d, u, zones, bg in runs:
            rf.write_case(os.path.join(self.root, "runs", name), zones, bg=bg)
            for k in (1, 2, 3):
                os.remove(os.path.join(self.root, "runs", name, "dem", f"wear_{1000 * k}.csv"))
        rf.write_study(self.root, [{"name": r[0], "d": r[1] * 1e-6, "u": r[2],
                                    "mass_flow": NOMINAL} for r in runs],
                       [{"name": "size", "vary": "diameter_m", "runs": ["d100", "d200"]}])
        md_path, v = make_report(self.root)
        self.assertEqual(verdict_of(v, 2).verdict, "partly supported")
        self.assertIn("-> no s.e.", verdict_of(v, 2).reasons[1])
        self.assertEqual(verdict_of(v, 1).per_run, {"d100": "partly supported",
                                                    "d200": "partly supported"})
        with open(md_path) as f:
            self.assertIn("| d100 | one wear dump: not measurable |", f.read())

    def test_two_sweeps_of_one_kind_get_their_own_figures(self):
        z = [(34.5, 3e-9, 6), (103.5, 2e-9, 8), (172.5, 1e-9, 5)]
        runs = [(f"d{d}_u{u:g}", d, u, z, rf.BG) for d in (100, 200) for u in (15.24, 30.48)]
        md_path, v = self.study(runs, [
            {"name": f"size_u{u:g}", "vary": "diameter_m", "runs": [f"d100_u{u:g}", f"d200_u{u:g}"]}
            for u in (15.24, 30.48)])
        out = os.path.dirname(md_path)
        for u in (15.24, 30.48):
            for f in (f"fig07_size_extrados_size_u{u:g}", f"fig09c_total_wear_vs_size_size_u{u:g}"):
                self.assertTrue(os.path.isfile(os.path.join(out, f + ".png")), f)
        self.assertFalse(os.path.exists(os.path.join(out, "fig07_size_extrados.png")))

    def test_zone1_angle_needs_to_beat_its_standard_error(self):
        # at 15.24 m/s zone 1 alternates between 22.5 deg (sub-windows 0, 2) and 40.5 deg
        # (1, 3); the whole window peaks at 40.5 deg, 6 deg (2 bins) after 34.5 deg at 30.48
        # m/s, but the sub-window angles 22.5, 40.5, 22.5, 40.5 have s.e. = std / sqrt(4) =
        # sqrt(4 x 9^2 / 3) / 2 = 5.196 deg, and 6 < 2 x 5.196: not "later" beyond the noise.
        specs = []
        for u in SPEEDS:
            k = (u / 30.48) ** 2
            if u == 15.24:
                zones = [(22.5, 3e-9 * k, 3), (40.5, 3e-9 * k, 3), (103.5, 2e-9 * k, 8),
                         (172.5, 1e-9 * k, 5)]
                f = rf.flat_factors(zones)
                f[0], f[1] = [1.6, 0.2, 1.6, 0.2], [0.2, 2.0, 0.2, 2.0]
            else:
                zones = [(ZONE1_MU[u], 3e-9 * k, 6), (103.5, 2e-9 * k, 8), (172.5, 1e-9 * k, 5)]
                f = None
            rf.write_case(os.path.join(self.root, "runs", f"u{u:g}"), zones, f, bg=rf.BG * k)
            specs.append({"name": f"u{u:g}", "d": 1.5e-4, "u": u, "mass_flow": NOMINAL})
        rf.write_study(self.root, specs, [{"name": "velocity", "vary": "gas_velocity_m_s",
                                           "runs": [s["name"] for s in specs]}])
        _, v = make_report(self.root)
        f3 = verdict_of(v, 3)
        sem = float(np.std([22.5, 40.5, 22.5, 40.5], ddof=1) / 2)
        self.assertIn(f"15.24 m/s: 40.5 ± {sem:.2g} deg", f3.reasons[2])
        self.assertIn("lowest velocity later than every other by >= 1 bin: no", f3.reasons[3])
        self.assertEqual(f3.verdict, "partly supported")   # the totals still rise

    def test_missing_runs_not_decided(self):
        z = [(34.5, 3e-9, 6), (103.5, 2e-9, 8), (172.5, 1e-9, 5)]
        os.makedirs(os.path.join(self.root, "runs", "empty"))
        rf.write_case(os.path.join(self.root, "runs", "a"), z)
        specs = [{"name": "a", "d": 1.5e-4, "u": 30.48, "mass_flow": NOMINAL},
                 {"name": "empty", "d": 2.5e-4, "u": 30.48, "mass_flow": NOMINAL}]
        rf.write_study(self.root, specs, [
            {"name": "size", "vary": "diameter_m", "runs": ["a", "empty"]},
            {"name": "velocity", "vary": "gas_velocity_m_s", "runs": ["a", "u99"]}])
        md_path, v = make_report(self.root)
        self.assertEqual(verdict_of(v, 2).verdict, "not decided")
        self.assertEqual(verdict_of(v, 2).reasons, ["missing runs: empty"])
        self.assertEqual(verdict_of(v, 3).reasons, ["missing runs: u99"])
        with open(md_path) as f:
            md = f.read()
        self.assertIn("**Finding 2: not decided.**", md)
        self.assertIn("missing runs: empty", md)


class BadInput(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.root = self.tmp.name

    def tearDown(self):
        self.tmp.cleanup()

    def run_cli(self):
        tool = os.path.join(os.environ.get("ERODEM_BIN", ""), "erodem-report")
        cmd = [tool] if os.path.isfile(tool) else [sys.executable, "-m", "erodem.post.report"]
        return subprocess.run(cmd + [self.root, "-q"], capture_output=True, text=True)

    def assert_error(self, *words):
        p = self.run_cli()
        self.assertEqual(p.returncode, 2, p.stderr)
        lines = p.stderr.strip().splitlines()
        self.assertEqual(len(lines), 1, p.stderr)
        self.assertTrue(lines[0].startswith("erodem-report: error: "), lines[0])
        for w in words:
            self.assertIn(w, lines[0])

    def test_missing_manifest(self):
        self.assert_error("study.json", "no study manifest")

    def test_wrong_schema(self):
        with open(os.path.join(self.root, "study.json"), "w") as f:
            json.dump({"schema": "erodem-study/0", "runs": []}, f)
        self.assert_error("study.json", "schema", "erodem-study/0", "erodem.study")

    def test_newer_schema_version(self):
        rf.write_study(self.root, [], [], extra={"schema_version": 2})
        self.assert_error("study.json", "erodem.study version 2 is newer", "up to 1")

    def test_manifests_from_before_the_schema_version_are_version_1(self):
        # the committed results' study.json: "schema": "erodem-study/1", no schema_version
        from erodem.post.study_json import read_manifest
        for schema in ("erodem-study/1", "erodem.study"):
            rf.write_study(self.root, [], [], extra={"schema": schema})
            d = read_manifest(os.path.join(self.root, "study.json"))
            self.assertEqual(d["name"], "synthetic")
        for committed in ("ubend/results/spheres-quick", "elbow90/results/validation-quick"):
            path = os.path.join(REPO, "cases", committed, "study.json")
            self.assertGreater(len(read_manifest(path)["runs"]), 0, path)

    def test_missing_run_dir(self):
        rf.write_study(self.root, [{"name": "gone", "d": 1.5e-4, "u": 30.48,
                                    "mass_flow": NOMINAL}], [])
        self.assert_error("run 'gone'", "runs/gone", "does not exist")

    def test_inconsistent_rate_scale(self):
        os.makedirs(os.path.join(self.root, "runs", "a"))
        rf.write_study(self.root, [{"name": "a", "d": 1.5e-4, "u": 30.48, "mass_flow": NOMINAL}],
                       [])
        with open(os.path.join(self.root, "study.json")) as f:
            d = json.load(f)
        d["runs"][0]["rate_scale"] = 3.0
        with open(os.path.join(self.root, "study.json"), "w") as f:
            json.dump(d, f)
        with self.assertRaises(PostError) as e:
            make_report(self.root)
        self.assertIn("rate_scale = 3", str(e.exception))

    def test_main_returns_2(self):
        self.assertEqual(main([os.path.join(self.root, "nope"), "-q"]), 2)


if __name__ == "__main__":
    unittest.main()


class Recorded(unittest.TestCase):
    """A velocity sweep whose base run has impact files and particle dumps (Figs. 8, 10, 11)."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        root = cls.tmp.name
        z = [(34.5, 3e-9, 6), (103.5, 2e-9, 8), (172.5, 1e-9, 5)]
        specs = []
        for u in (15.24, 30.48):
            name = f"u{u:g}"
            case = os.path.join(root, "runs", name)
            rf.write_case(case, z)
            specs.append({"name": name, "d": 1.5e-4, "u": u, "mass_flow": NOMINAL})
        dem = os.path.join(root, "runs", "u30.48", "dem")
        # zone 1: 3 impacts, zone 2: 2, zone 3: 1, one between zones 1 and 2 (70 deg)
        rf.write_impacts(os.path.join(dem, "impacts_1000.csv"), [30, 40, 50, 70, 100, 110, 170])
        rf.write_particle_dump(os.path.join(dem, "particles_0.txt"), [
            (0, [(1, 10.5, 5.0), (2, 40.5, 4.0), (3, 100.5, 3.0)]),
            (100, [(1, 10.5, 7.0), (2, 40.5, 4.0), (3, 100.5, 3.0)])])
        # vary given as the erodem-case key, as erodem.case.study writes it
        rf.write_study(root, specs, [{"name": "velocity", "vary": "gas.velocity",
                                      "runs": ["u15.24", "u30.48"]}],
                       extra={"base_run": "u30.48"})
        cls.md_path, _ = make_report(root)
        cls.out = os.path.dirname(cls.md_path)
        with open(cls.md_path) as f:
            cls.md = f.read()

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_sector_speed_from_the_dumps(self):
        _, c = read_csv_table(os.path.join(self.out, "fig11_sector_speed.csv"))
        mean = c["u30.48_mean_speed_m_s"]
        self.assertAlmostEqual(mean[3], 6.0)      # [9, 12) deg: speeds 5 and 7
        self.assertAlmostEqual(mean[13], 4.0)     # [39, 42)
        self.assertAlmostEqual(mean[33], 3.0)     # [99, 102)
        self.assertEqual(int(np.nansum(c["u30.48_samples"])), 6)
        self.assertNotIn("u15.24_mean_speed_m_s", c)

    def test_impact_spectra_per_zone(self):
        _, s = read_csv_table(os.path.join(self.out, "fig10_impact_spectra_velocity_summary.csv"))
        self.assertEqual(list(s["impacts"]), [3.0, 2.0, 1.0])
        self.assertIn("not recorded for u15.24", self.md)

    def test_tracks_figure(self):
        self.assertTrue(os.path.isfile(os.path.join(self.out, "fig08_tracks.png")))
        self.assertIn("](fig08_tracks.png)", self.md)
        for p in [f for f in os.listdir(self.out) if f.endswith(".png")]:
            self.assertTrue(os.path.isfile(os.path.join(self.out, p[:-4] + ".csv")), p)
