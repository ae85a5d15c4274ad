"""The study workflow (cases/workflow/Snakefile, scripts/run_study.sh, erodem/case/study.py) on
tests/workflow/tiny_study.toml: two gas velocities, two sizes in one of them, coarse and short.

What must hold (docs/study.md): the study expands to the runs and gas cases expected by hand
(names, feed cap mass_flow = min(nominal, rate x particle mass), rate_scale); the workflow solves
each gas field once and links every particle run of that field to it; a second invocation has
nothing to do; a change of particle values re-runs dem/post only, a new gas velocity adds one gas
case; bad study files give one-line errors naming the problem.
"""
import json
import math
import os
import re
import shutil
import subprocess
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.normpath(os.path.join(HERE, "..", ".."))
from erodem.case.params import CaseError
from erodem.case.study import expand
from erodem.case import study_resources
from require import require_tools, require_programs

TINY = os.path.join(HERE, "tiny_study.toml")
NOMINAL = 0.000208          # kg/s, ubend template (paper Table 1)
RATE = 1000.0               # 1/s, tiny_study.toml particle_rate
RHO_P = 2650.0              # kg/m3, template sand density


def sphere_mass(d):
    return RHO_P * math.pi / 6.0 * d ** 3   # hand formula, independent of the code's


def run_study(study, out, *extra, timeout=900):
    env = dict(os.environ, ERODEM_NO_BUILD="1")
    r = subprocess.run(["bash", os.path.join(REPO, "scripts", "run_study.sh"), study,
                        "--out", out, "--np", "1", "--cores", "2", *extra],
                       capture_output=True, text=True, errors="replace", env=env, timeout=timeout)
    return r.returncode, r.stdout + r.stderr


def read(path):
    with open(path, encoding="utf-8") as f:
        return f.read()


def case_tool(*args):
    r = subprocess.run([os.path.join(os.environ["ERODEM_BIN"], "erodem-case"), *args],
                       capture_output=True, text=True, errors="replace")
    return r.returncode, r.stdout + r.stderr


def job_counts(text):
    """{rule: count} from Snakemake's 'Job stats' table."""
    m = re.search(r"Job stats:\n(.*?)\n\n", text, re.S)
    counts = {}
    if m:
        for line in m.group(1).splitlines():
            f = line.split()
            if len(f) >= 2 and f[1].isdigit() and f[0] != "total":
                counts[f[0]] = int(f[1])
    return counts


class Expand(unittest.TestCase):
    def test_runs_gas_cases_and_feed_cap(self):
        s = expand(TINY, "quick")
        runs = {r["name"]: r for r in s["runs"]}
        self.assertEqual(set(runs), {"d100_u20", "d500_u20", "d500_u25"})
        self.assertEqual({g["name"] for g in s["gas"]}, {"u20", "u25"})
        self.assertEqual(runs["d100_u20"]["gas"], "u20")
        self.assertEqual(runs["d500_u20"]["gas"], "u20")
        self.assertEqual(runs["d500_u25"]["gas"], "u25")
        for r in runs.values():
            m_dot = min(NOMINAL, RATE * sphere_mass(r["diameter_m"]))
            self.assertAlmostEqual(r["mass_flow_kg_s"] / m_dot, 1.0, places=12)
            self.assertAlmostEqual(r["rate_scale"] * m_dot / NOMINAL, 1.0, places=12)
        # 100 um: 1000/s x 1.3875e-9 kg = 1.3875e-6 kg/s < 0.000208: capped, scale 149.91
        self.assertAlmostEqual(runs["d100_u20"]["rate_scale"], 149.91, places=2)
        sweeps = {w["name"]: w["runs"] for w in s["sweeps"]}
        self.assertEqual(sweeps["size"], ["d100_u20", "d500_u20"])
        self.assertEqual(sweeps["velocity"], ["d500_u20", "d500_u25"])

    def test_overrides_set_every_run(self):
        # run_study.sh --set KEY=VALUE: one value for every run over the study file's own; the
        # runs, gas cases and feeds stay those of the study; the manifest records the override
        plain = expand(TINY, "quick")
        s = expand(TINY, "quick", overrides=["dem.stepping=multirate"])
        self.assertNotIn("overrides", plain)   # studies without --set: manifest as before
        self.assertEqual(s["overrides"], {"dem.stepping": "multirate"})
        self.assertEqual([r["name"] for r in s["runs"]], [r["name"] for r in plain["runs"]])
        self.assertEqual([g["sets"] for g in s["gas"]], [g["sets"] for g in plain["gas"]])
        for a, b in zip(s["runs"], plain["runs"]):
            self.assertIn("dem.stepping=multirate", a["sets"], a["name"])
            self.assertEqual(a["mass_flow_kg_s"], b["mass_flow_kg_s"])
            self.assertEqual([x for x in a["sets"] if not x.startswith("dem.stepping=")],
                             [x for x in b["sets"] if not x.startswith("dem.stepping=")])
        # it wins over the profile's value of the same key
        s = expand(TINY, "quick", overrides=["dem.wear_time=0.008"])
        self.assertTrue(all(r["wear_time_s"] == 0.008 for r in s["runs"]))
        for bad, text in ((["particles.diameter=2e-4"], "[[sweeps]] 1 varies that key"),
                          (["dem.steping=multirate"], "unknown parameter 'dem.steping'"),
                          (["dem.stepping=adaptive"], "dem.stepping")):
            with self.assertRaises(CaseError) as cm:
                expand(TINY, "quick", overrides=bad)
            self.assertIn(text, str(cm.exception))

    def test_overrides_reach_the_cases(self):
        # through run_study.sh and the Snakefile: the dry run's `erodem-case new` of every run
        # carries the --set, no gas case does
        require_programs("snakemake")
        out = tempfile.mkdtemp(prefix="erodem_study_set_")
        try:
            rc, log = run_study(TINY, out, "--set", "dem.stepping=multirate", "runs_done", "-n")
        finally:
            shutil.rmtree(out, ignore_errors=True)
        self.assertEqual(rc, 0, log[-3000:])
        news = [(m.group(1), l) for l in log.splitlines()
                if (m := re.search(r"erodem-case new \S+ (\S+)", l))]
        runs = [l for case, l in news if "/runs/" in case]
        gases = [l for case, l in news if "/gas/" in case]
        self.assertEqual((len(runs), len(gases)), (3, 2), log[-3000:])
        self.assertTrue(all("--set 'dem.stepping=multirate'" in l for l in runs), runs)
        self.assertFalse(any("dem.stepping" in l for l in gases), gases)

    def test_fill_covers_the_transit(self):
        # cases/ubend/spheres.toml quick: fill = max(0.2 s, 2.9 x L / U) with the pipe centre
        # line L = 2 x 0.82 m + pi x 3.25 x 0.041 m (template legs, R/D, D; hand formula)
        s = expand(os.path.join(REPO, "cases", "ubend", "spheres.toml"), "quick")
        length = 2 * 0.82 + math.pi * 3.25 * 0.041
        for r in s["runs"]:
            want = max(0.2, 2.9 * length / r["gas_velocity_m_s"])
            self.assertAlmostEqual(r["fill_time_s"], want, places=12, msg=r["name"])
        fills = {r["name"]: r["fill_time_s"] for r in s["runs"]}
        self.assertAlmostEqual(fills["d150_u15.24"], 0.39174, places=4)
        self.assertEqual(fills["d150_u30.48"], 0.2)

    def test_job_resources_estimated_and_overridden(self):
        # estimates (erodem/case/study_resources.py): the dem run time grows with the particle
        # count and falls with the tasks; the study file's [resources] replaces them per rule
        s = expand(os.path.join(REPO, "cases", "ubend", "spheres.toml"), "paper", tasks=8)
        dem, cfd = s["job_resources"]["dem"], s["job_resources"]["cfd"]
        self.assertNotIn("job_resources", expand(TINY, "quick"))   # not in study.json
        self.assertEqual(set(dem), {r["name"] for r in s["runs"]})
        self.assertEqual(set(cfd), {g["name"] for g in s["gas"]})
        self.assertEqual({r["tasks"] for r in list(dem.values()) + list(cfd.values())}, {8})
        # 60 um needs 4x the steps of 150 um and ~16x the particles (docs/study.md "Cost")
        self.assertGreater(dem["d60_u30.48"]["runtime"], 10 * dem["d150_u30.48"]["runtime"])
        four = expand(os.path.join(REPO, "cases", "ubend", "spheres.toml"), "paper", tasks=2)
        r2, r8 = four["job_resources"]["dem"]["d150_u30.48"]["runtime"] - 5, \
            dem["d150_u30.48"]["runtime"] - 5
        self.assertAlmostEqual(r2 / r8, 4.0, delta=0.05)            # 4x the ranks: 1/4 the time
        # the particles-in-flight estimate against the measured 4,986 at 150 um, 30.48 m/s,
        # full feed (docs/study.md "Feed cap"), pipe centre line L = 2 x 0.82 + pi x 3.25 x 0.041 m
        length = 2 * 0.82 + math.pi * 3.25 * 0.041
        n = study_resources.particles_in_flight(
            {"particles.density": RHO_P, "particles.diameter": 150e-6,
             "particles.mass_flow": NOMINAL, "gas.velocity": 30.48}, length)
        self.assertAlmostEqual(n / 4986, 1.0, delta=0.1)
        with tempfile.NamedTemporaryFile("w", suffix=".toml", delete=False) as f:
            f.write(read(TINY) + "\n[resources]\ndem = { runtime = 77, tasks = 3 }\n")
        try:
            over = expand(f.name, "quick", tasks=2)["job_resources"]
        finally:
            os.remove(f.name)
        est = expand(TINY, "quick", tasks=2)["job_resources"]
        for run, r in over["dem"].items():
            self.assertEqual((r["runtime"], r["tasks"], r["mem_mb"]),
                             (77, 3, est["dem"][run]["mem_mb"]))
        self.assertEqual(over["cfd"], est["cfd"])

    def test_bad_resources(self):
        head = ('[study]\nname = "x"\ntemplate = "ubend"\n[profiles.quick]\n[[sweeps]]\n'
                'name = "s"\nvary = "particles.diameter"\nvalues = [1e-4]\n[resources]\n')
        self._bad(head + "post = { runtime = 5 }\n", "[resources] post: unknown rule; allowed: cfd, dem")
        self._bad(head + "dem = { time = 5 }\n", "[resources] dem.time: unknown; allowed: tasks, mem_mb, runtime")
        self._bad(head + "dem = { runtime = 0 }\n", "[resources] dem.runtime = 0: must be an integer >= 1")
        self._bad(head + 'dem = { runtime = "1h" }\n', "[resources] dem.runtime = '1h'")
        self._bad(head + "dem = 5\n", "[resources] dem: expected a table")

    def _bad(self, text, expect):
        with tempfile.NamedTemporaryFile("w", suffix=".toml", delete=False) as f:
            f.write(text)
        try:
            with self.assertRaises(CaseError) as cm:
                expand(f.name, "quick")
            self.assertIn(expect, str(cm.exception))
        finally:
            os.remove(f.name)

    def test_bad_study_files(self):
        head = '[study]\nname = "x"\ntemplate = "ubend"\n[profiles.quick]\n'
        sweep = '[[sweeps]]\nname = "s"\nvary = "particles.diameter"\nvalues = [1e-4]\n'
        self._bad(head + '"dem.fill_tim" = 1.0\n' + sweep, "unknown key 'dem.fill_tim'")
        self._bad(head.replace("quick", "paper") + sweep, "profile 'quick' not defined")
        self._bad(head + sweep.replace("particles.diameter", "particles.size"),
                  "vary = 'particles.size' is not a case key")
        self._bad(head + sweep.replace("1e-4", "0.5"), "particles.diameter")
        self._bad(head, "no runs")
        self._bad('[study]\nname = "x"\n', "[study] needs name and template")
        self._bad(head + sweep + "[extras]\n", "unknown section [extras]")
        self._bad(head + sweep + "[extras]\n", "allowed: study, base, profiles, sweeps, checks, resources")


class Workflow(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        require_programs("snakemake", "blockMesh")
        require_tools("erodem")
        cls.tmp = tempfile.mkdtemp(prefix="erodem_study_")
        cls.out = os.path.join(cls.tmp, "study")
        cls.study = os.path.join(cls.tmp, "tiny.toml")
        shutil.copy(TINY, cls.study)
        cls.rc, cls.log = run_study(cls.study, cls.out, "runs_done")

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def test_1_first_run_builds_everything_once(self):
        self.assertEqual(self.rc, 0, self.log[-4000:])
        n = job_counts(self.log)
        self.assertEqual(n.get("cfd"), 2, n)         # one gas solve per velocity, not per run
        self.assertEqual(n.get("mesh"), 2, n)
        self.assertEqual(n.get("dem"), 3, n)
        self.assertEqual(n.get("post"), 3, n)
        for run, gas in (("d100_u20", "u20"), ("d500_u20", "u20"), ("d500_u25", "u25")):
            case = os.path.join(self.out, "runs", run)
            field = os.path.join(case, "field.h5")
            self.assertTrue(os.path.islink(field), field)
            self.assertEqual(os.path.realpath(field),
                             os.path.realpath(os.path.join(self.out, "gas", gas, "field.h5")))
            self.assertTrue(os.path.islink(os.path.join(case, "foam")))   # no mesh of its own
            with open(os.path.join(case, "dem", "mass_balance.json")) as f:
                self.assertTrue(json.load(f)["balanced"])
            self.assertTrue(os.path.isfile(os.path.join(case, "post", "summary.json")))
        with open(os.path.join(self.out, "study.json")) as f:
            manifest = json.load(f)
        self.assertEqual((manifest["schema"], manifest["schema_version"]), ("erodem.study", 1))
        self.assertEqual(len(manifest["runs"]), 3)
        # the run's case.toml carries the capped feed
        text = read(os.path.join(self.out, "runs", "d100_u20", "case.toml"))
        m = re.search(r"^mass_flow = (\S+)", text, re.M)
        self.assertAlmostEqual(float(m.group(1)) / (RATE * sphere_mass(100e-6)), 1.0, places=9)

    def test_2_rerun_has_nothing_to_do(self):
        rc, log = run_study(self.study, self.out, "runs_done", "-n")
        self.assertEqual(rc, 0, log[-3000:])
        self.assertIn("Nothing to be done", log)

    def test_3_changes_rerun_only_what_they_touch(self):
        text = read(self.study)
        # a longer window: particle stages of every run, no gas stage
        longer = text.replace('"dem.wear_time" = 0.004', '"dem.wear_time" = 0.006')
        self.assertNotEqual(longer, text)
        with open(self.study, "w") as f:
            f.write(longer)
        try:
            rc, log = run_study(self.study, self.out, "runs_done", "-n")
            self.assertEqual(rc, 0, log[-3000:])
            n = job_counts(log)
            self.assertEqual(n.get("dem"), 3, n)
            for rule in ("mesh", "cfd", "export", "gas_case"):
                self.assertNotIn(rule, n, n)
            # a third gas velocity: one more gas case and one more run, nothing else of the gas
            more = text.replace("values = [20.0, 25.0]", "values = [20.0, 25.0, 30.0]")
            with open(self.study, "w") as f:
                f.write(more)
            rc, log = run_study(self.study, self.out, "runs_done", "-n")
            self.assertEqual(rc, 0, log[-3000:])
            n = job_counts(log)
            self.assertEqual((n.get("mesh"), n.get("cfd"), n.get("export"), n.get("dem")),
                             (1, 1, 1, 1), n)
        finally:
            with open(self.study, "w") as f:
                f.write(text)

    def test_4_linked_case_refuses_other_gas_values(self):
        # a linked case whose gas values no longer match its gas case must not run (it would
        # solve into the shared gas case) and must say which value differs
        src = os.path.join(self.out, "runs", "d100_u20")
        path = os.path.join(src, "case.toml")
        text = read(path)
        gas_log = os.path.join(self.out, "gas", "u20", "logs", "mesh.json")
        before = os.stat(gas_log).st_mtime_ns
        try:
            with open(path, "w", encoding="utf-8") as f:
                f.write(re.sub(r"^velocity = 20\.0", "velocity = 21.0", text, count=1,
                               flags=re.M))
            rc, out = case_tool("run", src)
        finally:
            with open(path, "w", encoding="utf-8") as f:
                f.write(text)
        self.assertEqual(rc, 1, out)
        self.assertIn("gas.velocity = 21.0 here, 20.0 there", out)
        self.assertEqual(os.stat(gas_log).st_mtime_ns, before)   # the gas case untouched
        # linking a case to a gas case of another velocity is refused the same way
        rc, out = case_tool("link-gas", os.path.join(self.out, "gas", "u25"),
                            os.path.join(self.out, "runs", "d100_u20"))
        self.assertEqual(rc, 1, out)
        self.assertIn("gas.velocity = 20.0 here, 25.0 there", out)
        self.assertEqual(os.path.realpath(os.path.join(src, "field.h5")),
                         os.path.realpath(os.path.join(self.out, "gas", "u20", "field.h5")))


if __name__ == "__main__":
    unittest.main()
