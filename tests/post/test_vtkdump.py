"""LIGGGHTS mesh dumps (legacy VTK POLYDATA with cell fields) binned like the wear CSV.

The dump is written here with VTK's own writer from the fixture mesh; a depth field d per
triangle must give the same bins as a CSV with W = d * area (docs/post.md, "kind depth").
"""

import os
import tempfile
import unittest

import numpy as np

import fixtures as fx
from erodem.post import PostError
from erodem.post.binning import profile
from erodem_gas.bend import BendGeometry
from require import require_module

vtk = require_module("vtk", "python3-vtk9")          # in scripts/install-deps.sh
numpy_to_vtk = require_module("vtk.util.numpy_support", "python3-vtk9").numpy_to_vtk


def write_dump(path, vertices, fields):
    pts = vtk.vtkPoints()
    pts.SetDataTypeToDouble()   # ASCII: ~1e-9 relative; LIGGGHTS writes float (~1e-4 on areas)
    polys = vtk.vtkCellArray()
    for tri in vertices:
        ids = [pts.InsertNextPoint(*p) for p in tri]
        polys.InsertNextCell(3, ids)
    poly = vtk.vtkPolyData()
    poly.SetPoints(pts)
    poly.SetPolys(polys)
    for name, values in fields.items():
        arr = numpy_to_vtk(np.asarray(values, float), deep=True)
        arr.SetName(name)
        poly.GetCellData().AddArray(arr)
    w = vtk.vtkPolyDataWriter()
    w.SetFileName(path)
    w.SetInputData(poly)
    w.Write()


class VtkDump(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.bend = fx.default_bend(L_in=0.1, L_out=0.1)
        self.m = fx.wall_mesh(self.bend, n_theta=60, n_phi=24, n_leg=2)
        self.c, _, self.a = fx.triangle_props(self.m["vertices"])
        theta = np.where(self.m["part"] == "bend", self.m["coord"], 0.0)
        self.depth = 1e-9 * (1.0 + theta / 180.0)              # m accumulated over the window
        self.vtk = os.path.join(self.tmp.name, "finnie_1000.vtk")
        write_dump(self.vtk, self.m["vertices"], {"wear": self.depth, "other": 0 * self.depth})

    def tearDown(self):
        self.tmp.cleanup()

    def test_depth_field_bins_like_the_csv(self):
        from erodem.post.vtkdump import read_vtk_dump
        w = read_vtk_dump(self.vtk, "wear", "depth", (1.0, 5.0), 2700.0)
        np.testing.assert_allclose(w.area, self.a, rtol=1e-7)
        np.testing.assert_allclose(w.W, self.depth * self.a, rtol=1e-7)
        bend = BendGeometry.from_dict(self.bend)
        p = profile(w, bend)
        # Depth 1e-9 (1 + theta/180) m over 4 s: every bin rate = 2.5e-10 (1 + theta_mid/180).
        mid = np.arange(60) * 3.0 + 1.5
        np.testing.assert_allclose(p.extrados.rate, 2.5e-10 * (1 + mid / 180), rtol=1e-7)
        ref = profile(fx.make_wear(self.c, self.a, self.depth * self.a, 1.0, 5.0), bend)
        np.testing.assert_allclose(p.wall.rate, ref.wall.rate, rtol=1e-7)

    def test_post_files_with_a_dump(self):
        from erodem.post.post import post_files, read_csv_table
        bj = os.path.join(self.tmp.name, "bend.json")
        fx.write_bend_json(bj, self.bend)
        out = os.path.join(self.tmp.name, "post")
        s = post_files([self.vtk], bj, out, vtk_field="wear", window=(0.0, 2.0),
                       wall_density=2700.0)
        _, cols = read_csv_table(os.path.join(out, "wear_vs_angle.csv"))
        mid = np.arange(60) * 3.0 + 1.5
        np.testing.assert_allclose(cols["extrados_rate_m_s"], 5e-10 * (1 + mid / 180), rtol=1e-7)
        self.assertAlmostEqual(s["total_wear_rate_m3_s"] / np.sum(self.depth * self.a / 2.0), 1,
                               places=7)
        self.assertAlmostEqual(s["total_wear_rate_kg_s"] / s["total_wear_rate_m3_s"], 2700.0)

    def test_errors(self):
        from erodem.post.post import read_any
        from erodem.post.vtkdump import read_vtk_dump
        with self.assertRaisesRegex(PostError, "no cell field 'wearr'; fields: wear, other"):
            read_vtk_dump(self.vtk, "wearr", "depth", (0.0, 1.0))
        with self.assertRaisesRegex(PostError, "needs the accumulation window"):
            read_vtk_dump(self.vtk, "wear", "depth", None)
        with self.assertRaisesRegex(PostError, "kind 'area' unknown; valid: depth, volume"):
            read_vtk_dump(self.vtk, "wear", "area", (0.0, 1.0))
        with self.assertRaisesRegex(PostError, "--vtk-field NAME is required"):
            read_any([self.vtk])
        with self.assertRaisesRegex(PostError, "one VTK dump per run"):
            read_any([self.vtk, self.vtk], vtk_field="wear", window=(0, 1))


if __name__ == "__main__":
    unittest.main()
