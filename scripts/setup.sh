#!/usr/bin/env bash
# Installs swarmbox's build and test dependencies from Debian packages.
# Idempotent: packages already present are skipped, and apt is not touched when nothing is missing.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libbox2d-dev libeigen3-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev doctest-dev libbenchmark-dev
  libosmesa6-dev libstb-dev fonts-dejavu-core zlib1g-dev libavcodec-dev libavformat-dev libavutil-dev libswscale-dev
  python3-dev python3-pybind11 python3-numpy python3-pytest python3-scipy python3-cvxopt
  clang-14 libclang-rt-14-dev
  chromium
  openmpi-bin libopenmpi-dev
  libxml2-utils
  libhdf5-dev python3-h5py python3-jsonschema
  libspectra-dev libxsimd-dev
  libcmark-dev libcairo2-dev poppler-utils
  help2man
  python3-venv python3-pip python3-mypy jupyter-nbconvert python3-ipykernel python3-nbformat python3-nbclient
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
echo "setup: installing ${missing[*]}"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
