#!/usr/bin/env bash
# ctest fixture of the slow label (slow.solved_ubend): the solved default U-bend the slow tests
# read. With ERODEM_SOLVED_RUN set, checks that it holds a solved run and uses it as it is;
# otherwise makes one in RUN_DIR (under the build tree) with erodem-case, up to field.h5:
# mesh, gas solve on all cores, export. A second call finds the stages up to date and skips them.
#   make_solved_run.sh RUN_DIR ERODEM_CASE
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
run_dir=$1 erodem_case=$2
if [ -n "${ERODEM_SOLVED_RUN:-}" ]; then
  for f in case.toml field.h5 foam; do
    [ -e "$ERODEM_SOLVED_RUN/$f" ] || {
      echo "make_solved_run.sh: ERODEM_SOLVED_RUN=$ERODEM_SOLVED_RUN has no $f (not a solved run)" >&2
      exit 1; }
  done
  echo "using the solved run ERODEM_SOLVED_RUN=$ERODEM_SOLVED_RUN"
  exit 0
fi
source "$top/scripts/env.sh"
if [ ! -f "$run_dir/case.toml" ]; then
  "$erodem_case" new ubend "$run_dir"
fi
"$erodem_case" run "$run_dir" --np "$(nproc)" --until export
