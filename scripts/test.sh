#!/usr/bin/env bash
# The whole test suite: C++ tests (Catch2 via CTest), the VS Code extension's tests, and the C++
# tests again under AddressSanitizer + UndefinedBehaviorSanitizer (scripts/sanitize.sh --asan).
# The libFuzzer runs (scripts/sanitize.sh --fuzz) are not part of it: see docs/hacking.md.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup.sh"
"$root/scripts/build.sh"
build=${MCL_BUILD_DIR:-$root/build}
ctest --test-dir "$build" --output-on-failure -j "$(nproc)"
if [ -f "$root/vscode-extension/package.json" ]; then
  (cd "$root/vscode-extension" && { [ -d node_modules ] || npm ci --no-audit --no-fund; } && npm test)
fi
"$root/scripts/sanitize.sh" --asan
