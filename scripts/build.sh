#!/usr/bin/env bash
# Configures and builds into build/ (or $MCL_BUILD_DIR) with every core.
#   scripts/build.sh [-D...]          everything: tools, tests, benchmarks, the Python module
#   scripts/build.sh --tools [-D...]  the command-line tools only (target mcl_tools; quickstart)
# Both use the same build folder, so the full build after a --tools one compiles only the rest.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${MCL_BUILD_DIR:-$root/build}
targets=()
if [ "${1:-}" = "--tools" ]; then
  targets=(--target mcl_tools)
  shift
fi
generator=()
command -v ninja >/dev/null && [ ! -f "$build/CMakeCache.txt" ] && generator=(-G Ninja)
cmake -S "$root" -B "$build" "${generator[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo "$@" >/dev/null
cmake --build "$build" -j "$(nproc)" "${targets[@]}"
