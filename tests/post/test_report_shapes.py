"""The shape section of erodem-report (Figs. 13-15, finding 4) on synthetic shape studies.

Synthetic study (report_fixtures' case layout): the Hoelzer-Sommerfeld sphere wears with the
three Gaussian zones Z0 plus the background BG; the oblate wears f x that everywhere and the
prolate f^2 x (zones and background), so every total, zone mean and extrados bin of the oblate is
exactly f x the sphere's (hand values). All runs' sub-windows wobble by the same +-3 %, so every
relative standard error is s = sd(0.97, 1.03, 0.97, 1.03) / 2 and a ratio f of two runs is
significant (2 combined s.e.) when f - 1 > 2 s sqrt(f^2 + 1): the margin f* (about 1.05) is
solved here. f = 1.1 (beyond the margin) must give finding 4 "supported", f = 1.02 (inside it:
no successive nor first-to-last difference significant) "not supported", and f = 0.9 (the order
reversed) "not supported". A Di Felice sphere (the drag check) with 5 x the wear is drawn beside
the shapes in Fig. 13 but never changes finding 4.

Fig. 15 from particle dumps with particles at known bend angles and speeds: per sector the
largest and smallest speed, over the bend their difference (hand values). The largest overlap /
c comes from the fix wall/gran lines of dem/log.dem (the largest of two runs' lines).
"""

import json
import math
import os
import tempfile
import unittest

import numpy as np

import report_fixtures as rf
from erodem.post.compare import column_prefix
from erodem.post.post import read_csv_table
from erodem.post.report import make_report

NOMINAL = 0.000208
Z0 = [(35.0, 3e-9, 6.0), (105.0, 2e-9, 8.0), (172.0, 1e-9, 5.0)]
S_REL = float(np.std([0.97, 1.03, 0.97, 1.03], ddof=1) / 2.0)
HS = "particles.drag=holzer_sommerfeld"
RUNS = {  # name: (shape, sets, wear factor exponent k: rate = f^k x the sphere's)
    "d150_u30.48_holzer_sommerfeld": ("sphere", [HS], 0),
    "d150_u30.48_oblate_holzer_sommerfeld": ("oblate", ["particles.aspect_ratio=0.7071",
                                                        "particles.shape=oblate", HS], 1),
    "d150_u30.48_prolate_holzer_sommerfeld": ("prolate", ["particles.aspect_ratio=2.0",
                                                          "particles.shape=prolate", HS], 2),
}
DIFELICE = "d150_u30.48"
# particle dumps: (theta deg, speed m/s) per run, two snapshots
SPEEDS = {"sphere": [[(10.0, 30.0), (50.0, 12.0)], [(10.5, 28.0), (100.0, 20.0)]],
          "oblate": [[(10.0, 29.0), (50.0, 14.0)], [(100.0, 21.0)]],
          "prolate": [[(10.0, 31.0), (130.0, 9.0)], [(101.0, 18.0)]]}
OVERLAP_LINES = {
    "oblate": ["fix wall/gran walls (erodem): largest superquadric wall overlap of the run: "
               "0.12 of the smallest half-axis (particle 7)",
               "fix wall/gran walls (erodem): largest superquadric wall overlap of the run: "
               "0.31 of the smallest half-axis (particle 9)"],
    "prolate": ["fix wall/gran walls (erodem): no superquadric wall contact in this run"]}


def scaled(zones, g):
    return [(mu, h * g, s) for mu, h, s in zones]


def build(root, f, shapes=True, difelice_factor=5.0):
    runs, specs = [], {}
    for name, (shape, sets, k) in RUNS.items():
        g = f ** k
        specs[name] = (scaled(Z0, g), rf.BG * g, sets, shape)
    specs[DIFELICE] = (scaled(Z0, difelice_factor), rf.BG * difelice_factor, [], "sphere")
    for name, (zones, bg, sets, shape) in specs.items():
        case = os.path.join(root, "runs", name)
        rf.write_case(case, zones, scale=2.0, bg=bg)
        with open(os.path.join(case, "dem", "log.dem"), "a") as fh:
            fh.write("".join(line + "\n" for line in OVERLAP_LINES.get(shape, [])))
        if name != DIFELICE:
            snaps = [(100 * (i + 1), [(j + 1, th, v) for j, (th, v) in enumerate(snap)])
                     for i, snap in enumerate(SPEEDS[shape])]
            rf.write_particle_dump(os.path.join(case, "dem", "particles_100.txt"), snaps)
        runs.append({"name": name, "d": 150e-6, "u": 30.48, "mass_flow": NOMINAL / 2.0})
    rf.write_gas(os.path.join(root, "gas", "u30"))
    checks = [{"name": "drag", "title": "sphere: Hoelzer-Sommerfeld vs Di Felice drag",
               "runs": [list(RUNS)[0], DIFELICE]}]
    if shapes:
        checks.insert(0, {"name": "shapes", "title": "sphere, oblate, prolate at one mass",
                          "runs": list(RUNS)})
    manifest = rf.write_study(root, runs, [], checks)
    for r in manifest["runs"]:
        r["sets"] = specs[r["name"]][2]
    with open(os.path.join(root, "study.json"), "w") as fh:
        json.dump(manifest, fh, indent=1)
    return specs


def margin():
    """f* solving f - 1 = 2 s sqrt(f^2 + 1) (bisection): the smallest significant ratio."""
    lo, hi = 1.0, 2.0
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if mid - 1 < 2 * S_REL * math.sqrt(mid * mid + 1) else (lo, mid)
    return lo


def f4(verdicts):
    return next(v for v in verdicts if v.finding == 4)


class ShapeStudy(unittest.TestCase):
    F = 1.1

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.root = cls.tmp.name
        cls.specs = build(cls.root, cls.F)
        cls.path, cls.verdicts = make_report(cls.root)
        with open(cls.path, encoding="utf-8") as fh:
            cls.md = fh.read()
        cls.out = os.path.dirname(cls.path)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_margin_brackets_the_cases(self):
        m = margin()
        self.assertLess(m, 1.1)        # f = 1.1: every successive ratio beyond the margin
        self.assertLess(1.02 ** 2, m)  # f = 1.02: not even first to last

    def test_finding4_supported_with_the_numbers(self):
        v = f4(self.verdicts)
        self.assertEqual(v.verdict, "supported")
        self.assertIn("**Finding 4: supported.**", self.md)
        self.assertIn("-> strict", v.reasons[1])
        self.assertTrue(v.reasons[2].endswith("-> all"), v.reasons[2])
        self.assertIn("2 combined s.e.", self.md)   # the rule is stated in the report text
        # order in findings.json: the paper's 1, 2, 3, 4
        with open(os.path.join(self.out, "findings.json")) as fh:
            self.assertEqual([x["finding"] for x in json.load(fh)], [1, 2, 3, 4])

    def test_fig13_curves_are_the_hand_values(self):
        _, t = read_csv_table(os.path.join(self.out, "fig13_shapes_extrados.csv"))
        mid = t["theta_mid_deg"]
        for name, (zones, bg, _, _) in self.specs.items():
            want = rf.extrados_rate(mid, zones, bg=bg)
            got = t[f"{column_prefix(name)}_rate_m_s"]
            np.testing.assert_allclose(got, want, rtol=1e-9, err_msg=name)
            sem = t[f"{column_prefix(name)}_rate_sem_m_s"]
            np.testing.assert_allclose(sem, S_REL * want, rtol=1e-6, err_msg=name)

    def test_fig14_maps_on_the_bend_and_the_outlet_leg(self):
        _, t = read_csv_table(os.path.join(self.out, "fig14b_shapes_outlet_maps.csv"))
        labels = sorted(set(t["run"]))
        self.assertEqual(len(labels), 3)          # the shapes only, not the Di Felice sphere
        for name, (_, bg, _, shape) in self.specs.items():
            if name == DIFELICE:
                continue
            rows = [i for i, r in enumerate(t["run"]) if r.startswith(shape)]
            rate = t["rate_m_s"][rows]
            fin = rate[np.isfinite(rate)]
            self.assertGreater(len(fin), 10)
            np.testing.assert_allclose(fin, bg, rtol=1e-9, err_msg=name)   # legs: background
            self.assertLessEqual(float(np.max(t["x_hi_d"][rows])), 10.0 + 1e-9)
        _, t = read_csv_table(os.path.join(self.out, "fig14a_shapes_wall_maps.csv"))
        self.assertEqual(len(set(t["run"])), 3)
        for ext in ("png", "csv"):
            for n in ("fig13_shapes_extrados", "fig14a_shapes_wall_maps",
                      "fig14b_shapes_outlet_maps", "fig15_shapes_speed_extremes"):
                self.assertTrue(os.path.isfile(os.path.join(self.out, f"{n}.{ext}")), n)
                self.assertIn(f"({n}.png)", self.md)

    def test_fig15_speed_extremes_are_the_hand_values(self):
        _, t = read_csv_table(os.path.join(self.out, "fig15_shapes_speed_extremes.csv"))
        lo, hi = t["theta_lo_deg"], t["theta_hi_deg"]
        for name, (_, _, _, shape) in self.specs.items():
            if name == DIFELICE:
                continue
            p = column_prefix(name)
            pts = [x for snap in SPEEDS[shape] for x in snap]
            for j in range(len(lo)):
                inside = [v for th, v in pts if lo[j] <= th < hi[j]]
                if inside:
                    self.assertAlmostEqual(t[f"{p}_max_speed_m_s"][j], max(inside), places=6)
                    self.assertAlmostEqual(t[f"{p}_min_speed_m_s"][j], min(inside), places=6)
                    self.assertEqual(int(t[f"{p}_samples"][j]), len(inside))
                else:
                    self.assertTrue(math.isnan(t[f"{p}_max_speed_m_s"][j]))
            vs = [v for _, v in pts]
            row = next(line for line in self.md.splitlines()
                       if line.startswith(f"| {name} | {shape}"))
            self.assertIn(f"| {max(vs):.3g} / {min(vs):.3g} / {max(vs) - min(vs):.3g} |", row)
        v = f4(self.verdicts)   # prolate 31 - 9 = 22 > oblate 29 - 14 = 15
        self.assertIn("oblate 15 m/s, prolate 22 m/s -> prolate loses more", v.reasons[3])

    def test_overlap_and_drag_extra(self):
        rows = {n: next(line for line in self.md.splitlines()
                        if line.startswith(f"| {n} | {sp[3]}")) for n, sp in self.specs.items()}
        self.assertIn("| 0.31 |", rows["d150_u30.48_oblate_holzer_sommerfeld"])
        self.assertIn("| no contact |", rows["d150_u30.48_prolate_holzer_sommerfeld"])
        self.assertIn("| n/a (sphere) |", rows["d150_u30.48_holzer_sommerfeld"])
        meta, _ = read_csv_table(os.path.join(self.out, "fig13_shapes_extrados.csv"))
        self.assertIn("extra: the drag law alone", meta[f"label {DIFELICE}"])
        self.assertIn(f"The drag law alone (check `drag`, not a shape): {DIFELICE}", self.md)
        self.assertIn("+400.0 %", self.md)   # Di Felice sphere 5 x the Hoelzer-Sommerfeld one


class ShapeFlips(unittest.TestCase):
    def verdict(self, f, **kw):
        with tempfile.TemporaryDirectory() as root:
            build(root, f, **kw)
            _, verdicts = make_report(root)
        return verdicts

    def test_inside_the_margin_is_not_supported(self):
        v = f4(self.verdict(1.02))
        self.assertEqual(v.verdict, "not supported")
        self.assertIn("-> fails", v.reasons[1])

    def test_reversed_order_is_not_supported(self):
        self.assertEqual(f4(self.verdict(0.9)).verdict, "not supported")

    def test_without_the_shapes_check_no_shape_section(self):
        with tempfile.TemporaryDirectory() as root:
            build(root, 1.1, shapes=False)
            path, verdicts = make_report(root)
            with open(path, encoding="utf-8") as fh:
                md = fh.read()
            files = os.listdir(os.path.dirname(path))
        self.assertEqual([v.finding for v in verdicts], [1, 2, 3])
        self.assertNotIn("Particle shapes", md)
        self.assertNotIn("Finding 4", md)
        self.assertFalse([f for f in files if f.startswith(("fig13", "fig14", "fig15"))])
        self.assertIn("## Findings of the paper (docs/model.md), decided from the numbers", md)

    def test_missing_shape_run_is_not_decided(self):
        with tempfile.TemporaryDirectory() as root:
            build(root, 1.1)
            name = "d150_u30.48_prolate_holzer_sommerfeld"
            d = os.path.join(root, "runs", name, "dem")
            for fn in os.listdir(d):
                if fn.startswith("wear_"):
                    os.remove(os.path.join(d, fn))
            _, verdicts = make_report(root)
        v = f4(verdicts)
        self.assertEqual(v.verdict, "not decided")
        self.assertIn(name, v.reasons[0])


if __name__ == "__main__":
    unittest.main()
