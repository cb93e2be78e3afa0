#!/usr/bin/env bash
# Fuzzes the world loader and --set parser (tests/fuzz) with libFuzzer, ASan and UBSan for a fixed
# time (default 60 s; FUZZ_SECONDS to change), from a seed corpus of every shipped world and the
# malformed cases in tests/fuzz/corpus; then the readers of what swarmbox reads back (compare's run
# folders, merge's shards, --resume's journals) for FUZZ_READBACK_SECONDS (default 45), from real
# folders and malformed ones in tests/fuzz/readback_corpus. A crash, a leak, a sanitizer report, an
# exception other than the readers' own refusals, or an input taking over 2 s fails.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
CXX=clang++-14 cmake -S tests/fuzz -B build-fuzz -DCMAKE_BUILD_TYPE=None > build-fuzz.log 2>&1 ||
  { cat build-fuzz.log; exit 1; }
cmake --build build-fuzz -j "$(nproc)" >> build-fuzz.log 2>&1 || { tail -n 60 build-fuzz.log; exit 1; }
found=$(mktemp -d)  # new inputs libFuzzer finds; the committed seeds are read, never written
found_readback=$(mktemp -d)
trap 'rm -rf "$found" "$found_readback"' EXIT
build-fuzz/fuzz_world "$found" worlds tests/fuzz/corpus -max_total_time="${FUZZ_SECONDS:-60}" -timeout=2 \
  -rss_limit_mb=2048 -max_len=8192 -print_final_stats=1 2> build-fuzz/fuzz.log ||
  { tail -n 80 build-fuzz/fuzz.log; exit 1; }
grep -E "^(Done|stat::number_of_executed_units)" build-fuzz/fuzz.log || true
build-fuzz/fuzz_readback "$found_readback" tests/fuzz/readback_corpus -max_total_time="${FUZZ_READBACK_SECONDS:-45}" \
  -timeout=2 -rss_limit_mb=2048 -max_len=16384 -print_final_stats=1 2> build-fuzz/fuzz_readback.log ||
  { tail -n 80 build-fuzz/fuzz_readback.log; exit 1; }
grep -E "^(Done|stat::number_of_executed_units)" build-fuzz/fuzz_readback.log || true
echo "fuzz: no finding"
