#!/usr/bin/python3
"""Multirate against fixed stepping on one gas field (benchmarks/multirate/compare_ubend.sh runs the
two cases and then this): particle-steps, CPU time per simulated second, and the wear results
(total wear rate and the extrados peak with their s.e.; the extrados curve by a chi-square across
the angle bins). Prints figures, not a test.

  compare_ubend.py FIXED_CASE MULTIRATE_CASE FIXED_TIME_FILE MULTIRATE_TIME_FILE

The *_TIME_FILE are /usr/bin/time -v outputs of `erodem-case run` (children's CPU included).
Particle-steps of a run = sum over thermo intervals of (particles in flight x steps), from the
thermo table of dem/log.dem; the multirate run's steps actually taken (long steps + contact
sub-steps) are fix multirate's own count at the end of the run.
"""
import csv
import json
import math
import os
import sys


def thermo_rows(log):
    header, rows, inside = None, [], False
    for line in open(log):
        w = line.split()
        if w[:1] == ["Step"]:
            header, inside = w, True
        elif line.startswith("Loop time"):
            inside = False
        elif inside and w:
            try:
                rows.append(dict(zip(header, map(float, w))))
            except ValueError:
                pass
    return rows


def particle_steps(log):
    rows = thermo_rows(log)
    total = 0.0
    for a, b in zip(rows, rows[1:]):
        total += 0.5 * (a["inflight"] + b["inflight"]) * (b["Step"] - a["Step"])
    return total, rows[-1]["t"]


def cpu_seconds(time_file):
    user = sys_ = 0.0
    for line in open(time_file):
        if "User time (seconds)" in line:
            user = float(line.split(":")[-1])
        if "System time (seconds)" in line:
            sys_ = float(line.split(":")[-1])
    return user + sys_


def loop_time(log):
    t = float("nan")
    for line in open(log):
        if line.startswith("Loop time of"):
            t = float(line.split()[3])
    return t


def multirate_taken(log):
    for line in open(log):
        if line.startswith("fix multirate") and "particle-steps of" in line:
            w = line.replace(",", " ").replace(";", " ").split()
            return float(w[w.index("multirate", 3) + 1]), line.strip()
    return None, None


def extrados(case):
    rows = list(csv.DictReader(l for l in open(os.path.join(case, "post", "wear_vs_angle.csv"))
                               if not l.startswith("#")))
    return [(float(r["theta_mid_deg"]), float(r["extrados_rate_m_s"]),
             float(r["extrados_rate_sem_m_s"])) for r in rows]


def main():
    fixed, multi, t_fixed, t_multi = sys.argv[1:5]
    log_f, log_m = (os.path.join(c, "dem", "log.dem") for c in (fixed, multi))
    ps_f, t_end_f = particle_steps(log_f)
    ps_m_global, t_end_m = particle_steps(log_m)
    taken, line = multirate_taken(log_m)
    cpu_f, cpu_m = cpu_seconds(t_fixed), cpu_seconds(t_multi)
    loop_f, loop_m = loop_time(log_f), loop_time(log_m)
    print(f"simulated: fixed {t_end_f:.5g} s, multirate {t_end_m:.5g} s")
    print(f"multirate: {line}")
    print(f"particle-steps: fixed {ps_f:.4g}, multirate {taken:.4g} taken ({ps_m_global:.4g} global "
          f"particle-steps): ratio {ps_f / taken:.1f}x fewer")
    print(f"CPU time (all stages run, children included): fixed {cpu_f:.1f} s = "
          f"{cpu_f / t_end_f:.4g} s per simulated s; multirate {cpu_m:.1f} s = "
          f"{cpu_m / t_end_m:.4g} s per simulated s: ratio {cpu_f / cpu_m:.2f}x")
    print(f"dem stage loop (wall) time: fixed {loop_f:.1f} s, multirate {loop_m:.1f} s: ratio "
          f"{loop_f / loop_m:.1f}x (wall times on a shared machine: compare the CPU ratio)")
    sf, sm = (json.load(open(os.path.join(c, "post", "summary.json"))) for c in (fixed, multi))
    a, sa = sf["total_wear_rate_m3_s"], sf["total_wear_rate_sem_m3_s"]
    b, sb = sm["total_wear_rate_m3_s"], sm["total_wear_rate_sem_m3_s"]
    z = (b - a) / math.sqrt(sa ** 2 + sb ** 2) if sa or sb else float("nan")
    print(f"total wear rate: fixed {a:.4g} +- {sa:.2g}, multirate {b:.4g} +- {sb:.2g} m3/s: "
          f"difference {z:+.2f} combined s.e. (impacts {sf['impacts']:g} / {sm['impacts']:g})")
    ef, em = extrados(fixed), extrados(multi)
    pf = max(ef, key=lambda r: r[1])
    pm = max(em, key=lambda r: r[1])
    print(f"extrados peak: fixed {pf[1]:.4g} +- {pf[2]:.2g} m/s at {pf[0]:g} deg, multirate "
          f"{pm[1]:.4g} +- {pm[2]:.2g} m/s at {pm[0]:g} deg: difference "
          f"{(pm[1] - pf[1]) / math.sqrt(pf[2] ** 2 + pm[2] ** 2 + 1e-300):+.2f} combined s.e.")
    chi2, dof = 0.0, 0
    for (th, ra, sa_), (_, rb, sb_) in zip(ef, em):
        if sa_ > 0 and sb_ > 0:
            chi2 += (ra - rb) ** 2 / (sa_ ** 2 + sb_ ** 2)
            dof += 1
    print(f"extrados curve: chi-square {chi2:.1f} over {dof} bins with an s.e. on both paths "
          f"(mean {chi2 / max(dof, 1):.2f}; 1 expected if they agree)")


if __name__ == "__main__":
    main()
