"""Full-size cases converge (slow label): the default U-bend and the elbow90 template on 2 ranks,
and the solved wall y+ stays in the wall-function range (30 targeted; 11.06 is the log-layer
lower edge, 300 a common upper limit)."""
import json
import os
import shutil
import unittest

from casegen_util import new_case, read_text, run_cli


class FullSolve(unittest.TestCase):
    def _converges(self, template):
        d = new_case(template)
        try:
            p = run_cli("run", d, "--np", "2", "--until", "cfd")
            self.assertEqual(p.returncode, 0, p.stdout + p.stderr)
            s = json.loads(read_text(os.path.join(d, "logs", "cfd.json")))
            self.assertTrue(s["converged"], s)
            self.assertLess(s["final_residuals"]["p"], s["targets"]["p"])
            for f in ("U", "k", "epsilon"):
                self.assertLess(s["final_residuals"][f], s["targets"]["U_k_epsilon"])
            self.assertGreater(s["wall_y_plus"]["min"], 11.06)
            self.assertLess(s["wall_y_plus"]["max"], 300)
            self.assertAlmostEqual(s["wall_y_plus"]["average"], 30, delta=10)
        finally:
            shutil.rmtree(d)

    def test_default_ubend_converges(self):
        self._converges("ubend")

    def test_elbow90_converges(self):
        self._converges("elbow90")


if __name__ == "__main__":
    unittest.main()
