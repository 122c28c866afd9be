#!/usr/bin/env bash
# Runs every product-writing command of relievo on the bundled models and prints one line per output file:
# its SHA-256 and its path relative to the output folder, sorted. report.json is left out (it holds timings).
#
#   products.sh RELIEVO SOURCE_DIR OUT_DIR          prints the hashes
#   products.sh RELIEVO SOURCE_DIR OUT_DIR --check HASHES   fails (exit 1) with a diff when they differ
set -euo pipefail
relievo=$1 src=$2 out=$3
spot=$src/models/spot.ply teapot=$src/models/teapot.ply
rm -rf "$out" && mkdir -p "$out"
run() { "$relievo" "$@" --quiet; }
for style in oil clay bronze stone; do
  run generate "$spot" -o "$out/spot-$style" --style "$style" --yaw 150 --size 256
done
run generate "$spot" -o "$out/spot-clay-solid" --style clay --yaw 150 --size 256 --solid --maps
run generate "$spot" -o "$out/spot-oil-split" --style oil --yaw 150 --size 256 --split-groups --seed 7
run generate "$teapot" -o "$out/teapot-stone" --style stone --size 256
run generate "$src/models/spot.obj" -o "$out/spot-obj-bronze" --style bronze --yaw 150 --size 192 --albedo base
run generate "$src/models/spot-textured/spot_painted.obj" -o "$out/spot-textured-oil" --style oil --yaw 150 --size 256
run canvas "$spot" -o "$out/canvas" --size 256 --yaw 150
run canvas "$src/models/spot-textured/spot_painted.obj" -o "$out/canvas-textured" --size 256 --yaw 150
run strokes "$spot" -o "$out/strokes" --seed 3
run meshes "$spot" -o "$out/meshes" --style clay
run lineart "$teapot" -o "$out/lineart" --size 256 --plotter 0.3
run lineart "$teapot" -o "$out/lineart-relief" --size 256 --relief --solid
hashes=$(cd "$out" && find . -type f ! -name report.json | LC_ALL=C sort | xargs sha256sum)
if [ "${4:-}" = --check ]; then
  diff <(sort -k2 "$5") <(echo "$hashes" | sort -k2) && echo "all $(echo "$hashes" | wc -l) products match"
else
  echo "$hashes"
fi
