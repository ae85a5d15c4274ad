#!/usr/bin/python3
"""Multirate against fixed stepping on the default U-bend at the full feed, side by side in one
benchmark run (issue 12, Performance; prints figures, not a test): particle-steps and core-seconds
per simulated second of the wear window, and their ratios.

  ubend_ratio.py GAS_CASE WORK_DIR [--fill T] [--wear T] [--np N] [--perf] [--set KEY=VALUE ...]

GAS_CASE: a solved U-bend (erodem-case run --until export; only read). Two cases of the ubend
template (feed 0.000208 kg/s, the same seed) in WORK_DIR/fixed and WORK_DIR/multirate, linked to
it, differing only in dem.stepping; the dem stage's own script (window_cpu.py) runs in each, one
after the other, with the CPU time of the erodem ranks read at the end of the fill and at the end.
Particle-steps: fixed = particles in flight x steps (thermo table); multirate = steps taken (long
steps + contact sub-steps, fix multirate's counters, at dt_c each sub-step). --perf: the
multirate case once more under `perf record` (WORK_DIR/multirate.perf.data; report with
`perf report -i ... --no-children --sort symbol`).
"""
import argparse
import os
import sys
import time

import window_cpu as wc


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("gas")
    ap.add_argument("work")
    ap.add_argument("--fill", type=float, default=0.045)
    ap.add_argument("--wear", type=float, default=0.01)
    ap.add_argument("--np", type=int, default=1)
    ap.add_argument("--perf", action="store_true")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    a = ap.parse_args()
    gas = os.path.abspath(a.gas)
    if not os.path.isfile(os.path.join(gas, "field.h5")):
        sys.exit(f"ubend_ratio: {gas}/field.h5 not found (need a solved case)")
    extra = dict(kv.split("=", 1) for kv in a.set)
    print(f"machine  {os.cpu_count()} cores; load average {wc.loadavg()} (start); {a.np} rank(s)")
    print(f"window   fill {a.fill} s, then {a.wear} s timed (CPU of the erodem ranks, /proc)")
    t0 = time.time()
    res = {}
    for stepping in ("fixed", "multirate"):
        case = os.path.join(os.path.abspath(a.work), stepping)
        out = a.wear / 5
        wc.make_case("ubend", gas, case, {"dem.stepping": stepping, "dem.fill_time": a.fill,
                                          "dem.wear_time": a.wear, "dem.output_interval": out,
                                          "dem.thermo_interval": out, "dem.restart_interval": 1.0,
                                          **extra})
        res[stepping] = wc.measure(case, a.np)
        r = res[stepping]
        print(f"{stepping:9s} dt {r['dt']:.4g} s, {r['steps']} steps in the window, "
              f"{r['inflight_end']:.0f} in flight at the end, window {r['cpu']:.2f} core-s "
              f"(whole run {r['cpu_all']:.2f}), particle-steps taken {r['taken']:.4g}")
        if "long" in r:
            print(f"          long {r['long']:.0f}, sub-stepped {r['substepped']:.0f} "
                  f"({100 * r['substepped'] / max(1, r['long'] + r['substepped']):.3f} % of global "
                  f"particle-steps) x N = {r['N']}, forced neighbour rebuilds {r['rebuilds']:.0f} "
                  f"in {r['steps']} steps")
    f, m = res["fixed"], res["multirate"]
    fps, mps = f["cpu"] / f["sim_s"], m["cpu"] / m["sim_s"]
    print(f"core-s per simulated s: fixed {fps:.1f}, multirate {mps:.1f}; ratio {fps / mps:.1f}x")
    print(f"particle-steps per simulated s: fixed {f['taken'] / f['sim_s']:.4g}, multirate "
          f"{m['taken'] / m['sim_s']:.4g}; ratio {f['taken'] / m['taken']:.1f}x")
    print(f"ns per particle-step: fixed {1e9 * f['cpu'] / f['taken']:.1f}, multirate "
          f"{1e9 * m['cpu'] / m['taken']:.1f}; us per global step: fixed "
          f"{1e6 * f['cpu'] / f['steps']:.1f}, multirate {1e6 * m['cpu'] / m['steps']:.1f}")
    if a.perf:
        case = os.path.join(os.path.abspath(a.work), "multirate")
        wc.measure(case, a.np, perf=os.path.join(os.path.abspath(a.work), "multirate.perf.data"))
        print(f"perf data: {a.work}/multirate.perf.data")
    print(f"took {time.time() - t0:.0f} s wall; load average {wc.loadavg()} (end)")


if __name__ == "__main__":
    main()
