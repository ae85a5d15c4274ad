"""erodem-tracks: particle tracks from LIGGGHTS dumps, in the bend plane (paper Fig. 8).

Synthetic dumps: particles moving along the pipe axis arc of the default U-bend (centre
c = (0, R, 0), start at the origin, inlet along +x) at a known angular rate w, so at step k
(time k dt) a particle started at theta0 is at theta = theta0 + w k dt with speed w R, and its
bend-plane coordinates are (R sin theta, R (1 - cos theta)) (the default frame's x, y;
docs/post.md). The real dump is tests/post/fixtures/liggghts_dump.20.txt (values in its README).
"""

import math
import os
import subprocess
import tempfile
import unittest

import numpy as np

import fixtures as fx
from erodem.post import PostError
from erodem.post.post import read_csv_table
from erodem.post.tracks import particle_tracks, write_tracks

HERE = os.path.dirname(os.path.abspath(__file__))
REAL_DUMP = os.path.join(HERE, "fixtures", "liggghts_dump.20.txt")
BEND = fx.default_bend()
R = BEND["bend_radius"]
DT = 1e-5      # s per step
EVERY = 100    # steps between snapshots


def arc_state(theta_deg, speed):
    """Centre and velocity of a particle on the axis arc moving toward larger theta."""
    t = math.radians(theta_deg)
    return [R * math.sin(t), R - R * math.cos(t), 0.0,
            speed * math.cos(t), speed * math.sin(t), 0.0]


def write_dump(path, snapshots):
    """dump custom id x y z vx vy vz radius (the dem stage's particles_*.txt layout)."""
    with open(path, "w") as f:
        for step, rows in snapshots:
            f.write(f"ITEM: TIMESTEP\n{step}\nITEM: NUMBER OF ATOMS\n{len(rows)}\n"
                    "ITEM: BOX BOUNDS ff ff ff\n-1 1\n-1 1\n-1 1\n"
                    "ITEM: ATOMS id x y z vx vy vz radius \n")
            for pid, s in rows:
                f.write(f"{pid} " + " ".join(f"{v:.12g}" for v in s) + " 0.0005 \n")


def by_particle(run):
    return {(t["particle"], t["segment"]): t for t in run["tracks"]}


class ArcTracks(unittest.TestCase):
    """Particle 1 from theta 0 at 10 m/s, particle 2 from 30 deg at 5 m/s, particle 3 on the inlet
    leg (x < 0, never enters), particle 4 present at snapshots 0, 1, 3, 4 (gap at 2)."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        d = cls.tmp.name
        cls.bj = os.path.join(d, "bend.json")
        fx.write_bend_json(cls.bj, BEND)
        snaps = []
        for k in range(5):
            t = k * EVERY * DT                               # s
            th1 = math.degrees(10.0 / R * t)                 # w = v / R
            th2 = 30.0 + math.degrees(5.0 / R * t)
            rows = [(1, arc_state(th1, 10.0)), (2, arc_state(th2, 5.0)),
                    (3, [-0.15 + 10.0 * t, 0.0, 0.0, 10.0, 0.0, 0.0])]
            if k != 2:
                rows.append((4, arc_state(60.0 + 2 * k, 1.0)))
            snaps.append((k * EVERY, rows))
        # two files, the later one first, and step 200 written twice (kept once)
        cls.f1, cls.f2 = os.path.join(d, "particles_0.txt"), os.path.join(d, "particles_200.txt")
        write_dump(cls.f1, snaps[:3])
        write_dump(cls.f2, snaps[2:])
        cls.res = particle_tracks([("arc", [cls.f2, cls.f1])], cls.bj, dt=DT)
        cls.arc = cls.res["runs"][0]

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_track_count_and_gap(self):
        # 4 particles, particle 4 split by its missing snapshot -> 5 tracks; 5 snapshot steps.
        self.assertEqual((self.arc["snapshots"], self.arc["tracks_total"]), (5, 5))
        t = by_particle(self.arc)
        self.assertEqual(t[(4, 0)]["step"], [0, 100])
        self.assertEqual(t[(4, 1)]["step"], [300, 400])
        self.assertEqual(t[(1, 0)]["step"], [0, 100, 200, 300, 400])

    def test_theta_sequence_speed_and_plane(self):
        # Particle 1: theta = (10 / R) k EVERY DT rad = 0, 4.30, 8.60, 12.90, 17.20 deg.
        t = by_particle(self.arc)[(1, 0)]
        expect = np.degrees(10.0 / R * np.arange(5) * EVERY * DT)
        self.assertAlmostEqual(expect[1], 4.2999, places=3)
        np.testing.assert_allclose(t["theta_deg"], expect, atol=1e-8)
        np.testing.assert_allclose(t["speed_m_s"], 10.0, rtol=1e-10)
        np.testing.assert_allclose(t["time_s"], np.arange(5) * EVERY * DT)
        th = np.radians(expect)
        np.testing.assert_allclose(t["plane_m"], np.column_stack([R * np.sin(th),
                                                                  R * (1 - np.cos(th))]),
                                   atol=1e-10)
        self.assertEqual(t["part"], ["bend"] * 5)
        # particle 3 stays on the inlet leg: no bend angle, leg position -0.15 + 10 t m
        t3 = by_particle(self.arc)[(3, 0)]
        self.assertTrue(np.all(np.isnan(t3["theta_deg"])))
        np.testing.assert_allclose(t3["leg_m"], -0.15 + 10.0 * np.arange(5) * EVERY * DT)
        self.assertEqual(t3["part"], ["inlet_leg"] * 5)

    def test_selection_by_coverage(self):
        # No track reaches 90 deg. Coverage (theta span in the bend): particle 1 17.2 deg,
        # particle 2 30 + 8.6 - 30 = 8.6 deg, particle 4's segments 2 deg each, particle 3 none.
        r = particle_tracks([("arc", [self.f1, self.f2])], self.bj, n=2)["runs"][0]
        self.assertEqual(r["tracks_reaching"], 0)
        self.assertEqual([(t["particle"], t["segment"]) for t in r["tracks"]], [(1, 0), (2, 0)])
        self.assertAlmostEqual(r["tracks"][1]["theta_span_deg"], math.degrees(5.0 / R * 0.004))
        r = particle_tracks([("arc", [self.f1, self.f2])], self.bj, n=4)["runs"][0]
        self.assertEqual([(t["particle"], t["segment"]) for t in r["tracks"]],
                         [(1, 0), (2, 0), (4, 0), (4, 1)])
        self.assertIsNone(r["tracks"][0]["time_s"])            # no dt given
        # reach 65 deg: only particle 4's second segment (66 -> 68 deg) reaches it and is
        # preferred to particle 1's larger coverage; reach 15: all but particle 3 reach it.
        r = particle_tracks([("arc", [self.f1, self.f2])], self.bj, n=1, reach_deg=65.0)
        self.assertEqual([(t["particle"], t["segment"]) for t in r["runs"][0]["tracks"]],
                         [(4, 1)])
        r = particle_tracks([("arc", [self.f1, self.f2])], self.bj, reach_deg=15.0)["runs"][0]
        self.assertEqual(r["tracks_reaching"], 4)
        with self.assertRaisesRegex(PostError, r"reach angle = 200.0 deg must lie in \[0, 180\]"):
            particle_tracks([("arc", [self.f1])], self.bj, reach_deg=200.0)

    def test_csv_and_png(self):
        out = os.path.join(self.tmp.name, "out")
        write_tracks(self.res, out, "arc_tracks")
        _, c = read_csv_table(os.path.join(out, "arc_tracks.csv"))
        self.assertEqual(len(c["step"]), 5 + 5 + 5 + 2 + 2)
        p1 = c["particle"] == 1
        np.testing.assert_allclose(c["theta_deg"][p1], np.degrees(10.0 / R * np.arange(5) * 1e-3),
                                   atol=1e-7)
        np.testing.assert_allclose(c["time_s"][p1], np.arange(5) * 1e-3)
        np.testing.assert_allclose(c["plane_x_m"][p1], c["x_m"][p1])   # default frame: x, y
        np.testing.assert_allclose(c["plane_y_m"][p1], c["y_m"][p1])
        seg = c["segment"][c["particle"] == 4]
        self.assertEqual(seg.tolist(), [0, 0, 1, 1])
        with open(os.path.join(out, "arc_tracks.png"), "rb") as fh:
            self.assertEqual(fh.read(4), b"\x89PNG")


class Selection(unittest.TestCase):
    def test_reaching_tracks_evenly_spaced_and_seeded(self):
        # 30 particles, ids 1..30, two snapshots each. Ids 1..25 go from 80 to 95 deg (reach 90);
        # ids 26..30 go from 10, 15, 20, 25, 30 to 85, 70, 55, 40, 25 deg: none reaches 90, theta
        # spans 75, 55, 35, 15, 5 deg.
        with tempfile.TemporaryDirectory() as d:
            bj = os.path.join(d, "bend.json")
            fx.write_bend_json(bj, BEND)
            ends = {i: 95.0 for i in range(1, 26)}
            ends.update({26: 85.0, 27: 70.0, 28: 55.0, 29: 40.0, 30: 25.0})
            start = {i: (80.0 if i <= 25 else 10.0 + 5 * (i - 26)) for i in ends}
            p = os.path.join(d, "dump.txt")
            write_dump(p, [(0, [(i, arc_state(start[i], 3.0)) for i in ends]),
                           (50, [(i, arc_state(ends[i], 3.0)) for i in ends])])
            sel = lambda **kw: [t["particle"] for t in
                                particle_tracks([("r", [p])], bj, **kw)["runs"][0]["tracks"]]
            # 20 of the 25 reaching ids, at positions round(linspace(0, 24, 20)) of the id list
            expect = [1 + int(i) for i in np.round(np.linspace(0, 24, 20))]
            self.assertEqual(len(set(expect)), 20)
            self.assertEqual(sel(), expect)
            self.assertEqual(sel(), expect)                      # reproducible
            a, b = sel(seed=7), sel(seed=7)
            self.assertEqual(a, b)
            self.assertEqual(len(set(a)), 20)
            self.assertTrue(set(a) <= set(range(1, 26)))
            # more wanted than reach 90: all 25, then by span 26 (75), 27 (55), 28 (35)
            self.assertEqual(sel(n=28), list(range(1, 29)))
            self.assertEqual(sel(n=26), list(range(1, 27)))
            r = particle_tracks([("r", [p])], bj, n=30)["runs"][0]
            self.assertEqual(r["tracks_reaching"], 25)
            spans = {t["particle"]: t["theta_span_deg"] for t in r["tracks"]}
            np.testing.assert_allclose([spans[i] for i in (26, 27, 28, 29, 30)],
                                       [75, 55, 35, 15, 5], atol=1e-8)


class EmptySnapshot(unittest.TestCase):
    def test_empty_snapshot_splits_tracks(self):
        # Steps 0, 10, 20 with the only particle absent at 10 (no atoms at all): two tracks.
        with tempfile.TemporaryDirectory() as d:
            bj = os.path.join(d, "bend.json")
            fx.write_bend_json(bj, BEND)
            p = os.path.join(d, "dump.txt")
            write_dump(p, [(0, [(5, arc_state(40.0, 2.0))]), (10, []),
                           (20, [(5, arc_state(41.0, 2.0))])])
            r = particle_tracks([("r", [p])], bj)["runs"][0]
            self.assertEqual((r["snapshots"], r["tracks_total"]), (3, 2))
            self.assertEqual([t["step"] for t in r["tracks"]], [[0], [20]])


class OwnBends(unittest.TestCase):
    def test_each_case_uses_its_own_bend(self):
        # A particle on the axis of a bend of R' = 0.3 m at 100 deg: (R' sin 100, R' (1 - cos 100))
        # = (0.2954, 0.3521) m; with that case's bend.json its theta is 100 deg, and the 90-deg
        # elbow case beside it gets its own default reach angle (90 = its bend angle).
        with tempfile.TemporaryDirectory() as d:
            cases = {}
            for name, bend in (("wide", fx.default_bend(R=0.3)),
                               ("elbow", fx.default_bend(angle=90.0))):
                case = os.path.join(d, name)
                os.makedirs(os.path.join(case, "geometry"))
                os.makedirs(os.path.join(case, "dem"))
                fx.write_bend_json(os.path.join(case, "geometry", "bend.json"), bend)
                cases[name] = case
            t = math.radians(100.0)
            write_dump(os.path.join(cases["wide"], "dem", "particles_0.txt"),
                       [(0, [(1, [0.3 * math.sin(t), 0.3 * (1 - math.cos(t)), 0, 1, 0, 0])])])
            write_dump(os.path.join(cases["elbow"], "dem", "particles_0.txt"),
                       [(0, [(1, arc_state(45.0, 1.0))])])
            res = particle_tracks([("wide", cases["wide"]), ("elbow", cases["elbow"])])
            wide, elbow = res["runs"]
            self.assertAlmostEqual(wide["tracks"][0]["theta_deg"][0], 100.0)
            self.assertEqual((wide["reach_deg"], elbow["reach_deg"]), (90.0, 90.0))
            self.assertEqual((wide["tracks_reaching"], elbow["tracks_reaching"]), (1, 0))
            self.assertEqual(elbow["bend_angle_deg"], 90.0)
            write_tracks(res, d, "both")
            self.assertTrue(os.path.isfile(os.path.join(d, "both.png")))


class RealDump(unittest.TestCase):
    def test_fixture_dump(self):
        # fixtures/README.md: particles at (0.1002, 0.0004, 0) and (0.0002, 0.1004, 0) m, both
        # v = (1, 2, 0) m/s, step 20. On a bend of R = 0.13325 m: theta = atan2(x, R - y) =
        # 37.02 and 0.35 deg (as in test_particles); one snapshot -> one 1-point track each.
        with tempfile.TemporaryDirectory() as d:
            bj = os.path.join(d, "bend.json")
            fx.write_bend_json(bj, fx.default_bend(R=0.13325))
            res = particle_tracks([("fixture", [REAL_DUMP])], bj)
            r = res["runs"][0]
            self.assertEqual((r["snapshots"], r["tracks_total"], r["tracks_reaching"]), (1, 2, 0))
            t = by_particle(r)
            self.assertEqual(t[(1, 0)]["step"], [20])
            self.assertAlmostEqual(t[(1, 0)]["theta_deg"][0],
                                   math.degrees(math.atan2(0.1002, 0.13325 - 0.0004)))
            self.assertAlmostEqual(t[(1, 0)]["theta_deg"][0], 37.02, places=2)
            self.assertAlmostEqual(t[(2, 0)]["theta_deg"][0], 0.35, places=2)
            np.testing.assert_allclose([t[k]["speed_m_s"][0] for k in t], math.sqrt(5.0))
            write_tracks(res, d, "fx")
            self.assertTrue(os.path.isfile(os.path.join(d, "fx.png")))


class Command(unittest.TestCase):
    def test_case_dir_and_errors(self):
        bindir = os.environ.get("ERODEM_BIN")
        tool = os.path.join(bindir or "", "erodem-tracks")
        if not bindir or not os.path.isfile(tool):
            self.skipTest("ERODEM_BIN with erodem-tracks not set")
        with tempfile.TemporaryDirectory() as d:
            case = os.path.join(d, "case")
            for sub in ("geometry", "dem", "logs"):
                os.makedirs(os.path.join(case, sub))
            fx.write_bend_json(os.path.join(case, "geometry", "bend.json"), BEND)
            with open(os.path.join(case, "logs", "dem.json"), "w") as f:
                f.write('{"stage": "dem", "dt_s": 2e-6}\n')
            for k in range(3):
                write_dump(os.path.join(case, "dem", f"particles_{k * 10}.txt"),
                           [(k * 10, [(7, arc_state(100.0 + k, 4.0))])])
            out = os.path.join(d, "out")
            r = subprocess.run([tool, "--run", "case", case, "--out", out, "-q"],
                               capture_output=True, text=True, timeout=120)
            self.assertEqual(r.returncode, 0, r.stderr)
            _, c = read_csv_table(os.path.join(out, "tracks.csv"))
            np.testing.assert_allclose(c["time_s"], [0.0, 2e-5, 4e-5])      # step * 2e-6 s
            np.testing.assert_allclose(c["theta_deg"], [100, 101, 102], atol=1e-8)
            self.assertEqual(c["run"], ["case"] * 3)
            r = subprocess.run([tool, "--run", "case", case, "--out", out, "--n", "0"],
                               capture_output=True, text=True, timeout=120)
            self.assertEqual(r.returncode, 2)
            self.assertEqual(r.stderr.strip(),
                             "erodem-tracks: error: number of tracks = 0 must be a positive "
                             "integer")
            bad = os.path.join(d, "bad.txt")
            with open(bad, "w") as f:
                f.write("ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1\nITEM: BOX BOUNDS ff ff ff\n"
                        "0 1\n0 1\n0 1\nITEM: ATOMS x y z vx vy vz\n0 0 0 1 1 1\n")
            r = subprocess.run([tool, "--bend", os.path.join(case, "geometry", "bend.json"),
                                "--run", "x", bad, "--out", out], capture_output=True, text=True,
                               timeout=120)
            self.assertEqual(r.returncode, 2)
            self.assertEqual(len(r.stderr.strip().splitlines()), 1)
            self.assertIn("bad.txt:9: dump lacks column(s) id", r.stderr)
            r = subprocess.run([tool, "--run", "x", bad, "--out", out], capture_output=True,
                               text=True, timeout=120)
            self.assertIn("dump files need --bend BEND_JSON", r.stderr)
            with self.assertRaisesRegex(PostError, "no particle dumps dem/particles_"):
                particle_tracks([("x", d)])


if __name__ == "__main__":
    unittest.main()
