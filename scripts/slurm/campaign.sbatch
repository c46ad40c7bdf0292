#!/usr/bin/env bash
# Slurm job array for a moto Monte-Carlo campaign (docs/campaigns.md, "Cluster and one machine").
# Each array task runs one shard into a shared output directory; one merge job, submitted by the
# first lines below with a dependency on the whole array, writes the report when every shard is done.
#
# Submit from the repository root (the directory holding campaigns/, scenarios/, data/):
#   CAMPAIGN=campaigns/paper_robustness.toml OUT=$SCRATCH/robustness SHARDS=50 \
#     sbatch --array=0-49 scripts/slurm/campaign.sbatch
# A shard that was pre-empted or timed out is simply resubmitted: finished draws are skipped.
#SBATCH --job-name=moto-campaign
#SBATCH --cpus-per-task=2
#SBATCH --time=01:00:00
#SBATCH --output=moto-campaign-%A_%a.log
set -euo pipefail

: "${CAMPAIGN:?set CAMPAIGN to the campaign file}"
: "${OUT:?set OUT to the shared output directory}"
: "${SHARDS:?set SHARDS to the array size (--array=0-(SHARDS-1))}"
MOTO=${MOTO:-build/bin/moto}

if [ "${SLURM_ARRAY_TASK_ID}" = "${SLURM_ARRAY_TASK_MIN:-0}" ]; then
  # The merge job: runs once after every task of this array ended successfully.
  sbatch --dependency=afterok:"${SLURM_ARRAY_JOB_ID}" --job-name=moto-campaign-report \
    --output=moto-campaign-report-%j.log --wrap "${MOTO} campaign report ${OUT}"
fi

"${MOTO}" campaign run "${CAMPAIGN}" --out "${OUT}" \
  --shard "${SLURM_ARRAY_TASK_ID}/${SHARDS}" --threads "${SLURM_CPUS_PER_TASK:-1}"
