#!/usr/bin/env bash
# Installs this build into a scratch prefix, then builds examples/cpp against the installed
# package (not the source tree) and runs its test; checks the installed program and Python module.
#   tests/installed_example.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1 source=$2
work=$(mktemp -d)
# cmake --install writes install_manifest.txt into the build tree, where the user's own install
# listed its files (for uninstalling): this scratch install must leave it as it was
manifest="$build/install_manifest.txt"
[ -f "$manifest" ] && cp "$manifest" "$work/manifest.kept"
restore() {
  if [ -f "$work/manifest.kept" ]; then cp "$work/manifest.kept" "$manifest"; else rm -f "$manifest"; fi
  rm -rf "$work"
}
trap restore EXIT
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
cmake -S "$source/examples/cpp" -B "$work/example" -DCMAKE_PREFIX_PATH="$work/prefix" > "$work/configure.log" ||
  { cat "$work/configure.log"; exit 1; }
cmake --build "$work/example" -j "$(nproc)" > "$work/build.log" 2>&1 || { tail -n 40 "$work/build.log"; exit 1; }
# the example's binaries load the installed library, not the build tree's
# (ldd's output is read whole: grep -q stopping early would fail the pipe under pipefail)
libraries=$(ldd "$work/example/rendezvous_test")
grep -q "$work/prefix/lib/libswarmbox.so" <<< "$libraries"
ctest --test-dir "$work/example" --output-on-failure
"$work/example/run_rendezvous" "$source/examples/cpp/rendezvous.yaml" "$work/out"
test -s "$work/out/trajectory.csv" && test -s "$work/out/summary.json" && test -s "$work/out/trajectories.png"
"$work/prefix/bin/swarmbox" check "$source/worlds/unicycle_point_obstacle.yaml"
# the installed program drives the controller through the plugin, and judges its collisions
swarmbox=("$work/prefix/bin/swarmbox" run "$source/examples/cpp/rendezvous.yaml" --plugin
          "$work/example/librendezvous_plugin.so" --quiet --no-plots --fail-on-collision)
"${swarmbox[@]}" --out "$work/plugin"
test -s "$work/plugin/summary.json"
status=0
"${swarmbox[@]}" --out "$work/plugin-no-avoidance" --set controller.avoid=0 > /dev/null 2>&1 || status=$?
[ "$status" -eq 3 ] || { echo "without avoidance swarmbox run should exit 3, got $status"; exit 1; }
# docs/api.md's opening example builds against the package and runs a world with its controller
mkdir -p "$work/doc"
awk '/^```cpp/{f=1;next} /^```/{if(f){exit}} f' "$source/docs/api.md" > "$work/doc/main.cpp"
# exactly docs/api.md's two lines, nothing else: the package says it needs C++20
cat > "$work/doc/CMakeLists.txt" <<'CMAKE'
cmake_minimum_required(VERSION 3.22)
project(doc_example LANGUAGES CXX)
find_package(swarmbox CONFIG REQUIRED)
add_executable(doc_example main.cpp)
target_link_libraries(doc_example PRIVATE swarmbox::swarmbox)
CMAKE
cat > "$work/doc/my_world.yaml" <<'YAML'
name: the docs' example
time: {dt: 0.02, duration: 5}
robots:
  - {model: single_integrator, radius: 0, count: 10, position: {uniform: {min: [0, 0], max: [5, 5]}}}
controller: {type: rendezvous, gain: 1, rho: 10}
YAML
cmake -S "$work/doc" -B "$work/doc/build" -DCMAKE_PREFIX_PATH="$work/prefix" > /dev/null
cmake --build "$work/doc/build" > "$work/doc/build.log" 2>&1 || { tail -n 40 "$work/doc/build.log"; exit 1; }
(cd "$work/doc" && ./build/doc_example && test -s renders/mine/summary.json)
# pkg-config, as docs/api.md says: the same program, without CMake
PKG_CONFIG_PATH="$work/prefix/lib/pkgconfig" pkg-config --modversion swarmbox | grep -qx "$("$work/prefix/bin/swarmbox" --version | cut -d' ' -f2)"
# shellcheck disable=SC2046
c++ "$work/doc/main.cpp" -o "$work/doc/pkg_example" $(PKG_CONFIG_PATH="$work/prefix/lib/pkgconfig" pkg-config --cflags --libs swarmbox)
(cd "$work/doc" && rm -rf renders && ./pkg_example && test -s renders/mine/summary.json)
# the shell's files: completion and, where help2man was there at build time, the man page
test -s "$work/prefix/share/bash-completion/completions/swarmbox"
if [ -f "$build/swarmbox.1" ]; then
  grep -q "swarmbox sweep" "$work/prefix/share/man/man1/swarmbox.1"
fi
if [ -d "$work/prefix/lib/python3"*/dist-packages/swarmbox ]; then
  (cd "$work" && PYTHONPATH=$(echo "$work"/prefix/lib/python3*/dist-packages) /usr/bin/python3 -c \
    "import swarmbox; assert swarmbox.__file__.startswith('$work/prefix'); print('python: ok', swarmbox.__file__)")
fi
echo "installed example: ok"
