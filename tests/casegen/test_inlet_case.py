"""particles.inlet / particles.inlet_sample of erodem-case: the dem stage's insertion lines
(fix insert/stream at particles.velocity or gas.velocity; fix insert/sample in the bend's frame,
docs/fix_insert_sample.md), the default unchanged, and bad samples refused by name."""
import os
import re
import tempfile
import unittest

from erodem.case import dem_script, params, stage_dem
from erodem.case.params import CaseError

# the elbow90 frame (docs/case_geometry.md): inlet leg along +x, bend toward +y
BEND = {"inlet_normal": [-1.0, 0.0, 0.0], "outlet_normal": [0.0, 1.0, 0.0], "diameter": 0.0254,
        "inlet_centre": [-1.2, 0.0, 0.0], "start_radial": [0.0, -1.0, 0.0]}
BOUNDS = ([-1.2, -0.0127, -0.0127], [0.06, 0.14, 0.0127])
HEADER = "x1,x2,ua,u1,u2,wa,w1,w2,diameter\n"


def ins_text(raw):
    v = params.validate(raw, "test")
    text = dem_script.build(v, BEND, BOUNDS)
    m = re.search(r"^fix ins all (insert/\S+) (.*?)(?=^\S)", text, re.M | re.S)
    assert m, text
    return m.group(1), " ".join(m.group(2).replace("&", " ").split()), v


class InletKeys(unittest.TestCase):
    def test_default_fixed_speed_is_the_template_feed(self):
        style, words, v = ins_text({})
        self.assertEqual(v["particles.inlet"], "fixed_speed")
        self.assertEqual(style, "insert/stream")
        self.assertIn("vel uniform 2.5 -0.0 -0.0 1.6 1.6 1.6", words)

    def test_gas_speed_feeds_at_the_gas_velocity(self):
        style, words, _ = ins_text({"particles": {"inlet": "gas_speed"}, "gas": {"velocity": 45.74}})
        self.assertEqual(style, "insert/stream")
        self.assertIn("vel uniform 45.74 -0.0 -0.0 1.6 1.6 1.6", words)
        # the insertion volume is the distance the feed moves in a batch period (1e-4 s here)
        self.assertIn("extrude_length 0.004574", words)

    def test_developed_draws_from_the_sample_in_the_bend_frame(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "s.csv")
            with open(path, "w") as f:
                f.write(HEADER + "0.001,0,40,0.1,0,0,5,0,150e-6\n")
            raw = {"particles": {"inlet": "developed", "inlet_sample": path}}
            style, words, v = ins_text(raw)
            stage_dem.check_values(v)
        self.assertEqual(style, "insert/sample")
        self.assertIn(f"file {path} massrate 0.000208 seed 15485863", words)
        # axis = into the pipe (-inlet_normal), e1 = toward the bend centre (-start_radial)
        self.assertIn("centre -1.2 0.0 0.0 axis 1.0 -0.0 -0.0 e1 -0.0 1.0 -0.0", words)
        self.assertIn("radius 0.0127 density 2650.0 type 1", words)

    def test_relative_sample_path_from_the_source_tree(self):
        v = params.validate({"particles": {"inlet": "developed", "inlet_sample": "cases/x.csv"}},
                            "test")
        top = os.path.normpath(os.path.join(os.path.dirname(__file__), "..", ".."))
        self.assertEqual(os.path.normpath(dem_script.inlet_sample_path(v)),
                         os.path.join(top, "cases", "x.csv"))

    def test_bad_inputs_named(self):
        with self.assertRaises(CaseError) as e:
            params.validate({"particles": {"inlet": "developped"}}, "test")
        self.assertIn("particles.inlet", str(e.exception))
        v = params.validate({"particles": {"inlet": "developed"}}, "test")
        with self.assertRaises(CaseError) as e:
            stage_dem.check_values(v)
        self.assertIn("needs particles.inlet_sample", str(e.exception))
        with tempfile.TemporaryDirectory() as tmp:
            cases = {"missing.csv": None, "cols.csv": "x1,x2,ua,diameter\n0,0,1,1e-4\n",
                     "d.csv": HEADER + "0,0,40,0,0,0,0,0,100e-6\n"}
            expect = {"missing.csv": "cannot read", "cols.csv": "not a state sample",
                      "d.csv": "row 1 has diameter 0.0001 m"}
            for name, text in cases.items():
                path = os.path.join(tmp, name)
                if text is not None:
                    with open(path, "w") as f:
                        f.write(text)
                v = params.validate({"particles": {"inlet": "developed", "inlet_sample": path}},
                                    "test")
                with self.assertRaises(CaseError) as e:
                    stage_dem.check_values(v)
                self.assertIn(expect[name], str(e.exception))
                self.assertIn("particles.inlet_sample", str(e.exception))


if __name__ == "__main__":
    unittest.main()
