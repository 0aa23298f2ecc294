#!/usr/bin/env bash
# Merges the parts of render.sbatch into one image once every array task
# has succeeded (submit.sh gives it --dependency=afterok:<array job>).
# merge checks that the parts belong to one render (scene identity,
# sampler, sample count, seed) and hold every sample of every pixel once.
#
# Environment: OUT (the parts' folder, default parts), IMAGE (default
# image.exr), FABRICGEN (default fabricgen on PATH).
#SBATCH --job-name=fabricgen-merge
#SBATCH --output=fabricgen-merge-%j.log
set -euo pipefail

FABRICGEN=${FABRICGEN:-fabricgen}
OUT=${OUT:-parts}
shopt -s nullglob
parts=("$OUT"/part-*.exr)
if (( ${#parts[@]} == 0 )); then
    echo "no parts in $OUT" >&2
    exit 1
fi
exec "$FABRICGEN" merge "${parts[@]}" -o "${IMAGE:-image.exr}"
