#!/usr/bin/python3
"""Snakemake `--cluster-status` command for SLURM (config.yaml beside it; docs/study.md).

`status.py JOBID` prints running, success or failed. The job's state comes from `sacct` where the
cluster keeps accounting, else from `scontrol show job` (clusters without slurmdbd, and the
single-node SLURM of scripts/slurm-local.sh): Snakemake 7.21's own `--slurm` needs sacct and
sacctmgr, hence this profile. A job that ended other than COMPLETED is reported on stderr with
its rule and case (from the job name submit.py gave it) and what to do, e.g.
  erodem: SLURM job 12 (rule dem, run d500_u20) TIMEOUT: stopped at its time limit of 6 min; ...
"""
import re
import subprocess
import sys

RUNNING = {"PENDING", "CONFIGURING", "RUNNING", "COMPLETING", "SUSPENDED", "REQUEUED",
           "REQUEUE_FED", "REQUEUE_HOLD", "RESIZING", "SIGNALING", "STAGE_OUT", "RESV_DEL_HOLD"}
ADVICE = {
    "TIMEOUT": "raise the rule's runtime in the study file ([resources] {rule} = {{ runtime = "
               "MINUTES }}) and run the study again: a dem run resumes from its latest restart file",
    "CANCELLED": "cancelled (scancel or the administrator); run the study again: a dem run "
                 "resumes from its latest restart file",
    "OUT_OF_MEMORY": "raise the rule's mem_mb in the study file ([resources] {rule} = "
                     "{{ mem_mb = MB }})",
    "NODE_FAIL": "the node failed; run the study again",
    "PREEMPTED": "preempted; run the study again",
    "BOOT_FAIL": "the node did not boot; run the study again",
    "DEADLINE": "passed its deadline",
    "FAILED": "the job's command failed: see its log files",
}


def run(cmd):
    r = subprocess.run(cmd, capture_output=True, text=True)
    return r.returncode, r.stdout


def from_sacct(jobid):
    """(state, name, time limit) from accounting, or None where the cluster keeps none."""
    rc, out = run(["sacct", "-n", "-X", "-P", "-o", "State,JobName,Timelimit", "-j", jobid])
    lines = [l for l in out.splitlines() if l.strip()]
    if rc != 0 or not lines:
        return None
    state, name, limit = (lines[0].split("|") + ["", ""])[:3]
    return state.split()[0], name, limit       # "CANCELLED by 0" -> CANCELLED


def from_scontrol(jobid):
    rc, out = run(["scontrol", "show", "job", "-o", jobid])
    if rc != 0:
        return None
    fields = dict(re.findall(r"(\w+)=(\S*)", out))
    return fields.get("JobState", "UNKNOWN"), fields.get("JobName", ""), fields.get("TimeLimit", "")


def describe(jobid, state, name, limit):
    parts = name.split(".")
    rule = parts[1] if len(parts) > 1 and parts[0] == "erodem" else "?"
    what = ", ".join(p.replace("=", " ") for p in parts[2:])
    head = f"erodem: SLURM job {jobid} (rule {rule}{', ' + what if what else ''}) {state}"
    advice = ADVICE.get(state, "see its log files").format(rule=rule)
    if state == "TIMEOUT":
        minutes = limit_minutes(limit)
        return f"{head}: stopped at its time limit of {minutes} min; {advice}"
    return f"{head}: {advice}"


def limit_minutes(limit):
    """SLURM's [days-]hh:mm:ss or minutes, in minutes (the text itself when unparsable)."""
    m = re.fullmatch(r"(?:(\d+)-)?(?:(\d+):)?(\d+):(\d+)", limit or "")
    if not m:
        return limit or "?"
    d, h, mi, s = (int(x) if x else 0 for x in m.groups())
    return str(d * 1440 + h * 60 + mi + (1 if s else 0))


def main():
    if len(sys.argv) != 2:
        sys.exit("status.py: error: expected one SLURM job id")
    jobid = sys.argv[1]
    info = from_sacct(jobid) or from_scontrol(jobid)
    if info is None:
        # gone from squeue/scontrol (MinJobAge) and no accounting: its end is unknown, and a
        # rerun of the study decides (the case tool skips what is up to date)
        print(f"erodem: SLURM job {jobid}: unknown to sacct and scontrol; taken as failed",
              file=sys.stderr)
        print("failed")
        return
    state, name, limit = info
    if state in RUNNING:
        print("running")
    elif state == "COMPLETED":
        print("success")
    else:
        print(describe(jobid, state, name, limit), file=sys.stderr)
        print("failed")


if __name__ == "__main__":
    main()
