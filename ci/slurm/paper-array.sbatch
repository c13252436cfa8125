#!/usr/bin/env bash
# Purpose: fan configs/paper.yaml out over a Slurm job array, one shard per array task,
# then merge. Submit from the repository root after `ci/setup && ci/build`:
#
#   jid=$(sbatch --parsable ci/slurm/paper-array.sbatch)
#   sbatch --dependency=afterok:$jid --wrap \
#     'build/surecover merge out/shards/shard-* --out out/paper'
#
# Each task plans the jobs i with i mod SHARDS = K - 1 into out/shards/shard-K; rerunning a
# failed task with the same command resumes where it stopped. CONFIG and RESULTS override
# the config and the shards folder (tests run it on configs/smoke.yaml).
#SBATCH --job-name=surecover-paper
#SBATCH --array=1-4
#SBATCH --cpus-per-task=2
#SBATCH --mem=4G
#SBATCH --time=00:30:00
#SBATCH --output=out/slurm-%A_%a.log
set -euo pipefail
shards=${SLURM_ARRAY_TASK_COUNT:-4}
k=${SLURM_ARRAY_TASK_ID:?run this under sbatch --array}
config=${CONFIG:-configs/paper.yaml}
results=${RESULTS:-out/shards}
build/surecover batch "$config" --shard "$k/$shards" --jobs "${SLURM_CPUS_PER_TASK:-2}" \
  --out "$results/shard-$k" --resume
