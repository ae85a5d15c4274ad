"""Running OpenFOAM and MPI tools: environment, logs, clear errors, residual parsing.

Every tool runs in the environment of erodem_gas.environment (WM_PROJECT_DIR, the OpenMPI flags),
so users need not source anything.
"""
import re
import shutil
import subprocess
import time

from .environment import foam_mpi_env as foam_env
from .errors import CaseError


def run_tool(args, cwd, log_path, on_line=None):
    """Runs a command with stdout+stderr to log_path; on_line(line) sees every output line.
    Raises CaseError naming the tool and the log on a missing tool or a non-zero exit."""
    tool = args[0] if args[0] != "mpirun" else next(a for a in args[3:] if not a.startswith("-"))
    if shutil.which(args[0]) is None:
        raise CaseError(f"{args[0]} not found on PATH (Debian package: openfoam / openmpi-bin)")
    with open(log_path, "w", encoding="utf-8") as log:
        log.write("# " + " ".join(args) + "\n")
        log.flush()
        proc = subprocess.Popen(args, cwd=cwd, env=foam_env(), stdout=subprocess.PIPE,
                                stderr=subprocess.STDOUT, text=True, errors="replace")
        for line in proc.stdout:
            log.write(line)
            if on_line:
                on_line(line)
        rc = proc.wait()
    if rc != 0:
        last = _last_error(log_path)
        raise CaseError(f"{tool} failed (exit {rc}) in {cwd}; see {log_path}"
                        + (f": {last}" if last else ""))


def _last_error(log_path):
    """A short hint from an OpenFOAM FATAL ERROR block, if any."""
    lines = open(log_path, encoding="utf-8", errors="replace").read().splitlines()
    for i, l in enumerate(lines):
        if "FATAL" in l:
            rest = [x.strip() for x in lines[i + 1:i + 8] if x.strip() and not x.startswith("    From")]
            return " ".join(rest[:2])[:200]
    return ""


_SOLVING = re.compile(r"Solving for (\w+), Initial residual = ([-+.\deE]+), Final residual")
_TIME = re.compile(r"^Time = (\d+)\s*$")
_CPU = re.compile(r"^ExecutionTime = ([.\deE+-]+) s\s+ClockTime = ([.\deE+-]+) s")


class ResidualTracker:
    """Follows a simpleFoam log: first initial residual of each field per iteration."""

    def __init__(self, report_every, printer=print):
        self.iteration = 0
        self.current = {}
        self.first = None
        self.history = []
        self.converged = False
        self.cpu_s = None     # simpleFoam's own CPU time (master rank) and wall clock
        self.clock_s = None
        self.report_every = report_every
        self.printer = printer
        self.t0 = time.time()

    def line(self, line):
        m = _TIME.match(line)
        if m:
            self._close()
            self.iteration = int(m.group(1))
            self.current = {}
            return
        m = _SOLVING.search(line)
        if m:
            field = m.group(1)
            if field not in self.current:  # U components: keep the first solve of each
                self.current[field] = float(m.group(2))
            return
        m = _CPU.match(line)
        if m:
            self.cpu_s, self.clock_s = float(m.group(1)), float(m.group(2))
            return
        if "SIMPLE solution converged" in line:
            self.converged = True

    def _close(self):
        if not self.current:
            return
        res = dict(self.current)
        res["U"] = max(res.pop(c) for c in ("Ux", "Uy", "Uz") if c in res) if any(
            c in res for c in ("Ux", "Uy", "Uz")) else None
        self.history.append((self.iteration, res))
        if self.first is None:
            self.first = res
        if self.iteration % self.report_every == 0 or self.iteration == 1:
            self.printer(f"  cfd: iteration {self.iteration:6d}  {fmt_residuals(res)}  "
                         f"({time.time() - self.t0:.0f} s)")

    def finish(self):
        self._close()
        self.current = {}
        return self.history[-1] if self.history else (0, {})


def fmt_residuals(res):
    return "  ".join(f"{k} {res[k]:.2e}" for k in ("p", "U", "k", "epsilon") if res.get(k) is not None)
