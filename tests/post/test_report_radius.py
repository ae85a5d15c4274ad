"""The bend-radius comparison and the wall-life section of erodem-report on synthetic studies.

s/D conversion: along the extrados line (the circle of radius R + D/2 about the bend centre, the
fixture bend's geometry) the distance from the bend inlet is s = theta (R + D/2); hand values
s/D = 2 pi = 6.2832 for 180 deg at R/D 1.5 and 3.75 pi / 2 = 5.8905 for 90 deg at R/D 3.25, and
a point built on the extrados at a known theta gives the same through the bend locator.

Synthetic radius study (report_fixtures' case layout): three geometries R/D = 1.5, 2.5, 3.25
whose whole bend wall wears at a plateau rate H(R/D) where the extrados distance s/D lies within
0.5 D of S0 = 2 D, and at the background elsewhere (legs too). So every geometry's wear sits at
the same s/D but at a different bend angle (theta = S0 / (R/D + 1/2) rad: 57.3, 38.2, 30.6
deg); the 10 mm patch inside the 41 mm plateau has exactly the plateau rate, so the hot-spot rate
is H and the life 0.5 x 3 mm / H (hand values); sub-windows wobble by +-3 %, so the hot spot's
relative s.e. is sd(0.97, 1.03, 0.97, 1.03) / 2 (computed here). Heights falling with R/D must
give finding R (bend radius; the paper's finding 4 is the shape one) "supported", rising heights
"not supported"; a run whose sub-windows scatter by +-80 % must have its life refused with the
reason.
"""

import json
import math
import os
import tempfile
import unittest

import numpy as np

import fixtures as fx
import report_fixtures as rf
from erodem.post.report import make_report
from erodem.post.report_radius import extrados_s_over_d, theta_of_s
from erodem_gas.bend import BendGeometry

D = 0.041
NOMINAL = 0.000208
S0, HALF = 2.0, 0.5          # plateau centre and half width along the extrados, D
RODS = (1.5, 2.5, 3.25)
THICKNESS, LOSS = 3e-3, 0.5


def bend_of(rod):
    return fx.default_bend(R=rod * D, D=D, L_in=0.123, L_out=0.123)


def write_radius_case(case_dir, rod, height, scale, wobble=0.03):
    """A case at R/D rod: plateau `height` (m/s at the paper's feed), files fed `scale` x less."""
    rf.write_case(case_dir, [(90.0, 1e-9, 5.0)], scale=scale)   # logs, dem.json, log.dem
    bend = bend_of(rod)
    fx.write_bend_json(os.path.join(case_dir, "geometry", "bend.json"), bend)
    m = fx.wall_mesh(bend, n_theta=60, n_phi=24, n_leg=3)
    c, n, a = fx.triangle_props(m["vertices"])
    on = (m["part"] == "bend") & (np.abs(extrados_s_over_d(m["coord"], rod) - S0) <= HALF)
    f = [1 - wobble, 1 + wobble, 1 - wobble, 1 + wobble]
    W = np.zeros(len(a))
    for k in range(rf.N_SUB):
        rate = np.where(on, height, rf.BG) * f[k]
        W = W + rate / scale * a * rf.DT
        fx.write_wear_csv(os.path.join(case_dir, "dem", f"wear_{1000 * (k + 1)}.csv"), c, n, a,
                          W, t0=rf.T0, t1=rf.T0 + (k + 1) * rf.DT, rho=rf.RHO)
    with open(os.path.join(case_dir, "case.toml"), "w") as fh:
        fh.write(f"[wall]\nthickness = {THICKNESS}\nallowed_loss = {LOSS}\n")
    return f


def build(root, heights, wobbles=(0.03, 0.03, 0.03)):
    runs = []
    for rod, h, w in zip(RODS, heights, wobbles):
        name = f"rd{rod:g}_d150_u30.48"
        write_radius_case(os.path.join(root, "runs", name), rod, h, 2.0, w)
        runs.append({"name": name, "d": 150e-6, "u": 30.48, "mass_flow": NOMINAL / 2.0,
                     "rod": rod})
    rf.write_gas(os.path.join(root, "gas", "u30"))
    manifest = rf.write_study(root, runs, [{"name": "radius", "title": "bend radius",
                                            "vary": "geometry.r_over_d",
                                            "runs": [r["name"] for r in runs]}])
    for r, spec in zip(manifest["runs"], runs):
        r["r_over_d"] = spec["rod"]
    with open(os.path.join(root, "study.json"), "w") as fh:
        json.dump(manifest, fh, indent=1)
    return [r["name"] for r in runs]


class SOverD(unittest.TestCase):
    def test_hand_values(self):
        self.assertAlmostEqual(float(extrados_s_over_d(180.0, 1.5)), 2 * math.pi, places=12)
        self.assertAlmostEqual(float(extrados_s_over_d(90.0, 3.25)), 3.75 * math.pi / 2,
                               places=12)
        ratio = extrados_s_over_d(180.0, 3.25) / extrados_s_over_d(180.0, 1.5)
        self.assertAlmostEqual(float(ratio), 1.875, places=12)   # 3.75 / 2
        self.assertAlmostEqual(float(theta_of_s(5.8905, 3.25)), 90.0, places=3)

    def test_agrees_with_the_bend_geometry(self):
        """A point on the extrados line (distance R + D/2 from the centre) at theta: the arc length
        theta x (R + D/2) over D is the conversion, and the locator returns that theta."""
        for rod in RODS:
            bend = BendGeometry.from_dict(bend_of(rod))
            R = rod * D
            for theta in (10.0, 57.3, 150.0):
                t = math.radians(theta)
                p = np.array([0.0, R, 0.0]) + (R + D / 2) * np.array([math.sin(t), -math.cos(t), 0])
                loc = bend.locate(p[None, :])
                self.assertAlmostEqual(float(loc.circumferential_angle_deg[0]), 0.0, places=9)
                self.assertAlmostEqual(float(loc.bend_angle_deg[0]), theta, places=9)
                arc_over_d = t * (R + D / 2) / D
                self.assertAlmostEqual(float(extrados_s_over_d(loc.bend_angle_deg[0], rod)),
                                       arc_over_d, places=9)


class RadiusStudy(unittest.TestCase):
    HEIGHTS = tuple(3e-9 * 1.5 / rod for rod in RODS)     # falling with R/D

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.root = cls.tmp.name
        cls.names = build(cls.root, cls.HEIGHTS)
        cls.path, cls.verdicts = make_report(cls.root)
        with open(cls.path, encoding="utf-8") as fh:
            cls.md = fh.read()
        cls.out = os.path.dirname(cls.path)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def f4(self):
        return next(v for v in self.verdicts if v.finding == "R")

    def test_finding_r_supported_with_its_numbers(self):
        v = self.f4()
        self.assertEqual(v.verdict, "supported")
        self.assertIn("**Finding R: supported.**", self.md)
        self.assertIn("strict", v.reasons[1])
        for rod, h in zip(RODS, self.HEIGHTS):
            self.assertIn(f"R/D {rod:g}: {h:.3g} ±", v.reasons[0])

    def test_peaks_line_up_in_s_over_d_not_in_angle(self):
        from erodem.post.post import read_csv_table
        _, t = read_csv_table(os.path.join(self.out, "radius_extrados_s_over_d.csv"))
        for name, rod, h in zip(self.names, RODS, self.HEIGHTS):
            rows = [i for i, (r, ax) in enumerate(zip(t["run"], t["axis"]))
                    if r == name and ax == "s_over_d"]
            mid, rate = t["mid"][rows], t["rate_m_s"][rows]
            # every bin wholly inside the plateau has the plateau rate; none outside it does
            inside = (mid - 0.125 >= S0 - HALF + 0.2) & (mid + 0.125 <= S0 + HALF - 0.2)
            self.assertTrue(np.all(np.abs(rate[inside] / h - 1) < 1e-6), name)
            outside = (np.abs(mid - S0) > HALF + 0.25) & np.isfinite(rate)   # NaN: no triangle
            self.assertTrue(np.all(rate[outside] < 0.01 * h), name)
            # the same s/D is a different angle: theta = S0 / (R/D + 1/2) rad
            rows_t = [i for i, (r, ax) in enumerate(zip(t["run"], t["axis"]))
                      if r == name and ax == "theta_deg"]
            th, rt = t["mid"][rows_t], t["rate_m_s"][rows_t]
            hot = rt > 0.5 * h                     # the plateau's bins (background: 0.3 % of h)
            centre = 0.5 * float(th[hot].min() + th[hot].max())
            self.assertLess(abs(centre - math.degrees(S0 / (rod + 0.5))), 3.0, name)

    def test_life_is_the_hand_value_at_the_hot_spot(self):
        sd = np.std([0.97, 1.03, 0.97, 1.03], ddof=1) / 2.0
        for name, rod, h in zip(self.names, RODS, self.HEIGHTS):
            life_h = LOSS * THICKNESS / h / 3600.0
            row = next(line for line in self.md.splitlines()
                       if line.startswith(f"| {name} | 3 mm x 0.5 |"))
            cells = [c.strip() for c in row.split("|")[1:-1]]
            self.assertEqual(cells[4], f"{h:.3g}")            # hot-spot rate, m/s
            self.assertEqual(cells[5], f"{sd:.2g}")           # its relative s.e.
            self.assertEqual(cells[6], f"{life_h:.3g}")       # life, h (relative)
            self.assertTrue(cells[2].startswith("bend, theta"))
            theta = float(cells[2].split("theta ")[1].split(" deg")[0])
            self.assertLessEqual(abs(float(extrados_s_over_d(theta, rod)) - S0), HALF, name)
        self.assertIn("relative (uncalibrated)", self.md)
        self.assertIn("constant wear rate (the wall's shape does not change", self.md)

    def test_side_by_side_table(self):
        for name, rod in zip(self.names, RODS):
            row = next(line for line in self.md.splitlines()
                       if line.startswith(f"| {rod:g} | {name} |"))
            cells = [c.strip() for c in row.split("|")[1:-1]]
            self.assertEqual(cells[2], f"{math.pi * (rod + 0.5):.2f}")   # extrados length, D
            s_at = float(cells[4].split(" ")[0])
            self.assertLessEqual(abs(s_at - S0), HALF)

    def test_figures_with_csv(self):
        for name in ("radius_extrados", "radius_extrados_s_over_d", "radius_total_wear",
                     "wall_life_maps_radius"):
            for ext in ("png", "csv"):
                self.assertTrue(os.path.isfile(os.path.join(self.out, f"{name}.{ext}")), name)
            self.assertIn(f"({name}.png)", self.md)


class RadiusFlips(unittest.TestCase):
    def test_rising_heights_are_not_supported_and_noisy_life_refused(self):
        with tempfile.TemporaryDirectory() as root:
            names = build(root, (1e-9, 2e-9, 3e-9), wobbles=(0.8, 0.03, 0.03))
            path, verdicts = make_report(root)
            v = next(x for x in verdicts if x.finding == "R")
            self.assertEqual(v.verdict, "not supported")
            with open(path, encoding="utf-8") as fh:
                md = fh.read()
            row = next(line for line in md.splitlines() if line.startswith(f"| {names[0]} | 3 mm"))
            rel = np.std([0.2, 1.8, 0.2, 1.8], ddof=1) / 2.0
            self.assertIn(f"none: hot-spot rate relative s.e. {rel:.3g} above 0.2", row)

    def test_missing_geometry_is_not_decided(self):
        with tempfile.TemporaryDirectory() as root:
            names = build(root, (3e-9, 2e-9, 1e-9))
            for f in os.listdir(os.path.join(root, "runs", names[1], "dem")):
                if f.startswith("wear_"):
                    os.remove(os.path.join(root, "runs", names[1], "dem", f))
            _, verdicts = make_report(root)
            v = next(x for x in verdicts if x.finding == "R")
            self.assertEqual(v.verdict, "not decided")
            self.assertIn(names[1], v.reasons[0])

    def test_runs_without_wear_in_the_bend_still_give_a_report(self):
        # a short run (the workflow's tiny study) has wear files but no worn patch: the report
        # says so in place of the life maps instead of failing
        saved = rf.BG
        rf.BG = 0.0
        try:
            with tempfile.TemporaryDirectory() as root:
                build(root, (0.0, 0.0, 0.0))
                path, _ = make_report(root)
                with open(path, encoding="utf-8") as fh:
                    md = fh.read()
        finally:
            rf.BG = saved
        self.assertIn("no run has a bend patch with a finite life", md)


if __name__ == "__main__":
    unittest.main()
