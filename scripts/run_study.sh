#!/usr/bin/env bash
# Runs a study (docs/study.md) with Snakemake: gas cases mesh -> cfd -> export once per gas
# field, particle runs dem -> post linked to them, then the report.
#   scripts/run_study.sh STUDY.toml [--profile quick|paper] [--out DIR] [--np N]
#                        [--set KEY=VALUE]... [--snakemake-profile DIR] [SNAKEMAKE ARGS...]
# e.g. scripts/run_study.sh cases/ubend/spheres.toml --profile quick
#      scripts/run_study.sh cases/ubend/spheres.toml --profile quick -n      (dry run: what would run)
# Default out: runs/study-NAME-PROFILE; --np: MPI ranks per cfd/dem job (default 1 with --cores
# all: jobs side by side, more study throughput than one job on all cores, docs/study.md
# "Throughput"); with --np N, --cores is N unless given. Re-running does only what changed.
# --set: an erodem-case value for every run over the study file's (e.g. dem.stepping=multirate);
# give it its own --out, or the runs of the study without it are redone.
# --snakemake-profile: a Snakemake profile, e.g. cases/workflow/slurm for a SLURM cluster.
# A failing run does not stop the others (--keep-going); the report then waits for a rerun.
# Builds first (scripts/build.sh) unless ERODEM_NO_BUILD=1.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
if [ $# -lt 1 ] || [ "${1#-}" != "$1" ]; then
  sed -n '2,15p' "$0" | sed 's/^# \{0,1\}//' >&2
  exit 2
fi
study=$(realpath "$1"); shift
[ -f "$study" ] || { echo "run_study: error: study file $study not found" >&2; exit 2; }
profile=quick; out=""; np=""; extra=(); cores=""; sets=""
while [ $# -gt 0 ]; do
  case "$1" in
    --profile) profile=$2; shift 2 ;;
    --out) out=$(realpath -m "$2"); shift 2 ;;
    --np) np=$2; shift 2 ;;
    --cores|-c) cores=$2; shift 2 ;;
    --set) sets="${sets:+$sets;}$2"; shift 2 ;;
    --snakemake-profile) extra+=(--profile "$(realpath "$2")"); shift 2 ;;
    *) extra+=("$1"); shift ;;
  esac
done
# no --np: 1-rank jobs side by side on all cores (docs/study.md "Throughput"); --np N: N ranks
# per job and, unless --cores says otherwise, one job at a time (as a cluster profile expects)
if [ -z "$np" ]; then np=1; cores=${cores:-$(nproc)}; else cores=${cores:-$np}; fi
[ "${ERODEM_NO_BUILD:-0}" = 1 ] || bash "$top/scripts/build.sh" >/dev/null
source "$top/scripts/env.sh"
# the Snakefile imports erodem.case.study: the two package roots, as in the build/bin wrappers
export PYTHONPATH="$top/cases:$top/flowfield_export${PYTHONPATH:+:$PYTHONPATH}"
if [ -z "$out" ]; then
  name=$(/usr/bin/python3 -c \
    'import sys
from erodem.case.study import expand, CaseError
try:
    print(expand(sys.argv[1], sys.argv[2])["name"])
except CaseError as e:
    sys.exit(f"run_study: error: {e}")' \
    "$study" "$profile") || exit 2
  out=$top/runs/study-$name-$profile
fi
mkdir -p "$out"
config=(study="$study" profile="$profile" np="$np" bin="${ERODEM_BIN:-$top/build/bin}" out="$out")
[ -z "$sets" ] || config+=(set="$sets")
# Snakemake's own records (.snakemake/: locks, what ran with which parameters) stay in the study
exec snakemake -s "$top/cases/workflow/Snakefile" -d "$out" --cores "$cores" \
  --config "${config[@]}" --rerun-incomplete --keep-going --printshellcmds "${extra[@]}"
