"""The study workflow through SLURM (ctest label `cluster`; docs/study.md "On a SLURM cluster"):
the committed profile cases/workflow/slurm submits every job to a real SLURM.

SLURM: a single-node one started here by scripts/slurm-local.sh in a temporary directory (with
one CPU more than the machine has, so that the sleeping stand-in job of the time-limit check
does not hold up the MPI jobs). On a cluster's login node, ERODEM_TEST_SLURM=site uses the
site's SLURM instead, ERODEM_TEST_TMP a directory on the file system the nodes share and
ERODEM_TEST_PROFILE a copy of the profile with the site's partition and account.

What must hold:
- the tiny study (tests/workflow/tiny_study.toml) through SLURM gives the numbers of the local
  run of the same study on the same 2 ranks: every result file (wear and impact CSVs, wall VTKs,
  mass balances, post-processing CSV/JSON, the report's CSVs) holds the same numbers (compared
  sorted, as text: host names, job ids and timings are in logs only), and the gas fields are the
  same arrays; every cfd and dem job was a 2-task allocation of one CPU per task (`scontrol`),
  other jobs one task; the two gas cases were solved once each and shared as locally;
- a dem job cancelled mid-run (scancel), after a restart file of the wall-clock interval
  (dem.restart_wall_interval) and before the first one of the simulated-time interval, fails the
  workflow with the rule and the run named, its restart files stay (they are not declared
  outputs), and the workflow run again resumes the run from the latest of them - a wall-clock
  one - to the end;
- a job past its time limit is reported as TIMEOUT with the rule, the run and the limit named.
"""
import glob
import json
import os
import re
import shutil
import subprocess
import tempfile
import time
import unittest

from require import require, require_programs, require_tools

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.normpath(os.path.join(HERE, "..", ".."))
TINY = os.path.join(REPO, "tests", "workflow", "tiny_study.toml")
RESUME = os.path.join(HERE, "resume_study.toml")
PROFILE = os.environ.get("ERODEM_TEST_PROFILE", os.path.join(REPO, "cases", "workflow", "slurm"))
NUMBER = re.compile(r"[-+]?(?:\d+\.\d*|\.\d+|\d+)(?:[eE][-+]?\d+)?")

_slurm_dir = None
_tmp = None
_stub = None      # the time-limit check's workflow, running beside the others


def setUpModule():
    global _slurm_dir, _tmp, _stub
    require_programs("snakemake", "blockMesh", "sbatch", "squeue", "scontrol", "scancel")
    require_tools("erodem", "erodem-case", "foam2h5")
    _tmp = tempfile.mkdtemp(prefix="erodem_cluster_", dir=os.environ.get("ERODEM_TEST_TMP"))
    os.chmod(_tmp, 0o755)   # munged's socket directory and all above it: open to all
    if os.environ.get("ERODEM_TEST_SLURM") != "site":
        require_programs("slurmctld", "slurmd", "munged")
        _slurm_dir = os.path.join(_tmp, "slurm")
        env = dict(os.environ, SLURM_LOCAL_CPUS=str(os.cpu_count() + 1),
                   SLURM_LOCAL_PORT=str(free_port_pair()))
        r = subprocess.run(["bash", os.path.join(REPO, "scripts", "slurm-local.sh"), "start",
                            _slurm_dir], capture_output=True, text=True, env=env)
        # a SLURM that does not start is a failure in CI (CI=true), a skip elsewhere
        require(r.returncode == 0, f"scripts/slurm-local.sh start failed:\n{r.stdout}{r.stderr}")
        os.environ["SLURM_CONF"] = os.path.join(_slurm_dir, "slurm.conf")
    _stub = start_stub()


def free_port_pair():
    """A port p with p and p + 1 free on this machine (slurmctld, slurmd): tests of several
    checkouts may run at once."""
    import random
    import socket
    for _ in range(100):
        p = random.randrange(20000, 30000)
        try:
            for q in (p, p + 1):
                with socket.socket() as s:
                    s.bind(("", q))
            return p
        except OSError:
            continue
    raise RuntimeError("no two free ports in 20000-30000")


def tearDownModule():
    if _stub is not None and _stub.poll() is None:
        _stub.kill()
    if _slurm_dir:
        subprocess.run(["bash", os.path.join(REPO, "scripts", "slurm-local.sh"), "stop",
                        _slurm_dir], capture_output=True)
    shutil.rmtree(_tmp, ignore_errors=True)


def run_study(study, out, *extra, cluster=True, timeout=1800):
    cmd = ["bash", os.path.join(REPO, "scripts", "run_study.sh"), study, "--out", out, "--np", "2"]
    cmd += ["--snakemake-profile", PROFILE] if cluster else ["--cores", "2"]
    r = subprocess.run(cmd + list(extra), capture_output=True, text=True, errors="replace",
                       env=dict(os.environ, ERODEM_NO_BUILD="1"), timeout=timeout)
    return r.returncode, r.stdout + r.stderr


def start_stub():
    out = os.path.join(_tmp, "timeout")
    os.makedirs(out)
    with open(os.path.join(out, "snakemake.out"), "w") as log:   # the child keeps its copy
        return subprocess.Popen(["snakemake", "-s", os.path.join(HERE, "timeout", "Snakefile"),
                                 "-d", out, "--profile", PROFILE, "--cores", "1", "all"],
                                stdout=log, stderr=subprocess.STDOUT)


def external_ids(log):
    """{snakemake job id: SLURM job id} from the workflow's output."""
    return dict(re.findall(r"Submitted job (\d+) with external jobid '(\d+)'", log))


def job_record(slurm_id):
    r = subprocess.run(["scontrol", "show", "job", "-o", slurm_id], capture_output=True,
                       text=True)
    return dict(re.findall(r"(\S+?)=(\S*)", r.stdout))


def numbers(path):
    with open(path, encoding="utf-8", errors="replace") as f:
        return sorted(NUMBER.findall(f.read()))


# result files: numbers only (logs, timings, the report's text and run-time table excluded)
RESULTS = ("runs/*/dem/wear_*.csv", "runs/*/dem/impacts_*.csv", "runs/*/dem/wall_*.vtk",
           "runs/*/dem/mass_balance.json", "runs/*/post/*.csv", "runs/*/post/*.json",
           "report/*.csv", "report/findings.json")


def result_files(out):
    files = set()
    for pattern in RESULTS:
        files.update(os.path.relpath(p, out) for p in glob.glob(os.path.join(out, pattern)))
    files.discard(os.path.join("report", "run_time.csv"))
    return sorted(files)


class TinyStudyThroughSlurm(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.local = os.path.join(_tmp, "local")
        cls.slurm = os.path.join(_tmp, "slurm_study")
        cls.rc_local, cls.log_local = run_study(TINY, cls.local, cluster=False)
        t0 = time.time()
        cls.rc, cls.log = run_study(TINY, cls.slurm)
        cls.seconds = time.time() - t0

    def test_1_workflow_completes_with_report(self):
        self.assertEqual(self.rc_local, 0, self.log_local[-3000:])
        self.assertEqual(self.rc, 0, self.log[-4000:])
        self.assertTrue(os.path.isfile(os.path.join(self.slurm, "report", "report.md")))
        print(f"\ntiny study through SLURM: {self.seconds:.0f} s")

    def test_2_same_numbers_as_the_local_run(self):
        local, slurm = result_files(self.local), result_files(self.slurm)
        self.assertEqual(local, slurm)
        self.assertGreater(len([f for f in local if "/dem/wear_" in f]), 3, local)
        self.assertIn(os.path.join("report", "runs.csv"), local)
        for f in local:
            self.assertEqual(numbers(os.path.join(self.local, f)),
                             numbers(os.path.join(self.slurm, f)), f)

    def test_3_same_gas_fields_solved_once_each(self):
        import h5py
        for gas in ("u20", "u25"):
            with h5py.File(os.path.join(self.local, "gas", gas, "field.h5")) as a, \
                    h5py.File(os.path.join(self.slurm, "gas", gas, "field.h5")) as b:
                names = []
                a.visit(lambda n: names.append(n) if isinstance(a[n], h5py.Dataset) else None)
                self.assertTrue(names)
                for n in names:
                    self.assertTrue((a[n][()] == b[n][()]).all(), f"{gas}: {n}")
        for run, gas in (("d100_u20", "u20"), ("d500_u20", "u20"), ("d500_u25", "u25")):
            self.assertEqual(os.path.realpath(os.path.join(self.slurm, "runs", run, "field.h5")),
                             os.path.realpath(os.path.join(self.slurm, "gas", gas, "field.h5")))

    def test_4_mpi_jobs_are_two_tasks(self):
        ids = external_ids(self.log)
        seen = {}
        for slurm_id in ids.values():
            rec = job_record(slurm_id)
            self.assertIn("JobName", rec, f"SLURM job {slurm_id} no longer known to scontrol")
            rule = rec["JobName"].split(".")[1]
            seen.setdefault(rule, []).append(rec)
        self.assertEqual(len(seen.get("cfd", [])), 2, seen.keys())   # one solve per gas case
        self.assertEqual(len(seen.get("dem", [])), 3, seen.keys())
        for rule, recs in seen.items():
            for rec in recs:
                want = "2" if rule in ("cfd", "dem") else "1"
                self.assertEqual((rec["NumTasks"], rec["CPUs/Task"], rec["JobState"]),
                                 (want, "1", "COMPLETED"), rec["JobName"])
        # the ranks LIGGGHTS ran on inside the allocation
        with open(os.path.join(self.slurm, "runs", "d500_u20", "dem", "log.dem")) as f:
            self.assertIn("2 by 1 by 1 MPI processor grid", f.read())


class CancelAndResume(unittest.TestCase):
    RUN = "d500_u20"

    def test_cancelled_dem_resumes_from_its_restart_file(self):
        out = os.path.join(_tmp, "resume")
        dem = os.path.join(out, "runs", self.RUN, "dem")
        cmd = ["bash", os.path.join(REPO, "scripts", "run_study.sh"), RESUME, "--out", out,
               "--np", "2", "--snakemake-profile", PROFILE, "runs_done"]
        env = dict(os.environ, ERODEM_NO_BUILD="1")
        with open(os.path.join(_tmp, "resume_first.out"), "w") as log:
            p = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, env=env)
            job, deadline = None, time.time() + 1500
            # the dem job running, with a restart file of the wall-clock interval written
            while time.time() < deadline and p.poll() is None:
                r = subprocess.run(["squeue", "-h", "-n", f"erodem.dem.run={self.RUN}",
                                    "-t", "RUNNING", "-o", "%i"], capture_output=True, text=True)
                job = r.stdout.strip() or None
                if job and self.restart_steps(dem):
                    break
                time.sleep(0.2)
            self.assertIsNotNone(job, "the dem job never ran")
            subprocess.run(["scancel", job], check=True)
            p.wait(timeout=600)
        with open(os.path.join(dem, "in.dem")) as f:
            script = f.read()
        # the simulated-time interval in steps (0.05 s) and the gas-force period
        every = int(re.search(r"^restart (\d+) ", script, re.M).group(1))
        gas_every = int(re.search(r" every (\d+)\s", re.search(r"^fix gas .*$", script,
                                                                 re.M).group(0)).group(1))
        self.assertIn("fix wallrestart all restart/walltime interval 0.3 ", script)
        with open(log.name, encoding="utf-8", errors="replace") as f:
            first = f.read()
        self.assertNotEqual(p.returncode, 0, first[-3000:])
        self.assertIn(f"erodem: SLURM job {job} (rule dem, run {self.RUN}) CANCELLED", first)
        self.assertFalse(os.path.exists(os.path.join(out, "runs", self.RUN, "logs", "dem.json")))
        steps = self.restart_steps(dem)
        self.assertTrue(steps, "no restart file left after the cancel")
        with open(os.path.join(dem, "run.json")) as f:
            total = json.load(f)["total_steps"]
        self.assertLess(max(steps), total, "the run had ended before the cancel")
        # every file left is one of the wall clock's: off the simulated-time schedule, on a
        # gas-force step (the cancel came before the first scheduled file, at 0.05 s)
        self.assertTrue(all(n % every and n % gas_every == 0 for n in steps), (steps, every))

        rc, second = run_study(RESUME, out, "runs_done")
        self.assertEqual(rc, 0, second[-3000:])
        with open(os.path.join(out, "runs", self.RUN, "logs", "snakemake_dem.log")) as f:
            self.assertIn(f"resuming the stopped run at step {max(steps)}", f.read())
        with open(os.path.join(out, "runs", self.RUN, "logs", "dem.json")) as f:
            record = json.load(f)
        self.assertEqual((record["resumed_at_step"], record["steps"]), (max(steps), total))
        with open(os.path.join(dem, "mass_balance.json")) as f:
            balance = json.load(f)
        self.assertTrue(balance["balanced"], balance)
        self.assertAlmostEqual(balance["time_s"] / (total * record["dt_s"]), 1.0, places=6)
        # the gas case was not solved again
        self.assertNotIn("rule cfd:", second)

    @staticmethod
    def restart_steps(dem):
        steps = []
        for p in glob.glob(os.path.join(dem, "restart", "dem_*.restart")):
            m = re.search(r"dem_(\d+)\.restart$", p)
            if m and int(m.group(1)) > 0:
                steps.append(int(m.group(1)))
        return steps


class TimeLimit(unittest.TestCase):
    def test_job_past_its_limit_is_reported_with_rule_and_run(self):
        # the stand-in workflow started with the module: SLURM ends its job after 1 min (its
        # limit) + up to 30 s (slurmctld's check), Snakemake then stops
        _stub.wait(timeout=600)
        with open(os.path.join(_tmp, "timeout", "snakemake.out"), encoding="utf-8",
                  errors="replace") as f:
            text = f.read()
        self.assertNotEqual(_stub.returncode, 0, text[-3000:])
        m = re.search(r"erodem: SLURM job (\d+) \(rule dem, run stub\) TIMEOUT: stopped at its "
                      r"time limit of 1 min; raise the rule's runtime in the study file "
                      r"\(\[resources\] dem = \{ runtime = MINUTES \}\)", text)
        self.assertIsNotNone(m, text[-3000:])
        self.assertEqual(job_record(m.group(1)).get("JobState"), "TIMEOUT")
        self.assertIn("Error in rule dem:", text)


if __name__ == "__main__":
    unittest.main()
