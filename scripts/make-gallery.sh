#!/usr/bin/env bash
# Regenerates docs/gallery.md and its images: generates vehicles from the example rule sets
# with mcl-gen, then renders them with Blender (headless, Cycles on the CPU, with the materials).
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
  "spaceship|1|#2b4c7e|#d9d9d9|--set hull_style=dart --set wing_angle=20 --set paint_finish=gloss"
  "spaceship|2|#b5452b|#2a2a2a|--set hull_style=hauler --set engine_count=3 --set paint_finish=metallic"
  "spaceship|3|#e9e9e9|#1f6f8b|--set hull_style=explorer --set landed=false --set paint_finish=gloss"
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

# The levels of detail of one vehicle side by side (sibling nodes, which Blender imports all of),
# with the triangles of each level from mcl-gen --json.
lod_glb=$work/lod.glb
"$gen" "$root/examples/hatchback/hatchback.mcl" --randomize --seed 1 --primary '#c8102e' --secondary '#1b1b1b' \
  --lod 3 --lod-form nodes --json -o "$lod_glb" 2>/dev/null > "$work/lod.json"
lod_caption=$(python3 -c '
import json, sys
levels = json.load(open(sys.argv[1]))["levels"]
print(" · ".join("LOD %d: %s triangles" % (l["level"], format(l["triangles"], ",").replace(",", "\u2009")) for l in levels))
' "$work/lod.json")

# The first hatchback new, half worn and fully worn: same seed, so the same rust patches grow.
wear_glbs=()
for wear in 0 0.5 1; do
  "$gen" "$root/examples/hatchback/hatchback.mcl" --randomize --seed 1 --primary '#c8102e' --secondary '#1b1b1b' \
    --set wear=$wear -o "$work/wear-$wear.glb" 2>/dev/null
  wear_glbs+=("$work/wear-$wear.glb")
done

echo "make-gallery: rendering ${#glbs[@]} vehicles, the wear row and the LOD row (Cycles, about a minute each)" >&2
if ! "$blender" -b --factory-startup --python-exit-code 1 -P "$root/examples/render_gallery.py" -- \
    "$rendered" "${glbs[@]}" > "$work/blender.log" 2>&1 ||
   ! "$blender" -b --factory-startup --python-exit-code 1 -P "$root/examples/render_gallery.py" -- \
    --lod-row "$rendered/lod-row.png" "$lod_glb" >> "$work/blender.log" 2>&1 ||
   ! "$blender" -b --factory-startup --python-exit-code 1 -P "$root/examples/render_gallery.py" -- \
    --row "$rendered/wear-row.png" "${wear_glbs[@]}" >> "$work/blender.log" 2>&1; then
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
  echo "Vehicles generated from the example rule sets in \`examples/\` by \`mcl-gen\` and rendered with"
  echo "their materials by Blender's Cycles renderer (headless, on the CPU; \`examples/render_gallery.py\`):"
  echo "the paint with its clearcoat, see-through glass, mirroring chrome rims and trim, matt rubber"
  echo "and glowing lamps, on a grey floor under a soft key light and a weaker fill. Regenerate"
  echo "everything with \`scripts/make-gallery.sh\` (see docs/examples.md; a minute or two a vehicle on"
  echo "two cores). Attributes that a command does not \`--set\` are drawn at random from their"
  echo "ranges with the given seed."
  echo
  echo "![All vehicles](gallery/collage.png)"
  echo
  echo "| vehicle | command |"
  echo "|---|---|"
  printf '%s\n' "${rows[@]}"
  echo
  echo "## Wear"
  echo
  echo "The first hatchback at \`--set wear=0\`, \`0.5\` and \`1\` from left to right (docs/generator.md,"
  echo "\"Wear\"): the paint fades and loses its clearcoat's gloss, dirt darkens the low surfaces"
  echo "towards the ground, and rust spreads along the sharp edges in patches that the seed fixes;"
  echo "glass, lamps and rubber stay clean."
  echo
  echo "![wear 0, 0.5 and 1](gallery/wear-row.png)"
  echo
  echo "\`mcl-gen examples/hatchback/hatchback.mcl --randomize --seed 1 --primary '#c8102e' --secondary '#1b1b1b' --set wear=W\` for W = 0, 0.5, 1"
  echo
  echo "## Levels of detail"
  echo
  echo "The first hatchback with \`--lod 3\` (docs/generator.md, \"Levels of detail\"): LOD 0, 1 and 2 from"
  echo "left to right, written as sibling nodes (\`--lod-form nodes\`) so that Blender imports every level."
  echo "Every part keeps its open boundary, its colour borders and its materials, so the levels differ in the curves"
  echo "(tyres, rims, the bonnet scoop) and not in their outline."
  echo
  echo "![LOD 0, 1 and 2](gallery/lod-row.png)"
  echo
  echo "$lod_caption. \`mcl-gen examples/hatchback/hatchback.mcl --randomize --seed 1 --primary '#c8102e' --secondary '#1b1b1b' --lod 3 --lod-form nodes\`"
} > "$root/docs/gallery.md"
echo "wrote $root/docs/gallery.md and ${#glbs[@]} images in $images"
