#!/usr/bin/env bash
# Regenerates docs/gallery.md and its images: generates vehicles from the example rule sets
# with mcl-gen, then renders them with Blender (headless, Workbench renderer).
# Needs a build (scripts/build.sh, or MCL_BUILD_DIR) and Blender 3.x (or BLENDER=/path/to/blender).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${MCL_BUILD_DIR:-$root/build}
gen=$build/engine/mcl-gen
blender=${BLENDER:-blender}
[ -x "$gen" ] || { echo "make-gallery: $gen not found; build first (scripts/build.sh)" >&2; exit 1; }
command -v "$blender" >/dev/null || { echo "make-gallery: Blender not found; install it or set BLENDER" >&2; exit 1; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
images=$root/docs/gallery
rendered=$work/images

# example | seed | primary | secondary | extra mcl-gen options (attributes not --set are drawn at random;
# an enum by its value's name: --set rim_style=sport). tests/examples/rewrite_equivalence_test.cpp
# reads this list: keep one entry a line, and only --set options.
vehicles=(
  "hatchback|1|#c8102e|#1b1b1b|"
  "hatchback|2|#f2f2f2|#202020|--set seats=3"
  "hatchback|3|#1f5fa8|#d8d8d8|--set sportiness=0.9 --set power=0.8"
  "hatchback|4|#6b8e23|#2a2a2a|--set load_capacity=0.9"
  "sports|1|#ffcc00|#111111|"
  "sports|2|#d7261e|#151515|--set aero=0.9 --set power=0.9"
  "sports|3|#2b2b2b|#ff6a00|--set aero=0.1"
  "pickup|1|#3a5f8a|#1c1c1c|"
  "pickup|2|#8b1e1e|#d0d0d0|--set has_trailer=true --set load_capacity=1"
  "pickup|3|#556b2f|#202020|--set offroad=1 --set has_flares=true --set seats=5"
  "van|1|#f0f0f0|#2d2d2d|--set seats=3"
  "van|2|#f5c518|#222222|--set seats=14"
  "van|3|#4a6fa5|#e6e6e6|--set seats=12 --set load_capacity=0.8"
  "thesis|1|#9b59b6|#1e1e1e|--set power=0.8 --set load_capacity=0.3"
)

glbs=()
rows=()
for entry in "${vehicles[@]}"; do
  IFS='|' read -r example seed primary secondary extra <<<"$entry"
  if [ "$example" = thesis ]; then file=$root/examples/thesis/fig4_2.mcl; else file=$root/examples/$example/$example.mcl; fi
  name=$example-$seed
  # shellcheck disable=SC2086
  "$gen" "$file" --randomize --seed "$seed" --primary "$primary" --secondary "$secondary" $extra -o "$work/$name.glb"
  glbs+=("$work/$name.glb")
  rel=${file#"$root"/}
  rows+=("| ![$name](gallery/$name.png) | \`mcl-gen $rel --randomize --seed $seed --primary '$primary' --secondary '$secondary'${extra:+ $extra}\` |")
done

if ! "$blender" -b --factory-startup --python-exit-code 1 -P "$root/examples/render_gallery.py" -- \
    "$rendered" "${glbs[@]}" > "$work/blender.log" 2>&1; then
  grep -i 'error\|exception' "$work/blender.log" >&2 || tail -20 "$work/blender.log" >&2
  echo "make-gallery: rendering failed, the gallery is unchanged (Blender's glTF importer needs NumPy: apt-get install python3-numpy)" >&2
  exit 1
fi
# Only now replace the old images, so a failed run leaves the gallery as it was.
mkdir -p "$images"
rm -f "$images"/*.png
cp "$rendered"/*.png "$images"/

{
  echo "# Gallery"
  echo
  echo "Vehicles generated from the example rule sets in \`examples/\` by \`mcl-gen\` and rendered by"
  echo "Blender's Workbench renderer. Regenerate everything with \`scripts/make-gallery.sh\`"
  echo "(see docs/examples.md). Attributes that a command does not \`--set\` are drawn at random"
  echo "from their ranges with the given seed."
  echo
  echo "![All vehicles](gallery/collage.png)"
  echo
  echo "| vehicle | command |"
  echo "|---|---|"
  printf '%s\n' "${rows[@]}"
} > "$root/docs/gallery.md"
echo "wrote $root/docs/gallery.md and ${#glbs[@]} images in $images"
