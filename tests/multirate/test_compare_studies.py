"""benchmarks/multirate/compare_studies.py, the fixed-vs-multirate study comparison, on the committed
quick sphere study (cases/ubend/results/spheres-quick) and on copies of it with one run's wear
changed by hand: equal reports agree with z = 0; a run whose wear is 30 % higher everywhere is
flagged by its total (Holm over all totals and peaks) and its zone-1 peak beyond 2 combined s.e.; twice the wear (a
100 % change, 90 % beyond the 10 % margin) is flagged by the extrados curve's chi-square; a change of
5 %, inside the margin, flags nothing on the curve.
The copies keep the reference's noise (the same batches scaled), so the differences here are the
change alone; the power against independent noise is in docs/multirate.md."""
import csv
import io
import os
import shutil
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.normpath(os.path.join(HERE, "..", ".."))
REF = os.path.join(REPO, "cases", "ubend", "results", "spheres-quick")
import compare_studies as cs  # noqa: E402  (benchmarks/multirate, on PYTHONPATH)

RUN = "d150_u30.48"


def scaled_copy(dst, factor, run=RUN):
    """REF with every wear rate of `run` (runs.csv zone peaks and totals, extrados curves)
    multiplied by factor, their s.e. unchanged."""
    shutil.copytree(REF, dst)
    for name in os.listdir(dst):
        if not name.endswith(".csv"):
            continue
        path = os.path.join(dst, name)
        with open(path, encoding="utf-8") as f:
            lines = f.read().splitlines()
        comments = [l for l in lines if l.startswith("#")]
        body = [l for l in lines if l.strip() and not l.startswith("#")]
        rows = list(csv.reader(body))
        if not rows:
            continue
        head = rows[0]
        if name == "runs.csv":
            cols = [head.index(c) for c in ("peak_rate_m_s", "total_wear_rate_m3_s",
                                            "zone_mean_rate_m_s")]
            for r in rows[1:]:
                if r[0] == run:
                    for c in cols:
                        r[c] = repr(float(r[c]) * factor)
        elif f"{run}_rate_m_s" in head:
            c = head.index(f"{run}_rate_m_s")
            for r in rows[1:]:
                r[c] = repr(float(r[c]) * factor)
        else:
            continue
        out = io.StringIO()
        csv.writer(out, lineterminator="\n").writerows(rows)
        with open(path, "w", encoding="utf-8") as f:
            f.write("\n".join(comments) + "\n" + out.getvalue())


class CompareStudies(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="compare_studies_")

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def test_equal_reports_agree(self):
        rows, v = cs.compare(REF, REF)
        self.assertEqual(len(rows), 8)
        self.assertTrue(v["agree"])
        self.assertEqual(v["beyond_2se"], 0)
        for r in rows:
            self.assertEqual((r["total_z"], r["zone1_z"], r["bins_flagged"]), (0.0, 0.0, []))
            self.assertGreater(r["bins"], 50)   # 60 bins of 3 deg over 180 deg, nearly all worn

    def test_30_percent_more_wear_is_flagged(self):
        d = os.path.join(self.tmp, "x1.3")
        scaled_copy(d, 1.3)
        rows, v = cs.compare(REF, d)
        self.assertFalse(v["agree"])
        r = next(r for r in rows if r["run"] == RUN)
        # total 1.309e-11 +- 1.3e-13 (runs.csv): 30 % is about 20 combined s.e.
        self.assertGreater(r["total_z"], 10.0)
        self.assertGreater(r["zone1_z"], 2.0)
        self.assertIn(f"{RUN} total", v["holm_flagged"])
        others = [x for x in rows if x["run"] != RUN]
        self.assertTrue(all(x["total_z"] == 0.0 and not x["bins_flagged"] for x in others))

    def test_twice_the_wear_flags_the_curve(self):
        d = os.path.join(self.tmp, "x2")
        scaled_copy(d, 2.0)
        rows, v = cs.compare(REF, d)
        r = next(r for r in rows if r["run"] == RUN)
        self.assertTrue(r["chi2_flagged"], r["chi2_z"])
        self.assertEqual(v["curves_flagged"], [RUN])

    def test_5_percent_inside_the_margin(self):
        d = os.path.join(self.tmp, "x1.05")
        scaled_copy(d, 1.05)
        rows, v = cs.compare(REF, d)
        r = next(r for r in rows if r["run"] == RUN)
        self.assertEqual(r["bins_flagged"], [])
        self.assertFalse(r["chi2_flagged"])
        self.assertEqual(r["chi2_per_bin"], 0.0)   # every bin's change is inside the margin
        # the total (s.e. 1 %) sees 5 %: 1.309e-11 x 0.05 / (1.3e-13 x sqrt 2) = 3.5 s.e.
        self.assertGreater(r["total_z"], 3.0)

    def test_cli_prints_the_table_and_exit_status(self):
        from contextlib import redirect_stdout
        out = io.StringIO()
        with redirect_stdout(out):
            rc = cs.main([REF, REF])
        self.assertEqual(rc, 0)
        self.assertIn("| d60_u30.48 |", out.getvalue())
        self.assertIn("verdict: the two studies agree", out.getvalue())
        with self.assertRaises(SystemExit):
            cs.main([REF, REF, "--margin", "1.5"])


if __name__ == "__main__":
    unittest.main()
