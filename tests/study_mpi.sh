#!/usr/bin/env bash
# mpirun: a 2 × 3 grid × 4 seeds study under -n 2 and -n 3 writes byte for byte the serial study's
# files (sweep_timing.csv aside: it records wall times), every run folder included, with runs on
# every rank; a study interrupted under mpirun (SIGINT) resumes under mpirun to the same files.
# Usage: study_mpi.sh SWARMBOX SOURCE_DIR MPIRUN
set -euo pipefail
bin=$1 src=$2 mpirun=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# CI runs as root; a 2-core machine runs 3 ranks
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
# containers often forbid the cross-memory attach OpenMPI's shared-memory transport tries first
export OMPI_MCA_btl_vader_single_copy_mechanism=none
mpi=("$mpirun" --oversubscribe --allow-run-as-root)

study() {  # seeds, then more arguments
  local seeds=$1
  shift
  echo sweep "$src/worlds/consensus_convergence_vs_n.yaml" --quiet --set time.duration=1.5 \
    --vary 'robots[0].count=5,10' --vary controller.gain=0.5,1,2 --seeds "$seeds" "$@"
}

long_study() {  # 72 runs of 100 and 200 robots: about 4 s on two ranks, the signal lands seconds before its end
  echo sweep "$src/worlds/consensus_convergence_vs_n.yaml" --quiet --set time.duration=20 \
    --vary 'robots[0].count=100,200' --vary controller.gain=0.5,1,2 --seeds 1:12 --summary-only "$@"
}

# shellcheck disable=SC2046
"$bin" $(study 1:4 --out "$work/serial") > /dev/null
for n in 2 3; do
  # shellcheck disable=SC2046
  "${mpi[@]}" -n $n "$bin" $(study 1:4 --out "$work/mpi$n") > /dev/null
  diff -r -x sweep_timing.csv "$work/serial" "$work/mpi$n"
  ranks=$(tail -n +2 "$work/mpi$n/sweep_timing.csv" | cut -d, -f2 | sort -u | wc -l)
  if [ "$ranks" -ne "$n" ]; then
    echo "under -n $n only $ranks ranks ran runs" >&2
    exit 1
  fi
  echo "mpirun -n $n: the serial study's files, runs on all $n ranks"
done

# interrupted under mpirun (SIGINT as Ctrl-C sends it, SIGTERM as a batch system does), resumed
# under mpirun
# shellcheck disable=SC2046
"$bin" $(long_study --out "$work/long_serial") > /dev/null
for signal in INT TERM; do
  rm -rf "$work/long" "$work/long.partial"
  # shellcheck disable=SC2046
  "${mpi[@]}" -n 2 "$bin" $(long_study --out "$work/long") > /dev/null 2>&1 &
  launcher=$!
  # the signal comes once five runs are journaled: mid-study on a slow machine or a fast one
  for _ in $(seq 600); do
    if [ -f "$work/long.partial/sweep.csv" ] && [ "$(wc -l < "$work/long.partial/sweep.csv")" -ge 6 ]; then break; fi
    sleep 0.05
  done
  kill -$signal $launcher
  status=0
  wait $launcher || status=$?
  # each rank exits 128 + the signal; OpenMPI 4's mpirun reports 1 for a job it was told to end
  if [ "$status" -eq 0 ] || [ ! -d "$work/long.partial" ] || [ -d "$work/long" ]; then
    echo "SIG$signal: the interrupted study left no long.partial, or said it succeeded (exit $status)" >&2
    exit 1
  fi
  done_rows=$(($(wc -l < "$work/long.partial/sweep.csv") - 1))
  echo "SIG$signal: interrupted (exit $status) after $done_rows of 72 runs"
  # shellcheck disable=SC2046
  "${mpi[@]}" -n 2 "$bin" $(long_study --resume --out "$work/long" | sed 's/ --quiet//') > /dev/null 2> "$work/resume.err"
  grep -q "resuming: " "$work/resume.err"
  diff -r -x sweep_timing.csv "$work/long_serial" "$work/long"
done
echo "resumed under mpirun: the serial study's files"
