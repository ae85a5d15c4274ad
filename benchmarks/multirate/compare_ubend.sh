#!/usr/bin/env bash
# Multirate against fixed stepping on the same solved gas case (issue 12; prints figures, not a
# test): two particle cases of the ubend template with the same feed, seed and windows, one with
# dem.stepping = fixed and one with multirate, linked to GAS_CASE; each run through the post stage
# under /usr/bin/time; then compare_ubend.py prints particle-steps, CPU time per simulated second
# and the wear results with their s.e., and the ratios.
#   benchmarks/multirate/compare_ubend.sh GAS_CASE WORK_DIR [--np N] [--set KEY=VALUE ...]
# GAS_CASE: a solved case (erodem-case run --until export), e.g. runs/ubend-default.
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
bin=${ERODEM_BIN:-$top/build/bin}
[ $# -ge 2 ] || { sed -n '2,8p' "$0" | sed 's/^# \{0,1\}//'; exit 2; }
gas=$(cd "$1" && pwd); work=$2; shift 2
np=1 sets=()
while [ $# -gt 0 ]; do
  case "$1" in
    --np) np=$2; shift 2 ;;
    --set) sets+=(--set "$2"); shift 2 ;;
    *) echo "compare_ubend.sh: unknown option '$1' (valid: --np N --set KEY=VALUE)" >&2; exit 2 ;;
  esac
done
[ -f "$gas/field.h5" ] || { echo "compare_ubend.sh: $gas/field.h5 not found (need a solved case)" >&2; exit 1; }
mkdir -p "$work"
for stepping in fixed multirate; do
  case_dir="$work/$stepping"
  "$bin/erodem-case" new ubend "$case_dir" --force --set dem.stepping=$stepping "${sets[@]}" >/dev/null
  "$bin/erodem-case" link-gas "$gas" "$case_dir" >/dev/null
  /usr/bin/time -v -o "$work/$stepping.time" "$bin/erodem-case" run "$case_dir" --until post --np "$np" \
    > "$work/$stepping.out"
  echo "$stepping: $(grep -E 'Elapsed' "$work/$stepping.time")"
done
/usr/bin/python3 "$(dirname "$0")/compare_ubend.py" "$work/fixed" "$work/multirate" \
  "$work/fixed.time" "$work/multirate.time"
