"""dem.dispersion / dem.dispersion_time of erodem-case: the dem stage's fix cfd/frozen line (the
fix's keywords: docs/fix_cfd_frozen.md), the case table's checks, and a study sweeping them (one
run per model, named apart)."""
import os
import re
import tempfile
import unittest

from erodem.case import dem_script, params, study
from erodem.case.params import CaseError

BEND = {"inlet_normal": [0.0, -1.0, 0.0], "outlet_normal": [0.0, -1.0, 0.0], "diameter": 0.041}
BOUNDS = ([-0.1, -0.1, -0.1], [0.1, 1.0, 0.1])
STUDY = """[study]
name = "dispersion"
template = "ubend"

[profiles.quick]
"dem.fill_time" = 0.01

[[sweeps]]
name = "dispersion"
vary = "dem.dispersion"
values = ["off", "drw", "crw"]

[[sweeps]]
name = "time constant"
vary = "dem.dispersion_time"
values = [0.15, 0.5]
fixed = { "dem.dispersion" = "drw" }
"""


def gas_line(raw):
    text = dem_script.build(params.validate(raw, "test"), BEND, BOUNDS)
    lines = re.findall(r"^fix gas all cfd/frozen .*$", text, re.M)
    assert len(lines) == 1, lines
    return lines[0]


class DispersionKeys(unittest.TestCase):
    def test_default_is_off_and_leaves_the_line_unchanged(self):
        self.assertNotIn("dispersion", gas_line({}))

    def test_model_constant_and_seed_passed_through(self):
        line = gas_line({"dem": {"dispersion": "crw", "dispersion_time": 0.3}})
        self.assertIn(" dispersion crw lagrangian_time 0.3 seed 15485863", line)
        self.assertIn(" dispersion drw lagrangian_time 0.15 ", gas_line({"dem": {"dispersion": "drw"}}))

    def test_near_wall_keys_passed_through(self):
        line = gas_line({"dem": {"dispersion": "drw", "near_wall": "damping",
                                 "wall_profile": "spalding"}})
        self.assertIn(" seed 15485863 near_wall damping wall_profile spalding", line)
        line = gas_line({"dem": {"wall_profile": "spalding"}})   # without dispersion too
        self.assertIn(" wall_profile spalding", line)
        self.assertNotIn("near_wall", gas_line({"dem": {"dispersion": "drw"}}))
        self.assertNotIn("wall_profile", gas_line({"dem": {"dispersion": "drw"}}))
        for key, bad in (("near_wall", "damped"), ("wall_profile", "log")):
            with self.assertRaises(CaseError) as e:
                params.validate({"dem": {key: bad}}, "test")
            self.assertIn("dem." + key, str(e.exception))

    def test_bad_values_named(self):
        with self.assertRaises(CaseError) as e:
            params.validate({"dem": {"dispersion": "rw"}}, "test")
        self.assertIn("dem.dispersion", str(e.exception))
        with self.assertRaises(CaseError) as e:
            params.validate({"dem": {"dispersion_time": -0.15}}, "test")
        self.assertIn("dem.dispersion_time", str(e.exception))

    def test_study_sweep_axis(self):
        with tempfile.NamedTemporaryFile("w", suffix=".toml", delete=False) as f:
            f.write(STUDY)
        try:
            s = study.expand(f.name, "quick")
        finally:
            os.unlink(f.name)
        runs = {r["name"]: r for r in s["runs"]}
        self.assertEqual(sorted(runs), sorted(["d150_u30.48", "d150_u30.48_drw", "d150_u30.48_crw",
                                               "d150_u30.48_drw_tl0.5"]))
        self.assertIn("dem.dispersion=crw", runs["d150_u30.48_crw"]["sets"])
        self.assertEqual(len(s["gas"]), 1)   # one gas field for every model


if __name__ == "__main__":
    unittest.main()
