"""cfd stage on a coarse U-bend (mesh.scale 0.35, <= 300 iterations) on 1 and 2 ranks:
residuals drop, convergence is reported, both rank counts give the same flow, a second `run`
skips everything, and tool failures / a missing foam2h5 give clear one-line errors."""
import json
import os
import re
import shutil
import unittest

import numpy as np

from casegen_util import new_case, read_text, run_cli
from require import require

SETS = ("mesh.scale=0.35", "cfd.max_iterations=300", "cfd.report_every=100")


def u_array(case_dir):
    """Cell velocities (n, 3) of the latest time and the cfd stage summary."""
    summary = json.loads(read_text(os.path.join(case_dir, "logs", "cfd.json")))
    text = read_text(os.path.join(case_dir, "foam", summary["latest_time"], "U"))
    body = text[text.index("internalField"):text.index("boundaryField")]
    body = body[body.index("(", body.index(">")) + 1:]
    rows = re.findall(r"\(([^()]+)\)", body)
    return np.array([r.split() for r in rows], dtype=float), summary


def patch_values(path):
    """{patch: values} of the nonuniform scalar lists in a field file's boundaryField."""
    text = read_text(path)
    text = text[text.index("boundaryField"):]
    out = {}
    for name, n, body in re.findall(r"(\w+)\s*\{[^{}]*?value\s+nonuniform\s+List<scalar>\s*"
                                    r"(\d+)\s*\(([^()]*)\)", text):
        out[name] = np.array(body.split(), dtype=float)
        assert len(out[name]) == int(n)
    return out


class CoarseSolve(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dirs = {}
        cls.runs = {}
        for np_ in (1, 2):
            d = new_case("ubend", *SETS)
            cls.dirs[np_] = d
            cls.runs[np_] = run_cli("run", d, "--np", str(np_), "--until", "cfd")

    @classmethod
    def tearDownClass(cls):
        for d in cls.dirs.values():
            shutil.rmtree(d)

    def test_runs_succeed_and_print_progress(self):
        for np_, p in self.runs.items():
            self.assertEqual(p.returncode, 0, p.stdout + p.stderr)
            self.assertRegex(p.stdout, r"cfd: iteration +100 +p ")
            self.assertIn(f"on {np_} rank(s)", p.stdout)

    def test_residuals_dropped_and_convergence_reported(self):
        for np_, d in self.dirs.items():
            s = json.loads(read_text(os.path.join(d, "logs", "cfd.json")))
            for field in ("p", "U", "k", "epsilon"):
                self.assertLess(s["final_residuals"][field], 1e-2 * s["first_residuals"][field],
                                (np_, field))
            below = (s["final_residuals"]["p"] < s["targets"]["p"] and
                     all(s["final_residuals"][f] < s["targets"]["U_k_epsilon"]
                         for f in ("U", "k", "epsilon")))
            # converged <=> stopped before the cap; then every residual is below its target
            self.assertEqual(s["converged"], s["iterations"] < s["max_iterations"])
            if s["converged"]:
                self.assertTrue(below, s)
            else:
                self.assertIn("NOT converged", self.runs[np_].stdout)

    def test_outputs(self):
        for d in self.dirs.values():
            s = json.loads(read_text(os.path.join(d, "logs", "cfd.json")))
            t = os.path.join(d, "foam", s["latest_time"])
            for f in ("U", "p", "k", "epsilon", "nut", "vorticity"):
                self.assertTrue(os.path.isfile(os.path.join(t, f)), f)
            self.assertFalse([n for n in os.listdir(os.path.join(d, "foam"))
                              if n.startswith("processor")])

    def test_one_and_two_ranks_agree(self):
        u1, s1 = u_array(self.dirs[1])
        u2, s2 = u_array(self.dirs[2])
        # agreement is defined only for converged solves: a solve that stopped converging
        # would otherwise pass this test by skipping it
        require(s1["converged"] and s2["converged"],
                "coarse solve did not converge; agreement only defined when converged")
        self.assertEqual(u1.shape, u2.shape)
        # converged to residual 1e-5: the two decompositions agree far below 0.5 % of U_bulk
        self.assertLess(np.abs(u1 - u2).max(), 0.005 * 30.48)

    def test_volume_flow_in_equals_out_equals_u_times_area(self):
        # inlet flux = U_in x (area of the 12-gon inscribed in the wall circle, cells_around 12
        # at scale 0.35): 0.5 n r^2 sin(2 pi / n); the outlet carries the same flow out
        for d in self.dirs.values():
            s = json.loads(read_text(os.path.join(d, "logs", "cfd.json")))
            phi = patch_values(os.path.join(d, "foam", s["latest_time"], "phi"))
            r, n = 0.041 / 2, 12
            q = 30.48 * 0.5 * n * r * r * np.sin(2 * np.pi / n)
            self.assertAlmostEqual(-phi["inlet"].sum() / q, 1.0, places=6)
            self.assertAlmostEqual(phi["outlet"].sum() / q, 1.0, delta=1e-3)

    def test_second_run_skips_everything(self):
        d = self.dirs[1]
        before = {p: os.stat(os.path.join(d, p)).st_mtime_ns
                  for p in ("logs/mesh.json", "logs/cfd.json", "foam/constant/polyMesh/points")}
        p = run_cli("run", d, "--until", "cfd")
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertIn("[mesh] up to date, skipped", p.stdout)
        self.assertIn("[cfd] up to date, skipped", p.stdout)
        for path, t in before.items():
            self.assertEqual(os.stat(os.path.join(d, path)).st_mtime_ns, t, path)

    def test_missing_foam2h5(self):
        p = run_cli("run", self.dirs[1], env={"ERODEM_BIN": "/nonexistent/bin"})
        self.assertEqual(p.returncode, 1)
        self.assertIn("foam2h5 not found in /nonexistent/bin; build erodem first", p.stderr)


class ToolFailure(unittest.TestCase):
    def test_failing_openfoam_tool_is_named_with_its_log(self):
        d = new_case("elbow90", *SETS)
        try:
            run_cli("run", d, "--until", "mesh", check=True)
            os.remove(os.path.join(d, "foam", "0", "U"))
            p = run_cli("run", d, "--until", "cfd")
            self.assertEqual(p.returncode, 1)
            self.assertEqual(len(p.stderr.strip().splitlines()), 1, p.stderr)
            self.assertIn("simpleFoam failed", p.stderr)
            self.assertIn(os.path.join(d, "logs", "simpleFoam.log"), p.stderr)
            self.assertFalse(os.path.exists(os.path.join(d, "logs", "cfd.json")))
        finally:
            shutil.rmtree(d)


if __name__ == "__main__":
    unittest.main()
