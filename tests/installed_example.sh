#!/usr/bin/env bash
# Installs this build into a scratch prefix, then builds examples/cpp against the installed
# package (not the source tree) and runs its test; checks the installed program and Python module.
#   tests/installed_example.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1 source=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
cmake -S "$source/examples/cpp" -B "$work/example" -DCMAKE_PREFIX_PATH="$work/prefix" > "$work/configure.log" ||
  { cat "$work/configure.log"; exit 1; }
cmake --build "$work/example" -j "$(nproc)" > "$work/build.log" 2>&1 || { tail -n 40 "$work/build.log"; exit 1; }
# the example's binaries load the installed library, not the build tree's
ldd "$work/example/rendezvous_test" | grep -q "$work/prefix/lib/libswarmbox.so"
ctest --test-dir "$work/example" --output-on-failure
"$work/example/run_rendezvous" "$source/examples/cpp/rendezvous.yaml" "$work/out"
test -s "$work/out/trajectory.csv" && test -s "$work/out/summary.json" && test -s "$work/out/trajectories.png"
"$work/prefix/bin/swarmbox" check "$source/worlds/unicycle_point_obstacle.yaml"
if [ -d "$work/prefix/lib/python3"*/dist-packages/swarmbox ]; then
  (cd "$work" && PYTHONPATH=$(echo "$work"/prefix/lib/python3*/dist-packages) /usr/bin/python3 -c \
    "import swarmbox; assert swarmbox.__file__.startswith('$work/prefix'); print('python: ok', swarmbox.__file__)")
fi
echo "installed example: ok"
