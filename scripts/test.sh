#!/usr/bin/env bash
# The whole test suite: C++ tests (Catch2 via CTest), the VS Code extension's tests, the C++
# tests again under AddressSanitizer + UndefinedBehaviorSanitizer, and a short bounded run of
# every libFuzzer target (scripts/sanitize.sh; MCL_FUZZ_SECONDS per target, 60 here).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup.sh"
"$root/scripts/build.sh"
build=${MCL_BUILD_DIR:-$root/build}
ctest --test-dir "$build" --output-on-failure -j "$(nproc)"
if [ -f "$root/vscode-extension/package.json" ]; then
  (cd "$root/vscode-extension" && { [ -d node_modules ] || npm ci --no-audit --no-fund; } && npm test)
fi
# Both halves: the sanitized suite, then the fuzz build (clang, ~4 min from scratch on 2 cores)
# and the fuzz runs (5 targets, two at a time: 3 × MCL_FUZZ_SECONDS). docs/hacking.md has the
# measured times and the long run.
MCL_FUZZ_SECONDS=${MCL_FUZZ_SECONDS:-60} "$root/scripts/sanitize.sh"
