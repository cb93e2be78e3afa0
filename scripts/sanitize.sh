#!/usr/bin/env bash
# The test suite under AddressSanitizer, UndefinedBehaviorSanitizer (float-cast-overflow included)
# and LeakSanitizer, built in build-sanitize/ (-O1, no debug info: it is the checks that matter).
# Mesa's own allocations for the process's lifetime are suppressed (tests/sanitizer/lsan.supp);
# every other report fails. The Python suite and the installed-example build are left to the
# plain build (they load or install that build's libraries).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
flags="-O1 -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all -fno-omit-frame-pointer"
cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DSWARMBOX_PYTHON=OFF -DSWARMBOX_WERROR=ON > build-sanitize.log 2>&1 || { cat build-sanitize.log; exit 1; }
cmake --build build-sanitize -j "$(nproc)" --target swarmbox_tests swarmbox_app >> build-sanitize.log 2>&1 ||
  { tail -n 60 build-sanitize.log; exit 1; }
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=0
export LSAN_OPTIONS="suppressions=$PWD/tests/sanitizer/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
cd build-sanitize && ctest --output-on-failure -j "$(nproc)" -E "example project|pytest|mpirun"
echo "sanitize: the suite is clean under ASan, UBSan and LSan"
