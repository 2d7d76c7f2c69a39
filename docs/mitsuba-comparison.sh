#!/usr/bin/env bash
# Regenerates docs/mitsuba/: snell and Mitsuba 3 renders of the built-in rooms side by side,
# with `snell compare` numbers. Usage: bash docs/mitsuba-comparison.sh [SIZE] [SPP]
# Needs the .venv made by scripts/test.sh (Mitsuba 3 scalar_rgb).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
SIZE=${1:-256}
SPP=${2:-256}
PY=${SNELL_MITSUBA_PYTHON:-.venv/bin/python}
OUT=docs/mitsuba
TMP=$(mktemp -d)
if [ -z "${SNELL:-}" ]; then cargo build --release --quiet; SNELL=target/release/snell; fi
mkdir -p "$OUT"
png() { "$PY" -c 'import sys, mitsuba as mi; mi.set_variant("scalar_rgb"); mi.Bitmap(sys.argv[1]).convert(mi.Bitmap.PixelFormat.RGB, mi.Struct.Type.UInt8, True).write(sys.argv[2])' "$1" "$2"; }
for case in "room path" "room whitted" "room-emissive path"; do
    set -- $case
    scene=$1; integ=$2; name="$scene-$integ"
    flags=(--width "$SIZE" --spp "$SPP" --integrator "$integ")
    # Mitsuba runs snell's Whitted as a Python integrator (scripts/snell_whitted.py): per-ray
    # Python in scalar_rgb, so that case is rendered smaller.
    [ "$integ" = whitted ] && flags=(--width $((SIZE / 2)) --spp 16 --integrator whitted)
    "$SNELL" render "models/$scene.gltf" "${flags[@]}" -o "$TMP/$name-snell.exr" --png "$OUT/$name-snell.png" --quiet
    "$SNELL" render "models/$scene.gltf" "${flags[@]}" --seed 1 -o "$TMP/$name-snell-seed1.exr" --quiet
    "$SNELL" export-mitsuba "models/$scene.gltf" "${flags[@]}" -o "$TMP/$name-xml" 2>/dev/null
    "$PY" scripts/mitsuba_render.py "$TMP/$name-xml/scene.xml" "$TMP/$name-mitsuba.exr" > "$TMP/$name-mitsuba.json"
    png "$TMP/$name-mitsuba.exr" "$OUT/$name-mitsuba.png"
    "$SNELL" compare "$TMP/$name-snell.exr" "$TMP/$name-mitsuba.exr" --json --heatmap "$OUT/$name-heatmap.png" > "$OUT/$name-vs-mitsuba.json"
    "$SNELL" compare "$TMP/$name-snell.exr" "$TMP/$name-snell-seed1.exr" --json > "$OUT/$name-noise.json"
    echo "$name: vs mitsuba $(cat "$OUT/$name-vs-mitsuba.json")"
    echo "$name: seed noise $(cat "$OUT/$name-noise.json")"
done
rm -rf "$TMP"
