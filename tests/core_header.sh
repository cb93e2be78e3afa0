#!/bin/bash
# The core umbrella stays light: <swarmbox/swarmbox.hpp> compiles on its own and parses neither
# Eigen nor the JSON library (docs/api.md); run_result.hpp and all.hpp compile on their own too.
#   core_header.sh BUILD_DIR SOURCE_DIR CXX
set -euo pipefail
build=$1 source=$2 cxx=${3:-c++}
flags=(-std=c++20 -fsyntax-only -I"$source/include" -I"$build/include" -I/usr/include/eigen3)
tree=$(echo '#include <swarmbox/swarmbox.hpp>' | "$cxx" "${flags[@]}" -H -x c++ - 2>&1)
heavy=$(grep -E '/Eigen/|nlohmann/json\.hpp' <<<"$tree" || true)
if [ -n "$heavy" ]; then
  echo "swarmbox.hpp includes what it should leave to its own headers:"
  echo "$heavy" | head -5
  exit 1
fi
echo "swarmbox.hpp: $(grep -c '^\.' <<<"$tree") headers, no Eigen, no nlohmann/json.hpp"
for header in run_result.hpp all.hpp; do
  echo "#include <swarmbox/$header>" | "$cxx" "${flags[@]}" -x c++ -
  echo "$header compiles on its own"
done
