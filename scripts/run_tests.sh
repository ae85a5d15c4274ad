#!/usr/bin/env bash
# Builds erodem (installing what is missing) and runs the test suite: `ctest -L fast`, then
# `ctest -L cluster` (the study workflow through a real single-node SLURM that the tests start in a
# temporary directory and stop again; Debian's slurm-wlm and munge are installed first).
# Pass a label to run only that one: `fast`, `cluster`, or `slow` (full-size checks, tens of minutes).
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
labels=${1:-"fast cluster"}
bash "$top/scripts/build.sh"
case " $labels " in *" cluster "*) bash "$top/scripts/install-deps.sh" --cluster ;; esac
source "$top/scripts/env.sh"
cd "$top/build"
for label in $labels; do
  ctest -L "$label" --output-on-failure -j "$(nproc)" --timeout 900
done
