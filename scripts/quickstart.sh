#!/usr/bin/env bash
# The main job: install what the tools need, build the tools (not the tests, benchmarks or the
# Python module: scripts/test.sh builds those in the same folder), check the bundled example and
# generate a vehicle.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup.sh" --tools
"$root/scripts/build.sh" --tools
build=${MCL_BUILD_DIR:-$root/build}
example=${1:-$root/examples/hatchback/hatchback.mcl}
echo "== mcl-check $example"
"$build/checker/mcl-check" "$example"
if [ -x "$build/engine/mcl-gen" ]; then
  out=$root/out/$(basename "${example%.mcl}").glb
  mkdir -p "$root/out"
  echo "== mcl-gen $example"
  "$build/engine/mcl-gen" "$example" --seed 1 -o "$out"
  echo "wrote $out"
fi
