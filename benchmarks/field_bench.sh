#!/usr/bin/env bash
# Frozen-field benchmark: load time, memory, hinted (particle-like paths) and cold
# locate+interpolate rates for FIELD.h5. Prints figures; it is not a test.
#   benchmarks/field_bench.sh FIELD.h5 [--particles N] [--steps S] [--fraction F]
# Needs the build (cmake --build build); the program is build/bin/field_bench.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
bin=${FIELD_BENCH:-$top/build/bin/field_bench}
if [ $# -lt 1 ] || [ "$1" = "--help" ]; then
  sed -n '2,5p' "$0" | sed 's/^# \{0,1\}//'
  exit $([ $# -lt 1 ] && echo 2 || echo 0)
fi
[ -f "$1" ] || { echo "field_bench.sh: field file '$1' not found" >&2; exit 1; }
[ -x "$bin" ] || { echo "field_bench.sh: $bin missing; build first (cmake --build build)" >&2; exit 1; }
echo "machine      $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(awk '/MemTotal/ {printf "%.0f GiB", $2/1048576}' /proc/meminfo)"
echo "file         $1 ($(du -h "$1" | cut -f1))"
exec "$bin" "$@"
