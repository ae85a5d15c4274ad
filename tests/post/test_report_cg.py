"""The coarse-graining section of erodem-report (Figs. 16-17, finding 5) on synthetic studies.

Student's t: quantiles against the published table (NIST/SEMATECH e-Handbook of Statistical
Methods, 1.4.4.3.2 "Critical values of the Student's t distribution": t_0.95 = 6.314 (1 dof),
2.353 (3), 1.943 (6); t_0.975 = 4.303 (2), 3.182 (3), 2.228 (10), 1.962 (1000)).

Holm's correction: on 30 bins of equal expectation, each with a batch-means s.e. from 4
sub-windows (3 dof), the uncorrected "2 s.e." rule flags at least one bin in most runs (counted
here over 200 seeded runs), Holm's in about LEVEL of them at most (binomial bound).

Synthetic study (report_fixtures' case layout, 3-deg bins, 4 sub-windows of +-3 %): alpha = 1, 2,
3 for each friction rule, the same Gaussian zones at the paper's feed. Hand values:
  * equal curves: every zone ratio is 1 with s.e. sqrt(2) x sem4(0.97, 1.03, 0.97, 1.03) =
    0.0245 and 6 Welch dof: 90 % interval 1 +- 1.943 x 0.0245 = [0.952, 1.048] inside 1 +- 0.1
    -> equivalent;
  * zone 2 (and only zone 2) 15 % low: zone-2 ratios 0.85, interval [0.81, 0.89] wholly below
    0.9 -> differs (the rule must fail it);
  * noisy but equal: every bin's 4 sub-window factors drawn 1 + 0.25 N(0, 1) (seeded): no zone
    ratio wholly outside the margin and Holm flags no bin -> not "differs", although the
    uncorrected 2-s.e. rule flags bins;
  * run time: alpha 1 4000 s, alpha 2 400 s, alpha 3 80 s on 2 ranks for 0.1 s simulated ->
    speed-up 50x at alpha 3 (>= 20x: holds); particles in flight 8100 / 300 at dt 1 / 3 us ->
    particle-step ratio 27 x 3 = 81 = alpha^4.
Finding 5: with the fsqrt rule's alpha-3 run 15 % low in zone 2 and the unchanged rule equal,
"supported", the unchanged rule named as reproducing alpha = 1.
Basis: windows 27x alpha 1's at alpha 3 (the equal-impacts profile's alpha^3) are "equal impact
counts", equal windows "equal simulated time"; the report and finding 5 name it.
"""

import json
import math
import os
import tempfile
import unittest

import numpy as np

import fixtures as fx
import report_fixtures as rf
from erodem.post import report_cg as cg
from erodem.post.report import make_report

NOMINAL = 0.000208
ZONES = [(35.0, 3e-9, 6.0), (105.0, 1.5e-9, 8.0), (172.0, 1e-9, 5.0)]
TIMES = {1.0: (4000.0, 8100), 2.0: (400.0, 1012), 3.0: (80.0, 300)}   # wall s, peak in flight


def write_noisy(case_dir, zones, sigma, seed, scale=1.0):
    """Overwrite a case's wear files: every 3-deg extrados bin's sub-window k carries the factor
    1 + sigma N(0, 1) (one draw per bin and k, the same over the bin's triangles)."""
    rng = np.random.default_rng(seed)
    bend = fx.default_bend(L_in=0.123, L_out=0.123)
    m, c, n, a = rf.mesh(bend)
    extr = (m["part"] == "bend") & (np.abs(m["phi_deg"]) < 15)
    bins = np.clip((m["coord"] // 3.0).astype(int), 0, 59)
    f = 1.0 + sigma * rng.standard_normal((60, rf.N_SUB))
    W = np.zeros(len(a))
    for k in range(rf.N_SUB):
        rate = np.full(len(a), rf.BG)
        rate[extr] = rf.extrados_rate(m["coord"][extr], zones) * f[bins[extr], k]
        W = W + rate / scale * a * rf.DT
        fx.write_wear_csv(os.path.join(case_dir, "dem", f"wear_{1000 * (k + 1)}.csv"), c, n, a,
                          W, t0=rf.T0, t1=rf.T0 + (k + 1) * rf.DT, rho=rf.RHO)


def build(root, variants, window_power=0):
    """variants: {(alpha, rule): zones or ("noisy", sigma, seed)}; alpha 1 is one run.
    window_power p: a run's sub-windows (hence its window) are alpha^p times alpha 1's."""
    runs, sweeps = [], {0: [], 1: []}
    for (alpha, rule), z in variants.items():
        name = "d150_u30.48" + (f"_cg{alpha:g}" + ("_fsqrt" if rule else "") if alpha > 1 else "")
        elapsed, peak = TIMES[alpha]
        case = os.path.join(root, "runs", name)
        dt = alpha * 1e-6
        sub = rf.DT
        try:
            rf.DT = sub * alpha ** window_power
            rf.write_case(case, z if isinstance(z, list) else ZONES, scale=2.0, elapsed=elapsed,
                          steps=int(round(0.1 / dt)), dt=dt, ranks=2, inflight=(peak, peak))
            if not isinstance(z, list):
                write_noisy(case, ZONES, z[1], z[2], scale=2.0)
        finally:
            rf.DT = sub
        runs.append({"name": name, "d": 150e-6, "u": 30.48, "mass_flow": NOMINAL / 2.0,
                     "alpha": alpha, "rule": rule})
        for r in ((0, 1) if alpha == 1.0 else (rule,)):
            sweeps[r].append(name)
    rf.write_gas(os.path.join(root, "gas", "u30"))
    manifest = rf.write_study(root, runs, [
        {"name": "alpha", "vary": "particles.coarse_graining", "runs": sweeps[0]},
        {"name": "alpha_fsqrt", "vary": "particles.coarse_graining", "runs": sweeps[1]}])
    for r, spec in zip(manifest["runs"], runs):
        r["sets"] = [f"particles.coarse_graining={spec['alpha']!r}",
                     f"dem.cg_friction={spec['rule']}"]
    with open(os.path.join(root, "study.json"), "w") as fh:
        json.dump(manifest, fh, indent=1)


def low_zone2(f=0.85):
    return [ZONES[0], (ZONES[1][0], f * ZONES[1][1], ZONES[1][2]), ZONES[2]]


class StudentT(unittest.TestCase):
    def test_table_values(self):
        for p, dof, want in ((0.95, 1, 6.314), (0.95, 3, 2.353), (0.95, 6, 1.943),
                             (0.975, 2, 4.303), (0.975, 3, 3.182), (0.975, 10, 2.228),
                             (0.975, 1000, 1.962)):
            self.assertAlmostEqual(cg.t_quantile(p, dof), want, delta=1.5e-3, msg=(p, dof))

    def test_holm_against_the_uncorrected_rule(self):
        rng = np.random.default_rng(11)
        holm_fail = naive_fail = 0
        n_runs, n_bins = 200, 30
        for _ in range(n_runs):
            # two runs of equal expectation 1; per bin 4 sub-window values each
            a = 1.0 + 0.2 * rng.standard_normal((n_bins, 4))
            b = 1.0 + 0.2 * rng.standard_normal((n_bins, 4))
            sem = lambda x: np.std(x, axis=1, ddof=1) / 2.0   # noqa: E731
            t = cg.bin_test(np.arange(n_bins) * 3.0 + 1.5, a.mean(1), sem(a), 3, b.mean(1),
                            sem(b), 3)
            holm_fail += bool(t.flagged)
            naive_fail += t.naive > 0
        self.assertGreater(naive_fail, n_runs // 2)     # ~30 bins: one beyond 2 s.e. by chance
        self.assertLessEqual(holm_fail, 20)             # 5 % of 200 = 10, + 3 binomial s.d.

    def test_holm_finds_a_real_difference(self):
        mid = np.arange(30) * 3.0 + 1.5
        a, b = np.ones(30), np.ones(30)
        a[10] = 0.7
        t = cg.bin_test(mid, a, np.full(30, 0.01), 3, b, np.full(30, 0.01), 3)
        self.assertEqual(t.flagged, [mid[10]])


class Ratio(unittest.TestCase):
    def test_equivalence_interval_by_hand(self):
        s = rf.sem4([0.97, 1.03, 0.97, 1.03])
        r = cg.ratio_test("zone 1 peak", 1.0, s, 1.0, s, 3, 3)
        self.assertAlmostEqual(r.sem, math.sqrt(2) * s, places=12)
        self.assertEqual(r.dof, 6)
        self.assertAlmostEqual(r.lo, 1 - 1.943 * math.sqrt(2) * s, delta=1e-4)
        self.assertEqual(r.status, "equivalent")

    def test_noise_cannot_pass(self):
        """The same ratio 1.0 with a coarse s.e. 5x larger: undecided, never equivalent."""
        s = rf.sem4([0.97, 1.03, 0.97, 1.03])
        self.assertEqual(cg.ratio_test("z", 1.0, 5 * s, 1.0, s, 3, 3).status, "undecided")
        self.assertEqual(cg.ratio_test("z", 0.85, 0.85 * s, 1.0, s, 3, 3).status, "differs")


class CgStudy(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.root = cls.tmp.name
        build(cls.root, {(1.0, 0): ZONES, (2.0, 0): ZONES, (3.0, 0): ZONES,
                         (2.0, 1): ("noisy", 0.25, 7), (3.0, 1): low_zone2()})
        cls.path, cls.verdicts = make_report(cls.root)
        with open(cls.path, encoding="utf-8") as fh:
            cls.md = fh.read()
        cls.out = os.path.dirname(cls.path)
        from erodem.post.report_run import load_run
        from erodem.post.report_study import load_study
        study = load_study(cls.root)
        cls.comps = cg.comparisons(study, {n: load_run(r) for n, r in study.runs.items()})

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def comp(self, rule, alpha):
        return next(c for c in self.comps[rule] if c.alpha == alpha)

    def test_equal_runs_are_equivalent(self):
        for alpha in (2.0, 3.0):
            c = self.comp(0, alpha)
            self.assertEqual(c.status, "equivalent", [r.text() for r in c.ratios])
            for r in c.ratios:
                self.assertAlmostEqual(r.ratio, 1.0, places=9)
                self.assertAlmostEqual(r.lo, 1 - 1.943 * math.sqrt(2) * rf.sem4(
                    [0.97, 1.03, 0.97, 1.03]), delta=2e-3)
            self.assertEqual(c.bins.flagged, [])

    def test_equal_windows_are_equal_time(self):
        for cs in self.comps.values():
            for c in cs:
                self.assertEqual(c.basis, cg.EQUAL_TIME, c.rd.run.name)
        self.assertIn("at **equal simulated time**", self.md)

    def test_fifteen_percent_low_in_zone2_fails(self):
        c = self.comp(1, 3.0)
        self.assertEqual(c.status, "differs")
        z2 = [r for r in c.ratios if r.what.startswith("zone 2")]
        for r in z2:
            self.assertAlmostEqual(r.ratio, 0.85, delta=0.01)
            self.assertEqual(r.status, "differs")
            self.assertLess(r.hi, 0.9)
        for r in c.ratios:
            if not r.what.startswith("zone 2"):
                self.assertEqual(r.status, "equivalent", r.text())

    def test_noisy_but_equal_is_not_failed(self):
        c = self.comp(1, 2.0)
        self.assertNotEqual(c.status, "differs", [r.text() for r in c.ratios])
        self.assertEqual(c.bins.flagged, [])
        self.assertGreater(c.bins.naive, 0)     # the uncorrected rule would have failed it
        self.assertGreaterEqual(c.bins.n_bins, 30)

    def test_finding5_and_speed_up(self):
        v = next(v for v in self.verdicts if v.finding == 5)
        self.assertEqual(v.verdict, "supported")
        self.assertIn("**Finding 5: supported.**", self.md)
        self.assertIn("friction rule reproducing alpha = 1: f_s unchanged", v.reasons)
        speed = [r for r in v.reasons if r.startswith("speed-up at alpha 3")]
        self.assertTrue(speed)
        self.assertIn("50x per simulated s", speed[0])
        self.assertIn("particle-steps 81x fewer", speed[0])

    def test_figures_and_section(self):
        from erodem.post.post import read_csv_table
        for name in ("fig16_cg_extrados", "fig17_cg_run_time"):
            self.assertTrue(os.path.isfile(os.path.join(self.out, f"{name}.png")), name)
        _, t = read_csv_table(os.path.join(self.out, "fig17_cg_run_time.csv"))
        sp = {(a, f): s for a, f, s in zip(t["alpha"], t["friction"],
                                           t["speedup_per_simulated_s"])}
        # 0.1 s / 3 us is 33333 whole steps: 1e-5 relative from rounding
        self.assertAlmostEqual(sp[(3.0, "f_s unchanged")], 50.0, delta=50.0 * 2e-5)
        self.assertAlmostEqual(sp[(2.0, "f_s unchanged")], 10.0, delta=10.0 * 2e-5)
        _, t16 = read_csv_table(os.path.join(self.out, "fig16_cg_extrados.csv"))
        self.assertEqual(sorted(set(t16["alpha"])), [1.0, 2.0, 3.0])
        self.assertIn("## Coarse graining: parcels against the originals", self.md)
        self.assertIn("F5, coarse-graining sweeps", self.md)


class Basis(unittest.TestCase):
    """The comparison's basis from the windows: alpha^3 x alpha 1's window is equal impact
    counts (alpha^3 fewer parcels per second at the same kg/s), the same window equal time."""

    def test_by_hand(self):
        self.assertEqual(cg.basis(3.0, 2.7, 0.1), cg.EQUAL_IMPACTS)
        self.assertEqual(cg.basis(2.0, 0.8, 0.1), cg.EQUAL_IMPACTS)
        self.assertEqual(cg.basis(3.0, 0.1, 0.1), cg.EQUAL_TIME)
        self.assertEqual(cg.basis(2.0, 0.4, 0.1), "window 4x alpha 1's (alpha^3 = 8)")
        self.assertEqual(cg.basis(3.0, 2.7, math.nan), "unknown windows")

    def test_study_windows_are_read(self):
        """The synthetic study's sub-windows 27x longer at alpha 3: compared at equal impact
        counts, and the report and finding 5 say so; equal windows (CgStudy): equal time."""
        from erodem.post.report_run import load_run
        from erodem.post.report_study import load_study
        with tempfile.TemporaryDirectory() as root:
            build(root, {(1.0, 0): ZONES, (3.0, 0): ZONES}, window_power=3)
            study = load_study(root)
            data = {n: load_run(r) for n, r in study.runs.items()}
            c = cg.comparisons(study, data)[0][0]
            self.assertAlmostEqual(c.rd.window_s, 27 * rf.N_SUB * rf.DT, delta=1e-9)
            self.assertEqual(c.basis, cg.EQUAL_IMPACTS)
            self.assertEqual(c.status, "equivalent", [r.text() for r in c.ratios])
            v = cg.finding5(study, data)
            self.assertIn("f_s unchanged: reproduces alpha = 1 (compared at equal impact counts)",
                          v.reasons)
            text = "\n".join(cg.cg_section_lines(study, data, lambda x, f: format(x, f)))
            self.assertIn("at **equal impact counts**", text)


class NotDecided(unittest.TestCase):
    def test_missing_coarse_run(self):
        with tempfile.TemporaryDirectory() as root:
            build(root, {(1.0, 0): ZONES, (2.0, 0): ZONES})
            with open(os.path.join(root, "study.json")) as fh:
                m = json.load(fh)
            m["sweeps"][0]["runs"].append("d150_u30.48_cg3")
            m["runs"].append(dict(m["runs"][-1], name="d150_u30.48_cg3",
                                  case_dir="runs/d150_u30.48_cg3"))
            os.makedirs(os.path.join(root, "runs", "d150_u30.48_cg3"))
            with open(os.path.join(root, "study.json"), "w") as fh:
                json.dump(m, fh)
            _, verdicts = make_report(root)
            v = next(v for v in verdicts if v.finding == 5)
            self.assertEqual(v.verdict, "not decided")
            self.assertIn("d150_u30.48_cg3", v.reasons[0])


if __name__ == "__main__":
    unittest.main()
