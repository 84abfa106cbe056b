#!/usr/bin/env bash
# Regenerates the example part library (examples/parts/*.dae) with Blender, headless.
# Needs Blender 3.x on PATH (Debian: apt-get install blender), or BLENDER=/path/to/blender.
# Usage: scripts/make-parts.sh [output folder] [part name...]
# Blender runs on one thread (-t 1) so that every run writes the same geometry (only the
# files' <created>/<modified> stamps change). The exported files are then slimmed by
# examples/parts/slim_parts.py (the data Blender repeats per morph target and per corner).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
blender=${BLENDER:-blender}
if ! command -v "$blender" >/dev/null; then
  echo "make-parts: Blender not found; install it (apt-get install blender) or set BLENDER" >&2
  exit 1
fi
out=${1:-$root/examples/parts}
shift || true
"$blender" -b --factory-startup -t 1 --python-exit-code 1 -P "$root/examples/parts/make_parts.py" -- "$out" "$@" \
  | grep -v '^Collada export to\|^Info: Exported\|^Blender quit\|^Blender [0-9]'
if [ $# -gt 0 ]; then
  for name in "$@"; do python3 "$root/examples/parts/slim_parts.py" "$out/$name.dae"; done
else
  python3 "$root/examples/parts/slim_parts.py" "$out"/*.dae
fi
