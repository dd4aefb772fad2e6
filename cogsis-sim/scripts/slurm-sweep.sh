#!/usr/bin/env bash
# Runs a cogsis-sim sweep on a Slurm cluster as a job array, one shard per task, then merges
# the shards into the whole sweep's files (the same bytes as an unsharded run: every cell's
# seeds depend on the sweep seed and the cell's index alone).
#
# Build once on the login node (the binary must be on a file system the nodes share), then
# submit from the repository root:
#
#   cargo build --release -p cogsis-sim
#   cogsis-sim/scripts/slurm-sweep.sh 16 results/zone-spread -- \
#       --setup conflict --vary 'needs[1].zone_threshold=10:60:6' \
#       --vary 'lamps[0].spread=10:60:6' -n 200
#
# This submits an array of 16 tasks, task K running
#   cogsis-sim sweep ARGS --shard K/16 -o OUT/shard-K
# and a merge job that starts once every task has succeeded (afterok) and runs
#   cogsis-sim merge OUT/shard-* -o OUT/all
# OUT/all then holds sweep.csv, sweep.json and the plot. A failed task leaves the merge job
# pending for ever (Slurm's afterok): cancel it, resubmit the failed shard by hand
# (sbatch --array=K ... shard ...), and run the merge yourself.
#
# Environment: BIN (default target/release/cogsis-sim). The script calls sbatch itself, so
# other sbatch options go in sbatch's input variables (SBATCH_PARTITION, SBATCH_TIMELIMIT,
# SBATCH_ACCOUNT, ...), which override the #SBATCH lines below. The defaults ask for
# 4 cores and 1 hour per shard; a cell of 200 replicates per arm costs about 3 s of CPU in
# the intended model (more with more CDM steps per tick, and much more in the published
# model when runs reach its 20,000-loop cap).
#
# Modes (the script submits itself with a mode as its first argument):
#   slurm-sweep.sh SHARDS OUT -- ARGS...    submit (on the login node)
#   slurm-sweep.sh shard SHARDS OUT ARGS... one array task (inside Slurm)
#   slurm-sweep.sh merge OUT                the merge (inside Slurm)
#
#SBATCH --job-name=cogsis-sweep
#SBATCH --cpus-per-task=4
#SBATCH --time=01:00:00
#SBATCH --output=slurm-%x-%A_%a.out
set -euo pipefail

BIN=${BIN:-target/release/cogsis-sim}

usage() {
    echo "usage: $0 SHARDS OUT -- SWEEP-ARGS...   (see the comments at the top)" >&2
    exit 2
}

case ${1:-} in
shard)
    # One array task: shard SLURM_ARRAY_TASK_ID of SHARDS.
    shift
    shards=$1 out=$2
    shift 2
    k=${SLURM_ARRAY_TASK_ID:?not inside a Slurm job array}
    # The sweep refuses a folder that holds anything but a result set, and replaces it whole.
    exec "$BIN" sweep "$@" --shard "$k/$shards" --jobs "${SLURM_CPUS_PER_TASK:-1}" \
        -o "$out/shard-$k"
    ;;
merge)
    shift
    out=$1
    # Any order of the shards merges to the same files; merge refuses a missing or doubled
    # shard, and shards of different sweeps.
    exec "$BIN" merge "$out"/shard-* -o "$out/all"
    ;;
*)
    # Submit: SHARDS OUT -- ARGS...
    [ $# -ge 3 ] || usage
    shards=$1 out=$2
    [ "$3" = -- ] || usage
    shift 3
    [[ $shards =~ ^[1-9][0-9]*$ ]] || usage
    [ -x "$BIN" ] || {
        echo "$BIN not found: cargo build --release -p cogsis-sim first (or set BIN)" >&2
        exit 2
    }
    mkdir -p "$out"
    # --parsable prints the job id alone.
    array=$(sbatch --parsable --array="1-$shards" "$0" shard "$shards" "$out" "$@")
    array=${array%%;*}
    merge=$(sbatch --parsable --dependency="afterok:$array" --job-name=cogsis-sweep-merge \
        --cpus-per-task=1 --output='slurm-%x-%j.out' "$0" merge "$out")
    echo "submitted shards as job $array (array 1-$shards) and the merge as job ${merge%%;*}"
    echo "the merged sweep will be in $out/all"
    ;;
esac
