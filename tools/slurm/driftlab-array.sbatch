#!/bin/bash
# One task of a Slurm job array over a driftlab batch manifest: task K of an array 0-(N-1) runs
# the flights i with i mod N == K into the shared folder DIR (`driftlab batch --shard K/N`).
# Every task resumes: the flights whose folder in DIR is complete are skipped, so a resubmitted
# (or requeued) task redoes only what its first run did not finish.
#
#   sbatch --array=0-9 tools/slurm/driftlab-array.sbatch MANIFEST.yaml DIR 10 [batch options]
#   sbatch --array=3,7 tools/slurm/driftlab-array.sbatch MANIFEST.yaml DIR 10   # resubmit 3 and 7
#   driftlab merge DIR --manifest MANIFEST.yaml                                # when all are done
#
# N is given explicitly (not taken from the array): a resubmission of some tasks is a smaller
# array, but the shards must stay those of the first submission. --cpus-per-task=C runs C flights
# of the task in parallel (--jobs C). DIR must be on a file system every node sees; the temporary
# folders are named <flight>.tmp-<host>-<pid>, so tasks on different hosts never share one.
# The driftlab binary is $DRIFTLAB if set, else `driftlab` on PATH.
#SBATCH --job-name=driftlab-batch
#SBATCH --cpus-per-task=1
#SBATCH --output=driftlab-batch-%A_%a.out
set -euo pipefail
if [[ $# -lt 3 ]]; then
  echo "usage: sbatch --array=0-(N-1) $0 MANIFEST.yaml DIR N [driftlab batch options]" >&2
  exit 2
fi
manifest=$1 out=$2 shards=$3
shift 3
: "${SLURM_ARRAY_TASK_ID:?submit with sbatch --array=0-(N-1)}"
echo "driftlab-array: task ${SLURM_ARRAY_TASK_ID}/${shards} of job ${SLURM_ARRAY_JOB_ID:-?} on $(hostname)" >&2
exec "${DRIFTLAB:-driftlab}" batch "$manifest" --out "$out" \
  --shard "${SLURM_ARRAY_TASK_ID}/${shards}" --resume --jobs "${SLURM_CPUS_PER_TASK:-1}" "$@"
