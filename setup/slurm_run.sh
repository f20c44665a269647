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

# seconds between two looks at the queue: SLURM_POLL, else about one call a second for the whole make (-j N: N runs
# poll at once), at least 5 s
jobs=$(printf '%s' "${MAKEFLAGS:-}" | grep -oE '(^| )-j *[0-9]+|--jobs=[0-9]+' | grep -oE '[0-9]+' | head -n 1)
poll=${SLURM_POLL:-$(( ${jobs:-1} > 5 ? ${jobs:-1} : 5 ))}

in_queue() {  # job id: 0 while pending or running. A failing squeue (the controller busy or restarting) is asked
  local out tries state  # again, then scontrol, before the job is called gone: a job still running is never given up
  for tries in 1 2 3 4 5; do
    if out=$(squeue -h -j "$1" -o %i 2>&1); then [ -n "$out" ]; return; fi
    case $out in *"Invalid job id"*) return 1 ;; esac  # known to the controller as gone (purged after it ended)
    sleep "$poll"
  done
  state=$(scontrol show job "$1" 2>/dev/null | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p')
  case $state in PENDING|RUNNING|CONFIGURING|COMPLETING|SUSPENDED|REQUEUED|RESIZING) return 0 ;; esac
  [ -n "$state" ] && return 1
  echo "slurm: squeue and scontrol cannot tell about job $1 (the controller may be down): still waiting" >&2
  return 0
}

wait_for() {  # job id: until it leaves the queue
  while in_queue "$1"; do sleep "$poll"; done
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
