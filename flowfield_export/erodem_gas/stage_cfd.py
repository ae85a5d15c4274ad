"""cfd stage: steady gas solve with simpleFoam (RNG k-epsilon) on 1 or N MPI ranks.

N > 1: decomposePar (hierarchical), mpirun -np N simpleFoam -parallel, reconstructPar -latestTime.
Then the vorticity cell field (postProcess -func vorticity) that foam2h5 exports, and the wall y+
of the solution (simpleFoam -postProcess -func yPlus), to compare with the mesh's estimate.
Converged means simpleFoam stopped on its residualControl targets before the iteration cap.
"""
import os
import re
import shutil

from . import foam_dicts
from .errors import CaseError
from .foam_run import ResidualTracker, fmt_residuals, run_tool


def time_dirs(foam):
    out = []
    for name in os.listdir(foam):
        try:
            t = float(name)
        except ValueError:
            continue
        if os.path.isdir(os.path.join(foam, name)):
            out.append((t, name))
    return [n for _, n in sorted(out)]


def _clean(foam):
    for name in os.listdir(foam):
        if name.startswith("processor") or (name in time_dirs(foam) and float(name) != 0):
            shutil.rmtree(os.path.join(foam, name))


def parse_yplus(log_path):
    """{'min','max','average'} of the walls patch from the yPlus function object's log."""
    text = open(log_path, encoding="utf-8", errors="replace").read()
    m = re.findall(r"patch walls y\+ : min = ([-.\deE+]+), max = ([-.\deE+]+), "
                   r"average = ([-.\deE+]+)", text)
    if not m:
        return None
    lo, hi, avg = (float(x) for x in m[-1])
    return {"min": lo, "max": hi, "average": avg}


def run(case_dir, v, options, printer):
    foam = os.path.join(case_dir, "foam")
    logs = os.path.join(case_dir, "logs")
    if not os.path.isdir(os.path.join(foam, "constant", "polyMesh")):
        raise CaseError(f"{foam} has no mesh; run the mesh stage first")
    nproc = int(options.get("np", 1))
    _clean(foam)
    with open(os.path.join(foam, "system", "controlDict"), "w") as f:
        f.write(foam_dicts.control_dict(v))
    with open(os.path.join(foam, "system", "fvSolution"), "w") as f:
        f.write(foam_dicts.fv_solution(v))
    tracker = ResidualTracker(v["cfd.report_every"], printer)
    solver_log = os.path.join(logs, "simpleFoam.log")
    printer(f"  cfd: simpleFoam on {nproc} rank(s), at most {v['cfd.max_iterations']} "
            f"iterations, targets p {v['cfd.residual_p']:g}, U/k/epsilon "
            f"{v['cfd.residual_others']:g}; log {solver_log}")
    if nproc > 1:
        with open(os.path.join(foam, "system", "decomposeParDict"), "w") as f:
            f.write(foam_dicts.decompose_par_dict(nproc))
        run_tool(["decomposePar", "-force"], foam, os.path.join(logs, "decomposePar.log"))
        run_tool(["mpirun", "-np", str(nproc), "simpleFoam", "-parallel"], foam, solver_log,
                 tracker.line)
        run_tool(["reconstructPar", "-latestTime"], foam, os.path.join(logs, "reconstructPar.log"))
    else:
        run_tool(["simpleFoam"], foam, solver_log, tracker.line)
    iteration, final = tracker.finish()
    latest = time_dirs(foam)[-1]
    if latest == "0":
        raise CaseError(f"simpleFoam wrote no solution; see {solver_log}")
    run_tool(["postProcess", "-func", "vorticity", "-latestTime"], foam,
             os.path.join(logs, "vorticity.log"))
    yplus_log = os.path.join(logs, "yPlus.log")
    run_tool(["simpleFoam", "-postProcess", "-func", "yPlus", "-latestTime"], foam, yplus_log)
    yplus = parse_yplus(yplus_log)
    for name in os.listdir(foam):
        if name.startswith("processor"):
            shutil.rmtree(os.path.join(foam, name))

    converged = tracker.converged
    printer(f"  cfd: {iteration} iterations, final initial residuals {fmt_residuals(final)}")
    if converged:
        printer(f"  cfd: converged (all residuals below target) at iteration {iteration}")
    else:
        printer(f"  WARNING: cfd NOT converged: hit the cap of {v['cfd.max_iterations']} "
                f"iterations before the residual targets")
    if tracker.cpu_s is not None:
        printer(f"  cfd: simpleFoam CPU {tracker.cpu_s:.0f} s per rank, wall clock "
                f"{tracker.clock_s:.0f} s")
    if yplus:
        printer(f"  cfd: wall y+ (first cell centre) min {yplus['min']:.1f}, average "
                f"{yplus['average']:.1f}, max {yplus['max']:.1f}")
    first = tracker.first or {}
    return {
        "stage": "cfd",
        "ranks": nproc,
        "iterations": iteration,
        "converged": converged,
        "max_iterations": v["cfd.max_iterations"],
        "targets": {"p": v["cfd.residual_p"], "U_k_epsilon": v["cfd.residual_others"]},
        "first_residuals": first,
        "final_residuals": final,
        "latest_time": latest,
        "wall_y_plus": yplus,
        "solver_cpu_s": tracker.cpu_s,
        "solver_clock_s": tracker.clock_s,
    }
