"""The committed study results regenerate from the committed data (issue 9).

cases/ubend/results/spheres-quick/ holds what erodem-report wrote for the quick U-bend study
(report.md, findings.json, runs.csv, run_time.csv, the figure CSVs), not the raw runs (wear
files, logs: gigabytes), so the report cannot be rebuilt whole here. What the report decides
and tabulates from per-run numbers can: runs.csv carries, per run and zone, every number the
findings and the per-run table are made of (zone peak angle, its s.e., peak rate and s.e., real
peak, totals, impacts, window), run_time.csv the dem wall time, the figure CSVs the sub-window
count. This test rebuilds the report's per-run data from those files alone and runs the
report's own code on it:

  1. decide() (erodem.post.report_findings) gives exactly the committed findings.json: the
     committed verdicts and their reasons follow from the committed per-run table under the
     current decision rules (a rule change that alters a committed verdict fails here until the
     study is rerun or its results regenerated);
  2. findings_lines() and run_table_lines() (erodem.post.report) give exactly the findings
     section and the per-run table of the committed report.md;
  3. the totals of the figure CSVs (Figs. 9b, 9c) are the totals of runs.csv;
  4. the comparison can fail: halving one run's zone-1 peak changes the findings.
What it does not prove: that the raw runs give these per-run numbers (the binning, peak finder
and batch means are tested on fixtures in test_report.py, test_binning.py and test_peaks.py).
"""
import copy
import json
import math
import os
import shutil
import tempfile
import unittest

from erodem.post.binning import DEFAULT_BIN_DEG
from erodem.post.post import read_csv_table
from erodem.post.report import findings_lines, run_table_lines
from erodem.post.report_findings import decide
from erodem.post.report_run import RunData, Timing
from erodem.post.report_study import load_study
from erodem.post.report_zones import ZoneStat

HERE = os.path.dirname(os.path.abspath(__file__))
RESULTS = os.path.join(HERE, "..", "..", "cases", "ubend", "results", "spheres-quick")


class _Profile:
    bin_deg = DEFAULT_BIN_DEG   # the committed report was made with the default bins


def committed(name):
    return os.path.join(RESULTS, name)


def load_committed_study(tmp):
    """The committed study.json, loaded by the report's own reader (which needs the run
    directories to exist: empty ones stand in for them)."""
    shutil.copy(committed("study.json"), tmp)
    with open(committed("study.json"), encoding="utf-8") as f:
        raw = json.load(f)
    for r in raw["runs"]:
        os.makedirs(os.path.join(tmp, r["case_dir"]), exist_ok=True)
    return load_study(tmp)


def sub_windows(study):
    """{run: number of sub-windows} from the figure CSVs that list it; for runs in none of them
    (checks), the profile's wear window over its output interval (how the dem stage splits it)."""
    n = {}
    for name in ("fig09b_total_wear_vs_velocity.csv", "fig09c_total_wear_vs_size.csv"):
        _, t = read_csv_table(committed(name))
        n.update({r: int(k) for r, k in zip(t["run"], t["sub_windows"])})
    pv = study.profile_values
    by_profile = int(round(pv["dem.wear_time"] / pv["dem.output_interval"]))
    return {r: n.get(r, by_profile) for r in study.runs}, by_profile, n


def rebuild(study):
    """{run: RunData} as erodem-report had it, from runs.csv, run_time.csv and sub_windows."""
    _, t = read_csv_table(committed("runs.csv"))
    _, rt = read_csv_table(committed("run_time.csv"))
    dem_s = dict(zip(rt["run"], rt["dem_wall_s"]))
    n_sub = sub_windows(study)[0]
    data = {}
    for name, run in study.runs.items():
        rows = [i for i, r in enumerate(t["run"]) if r == name]
        zones = [ZoneStat(zone=int(t["zone"][i]), lo_deg=t["zone_lo_deg"][i],
                          hi_deg=t["zone_hi_deg"][i], peak_deg=t["peak_deg"][i],
                          peak_deg_sem=t["peak_deg_sem"][i], peak=t["peak_rate_m_s"][i],
                          peak_sem=t["peak_rate_sem_m_s"][i], real_peak=bool(t["real_peak"][i]),
                          finder_peak_deg=math.nan, mean=t["zone_mean_rate_m_s"][i],
                          mean_sem=t["zone_mean_rate_sem_m_s"][i]) for i in rows]
        i = rows[0]
        data[name] = RunData(run=run, has_wear=True, prof=_Profile(), zones=zones,
                             total=t["total_wear_rate_m3_s"][i],
                             total_sem=t["total_wear_rate_sem_m3_s"][i],
                             impacts=t["impacts"][i], window_s=t["window_s"][i],
                             n_sub=n_sub[name], timing=Timing(dem_s=dem_s[name]))
    return data


def as_json(verdicts):
    """The verdicts as erodem-report writes findings.json (same fields, through JSON)."""
    return json.loads(json.dumps([{"finding": v.finding, "verdict": v.verdict, "claim": v.claim,
                                   "reasons": v.reasons, "per_run": v.per_run}
                                  for v in verdicts]))


def report_section(start, stop):
    """Lines of the committed report.md from the line after `start` up to `stop` (exclusive),
    without the blank lines at either end."""
    with open(committed("report.md"), encoding="utf-8") as f:
        lines = f.read().split("\n")
    a = lines.index(start) + 1
    b = next(i for i in range(a, len(lines)) if lines[i].startswith(stop))
    part = lines[a:b]
    while part and not part[0]:
        part.pop(0)
    while part and not part[-1]:
        part.pop()
    return part


class CommittedSpheresQuick(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="committed_results_")
        cls.study = load_committed_study(cls.tmp)
        cls.data = rebuild(cls.study)
        with open(committed("findings.json"), encoding="utf-8") as f:
            cls.findings = json.load(f)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def test_every_run_of_the_manifest_is_in_runs_csv(self):
        for name, d in self.data.items():
            self.assertEqual([z.zone for z in d.zones], [1, 2, 3], name)

    def test_findings_json_regenerates(self):
        self.assertEqual(as_json(decide(self.study, self.data)), self.findings)

    def test_report_findings_section_regenerates(self):
        got = findings_lines(decide(self.study, self.data))
        want = report_section("## Findings of the paper (docs/model.md), decided from the numbers",
                              "## Per run")
        self.assertEqual(got, want)

    def test_report_per_run_table_regenerates(self):
        want = report_section("## Per run: zone peaks, total wear rate, impacts, window, run time",
                              "Table: [runs.csv]")
        table = [line for line in want if line.startswith("|")]
        self.assertEqual(run_table_lines(self.data), table)

    def test_sub_windows_of_the_figures_match_the_profile(self):
        # the rule used for runs in no figure CSV holds for every run that is in one
        _, by_profile, listed = sub_windows(self.study)
        self.assertTrue(listed)
        self.assertEqual(set(listed.values()), {by_profile})

    def test_figure_totals_are_the_runs_totals(self):
        for name in ("fig09b_total_wear_vs_velocity.csv", "fig09c_total_wear_vs_size.csv"):
            _, t = read_csv_table(committed(name))
            for run, total, sem in zip(t["run"], t["total_wear_rate_m3_s"],
                                       t["total_wear_rate_sem_m3_s"]):
                self.assertEqual((total, sem), (self.data[run].total, self.data[run].total_sem),
                                 f"{name}: {run}")

    def test_a_changed_number_changes_the_findings(self):
        # the comparisons above can fail: the base run's zone-1 peak halved changes the
        # numbers in the findings' reasons
        data = copy.deepcopy(self.data)
        data[self.study.base_run].zones[0].peak *= 0.5
        self.assertNotEqual(as_json(decide(self.study, data)), self.findings)


if __name__ == "__main__":
    unittest.main()
