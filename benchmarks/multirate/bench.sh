#!/usr/bin/env bash
# Runs one of this directory's Python benchmarks with erodem's package roots (cases/,
# flowfield_export/) and this directory on PYTHONPATH, as the build/bin wrappers do:
#   benchmarks/multirate/bench.sh ubend_ratio|elbow_vs_peer|throughput|rates|skin_sweep|paper_estimate ARGS...
# (`bench.sh NAME -h` for each one's arguments). Run it under `nice -n 10` on a shared machine.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
[ $# -ge 1 ] || { sed -n '2,5p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }
name=$1; shift
[ -f "$here/$name.py" ] || { echo "bench.sh: no benchmark '$name' (valid: ubend_ratio, elbow_vs_peer, throughput, rates, skin_sweep, paper_estimate)" >&2; exit 2; }
source "$top/scripts/env.sh"
export PYTHONPATH="$here:$top/cases:$top/flowfield_export${PYTHONPATH:+:$PYTHONPATH}"
exec /usr/bin/python3 "$here/$name.py" "$@"
