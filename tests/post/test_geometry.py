"""The one bend geometry module (erodem_gas.bend), used by the mesh stage and the post-processing:
bend angle theta, circumferential angle phi and leg position of points with known answers, the
case-frame Bend that meshing uses, and the bend.json schema check.

Expected values are hand-computed from the definitions in docs/case_geometry.md (theta =
atan2((p-c).t0, (p-c).e0), 0 at the bend inlet; phi = 0 at the extrados, +90 on the +n side, 180
at the intrados), not from the code.
"""

import json
import math
import os
import tempfile
import unittest

import numpy as np

import fixtures as fx
from erodem_gas.bend import BEND, INLET, OUTLET, Bend, BendGeometry, read_bend_json
from erodem_gas.errors import BendError

R = 0.1     # bend radius, m
A = 0.02    # pipe radius, m


def ubend(angle=180.0):
    return BendGeometry.from_dict(fx.default_bend(R=R, angle=angle, D=2 * A, L_in=0.5, L_out=0.5))


class DefaultFrame(unittest.TestCase):
    def check(self, bend, p, part, theta=None, phi=None, axial=None):
        pt, th, ax, ph = bend.locate(np.array([p]))
        self.assertEqual(pt[0], part, f"part of {p}")
        if theta is not None:
            self.assertAlmostEqual(th[0], theta, places=9, msg=f"theta of {p}")
        if phi is not None:
            # +-180 are the same line (intrados); compare on the circle.
            self.assertAlmostEqual(math.cos(math.radians(ph[0] - phi)), 1.0, places=12,
                                   msg=f"phi of {p}: {ph[0]} vs {phi}")
        if axial is not None:
            self.assertAlmostEqual(ax[0], axial, places=12, msg=f"leg position of {p}")

    def test_bend_points(self):
        b = ubend()
        s45 = math.sqrt(0.5)
        # theta = 90: axis at (R, R, 0); the extrados is +x (away from c = (0, R, 0)).
        self.check(b, (R + A, R, 0.0), BEND, 90.0, 0.0)
        self.check(b, (R - A, R, 0.0), BEND, 90.0, 180.0)
        # theta = 45, top of the pipe (+z = +n): phi = +90; theta = 135 bottom: phi = -90.
        self.check(b, (R * s45, R - R * s45, A), BEND, 45.0, 90.0)
        self.check(b, (R * s45, R + R * s45, -A), BEND, 135.0, -90.0)
        # p = (0.05, 0, 0): p - c = (0.05, -0.1, 0) -> theta = atan(0.05 / 0.1) = 26.5650512 deg,
        # rho = 0.1118 > R so the point is on the extrados side in the bend plane: phi = 0.
        self.check(b, (0.05, 0.0, 0.0), BEND, math.degrees(math.atan(0.5)), 0.0)
        # theta = 180 (bend end of a U-bend): axis (0, 2R, 0), extrados +y.
        self.check(b, (0.0, 2 * R + A, 0.0), BEND, 180.0, 0.0)
        # The bend start plane x = 0 on the extrados belongs to the bend at theta = 0.
        self.check(b, (0.0, -A, 0.0), BEND, 0.0, 0.0)

    def test_legs_of_a_u_bend(self):
        b = ubend()
        # Inlet leg along +x ending at 0: extrados side is -y (e0), +z is phi = +90.
        self.check(b, (-0.3, -A, 0.0), INLET, phi=0.0, axial=-0.3)
        self.check(b, (-0.3, 0.0, A), INLET, phi=90.0, axial=-0.3)
        self.check(b, (-0.3, A, 0.0), INLET, phi=180.0, axial=-0.3)
        # Outlet leg: starts at (0, 2R, 0), runs along -x; extrados +y. It lies beside the
        # inlet leg (both at x < 0): the nearer leg axis decides.
        self.check(b, (-0.25, 2 * R + A, 0.0), OUTLET, phi=0.0, axial=0.25)
        self.check(b, (-0.25, 2 * R - A, 0.0), OUTLET, phi=180.0, axial=0.25)
        self.check(b, (-0.25, 2 * R, -A), OUTLET, phi=-90.0, axial=0.25)

    def test_legs_of_a_90_degree_elbow(self):
        b = ubend(angle=90.0)
        # Outlet: starts at (R, R, 0) along +y, extrados +x. Its theta would be
        # atan2(R + A, -(0.5)) = 159.1 deg > 90, so it is not bend.
        self.check(b, (R + A, R + 0.5, 0.0), OUTLET, phi=0.0, axial=0.5)
        self.check(b, (R, R + 0.2, A), OUTLET, phi=90.0, axial=0.2)
        self.check(b, (-0.4, 0.0, -A), INLET, phi=-90.0, axial=-0.4)
        # A bend point at theta = 60 deg, extrados: axis c + R (sin 60, -cos 60, 0).
        th = math.radians(60.0)
        e = np.array([math.sin(th), -math.cos(th), 0.0])
        self.check(b, np.array([0.0, R, 0.0]) + (R + A) * e, BEND, 60.0, 0.0)


class OtherFrames(unittest.TestCase):
    def test_inlet_along_z_hand_computed(self):
        # Inlet along +z ending at 0, centre (R, 0, 0): e0 = (-1, 0, 0), n = e0 x t0 = (0, 1, 0).
        # theta = 90: axis c + R t0 = (R, 0, R), extrados direction t0 = +z.
        b = BendGeometry.from_dict({"bend_radius": R, "bend_angle": 180.0,
                                    "centre": [R, 0, 0], "start_point": [0, 0, 0],
                                    "start_tangent": [0, 0, 1]})
        np.testing.assert_allclose(b.n, [0, 1, 0], atol=1e-15)
        part, th, ax, ph = b.locate(np.array([[R, 0.0, R + A],      # theta 90, extrados
                                              [0.0, A, 0.0],        # theta 0, +n side
                                              [-A, 0.0, -0.2],      # inlet leg, extrados
                                              # outlet: end (2R, 0, 0), e_end = +x: extrados
                                              [2 * R + A, 0.0, -0.3]]))
        np.testing.assert_array_equal(part, [BEND, BEND, INLET, OUTLET])
        np.testing.assert_allclose(th[:2], [90.0, 0.0], atol=1e-9)
        np.testing.assert_allclose(ph, [0.0, 90.0, 0.0, 0.0], atol=1e-9)
        np.testing.assert_allclose(ax[2:], [-0.2, 0.3], atol=1e-12)

    def test_rotated_and_shifted_bend_gives_the_same_coordinates(self):
        base = fx.default_bend(R=R, angle=180.0, D=2 * A, L_in=0.5, L_out=0.5)
        mesh = fx.wall_mesh(base, n_theta=12, n_phi=8, n_leg=3)
        pts = mesh["vertices"].mean(axis=1)
        Rm = fx.rotation([1.0, 2.0, -0.5], 73.0)
        shift = np.array([1.5, -2.0, 0.7])
        ref = BendGeometry.from_dict(base).locate(pts)
        moved = BendGeometry.from_dict(fx.transformed_bend(base, Rm, shift))
        rot = moved.locate(pts @ Rm.T + shift)
        np.testing.assert_array_equal(ref[0], rot[0])
        np.testing.assert_allclose(rot[1], ref[1], atol=1e-9)
        np.testing.assert_allclose(rot[2], ref[2], atol=1e-12)
        np.testing.assert_allclose(np.cos(np.radians(rot[3] - ref[3])), 1.0, atol=1e-12)

    def test_cell_labels_of_the_fixture_mesh(self):
        # Independent construction (fixtures.wall_mesh) vs computed coordinates: each triangle's
        # centroid lies within its (theta, phi) cell, on the part it was built for.
        base = fx.default_bend(R=R, angle=180.0, D=2 * A, L_in=0.5, L_out=0.5)
        m = fx.wall_mesh(base, n_theta=36, n_phi=12, n_leg=4)
        part, th, ax, ph = BendGeometry.from_dict(base).locate(m["vertices"].mean(axis=1))
        names = np.array(["inlet", "bend", "outlet"])
        np.testing.assert_array_equal(names[part], m["part"])
        bend = m["part"] == "bend"
        self.assertLess(np.max(np.abs(th[bend] - m["coord"][bend])), 2.5)      # cells 5 deg
        dphi = (ph - m["phi_deg"] + 180.0) % 360.0 - 180.0
        self.assertLess(np.max(np.abs(dphi)), 15.0)                           # cells 30 deg

    def test_agrees_with_the_bend_json_of_the_mesh_stage(self):
        cg = Bend(diameter=0.041, radius=0.041 * 3.25, angle_deg=180.0, inlet_length=0.82,
                  outlet_length=0.82, gravity=(0.0, 0.0, -9.81))
        b = BendGeometry.from_dict(cg.description(), source="erodem-case description")
        self.assertAlmostEqual(b.radius, 0.041 * 3.25)
        self.assertAlmostEqual(b.diameter, 0.041)
        self.assertAlmostEqual(b.inlet_length, 0.82)
        pts = np.random.default_rng(3).uniform(-0.3, 0.3, size=(200, 3)) + [0.0, 0.13, 0.0]
        part, th, _, _ = b.locate(pts)
        ref = cg.bend_angle_deg(pts)
        np.testing.assert_allclose(th, ref % 360.0, atol=1e-9)


class BadBendJson(unittest.TestCase):
    def test_missing_radius_names_the_key(self):
        with self.assertRaisesRegex(BendError, "bend_radius"):
            BendGeometry.from_dict({"bend_angle": 90.0})

    def test_missing_angle_names_the_key(self):
        with self.assertRaisesRegex(BendError, "bend_angle"):
            BendGeometry.from_dict({"bend_radius": 0.1})

    def test_non_positive_angle(self):
        with self.assertRaisesRegex(BendError, "bend angle.*positive"):
            BendGeometry.from_dict({"bend_radius": 0.1, "bend_angle": -90.0})

    def test_tangent_not_perpendicular(self):
        with self.assertRaisesRegex(BendError, "not perpendicular"):
            BendGeometry.from_dict({"bend_radius": 0.1, "bend_angle": 90.0,
                                    "centre": [0, 0.1, 0], "start_tangent": [1, 1, 0]})

    def test_centre_off_radius(self):
        with self.assertRaisesRegex(BendError, "differs from the bend radius"):
            BendGeometry.from_dict({"bend_radius": 0.1, "bend_angle": 90.0, "centre": [0, 0.2, 0]})

    def test_bad_vector(self):
        with self.assertRaisesRegex(BendError, "centre.*3-vector"):
            BendGeometry.from_dict({"bend_radius": 0.1, "bend_angle": 90.0, "centre": [0, 1]})

    def test_unreadable_and_invalid_json(self):
        with tempfile.TemporaryDirectory() as d:
            with self.assertRaisesRegex(BendError, "cannot read bend description"):
                BendGeometry.from_json(os.path.join(d, "nope.json"))
            p = os.path.join(d, "bad.json")
            with open(p, "w") as f:
                f.write("{not json")
            with self.assertRaisesRegex(BendError, "not valid JSON"):
                BendGeometry.from_json(p)


class CaseFrameBend(unittest.TestCase):
    """Bend (the case frame the mesh stage meshes): centre (0, R, 0), inlet along +x, n = +z."""

    def setUp(self):
        self.b = Bend(diameter=2 * A, radius=R, angle_deg=180.0, inlet_length=0.5,
                      outlet_length=0.5, gravity=(0.0, 0.0, -9.81))

    def test_section_points_at_hand_computed_places(self):
        s45 = math.sqrt(0.5)
        # (theta, phi) -> wall point: axis at (R sin theta, R - R cos theta, 0); phi = 0 points
        # away from the centre in the bend plane, +90 along +z, 180 toward the centre.
        cases = (((90.0, 0.0), (R + A, R, 0.0)), ((90.0, 180.0), (R - A, R, 0.0)),
                 ((45.0, 90.0), (R * s45, R - R * s45, A)),
                 ((135.0, -90.0), (R * s45, R + R * s45, -A)),
                 ((0.0, 0.0), (0.0, -A, 0.0)), ((180.0, 0.0), (0.0, 2 * R + A, 0.0)))
        for (theta, phi), expected in cases:
            p, t = self.b.axis_at_bend(math.radians(theta))
            q = Bend.section_point(p, t, math.radians(phi), A)
            np.testing.assert_allclose(q, expected, atol=1e-15, err_msg=f"theta {theta} phi {phi}")

    def test_angles_of_points_match_the_general_frame(self):
        s45 = math.sqrt(0.5)
        pts = np.array([(R + A, R, 0.0), (R - A, R, 0.0), (R * s45, R - R * s45, A),
                        (R * s45, R + R * s45, -A)])
        np.testing.assert_allclose(self.b.bend_angle_deg(pts), [90.0, 90.0, 45.0, 135.0],
                                   atol=1e-9)
        phi = self.b.circumferential_angle_deg(pts)
        np.testing.assert_allclose(np.cos(np.radians(phi - [0.0, 180.0, 90.0, -90.0])), 1.0,
                                   atol=1e-12)
        loc = BendGeometry.from_dict(self.b.description()).locate(pts)
        np.testing.assert_allclose(loc.bend_angle_deg, [90.0, 90.0, 45.0, 135.0], atol=1e-9)
        np.testing.assert_allclose(loc.circumferential_angle_deg, phi, atol=1e-9)


class BendJsonSchema(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.path = os.path.join(self.tmp.name, "bend.json")
        self.bend = Bend(diameter=0.041, radius=0.041 * 3.25, angle_deg=90.0, inlet_length=0.5,
                         outlet_length=0.5, gravity=(0.0, 0.0, -9.81))

    def tearDown(self):
        self.tmp.cleanup()

    def write(self, **changes):
        d = self.bend.description()
        for k, v in changes.items():
            if v is None:
                d.pop(k)
            else:
                d[k] = v
        with open(self.path, "w") as f:
            json.dump(d, f)

    def test_written_with_the_schema_and_read_back(self):
        self.bend.write_description(self.path)
        with open(self.path) as f:
            raw = json.load(f)
        self.assertEqual((raw["schema"], raw["schema_version"]), ("erodem.bend", 1))
        self.assertEqual(read_bend_json(self.path)["bend_angle"], 90.0)
        self.assertAlmostEqual(BendGeometry.from_json(self.path).radius, 0.041 * 3.25)

    def test_files_from_before_the_schema_key_are_version_1(self):
        for changes in ({"schema": None, "schema_version": None},
                        {"schema": "erodem-bend/1", "schema_version": None},
                        {"schema_version": None}):
            self.write(**changes)
            self.assertEqual(BendGeometry.from_json(self.path).angle_deg, 90.0, changes)

    def test_other_schema_is_refused_naming_the_file(self):
        self.write(schema="erodem.study")
        with self.assertRaisesRegex(BendError, f"{self.path}: schema 'erodem.study'.*erodem.bend"):
            read_bend_json(self.path)

    def test_newer_version_is_refused_naming_the_file(self):
        self.write(schema_version=2)
        with self.assertRaisesRegex(BendError, f"{self.path}: erodem.bend version 2 is newer"):
            BendGeometry.from_json(self.path)
        self.write(schema_version="1")
        with self.assertRaisesRegex(BendError, "schema_version '1' is not a positive integer"):
            read_bend_json(self.path)


if __name__ == "__main__":
    unittest.main()
