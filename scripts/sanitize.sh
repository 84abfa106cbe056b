#!/usr/bin/env bash
# The whole test suite under AddressSanitizer + UndefinedBehaviorSanitizer (preset `asan`, gcc,
# build-asan/), then the libFuzzer targets (preset `fuzz`, clang, build-fuzz/), each fuzzed for
# MCL_FUZZ_SECONDS (default 20) seconds. Prints the time of every step.
#   scripts/sanitize.sh            both parts
#   scripts/sanitize.sh --asan     only the sanitized test suite
#   scripts/sanitize.sh --fuzz     only the fuzz runs
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
jobs=$(nproc)
run_asan=1 run_fuzz=1
case "${1:-}" in
  --asan) run_fuzz=0 ;;
  --fuzz) run_asan=0 ;;
  "") ;;
  *) echo "usage: scripts/sanitize.sh [--asan|--fuzz]" >&2; exit 2 ;;
esac

started=$(date +%s)
step() {
  local name=$1
  shift
  local t0
  t0=$(date +%s)
  echo "== sanitize.sh: $name"
  "$@"
  echo "== sanitize.sh: $name took $(($(date +%s) - t0)) s"
}

if [ "$run_asan" = 1 ]; then
  step "configure (asan)" cmake --preset asan >/dev/null
  step "build (asan)" cmake --build --preset asan -j "$jobs"
  step "tests (asan)" ctest --preset asan -j "$jobs"
fi

if [ "$run_fuzz" = 1 ]; then
  if ! command -v clang++ >/dev/null; then
    echo "sanitize.sh: clang++ not found (scripts/setup.sh installs it); fuzzing skipped" >&2
    exit 1
  fi
  step "configure (fuzz)" cmake --preset fuzz -DMCL_FUZZ_SECONDS="${MCL_FUZZ_SECONDS:-20}" >/dev/null
  step "build (fuzz)" cmake --build --preset fuzz -j "$jobs"
  # One fuzzer per core; each stops by itself after MCL_FUZZ_SECONDS.
  step "fuzz runs" ctest --test-dir build-fuzz/fuzz --output-on-failure -j "$jobs"
fi
echo "== sanitize.sh: all steps took $(($(date +%s) - started)) s"
