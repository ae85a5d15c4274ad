"""erodem-sector-speed: LIGGGHTS dump reader and mean speed per bend sector (paper Fig. 11)."""

import math
import os
import subprocess
import tempfile
import unittest

import numpy as np

import fixtures as fx
from erodem.post import PostError
from erodem_gas.bend import BendGeometry
from erodem.post.particles import read_dump, sector_speed
from require import require_tools

HERE = os.path.dirname(os.path.abspath(__file__))
REAL_DUMP = os.path.join(HERE, "fixtures", "liggghts_dump.20.txt")
R = 0.13325


def write_dump(path, snapshots, extra_cols=("radius",)):
    """dump custom layout (as in fixtures/liggghts_dump.20.txt): id type x y z vx vy vz ..."""
    with open(path, "w") as f:
        for step, rows in snapshots:
            f.write(f"ITEM: TIMESTEP\n{step}\nITEM: NUMBER OF ATOMS\n{len(rows)}\n"
                    "ITEM: BOX BOUNDS ff ff ff\n-1 1\n-1 1\n-1 1\n"
                    "ITEM: ATOMS id type x y z vx vy vz " + " ".join(extra_cols) + " \n")
            for k, r in enumerate(rows):
                f.write(f"{k + 1} 1 " + " ".join(f"{v:.12g}" for v in r)
                        + " 0.0005" * len(extra_cols) + " \n")


def on_axis(theta_deg):
    """Point on the pipe axis at bend angle theta (default frame, R = 0.13325 m)."""
    t = math.radians(theta_deg)
    return [R * math.sin(t), R - R * math.cos(t), 0.0]


class Reader(unittest.TestCase):
    def test_real_liggghts_dump(self):
        (step, d), = read_dump(REAL_DUMP)
        self.assertEqual(step, 20)
        # fixtures/README.md: created at (0.1, 0, 0) and (0, 0.1, 0), v = (1, 2, 0), 2e-4 s.
        np.testing.assert_allclose(d[:, :3], [[0.1002, 0.0004, 0], [0.0002, 0.1004, 0]])
        np.testing.assert_allclose(d[:, 3:], [[1, 2, 0], [1, 2, 0]])

    def test_sectors_of_the_real_dump(self):
        # theta = atan2(x, R - y): particle 1 at atan2(0.1002, 0.13285) = 37.02 deg -> sector
        # [36, 39); particle 2 at atan2(0.0002, 0.03285) = 0.35 deg -> [0, 3); both |v| = sqrt 5.
        bend = BendGeometry.from_dict(fx.default_bend(R=R))
        edges, mean, std, cnt = sector_speed(bend, [REAL_DUMP])
        self.assertEqual(list(np.nonzero(cnt)[0]), [0, 12])
        self.assertAlmostEqual(math.degrees(math.atan2(0.1002, R - 0.0004)), 37.02, places=2)
        np.testing.assert_allclose(mean[[0, 12]], math.sqrt(5.0))

    def test_missing_velocity_column(self):
        with tempfile.TemporaryDirectory() as d:
            p = os.path.join(d, "dump.txt")
            with open(p, "w") as f:
                f.write("ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1\nITEM: BOX BOUNDS ff ff ff\n"
                        "0 1\n0 1\n0 1\nITEM: ATOMS id type x y z vx vy\n1 1 0 0 0 1 1\n")
            with self.assertRaisesRegex(PostError, r"dump\.txt:9: dump lacks column\(s\) vz"):
                read_dump(p)
            with open(p, "w") as f:
                f.write("hello\n")
            with self.assertRaisesRegex(PostError, "expected 'ITEM: TIMESTEP'"):
                read_dump(p)
            with self.assertRaisesRegex(PostError, "cannot read particle dump"):
                read_dump(os.path.join(d, "none.txt"))


class Sectors(unittest.TestCase):
    def test_known_means(self):
        # Two snapshots: sector [30, 33) holds speeds 10 and 14 (mean 12, std 2 sqrt 2), sector
        # [90, 93) holds 5; a particle in the inlet leg (x < 0) is not counted.
        bend = BendGeometry.from_dict(fx.default_bend(R=R))
        with tempfile.TemporaryDirectory() as d:
            p = os.path.join(d, "dump.txt")
            write_dump(p, [(100, [on_axis(31.0) + [6, 8, 0], on_axis(91.0) + [0, 0, 5],
                                  [-0.3, 0.0, 0.0, 20, 0, 0]]),
                           (200, [on_axis(32.0) + [0, 14, 0]])])
            edges, mean, std, cnt = sector_speed(bend, [p])
        self.assertEqual(len(edges), 61)
        self.assertEqual(int(cnt.sum()), 3)
        self.assertEqual((cnt[10], cnt[30]), (2, 1))
        self.assertAlmostEqual(mean[10], 12.0)
        self.assertAlmostEqual(std[10], 2 * math.sqrt(2.0))
        self.assertAlmostEqual(mean[30], 5.0)
        self.assertTrue(np.isnan(mean[0]))

    def test_command_writes_the_curve(self):
        require_tools("erodem-sector-speed")
        bindir = os.environ["ERODEM_BIN"]
        with tempfile.TemporaryDirectory() as d:
            bj = os.path.join(d, "bend.json")
            fx.write_bend_json(bj, fx.default_bend(R=R))
            p = os.path.join(d, "dump.txt")
            write_dump(p, [(0, [on_axis(a) + [a / 10.0, 0, 0] for a in np.arange(1.5, 180, 3)])])
            r = subprocess.run([os.path.join(bindir, "erodem-sector-speed"), "--bend", bj,
                                "--run", "test run", p, "--out", d], capture_output=True,
                               text=True, encoding="utf-8", timeout=120)
            self.assertEqual(r.returncode, 0, r.stderr)
            from erodem.post.post import read_csv_table
            _, cols = read_csv_table(os.path.join(d, "sector_speed.csv"))
            np.testing.assert_allclose(cols["test_run_mean_speed_m_s"], cols["theta_mid_deg"] / 10)
            np.testing.assert_array_equal(cols["test_run_samples"], 1)
            with open(os.path.join(d, "sector_speed.png"), "rb") as fh:
                self.assertEqual(fh.read(4), b"\x89PNG")


if __name__ == "__main__":
    unittest.main()
