#!/usr/bin/env bash
# What bounds a multirate stepper's gain on the U-bend (issue 12's first step; prints figures, not a
# test): one fixed-step dem run with particle dumps in a gas field already solved, then
# near_wall_fraction.py on the dumps (fraction of particle-time within reach of the wall for a
# range of long steps, p-p collision rate) and LIGGGHTS' own timing breakdown of the run.
#   benchmarks/multirate/measure_bounds.sh GAS_CASE WORK_DIR [--feed N] [--np N] [--set KEY=VALUE ...]
# GAS_CASE: a solved case (erodem-case run --until export), e.g. runs/ubend-default; its
# [geometry] [gas] [mesh] [cfd] are taken over. WORK_DIR: created; holds the particle case.
# --feed: particles per second (default 4000; the paper's 0.000208 kg/s is 44,400/s at 150 um: the
# fractions per particle do not depend on the feed in this dilute flow, the run time does).
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
bin=${ERODEM_BIN:-$top/build/bin}
[ $# -ge 2 ] || { sed -n '2,10p' "$0" | sed 's/^# \{0,1\}//'; exit 2; }
gas=$(cd "$1" && pwd); work=$2; shift 2
feed=4000 np=2 sets=()
while [ $# -gt 0 ]; do
  case "$1" in
    --feed) feed=$2; shift 2 ;;
    --np) np=$2; shift 2 ;;
    --set) sets+=(--set "$2"); shift 2 ;;
    *) echo "measure_bounds.sh: unknown option '$1' (valid: --feed N --np N --set KEY=VALUE)" >&2; exit 2 ;;
  esac
done
[ -f "$gas/field.h5" ] || { echo "measure_bounds.sh: $gas/field.h5 not found (need a solved case)" >&2; exit 1; }
mkdir -p "$work"
case_dir="$work/case"
mkdir -p "$case_dir"
# the gas case's geometry/gas/mesh/cfd, and a window with the flow through the bend established
# (first particles leave the outlet at about 0.09 s at 30.48 m/s)
d=$(/usr/bin/python3 -c "import tomllib,sys; c=tomllib.load(open(sys.argv[1],'rb')); print(c['particles']['diameter'])" "$gas/case.toml")
rho=$(/usr/bin/python3 -c "import tomllib,sys; c=tomllib.load(open(sys.argv[1],'rb')); print(c['particles']['density'])" "$gas/case.toml")
mflow=$(/usr/bin/python3 -c "import math,sys; d,rho,n=map(float,sys.argv[1:]); print(n*rho*math.pi*d**3/6)" "$d" "$rho" "$feed")
"$bin/erodem-case" new ubend "$case_dir" --force \
  $(/usr/bin/python3 - "$gas/case.toml" <<'PY'
import sys, tomllib
c = tomllib.load(open(sys.argv[1], "rb"))
for sec in ("geometry", "gas", "mesh", "cfd"):
    for k, v in c[sec].items():
        if isinstance(v, list):
            v = ",".join(str(x) for x in v)
        print(f"--set {sec}.{k}={v}")
PY
) --set particles.mass_flow="$mflow" --set dem.fill_time=0.12 --set dem.wear_time=0.03 \
  --set dem.particle_dump_interval=2e-5 "${sets[@]}" >/dev/null
"$bin/erodem-case" link-gas "$gas" "$case_dir" >/dev/null
start=$(date +%s)
"$bin/erodem-case" run "$case_dir" --until dem --np "$np"
echo "dem stage: $(( $(date +%s) - start )) s wall on $np ranks, feed $feed particles/s"
PYTHONPATH="$top/flowfield_export${PYTHONPATH:+:$PYTHONPATH}" /usr/bin/python3 "$(dirname "$0")/near_wall_fraction.py" "$case_dir" --json "$work/bounds.json"
echo "LIGGGHTS timing breakdown of the run (last 'Loop time' block of dem/log.dem):"
awk '/^Loop time/{blk=""} {blk=blk $0 "\n"} END{printf "%s", blk}' "$case_dir/dem/log.dem" |
  sed -n '/^Loop time/,/^$/p;/^Pair  /,/^Other/p' | head -20
