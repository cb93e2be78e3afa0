#!/usr/bin/env bash
# Two 48-run studies serially, under `mpirun -n 2` and with `-j 2` (two threads of one process),
# side by side, best of REPEATS each
# (interleaved, since this machine's speed drifts), checking that both write the same files:
#  - a flock of 1,000: worlds/flocking_swarm_1000.yaml (euler, 20 s) over 4 gamma × 12 seeds,
#    --summary-only: runs of about half a second, all compute;
#  - worlds/study_flocking_fragmentation.yaml with --seeds 1:3 (4 rho × 4 gamma × 3 seeds of 20
#    robots), each run's folder written (figures, trajectory.csv), and --summary-only (runs of 20 ms:
#    MPI's start-up is most of it).
# Usage: bench/bench_study.sh [SWARMBOX] [REPEATS]
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-build/swarmbox}
repeats=${2:-3}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
# containers often forbid the cross-memory attach OpenMPI's shared-memory transport tries first
export OMPI_MCA_btl_vader_single_copy_mechanism=none
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
flock=(sweep worlds/flocking_swarm_1000.yaml --quiet --set physics=euler --vary controller.gamma=0.5,1,2,4
  --seeds 1:12 --summary-only)
fragmentation=(sweep worlds/study_flocking_fragmentation.yaml --seeds 1:3 --quiet)

seconds() {  # the wall time of a command, in seconds
  local start end
  start=$(date +%s.%N)
  "$@" > /dev/null 2>&1
  end=$(date +%s.%N)
  echo "$end - $start" | bc -l
}

best() { printf '%s\n' "$@" | sort -g | head -n 1; }

compare() {  # a name, then the study's arguments
  local name=$1
  shift
  local serial=() mpi=() jobs=()
  for _ in $(seq "$repeats"); do
    rm -rf "$work/serial" "$work/mpi" "$work/jobs"
    serial+=("$(seconds "$bin" "$@" --out "$work/serial")")
    mpi+=("$(seconds mpirun -n 2 "$bin" "$@" --out "$work/mpi")")
    jobs+=("$(seconds "$bin" "$@" -j 2 --out "$work/jobs")")
  done
  diff -r -x sweep_timing.csv "$work/serial" "$work/mpi" > /dev/null || { echo "serial and mpirun outputs differ" >&2; exit 1; }
  diff -r -x sweep_timing.csv "$work/serial" "$work/jobs" > /dev/null || { echo "serial and -j 2 outputs differ" >&2; exit 1; }
  local s m j
  s=$(best "${serial[@]}")
  m=$(best "${mpi[@]}")
  j=$(best "${jobs[@]}")
  printf '48 runs, %-34s serial %6.2f s   mpirun -n 2 %6.2f s (%.2f×)   -j 2 %6.2f s (%.2f×)   (outputs identical)\n' \
    "$name:" "$s" "$m" "$(echo "$s / $m" | bc -l)" "$j" "$(echo "$s / $j" | bc -l)"
}

compare "1,000-robot flock, summary-only" "${flock[@]}"
compare "fragmentation, run folders" "${fragmentation[@]}"
compare "fragmentation, summary-only" "${fragmentation[@]}" --summary-only
