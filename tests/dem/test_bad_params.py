"""The dem stage's parameters: bad values give one-line errors naming the key, the value and what
is allowed (erodem-case new --set, case.toml, and the stage's cross-checks)."""
import os
import shutil
import tempfile
import unittest

import dem_util as du

from erodem.case import params, stage_dem
from erodem.case.params import CaseError


class BadDemParams(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="dem_bad_")

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def values(self, **changes):
        v = {p.key: p.default for p in params.PARAMS}
        v.update({k.replace("__", "."): x for k, x in changes.items()})
        return v

    def test_set_out_of_range_names_key_and_range(self):
        if not du.have_tools("erodem-case"):
            self.skipTest("ERODEM_BIN with erodem-case needed")
        for assignment, allowed in (("dem.restitution=1.5", "0 < e <= 1"),
                                    ("dem.kn=-2100", "> 0"),
                                    ("dem.friction=3", "0 <= mu <= 2"),
                                    ("dem.steps_per_contact=5", "10 <= n <= 1000"),
                                    ("particles.diameter=0", "1e-6 < d"),
                                    ("dem.gas=2", "0 or 1")):
            rc, out = du.case_tool("new", "ubend", os.path.join(self.tmp, "c"), "--set",
                                   assignment, cwd=self.tmp)
            key = assignment.split("=")[0]
            self.assertEqual(rc, 1, out)
            self.assertIn(key, out)
            self.assertIn(allowed, out)
            self.assertIn("error:", out)
            self.assertEqual(len(out.strip().splitlines()), 1, out)

    def test_unknown_key_and_wrong_type_in_case_toml(self):
        path = os.path.join(self.tmp, "case.toml")
        for body, key in (("[dem]\nspring = 3\n", "dem.spring"),
                          ("[particles]\ndensity = 'sand'\n", "particles.density")):
            with open(path, "w") as f:
                f.write(body)
            with self.assertRaises(CaseError) as cm:
                params.load_case(path)
            self.assertIn(key, str(cm.exception))

    def test_cross_checks_name_both_keys(self):
        cases = [(dict(particles__velocity_fluctuation=3.0), ["particles.velocity_fluctuation",
                                                              "particles.velocity"]),
                 (dict(particles__diameter=0.009, geometry__diameter=0.03, dem__skin=0.02),
                  ["particles.diameter", "geometry.diameter"]),
                 (dict(dem__thermo_interval=1e-9), ["dem.thermo_interval", "time step"]),
                 (dict(dem__skin=1e-5), ["dem.skin", "particles.diameter"])]
        for changes, words in cases:
            with self.assertRaises(CaseError) as cm:
                stage_dem.run(self.tmp, self.values(**changes), {}, print)
            for w in words:
                self.assertIn(w, str(cm.exception))

    def test_missing_inputs_are_named(self):
        os.environ.setdefault("ERODEM_BIN", du.bin_dir() or self.tmp)
        if not du.have_tools("erodem"):
            self.skipTest("ERODEM_BIN with erodem needed")
        with self.assertRaises(CaseError) as cm:
            stage_dem.run(self.tmp, self.values(), {}, print)
        self.assertIn("wall.stl missing: run the mesh stage first", str(cm.exception))
        geo = os.path.join(self.tmp, "geometry")
        os.makedirs(geo)
        for s in ("wall", "inlet", "outlet"):
            open(os.path.join(geo, f"{s}.stl"), "w").close()
        with open(os.path.join(geo, "bend.json"), "w") as f:
            f.write("{}")
        with self.assertRaises(CaseError) as cm:
            stage_dem.run(self.tmp, self.values(), {}, print)
        self.assertIn("field.h5 missing: run the export stage first", str(cm.exception))


if __name__ == "__main__":
    unittest.main()
