#!/usr/bin/env bash
# Ellipsoid-vs-sphere benchmark (prints figures; not a test): CPU ns per particle-step of the
# study's oblate (c/a 0.7071) and prolate (c/a 2) ellipsoids and of the superquadric path on a
# sphere, against spheres on the sphere path, at the same particle count in the U-bend walls.
#   benchmarks/superquadric/bench_superquadric.sh [RUN_DIR] [--particles N] [--steps M]
#       [--repeat R]        (ERODEM=path picks another erodem binary)
# RUN_DIR: a solved U-bend case (geometry/, field.h5; only read). Default: ERODEM_SOLVED_RUN,
# else build/runs/ubend-default, made first if missing (tests/support/make_solved_run.sh).
# Inputs: make_sq_bench.py (N particles placed in the bend, same centres, velocities, dt, walls,
# contact law, gas field with Hoelzer-Sommerfeld drag for every variant; fixed-step path).
# Clock: CPU time (user + sys, perf stat task-clock) of a run with M timed steps minus that of
# the same input with 0 (cancels start-up, field and mesh loading); particle-steps = M x the
# atom count of LIGGGHTS' "Loop time" line of the timed run (exact: no particle leaves the bend
# within M steps; the script stops if the count changed). Variants run side by side inside each
# repeat, so a change of the machine's load hits all alike; each figure is the best of R.
# LIGGGHTS' Loop time (wall clock) is printed too but is inflated on a loaded machine.
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
here="$top/benchmarks/superquadric"
erodem=${ERODEM:-$top/build/bin/erodem}
run_dir=
particles=400 steps=3000 repeat=3
while [ $# -gt 0 ]; do
  case "$1" in
    --help) sed -n '2,16p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    --particles) particles=$2; shift 2 ;;
    --steps) steps=$2; shift 2 ;;
    --repeat) repeat=$2; shift 2 ;;
    -*) echo "bench_superquadric.sh: unknown option '$1'; valid: --particles N --steps M --repeat R" >&2; exit 2 ;;
    *) run_dir=$1; shift ;;
  esac
done
if [ -z "$run_dir" ]; then
  run_dir=${ERODEM_SOLVED_RUN:-$top/build/runs/ubend-default}
  bash "$top/tests/support/make_solved_run.sh" "$run_dir" "$top/build/bin/erodem-case" >&2
fi
for f in geometry/wall.stl geometry/outlet.stl geometry/bend.json field.h5 case.toml; do
  [ -f "$run_dir/$f" ] || { echo "bench_superquadric.sh: $run_dir/$f not found (need a solved case)" >&2; exit 1; }
done
[ -x "$erodem" ] || { echo "bench_superquadric.sh: $erodem missing; build first (cmake --build build)" >&2; exit 1; }
command -v perf >/dev/null || { echo "bench_superquadric.sh: perf not found (apt-get install linux-perf)" >&2; exit 1; }
source "$top/scripts/env.sh"

work=$(mktemp -d /tmp/bench_sq.XXXXXX)
trap 'rm -rf "$work"' EXIT
echo "machine      $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
echo "load average $(cut -d' ' -f1-3 /proc/loadavg) (start)"
echo "case         $run_dir"
setup=$(PYTHONPATH="$top/cases:$top/flowfield_export:$top/benchmarks/cfd_frozen" /usr/bin/python3 "$here/make_sq_bench.py" "$run_dir" "$work" --particles "$particles")
echo "setup        $setup"
echo "timed steps  $steps per run (after 200 warm-up steps), 1 rank, best of $repeat"

# one_run INPUT STEPS -> "loop_wall_s cpu_s atoms_end"
one_run() {
  local out loop atoms cpu
  out=$(cd "$work" && perf stat -x, -e task-clock -o "$work/perf.txt" -- "$erodem" -in "$1" \
        -log none -var steps "$2" 2>&1) || { echo "$out" | tail -20 >&2; exit 1; }
  loop=$(echo "$out" | awk -v s="$2" '/^Loop time of/ && $9 == s {print $4}' | tail -1)
  atoms=$(echo "$out" | awk -v s="$2" '/^Loop time of/ && $9 == s {print $12}' | tail -1)
  cpu=$(awk -F, '/task-clock/ {print $1 / 1000}' "$work/perf.txt")
  echo "${loop:-0} $cpu ${atoms:-0}"
}

variants="sphere sq_sphere oblate prolate"
declare -A best_cpu=() best_wall=() atoms=()
for _ in $(seq "$repeat"); do
  for v in $variants; do
    read -r wall cpu_m n < <(one_run "in.$v" "$steps")
    read -r _ cpu_0 _ < <(one_run "in.$v" 0)
    if [ "$n" != "$particles" ]; then
      echo "bench_superquadric.sh: $v ended with $n atoms, not $particles: particle-steps not exact" >&2
      exit 1
    fi
    atoms[$v]=$n
    best_wall[$v]=$(awk -v a="${best_wall[$v]:-1e30}" -v b="$wall" 'BEGIN {print (b < a) ? b : a}')
    best_cpu[$v]=$(awk -v a="${best_cpu[$v]:-1e30}" -v b="$cpu_m" -v c="$cpu_0" 'BEGIN {d = b - c; print (d < a) ? d : a}')
  done
done
printf "%-10s %6s %12s %12s %12s %10s\n" variant atoms "p-steps" "cpu-ns/ps" "wall-ns/ps" "cpu ratio"
for v in $variants; do
  awk -v v="$v" -v n="${atoms[$v]}" -v m="$steps" -v c="${best_cpu[$v]}" -v w="${best_wall[$v]}" \
      -v c0="${best_cpu[sphere]}" 'BEGIN {ps = n * m;
      printf "%-10s %6d %12d %12.1f %12.1f %9.2fx\n", v, n, ps, 1e9 * c / ps, 1e9 * w / ps, c / c0}'
done
echo "load average $(cut -d' ' -f1-3 /proc/loadavg) (end)"
echo "cpu ratio: CPU time per particle-step over the sphere path's (target: ellipsoids <= 3x)"
