#!/usr/bin/env bash
# The main job: installs the dependencies, builds, and simulates a world (default: the lab's unicycle
# around a point obstacle). Extra arguments go to `swarmbox run`, e.g. scripts/run.sh worlds/x.yaml --set physics=euler
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
world="${1:-worlds/unicycle_point_obstacle.yaml}"
shift || true
./build/swarmbox run "$world" "$@"
