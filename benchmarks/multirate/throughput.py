#!/usr/bin/python3
"""Study throughput on a 2-core machine (issue 12, Parallel efficiency; prints figures, not a test):
two identical multirate cases side by side at 1 rank each, against one of them at 2 ranks, in one
benchmark run.

  throughput.py GAS_CASE WORK_DIR [--fill T] [--wear T] [--mass-flow KG_S]

GAS_CASE: a solved U-bend (only read). The case is the ubend template with dem.stepping =
multirate at the quick study's capped feed (10,000 particles/s of 150 um: 4.68e-5 kg/s) unless
--mass-flow says otherwise. Phase 1 runs WORK_DIR/a and WORK_DIR/b at once on one rank each,
phase 2 WORK_DIR/c (the same values) on two ranks. For each run: the CPU time of its erodem
ranks over the whole run and over the wear window (/proc at its thermo lines, window_cpu.py) and
its wall time. On an otherwise idle 2-core machine the study's throughput at 1 rank side by side
over 2 ranks one at a time is (2-rank CPU) / (1-rank CPU) of the same work when every rank keeps
its core busy (a waiting MPI rank polls: its CPU counts); the wall-time ratio says the same when
nothing else runs. Under load both are inflated (a rank waits for a descheduled partner), the
wall times most: the CPU ratio is the one to read.
"""
import argparse
import os
import sys
import time

import window_cpu as wc


def case_values(a):
    out = a.wear / 4
    return {"dem.stepping": "multirate", "dem.fill_time": a.fill, "dem.wear_time": a.wear,
            "dem.output_interval": out, "dem.thermo_interval": out, "dem.restart_interval": 1.0,
            "particles.mass_flow": a.mass_flow}


def window(case, s, marks):
    return marks[s["total_steps"]], marks[s["total_steps"]] - marks[s["fill_steps"]]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("gas")
    ap.add_argument("work")
    ap.add_argument("--fill", type=float, default=0.1)
    ap.add_argument("--wear", type=float, default=0.02)
    ap.add_argument("--mass-flow", type=float, default=4.683e-5)
    a = ap.parse_args()
    gas = os.path.abspath(a.gas)
    if not os.path.isfile(os.path.join(gas, "field.h5")):
        sys.exit(f"throughput: {gas}/field.h5 not found (need a solved case)")
    work = os.path.abspath(a.work)
    scripts = {}
    for name in ("a", "b", "c"):
        wc.make_case("ubend", gas, os.path.join(work, name), case_values(a))
        scripts[name] = wc.write_script(os.path.join(work, name))
    print(f"machine  {os.cpu_count()} cores; load average {wc.loadavg()} (start)")
    print(f"case     ubend, multirate, feed {a.mass_flow:g} kg/s, fill {a.fill} s + window {a.wear} s")
    res = {}
    t0 = time.time()
    runs = {n: wc.Run(os.path.join(work, n), 1) for n in ("a", "b")}
    for n, r in runs.items():
        res[n] = window(n, scripts[n], r.wait()) + (time.time() - t0,)
    wall_1 = time.time() - t0
    print(f"phase 1  two cases side by side, 1 rank each: {wall_1:.0f} s wall; load {wc.loadavg()}")
    t1 = time.time()
    res["c"] = window("c", scripts["c"], wc.Run(os.path.join(work, "c"), 2).wait()) + (time.time() - t1,)
    wall_2 = time.time() - t1
    print(f"phase 2  one case on 2 ranks: {wall_2:.0f} s wall; load {wc.loadavg()}")
    for n in ("a", "b", "c"):
        cpu, win, wall = res[n]
        print(f"run {n}    {'1 rank ' if n != 'c' else '2 ranks'}: {cpu:.2f} core-s whole run, "
              f"{win:.2f} core-s in the window, {wall:.0f} s wall")
    one = 0.5 * (res["a"][0] + res["b"][0])
    one_w = 0.5 * (res["a"][1] + res["b"][1])
    print(f"CPU per case: 1 rank {one:.2f} core-s, 2 ranks {res['c'][0]:.2f} core-s: parallel "
          f"efficiency at 2 ranks {one / res['c'][0]:.0%} (window only {one_w / res['c'][1]:.0%})")
    print(f"throughput, side by side at 1 rank over 2 ranks one at a time: CPU "
          f"{res['c'][0] / one:.2f}x, wall {2 * wall_2 / wall_1:.2f}x (wall: load-dependent)")


if __name__ == "__main__":
    main()
