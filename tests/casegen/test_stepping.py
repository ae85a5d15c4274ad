"""dem.stepping of erodem-case: the dem stage's script for `multirate` against a hand calculation of
the contact step (t_c = pi / sqrt(k/m - (eta/2m)^2), eta from e: docs/model.md eq. 9) and the
free-flight step built from it, and the default (`fixed`) script unchanged."""
import math
import re
import unittest

from erodem.case import dem_script, params

BEND = {"inlet_normal": [0.0, -1.0, 0.0], "outlet_normal": [0.0, -1.0, 0.0], "diameter": 0.041}
BOUNDS = ([-0.1, -0.1, -0.1], [0.1, 1.0, 0.1])


def case(**sets):
    raw = {}
    for key, value in sets.items():
        sec, name = key.split("__")
        raw.setdefault(sec, {})[name] = value
    return params.validate(raw, "test")


def lines(text, start):
    return [l for l in text.splitlines() if l.startswith(start)]


def hand_contact_step(v):
    # 150 um quartz sand (2650 kg/m3), k_n = 2100 N/m, e = 0.8, particle-wall m_eff = m
    m = v["particles.density"] * math.pi * v["particles.diameter"] ** 3 / 6
    ln_e = math.log(v["dem.restitution"])
    eta = 2 * math.sqrt(m * v["dem.kn"]) * (-ln_e) / math.sqrt(math.pi ** 2 + ln_e ** 2)
    tc = math.pi / math.sqrt(v["dem.kn"] / m - (eta / (2 * m)) ** 2)
    return tc / v["dem.steps_per_contact"]


class Stepping(unittest.TestCase):
    def test_fixed_is_the_default(self):
        v = case()
        self.assertEqual(v["dem.stepping"], "fixed")
        text = dem_script.build(v, BEND, BOUNDS)
        self.assertEqual(lines(text, "fix integr"), ["fix integr all nve/sphere"])
        self.assertEqual(lines(text, "pair_style"),
                         ["pair_style gran model hooke/stiffness tangential history"])
        self.assertIn(f"every {v['dem.gas_every']}", lines(text, "fix gas")[0])
        self.assertTrue(lines(text, "neighbor ")[0].startswith(f"neighbor {v['dem.skin']:g} "))

    def test_multirate_script(self):
        v = case(dem__stepping="multirate", dem__free_flight_step=2e-5)
        dt_c = hand_contact_step(v)
        n = round(2e-5 / dt_c)
        self.assertEqual(n, 213)  # 2e-5 s / 9.406e-8 s
        text = dem_script.build(v, BEND, BOUNDS)
        self.assertEqual(lines(text, "fix integr"),
                         [f"fix integr all multirate wall walls substeps {n}   # docs/fix_multirate.md"])
        self.assertEqual(lines(text, "pair_style"),
                         ["pair_style none   # dem.stepping multirate: no particle-particle contacts"])
        self.assertEqual(lines(text, "pair_coeff"), [])
        dt = float(re.match(r"variable dt +equal (\S+)", lines(text, "variable dt ")[0]).group(1))
        self.assertAlmostEqual(dt / (n * dt_c), 1.0, places=9)
        self.assertIn("every 1", lines(text, "fix gas")[0])
        # skin: 8 free-flight reaches at the gas bulk velocity (30.48 m/s x 2.0036e-5 s x 8 = 4.9 mm)
        skin = float(lines(text, "neighbor ")[0].split()[1])
        self.assertAlmostEqual(skin, 8 * 30.48 * dt, places=6)
        self.assertGreater(skin, v["dem.skin"])

    def test_bad_stepping_refused(self):
        with self.assertRaises(params.CaseError) as e:
            case(dem__stepping="adaptive")
        self.assertIn("dem.stepping", str(e.exception))


if __name__ == "__main__":
    unittest.main()
