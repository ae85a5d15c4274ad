"""Full-size cases converge (slow label): the default U-bend and the elbow90 template on 2 ranks;
the solved wall y+ stays in the wall-function range (30 targeted; 11.06 is the log-layer lower
edge, 300 a common upper limit); the developed inlet-leg pressure gradient matches the Blasius
smooth-pipe friction factor; at the U-bend entry the gas near the outer wall is slower than near
the inner wall (the paper's Fig. 5)."""
import json
import os
import re
import shutil
import subprocess
import unittest

import numpy as np

from casegen_util import new_case, read_text, run_cli


def cell_field(path, n_comp):
    text = read_text(path)
    body = text[text.index("internalField"):text.index("boundaryField")]
    n = int(re.search(r">\s*(\d+)", body).group(1))
    body = body[body.index("(", body.index(">")) + 1:]
    if n_comp == 1:
        return np.array(body.split()[:n], dtype=float)
    return np.array([r.split() for r in re.findall(r"\(([^()]+)\)", body)[:n]], dtype=float)


def solved_cells(case_dir):
    """Cell centres, U and p of the latest time (writeCellCentres run on the case)."""
    s = json.loads(read_text(os.path.join(case_dir, "logs", "cfd.json")))
    foam = os.path.join(case_dir, "foam")
    env = dict(os.environ, WM_PROJECT_DIR="/usr/share/openfoam")
    subprocess.run(["postProcess", "-func", "writeCellCentres", "-latestTime"], cwd=foam,
                   env=env, check=True, capture_output=True)
    t = os.path.join(foam, s["latest_time"])
    return (cell_field(os.path.join(t, "C"), 3), cell_field(os.path.join(t, "U"), 3),
            cell_field(os.path.join(t, "p"), 1))


class FullSolve(unittest.TestCase):
    def _converges(self, template, checks=None):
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
            if checks:
                checks(d)
        finally:
            shutil.rmtree(d)

    def test_default_ubend_converges(self):
        self._converges("ubend", self._ubend_physics)

    def _ubend_physics(self, d):
        c, u, p = solved_cells(d)
        # developed part of the inlet leg (x from -15 D to -2.5 D; the outlet leg, at y = 2R,
        # shares these x): dp/dx = -f/D U^2/2 (kinematic p), Blasius f = 0.316 Re^-1/4
        # (Re = 85,551 -> f = 0.018478, dp/dx = -209.3 m/s^2)
        leg = c[:, 1] < 0.03
        edges = np.linspace(-0.6, -0.1, 6)
        mids = 0.5 * (edges[:-1] + edges[1:])
        means = [p[leg & (c[:, 0] > a) & (c[:, 0] < b)].mean() for a, b in zip(edges, edges[1:])]
        slope = np.polyfit(mids, means, 1)[0]
        self.assertAlmostEqual(slope / -209.3, 1.0, delta=0.15)
        # bend entry (theta 5..15 deg, near the bend plane): outer wall region slower (Fig. 5)
        big_r = 3.25 * 0.041
        q = c - np.array([0.0, big_r, 0.0])
        theta = np.degrees(np.arctan2(q[:, 0], -q[:, 1])) % 360
        rho = np.hypot(q[:, 0], q[:, 1])
        band = (theta > 5) & (theta < 15) & (np.abs(q[:, 2]) < 0.005)
        speed = np.linalg.norm(u, axis=1)
        outer = speed[band & (rho > big_r + 0.012)].mean()
        inner = speed[band & (rho < big_r - 0.012)].mean()
        self.assertLess(outer, inner)

    def test_elbow90_converges(self):
        self._converges("elbow90")


if __name__ == "__main__":
    unittest.main()
