"""Peak finder on synthetic binned curves with known peaks (rules in erodem/post/peaks.py)."""

import unittest

import numpy as np

from erodem.post.peaks import find_peaks, smooth121

MID = np.arange(60) * 3.0 + 1.5        # centres of 3-degree bins over a 180-degree bend
BIN = 3.0


def gauss(mu, h, sigma):
    return h * np.exp(-0.5 * ((MID - mu) / sigma) ** 2)


class Peaks(unittest.TestCase):
    def test_three_zones_of_the_paper(self):
        # The paper's zones (docs/model.md, finding 1): 35, 105, 173 deg, zone 1 > zone 2 > zone 3.
        y = 1e-11 + gauss(35, 3e-10, 6) + gauss(105, 2e-10, 8) + gauss(173, 1e-10, 5)
        found = find_peaks(MID, y)
        self.assertEqual(len(found), 3)
        for pk, (mu, h) in zip(found, ((35, 3e-10), (105, 2e-10), (173, 1e-10))):
            self.assertLessEqual(abs(pk.x - mu), BIN, f"peak {pk.rank} at {pk.x}, expected {mu}")
            self.assertAlmostEqual(pk.value / (h + 1e-11), 1.0, delta=0.05)
        self.assertEqual([p.rank for p in found], [1, 2, 3])

    def test_order_is_by_height_not_by_angle(self):
        y = gauss(35, 1.0, 6) + gauss(105, 3.0, 8) + gauss(173, 2.0, 5)
        found = find_peaks(MID, y)
        self.assertEqual([round(p.x / BIN) for p in found],
                         [round(x / BIN) for x in (103.5, 172.5, 34.5)])
        self.assertGreater(found[0].value, found[1].value)
        self.assertGreater(found[1].value, found[2].value)

    def test_noise_is_not_a_peak(self):
        # One zone plus +-1 % bin-to-bin noise: the wiggles are far below 5 % prominence.
        rng = np.random.default_rng(7)
        y = (gauss(60, 1.0, 8) + 0.1) * (1 + 0.01 * rng.standard_normal(len(MID)))
        found = find_peaks(MID, y)
        self.assertEqual(len(found), 1)
        self.assertLessEqual(abs(found[0].x - 60), BIN)

    def test_minimum_separation(self):
        # Two bumps 9 deg apart (< 15): only the higher one; with separation 6 both.
        y = gauss(60, 1.0, 2) + gauss(69, 0.8, 2)
        self.assertEqual(len(find_peaks(MID, y)), 1)
        self.assertLessEqual(abs(find_peaks(MID, y)[0].x - 60), BIN)
        self.assertEqual(len(find_peaks(MID, y, min_separation=6.0)), 2)

    def test_peak_at_the_bend_outlet(self):
        # Wear rising to the last bin (zone 3 ends at 180 deg): the last bin is a peak.
        y = gauss(35, 2.0, 6) + np.where(MID > 150, (MID - 150) / 30.0, 0.0)
        found = find_peaks(MID, y)
        self.assertEqual(len(found), 2)
        self.assertEqual(found[1].x, 178.5)
        # Prominence: height minus the lowest point between it and the higher zone-1 peak.
        s = smooth121(y)
        self.assertAlmostEqual(found[1].prominence, s[-1] - np.min(s[12:]), places=12)

    def test_prominence_threshold(self):
        # A shoulder of 3 % of the maximum is dropped at the 5 % default, kept at 1 %.
        y = gauss(40, 1.0, 5) + gauss(120, 0.03, 5)
        self.assertEqual(len(find_peaks(MID, y)), 1)
        self.assertEqual(len(find_peaks(MID, y, min_prominence=0.01)), 2)

    def test_no_wear_and_empty_bins(self):
        self.assertEqual(find_peaks(MID, np.zeros(60)), [])
        y = gauss(90, 1.0, 6)
        y[::7] = np.nan                                 # empty bins count as zero
        self.assertLessEqual(abs(find_peaks(MID, y)[0].x - 90), BIN)

    def test_smoothing_kernel(self):
        # 1-2-1 kernel by hand: s0 = (2*0 + 4)/3, s1 = (0 + 8 + 0)/4, s2 = (4 + 0 + 0)/4, s3 = 0.
        np.testing.assert_allclose(smooth121([0.0, 4.0, 0.0, 0.0]), [4 / 3, 2.0, 1.0, 0.0])


if __name__ == "__main__":
    unittest.main()
