#!/usr/bin/python3
"""Coarse-graining benchmark (issue 11, Performance; prints figures, not a test): core-seconds per
simulated second and per impact at alpha = 1, 2, 3 for the same mass flow on the same machine,
one run after the other, with the ratios to alpha = 1.

  cg_bench.py GAS_CASE WORK_DIR [--alphas 1 2 3] [--np N] [--fill T] [--wear T] [--set K=V]...
              [--erodem PATH]

GAS_CASE: a solved U-bend (erodem-case run --until export; only read); each alpha gets a case in
WORK_DIR/alphaA with the gas case's geometry/gas/mesh/cfd, linked to its field.h5, the template's
particles (150 um, full feed 0.000208 kg/s) and particles.coarse_graining = A. Stepping path: fixed (one global step t_c/50 of the parcel for
every particle; the multirate path does not exist yet). The dem stage's own script (erodem/case/
dem_script.py) runs with thermo lines at the fill's end; the CPU time (user + sys) of the erodem
rank processes is read from /proc at the first thermo line (after start-up), at the end of the
fill and at the end: the window's core-seconds are the last difference, so start-up and the
filling of the pipe do not enter. Impacts: rows of the window's impact files (fix wear/siem
`impacts`), one per parcel impact.
"""
import argparse
import glob
import json
import math
import os
import re
import shutil
import subprocess
import sys
import time
import tomllib

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))
sys.path[:0] = [os.path.join(TOP, "cases"), os.path.join(TOP, "flowfield_export")]

from erodem.case import dem_script  # noqa: E402
from erodem.case.params import load_case  # noqa: E402
from erodem_gas.bend import read_bend_json  # noqa: E402

THERMO = re.compile(r"^\s*(\d+)\s+\S+\s+\d+\s")


def descendants(pid):
    """pid and all its descendant process ids (mpirun's ranks)."""
    children = {}
    for stat in glob.glob("/proc/[0-9]*/stat"):
        try:
            with open(stat) as f:
                fields = f.read().rsplit(")", 1)[1].split()
        except OSError:
            continue
        children.setdefault(int(fields[1]), []).append(int(stat.split("/")[2]))
    out, todo = [], [pid]
    while todo:
        p = todo.pop()
        out.append(p)
        todo.extend(children.get(p, []))
    return out


def cpu_seconds(pids, name="erodem"):
    """Sum of user + sys time of the processes among pids whose command is `name`."""
    tick = os.sysconf("SC_CLK_TCK")
    total = 0.0
    for p in pids:
        try:
            with open(f"/proc/{p}/stat") as f:
                text = f.read()
        except OSError:
            continue
        comm = text[text.index("(") + 1:text.rindex(")")]
        if comm != name:
            continue
        fields = text.rsplit(")", 1)[1].split()
        total += (int(fields[11]) + int(fields[12])) / tick
    return total


def make_case(gas, case_dir, alpha, fill, wear, extra=()):
    with open(os.path.join(gas, "case.toml"), "rb") as f:
        c = tomllib.load(f)
    sets = []
    for sec in ("geometry", "gas", "mesh", "cfd"):
        for k, v in c[sec].items():
            v = ",".join(str(x) for x in v) if isinstance(v, list) else v
            sets += ["--set", f"{sec}.{k}={v}"]
    out = 0.005
    sets += ["--set", f"particles.coarse_graining={alpha}", "--set", f"dem.fill_time={fill}",
             "--set", f"dem.wear_time={wear}", "--set", f"dem.output_interval={out}",
             "--set", f"dem.thermo_interval={out}", "--set", "dem.restart_interval=1.0"]
    for kv in extra:
        sets += ["--set", kv]
    tool = os.path.join(TOP, "build", "bin", "erodem-case")
    subprocess.run([tool, "new", "ubend", case_dir, "--force"] + sets, check=True,
                   stdout=subprocess.DEVNULL)
    subprocess.run([tool, "link-gas", gas, case_dir], check=True, stdout=subprocess.DEVNULL)


# the values a reused restart file must share with the bench case (everything the fill depends on)
FILL_KEYS = ("geometry.", "gas.", "mesh.", "cfd.", "particles.", "dem.kn", "dem.kt",
             "dem.restitution", "dem.friction", "dem.cg_friction", "dem.steps_per_contact",
             "dem.fill_time", "dem.skin", "dem.gas", "dem.gas_every", "dem.stepping",
             "dem.dispersion", "dem.dispersion_time", "dem.free_flight_step", "dem.seed")


def reuse_restart(case_dir, run_dir, fill):
    """Copies RUN_DIR's restart file of step `fill` (the end of the fill) into the bench case,
    after checking that RUN_DIR is the same case up to the fill; the bench then resumes there."""
    mine = load_case(os.path.join(case_dir, "case.toml"))
    theirs = load_case(os.path.join(run_dir, "case.toml"))
    differ = [k for k in mine if k.startswith(FILL_KEYS) and mine[k] != theirs.get(k)]
    if differ:
        sys.exit(f"cg_bench.py: {run_dir} is not this bench case up to the fill: "
                 + ", ".join(f"{k} {theirs.get(k)!r} there, {mine[k]!r} here" for k in differ))
    src = os.path.join(run_dir, "dem", "restart", dem_script.restart_name(fill))
    if not os.path.isfile(src):
        sys.exit(f"cg_bench.py: {src} not found (a restart file at the fill's end, step {fill})")
    shutil.copy(src, os.path.join(case_dir, "dem", "restart"))


def write_script(case_dir, restart_from=None):
    v = load_case(os.path.join(case_dir, "case.toml"))
    geo = os.path.join(case_dir, "geometry")
    stls = [os.path.join(geo, f"{s}.stl") for s in ("wall", "inlet", "outlet")]
    bounds = dem_script.stl_bounds(stls)
    dem = os.path.join(case_dir, "dem")
    os.makedirs(os.path.join(dem, "restart"), exist_ok=True)
    with open(os.path.join(dem, dem_script.BOX_FACES_STL), "w") as f:
        f.write(dem_script.box_faces_stl(v, bounds))
    c = dem_script.contact_settings(v)
    s = dem_script.run_steps(v, c["dt"])
    resume = None
    if restart_from:
        shutil.rmtree(os.path.join(dem, "restart"))
        os.makedirs(os.path.join(dem, "restart"))
        reuse_restart(case_dir, restart_from, s["fill_steps"])
        resume = s["fill_steps"]
    script = dem_script.build(v, read_bend_json(os.path.join(geo, "bend.json")), bounds,
                              resume_step=resume)
    # a thermo line (the CPU reading) exactly at the end of the fill: every output interval
    script, n = re.subn(r"^thermo \d+$", f"thermo {s['out_every']}", script, flags=re.M)
    if n != 1:
        sys.exit("cg_bench.py: the dem script has no single `thermo N` line")
    script = script.replace("thermo_modify lost ignore norm no",
                            "thermo_modify lost ignore norm no flush yes")
    with open(os.path.join(dem, "in.bench"), "w") as f:
        f.write(script)
    return c["dt"], s["fill_steps"], s["total_steps"]


def run(case_dir, erodem, np_):
    """Runs the dem script; returns {step: cpu_s} at its thermo lines and the stdout text."""
    dem = os.path.join(case_dir, "dem")
    for p in glob.glob(os.path.join(dem, "*.csv")) + glob.glob(os.path.join(dem, "*.vtk")):
        os.remove(p)
    cmd = ["stdbuf", "-oL", erodem, "-in", "in.bench", "-log", "log.bench", "-echo", "none"]
    if np_ > 1:
        cmd = ["mpirun", "-np", str(np_)] + cmd
    env = dict(os.environ, OMPI_MCA_mpi_yield_when_idle="1")
    proc = subprocess.Popen(cmd, cwd=dem, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            text=True, env=env)
    marks, lines = {}, []
    for line in proc.stdout:
        lines.append(line)
        m = THERMO.match(line)
        if m:
            marks[int(m.group(1))] = cpu_seconds(descendants(proc.pid))
    if proc.wait() != 0:
        sys.exit("cg_bench.py: erodem failed in %s:\n%s" % (dem, "".join(lines[-20:])))
    return marks


def impacts(case_dir):
    n = 0
    for p in glob.glob(os.path.join(case_dir, "dem", "impacts_*.csv")):
        with open(p) as f:
            n += sum(1 for line in f if line.strip() and not line.startswith("#")) - 1  # header
    return n


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("gas")
    ap.add_argument("work")
    ap.add_argument("--alphas", type=float, nargs="+", default=[1.0, 2.0, 3.0])
    ap.add_argument("--np", type=int, default=1)
    ap.add_argument("--fill", type=float, default=0.045)
    ap.add_argument("--wear", type=float, default=0.01)
    ap.add_argument("--restart-from", action="append", default=[], metavar="ALPHA=RUN_DIR",
                    help="start alpha's run from RUN_DIR's restart file at the fill's end (a run "
                         "of the same case up to the fill, e.g. a study's) instead of filling")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                    help="an erodem-case value for every alpha (e.g. dem.skin=0.001)")
    ap.add_argument("--erodem", default=os.environ.get("ERODEM", os.path.join(TOP, "build", "bin", "erodem")))
    a = ap.parse_args()
    restart_from = {}
    for item in a.restart_from:
        alpha, _, path = item.partition("=")
        if not path or not os.path.isdir(path):
            sys.exit(f"cg_bench.py: --restart-from '{item}': expected ALPHA=RUN_DIR, an existing "
                     "run directory")
        restart_from[float(alpha)] = os.path.abspath(path)
    gas = os.path.abspath(a.gas)
    if not os.path.isfile(os.path.join(gas, "field.h5")):
        sys.exit(f"cg_bench.py: {gas}/field.h5 not found (need a solved case)")
    print(f"machine      {os.cpu_count()} cores; load average {open('/proc/loadavg').read().split()[:3]} (start)")
    print(f"erodem       {a.erodem}; {a.np} rank(s); stepping path: fixed (dt = t_c/50 of the parcel)")
    print(f"window       fill {a.fill} s, then wear {a.wear} s timed (CPU of the erodem ranks)"
          + "".join(f"; alpha {k:g} resumed at the fill's end from {p}"
                    for k, p in restart_from.items()))
    if a.set:
        print(f"values       {' '.join(a.set)} (every alpha)")
    rows = []
    t0 = time.time()
    for alpha in a.alphas:
        case_dir = os.path.join(os.path.abspath(a.work), f"alpha{alpha:g}")
        make_case(gas, case_dir, alpha, a.fill, a.wear, a.set)
        dt, fill, total = write_script(case_dir, restart_from.get(alpha))
        marks = run(case_dir, a.erodem, a.np)
        with open(os.path.join(case_dir, "cpu_marks.json"), "w") as f:
            json.dump({"erodem": a.erodem, "np": a.np, "cpu_s_at_step": marks}, f, indent=1)
        if fill not in marks or total not in marks:
            sys.exit(f"cg_bench.py: no thermo line at step {fill} or {total} in {case_dir}")
        window_s = (total - fill) * dt
        cpu = marks[total] - marks[fill]
        n_imp = impacts(case_dir)
        with open(os.path.join(case_dir, "dem", "log.bench")) as f:
            atoms = [int(m.group(1)) for m in re.finditer(r"steps with (\d+) atoms", f.read())]
        rows.append((alpha, dt, total - fill, atoms[-1] if atoms else 0, cpu, window_s, n_imp))
    base = rows[0]
    print(f"{'alpha':>5} {'dt [s]':>10} {'steps':>7} {'parcels':>8} {'core-s':>8} "
          f"{'core-s/sim-s':>13} {'impacts':>8} {'core-ms/impact':>15} {'speed-up':>9} {'us/step':>8}")
    for alpha, dt, steps, n, cpu, w, n_imp in rows:
        per_s = cpu / w
        per_imp = 1e3 * cpu / n_imp if n_imp else math.nan
        print(f"{alpha:5g} {dt:10.4g} {steps:7d} {n:8d} {cpu:8.2f} {per_s:13.1f} {n_imp:8d} "
              f"{per_imp:15.3f} {base[4] / base[5] / per_s:8.1f}x {1e6 * cpu / steps:8.2f}")
    print("speed-up: core-seconds per simulated second at alpha = 1 over those at alpha "
          "(same mass flow, same window); parcels: in flight at the end")
    print(f"took {time.time() - t0:.0f} s wall; load average "
          f"{open('/proc/loadavg').read().split()[:3]} (end)")


if __name__ == "__main__":
    main()
