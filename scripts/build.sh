#!/usr/bin/env bash
# Installs what is missing, configures and builds erodem into ./build (user commands in build/bin).
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
bash "$top/scripts/install-deps.sh"
# ccache, where installed, makes rebuilds and several checkouts cheap (not required).
launcher=()
if command -v ccache >/dev/null 2>&1; then
  launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$(dirname "$top")}
fi
cmake -S "$top" -B "$top/build" -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" > "$top/build.configure.log" 2>&1 \
  || { cat "$top/build.configure.log"; exit 1; }
cmake --build "$top/build" -j "$(nproc)"
