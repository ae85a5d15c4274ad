#!/usr/bin/python3
"""The multirate run's neighbour skin (or its free-flight step) against its cost (issue 12: what keeps the wall-time ratio
below the particle-step ratio; prints figures, not a test): the default U-bend at the full feed,
multirate, once per skin, all at once on 1 rank each, the wear window timed in CPU time
(window_cpu.py).

  skin_sweep.py GAS_CASE WORK_DIR [--skins 0.0025 0.0035 0.0049 0.008] [--fill T] [--wear T]
  skin_sweep.py GAS_CASE WORK_DIR --steps 2e-5 3e-5 4e-5     (dem.free_flight_step instead)

A skin is set as dem.skin (the case tool's skin is the larger of dem.skin and 8 free-flight
reaches, 4.9 mm on the default U-bend) and replaces the value of the script's `neighbor` command
(for skins below that floor; the box padding and the counting surface then keep the larger
skin of the case, which only pads more). Printed per skin: core-s per simulated second of the
window, forced neighbour rebuilds per step (fix multirate rebuilds when displacement since the
build + the step's reach exceeds skin/2), and steps taken. A larger skin rebuilds less often but
lists more triangles per particle (each one a reach-bound test per long step) and bins more per
triangle at a rebuild. With --steps, one run per dem.free_flight_step at the case tool's skin
(8 reaches of the step): the cost of the long steps goes as 1/Dt, the sub-stepped fraction grows
with Dt (docs/multirate.md "The measurement"), the results change within the free-flight error.
"""
import argparse
import os
import re
import sys
import threading

import window_cpu as wc


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("gas")
    ap.add_argument("work")
    ap.add_argument("--skins", type=float, nargs="+", default=[0.0025, 0.0035, 0.0049, 0.008])
    ap.add_argument("--steps", type=float, nargs="+", default=None)
    ap.add_argument("--fill", type=float, default=0.045)
    ap.add_argument("--wear", type=float, default=0.01)
    a = ap.parse_args()
    gas = os.path.abspath(a.gas)
    if not os.path.isfile(os.path.join(gas, "field.h5")):
        sys.exit(f"skin_sweep: {gas}/field.h5 not found (need a solved case)")
    print(f"machine  {os.cpu_count()} cores; load average {wc.loadavg()} (start)")
    cases = {}
    out = a.wear / 5
    common = {"dem.stepping": "multirate", "dem.fill_time": a.fill, "dem.wear_time": a.wear,
              "dem.output_interval": out, "dem.thermo_interval": out, "dem.restart_interval": 1.0}
    for x in a.steps or a.skins:
        name = f"step{x:g}s" if a.steps else f"skin{x * 1e3:g}mm"
        key = "dem.free_flight_step" if a.steps else "dem.skin"
        case = os.path.join(os.path.abspath(a.work), name)
        wc.make_case("ubend", gas, case, {**common, key: x})
        cases[x] = case
    res = {}

    def one(x):
        patch = None if a.steps else (lambda text: re.sub(
            r"^neighbor \S+ bin", f"neighbor {x:g} bin", text, count=1, flags=re.M))
        res[x] = wc.measure(cases[x], 1, patch=patch)

    threads = [threading.Thread(target=one, args=(s,)) for s in cases]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    print(f"{'Dt [s]' if a.steps else 'skin [mm]':>9s} {'core-s/sim-s':>13s} "
          f"{'rebuilds/step':>13s} {'taken':>10s} {'sub-stepped':>11s} {'in flight':>9s}")
    for x in a.steps or a.skins:
        if x not in res:
            continue
        r = res[x]
        print(f"{x if a.steps else x * 1e3:9.3g} {r['cpu'] / r['sim_s']:13.1f} "
              f"{r['rebuilds'] / r['steps']:13.3f} {r['taken']:10.4g} {r['substepped']:11.0f} "
              f"{r['inflight_end']:9.0f}")
    print(f"load average {wc.loadavg()} (end)")


if __name__ == "__main__":
    main()
