"""particles.shape / aspect_ratio / blockiness / drag of erodem-case: the half-axes of each shape
against the volume-equivalent closed form, and the dem stage's script for non-spheres in
LIGGGHTS-PUBLIC's superquadric syntax (the contact styles it names are built separately; the
whole run is checked after they land). References computed here:

  ellipsoid of the sphere's volume: 4/3 pi a^2 c = pi d^3 / 6 with c = r a  =>  a = d/2 r^(-1/3)
  superquadric volume (Jaklic, Leonardis & Solina 2000, eq. 2.60, written out here again):
  V = 2 a b c e1 e2 B(e1/2 + 1, e1) B(e2/2, e2/2), e = 2/n; cube-like n1 = n2 = n, a = b = c:
  bounding radius a 3^(1/2 - 1/n) (the body diagonal).
"""
import math
import os
import re
import unittest

from erodem.case import dem_script, params, particle_shape, stage_dem, study
from erodem.case.params import CaseError

HERE = os.path.dirname(os.path.abspath(__file__))
SHAPES_TOML = os.path.join(HERE, "..", "..", "cases", "ubend", "shapes.toml")
BEND = {"inlet_normal": [0.0, -1.0, 0.0], "outlet_normal": [0.0, -1.0, 0.0], "diameter": 0.041}
BOUNDS = ([-0.1, -0.1, -0.1], [0.1, 1.0, 0.1])


def case(**sets):
    raw = {}
    for key, value in sets.items():
        sec, name = key.split("__")
        raw.setdefault(sec, {})[name] = value
    return params.validate(raw, "test")


def jaklic_volume(a, b, c, n1, n2):
    e1, e2 = 2.0 / n1, 2.0 / n2
    beta = lambda x, y: math.gamma(x) * math.gamma(y) / math.gamma(x + y)
    return 2 * a * b * c * e1 * e2 * beta(e1 / 2 + 1, e1) * beta(e2 / 2, e2 / 2)


def line(text, start):
    return [l for l in text.splitlines() if l.startswith(start)]


class HalfAxes(unittest.TestCase):
    d = 150e-6

    def test_sphere_is_unchanged(self):
        v = case()
        self.assertEqual(v["particles.shape"], "sphere")
        self.assertEqual(particle_shape.half_axes(v), (0.5 * self.d,) * 3)
        self.assertEqual(particle_shape.mass(v), dem_script.sphere_mass(2650.0, self.d))

    def test_ellipsoids_have_the_spheres_volume(self):
        for shape, ratio in (("prolate", 2.0), ("oblate", 2 ** -0.5), ("oblate", 0.5)):
            v = case(particles__shape=shape, particles__aspect_ratio=ratio)
            a, b, c = particle_shape.half_axes(v)
            self.assertEqual(a, b)
            self.assertAlmostEqual(a / (0.5 * self.d * ratio ** (-1.0 / 3.0)), 1.0, places=13)
            self.assertAlmostEqual(c / (ratio * a), 1.0, places=13)
            self.assertAlmostEqual(4.0 / 3.0 * math.pi * a * b * c / (math.pi / 6 * self.d ** 3),
                                   1.0, places=13)
            self.assertAlmostEqual(particle_shape.bounding_radius(v) / max(a, c), 1.0, places=13)
        # the figure the aspect-ratio choice of docs/physics.md rests on: a 1:1:0.5 oblate of the
        # 150 um sphere's mass has c = 47 um, the study's oblate and prolate 59.5 um
        v = case(particles__shape="oblate", particles__aspect_ratio=0.5)
        self.assertAlmostEqual(particle_shape.half_axes(v)[2] * 1e6, 47.25, places=2)

    def test_superquadric_volume_and_bounding_radius(self):
        for n1, n2, ratio in ((4.0, 4.0, 1.0), (3.0, 5.0, 1.5), (2.0, 6.0, 0.6)):
            v = case(particles__shape="superquadric", particles__aspect_ratio=ratio,
                     particles__blockiness=[n1, n2])
            a, b, c = particle_shape.half_axes(v)
            self.assertAlmostEqual(c / (ratio * a), 1.0, places=13)
            self.assertAlmostEqual(jaklic_volume(a, b, c, n1, n2) / (math.pi / 6 * self.d ** 3),
                                   1.0, places=12)
            r = particle_shape.bounding_radius(v)
            if n1 == n2 and ratio == 1.0:
                self.assertAlmostEqual(r / (a * 3 ** (0.5 - 1.0 / n1)), 1.0, places=9)
            # no surface point lies beyond it: sample directions
            for k in range(2000):
                t, p = math.acos(1 - 2 * (k + 0.5) / 2000), k * 2.399963
                u = (math.sin(t) * math.cos(p), math.sin(t) * math.sin(p), math.cos(t))
                f = ((abs(u[0] / a) ** n2 + abs(u[1] / b) ** n2) ** (n1 / n2) + abs(u[2] / c) ** n1)
                self.assertLessEqual(f ** (-1.0 / n1), r * (1 + 1e-9))


class Script(unittest.TestCase):
    def build(self, **sets):
        return dem_script.build(case(**sets), BEND, BOUNDS)

    def test_sphere_script_has_no_superquadric_lines(self):
        text = self.build()
        self.assertIn("atom_style granular", text)
        self.assertIn("fix integr all nve/sphere", text)
        self.assertNotIn("superquadric", text)
        self.assertNotIn("orientation", text)
        self.assertNotIn(" drag ", text)

    def test_prolate_script(self):
        v = case(particles__shape="prolate", particles__aspect_ratio=2.0)
        text = dem_script.build(v, BEND, BOUNDS)
        a, b, c = particle_shape.half_axes(v)
        self.assertIn("atom_style superquadric", text)
        self.assertEqual(line(text, "fix integr"), ["fix integr all nve/superquadric"])
        self.assertEqual(line(text, "pair_style"),
                         ["pair_style gran model hooke/stiffness tangential history surface superquadric"])
        self.assertEqual(line(text, "fix walls"), [
            "fix walls all wall/gran model hooke/stiffness tangential history surface superquadric "
            "mesh n_meshes 1 meshes wall"])
        pts = line(text, "fix pts ")[0]
        m = re.search(r"particletemplate/superquadric \d+ atom_type 1 density constant (\S+) shape "
                      r"constant (\S+) (\S+) (\S+) blockiness constant 2.0 2.0 volume_limit (\S+)$", pts)
        self.assertIsNotNone(m, pts)
        self.assertEqual(float(m.group(1)), 2650.0)
        self.assertEqual([float(m.group(k)) for k in (2, 3, 4)], [a, b, c])
        self.assertLess(float(m.group(5)), particle_shape.volume(v))
        ins = text[text.index("fix ins all insert/stream"):].split("\n")[:4]
        self.assertIn("orientation random", " ".join(ins))
        self.assertTrue(line(text, "    vel uniform")[0].endswith("orientation random &"))

    def test_time_step_from_the_particles_mass(self):
        # the same mass for every shape: the same contact time and step as the sphere's
        v0 = case()
        for shape, ratio in (("prolate", 2.0), ("oblate", 0.7071), ("superquadric", 1.3)):
            v = case(particles__shape=shape, particles__aspect_ratio=ratio,
                     particles__blockiness=[4.0, 3.0])
            m = particle_shape.mass(v)
            self.assertAlmostEqual(m / dem_script.sphere_mass(2650.0, 150e-6), 1.0, places=12)
            tc = math.pi / math.sqrt(2100.0 / m - (dem_script.damping_from_restitution(
                0.8, 2100.0, m) / (2 * m)) ** 2)
            self.assertAlmostEqual(dem_script.contact_settings(v)["dt"] / (tc / 50), 1.0, places=12)
            self.assertAlmostEqual(dem_script.contact_settings(v)["dt"] /
                                   dem_script.contact_settings(v0)["dt"], 1.0, places=12)

    def test_skin_against_the_bounding_diameter(self):
        v = case(particles__shape="prolate", particles__aspect_ratio=2.0, dem__skin=200e-6)
        with self.assertRaises(CaseError) as e:
            stage_dem.check_values(v)
        self.assertIn("dem.skin = 0.0002: must be at least the bounding diameter", str(e.exception))
        stage_dem.check_values(case(particles__shape="prolate", particles__aspect_ratio=2.0,
                                    dem__skin=240e-6))
        # a sphere is still measured against its diameter
        stage_dem.check_values(case(dem__skin=150e-6))
        # the insertion volume is at least 3 bounding diameters deep
        v = case(particles__shape="prolate", particles__aspect_ratio=4.0)
        self.assertGreaterEqual(dem_script.insertion_extrusion(v),
                                6 * particle_shape.bounding_radius(v))

    def test_shape_checks_name_the_keys(self):
        for sets, words in (({"particles__shape": "prolate", "particles__aspect_ratio": 0.5},
                             "prolate ellipsoid needs c/a > 1"),
                            ({"particles__shape": "oblate", "particles__aspect_ratio": 1.0},
                             "oblate ellipsoid needs c/a < 1")):
            with self.assertRaises(CaseError) as e:
                stage_dem.check_values(case(**sets))
            self.assertIn("particles.aspect_ratio", str(e.exception))
            self.assertIn(words, str(e.exception))
        for sets, words in (({"particles__shape": "cube"}, "particles.shape = 'cube'"),
                            ({"particles__blockiness": [1.5, 2.0]}, "particles.blockiness"),
                            ({"particles__drag": "stokes"}, "particles.drag = 'stokes'")):
            with self.assertRaises(CaseError) as e:
                case(**sets)
            self.assertIn(words, str(e.exception))

    def test_set_accepts_bare_words_and_pairs(self):
        self.assertEqual(params.parse_set("particles.shape=oblate"), ("particles.shape", "oblate"))
        self.assertEqual(params.parse_set("particles.blockiness=4,3"),
                         ("particles.blockiness", [4.0, 3.0]))
        text = params.apply_sets("[particles]\ndensity = 2650.0\n",
                                 {"particles.shape": "oblate", "particles.blockiness": [4.0, 3.0]})
        v = params.validate(params.tomllib.loads(text), "t")
        self.assertEqual((v["particles.shape"], v["particles.blockiness"]), ("oblate", [4.0, 3.0]))

    def test_drag_law_passed_through(self):
        text = self.build(particles__drag="holzer_sommerfeld")
        self.assertEqual(len(re.findall(r"^fix gas all cfd/frozen .* drag holzer_sommerfeld ", text,
                                        re.M)), 1)


class ShapeStudy(unittest.TestCase):
    def test_runs_of_the_shape_study(self):
        s = study.expand(SHAPES_TOML, "quick")
        runs = {r["name"]: r for r in s["runs"]}
        self.assertEqual(sorted(runs), sorted([
            "d150_u30.48", "d150_u30.48_holzer_sommerfeld", "d150_u30.48_oblate_holzer_sommerfeld",
            "d150_u30.48_prolate_holzer_sommerfeld"]))
        self.assertEqual(len(s["gas"]), 1)   # one gas field for all shapes
        for r in runs.values():
            self.assertEqual(r["diameter_m"], 150e-6)
            self.assertEqual(r["gas_velocity_m_s"], 30.48)
            self.assertEqual(r["r_over_d"], 3.25)
        masses = set()
        for name, r in runs.items():
            sets = dict(x.split("=", 1) for x in r["sets"])
            raw = {}
            for key, value in sets.items():
                sec, key_name = key.split(".")
                raw.setdefault(sec, {})[key_name] = params.parse_set(f"{key}={value}")[1]
            v = params.validate(raw, name)
            masses.add(round(particle_shape.mass(v) / 4.682936549257284e-09, 12))
            self.assertEqual(v["particles.drag"],
                             "difelice" if name == "d150_u30.48" else "holzer_sommerfeld")
        self.assertEqual(masses, {1.0})   # every shape at the 150 um sphere's mass


if __name__ == "__main__":
    unittest.main()
