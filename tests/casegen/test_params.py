"""erodem-case new/list/params: templates, --set editing and validation, --help."""
import os
import shutil
import tomllib
import unittest

from casegen_util import TEMPLATES, new_case, read_text, read_toml, run_cli


class TemplateTest(unittest.TestCase):
    def test_list_names_both_templates(self):
        out = run_cli("list", check=True).stdout
        self.assertRegex(out, r"(?m)^ubend\s")
        self.assertRegex(out, r"(?m)^elbow90\s")

    def test_paper_values_in_templates(self):
        # values from the paper (docs/model.md: Table 1 and the validation case)
        u = read_toml(os.path.join(TEMPLATES, "ubend.toml"))
        self.assertEqual(u["geometry"]["diameter"], 0.041)
        self.assertAlmostEqual(u["geometry"]["inlet_length"], 20 * 0.041)
        self.assertAlmostEqual(u["geometry"]["outlet_length"], 20 * 0.041)
        self.assertEqual(u["geometry"]["r_over_d"], 3.25)
        self.assertEqual(u["geometry"]["bend_angle"], 180.0)
        self.assertEqual(u["gas"]["density"], 1.225)
        self.assertEqual(u["gas"]["viscosity"], 1.7894e-5)
        self.assertEqual(u["gas"]["velocity"], 30.48)
        e = read_toml(os.path.join(TEMPLATES, "elbow90.toml"))
        self.assertAlmostEqual(e["geometry"]["diameter"] * e["geometry"]["r_over_d"], 0.0381)
        self.assertEqual(e["geometry"]["inlet_length"], 1.2)
        self.assertEqual(e["geometry"]["outlet_length"], 0.1)
        self.assertEqual(e["gas"]["velocity"], 45.74)
        # flow upward in the inlet leg: it runs along +x, so gravity must point along -x
        self.assertEqual(e["geometry"]["gravity"], [-9.81, 0.0, 0.0])

    def test_new_copies_template_with_comments(self):
        d = new_case("ubend")
        try:
            self.assertEqual(read_text(os.path.join(d, "case.toml")),
                             read_text(os.path.join(TEMPLATES, "ubend.toml")))
        finally:
            shutil.rmtree(d)

    def test_set_changes_only_that_value_and_keeps_comments(self):
        d = new_case("ubend", "geometry.r_over_d=1.5", "gas.velocity=15.24", "mesh.scale=0.5",
                     "geometry.gravity=0,-9.81,0")
        try:
            text = read_text(os.path.join(d, "case.toml"))
            case = tomllib.loads(text)
            ref = read_toml(os.path.join(TEMPLATES, "ubend.toml"))
            self.assertEqual(case["geometry"]["r_over_d"], 1.5)
            self.assertEqual(case["gas"]["velocity"], 15.24)
            self.assertEqual(case["mesh"]["scale"], 0.5)
            self.assertEqual(case["geometry"]["gravity"], [0.0, -9.81, 0.0])
            for sec in ref:
                for key, val in ref[sec].items():
                    if f"{sec}.{key}" not in ("geometry.r_over_d", "gas.velocity", "mesh.scale",
                                              "geometry.gravity"):
                        self.assertEqual(case[sec][key], val, f"{sec}.{key}")
            self.assertIn("# -, bend radius over D", text)  # the template's comment survived
        finally:
            shutil.rmtree(d)

    def _fails(self, *sets, expect=()):
        d = os.path.join(os.environ.get("TMPDIR", "/tmp"), "casegen_should_not_exist")
        args = ["new", "ubend", d]
        for s in sets:
            args += ["--set", s]
        p = run_cli(*args)
        self.assertEqual(p.returncode, 1, p.stderr)
        self.assertEqual(len(p.stderr.strip().splitlines()), 1, p.stderr)
        for word in expect:
            self.assertIn(word, p.stderr)
        self.assertFalse(os.path.exists(os.path.join(d, "case.toml")))

    def test_unknown_key(self):
        self._fails("geometry.radius=3", expect=("geometry.radius", "unknown", "geometry.r_over_d"))
        self._fails("gaz.velocity=3", expect=("gaz.velocity", "gas.velocity"))

    def test_bad_values(self):
        self._fails("geometry.r_over_d=0.7", expect=("geometry.r_over_d", "> 0.75"))
        self._fails("geometry.bend_angle=200", expect=("geometry.bend_angle", "<= 180"))
        self._fails("geometry.bend_angle=0", expect=("geometry.bend_angle",))
        self._fails("gas.velocity=fast", expect=("gas.velocity", "> 0"))
        self._fails("gas.velocity=-3", expect=("gas.velocity", "> 0"))
        self._fails("mesh.cells_around=31.5", expect=("mesh.cells_around", "integer"))
        self._fails("geometry.gravity=0,-9.81", expect=("geometry.gravity", "3"))
        self._fails("mesh.scale", expect=("key=value",))

    def test_unknown_template(self):
        p = run_cli("new", "sbend", "/tmp/casegen_no")
        self.assertEqual(p.returncode, 1)
        self.assertIn("sbend", p.stderr)
        self.assertIn("ubend", p.stderr)

    def test_run_rejects_non_case_dir(self):
        p = run_cli("run", TEMPLATES)
        self.assertEqual(p.returncode, 1)
        self.assertIn("no case.toml", p.stderr)

    def test_bad_case_file_value(self):
        d = new_case("elbow90")
        try:
            path = os.path.join(d, "case.toml")
            text = read_text(path).replace("velocity = 45.74", "velocity = \"fast\"")
            with open(path, "w") as f:
                f.write(text)
            p = run_cli("run", d, "--until", "mesh")
            self.assertEqual(p.returncode, 1)
            self.assertIn("gas.velocity", p.stderr)
        finally:
            shutil.rmtree(d)

    def test_help_of_every_subcommand(self):
        for sub in ([], ["new"], ["run"], ["list"], ["params"]):
            p = run_cli(*sub, "--help")
            self.assertEqual(p.returncode, 0, sub)
            self.assertIn("usage: erodem-case", p.stdout)
        self.assertIn("--until", run_cli("run", "--help").stdout)

    def test_params_table_lists_every_template_key(self):
        table = run_cli("params", check=True).stdout
        for name in ("ubend", "elbow90"):
            t = read_toml(os.path.join(TEMPLATES, name + ".toml"))
            for sec in t:
                for key in t[sec]:
                    self.assertIn(f"`{sec}.{key}`", table)


if __name__ == "__main__":
    unittest.main()
