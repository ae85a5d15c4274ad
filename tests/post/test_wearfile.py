"""Parsing of the `fix wear/siem` CSV (format in docs/post.md) and joining of several files."""

import os
import tempfile
import unittest

import numpy as np

import fixtures as fx
from erodem.post import PostError
from erodem.post.wearfile import assemble, read_run, read_wear_csv

HEADER = fx.HEADER


def two_triangles():
    c = np.array([[0.0, -0.02, 0.01], [0.01, -0.02, 0.0]])
    n = np.array([[0.0, 1.0, 0.0], [0.0, 1.0, 0.0]])
    return c, n, np.array([2e-6, 3e-6]), np.array([1e-15, 0.0])


class Parse(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.d = self.tmp.name

    def tearDown(self):
        self.tmp.cleanup()

    def path(self, name):
        return os.path.join(self.d, name)

    def write(self, name, text):
        with open(self.path(name), "w") as f:
            f.write(text)
        return self.path(name)

    def test_good_file(self):
        c, n, a, w = two_triangles()
        fx.write_wear_csv(self.path("w.csv"), c, n, a, w, t0=1.0, t1=3.5, rho=2700.0, mesh="bend")
        r = read_wear_csv(self.path("w.csv"))
        self.assertEqual(len(r), 2)
        self.assertEqual(r.window_start, 1.0)
        self.assertEqual(r.window_end, 3.5)
        self.assertEqual(r.duration, 2.5)
        self.assertEqual(r.wall_density, 2700.0)
        self.assertEqual(r.mesh[0], "bend")
        np.testing.assert_array_equal(r.tri, [0, 1])
        np.testing.assert_allclose(r.centroid, c)
        np.testing.assert_allclose(r.area, a)
        np.testing.assert_allclose(r.W, w)
        np.testing.assert_array_equal(r.impacts, [1, 0])
        self.assertAlmostEqual(r.total_volume_rate, 1e-15 / 2.5, delta=1e-30)
        self.assertEqual(r.meta["flow_pressure_Pa"], "1000000000.0")

    def test_missing_column_is_named(self):
        c, n, a, w = two_triangles()
        cols = [x for x in HEADER.split(",") if x != "W_m3"]
        fx.write_wear_csv(self.path("w.csv"), c, n, a, w, columns=cols)
        with self.assertRaises(PostError) as e:
            read_wear_csv(self.path("w.csv"))
        msg = str(e.exception)
        self.assertIn("W_m3", msg)
        self.assertIn("w.csv", msg)
        self.assertEqual(len(msg.splitlines()), 1)

    def test_missing_window_is_named(self):
        p = self.write("w.csv", "# window_end_s = 2\n" + HEADER + "\n" + ",".join(["1"] * 13)
                       + "\n")
        with self.assertRaisesRegex(PostError, "window_start_s"):
            read_wear_csv(p)

    def test_empty_window(self):
        p = self.write("w.csv", "# window_start_s = 2\n# window_end_s = 2\n" + HEADER + "\n"
                       + ",".join(["1"] * 13) + "\n")
        with self.assertRaisesRegex(PostError, "window_end_s = 2.0 must be greater"):
            read_wear_csv(p)

    def test_bad_number_names_line_and_column(self):
        row = ["0", "0", "0", "0", "0", "1", "0", "abc", "0", "0", "0", "0", "0"]
        p = self.write("w.csv", "# window_start_s = 0\n# window_end_s = 1\n" + HEADER + "\n"
                       + ",".join(row) + "\n")
        with self.assertRaisesRegex(PostError, r"w\.csv:4: area_m2 = 'abc' is not a number"):
            read_wear_csv(p)

    def test_wrong_field_count(self):
        p = self.write("w.csv", "# window_start_s = 0\n# window_end_s = 1\n" + HEADER + "\n1,2,3\n")
        with self.assertRaisesRegex(PostError, "3 fields, the header has 13"):
            read_wear_csv(p)

    def test_non_positive_area_and_negative_volume(self):
        c, n, a, w = two_triangles()
        fx.write_wear_csv(self.path("a.csv"), c, n, np.array([1e-6, 0.0]), w)
        with self.assertRaisesRegex(PostError, "area_m2 = 0.0 must be positive"):
            read_wear_csv(self.path("a.csv"))
        fx.write_wear_csv(self.path("w.csv"), c, n, a, np.array([1e-15, -1e-16]))
        with self.assertRaisesRegex(PostError, "W_m3 = -1e-16 must not be negative"):
            read_wear_csv(self.path("w.csv"))

    def test_no_header_no_rows_no_file(self):
        p = self.write("h.csv", "# window_start_s = 0\n")
        with self.assertRaisesRegex(PostError, "no header row"):
            read_wear_csv(p)
        p = self.write("r.csv", "# window_start_s = 0\n# window_end_s = 1\n" + HEADER + "\n")
        with self.assertRaisesRegex(PostError, "no triangle rows"):
            read_wear_csv(p)
        with self.assertRaisesRegex(PostError, "cannot read wear file"):
            read_wear_csv(self.path("missing.csv"))

    def test_nan_rates_allowed_without_density(self):
        row = "0,0,0,0,0,1,0,1e-6,4e-6,1e-15,1,nan,nan"
        p = self.write("w.csv", "# window_start_s = 0\n# window_end_s = 1\n"
                       "# wall_density_kg_m3 = nan\n" + HEADER + "\n" + row + "\n")
        r = read_wear_csv(p)
        self.assertTrue(np.isnan(r.wall_density))
        self.assertEqual(r.W[0], 1e-15)


    def test_the_fix_writers_layout(self):
        # The comment block exactly as liggghts_plugins/fix_wear_siem.cpp write_mesh_file()
        # writes it (incl. a '# units:' line with '=' signs and 'nan' wall density).
        text = ("# erodem wear/siem: shear impact energy wear (docs/model.md eqs. 27-28)\n"
                "# mesh = bendwall\n# window_start_s = 0.5\n# window_end_s = 1.5\n"
                "# flow_pressure_Pa = 1e+09\n# k = 4\n# wall_density_kg_m3 = nan\n"
                "# time = 1.5\n# step = 150000\n"
                "# units: tri = global triangle id (STL order); c = centroid [m]; n = unit normal; "
                "W = E_shear/(k p) [m3]; rate = W/(area (window_end - window_start)) [m/s]; "
                "mass_rate = wall_density * rate [kg/(m2 s)]\n" + HEADER + "\n"
                "0,0.1,0.2,0.3,0,0,1,2e-06,8e-06,2e-15,3,1e-09,nan\n"
                "1,0.1,0.2,0.4,0,0,1,2e-06,0,0,0,0,nan\n")
        r = read_wear_csv(self.write("w.csv", text))
        self.assertEqual(r.mesh[0], "bendwall")
        self.assertEqual(r.duration, 1.0)
        self.assertTrue(np.isnan(r.wall_density))
        np.testing.assert_array_equal(r.impacts, [3, 0])
        np.testing.assert_allclose(r.centroid[1], [0.1, 0.2, 0.4])
        self.assertAlmostEqual(r.total_volume_rate, 2e-15, delta=1e-30)

    def test_empty_window_skipped_only_when_asked(self):
        from erodem.post.wearfile import read_run
        c, n, a, w = two_triangles()
        fx.write_wear_csv(self.path("w0.csv"), c, n, a, 0 * w, t0=1.0, t1=1.0)
        fx.write_wear_csv(self.path("w1.csv"), c, n, a, w, t0=1.0, t1=2.0)
        paths = [self.path("w0.csv"), self.path("w1.csv")]
        with self.assertRaisesRegex(PostError, "must be greater"):
            read_run(paths)
        total, subs = read_run(paths, skip_empty_windows=True)
        self.assertEqual((total.duration, subs), (1.0, []))


class Assemble(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.d = self.tmp.name
        self.c, self.n, self.a, _ = two_triangles()

    def tearDown(self):
        self.tmp.cleanup()

    def wear(self, name, W, t0, t1, mesh="bend"):
        p = os.path.join(self.d, name)
        fx.write_wear_csv(p, self.c, self.n, self.a, np.asarray(W, float), t0=t0, t1=t1, mesh=mesh)
        return read_wear_csv(p)

    def test_disjoint_sub_windows_sum(self):
        total, subs = assemble([self.wear("b.csv", [3e-15, 1e-15], 2, 3),
                                self.wear("a.csv", [1e-15, 0.0], 1, 2)])
        self.assertEqual(len(subs), 2)
        self.assertEqual(subs[0].window_start, 1)   # sorted by time
        np.testing.assert_allclose(total.W, [4e-15, 1e-15])
        self.assertEqual(total.duration, 2)
        self.assertAlmostEqual(total.total_volume_rate, 5e-15 / 2, delta=1e-30)

    def test_cumulative_files_are_differenced(self):
        total, subs = assemble([self.wear("a.csv", [1e-15, 0.0], 1, 2),
                                self.wear("b.csv", [4e-15, 1e-15], 1, 3)])
        np.testing.assert_allclose(total.W, [4e-15, 1e-15])
        self.assertEqual(total.duration, 2)
        np.testing.assert_allclose(subs[1].W, [3e-15, 1e-15])
        self.assertEqual((subs[1].window_start, subs[1].window_end), (2, 3))

    def test_meshes_of_one_window_are_concatenated(self):
        total, subs = assemble([self.wear("a.csv", [1e-15, 0.0], 1, 2, mesh="bend"),
                                self.wear("b.csv", [2e-15, 0.0], 1, 2, mesh="inlet")])
        self.assertEqual(subs, [])
        self.assertEqual(len(total), 4)
        self.assertAlmostEqual(total.total_volume_rate, 3e-15, delta=1e-30)

    def test_overlapping_windows_rejected(self):
        with self.assertRaisesRegex(PostError, "overlap"):
            assemble([self.wear("a.csv", [1e-15, 0.0], 1, 3), self.wear("b.csv", [1e-15, 0], 2, 4)])

    def test_duplicate_mesh_rejected(self):
        with self.assertRaisesRegex(PostError, "mesh 'bend' appears twice"):
            assemble([self.wear("a.csv", [1e-15, 0.0], 1, 2), self.wear("b.csv", [1e-15, 0], 1, 2)])

    def test_shrinking_cumulative_rejected(self):
        with self.assertRaisesRegex(PostError, "W decreases"):
            assemble([self.wear("a.csv", [2e-15, 0.0], 1, 2), self.wear("b.csv", [1e-15, 0], 1, 3)])


def prepend(path, line):
    with open(path) as f:
        text = f.read()
    with open(path, "w") as f:
        f.write(line + "\n" + text)


class SchemaLine(unittest.TestCase):
    """Version 2 of the fix's wear CSV starts with `# schema: erodem.wear_siem.triangles 2`; a file
    without the line is version 1 (the committed results); the layout is otherwise the same."""

    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.v1 = os.path.join(self.tmp.name, "v1.csv")
        self.v2 = os.path.join(self.tmp.name, "v2.csv")
        c, n, a, w = two_triangles()
        for p in (self.v1, self.v2):
            fx.write_wear_csv(p, c, n, a, w, t0=1.0, t1=3.5, rho=2700.0, mesh="bend")

    def tearDown(self):
        self.tmp.cleanup()

    def test_version_2_reads_as_version_1(self):
        prepend(self.v2, "# schema: erodem.wear_siem.triangles 2")
        a, b = read_wear_csv(self.v1), read_wear_csv(self.v2)
        for attr in ("tri", "centroid", "area", "W", "impacts", "E_shear"):
            np.testing.assert_array_equal(getattr(a, attr), getattr(b, attr), attr)
        self.assertEqual((a.window_start, a.window_end, a.wall_density, a.meta),
                         (b.window_start, b.window_end, b.wall_density, b.meta))
        prepend(self.v1, "# schema: erodem.wear_siem.triangles 1")
        self.assertEqual(len(read_wear_csv(self.v1)), 2)

    def test_a_run_may_mix_versions(self):
        # cumulative files of one run, the earlier one version 1, the later one version 2
        c, n, a, w = two_triangles()
        fx.write_wear_csv(self.v1, c, n, a, 0.5 * w, t0=1.0, t1=2.0, rho=2700.0, mesh="bend")
        prepend(self.v2, "# schema: erodem.wear_siem.triangles 2")
        total, subs = read_run([self.v1, self.v2])
        np.testing.assert_allclose(total.W, w)
        np.testing.assert_allclose(subs[1].W, 0.5 * w)
        self.assertEqual((subs[1].window_start, subs[1].window_end), (2.0, 3.5))

    def test_unknown_schema_is_refused_naming_the_file(self):
        prepend(self.v2, "# schema: erodem.wear_siem.impacts 2")
        with self.assertRaisesRegex(PostError, r"v2\.csv:1: schema 'erodem.wear_siem.impacts' is "
                                               r"not 'erodem.wear_siem.triangles'"):
            read_wear_csv(self.v2)

    def test_newer_version_is_refused(self):
        prepend(self.v2, "# schema: erodem.wear_siem.triangles 3")
        with self.assertRaisesRegex(PostError, r"v2\.csv:1: erodem.wear_siem.triangles version 3 "
                                               r"is not one this erodem reads \(1 to 2\)"):
            read_wear_csv(self.v2)

    def test_malformed_schema_line(self):
        prepend(self.v2, "# schema: erodem.wear_siem.triangles")
        with self.assertRaisesRegex(PostError, r"v2\.csv:1: schema line .* is not "
                                               r"'# schema: erodem.wear_siem.triangles VERSION'"):
            read_wear_csv(self.v2)


if __name__ == "__main__":
    unittest.main()
