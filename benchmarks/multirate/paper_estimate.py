#!/usr/bin/python3
"""Whole-study cost of a study profile from measured rates (issue 12: the paper-statistics
profile must fit in 24 h on 2 cores). Prints a table per run and the total; not a test.

  paper_estimate.py [--study cases/ubend/spheres.toml] [--profile paper-multirate]
                    [--cores 2] [--budget-h 24] [--ranks N] [--rate RUN=CORE_S_PER_SIM_S ...]
                    [--rates rates.json ...] [--sample S] [--scale-velocity] [MEASURED_CASE ...]

MEASURED_CASE: erodem cases that ran (or are running) the dem stage with the profile's stepping,
e.g. the runs of a quick study (runs/study-ubend-spheres-quick-multirate/runs/*) or the profile's
own runs in progress. A case's rate is the core-seconds per simulated second over the thermo
lines at or after its fill (the pipe filled: the steady cost): LIGGGHTS' `cpu` column (wall
seconds since the run's start) x ranks (logs/dem.json, else --ranks). Taken on a loaded machine
the wall clock overstates the CPU time, so the estimate errs high. A case measures the profile's
run of the same particle diameter and gas velocity (and shape, drag, coarse graining: the run
name), scaled by the profile's feed over the case's (cost ~ particles in flight ~ feed in this
dilute one-way flow; docs/study.md "Feed"); --rate gives a rate by hand (core-s per simulated
second at the profile's feed of that run); --rates takes rates.py's JSON (CPU time in a window
after the fill, by run name, scaled by feed the same way). --sample S: a MEASURED_CASE whose dem
stage is running is measured in CPU time instead, from /proc over S seconds of wall clock (its
erodem processes, by working directory). --scale-velocity: a run without a measurement of its
own takes the rate of the measured run of the same diameter at another gas velocity, times the
velocity ratio (particles in flight ~ feed x pipe length / gas velocity: study_resources.py);
marked as scaled. Cost of a run = rate x (fill + wear) of the profile's
run, as the dem stage rounds them to whole output intervals (the fill at the window's rate:
high, the pipe is filling). Wall time on `--cores` cores =
total / cores: the study's runs side by side at 1 rank each (benchmarks/multirate/throughput.py).
"""
import argparse
import glob
import json
import os
import re
import sys
import time
import tomllib

from erodem.case import dem_script
from erodem.case.params import load_case
from erodem.case.study import expand

TOP = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def key(v):
    """What a measured case and a profile run must share (the run name without the feed)."""
    return (round(v["particles.diameter"] * 1e6, 3), round(v["gas.velocity"], 3),
            v.get("particles.shape", "sphere"), v.get("particles.drag", "difelice"),
            v.get("particles.coarse_graining", 1.0), v.get("dem.stepping"))


def measured_rate(case, ranks_default):
    """(core-s per simulated s after the fill, case values, how): from dem/log.dem."""
    v = load_case(os.path.join(case, "case.toml"))
    ranks = ranks_default
    dem_json = os.path.join(case, "logs", "dem.json")
    if os.path.isfile(dem_json):
        with open(dem_json) as f:
            ranks = json.load(f).get("ranks", ranks)
    rows, header = [], None
    with open(os.path.join(case, "dem", "log.dem")) as f:
        for line in f:
            w = line.split()
            if w[:1] == ["Step"]:
                header = w
                continue
            if header and len(w) == len(header):
                try:
                    rows.append(dict(zip(header, map(float, w))))
                except ValueError:
                    header = None if not w[0].isdigit() else header
    fill = v["dem.fill_time"]
    after = [r for r in rows if r["t"] >= fill - 1e-12]
    # a resumed run restarts LIGGGHTS' clock: use the longest stretch of one run
    best = None
    seg = []
    for r in after:
        if seg and r["CPU"] < seg[-1]["CPU"]:
            seg = []
        seg.append(r)
        if len(seg) >= 2 and (best is None or seg[-1]["t"] - seg[0]["t"] > best[0]):
            best = (seg[-1]["t"] - seg[0]["t"], seg[0], seg[-1])
    if best is None or best[0] <= 0:
        return None, v, f"{case}: fewer than two thermo lines after the fill ({fill} s)"
    _, a, b = best
    rate = ranks * (b["CPU"] - a["CPU"]) / (b["t"] - a["t"])
    how = (f"{os.path.relpath(case)}: {ranks} rank(s) x {b['CPU'] - a['CPU']:.0f} s wall over "
           f"t = {a['t']:.3g}..{b['t']:.3g} s at {v['particles.mass_flow']:.3g} kg/s, "
           f"{b['inflight']:.0f} in flight")
    return rate, v, how


def erodem_pids(dem_dir):
    """The erodem processes running in dem_dir (their working directory)."""
    pids = []
    for p in glob.glob("/proc/[0-9]*"):
        try:
            if os.readlink(os.path.join(p, "cwd")) == dem_dir:
                with open(os.path.join(p, "comm")) as f:
                    if f.read().strip() == "erodem":
                        pids.append(int(os.path.basename(p)))
        except OSError:
            pass
    return pids


def cpu_of(pids):
    tick = os.sysconf("SC_CLK_TCK")
    total = 0.0
    for p in pids:
        try:
            with open(f"/proc/{p}/stat") as f:
                fields = f.read().rsplit(")", 1)[1].split()
            total += (int(fields[11]) + int(fields[12])) / tick
        except OSError:
            pass
    return total


def last_time(log):
    """The simulated time [s] of the last thermo line of a LIGGGHTS log."""
    t = None
    with open(log) as f:
        for line in f:
            w = line.split()
            if len(w) >= 9 and re.fullmatch(r"\d+", w[0]):
                try:
                    t = float(w[1])
                except ValueError:
                    pass
    return t


def sampled_rate(case, seconds):
    """(core-s per simulated s over `seconds` of wall clock, case values, how) of a running dem
    stage, from /proc; None if it is not running or not past its fill."""
    v = load_case(os.path.join(case, "case.toml"))
    dem = os.path.realpath(os.path.join(case, "dem"))
    log = os.path.join(dem, "log.dem")
    pids = erodem_pids(dem)
    t0 = last_time(log) if pids else None
    if t0 is None or t0 < v["dem.fill_time"]:
        return None, v, f"{case}: no running dem stage past its fill"
    c0 = cpu_of(pids)
    while last_time(log) == t0:
        time.sleep(0.2)
    t0, c0 = last_time(log), cpu_of(pids)
    time.sleep(seconds)
    t1 = last_time(log)
    while last_time(log) == t1:
        time.sleep(0.2)
    t1, c1 = last_time(log), cpu_of(pids)
    how = (f"{os.path.relpath(case)}: {len(pids)} rank(s), {c1 - c0:.1f} s CPU (/proc) over "
           f"t = {t0:.4g}..{t1:.4g} s at {v['particles.mass_flow']:.3g} kg/s")
    return (c1 - c0) / (t1 - t0), v, how


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("cases", nargs="*")
    ap.add_argument("--study", default=os.path.join(TOP, "cases", "ubend", "spheres.toml"))
    ap.add_argument("--profile", default="paper-multirate")
    ap.add_argument("--cores", type=int, default=2)
    ap.add_argument("--budget-h", type=float, default=24.0)
    ap.add_argument("--ranks", type=int, default=1)
    ap.add_argument("--rate", action="append", default=[], metavar="RUN=CORE_S_PER_SIM_S")
    ap.add_argument("--rates", action="append", default=[], metavar="RATES_JSON")
    ap.add_argument("--sample", type=float, default=0.0, metavar="S")
    ap.add_argument("--scale-velocity", action="store_true")
    a = ap.parse_args()
    study = expand(a.study, a.profile)
    with open(a.study, "rb") as f:
        template = tomllib.load(f)["study"]["template"]
    measured = {}
    for case in a.cases:
        rate, v, how = (sampled_rate(case, a.sample) if a.sample > 0
                        else measured_rate(case, a.ranks))
        if rate is None:
            print(f"skipped: {how}")
            continue
        measured[key(v)] = (rate, v["particles.mass_flow"], how)
    by_hand = dict(kv.split("=", 1) for kv in a.rate)
    for path in a.rates:      # rates.py: spheres, Di Felice, no coarse graining, multirate
        with open(path) as f:
            for name, r in json.load(f).items():
                k = (round(r["diameter_m"] * 1e6, 3), round(r["gas_velocity_m_s"], 3), "sphere",
                     "difelice", 1.0, "multirate")
                measured.setdefault(k, (r["rate_core_s_per_sim_s"], r["mass_flow_kg_s"],
                                        f"{os.path.relpath(path)} {name}: {r['cpu_s']:.1f} s CPU "
                                        f"over {r['window_s']:.3g} s after {r['fill_s']:g} s fill"))
    tmpl = load_case(os.path.join(TOP, "cases", "templates", f"{template}.toml"))
    total, missing = 0.0, []
    print(f"study {a.study}, profile {a.profile}: {len(study['runs'])} runs")
    print(f"{'run':28s} {'kg/s':>9s} {'sim s':>6s} {'core-s/sim-s':>13s} {'core-h':>7s}  source")
    for r in study["runs"]:
        v = dict(tmpl)
        v.update(r["values"] if "values" in r else {})
        for s in r["sets"]:
            k, val = s.split("=", 1)
            v[k] = type(tmpl[k])(val) if k in tmpl and not isinstance(tmpl[k], str) else val
        # the dem stage's own step counts: fill and window rounded to whole output intervals
        dt = dem_script.contact_settings(v)["dt"]
        sim = dem_script.run_steps(v, dt)["total_steps"] * dt
        if r["name"] in by_hand:
            rate, src = float(by_hand[r["name"]]), "--rate"
        elif key(v) in measured:
            m_rate, m_flow, how = measured[key(v)]
            rate = m_rate * v["particles.mass_flow"] / m_flow
            src = how + (f" (x {v['particles.mass_flow'] / m_flow:.3g} feed)"
                         if abs(v["particles.mass_flow"] / m_flow - 1) > 1e-6 else "")
        elif a.scale_velocity and any(k[0] == key(v)[0] and k[2:] == key(v)[2:] for k in measured):
            k = next(k for k in measured if k[0] == key(v)[0] and k[2:] == key(v)[2:])
            m_rate, m_flow, how = measured[k]
            f = v["particles.mass_flow"] / m_flow * k[1] / v["gas.velocity"]
            rate = m_rate * f
            src = f"SCALED x {f:.3g} (gas velocity {k[1]:g} -> {v['gas.velocity']:g}) from {how}"
        else:
            missing.append(r["name"])
            print(f"{r['name']:28s} {v['particles.mass_flow']:9.3g} {sim:6.3g} {'-':>13s} "
                  f"{'-':>7s}  not measured")
            continue
        ch = rate * sim / 3600
        total += ch
        print(f"{r['name']:28s} {v['particles.mass_flow']:9.3g} {sim:6.3g} {rate:13.1f} "
              f"{ch:7.2f}  {src}")
    wall = total / a.cores
    print(f"total {total:.1f} core-h = {wall:.1f} h on {a.cores} cores side by side "
          f"(budget {a.budget_h:g} h): " + ("fits" if wall <= a.budget_h else "does NOT fit")
          + (f"; lower bound, not measured: {', '.join(missing)}" if missing else ""))
    return 0 if not missing else 1


if __name__ == "__main__":
    sys.exit(main())
