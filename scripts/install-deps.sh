#!/usr/bin/env bash
# Installs castbench's build dependencies from Debian packages. Idempotent: a package that is
# already installed is skipped, and apt is not touched at all when nothing is missing.
# Works as root; otherwise uses sudo.
set -euo pipefail

PACKAGES=(
  build-essential cmake git ninja-build ccache pkg-config
  libeigen3-dev libpcl-dev libcgal-dev libceres-dev libnlopt-cxx-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  nlohmann-json3-dev libcli11-dev libtbb-dev libopencv-calib3d-dev libboost-dev
  parallel
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then SUDO="sudo"; else
    echo "install-deps: error: not root and sudo is not available; install as root: ${missing[*]}" >&2
    exit 1
  fi
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq "${missing[@]}"
