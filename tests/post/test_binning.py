"""Binning of synthetic wear with known answers (definitions in docs/post.md).

Each triangle gets W = rate * area * window from a prescribed rate field, so the expected bin
rate is the area-weighted mean of that field over the triangles of the bin, computed here from the
fixture's own cell labels (theta, phi of the cell a triangle was built in), not from the
geometry module under test.
"""

import math
import unittest

import numpy as np

import fixtures as fx
from erodem.post import PostError
from erodem.post.binning import bin_edges, profile
from erodem_gas.bend import BendGeometry

RHO = 2700.0   # aluminium, docs/model.md Table 1
T0, T1 = 1.0, 3.0


def setup_mesh(angle=180.0, n_theta=60, n_phi=24, n_leg=5):
    bend = fx.default_bend(R=0.13325, angle=angle, D=0.041, L_in=0.2, L_out=0.2)
    m = fx.wall_mesh(bend, n_theta=n_theta, n_phi=n_phi, n_leg=n_leg)
    c, _, a = fx.triangle_props(m["vertices"])
    return BendGeometry.from_dict(bend), m, c, a


class Edges(unittest.TestCase):
    def test_edges(self):
        np.testing.assert_allclose(bin_edges(0, 180, 3)[:3], [0, 3, 6])
        self.assertEqual(len(bin_edges(0, 180, 3)), 61)
        np.testing.assert_allclose(bin_edges(0, 10, 3), [0, 3, 6, 9, 10])   # short last bin
        with self.assertRaisesRegex(PostError, "must be a positive number"):
            bin_edges(0, 180, 0)


class Uniform(unittest.TestCase):
    def test_uniform_wear_gives_a_flat_curve_equal_to_the_rate(self):
        bend, m, c, a = setup_mesh()
        r0 = 2.5e-10                                   # m/s everywhere
        p = profile(fx.make_wear(c, a, r0 * a * (T1 - T0), T0, T1, RHO), bend)
        for curve in (p.extrados, p.wall, p.inlet, p.outlet, p.inlet_extrados, p.outlet_extrados):
            np.testing.assert_allclose(curve.rate, r0, rtol=1e-12)
            np.testing.assert_allclose(curve.mass_rate, RHO * r0, rtol=1e-12)
        self.assertEqual(len(p.extrados.rate), 60)     # 3-degree bins over 180 deg
        self.assertAlmostEqual(p.total_volume_rate / (r0 * a.sum()), 1.0, places=12)
        self.assertAlmostEqual(p.total_mass_rate / (RHO * r0 * a.sum()), 1.0, places=12)
        bend_area = a[m["part"] == "bend"].sum()
        self.assertAlmostEqual(p.bend_volume_rate / (r0 * bend_area), 1.0, places=12)
        # Every triangle is in exactly one bin of the bend or of a leg.
        self.assertEqual(p.wall.count.sum() + p.inlet.count.sum() + p.outlet.count.sum(), len(a))
        np.testing.assert_allclose(p.map_rate, r0, rtol=1e-12)
        # Leg bins: default length = pipe diameter, laid out from the bend start/end.
        self.assertAlmostEqual(p.leg_bin_m, 0.041)
        self.assertAlmostEqual(p.inlet.edges[-1], 0.0)
        self.assertAlmostEqual(p.inlet.edges[-2], -0.041)
        self.assertAlmostEqual(p.inlet.edges[0], -0.2)


class SingleTriangle(unittest.TestCase):
    def test_one_triangle_lands_in_exactly_one_bin(self):
        # One triangle on the extrados at theta = 40 deg (R = 0.13325 m, pipe radius 0.0205 m):
        # area 1e-6 m2, W = 3e-15 m3, window 2 s -> 3e-15 / (1e-6 * 2) = 1.5e-9 m/s in the bin
        # [39, 42) deg, NaN (no triangle) elsewhere.
        R, a_pipe, th = 0.13325, 0.0205, math.radians(40.0)
        p_ext = np.array([0.0, R, 0.0]) + (R + a_pipe) * np.array([math.sin(th), -math.cos(th), 0])
        bend = BendGeometry.from_dict(fx.default_bend(R=R, D=2 * a_pipe))
        prof = profile(fx.make_wear([p_ext], [1e-6], [3e-15], 1.0, 3.0, RHO), bend)
        ok = np.isfinite(prof.extrados.rate)
        self.assertEqual(int(ok.sum()), 1)
        self.assertEqual(int(np.argmax(ok)), 13)       # [39, 42)
        self.assertAlmostEqual(prof.extrados.rate[13], 1.5e-9, delta=1e-24)
        self.assertAlmostEqual(prof.extrados.mass_rate[13], RHO * 1.5e-9, delta=1e-20)
        self.assertAlmostEqual(prof.wall.rate[13], 1.5e-9, delta=1e-24)
        self.assertAlmostEqual(prof.total_volume_rate, 1.5e-15, delta=1e-30)

    def test_one_worn_triangle_in_a_full_mesh(self):
        bend, m, c, a = setup_mesh()
        W = np.zeros(len(a))
        k = int(np.argmax((m["part"] == "bend") & (np.abs(m["coord"] - 100.5) < 1e-9)
                          & (np.abs(m["phi_deg"] - 7.5) < 1e-9)))
        W[k] = 4e-15
        p = profile(fx.make_wear(c, a, W, T0, T1, RHO), bend)
        in_bin = (m["part"] == "bend") & (m["coord"] > 99) & (m["coord"] < 102)
        ext = in_bin & (np.abs(m["phi_deg"]) < 15)
        expect = np.zeros(60)
        expect[33] = 4e-15 / (a[ext].sum() * (T1 - T0))
        np.testing.assert_allclose(p.extrados.rate, expect, rtol=1e-12, atol=0)
        self.assertAlmostEqual(p.wall.rate[33] / (4e-15 / (a[in_bin].sum() * 2.0)), 1.0, places=12)


class Patterns(unittest.TestCase):
    def test_rate_linear_in_theta_and_peaked_in_phi(self):
        # rate = k theta (1 + cos(phi)): 3-deg cells = 3-deg bins, 15-deg phi cells; the band
        # |phi| <= 15 holds exactly the cells centred at +-7.5 deg.
        bend, m, c, a = setup_mesh()
        k = 1e-12                                      # m/s per deg
        theta = np.where(m["part"] == "bend", m["coord"], 0.0)
        rate = k * theta * (1.0 + np.cos(np.radians(m["phi_deg"])))
        p = profile(fx.make_wear(c, a, rate * a * 2.0, 0.0, 2.0, RHO), bend)
        mid = np.arange(60) * 3.0 + 1.5
        # In the band every triangle has 1 + cos(7.5 deg): no area weighting left.
        np.testing.assert_allclose(p.extrados.rate, k * mid * (1 + math.cos(math.radians(7.5))),
                                   rtol=1e-12)
        # Whole circumference: area-weighted mean of (1 + cos phi) over one ring of cells.
        ring = (m["part"] == "bend") & (np.abs(m["coord"] - 1.5) < 1e-9)
        w = np.sum(a[ring] * (1 + np.cos(np.radians(m["phi_deg"][ring])))) / a[ring].sum()
        np.testing.assert_allclose(p.wall.rate, k * mid * w, rtol=1e-9)
        self.assertGreater(w, 1.0)                     # the outer half has more area (torus)

    def test_band_width_option(self):
        bend, m, c, a = setup_mesh()
        rate = np.where(np.abs(m["phi_deg"]) < 10, 1e-10, 0.0)
        rate = np.where(m["part"] == "bend", rate, 0.0)
        p30 = profile(fx.make_wear(c, a, rate * a, 0.0, 1.0, RHO), bend, band_deg=30.0)
        p60 = profile(fx.make_wear(c, a, rate * a, 0.0, 1.0, RHO), bend, band_deg=60.0)
        np.testing.assert_allclose(p30.extrados.rate, 1e-10, rtol=1e-12)
        # With |phi| <= 30 the cells at +-22.5 (no wear) join: the expected area-weighted mean.
        ring = (m["part"] == "bend") & (np.abs(m["coord"] - 1.5) < 1e-9)
        sel, worn = ring & (np.abs(m["phi_deg"]) < 30), ring & (np.abs(m["phi_deg"]) < 10)
        np.testing.assert_allclose(p60.extrados.rate, 1e-10 * a[worn].sum() / a[sel].sum(),
                                   rtol=1e-9)
        with self.assertRaisesRegex(PostError, "extrados band"):
            profile(fx.make_wear(c, a, rate * a, 0.0, 1.0, RHO), bend, band_deg=0.0)


class BatchMeans(unittest.TestCase):
    def test_two_sub_windows(self):
        # Two equal windows with uniform rates r1, r2: mean (r1 + r2) / 2, standard error
        # std([r1, r2], ddof=1) / sqrt(2) = |r1 - r2| / 2.
        bend, m, c, a = setup_mesh(n_theta=30, n_phi=12, n_leg=2)
        r1, r2 = 1e-10, 3e-10
        w1 = fx.make_wear(c, a, r1 * a, 0.0, 1.0, RHO)
        w2 = fx.make_wear(c, a, r2 * a, 1.0, 2.0, RHO)
        from erodem.post.wearfile import assemble
        total, subs = assemble([w1, w2])
        p = profile(total, bend, subs, bin_deg=6.0, leg_bin_m=0.1)   # leg cells are 0.1 m
        np.testing.assert_allclose(p.extrados.rate, 2e-10, rtol=1e-12)
        np.testing.assert_allclose(p.extrados.rate_sem, 1e-10, rtol=1e-9)
        np.testing.assert_allclose(p.inlet.rate_sem, 1e-10, rtol=1e-9)
        self.assertEqual(p.extrados.n_windows, 2)
        self.assertAlmostEqual(p.total_volume_rate_sem / (1e-10 * a.sum()), 1.0, places=9)


if __name__ == "__main__":
    unittest.main()
