#!/usr/bin/env bash
# Builds erodem (installing what is missing) and runs the test suite: `ctest -L fast`.
# Pass `slow` to run the full-size checks instead (tens of minutes).
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
label=${1:-fast}
bash "$top/scripts/build.sh"
source "$top/scripts/env.sh"
cd "$top/build"
ctest -L "$label" --output-on-failure -j "$(nproc)" --timeout 900
