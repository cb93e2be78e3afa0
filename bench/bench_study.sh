#!/usr/bin/env bash
# A 48-run study (worlds/study_flocking_fragmentation.yaml with --seeds 1:3: 4 rho × 4 gamma × 3
# seeds) serially and under `mpirun -n 2`, side by side, best of REPEATS each (interleaved, since
# this machine's speed drifts): with every run's folder (figures included), and --summary-only.
# Also checks that the two write the same files. Usage: bench/bench_study.sh [SWARMBOX] [REPEATS]
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-build/swarmbox}
repeats=${2:-3}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
study=(sweep worlds/study_flocking_fragmentation.yaml --seeds 1:3 --quiet)

seconds() {  # the wall time of a command, in seconds
  local start end
  start=$(date +%s.%N)
  "$@" > /dev/null 2>&1
  end=$(date +%s.%N)
  echo "$end - $start" | bc -l
}

best() { printf '%s\n' "$@" | sort -g | head -n 1; }

for mode in "folders" "summary-only"; do
  extra=()
  [ "$mode" = "summary-only" ] && extra=(--summary-only)
  serial=() mpi=()
  for _ in $(seq "$repeats"); do
    rm -rf "$work/serial" "$work/mpi"
    serial+=("$(seconds "$bin" "${study[@]}" "${extra[@]}" --out "$work/serial")")
    mpi+=("$(seconds mpirun --oversubscribe -n 2 "$bin" "${study[@]}" "${extra[@]}" --out "$work/mpi")")
  done
  diff -r -x sweep_timing.csv "$work/serial" "$work/mpi" > /dev/null || { echo "serial and mpirun outputs differ" >&2; exit 1; }
  s=$(best "${serial[@]}") m=$(best "${mpi[@]}")
  printf '48 runs, %-12s serial %6.2f s   mpirun -n 2 %6.2f s   speed-up %.2f×   (outputs identical)\n' \
    "$mode:" "$s" "$m" "$(echo "$s / $m" | bc -l)"
done
