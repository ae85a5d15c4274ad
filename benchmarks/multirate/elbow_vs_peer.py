#!/usr/bin/python3
"""erodem (multirate) against OpenFOAM's parcel tracker on the 90-degree elbow at the real particle
flux, in one benchmark run on one machine (issue 12, Performance; prints figures, not a test):
core-seconds per simulated second of each over the same window, and their ratio.

  elbow_vs_peer.py GAS_CASE WORK_DIR [--fill T] [--wear T] [--np N]

GAS_CASE: a solved elbow90 case (erodem-case new elbow90 DIR; erodem-case run DIR --until
export; only read). Both codes use its gas field: erodem through field.h5, the peer
(benchmarks/peer_openfoam_elbow/, icoUncoupledKinematicParcelFoam, one parcel per particle,
restitution rebounds, no contact resolved) on its foam/ mesh with its final simpleFoam U. Both
feed the template's 0.000208 kg/s of 150 um sand at the same injection speed and run to
fill + wear; the window [fill, fill + wear] is timed in CPU time: erodem's ranks from /proc at
its thermo lines (window_cpu.py), the peer from its own log (OpenFOAM's ExecutionTime, the
process's CPU time, printed every step). One after the other, erodem first.
"""
import argparse
import os
import re
import subprocess
import sys
import time

import window_cpu as wc

PEER = os.path.join(wc.TOP, "benchmarks", "peer_openfoam_elbow")
SOLVER = "icoUncoupledKinematicParcelFoam"


def peer_log(path):
    """[(time, execution_time_s, parcels_in_domain)] per step of a parcel solver log."""
    rows, t, n = [], None, 0
    time_re = re.compile(r"^Time = (\S+)")
    exec_re = re.compile(r"^ExecutionTime = (\S+) s")
    parcels_re = re.compile(r"Current number of parcels\s*=\s*(\d+)")
    with open(path) as f:
        for line in f:
            m = time_re.match(line)
            if m:
                t = float(m.group(1))
                continue
            m = parcels_re.search(line)
            if m:
                n = int(m.group(1))
                continue
            m = exec_re.match(line)
            if m and t is not None:
                rows.append((t, float(m.group(1)), n))
    return rows


def at(rows, t):
    """The row of the step ending nearest to time t."""
    return min(rows, key=lambda r: abs(r[0] - t))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("gas")
    ap.add_argument("work")
    ap.add_argument("--fill", type=float, default=0.06)
    ap.add_argument("--wear", type=float, default=0.04)
    ap.add_argument("--np", type=int, default=1)
    a = ap.parse_args()
    gas = os.path.abspath(a.gas)
    work = os.path.abspath(a.work)
    if not os.path.isfile(os.path.join(gas, "field.h5")):
        sys.exit(f"elbow_vs_peer: {gas}/field.h5 not found (need a solved elbow90 case)")
    os.makedirs(work, exist_ok=True)
    print(f"machine  {os.cpu_count()} cores; load average {wc.loadavg()} (start)")
    print(f"window   fill {a.fill} s, then {a.wear} s timed; erodem {a.np} rank(s), peer 1 core")
    t0 = time.time()

    case = os.path.join(work, "erodem")
    out = a.wear / 4
    wc.make_case("elbow90", gas, case, {"dem.stepping": "multirate", "dem.fill_time": a.fill,
                                         "dem.wear_time": a.wear, "dem.output_interval": out,
                                         "dem.thermo_interval": out, "dem.restart_interval": 1.0})
    e = wc.measure(case, a.np)
    e_rate = e["cpu"] / e["sim_s"]
    print(f"erodem   multirate, Dt {e['dt']:.4g} s (N = {e['N']}): window {e['cpu']:.2f} core-s "
          f"for {e['sim_s']:.4g} s = {e_rate:.1f} core-s per simulated s; whole run "
          f"{e['cpu_all']:.1f} core-s; {e['inflight_end']:.0f} in flight at the end; "
          f"{e['substepped']:.0f} of {e['long'] + e['substepped']:.0f} particle-steps sub-stepped, "
          f"{e['rebuilds']:.0f} forced rebuilds in {e['steps']} steps")

    peer = os.path.join(work, "peer")
    end = e["sim_s"] + a.fill
    subprocess.run(["/usr/bin/python3", os.path.join(PEER, "make_parcel_case.py"), gas, peer,
                    "--end", f"{end:.10g}"], check=True, stdout=subprocess.DEVNULL)
    env = dict(os.environ, WM_PROJECT_DIR="/usr/share/openfoam")
    with open(os.path.join(peer, "log.parcels"), "w") as log:
        p = subprocess.run(["/usr/bin/time", "-v", "-o", os.path.join(peer, "time.txt"),
                            SOLVER, "-case", peer], stdout=log, stderr=subprocess.STDOUT, env=env)
    if p.returncode != 0:
        sys.exit(f"elbow_vs_peer: {SOLVER} failed: see {peer}/log.parcels")
    rows = peer_log(os.path.join(peer, "log.parcels"))
    lo, hi = at(rows, a.fill), rows[-1]
    p_rate = (hi[1] - lo[1]) / (hi[0] - lo[0])
    print(f"peer     {SOLVER}: window {hi[1] - lo[1]:.2f} core-s for {hi[0] - lo[0]:.4g} s = "
          f"{p_rate:.1f} core-s per simulated s; whole run {hi[1]:.1f} core-s; "
          f"{hi[2]} parcels in the domain at the end")
    print(f"ratio    erodem / peer = {e_rate / p_rate:.2f} (core-s per simulated s, same window)")
    print(f"took {time.time() - t0:.0f} s wall; load average {wc.loadavg()} (end)")


if __name__ == "__main__":
    main()
