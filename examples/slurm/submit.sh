#!/usr/bin/env bash
# Renders SCENE in N parts as a Slurm array job and merges them in a job
# that starts when all parts have succeeded.
#
#   examples/slurm/submit.sh SCENE N [OUT [IMAGE]]
#
# Prints the two job ids ("render <array job id>" and "merge <job id>").
# More render options go in RENDER_ARGS (e.g. RENDER_ARGS="--spp 4096"),
# the program in FABRICGEN, extra sbatch options in SBATCH_ARGS
# (e.g. SBATCH_ARGS="--partition=gpu --time=02:00:00 --cpus-per-task=32").
set -euo pipefail

if (( $# < 2 )); then
    echo "usage: $0 SCENE N [OUT [IMAGE]]" >&2
    exit 2
fi
here=$(cd "$(dirname "$0")" && pwd)
export SCENE=$1
n=$2
export OUT=${3:-parts}
export IMAGE=${4:-image.exr}
[[ -f "$SCENE" ]] || { echo "no scene $SCENE" >&2; exit 1; }
[[ "$n" =~ ^[1-9][0-9]*$ ]] || { echo "N must be a whole number ≥ 1, got $n" >&2; exit 2; }

# shellcheck disable=SC2086  # SBATCH_ARGS holds several options
render=$(sbatch --parsable --array="1-$n" --export=ALL ${SBATCH_ARGS:-} "$here/render.sbatch")
render=${render%%;*}
# shellcheck disable=SC2086
merge=$(sbatch --parsable --dependency="afterok:$render" --kill-on-invalid-dep=yes \
    --export=ALL ${SBATCH_ARGS:-} "$here/merge.sbatch")
merge=${merge%%;*}
echo "render $render"
echo "merge $merge"
