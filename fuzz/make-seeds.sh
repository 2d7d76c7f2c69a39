#!/usr/bin/env bash
# Builds the seed corpora fuzz/corpus/{gltf,obj} from models/ and ../shared/scenes (when
# present): each seed is a scene file, the marker of fuzz/src/lib.rs, and its first external
# resource (the .bin of a .gltf, the .mtl of an .obj). Files above 64 KiB are left out: they
# slow every execution and add no new structure.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"
MARKER=$'\x00SNELL-FUZZ-RESOURCE\x00'
mkdir -p corpus/gltf corpus/obj
n=0
seed() { # seed KIND MAIN [RESOURCE]
    local out="corpus/$1/seed-$(basename "$2")-$n"
    n=$((n + 1))
    if [ -n "${3:-}" ] && [ -f "$3" ]; then
        { cat "$2"; printf '%s' "$MARKER"; cat "$3"; } >"$out"
    else
        cat "$2" >"$out"
    fi
}
small() { [ "$(stat -c %s "$1")" -le 65536 ]; }
for f in ../models/*.gltf ../models/*.glb ../../shared/scenes/*/*.gltf ../../shared/scenes/*/*/*.gltf \
    ../../shared/scenes/*/*.glb ../../shared/scenes/*/*/*.glb; do
    [ -f "$f" ] && small "$f" || continue
    bin=$(grep -o '"uri" *: *"[^"]*\.bin"' "$f" 2>/dev/null | head -1 | sed 's/.*"\([^"]*\)"$/\1/' || true)
    if [ -n "$bin" ] && [ -f "$(dirname "$f")/$bin" ] && small "$(dirname "$f")/$bin"; then
        seed gltf "$f" "$(dirname "$f")/$bin"
    else
        seed gltf "$f"
    fi
done
for f in ../models/*.obj ../../shared/scenes/*/*.obj ../../shared/scenes/*/*/*.obj ../../shared/scenes/*/*/*/*.obj; do
    [ -f "$f" ] && small "$f" || continue
    mtl=$(grep -m1 '^mtllib' "$f" | sed 's/^mtllib[[:space:]]*//; s/[[:space:]]*$//' || true)
    seed obj "$f" "${mtl:+$(dirname "$f")/$mtl}"
done
ls corpus/gltf | wc -l | sed 's/$/ glTF seeds/'
ls corpus/obj | wc -l | sed 's/$/ OBJ seeds/'
