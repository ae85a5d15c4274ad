#!/usr/bin/env bash
# The main job on the default case: installs what is missing, builds erodem, creates the default
# U-bend case (paper geometry, R/D = 3.25, 30.48 m/s) in runs/ubend-default and runs its stages
# (mesh -> gas solve -> export to field.h5 -> particles with wear (dem, a short configuration:
# the template's 0.045 s fill + 0.02 s window) -> post: runs/ubend-default/post/wear_vs_angle.png
# and wall_map.png).
# Re-running skips the stages that are up to date. Extra arguments go to `erodem-case run`
# (e.g. --np 1, --until cfd, --force).
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
bash "$top/scripts/build.sh"
source "$top/scripts/env.sh"
case_dir=${ERODEM_CASE_DIR:-$top/runs/ubend-default}
if [ ! -f "$case_dir/case.toml" ]; then
  "$top/build/bin/erodem-case" new ubend "$case_dir"
fi
"$top/build/bin/erodem-case" run "$case_dir" --np "${ERODEM_NP:-$(nproc)}" "$@"
if [ -f "$case_dir/post/summary.json" ]; then
  echo "extrados wear curve: $case_dir/post/wear_vs_angle.png"
  echo "wall map:            $case_dir/post/wall_map.png"
fi
