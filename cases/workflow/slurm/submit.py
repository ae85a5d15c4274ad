#!/usr/bin/python3
"""Snakemake `--cluster` submit command for SLURM (config.yaml beside it; docs/study.md).

Called by Snakemake with the job script as its last argument; submits it with sbatch and prints
the SLURM job id (read back by status.py). From the job's properties:
- an MPI rule (resources.tasks > 1: cfd, dem) gets --ntasks=TASKS --cpus-per-task=1, so that
  `mpirun -np TASKS` inside the allocation finds TASKS slots (not one task of TASKS CPUs);
  Open MPI's oversubscription (scripts/env.sh allows it on a workstation) is switched off in
  the job, so a job given fewer slots than ranks fails instead of sharing cores;
  any other rule: one task of `threads` CPUs;
- --mem=resources.mem_mb, --time=resources.runtime (minutes), --partition and --account from
  resources slurm_partition / slurm_account when set, resources.slurm_extra appended as is;
- the job name `erodem.RULE.KEY=VALUE` (its wildcards), which status.py uses to name the rule
  and the case of a failed job; the SLURM log beside the rule's log (CASE/logs/slurm_RULE_ID.log)
  or in .snakemake/slurm/ for a rule without one.
"""
import os
import shlex
import subprocess
import sys

from snakemake.utils import read_job_properties


def sbatch_args(props, workdir):
    res = props.get("resources", {})
    rule = props.get("rule", "job")
    wildcards = props.get("wildcards", {})
    name = "erodem." + rule + "".join(f".{k}={v}" for k, v in sorted(wildcards.items()))
    tasks = int(res.get("tasks", 1))
    args = ["--parsable", f"--job-name={name}", "--nodes=1"]
    env = "--export=ALL"
    if tasks > 1:
        args += [f"--ntasks={tasks}", "--cpus-per-task=1"]
        env += ",OMPI_MCA_rmaps_base_oversubscribe=0"
    else:
        args += ["--ntasks=1", f"--cpus-per-task={int(props.get('threads', 1))}"]
    args.append(env)
    if res.get("mem_mb"):
        args.append(f"--mem={int(res['mem_mb'])}")
    if res.get("runtime"):
        args.append(f"--time={int(res['runtime'])}")
    for key, opt in (("slurm_partition", "--partition"), ("slurm_account", "--account")):
        if res.get(key):
            args.append(f"{opt}={res[key]}")
    logs = props.get("log") or []
    if logs:
        logdir = os.path.dirname(os.path.join(workdir, logs[0]))
    else:
        logdir = os.path.join(workdir, ".snakemake", "slurm")
    os.makedirs(logdir, exist_ok=True)
    args.append(f"--output={os.path.join(logdir, f'slurm_{rule}_%j.log')}")
    args += shlex.split(str(res.get("slurm_extra", "")))
    return args


def main():
    if len(sys.argv) < 2:
        sys.exit("submit.py: error: expected the job script as the last argument")
    jobscript = sys.argv[-1]
    props = read_job_properties(jobscript)
    cmd = ["sbatch", *sbatch_args(props, os.getcwd()), jobscript]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"submit.py: sbatch refused job {props.get('rule')} "
                 f"{props.get('wildcards', {})}: {r.stderr.strip()}\n  {shlex.join(cmd)}")
    # --parsable: "ID" or "ID;CLUSTER"
    print(r.stdout.strip().split(";")[0])


if __name__ == "__main__":
    main()
