#!/usr/bin/env bash
# Installs the Debian packages ERS needs. Idempotent: runs `apt-get update` only when a package is missing.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  libopencv-dev libeigen3-dev
  qt6-base-dev qt6-serialport-dev qt6-charts-dev libqt6opengl6-dev
  libxkbcommon-dev libgl-dev libqt6svg6
  libgtest-dev libgmock-dev googletest libbenchmark-dev
  xvfb xauth imagemagick
  jq bc python3 time procps
  clang-format
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

echo "setup: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
