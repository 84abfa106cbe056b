#!/usr/bin/env bash
# Configures and builds into build/ (or $MCL_BUILD_DIR) with every core.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${MCL_BUILD_DIR:-$root/build}
generator=()
command -v ninja >/dev/null && [ ! -f "$build/CMakeCache.txt" ] && generator=(-G Ninja)
cmake -S "$root" -B "$build" "${generator[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo "$@" >/dev/null
cmake --build "$build" -j "$(nproc)"
