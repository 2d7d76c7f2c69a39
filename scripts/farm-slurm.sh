#!/usr/bin/env bash
# Renders a scene on Slurm as TILES tiles × BATCHES sample batches: one job array task per part
# (`snell render --tile T/TILES --sample-range A..B`), then a job that runs `snell merge` once
# every task has succeeded (--dependency=afterok). The merged frame is bit-identical to a single
# `snell render SCENE --spp SPP [render args]` (docs/farm.md; tests/slurm.rs runs this script).
#
#   scripts/farm-slurm.sh [-n TILES] [-m BATCHES] [-s SPP] [-c CPUS] [-w WORKDIR] [-b SNELL]
#                         [-a SBATCH_OPTION]... [-W] SCENE OUT.exr [-- extra snell render arguments]
#
# Defaults: 4 tiles, 2 batches, 64 spp, 1 CPU (and render thread) per task, parts and logs in
# OUT's name with .parts instead of .exr. WORKDIR, SCENE and SNELL must be visible to the nodes at
# the same paths. -a passes an option to both sbatch calls (e.g. -a --partition=render).
# Prints "ARRAY_JOB_ID MERGE_JOB_ID"; with -W waits for the merge and exits with its status.
#
# Task t of 0..TILES·BATCHES−1 renders tile t / BATCHES and batch t % BATCHES into
# WORKDIR/part-TILE-BATCH.exr, its log appended to WORKDIR/logs/part-t.log. A task pre-empted
# or requeued (`scontrol requeue`) gets SIGTERM: snell writes the samples taken so far and exits;
# the task's next run finds that partial part, says so, and renders its whole range again.
set -euo pipefail

# ---- inside a job: this file is also the job script, sbatch runs a copy of it ----
if [ -n "${SNELL_FARM_MODE:-}" ]; then
    eval "extra=($SNELL_FARM_EXTRA)"
    tiles=$SNELL_FARM_TILES batches=$SNELL_FARM_BATCHES spp=$SNELL_FARM_SPP
    workdir=$SNELL_FARM_WORKDIR snell=$SNELL_FARM_SNELL
    part() { echo "$workdir/part-$1-$2.exr"; }
    case $SNELL_FARM_MODE in
        task)
            t=$SLURM_ARRAY_TASK_ID
            T=$((t / batches)) K=$((t % batches))
            A=$((K * spp / batches)) B=$(((K + 1) * spp / batches))
            out=$(part $T $K)
            echo "task $t (run $((${SLURM_RESTART_COUNT:-0} + 1))): tile $T/$tiles, samples $A..$B -> $out"
            if [ -e "$out" ]; then
                # An earlier run of this task left a part. `snell merge` of it alone refuses a
                # partial one (interrupted by a pre-emption's SIGTERM) and names what it lacks.
                # Complete or not, the part is rendered again: parts are deterministic, and a
                # file of that name from another farm would not be detected as stale.
                check=$workdir/.check-$t.exr
                if why=$("$snell" merge "$out" -o "$check" 2>&1); then
                    echo "task $t: $out exists from an earlier run; rendering samples $A..$B again"
                else
                    echo "task $t: partial part from an earlier run: $why"
                    echo "task $t: rendering samples $A..$B again"
                fi
                rm -f "$check"
            fi
            # exec: snell is the job's process, so Slurm's SIGTERM reaches it and its exit
            # status is the task's.
            exec "$snell" render "$SNELL_FARM_SCENE" --spp "$spp" --quiet \
                --threads "${SLURM_CPUS_PER_TASK:-1}" "${extra[@]}" \
                --tile "$T/$tiles" --sample-range "$A..$B" -o "$out"
            ;;
        merge)
            # Every part by name, not a glob: a missing one is an error that names it.
            parts=()
            for ((T = 0; T < tiles; T++)); do
                for ((K = 0; K < batches; K++)); do parts+=("$(part $T $K)"); done
            done
            exec "$snell" merge "${parts[@]}" -o "$SNELL_FARM_OUT"
            ;;
    esac
    echo "farm-slurm.sh: unknown SNELL_FARM_MODE $SNELL_FARM_MODE" >&2
    exit 2
fi

# ---- submitting ----
tiles=4 batches=2 spp=64 cpus=1 workdir="" snell="${SNELL:-snell}" wait=0 opts=()
usage() { sed -n '2,18p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }
while getopts "n:m:s:c:w:b:a:Wh" opt; do
    case $opt in
        n) tiles=$OPTARG ;;
        m) batches=$OPTARG ;;
        s) spp=$OPTARG ;;
        c) cpus=$OPTARG ;;
        w) workdir=$OPTARG ;;
        b) snell=$OPTARG ;;
        a) opts+=("$OPTARG") ;;
        W) wait=1 ;;
        *) usage ;;
    esac
done
shift $((OPTIND - 1))
[ $# -ge 2 ] || usage
scene=$1 out=$2
shift 2
[ "${1:-}" = "--" ] && shift

command -v sbatch >/dev/null || {
    echo "farm-slurm.sh: sbatch not found (Debian: apt-get install slurm-client; a local cluster: scripts/slurm-local.sh up)" >&2
    exit 1
}
for v in "$tiles" "$batches" "$spp" "$cpus"; do
    [[ $v =~ ^[1-9][0-9]*$ ]] || { echo "farm-slurm.sh: counts must be positive integers" >&2; exit 2; }
done
[ "$batches" -le "$spp" ] || { echo "farm-slurm.sh: more batches ($batches) than samples ($spp)" >&2; exit 2; }
[ -n "$workdir" ] || workdir=${out%.exr}.parts
mkdir -p "$workdir/logs"
# The jobs run elsewhere and later: absolute paths.
abs() { if [[ $1 = /* ]]; then echo "$1"; else echo "$PWD/$1"; fi; }
workdir=$(abs "$workdir")
if [[ $snell = */* ]]; then snell=$(abs "$snell"); fi

export SNELL_FARM_TILES=$tiles SNELL_FARM_BATCHES=$batches SNELL_FARM_SPP=$spp
export SNELL_FARM_WORKDIR=$workdir SNELL_FARM_SNELL=$snell
export SNELL_FARM_SCENE=$(abs "$scene") SNELL_FARM_OUT=$(abs "$out")
SNELL_FARM_EXTRA=""
[ $# -eq 0 ] || SNELL_FARM_EXTRA=$(printf '%q ' "$@")
export SNELL_FARM_EXTRA

# --requeue: a pre-empted or requeued task runs again. --open-mode=append: its log keeps what
# the interrupted run said.
# --export=ALL: the jobs read their parameters from the SNELL_FARM_* variables.
array=$(SNELL_FARM_MODE=task sbatch --parsable --export=ALL "${opts[@]}" --job-name=snell-part \
    --array=0-$((tiles * batches - 1)) --cpus-per-task="$cpus" --requeue --open-mode=append \
    --output="$workdir/logs/part-%a.log" "$0")
array=${array%%;*}
merge_opts=(--parsable --export=ALL "${opts[@]}" --job-name=snell-merge --dependency=afterok:"$array"
    --kill-on-invalid-dep=yes --output="$workdir/logs/merge.log")
merge=$(SNELL_FARM_MODE=merge sbatch "${merge_opts[@]}" "$0")
merge=${merge%%;*}
echo "$array $merge"
[ $wait -eq 1 ] || exit 0
# Polled with scontrol rather than `sbatch --wait`, whose polling backs off to half a minute.
while :; do
    state=$(scontrol show job -o "$merge" | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p')
    case $state in
        COMPLETED) exit 0 ;;
        PENDING | RUNNING | CONFIGURING | COMPLETING | REQUEUED | SUSPENDED | "") sleep 1 ;;
        *) echo "farm-slurm.sh: merge job $merge ended $state (logs in $workdir/logs)" >&2; exit 1 ;;
    esac
done
