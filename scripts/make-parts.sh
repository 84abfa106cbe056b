#!/usr/bin/env bash
# Regenerates the example part library (examples/parts/*.dae and *.glb) with Blender, headless.
# Needs Blender 3.x on PATH (Debian: apt-get install blender python3-numpy; the glTF exporter
# needs NumPy), or BLENDER=/path/to/blender.
# Usage: scripts/make-parts.sh [--format dae|glb|both] [output folder] [part name...]
#   --format  which files to write (default both): COLLADA with Blender's COLLADA exporter, glTF
#             binary with Blender's glTF exporter (settings in examples/parts/mcl_part_export.py).
# Blender runs on one thread (-t 1) so that every run writes the same geometry (only the .dae
# files' <created>/<modified> stamps change). The exported .dae files are then slimmed by
# examples/parts/slim_parts.py (the data Blender repeats per morph target and per corner).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
blender=${BLENDER:-blender}
format=both
if [ "${1:-}" = "--format" ]; then
  format=${2:-}
  shift 2 || true
fi
case "$format" in
  dae|glb|both) ;;
  *) echo "make-parts: --format takes dae, glb or both" >&2; exit 2 ;;
esac
if ! command -v "$blender" >/dev/null; then
  echo "make-parts: Blender not found; install it (apt-get install blender) or set BLENDER" >&2
  exit 1
fi
out=${1:-$root/examples/parts}
shift || true
"$blender" -b --factory-startup -t 1 --python-exit-code 1 -P "$root/examples/parts/make_parts.py" -- "$out" --format "$format" "$@" \
  | grep -v '^Collada export to\|^Info: Exported\|^Blender quit\|^Blender [0-9]\|^[0-9:]* | INFO: \|^$\|Draco mesh compression is not available'
if [ "$format" = glb ]; then
  exit 0
fi
if [ $# -gt 0 ]; then
  for name in "$@"; do python3 "$root/examples/parts/slim_parts.py" "$out/$name.dae"; done
else
  python3 "$root/examples/parts/slim_parts.py" "$out"/*.dae
fi
