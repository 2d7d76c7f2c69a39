#!/usr/bin/env bash
# Renders a scene as TILES tiles × BATCHES sample batches with GNU parallel, one `snell render`
# per part, then merges the parts with `snell merge`. The result is bit-identical to a single
# `snell render SCENE --spp SPP [render args]` (docs/farm.md; tests/farm.rs runs this script).
#
#   scripts/farm-parallel.sh [-n TILES] [-m BATCHES] [-s SPP] [-j JOBS] [-w WORKDIR] [-b SNELL]
#                            SCENE OUT.exr [-- extra snell render arguments]
#
# Defaults: 4 tiles, 2 batches, 64 spp, one job per core with one render thread each, parts in
# a temporary directory removed afterwards (kept with -w). GNU parallel: `apt-get install parallel`.
set -euo pipefail

tiles=4 batches=2 spp=64 jobs="" workdir="" snell="${SNELL:-snell}"
usage() { sed -n '2,11p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }
while getopts "n:m:s:j:w:b:h" opt; do
    case $opt in
        n) tiles=$OPTARG ;;
        m) batches=$OPTARG ;;
        s) spp=$OPTARG ;;
        j) jobs=$OPTARG ;;
        w) workdir=$OPTARG ;;
        b) snell=$OPTARG ;;
        *) usage ;;
    esac
done
shift $((OPTIND - 1))
[ $# -ge 2 ] || usage
scene=$1 out=$2
shift 2
[ "${1:-}" = "--" ] && shift
extra=("$@")

command -v parallel >/dev/null || {
    echo "farm-parallel.sh: GNU parallel not found (Debian: apt-get install parallel)" >&2
    exit 1
}
parallel --version 2>/dev/null | grep -q "GNU parallel" || {
    echo "farm-parallel.sh: 'parallel' is not GNU parallel (moreutils has another one)" >&2
    exit 1
}
for v in "$tiles" "$batches" "$spp"; do
    [[ $v =~ ^[1-9][0-9]*$ ]] || { echo "farm-parallel.sh: counts must be positive integers" >&2; exit 2; }
done
[ "$batches" -le "$spp" ] || { echo "farm-parallel.sh: more batches ($batches) than samples ($spp)" >&2; exit 2; }
jobs=${jobs:-$(nproc)}

if [ -z "$workdir" ]; then
    workdir=$(mktemp -d)
    trap 'rm -rf "$workdir"' EXIT
fi
mkdir -p "$workdir"

# Batch k of M renders samples ⌊k·SPP/M⌋..⌊(k+1)·SPP/M⌋ of the same sample stream.
ranges=()
for ((k = 0; k < batches; k++)); do
    ranges+=("$((k * spp / batches))..$(((k + 1) * spp / batches))")
done

# One line per part: tile index and sample range; the part file is named after both.
# --halt now,fail=1: one failed part stops the farm (its error is on stderr).
parallel --halt now,fail=1 -j "$jobs" \
    "$snell" render "$scene" --spp "$spp" --threads 1 --quiet "${extra[@]}" \
    --tile "{1}/$tiles" --sample-range "{2}" -o "$workdir/part-{1}-{2}.exr" \
    ::: $(seq 0 $((tiles - 1))) ::: "${ranges[@]}"

"$snell" merge "$workdir"/part-*.exr -o "$out"
