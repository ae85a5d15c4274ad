#!/usr/bin/env bash
# Installs what is missing, configures and builds erodem into ./build (user commands in build/bin).
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
bash "$top/scripts/install-deps.sh"
cmake -S "$top" -B "$top/build" -DCMAKE_BUILD_TYPE=Release > "$top/build.configure.log" 2>&1 \
  || { cat "$top/build.configure.log"; exit 1; }
cmake --build "$top/build" -j "$(nproc)"
