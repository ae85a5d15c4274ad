"""erodem-penetration (cases/erodem/post/penetration.py) on a synthetic validation study:
the penetration per mass of sand is rate / mass flow of the run (hand division), its peak the
bin of the largest value, and bad input gives a one-line error naming the problem."""
import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import numpy as np

from erodem.post.post import read_csv_table, write_csv
from require import require_tools

BIN = os.environ.get("ERODEM_BIN", "")


def write_study(root, runs):
    """runs: [(name, mass_flow, rate per bin)] on 30 bins of 3 deg (a 90-degree elbow)."""
    lo = np.arange(0.0, 90.0, 3.0)
    entries = []
    for name, mdot, rate in runs:
        post = os.path.join(root, "runs", name, "post")
        os.makedirs(post)
        write_csv(os.path.join(post, "wear_vs_angle.csv"),
                  ["theta_lo_deg", "theta_hi_deg", "theta_mid_deg", "extrados_impacts",
                   "extrados_rate_m_s", "extrados_rate_sem_m_s"],
                  [lo, lo + 3.0, lo + 1.5, np.full(30, 2.0), rate, 0.1 * rate],
                  {"window_s": 0.2, "sub_windows": 10})
        entries.append({"name": name, "case_dir": f"runs/{name}", "gas": "u45.74",
                        "diameter_m": 150e-6, "gas_velocity_m_s": 45.74, "r_over_d": 1.5,
                        "mass_flow_kg_s": mdot, "rate_scale": 0.000208 / mdot})
    with open(os.path.join(root, "study.json"), "w") as f:
        json.dump({"schema": "erodem-study/1", "name": "v", "title": "t", "profile": "quick",
                   "profile_values": {}, "nominal_mass_flow_kg_s": 0.000208, "gas": [{"name": "u45.74", "case_dir": "gas/u45.74"}],
                   "runs": entries, "sweeps": [], "checks": []}, f)


def tool(*args):
    r = subprocess.run([os.path.join(BIN, "erodem-penetration"), *args], capture_output=True,
                       text=True)
    return r.returncode, r.stdout + r.stderr


class Penetration(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="post_pen_")

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def test_per_mass_values_and_peak(self):
        theta = np.arange(0.0, 90.0, 3.0) + 1.5
        rate = 1e-9 * np.exp(-0.5 * ((theta - 46.5) / 8.0) ** 2)   # peak in the 45-48 bin
        write_study(self.tmp, [("a", 5e-5, rate), ("b", 2e-4, 2 * rate)])
        from erodem.post.penetration import penetration_report
        rows = penetration_report(self.tmp)
        self.assertEqual([r["peak_theta_deg"] for r in rows], [46.5, 46.5])
        self.assertAlmostEqual(rows[0]["peak_m_kg"], 1e-9 / 5e-5, delta=1e-18)   # 2e-5 m/kg
        self.assertAlmostEqual(rows[1]["peak_m_kg"], 2e-9 / 2e-4, delta=1e-18)   # 1e-5 m/kg
        meta, c = read_csv_table(os.path.join(self.tmp, "report", "penetration_per_mass.csv"))
        np.testing.assert_allclose(c["a_extrados_penetration_per_mass_m_kg"], rate / 5e-5,
                                   rtol=1e-9)
        np.testing.assert_allclose(c["b_sem_m_kg"], 0.1 * 2 * rate / 2e-4, rtol=1e-9)
        md = open(os.path.join(self.tmp, "report", "report.md")).read()
        self.assertIn("| a | 46.5 | 2.000e-05", md)
        self.assertTrue(os.path.isfile(os.path.join(self.tmp, "report",
                                                    "penetration_per_mass.png")))

    def test_reference_peaks_listed(self):
        # [study] reference_peaks of the study file (study.json): drawn and listed in the report
        theta = np.arange(0.0, 90.0, 3.0) + 1.5
        write_study(self.tmp, [("a", 5e-5, 1e-9 * np.exp(-0.5 * ((theta - 46.5) / 8.0) ** 2))])
        path = os.path.join(self.tmp, "study.json")
        with open(path) as f:
            d = json.load(f)
        d["reference_peaks"] = [{"label": "OpenFOAM peer", "angle_deg": 53.0}]
        with open(path, "w") as f:
            json.dump(d, f)
        from erodem.post.penetration import penetration_report, reference_peaks
        self.assertEqual(reference_peaks(self.tmp), [("OpenFOAM peer", 53.0)])
        penetration_report(self.tmp)
        md = open(os.path.join(self.tmp, "report", "report.md")).read()
        self.assertIn("Reference peak angles (vertical lines in the figure): OpenFOAM peer: 53 deg.", md)

    def test_bad_input(self):
        require_tools("erodem-penetration")
        rc, out = tool(self.tmp)
        self.assertEqual(rc, 2)
        self.assertIn("study.json: no study manifest", out)
        write_study(self.tmp, [("a", 5e-5, np.zeros(30))])
        rc, out = tool(self.tmp)
        self.assertEqual(rc, 2)
        self.assertIn("run a: no wear on the extrados", out)
        os.remove(os.path.join(self.tmp, "runs", "a", "post", "wear_vs_angle.csv"))
        rc, out = tool(self.tmp)
        self.assertEqual((rc, out.count("\n")), (2, 1), out)
        self.assertIn("wear_vs_angle.csv missing: run the case's post stage", out)


if __name__ == "__main__":
    unittest.main()
