#!/usr/bin/env bash
# A rad study as a Slurm job array: task K of N runs shard K/N of the study into one shared
# folder; the last task to finish writes study.json and report.md (a shard writes them once every
# trial of the study is there). Submit from the repository on the cluster's shared filesystem:
#   sbatch --array=1-8 scripts/slurm/study_array.sh scenarios/studies/rq3.yaml results/studies/rq3
# Rerunning a task (or the whole array) skips the trials already finished.
#SBATCH --job-name=rad-study
#SBATCH --cpus-per-task=2
#SBATCH --time=02:00:00
#SBATCH --output=rad-study-%A_%a.log
set -euo pipefail
if [ $# -ne 2 ] || [ -z "${SLURM_ARRAY_TASK_ID:-}" ]; then
  echo "usage: sbatch --array=1-N $0 STUDY.yaml OUT_DIR" >&2
  exit 2
fi
study=$1
out=$2
count=${SLURM_ARRAY_TASK_COUNT:-$(( ${SLURM_ARRAY_TASK_MAX:-1} - ${SLURM_ARRAY_TASK_MIN:-1} + 1 ))}
task=$(( SLURM_ARRAY_TASK_ID - ${SLURM_ARRAY_TASK_MIN:-1} + 1 ))
rad=${RAD:-build/bin/rad}
exec "$rad" study "$study" --out "$out" --shard "$task/$count" --jobs "${SLURM_CPUS_PER_TASK:-1}" --quiet
