#!/usr/bin/env bash
# The test command: installs the dependencies, builds, and runs every test through ctest, then the
# Python package as pip installs it (from the same build: nothing is built twice).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
(cd build && ctest --output-on-failure -j "$(nproc)")
bash scripts/python_packaging_test.sh build
