#!/usr/bin/env bash
# The per-step cost that does not grow with the particles (issues 11/12; prints figures, not a
# test): the dem stage's own script (walls, fix wear/siem, insertion, counters) on a template's
# wall with a handful of particles in flight, no gas forces, for a few thousand steps.
#   benchmarks/step_cost/step_cost.sh WORK_DIR [--template ubend|elbow90] [--np N]
#       [--steps "N1 N2"] [--feed P] [--repeat R] [--perf]     (ERODEM=path picks another erodem)
# CPU time (perf stat task-clock of all ranks) of a run to step N2 minus one to step N1, over
# N2 - N1: start-up (mesh import, neighbour lists, the step-0 dumps) cancels. Each length's
# least CPU time of R runs (the least disturbed by other work on the machine).
# Also LIGGGHTS' timer split (Pair/Neigh/Comm/Outpt/Other, wall) of the N2 run, and with --perf a
# flat perf profile of one rank (perf record of the N2 run; start-up included, so read the
# per-step symbols against each other). --feed: particles per second fed through the inlet
# (4000: about 12 in flight at step 32000). WORK_DIR/TEMPLATE is the case (its mesh stage is
# reused when present).
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
here="$top/benchmarks/step_cost"
erodem=${ERODEM:-$top/build/bin/erodem}
work= template=ubend np=1 steps="2000 32000" feed=4000 repeat=3 perf=0
while [ $# -gt 0 ]; do
  case "$1" in
    --help) sed -n '2,13p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    --template) template=$2; shift 2 ;;
    --np) np=$2; shift 2 ;;
    --steps) steps=$2; shift 2 ;;
    --feed) feed=$2; shift 2 ;;
    --repeat) repeat=$2; shift 2 ;;
    --perf) perf=1; shift ;;
    -*) echo "step_cost.sh: unknown option '$1'; valid: --template NAME --np N --steps \"N1 N2\" --feed P --repeat R --perf" >&2; exit 2 ;;
    *) work=$1; shift ;;
  esac
done
[ -n "$work" ] || { sed -n '2,13p' "$0" | sed 's/^# \{0,1\}//'; exit 2; }
read -r n1 n2 <<<"$steps"
[ "${n2:-0}" -gt "$n1" ] || { echo "step_cost.sh: --steps \"N1 N2\" needs N2 > N1" >&2; exit 2; }
[ -x "$erodem" ] || { echo "step_cost.sh: $erodem missing; build first (scripts/build.sh)" >&2; exit 1; }
command -v perf >/dev/null || { echo "step_cost.sh: needs perf for the CPU times (apt-get install linux-perf)" >&2; exit 1; }
source "$top/scripts/env.sh"
export OMPI_MCA_mpi_yield_when_idle=1
case_dir="$work/$template"
mkdir -p "$work"

# The window: fill = wear = output interval = 4e-3 s (about 42,500 steps of the 150 um grain), so
# every run ends inside the fill, with no dump or wear file between N1 and N2.
if [ ! -f "$case_dir/logs/mesh.json" ]; then
  "$top/build/bin/erodem-case" new "$template" "$case_dir" --force >/dev/null
  v=$(/usr/bin/python3 -c "import tomllib,sys,math; c=tomllib.load(open(sys.argv[1],'rb'))['particles']; print(float(sys.argv[2])*c['density']*math.pi*c['diameter']**3/6)" "$case_dir/case.toml" "$feed")
  "$top/build/bin/erodem-case" new "$template" "$case_dir" --force --set dem.gas=0 \
    --set particles.mass_flow="$v" --set dem.fill_time=4e-3 --set dem.wear_time=4e-3 \
    --set dem.output_interval=4e-3 --set dem.thermo_interval=4e-3 >/dev/null
  "$top/build/bin/erodem-case" run "$case_dir" --until mesh >/dev/null
fi
info=$(PYTHONPATH="$top/cases:$top/flowfield_export" /usr/bin/python3 "$here/make_inputs.py" "$case_dir" "$n1" "$n2")

echo "machine      $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
echo "load average $(cut -d' ' -f1-3 /proc/loadavg) (start)"
echo "case         $case_dir ($template, dem.gas = 0, feed $feed particles/s), $info"
echo "erodem       $erodem"

# one_run STEPS -> "cpu_s atoms" (and log.STEPS in the case's dem/)
one_run() {
  local mpi=() out
  [ "$np" -gt 1 ] && mpi=(mpirun -np "$np")
  out=$(cd "$case_dir/dem" && rm -rf restart && mkdir restart && \
        perf stat -x, -e task-clock -o "$case_dir/dem/perf_stat.txt" -- "${mpi[@]}" "$erodem" \
        -in "in.$1" -log "log.$1" -echo none >/dev/null 2>&1) || { echo "$out" | tail -20 >&2; tail -20 "$case_dir/dem/log.$1" >&2; exit 1; }
  local cpu atoms
  cpu=$(awk -F, '/task-clock/ {print $1 / 1000}' "$case_dir/dem/perf_stat.txt")
  atoms=$(awk '/^Loop time of/ {n = $12} END {print n + 0}' "$case_dir/dem/log.$1")
  echo "$cpu $atoms"
}

# the least CPU time of each length (the runs least disturbed by the machine's other work)
b1=1e30 b2=1e30
for _ in $(seq "$repeat"); do
  read -r c1 _ < <(one_run "$n1")
  read -r c2 atoms < <(one_run "$n2")
  b1=$(awk -v a="$b1" -v b="$c1" 'BEGIN {print (b < a) ? b : a}')
  b2=$(awk -v a="$b2" -v b="$c2" 'BEGIN {print (b < a) ? b : a}')
done
best=$(awk -v a="$b1" -v b="$b2" 'BEGIN {print b - a}')
awk -v d="$best" -v s=$((n2 - n1)) -v np="$np" -v n="$atoms" 'BEGIN {
  printf "step cost    %.2f us CPU per step (all %d ranks), %d particles in flight at the end\n", 1e6 * d / s, np, n }'
echo "LIGGGHTS timer of the run to step $n2 (wall time, all of it incl. setup's share):"
sed -n '/^Loop time of/,/^Other/p' "$case_dir/dem/log.$n2" | sed 's/^/  /'

if [ "$perf" = 1 ]; then
  (cd "$case_dir/dem" && rm -rf restart && mkdir restart && \
    perf record -q --all-user -F 1999 -o perf.data -- "$erodem" -in "in.$n2" -log log.perf -echo none >/dev/null 2>&1)
  echo "perf (1 rank, user time of the run to step $n2, start-up included; self time, symbols >= 1 %):"
  perf report -i "$case_dir/dem/perf.data" --stdio --no-children --sort symbol --percent-limit 1 2>/dev/null |
    grep -v '^#' | grep -v '^$' | sed 's/ *$//; s/^ */  /' | cut -c1-110 | head -30
fi
echo "load average $(cut -d' ' -f1-3 /proc/loadavg) (end)"
