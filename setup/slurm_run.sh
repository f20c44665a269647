#!/usr/bin/env bash
# One campaign run as one SLURM job, for make (LAUNCH=slurm): submits the command with sbatch, waits for
# the job, and exits 0 only when the run finished (its summary.json exists).
#   setup/slurm_run.sh RUN_DIR JOB_NAME TIME_LIMIT -- COMMAND...     (SLURM_MEM, SLURM_OPTS from make)
# - A job of the same name still pending or running (from a make that was interrupted) is waited for,
#   not submitted again: two jobs never write one run directory.
# - If this script is interrupted (make killed, Ctrl-C), it cancels its job.
# - A job that was cancelled, timed out or lost its node leaves no summary: the next make submits the run
#   again and it continues from its last state. Before its time limit (and on scancel) the run gets SIGTERM and
#   checkpoints at once, so a job at its limit loses no more than a step.
set -uo pipefail
run=$1 name=$2 limit=$3
shift 3; [ "${1:-}" = -- ] && shift
log=$run.log
summary=$run/summary.json
mkdir -p "$run"

wait_for() {  # job id: until it leaves the queue
  while [ -n "$(squeue -h -j "$1" -o %i 2>/dev/null)" ]; do sleep "${SLURM_POLL:-5}"; done
}

pending=$(squeue -h --me -n "$name" -o %i 2>/dev/null | head -n 1)
if [ -n "$pending" ]; then
  echo "slurm: job $pending ($name) is already in the queue: waiting for it" >&2
  wait_for "$pending"
  [ -f "$summary" ] && exit 0
fi
# --signal: SIGTERM to the run SLURM_SIGNAL_LEAD seconds before the time limit, so that it checkpoints and stops
# (exec env: the batch shell becomes the run, which gets the signal itself; env takes the VAR=value words)
job=$(sbatch --parsable --job-name="$name" --output="$log" --open-mode=append --time="$limit" \
  --signal="B:TERM@${SLURM_SIGNAL_LEAD:-120}" --mem="${SLURM_MEM:-2G}" --cpus-per-task=1 --ntasks=1 ${SLURM_OPTS:-} \
  --wrap="exec env $(printf '%q ' "$@")") || exit 1
job=${job%%;*}
trap 'scancel "$job" 2>/dev/null; exit 130' INT TERM HUP
echo "slurm: job $job ($name) submitted" >&2
wait_for "$job"
trap - INT TERM HUP
state=$(scontrol show job "$job" 2>/dev/null | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p')
if [ -f "$summary" ]; then exit 0; fi
echo "slurm: job $job ($name) ended ${state:-(state no longer known)} without $summary" >&2
exit 1
