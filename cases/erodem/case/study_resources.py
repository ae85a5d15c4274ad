"""Cluster resources of a study's jobs (docs/study.md "On a SLURM cluster"): MPI tasks, memory
[MB] and wall time [min] for every cfd and dem job, estimated from the size of the run, and
the study file's [resources] table over them.

Estimates (deliberately generous: a job that runs out of time only resumes, but it waits in
the queue again):
- dem: wall time = 2 x steps x (45 us + 45 ns x particles in flight) x 2 / tasks + 5 min, the
  cost per step measured on 2 ranks in the quick study (docs/study.md "Cost"); particles in
  flight = 1.7 x feed [1/s] x pipe length / gas velocity (1.7: the particles lag the gas; the
  default U-bend at the full feed, 4,986 in flight measured against 2,930 from the gas transit).
  Memory 1000 MB + 4 kB per particle in flight + 1 kB per gas cell (the field is read whole).
- cfd: wall time = 2 x cells x iterations x 5 us / tasks + 5 min (simpleFoam, about 2.5 us per
  cell-iteration on one core here); memory 500 MB + 2 kB per cell.
- every other rule: one task, 1000 MB, 30 min (Snakemake's default resources apply).

[resources] in the study file: one table per rule with any of tasks, mem_mb, runtime (minutes),
e.g. `dem = { runtime = 600 }`; values replace the estimates for every job of that rule.
"""
import math

from erodem_gas import blockmesh

from . import dem_script
from .params import CaseError

RULES = ("cfd", "dem")
KEYS = {"tasks": int, "mem_mb": int, "runtime": int}
US_PER_STEP, NS_PER_PARTICLE_STEP = 45.0, 45.0   # 2 ranks, docs/study.md "Cost"
LAG = 1.7                                         # particles in flight / gas-transit estimate
US_PER_CELL_ITERATION = 5.0                      # simpleFoam, one core, with margin


def check_table(path, table):
    """The study file's [resources] table: {rule: {key: positive int}}; CaseError naming the
    rule, key or value otherwise."""
    if not isinstance(table, dict):
        raise CaseError(f"{path}: [resources] must be a table of rules ({', '.join(RULES)})")
    for rule, values in table.items():
        if rule not in RULES:
            raise CaseError(f"{path}: [resources] {rule}: unknown rule; allowed: {', '.join(RULES)}")
        if not isinstance(values, dict):
            raise CaseError(f"{path}: [resources] {rule}: expected a table of "
                            f"{', '.join(KEYS)}, e.g. {rule} = {{ runtime = 60 }}")
        for key, val in values.items():
            if key not in KEYS:
                raise CaseError(f"{path}: [resources] {rule}.{key}: unknown; allowed: "
                                f"{', '.join(KEYS)} (runtime in minutes, mem_mb in MB)")
            if not isinstance(val, int) or isinstance(val, bool) or val < 1:
                raise CaseError(f"{path}: [resources] {rule}.{key} = {val!r}: must be an "
                                "integer >= 1")


def particles_in_flight(v, pipe_length):
    """Particles in the pipe at steady feed: the feed's count rate times the transit time."""
    m_p = math.pi / 6.0 * v["particles.density"] * v["particles.diameter"] ** 3
    return LAG * v["particles.mass_flow"] / m_p * pipe_length / v["gas.velocity"]


def dem_estimate(v, pipe_length, tasks):
    dt = dem_script.contact_settings(v)["dt"]
    steps = dem_script.run_steps(v, dt)["total_steps"]
    n = particles_in_flight(v, pipe_length)
    per_step_s = (US_PER_STEP + 1e-3 * NS_PER_PARTICLE_STEP * n) * 1e-6 * 2.0 / tasks
    cells = blockmesh.plan(v).n_cells
    return {"tasks": tasks,
            "mem_mb": int(math.ceil(1000 + 4e-3 * n + 1e-3 * cells)),
            "runtime": int(math.ceil(2.0 * steps * per_step_s / 60.0)) + 5}


def cfd_estimate(v, tasks):
    cells = blockmesh.plan(v).n_cells
    s = 2.0 * cells * v["cfd.max_iterations"] * US_PER_CELL_ITERATION * 1e-6 / tasks
    return {"tasks": tasks, "mem_mb": int(math.ceil(500 + 2e-3 * cells)),
            "runtime": int(math.ceil(s / 60.0)) + 5}


def with_overrides(estimate, table, rule):
    return {**estimate, **table.get(rule, {})}
