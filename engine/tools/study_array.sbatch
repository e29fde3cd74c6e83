#!/usr/bin/env bash
# A study as a Slurm job array: array task I of N runs every N-th variant (blaberus study run
# --shard I/N) into its own folder; join the folders afterwards with `blaberus study merge`.
#   jid=$(sbatch --parsable --array=0-3 engine/tools/study_array.sbatch STUDY.yaml output/mystudy)
#   sbatch --dependency=afterany:$jid --wrap "blaberus study merge --out output/mystudy output/mystudy-shard-*"
# Arguments: the study file, the folder prefix (each task writes PREFIX-shard-I), and optionally
# the blaberus executable (default: blaberus on PATH). Each task runs its variants one per CPU
# it was given (--cpus-per-task). A task whose variants did not all complete exits 1.
#SBATCH --job-name=blaberus-study
#SBATCH --cpus-per-task=1
#SBATCH --output=slurm-%x-%A_%a.out
set -euo pipefail
study="$1"
prefix="$2"
exe="${3:-blaberus}"
: "${SLURM_ARRAY_TASK_ID:?submit with sbatch --array=0-(N-1)}"
exec "$exe" study run "$study" --shard "$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT" \
  --jobs "${SLURM_CPUS_PER_TASK:-1}" --out "$prefix-shard-$SLURM_ARRAY_TASK_ID" --progress-every 30
