#!/usr/bin/python3
"""Measured multirate rates for the study cost estimate (paper_estimate.py; prints figures, not a
test): core-seconds per simulated second of U-bend runs at several particle diameters, each in a
window after the fill, all run at once on 1 rank each.

  rates.py GAS_CASE WORK_DIR [--diameters 60e-6 100e-6 ...] [--particle-rate 10000]
           [--fill T] [--wear T] [--out rates.json]

GAS_CASE: a solved U-bend (only read): its gas velocity is the runs'. Each diameter gets a case of
the ubend template with dem.stepping = multirate and the study's feed cap (mass flow =
min(0.000208 kg/s, particle_rate x particle mass), as the study's particle_rate does); the window
[fill, fill + wear] is timed in CPU time (window_cpu.py). The JSON output ({run name: {rate,
mass_flow, ...}}) is paper_estimate.py's --rates input.
"""
import argparse
import json
import math
import os
import sys
import tomllib

import window_cpu as wc

NOMINAL = 0.000208     # kg/s, the paper's feed (the ubend template's particles.mass_flow)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("gas")
    ap.add_argument("work")
    ap.add_argument("--diameters", type=float, nargs="+", default=[60e-6, 100e-6, 150e-6, 200e-6, 250e-6])
    ap.add_argument("--particle-rate", type=float, default=10000.0)
    ap.add_argument("--fill", type=float, default=0.15)
    ap.add_argument("--wear", type=float, default=0.02)
    ap.add_argument("--out", default=None)
    a = ap.parse_args()
    gas = os.path.abspath(a.gas)
    if not os.path.isfile(os.path.join(gas, "field.h5")):
        sys.exit(f"rates: {gas}/field.h5 not found (need a solved case)")
    with open(os.path.join(gas, "case.toml"), "rb") as f:
        c = tomllib.load(f)
    u, rho = c["gas"]["velocity"], c["particles"]["density"]
    work = os.path.abspath(a.work)
    print(f"machine  {os.cpu_count()} cores; load average {wc.loadavg()} (start)")
    cases = {}
    for d in a.diameters:
        m_p = rho * math.pi / 6 * d ** 3
        flow = min(NOMINAL, a.particle_rate * m_p) if a.particle_rate > 0 else NOMINAL
        name = f"d{d * 1e6:g}_u{u:g}"
        case = os.path.join(work, name)
        out = a.wear / 4
        wc.make_case("ubend", gas, case, {"dem.stepping": "multirate", "particles.diameter": d,
                                          "particles.mass_flow": flow, "dem.fill_time": a.fill,
                                          "dem.wear_time": a.wear, "dem.output_interval": out,
                                          "dem.thermo_interval": out, "dem.restart_interval": 1.0})
        cases[name] = (case, flow)
    # all at once (the measure is CPU time, not wall): threads only wait on the processes
    import threading
    res = {}

    def one(name):
        res[name] = wc.measure(cases[name][0], 1)

    threads = [threading.Thread(target=one, args=(n,)) for n in cases]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    out = {}
    print(f"{'run':16s} {'kg/s':>9s} {'N':>5s} {'in flight':>9s} {'core-s/sim-s':>13s} "
          f"{'sub-stepped %':>13s} {'taken/s':>10s} {'ns/taken':>9s}")
    for name, (case, flow) in cases.items():
        if name not in res:
            continue
        r = res[name]
        rate = r["cpu"] / r["sim_s"]
        sub = 100 * r["substepped"] / max(1, r["long"] + r["substepped"])
        print(f"{name:16s} {flow:9.3g} {r['N']:5d} {r['inflight_end']:9.0f} {rate:13.1f} "
              f"{sub:13.3f} {r['taken'] / r['sim_s']:10.4g} {1e9 * r['cpu'] / r['taken']:9.1f}")
        out[name] = {"diameter_m": float(name[1:].split("_")[0]) * 1e-6, "gas_velocity_m_s": u,
                     "rate_core_s_per_sim_s": rate, "mass_flow_kg_s": flow, "window_s": r["sim_s"],
                     "fill_s": a.fill, "in_flight_end": r["inflight_end"], "substeps": r["N"],
                     "substepped_fraction": sub / 100, "cpu_s": r["cpu"]}
    if a.out:
        with open(a.out, "w") as f:
            json.dump(out, f, indent=1)
    print(f"load average {wc.loadavg()} (end)")


if __name__ == "__main__":
    main()
