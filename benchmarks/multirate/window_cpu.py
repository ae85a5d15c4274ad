"""CPU time of a dem run inside a window of simulated time (the multirate benchmarks' common part).

A benchmark case is an erodem case of a template linked to a solved gas case, with the dem
stage's own script (erodem/case/dem_script.py) changed in two places only: a thermo line every
output interval (so that there is one exactly at the end of the fill) and flushed thermo output.
While it runs, the CPU time (user + sys) of its erodem processes is read from /proc at every
thermo line; the window's core-seconds are the difference between the end of the fill and the
end, so start-up (mesh import, field read) and the filling of the pipe do not enter.
Used by ubend_ratio.py, elbow_vs_peer.py and throughput.py (run them with PYTHONPATH holding
cases/ and flowfield_export/, as their .sh wrappers do).
"""
import glob
import os
import re
import subprocess
import threading
import tomllib

from erodem.case import dem_script
from erodem.case.params import load_case
from erodem_gas.bend import read_bend_json

TOP = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
THERMO = re.compile(r"^\s*(\d+)\s+\S+\s+\d+\s")
GAS_SECTIONS = ("geometry", "gas", "mesh", "cfd")


def tool(name):
    return os.path.join(os.environ.get("ERODEM_BIN", os.path.join(TOP, "build", "bin")), name)


def loadavg():
    with open("/proc/loadavg") as f:
        return " ".join(f.read().split()[:3])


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


def cpu_seconds(pids, name):
    """Sum of user + sys time [s] of the processes among pids whose command is `name`."""
    tick = os.sysconf("SC_CLK_TCK")
    total = 0.0
    for p in pids:
        try:
            with open(f"/proc/{p}/stat") as f:
                text = f.read()
        except OSError:
            continue
        if text[text.index("(") + 1:text.rindex(")")] != name:
            continue
        fields = text.rsplit(")", 1)[1].split()
        total += (int(fields[11]) + int(fields[12])) / tick
    return total


def make_case(template, gas, case_dir, sets):
    """A case of `template` in case_dir with the gas case's gas-stage values (so that link-gas
    accepts it) and `sets` ({key: value}), linked to the gas case."""
    with open(os.path.join(gas, "case.toml"), "rb") as f:
        c = tomllib.load(f)
    args = []
    for sec in GAS_SECTIONS:
        for k, v in c[sec].items():
            v = ",".join(str(x) for x in v) if isinstance(v, list) else v
            args += ["--set", f"{sec}.{k}={v}"]
    for k, v in sets.items():
        args += ["--set", f"{k}={v}"]
    subprocess.run([tool("erodem-case"), "new", template, case_dir, "--force"] + args,
                   check=True, stdout=subprocess.DEVNULL)
    subprocess.run([tool("erodem-case"), "link-gas", gas, case_dir], check=True,
                   stdout=subprocess.DEVNULL)


def write_script(case_dir, name="in.bench", patch=None):
    """The dem stage's script with a flushed thermo line every output interval (and `patch`, a
    function of the script text, applied); returns {dt, fill_steps, total_steps, substeps,
    script}."""
    v = load_case(os.path.join(case_dir, "case.toml"))
    geo = os.path.join(case_dir, "geometry")
    bounds = dem_script.stl_bounds([os.path.join(geo, f"{s}.stl") for s in ("wall", "inlet", "outlet")])
    dem = os.path.join(case_dir, "dem")
    os.makedirs(os.path.join(dem, "restart"), exist_ok=True)
    with open(os.path.join(dem, dem_script.BOX_FACES_STL), "w") as f:
        f.write(dem_script.box_faces_stl(v, bounds))
    script = dem_script.build(v, read_bend_json(os.path.join(geo, "bend.json")), bounds)
    c = dem_script.contact_settings(v)
    s = dem_script.run_steps(v, c["dt"])
    script, n = re.subn(r"^thermo \d+$", f"thermo {s['out_every']}", script, flags=re.M)
    if n != 1:
        raise SystemExit("window_cpu: the dem script has no single `thermo N` line")
    if "fix integr all multirate" in script:
        # fix multirate's counts (long steps, sub-stepped steps, contact sub-steps, forced
        # rebuilds) at every thermo line, so that the window's are differences
        script, n = re.subn(r"^(thermo_style custom .*)$",
                            r"\1 f_integr[1] f_integr[2] f_integr[3] f_integr[4]", script,
                            count=1, flags=re.M)
    script = script.replace("thermo_modify lost ignore norm no",
                            "thermo_modify lost ignore norm no flush yes")
    if patch:
        script = patch(script)
    with open(os.path.join(dem, name), "w") as f:
        f.write(script)
    return {"dt": c["dt"], "fill_steps": s["fill_steps"], "total_steps": s["total_steps"],
            "substeps": c.get("substeps", 1), "script": name}


class Run:
    """One erodem run of a benchmark script, started at once; wait() returns the CPU time [s]
    of its erodem processes at each thermo step, {step: cpu_s}."""

    def __init__(self, case_dir, np_=1, script="in.bench", perf=None):
        self.dem = os.path.join(case_dir, "dem")
        for p in glob.glob(os.path.join(self.dem, "*.csv")) + glob.glob(os.path.join(self.dem, "*.vtk")):
            os.remove(p)
        cmd = ["stdbuf", "-oL", tool("erodem"), "-in", script, "-log", "log.bench", "-echo", "none"]
        if np_ > 1:
            cmd = ["mpirun", "-np", str(np_)] + cmd
        if perf:
            cmd = ["perf", "record", "-F", "199", "-g", "-o", perf, "--"] + cmd
        env = dict(os.environ, OMPI_MCA_mpi_yield_when_idle="1")
        self.proc = subprocess.Popen(cmd, cwd=self.dem, stdout=subprocess.PIPE,
                                     stderr=subprocess.STDOUT, text=True, env=env)
        self.marks, self.lines = {}, []
        self.reader = threading.Thread(target=self._read)
        self.reader.start()

    def _read(self):
        for line in self.proc.stdout:
            self.lines.append(line)
            m = THERMO.match(line)
            if m:
                self.marks[int(m.group(1))] = cpu_seconds(descendants(self.proc.pid), "erodem")

    def wait(self):
        self.reader.join()
        if self.proc.wait() != 0:
            raise SystemExit("erodem failed in %s:\n%s" % (self.dem, "".join(self.lines[-20:])))
        return self.marks


def thermo_rows(log):
    """The thermo table of a LIGGGHTS log as dicts of floats (all runs of the log)."""
    header, rows, inside = None, [], False
    with open(log) as f:
        for line in f:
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


def particle_steps(rows, lo, hi):
    """Sum over the thermo intervals within [lo, hi] steps of particles in flight x steps
    (trapezoid between thermo lines)."""
    total = 0.0
    for a, b in zip(rows, rows[1:]):
        if a["Step"] >= lo and b["Step"] <= hi:
            total += 0.5 * (a["inflight"] + b["inflight"]) * (b["Step"] - a["Step"])
    return total


def inflight_at(rows, step):
    for r in rows:
        if r["Step"] == step:
            return r["inflight"]
    return float("nan")


def multirate_counts(log):
    """fix multirate's end-of-run line(s) as text (particle-steps taken, sub-stepped, rebuilds)."""
    with open(log) as f:
        return [line.strip() for line in f if line.startswith("fix multirate")]


def measure(case_dir, np_=1, perf=None, patch=None):
    """Runs the case's benchmark script (write_script) and returns the window's figures: dt,
    steps, sim_s, cpu (core-s of the window), cpu_all (whole run), inflight_end, ps_global
    (particles in flight x global steps) and, under fix multirate, its counts over the window
    (long, substepped, contact_substeps, rebuilds) and taken = long + contact_substeps."""
    s = write_script(case_dir, patch=patch)
    marks = Run(case_dir, np_, perf=perf).wait()
    fill, total = s["fill_steps"], s["total_steps"]
    if fill not in marks or total not in marks:
        raise SystemExit(f"window_cpu: no thermo line at step {fill} or {total} in {case_dir}")
    rows = thermo_rows(os.path.join(case_dir, "dem", "log.bench"))
    by_step = {r["Step"]: r for r in rows}
    out = {"dt": s["dt"], "steps": total - fill, "sim_s": (total - fill) * s["dt"],
           "cpu": marks[total] - marks[fill], "cpu_all": marks[total],
           "inflight_end": by_step[total]["inflight"],
           "ps_global": particle_steps(rows, fill, total)}
    cols = [c for c in rows[-1] if "integr[" in c]     # f_integr[k], as thermo names them
    if len(cols) == 4:
        a, b = by_step[fill], by_step[total]
        d = {k: b[c] - a[c] for k, c in zip((1, 2, 3, 4), cols)}
        out.update(long=d[1], substepped=d[2], contact_substeps=d[3], rebuilds=d[4],
                   taken=d[1] + d[3], N=s["substeps"])
    else:
        out["taken"] = out["ps_global"]
    return out
