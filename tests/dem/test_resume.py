"""The dem stage resumes a stopped run from its latest restart file (docs/dem_stage.md "Restart
files"), and the `reset_time` command it relies on (liggghts_plugins/command_reset_time.h).

What must hold: a run stopped after a restart file (simulated by removing everything written
after it, as a kill would leave it) and run again gives exactly the files of the uninterrupted
run - wear CSV, impacts CSV, mass balance - because the restart steps fall on gas-force
evaluation steps and reset_time puts the clock back to step x dt; a changed case starts over;
restart files on the wall clock (dem.restart_wall_interval, fix restart/walltime) leave the run's
results as they are and a run resumes from one of them; a run stopped after the feed's last
batch resumes too (without feeding more); reset_time sets the time of the current step and
rejects what is not a time.
"""
import glob
import json
import os
import re
import shutil
import unittest

import dem_util as du
from require import require_tools, require_programs

def step_of(path):
    m = re.search(r"_(\d+)\.[a-z]+$", os.path.basename(path))
    return int(m.group(1)) if m else None


def csv_rows(path):
    with open(path, encoding="utf-8") as f:
        lines = [l.strip().split(",") for l in f if not l.startswith("#") and l.strip()]
    return lines[0], lines[1:]


def impact_rows(path, t_from, t_to):
    """(time, particle, tri, vx, vy, vz) of the impacts in [t_from, t_to] of an impacts CSV."""
    head, rows = csv_rows(path)
    cols = [head.index(c) for c in ("time_s", "particle", "tri", "vx_m_s", "vy_m_s", "vz_m_s")]
    out = [[float(r[c]) for c in cols] for r in rows]
    return [r for r in out if t_from <= r[0] <= t_to]


def total_energy(path):
    head, rows = csv_rows(path)
    i = head.index("E_shear_J")
    return sum(float(r[i]) for r in rows)


class Resume(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        require_tools("erodem", "erodem-case", "foam2h5")
        require_programs("blockMesh")
        cls.tmp = du.new_tmp("dem_resume_")
        cls.case = os.path.join(cls.tmp, "case")
        du.new_case(cls.case, du.SMALL_UBEND_SETS, cls.tmp)
        cls.rc, cls.out = du.case_tool("run", cls.case, "--np", "2", "--until", "dem", cwd=cls.tmp)
        # the uninterrupted run's results
        cls.straight = os.path.join(cls.tmp, "straight")
        shutil.copytree(os.path.join(cls.case, "dem"), cls.straight,
                        ignore=shutil.ignore_patterns("restart"))

    @classmethod
    def tearDownClass(cls):
        du.shutil.rmtree(cls.tmp, ignore_errors=True)

    def stop_after_restart(self, k):
        """Leave the case as a run killed just after its k-th restart file: later restarts,
        results and the stage summary gone. Returns that restart's step."""
        dem = os.path.join(self.case, "dem")
        restarts = sorted((n, p) for p in glob.glob(os.path.join(dem, "restart", "*.restart"))
                          for n in [step_of(p)] if n is not None)
        step = restarts[k][0]
        for n, p in restarts[k + 1:]:
            os.remove(p)
        os.remove(os.path.join(dem, "restart", "dem_final.restart"))
        for p in glob.glob(os.path.join(dem, "*_*.*")):
            n = step_of(p)
            if n is not None and n > step and not p.endswith(".dem"):
                os.remove(p)
        os.remove(os.path.join(self.case, "logs", "dem.json"))
        return step

    def test_1_resumed_run_continues_the_uninterrupted_one(self):
        self.assertEqual(self.rc, 0, self.out[-3000:])
        step = self.stop_after_restart(2)
        left = glob.glob(os.path.join(self.case, "dem", "wear_*.csv"))
        self.assertLess(len(left), len(glob.glob(os.path.join(self.straight, "wear_*.csv"))))
        rc, out = du.case_tool("run", self.case, "--np", "2", "--until", "dem", cwd=self.tmp)
        self.assertEqual(rc, 0, out[-3000:])
        self.assertIn(f"resuming the stopped run at step {step}", out)
        # the clock was put back: progress continues at step x dt, not at 0
        with open(os.path.join(self.case, "logs", "dem.json")) as f:
            dt = json.load(f)["dt_s"]
        self.assertIn(f"(t = {step * dt:.6g} s)", out)
        mine = sorted(glob.glob(os.path.join(self.case, "dem", "wear_*.csv")), key=step_of)
        theirs = sorted(glob.glob(os.path.join(self.straight, "wear_*.csv")), key=step_of)
        self.assertEqual([os.path.basename(p) for p in mine], [os.path.basename(p) for p in theirs])
        # Right after the resume the particles are those of the uninterrupted run to round-off
        # (measured: velocities of the 8 impacts in the first ms agree to 9.6e-8 m/s); later,
        # as in any granular flow, round-off grows (measured: 4e-7 on the first wear file after the resume, 4 % on
        # the last total). So: the same impacts, particles, triangles and times in the first
        # millisecond, velocities to 1e-6 m/s, the first wear file's total to 1e-5.
        t0 = step * dt
        first = [sum((impact_rows(q, t0, t0 + 1e-3)
                      for q in sorted(glob.glob(os.path.join(d, "impacts_*.csv")), key=step_of)),
                     []) for d in (os.path.join(self.case, "dem"), self.straight)]
        self.assertGreater(len(first[1]), 3)
        self.assertEqual([r[:3] for r in first[0]], [r[:3] for r in first[1]])
        for a, b in zip(*first):
            for va, vb in zip(a[3:], b[3:]):
                self.assertAlmostEqual(va, vb, delta=1e-6 * max(1.0, abs(vb)))
        after = next(i for i, p in enumerate(theirs) if step_of(p) > step)
        e_mine, e_theirs = total_energy(mine[after]), total_energy(theirs[after])
        self.assertAlmostEqual(e_mine / e_theirs, 1.0, delta=1e-5)
        with open(os.path.join(self.case, "dem", "mass_balance.json")) as f:
            mb = json.load(f)
        with open(os.path.join(self.straight, "mass_balance.json")) as f:
            ref = json.load(f)
        self.assertEqual(mb, ref)
        self.assertGreater(ref["out_through_outlet"]["particles"], 0)
        # the window flow joins the stopped run's progress lines with the resumed run's
        with open(os.path.join(self.case, "logs", "dem.json")) as f:
            summary = json.load(f)
        self.assertEqual(summary["resumed_at_step"], step)
        self.assertLess(summary["window_flow"]["from_s"], step * dt - 0.01)   # the fill end
        self.assertGreater(summary["window_flow"]["to_s"], 0.0499)              # the run's end

    def test_2_changed_case_starts_over(self):
        path = os.path.join(self.case, "case.toml")
        with open(path, encoding="utf-8") as f:
            text = f.read()
        self.stop_after_restart(1)
        with open(path, "w", encoding="utf-8") as f:
            f.write(re.sub(r"^friction = 0\.3", "friction = 0.31", text, count=1, flags=re.M))
        try:
            rc, out = du.case_tool("run", self.case, "--np", "2", "--until", "dem", cwd=self.tmp)
        finally:
            with open(path, "w", encoding="utf-8") as f:
                f.write(text)
        self.assertEqual(rc, 0, out[-3000:])
        self.assertNotIn("resuming", out)
        # a fresh run: every result file again, from the start of the window
        self.assertEqual(len(glob.glob(os.path.join(self.case, "dem", "wear_*.csv"))),
                         len(glob.glob(os.path.join(self.straight, "wear_*.csv"))))

    def dem_values(self, **values):
        """Sets these [dem] values in case.toml (kept: test_4 continues test_3's run)."""
        path = os.path.join(self.case, "case.toml")
        with open(path, encoding="utf-8") as f:
            text = f.read()
        for key, value in values.items():
            line = f"{key} = {value}"
            if re.search(rf"^{key} = ", text, flags=re.M):
                text = re.sub(rf"^{key} = .*$", line, text, count=1, flags=re.M)
            else:
                text = re.sub(r"^(restart_interval = .*)$", lambda m: m.group(1) + "\n" + line,
                              text, count=1, flags=re.M)
            self.assertIn(line, text)
        with open(path, "w", encoding="utf-8") as f:
            f.write(text)

    def restart_steps(self):
        return sorted(n for p in glob.glob(os.path.join(self.case, "dem", "restart", "*.restart"))
                      for n in [step_of(p)] if n is not None)

    def mass_balance(self, dem_dir):
        with open(os.path.join(dem_dir, "mass_balance.json")) as f:
            return json.load(f)

    def test_3_wall_time_restarts(self):
        # One more run of the case: restart files also on a wall-clock interval (fix
        # restart/walltime, on gas-force steps) and, for test_4, one simulated-time file after
        # the feed's last batch (its INFO line: "... within E steps", up to one batch period
        # before the run's end): restart_interval = that step's time.
        with open(os.path.join(self.straight, "log.dem"), encoding="utf-8") as f:
            end = int(re.search(r"particles \(mass \S+\) within (\d+) steps", f.read()).group(1))
        with open(os.path.join(self.straight, "run.json")) as f:
            total = json.load(f)["total_steps"]
        with open(os.path.join(self.case, "logs", "dem.json")) as f:
            dt = json.load(f)["dt_s"]
        late = (end + total) // 2 // 50 * 50          # a gas-force step between the two
        self.assertTrue(end <= late < total and 2 * late > total, (end, late, total))
        type(self).late, type(self).end, type(self).total = late, end, total
        # The wall interval from the uninterrupted run's own loop time (LIGGGHTS' "Loop time of
        # T"), so that about eight files fall within the run on a fast or a loaded machine alike
        with open(os.path.join(self.straight, "log.dem"), encoding="utf-8") as f:
            loop = sum(float(t) for t in re.findall(r"Loop time of (\S+)", f.read()))
        wall_interval = round(max(loop / 8.0, 0.01), 3)
        self.dem_values(restart_interval=repr(late * dt), restart_wall_interval=wall_interval)
        rc, out = du.case_tool("run", self.case, "--np", "2", "--until", "dem", cwd=self.tmp)
        self.assertEqual(rc, 0, out[-3000:])
        self.assertNotIn("resuming", out)    # another script: a fresh run
        dem = os.path.join(self.case, "dem")
        with open(os.path.join(dem, "in.dem")) as f:
            script = f.read()
        self.assertIn(f"fix wallrestart all restart/walltime interval {float(wall_interval)!r} every 50",
                      script)
        self.assertIn(f"\nrestart {late} restart/dem_*.restart", script)
        steps = self.restart_steps()
        by_wall = [n for n in steps if n % late]
        self.assertIn(late, steps)
        self.assertGreaterEqual(len(by_wall), 2, steps)
        self.assertTrue(all(n % 50 == 0 for n in by_wall), by_wall)   # dem.gas_every = 50
        whole = type(self).whole = os.path.join(self.tmp, "with_wall_restarts")
        shutil.copytree(dem, whole, ignore=shutil.ignore_patterns("restart"))
        # the same result files as the run without them; the same feed, balanced
        self.assertEqual(result_names(whole), result_names(self.straight))
        self.assertEqual(self.mass_balance(whole)["inserted"],
                         self.mass_balance(self.straight)["inserted"])
        self.assertTrue(self.mass_balance(whole)["balanced"])
        # stopped after the last wall-clock file: resumes from it, to the run's end
        step = self.stop_after_restart(steps.index(by_wall[-1]))
        rc, out = du.case_tool("run", self.case, "--np", "2", "--until", "dem", cwd=self.tmp)
        self.assertEqual(rc, 0, out[-3000:])
        self.assertIn(f"resuming the stopped run at step {step}", out)
        self.assertEqual(self.mass_balance(dem), self.mass_balance(whole))
        self.assertEqual(result_names(dem), result_names(whole))
        # the first wear file after the resume: the same total as the uninterrupted run's, to
        # round-off grown over the steps in between. Wider than test_1's 1e-5: every wall-clock
        # file forces a neighbour rebuild on a step the clock chooses, which reorders force sums,
        # so the two runs differ at round-off from the resume on (1.7e-5 measured on an idle
        # machine). test_1 checks the resume itself at 1e-5; the mass balance above is exact.
        first = min((p for p in glob.glob(os.path.join(whole, "wear_*.csv"))
                     if step_of(p) > step), key=step_of)
        mine = os.path.join(dem, os.path.basename(first))
        self.assertAlmostEqual(total_energy(mine) / total_energy(first), 1.0, delta=2e-4)

    def test_4_resume_after_the_feed_ended(self):
        # test_3's run, stopped after its file written past the feed's last batch
        self.assertTrue(hasattr(type(self), "late"), "needs test_3's run")
        late, end, total = self.late, self.end, self.total
        self.assertLess(end, total - 100)       # the feed does end before the run
        step = self.stop_after_restart(self.restart_steps().index(late))
        rc, out = du.case_tool("run", self.case, "--np", "2", "--until", "dem", cwd=self.tmp)
        self.assertEqual(rc, 0, out[-3000:])
        self.assertIn(f"resuming the stopped run at step {step}", out)
        self.assertIn(f"the feed had ended (last batch at step {end})", out)
        with open(os.path.join(self.case, "dem", "in.resume.dem")) as f:
            self.assertIn(f" start {total + 1} &", f.read())
        resumed = self.mass_balance(os.path.join(self.case, "dem"))
        # nothing fed after the file, the counts taken back from it: the run's balance
        self.assertEqual(resumed, self.mass_balance(self.whole))
        self.assertTrue(resumed["balanced"], resumed)


def result_names(dem_dir):
    return sorted(os.path.basename(p) for p in glob.glob(os.path.join(dem_dir, "*_*.csv")))


class ResetTime(unittest.TestCase):
    SCRIPT = """atom_style granular
atom_modify map array sort 0 0
boundary f f f
newton off
communicate single vel yes
units si
region box block 0 1 0 1 0 1 units box
create_box 1 box
fix m1 all property/global kn peratomtypepair 1 2100
fix m2 all property/global kt peratomtypepair 1 600
fix m3 all property/global gamman peratomtypepair 1 0
fix m4 all property/global gammat peratomtypepair 1 0
fix m5 all property/global coefficientFriction peratomtypepair 1 0.3
pair_style gran model hooke/stiffness tangential history
pair_coeff * *
create_atoms 1 single 0.5 0.5 0.5
set atom 1 diameter 0.01 density 2650
fix integr all nve/sphere
timestep 0.001
variable t equal time
thermo_style custom step v_t
run 10
reset_time 1.5
run 10
print "TIME_AFTER ${t}"
"""

    def run_script(self, text):
        require_tools("erodem")
        tmp = du.new_tmp("reset_time_")
        try:
            with open(os.path.join(tmp, "in.t"), "w") as f:
                f.write(text)
            return du.run([os.path.join(du.bin_dir(), "erodem"), "-in", "in.t", "-echo", "none",
                           "-log", "none"], tmp)
        finally:
            shutil.rmtree(tmp, ignore_errors=True)

    def test_sets_the_time_of_the_current_step(self):
        rc, out = self.run_script(self.SCRIPT)
        self.assertEqual(rc, 0, out[-2000:])
        # 1.5 s at step 10, then 10 steps of 1 ms: 1.51 s (hand calculation)
        self.assertAlmostEqual(float(re.search(r"TIME_AFTER (\S+)", out).group(1)), 1.51,
                               places=12)

    def test_rejects_what_is_not_a_time(self):
        for arg, expect in (("abc", "reset_time: 'abc' is not a time"),
                            ("-1", "reset_time: '-1' is not a time"),
                            ("", "reset_time: expected one value")):
            rc, out = self.run_script(self.SCRIPT.replace("reset_time 1.5", f"reset_time {arg}"))
            self.assertNotEqual(rc, 0)
            self.assertIn(expect, out)


if __name__ == "__main__":
    unittest.main()
