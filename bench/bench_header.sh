#!/bin/bash
# What a consumer's file pays for swarmbox's headers: docs/api.md's snippet compiled (-O2) against
# the core umbrella <swarmbox/swarmbox.hpp> and against <swarmbox/all.hpp> (every public header:
# what swarmbox.hpp held before issue 24), interleaved, best of R. Compiler user+sys time.
#   bench/bench_header.sh [BUILD_DIR] [ROUNDS]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build} rounds=${2:-5}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# the snippet as docs/api.md shows it (its first ```cpp block)
sed -n '/^```cpp/,/^```$/p' "$root/docs/api.md" | sed -n '2,/^```$/p' | sed '$d' > "$work/core.cpp"
sed 's|#include <swarmbox/swarmbox.hpp>|#include <swarmbox/all.hpp>|' "$work/core.cpp" > "$work/all.cpp"
flags=(-std=c++20 -O2 -I"$root/include" -I"$build/include" -I/usr/include/eigen3 -c)
best() { sort -n | head -1; }
for variant in core all; do : > "$work/$variant.times"; done
for _ in $(seq "$rounds"); do
  for variant in core all; do
    /usr/bin/time -f "%U %S" -o "$work/t" c++ "${flags[@]}" "$work/$variant.cpp" -o "$work/$variant.o"
    awk '{print $1 + $2}' "$work/t" >> "$work/$variant.times"
  done
done
lines() { c++ -std=c++20 -E -I"$root/include" -I"$build/include" -I/usr/include/eigen3 "$work/$1.cpp" | wc -l; }
printf '%-28s %10s %18s\n' "docs/api.md's snippet with" "seconds" "preprocessed lines"
printf '%-28s %10.2f %18d\n' "<swarmbox/swarmbox.hpp>" "$(best < "$work/core.times")" "$(lines core)"
printf '%-28s %10.2f %18d\n' "<swarmbox/all.hpp>" "$(best < "$work/all.times")" "$(lines all)"
