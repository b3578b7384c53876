#!/usr/bin/env bash
# Installs the Debian 12 packages PetioLab builds with, only those missing.
# Quiet and non-interactive: works in CI with no terminal.
#   install-deps.sh        the build and the test suite (GCC's ASan/UBSan
#                          runtimes come with build-essential)
#   install-deps.sh fuzz   also clang and libFuzzer, for scripts/fuzz.sh
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  qt6-base-dev libqcustomplot-dev
  libopencv-dev libeigen3-dev libgsl-dev
  nlohmann-json3-dev libcli11-dev libtiff-dev
  libgtest-dev libbenchmark-dev
)
if [[ "${1:-}" == "fuzz" ]]; then
  packages+=(clang libfuzzer-14-dev libomp-14-dev)
fi
missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if ((${#missing[@]})); then
  echo "installing: ${missing[*]}" >&2
  SUDO=""
  if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
