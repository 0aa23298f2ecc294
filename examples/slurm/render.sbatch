#!/usr/bin/env bash
# One part of a split render per Slurm array task; submit.sh submits it
# together with the dependent merge (merge.sbatch).
#
#   sbatch --array=1-4 --export=ALL,SCENE=scene.xml,OUT=parts render.sbatch
#
# Every task runs the same command: `--pass auto` reads its share from
# SLURM_ARRAY_TASK_ID/MIN/STEP/COUNT, so task k of N renders the k-th of N
# shares of every pixel's samples. (For huge images split the pixels
# instead: RENDER_SPLIT=--tile.) The part goes to $OUT/part-<task id>.exr.
#
# Time limits and preemption: Slurm sends SIGTERM first; fabricgen lets the
# samples in flight finish, writes the part with the samples done so far
# and exits 143. A checkpoint is also written every CHECKPOINT_MINUTES, so
# even a SIGKILL loses at most that much. When the task runs again
# (--requeue, or resubmitted by hand), it finds its part and continues it
# with --resume; the merged image is the same, bit for bit.
#
# Environment: SCENE (required), OUT (default parts), FABRICGEN (the
# program, default fabricgen on PATH), RENDER_SPLIT (--pass or --tile,
# default --pass), CHECKPOINT_MINUTES (default 10), RENDER_ARGS (more
# render options, e.g. "--spp 1024 -D res=2048"; the same for all tasks).
#SBATCH --job-name=fabricgen-render
#SBATCH --requeue
#SBATCH --open-mode=append
#SBATCH --output=fabricgen-render-%A_%a.log
set -euo pipefail

: "${SCENE:?set SCENE to the scene file}"
: "${SLURM_ARRAY_TASK_ID:?submit this script as an array job (sbatch --array=1-N)}"
FABRICGEN=${FABRICGEN:-fabricgen}
OUT=${OUT:-parts}
mkdir -p "$OUT"
part="$OUT/part-$SLURM_ARRAY_TASK_ID.exr"

resume=()
if [[ -f "$part" ]]; then
    resume=(--resume "$part")
fi
# shellcheck disable=SC2086  # RENDER_ARGS holds several options
exec "$FABRICGEN" render "$SCENE" "${RENDER_SPLIT:---pass}" auto -q \
    --checkpoint-every "${CHECKPOINT_MINUTES:-10}" "${resume[@]}" \
    -o "$part" ${RENDER_ARGS:-}
