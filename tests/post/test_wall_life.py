"""Wall life (erodem.post.wall_life) on synthetic wear fields with known rates (hand values).

A flat plate of equal triangles (centroids on a 1 mm grid, 1 mm2 each) stands for the wall: the
patch average of a uniform field is the field; a linear field's disc average is its centre value
(symmetry); a hot spot of known rate sets the shortest life t = allowed_loss x thickness / rate.
The statistical check draws Poisson impact counts per batch from known mean rates and asks that
the one-sided 95 % bootstrap lower bound lie below the true life in at least 90 % of 200 synthetic
runs (nominal 95 %; a test at 95 % itself would fail a correct code by chance too often), while
its median stays above half the true life.
"""
import json
import math
import os
import subprocess
import tempfile
import unittest

import numpy as np

import fixtures as fx
from erodem.post.post import post_files
from erodem_gas.bend import BendGeometry
from require import require_module, require_tools

from erodem.post.errors import PostError
from erodem.post.wall_life import patch_rates, patches, wall_life

PITCH = 1e-3           # m
AREA = 1e-6            # m2 per triangle


def plate(n=30):
    x, y = np.meshgrid(np.arange(n) * PITCH, np.arange(n) * PITCH, indexing="ij")
    c = np.column_stack([x.ravel(), y.ravel(), np.zeros(n * n)])
    return c, np.full(n * n, AREA)


class Deterministic(unittest.TestCase):
    def test_uniform_rate_gives_the_hand_life_on_every_patch(self):
        c, a = plate()
        rate = 2e-12                          # m/s
        T, B = 0.1, 4                         # s per batch, batches
        W = np.full((B, len(a)), rate * AREA * T)
        res = wall_life(c, a, W, T, 3e-3, allowed_loss=0.5, patch_radius_m=2.5e-3)
        expected = 0.5 * 3e-3 / rate          # 7.5e8 s
        np.testing.assert_allclose(res.patch_life_s, expected, rtol=1e-12)
        self.assertAlmostEqual(res.life_s / expected, 1.0, places=12)
        self.assertEqual(res.refused, "")
        self.assertAlmostEqual(res.hot_rel_se, 0.0, places=12)
        self.assertAlmostEqual(res.lower_bound_s / expected, 1.0, places=12)

    def test_mass_scale_divides_the_life(self):
        c, a = plate(10)
        W = np.full((3, len(a)), 1e-18)
        one = wall_life(c, a, W, 0.1, 1e-3)
        three = wall_life(c, a, W, 0.1, 1e-3, mass_scale=3.0)
        self.assertAlmostEqual(one.life_s / three.life_s, 3.0, places=12)

    def test_linear_field_patch_average_is_the_centre_value(self):
        c, a = plate()
        rate = 1e-12 * (1 + 10 * c[:, 0] / (30 * PITCH))
        flat, off = patches(c, 3.2e-3)
        r = patch_rates(rate * AREA * 1.0, a, 1.0, flat, off)
        centre = 15 * 30 + 15                 # an interior triangle
        self.assertAlmostEqual(r[centre] / rate[centre], 1.0, places=12)

    def test_hot_spot_is_found_with_its_rate(self):
        c, a = plate()
        rate = np.full(len(a), 1e-13)
        hot = 12 * 30 + 20
        near = np.linalg.norm(c - c[hot], axis=1) <= 2.0e-3
        rate[near] = 5e-12                    # a uniform disc of 13 triangles
        W = np.tile(rate * AREA * 0.2, (5, 1))
        res = wall_life(c, a, W, 0.2, 2e-3, allowed_loss=1.0, patch_radius_m=1.5e-3)
        self.assertEqual(res.hot_spot, hot)   # the disc's centre has a patch entirely inside it
        self.assertAlmostEqual(res.hot_rate_m_s / 5e-12, 1.0, places=12)
        self.assertAlmostEqual(res.life_s / (2e-3 / 5e-12), 1.0, places=12)


class Statistical(unittest.TestCase):
    def test_lower_bound_covers_the_true_life(self):
        c, a = plate(20)
        n = len(a)
        hot = 10 * 20 + 10
        d = np.linalg.norm(c - c[hot], axis=1)
        # Impacts per triangle per batch (mean) and the removed volume of one impact.
        lam = 2.0 + 60.0 * np.exp(-(d / 2e-3) ** 2)
        w_imp, T, B, R = 1e-18, 0.05, 10, 2.5e-3
        flat, off = patches(c, R)
        true_rate = patch_rates(lam * w_imp / T, a, 1.0, flat, off)
        true_life = 1e-3 / true_rate.max()
        rng = np.random.default_rng(7)
        covered, bounds = 0, []
        runs = 200
        for _ in range(runs):
            counts = rng.poisson(lam, size=(B, n))
            res = wall_life(c, a, counts * w_imp, T, 1e-3, allowed_loss=1.0, patch_radius_m=R,
                            replicates=200, seed=int(rng.integers(1 << 30)))
            self.assertEqual(res.refused, "")
            covered += res.lower_bound_s <= true_life
            bounds.append(res.lower_bound_s / true_life)
        self.assertGreaterEqual(covered / runs, 0.90)
        self.assertGreater(float(np.median(bounds)), 0.5)

    def test_refuses_a_noisy_hot_spot(self):
        c, a = plate(10)
        rng = np.random.default_rng(3)
        W = rng.poisson(0.05, size=(4, len(a))) * 1e-18   # a handful of impacts in all
        res = wall_life(c, a, W, 0.1, 1e-3, patch_radius_m=0.4e-3)  # one-triangle patches
        self.assertNotEqual(res.refused, "")
        self.assertTrue(math.isnan(res.life_s))
        self.assertIn("relative s.e.", res.refused)


class NoWear(unittest.TestCase):
    def test_a_wall_without_wear_gets_no_life_and_says_why(self):
        c, a = plate(5)
        res = wall_life(c, a, np.zeros((3, len(a))), 0.1, 1e-3)
        self.assertTrue(math.isnan(res.life_s))
        self.assertIn("no wear recorded", res.refused)
        self.assertEqual(res.hot_spot, -1)


class BadInput(unittest.TestCase):
    def setUp(self):
        self.c, self.a = plate(5)
        self.W = np.full((2, len(self.a)), 1e-18)

    def test_thickness_must_be_positive(self):
        for t in (0.0, -1e-3, float("nan")):
            with self.assertRaisesRegex(PostError, "thickness"):
                wall_life(self.c, self.a, self.W, 0.1, t)

    def test_allowed_loss_in_zero_one(self):
        for loss in (0.0, 1.5, -0.1):
            with self.assertRaisesRegex(PostError, "allowed loss"):
                wall_life(self.c, self.a, self.W, 0.1, 1e-3, allowed_loss=loss)

    def test_no_wear_data(self):
        with self.assertRaisesRegex(PostError, "no wear data"):
            wall_life(self.c, self.a, np.zeros((0, len(self.a))), 0.1, 1e-3)
        with self.assertRaisesRegex(PostError, "no wear data"):
            wall_life(np.zeros((0, 3)), np.zeros(0), np.zeros((2, 0)), 0.1, 1e-3)


class EndToEnd(unittest.TestCase):
    """erodem-post --wall-thickness on three equal sub-window files of a U-bend wall with a uniform
    background and a hot spot on the extrados near theta = 35 deg: the life is the hand value
    0.5 x 3 mm / hot rate, found in the bend on the extrados."""

    HOT_RATE, BACKGROUND = 4e-10, 1e-12   # m/s

    def make_case(self, d):
        bend = fx.default_bend()
        bj = os.path.join(d, "bend.json")
        fx.write_bend_json(bj, bend)
        m = fx.wall_mesh(bend)
        c, n, a = fx.triangle_props(m["vertices"])
        loc = BendGeometry.from_json(bj).locate(c)
        hot = ((loc.part == 1) & (np.abs(loc.bend_angle_deg - 35) < 4)
               & (np.abs(loc.circumferential_angle_deg) < 15))
        self.assertGreater(hot.sum(), 0)
        rate = np.where(hot, self.HOT_RATE, self.BACKGROUND)
        files = []
        for k in range(3):
            f = os.path.join(d, f"wear_{k}.csv")
            fx.write_wear_csv(f, c, n, a, rate * a * 0.5, t0=1.0 + 0.5 * k, t1=1.5 + 0.5 * k)
            files.append(f)
        return bj, files

    def test_life_and_hot_spot(self):
        with tempfile.TemporaryDirectory() as d:
            bj, files = self.make_case(d)
            # Patches of one triangle (radius below the facet spacing): the hot rate is exact.
            s = post_files(files, bj, os.path.join(d, "post"), wall_thickness=3e-3,
                           patch_radius=1e-4)
            life = s["wall_life"]
            self.assertEqual(life["refused"], "")
            self.assertAlmostEqual(life["life_s"] / (0.5 * 3e-3 / self.HOT_RATE), 1.0, places=9)
            self.assertEqual(life["hot_spot"]["part"], "bend")
            self.assertLess(abs(life["hot_spot"]["bend_angle_deg"] - 35), 4)
            self.assertLess(abs(life["hot_spot"]["circumferential_angle_deg"]), 15)
            self.assertTrue(life["kind"].startswith("relative"))
            with open(os.path.join(d, "post", "wall_life.json")) as f:
                self.assertEqual(json.load(f)["life_s"], life["life_s"])
            self.assertTrue(os.path.isfile(os.path.join(d, "post", "wall_life.csv")))

    def write_stl(self, path, vertices):
        with open(path, "w") as f:
            f.write("solid wall\n")
            for tri in vertices:
                f.write("  facet normal 0 0 1\n    outer loop\n")
                for p in tri:
                    f.write("      vertex {:.12e} {:.12e} {:.12e}\n".format(*p))
                f.write("    endloop\n  endfacet\n")
            f.write("endsolid wall\n")

    def test_life_map_png_and_vtk_cell_field(self):
        """wall_life.vtk holds the wall mesh with one cell per triangle, its life the CSV's
        patch life, NaN where no wear, and hot_spot = 1 on exactly the hot triangle; the PNG is
        drawn. A wall mesh of another geometry is refused by name, the life still written."""
        vtk = require_module("vtk", "python3-vtk9")
        from vtk.util.numpy_support import vtk_to_numpy
        from erodem.post.post import read_csv_table
        with tempfile.TemporaryDirectory() as d:
            bj, files = self.make_case(d)
            m = fx.wall_mesh(fx.default_bend())
            stl = os.path.join(d, "wall.stl")
            self.write_stl(stl, m["vertices"])
            out = os.path.join(d, "post")
            s = post_files(files, bj, out, wall_thickness=3e-3, wall_stl=stl)
            self.assertEqual(s["wall_life"]["map"]["vtk"], "wall_life.vtk")
            with open(os.path.join(out, "wall_life_map.png"), "rb") as f:
                self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
            r = vtk.vtkPolyDataReader()
            r.SetFileName(os.path.join(out, "wall_life.vtk"))
            r.ReadAllScalarsOn()
            r.Update()
            poly = r.GetOutput()
            self.assertEqual(poly.GetNumberOfCells(), len(m["vertices"]))
            cd = poly.GetCellData()
            life = vtk_to_numpy(cd.GetArray("life_s"))
            log_life = vtk_to_numpy(cd.GetArray("log10_life_s"))
            hot = vtk_to_numpy(cd.GetArray("hot_spot"))
            _, t = read_csv_table(os.path.join(out, "wall_life.csv"))
            order = np.argsort(t["tri"])
            np.testing.assert_allclose(life, t["patch_life_s"][order], rtol=1e-9)
            ok = np.isfinite(life)
            np.testing.assert_allclose(log_life[ok], np.log10(life[ok]), rtol=1e-12)
            self.assertEqual(int(hot.sum()), 1)
            self.assertEqual(int(np.argmax(hot)), s["wall_life"]["hot_spot"]["triangle"])
            self.assertAlmostEqual(float(np.nanmin(life)), s["wall_life"]["life_s"], places=3)
            # points of cell k are the STL triangle k
            pts = vtk_to_numpy(poly.GetPoints().GetData()).reshape(-1, 3, 3)
            np.testing.assert_allclose(pts, m["vertices"], atol=1e-12)
            # the life at every patch radius of the sweep, the default one among them
            sweep = {x["patch_radius_m"]: x for x in s["wall_life"]["patch_size_sweep"]}
            self.assertEqual(sweep[5e-3]["life_s"], s["wall_life"]["life_s"])
            other = fx.wall_mesh(fx.default_bend(R=0.041 * 1.5))
            self.write_stl(stl, other["vertices"])
            s = post_files(files, bj, out, wall_thickness=3e-3, wall_stl=stl)
            self.assertIn("not the run's wall mesh", s["wall_life"]["map"]["note"])
            self.assertIsNotNone(s["wall_life"]["life_s"])

    def test_command_line_and_bad_thickness(self):
        require_tools("erodem-post")
        tool = os.path.join(os.environ["ERODEM_BIN"], "erodem-post")
        with tempfile.TemporaryDirectory() as d:
            bj, files = self.make_case(d)
            r = subprocess.run([tool, "--bend", bj, "--out", os.path.join(d, "post"),
                                "--wall-thickness", "3e-3", "--patch-radius", "1e-4"] + files,
                               capture_output=True, text=True)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn("wall life (relative)", r.stdout)
            r = subprocess.run([tool, "--bend", bj, "--out", os.path.join(d, "post"),
                                "--wall-thickness", "0"] + files, capture_output=True, text=True)
            self.assertEqual(r.returncode, 2)
            self.assertIn("thickness = 0.0 m must be > 0", r.stderr)


if __name__ == "__main__":
    unittest.main()
