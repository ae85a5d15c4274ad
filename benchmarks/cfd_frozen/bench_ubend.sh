#!/usr/bin/env bash
# U-bend benchmark of fix cfd/frozen (prints figures; not a test): particle-steps per second of
# the default U-bend with its particles in flight, without the fix and with it (every 1, every 10),
# on 1 and 2 MPI ranks, and the cost the fix adds to a step.
#   benchmarks/cfd_frozen/bench_ubend.sh [RUN_DIR] [--particles N] [--steps M] [--repeat R]
#       [--every "1 10"] [--ranks "1 2"]     (ERODEM=path picks another erodem binary)
# RUN_DIR: a solved case with geometry/ and field.h5 (default /work/runs/ubend-default; only read).
# Walls, contacts, time step and skin are the dem stage's (make_ubend_bench.py says which).
# Two clocks: LIGGGHTS' "Loop time" (wall) of the M timed steps, and CPU time (user + sys of all
# ranks: perf stat task-clock of mpirun and its children) of a run with M timed steps minus one
# with 0 (cancels start-up and field loading). The machine may be loaded by other work: CPU time
# is the steadier figure; each figure is the best of R runs. MPI ranks yield when idle
# (OMPI_MCA_mpi_yield_when_idle=1), but the 2-rank CPU time still includes some waiting.
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
here="$top/benchmarks/cfd_frozen"
erodem=${ERODEM:-$top/build/bin/erodem}
run_dir=/work/runs/ubend-default
particles=3000 steps=6000 repeat=3 everies="1 10" ranks="1 2"
while [ $# -gt 0 ]; do
  case "$1" in
    --help) sed -n '2,14p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    --particles) particles=$2; shift 2 ;;
    --steps) steps=$2; shift 2 ;;
    --repeat) repeat=$2; shift 2 ;;
    --every) everies=$2; shift 2 ;;
    --ranks) ranks=$2; shift 2 ;;
    -*) echo "bench_ubend.sh: unknown option '$1'; valid: --particles N --steps M --repeat R --every LIST --ranks LIST" >&2; exit 2 ;;
    *) run_dir=$1; shift ;;
  esac
done
for f in geometry/wall.stl geometry/bend.json field.h5 case.toml; do
  [ -f "$run_dir/$f" ] || { echo "bench_ubend.sh: $run_dir/$f not found (need a solved case)" >&2; exit 1; }
done
[ -x "$erodem" ] || { echo "bench_ubend.sh: $erodem missing; build first (cmake --build build)" >&2; exit 1; }
source "$top/scripts/env.sh"
export OMPI_MCA_mpi_yield_when_idle=1

work=$(mktemp -d /tmp/bench_ubend.XXXXXX)
trap 'rm -rf "$work"' EXIT
echo "machine      $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(. /etc/os-release && echo "$PRETTY_NAME")"
echo "load average $(cut -d' ' -f1-3 /proc/loadavg) (start)"
echo "case         $run_dir"
setup=$(PYTHONPATH="$top/cases:$top/flowfield_export" /usr/bin/python3 "$here/make_ubend_bench.py" "$run_dir" "$work" --particles "$particles" --every $everies)
echo "setup        $setup"
echo "timed steps  $steps per run (after 200 warm-up steps), best of $repeat"

# one_run INPUT NP STEPS -> "loop_wall_s cpu_s atoms"
one_run() {
  local mpi=() out
  [ "$2" -gt 1 ] && mpi=(mpirun -np "$2")
  out=$(cd "$work" && perf stat -x, -e task-clock -o "$work/perf.txt" -- "${mpi[@]}" "$erodem" \
        -in "$1" -log none -var steps "$3" 2>&1) || { echo "$out" | tail -20 >&2; exit 1; }
  local loop atoms cpu
  loop=$(echo "$out" | awk -v s="$3" '/^Loop time of/ && $9 == s {print $4}' | tail -1)
  atoms=$(echo "$out" | awk -v s="$3" '/^Loop time of/ && $9 == s {print $12}' | tail -1)
  cpu=$(awk -F, '/task-clock/ {print $1 / 1000}' "$work/perf.txt")
  echo "${loop:-0} $cpu ${atoms:-0}"
}

printf "%-26s %5s %13s %10s %13s %10s %9s\n" variant ranks "p-steps/s" "ns/p-step" "p-steps/cpu-s" "cpu-ns/ps" "+cpu"
inputs="in.nogas $(for e in $everies; do echo in.gas$e; done)"
for np in $ranks; do
  declare -A best_wall=() best_cpu=() atoms=()
  # repeats outside, variants inside: a change of the machine's load hits all variants alike
  for _ in $(seq "$repeat"); do
    for input in $inputs; do
      read -r wall cpu_m n < <(one_run "$input" "$np" "$steps")
      read -r _ cpu_0 _ < <(one_run "$input" "$np" 0)
      atoms[$input]=$n
      best_wall[$input]=$(awk -v a="${best_wall[$input]:-1e30}" -v b="$wall" 'BEGIN {print (b < a) ? b : a}')
      best_cpu[$input]=$(awk -v a="${best_cpu[$input]:-1e30}" -v b="$cpu_m" -v c="$cpu_0" 'BEGIN {d = b - c; print (d < a) ? d : a}')
    done
  done
  base=""
  for input in $inputs; do
    case $input in in.nogas) name="no gas forces" ;; *) name="cfd/frozen every ${input#in.gas}" ;; esac
    # particle-steps: atoms at the end x steps (a handful leave through the outlet on the way)
    line=$(awk -v w="${best_wall[$input]}" -v c="${best_cpu[$input]}" -v n="${atoms[$input]}" -v s="$steps" \
               -v np="$np" -v base="$base" 'BEGIN {
      ps = n * s; cns = 1e9 * c / ps
      extra = (base == "") ? "-" : sprintf("%+.0f %%", 100 * (cns - base) / base)
      printf "%13.3e %10.1f %13.3e %10.1f %9s|%.4f", ps / w, 1e9 * w * np / ps, ps / c, cns, extra, cns }')
    [ -z "$base" ] && base=${line##*|}
    printf "%-26s %5d %s\n" "$name" "$np" "${line%|*}"
  done
  unset best_wall best_cpu atoms
done
echo "load average $(cut -d' ' -f1-3 /proc/loadavg) (end)"
echo "ns/p-step = wall time x ranks / particle-steps; cpu-ns/ps = CPU time of all ranks / particle-steps;"
echo "+cpu = CPU time the fix adds to a step without it."
