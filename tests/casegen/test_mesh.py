"""mesh stage: blockMesh + checkMesh of every template and R/D, cell count, STL = OpenFOAM wall,
bend.json against the template, mesh volume and wall y+ against hand formulas."""
import json
import math
import os
import re
import shutil
import unittest

import numpy as np

from casegen_util import TEMPLATES, foam_header_count, new_case, read_text, read_toml, run_cli

from erodem_gas.bend import Bend  # (analytic pipe surface)
from erodem_gas.polymesh import PolyMesh, read_stl_vertices

COARSE = "mesh.scale=0.35"
# blockMesh places face-interior points by interpolating the (exact) arc edges; on the bend this
# leaves them inside the torus by ~0.24 % of r for 15-degree block layers, ~0.04 % for the default
# 6 degrees (measured, scales with the layer angle squared). Tolerance: 0.1 % of r.
SURFACE_TOL = 1e-3


def polygon_area(r, n):
    """Area of the regular n-gon inscribed in a circle of radius r (the O-grid's wall section)."""
    return 0.5 * n * r * r * math.sin(2 * math.pi / n)


class MeshCase:
    """One meshed case, shared by the checks on it."""

    def __init__(self, template, *sets):
        self.dir = new_case(template, *sets)
        self.run = run_cli("run", self.dir, "--until", "mesh")
        self.toml = read_toml(os.path.join(self.dir, "case.toml"))
        g = self.toml["geometry"]
        self.bend = Bend(g["diameter"], g["r_over_d"] * g["diameter"], g["bend_angle"],
                         g["inlet_length"], g["outlet_length"], tuple(g["gravity"]))

    def cleanup(self):
        shutil.rmtree(self.dir)


class AllTemplatesMesh(unittest.TestCase):
    """Every template and the paper's three R/D values generate and pass checkMesh (coarse)."""

    VARIANTS = [("ubend", "geometry.r_over_d=1.5"), ("ubend", "geometry.r_over_d=2.5"),
                ("ubend", "geometry.r_over_d=3.25"), ("elbow90",),
                ("ubend", "geometry.bend_angle=45", "geometry.r_over_d=0.8")]

    @classmethod
    def setUpClass(cls):
        cls.cases = [MeshCase(v[0], COARSE, *v[1:]) for v in cls.VARIANTS]

    @classmethod
    def tearDownClass(cls):
        for c in cls.cases:
            c.cleanup()

    def test_check_mesh_ok(self):
        for c in self.cases:
            self.assertEqual(c.run.returncode, 0, c.run.stdout + c.run.stderr)
            self.assertIn("Mesh OK.", read_text(os.path.join(c.dir, "logs", "checkMesh.log")))
            # the count the generator plans (and prints) is the one blockMesh makes
            summary = json.loads(read_text(os.path.join(c.dir, "logs", "mesh.json")))
            n = foam_header_count(os.path.join(c.dir, "foam", "constant", "polyMesh", "owner"),
                                  "nCells")
            self.assertEqual(summary["planned_cells"], n)

    def test_patch_names(self):
        for c in self.cases:
            mesh = PolyMesh(os.path.join(c.dir, "foam"))
            self.assertEqual(sorted(mesh.boundary), ["inlet", "outlet", "walls"])
            self.assertEqual(mesh.boundary["walls"][0], "wall")

    def test_volume_is_polygon_area_times_axis_length(self):
        # Pappus: a section whose centroid is on the axis sweeps A * (axis length); the wall
        # section is the inscribed polygon of cells_around sides; the 0.1 % allows the bend's
        # interpolated face points (SURFACE_TOL).
        for c in self.cases:
            b = c.bend
            n_around = 4 * round(32 * 0.35 / 4)
            length = b.inlet_length + b.outlet_length + b.radius * math.radians(b.angle_deg)
            expected = polygon_area(b.diameter / 2, n_around) * length
            mesh = json.loads(read_text(os.path.join(c.dir, "logs", "mesh.json")))
            self.assertAlmostEqual(mesh["checkmesh"]["volume_m3"] / expected, 1.0, delta=2e-3,
                                   msg=c.dir)

    def test_stl_wall_is_the_openfoam_wall(self):
        for c in self.cases:
            mesh = PolyMesh(os.path.join(c.dir, "foam"))
            for stem, patch in (("wall", "walls"), ("inlet", "inlet"), ("outlet", "outlet")):
                stl = read_stl_vertices(os.path.join(c.dir, "geometry", f"{stem}.stl"))
                ids = sorted({i for f in mesh.patch_faces(patch) for i in f})
                foam_pts = mesh.points[ids]
                # same point sets: every STL vertex is an OpenFOAM patch point and vice versa
                key = lambda p: tuple(np.round(p / 1e-10).astype(np.int64))
                self.assertEqual({key(p) for p in stl}, {key(p) for p in foam_pts}, stem)
                # same surface: the triangle areas add up to the OpenFOAM face areas
                self.assertAlmostEqual(stl_area(stl) / faces_area(mesh, patch), 1.0, places=9)

    def test_stl_normals_point_out_of_the_gas(self):
        for c in self.cases:
            tri = read_stl_vertices(os.path.join(c.dir, "geometry", "wall.stl")).reshape(-1, 3, 3)
            n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
            n /= np.linalg.norm(n, axis=1)[:, None]
            centre = tri.mean(axis=1)
            step = 1e-3 * c.bend.diameter
            self.assertTrue(np.all(c.bend.distance_to_axis(centre + step * n) >
                                   c.bend.distance_to_axis(centre)))
            bj = json.loads(read_text(os.path.join(c.dir, "geometry", "bend.json")))
            for stem in ("inlet", "outlet"):
                tri = read_stl_vertices(os.path.join(c.dir, "geometry", f"{stem}.stl"))
                tri = tri.reshape(-1, 3, 3)
                n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
                self.assertTrue(np.all(n @ np.array(bj[f"{stem}_normal"]) > 0), stem)

    def test_wall_on_analytic_pipe_surface(self):
        for c in self.cases:
            stl = read_stl_vertices(os.path.join(c.dir, "geometry", "wall.stl"))
            r = c.bend.diameter / 2
            dev = c.bend.distance_to_axis(stl) / r - 1.0
            self.assertLess(np.abs(dev).max(), SURFACE_TOL, c.dir)

    def test_inlet_outlet_discs(self):
        for c in self.cases:
            b, r = c.bend, c.bend.diameter / 2
            bj = json.loads(read_text(os.path.join(c.dir, "geometry", "bend.json")))
            for stem in ("inlet", "outlet"):
                pts = read_stl_vertices(os.path.join(c.dir, "geometry", f"{stem}.stl"))
                centre, normal = np.array(bj[f"{stem}_centre"]), np.array(bj[f"{stem}_normal"])
                self.assertLess(np.abs((pts - centre) @ normal).max(), 1e-9 * b.diameter)
                self.assertLess(np.linalg.norm(pts - centre, axis=1).max(), r * (1 + 1e-8))  # 10 digits in blockMeshDict

    def test_bend_json_matches_template(self):
        for c in self.cases:
            g = c.toml["geometry"]
            bj = json.loads(read_text(os.path.join(c.dir, "geometry", "bend.json")))
            self.assertEqual(bj, json.loads(read_text(os.path.join(
                c.dir, "foam", "constant", "erodem_bend.json"))))
            d, big_r, a = g["diameter"], g["r_over_d"] * g["diameter"], g["bend_angle"]
            self.assertEqual(bj["units"]["length"], "m")
            self.assertAlmostEqual(bj["diameter"], d)
            self.assertAlmostEqual(bj["bend_radius"], big_r)
            self.assertAlmostEqual(bj["bend_angle"], a)
            self.assertEqual(bj["gravity"], g["gravity"])
            np.testing.assert_allclose(bj["centre"], [0, big_r, 0], atol=1e-12)
            np.testing.assert_allclose(bj["plane_normal"], [0, 0, 1])
            # end of the arc (hand geometry): C + R (sin a, -cos a, 0), tangent (cos a, sin a, 0)
            ar = math.radians(a)
            end = np.array([big_r * math.sin(ar), big_r * (1 - math.cos(ar)), 0])
            tan = np.array([math.cos(ar), math.sin(ar), 0])
            np.testing.assert_allclose(bj["end_point"], end, atol=1e-12)
            np.testing.assert_allclose(bj["end_tangent"], tan, atol=1e-12)
            np.testing.assert_allclose(bj["inlet_centre"], [-g["inlet_length"], 0, 0])
            np.testing.assert_allclose(bj["outlet_centre"], end + g["outlet_length"] * tan,
                                       atol=1e-12)

    def test_transport_properties_has_rho_and_nu(self):
        for c in self.cases:
            text = read_text(os.path.join(c.dir, "foam", "constant", "transportProperties"))
            gas = c.toml["gas"]
            value = lambda name: float(re.search(r"(?m)^" + name + r"\s+\[[-\d ]+\]\s+([^;]+);",
                                                 text).group(1))
            nu, rho = value("nu"), value("rho")
            self.assertAlmostEqual(rho, gas["density"])
            self.assertAlmostEqual(nu, gas["viscosity"] / gas["density"], delta=1e-9 * nu)  # 10 digits


def stl_area(v):
    t = v.reshape(-1, 3, 3)
    return 0.5 * np.linalg.norm(np.cross(t[:, 1] - t[:, 0], t[:, 2] - t[:, 0]), axis=1).sum()


def faces_area(mesh, patch):
    total = 0.0
    for f in mesh.patch_faces(patch):
        p = mesh.points[f]
        total += 0.5 * np.linalg.norm(sum(np.cross(p[i], p[(i + 1) % len(p)])
                                          for i in range(len(p))))
    return total


class DefaultUbendMesh(unittest.TestCase):
    """Full-size default U-bend: cell count near the paper's 48,600 and wall y+ near 30."""

    @classmethod
    def setUpClass(cls):
        cls.case = MeshCase("ubend")

    @classmethod
    def tearDownClass(cls):
        cls.case.cleanup()

    def test_cell_count(self):
        self.assertEqual(self.case.run.returncode, 0, self.case.run.stderr)
        n = foam_header_count(os.path.join(self.case.dir, "foam", "constant", "polyMesh",
                                           "owner"), "nCells")
        self.assertGreaterEqual(n, 45000)
        self.assertLessEqual(n, 55000)

    def test_first_cell_y_plus(self):
        # y+ of the wall-cell centres of the generated mesh, with the Blasius friction velocity
        # computed here by hand: Re = rho U D / mu = 1.225 * 30.48 * 0.041 / 1.7894e-5 = 85,551;
        # f = 0.316 Re^-0.25 = 0.018478; u_tau = U sqrt(f / 8) = 1.4648 m/s.
        u_tau, nu = 1.4648, 1.7894e-5 / 1.225
        mesh = PolyMesh(os.path.join(self.case.dir, "foam"))
        poly = os.path.join(self.case.dir, "foam", "constant", "polyMesh")
        owner = read_owner(os.path.join(poly, "owner"))
        neighbour = read_owner(os.path.join(poly, "neighbour"))
        _, start, n = mesh.boundary["walls"]
        cells = owner[start:start + n]
        centres = cell_centres(mesh, owner, neighbour, cells)
        # wall distance as OpenFOAM's wall functions see it: from the cell centre to the plane
        # of its wall face (the wall is the polygon through the points on the circle)
        y = np.empty(n)
        for i, f in enumerate(mesh.patch_faces("walls")):
            p = mesh.points[f]
            normal = np.cross(p[2] - p[0], p[3] - p[1])
            y[i] = abs((centres[i] - p.mean(axis=0)) @ normal) / np.linalg.norm(normal)
        y_plus = y * u_tau / nu
        print(f"wall-cell y+ min {y_plus.min():.1f} mean {y_plus.mean():.1f} max {y_plus.max():.1f}")
        self.assertGreater(y_plus.min(), 20)
        self.assertLess(y_plus.max(), 45)
        self.assertAlmostEqual(y_plus.mean(), 30, delta=3)
        summary = json.loads(read_text(os.path.join(self.case.dir, "logs", "mesh.json")))
        self.assertAlmostEqual(summary["u_tau_blasius_m_per_s"], u_tau, delta=1e-4)


def read_owner(path):
    """Cell labels of an ASCII owner or neighbour file."""
    text = read_text(path)
    body = text[text.index("(", text.index("}")) + 1:text.rindex(")")]
    return np.array(body.split(), dtype=int)


def cell_centres(mesh, owner, neighbour, cells):
    """Mean of the cell's vertices (hexahedra) for the given cells."""
    want = set(int(c) for c in cells)
    pts = {c: set() for c in want}
    for cell_of_face in (owner, neighbour):
        for fi, c in enumerate(cell_of_face):
            if int(c) in want:
                pts[int(c)].update(mesh.faces[fi])
    return np.array([mesh.points[sorted(pts[int(c)])].mean(axis=0) for c in cells])


if __name__ == "__main__":
    unittest.main()
