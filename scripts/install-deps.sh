#!/usr/bin/env bash
# Installs the Debian packages diffloc builds with, if any is missing. Idempotent; silent when
# everything is already there.
set -euo pipefail

packages=(
  cmake ninja-build g++ pkg-config
  libeigen3-dev libembree-dev libassimp-dev
  libcli11-dev nlohmann-json3-dev libyaml-cpp-dev libsndfile1-dev libfftw3-dev
  libgtest-dev libbenchmark-dev
  libosmesa6-dev libpng-dev libfreetype-dev fonts-dejavu-core
  clang libclang-rt-14-dev
  python3 python3-dev pybind11-dev python3-pybind11 python3-numpy python3-pytest
)

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done
[[ ${#missing[@]} -eq 0 ]] && exit 0

echo "diffloc: installing ${missing[*]}" >&2
sudo=""
if [[ $(id -u) -ne 0 ]]; then sudo="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
