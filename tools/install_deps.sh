#!/usr/bin/env bash
# Install the Debian packages driftlab needs, only those that are missing.
# Usage: tools/install_deps.sh [--with-browser]   (the browser is for the report rendering test)
set -euo pipefail

packages=(cmake make g++ pkg-config
  libeigen3-dev libceres-dev libsuitesparse-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  libgeographiclib-dev libgtest-dev libgmock-dev libbenchmark-dev
  python3 python3-numpy python3-matplotlib)
if [[ "${1:-}" == "--with-browser" ]]; then
  packages+=(chromium)
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [[ ${#missing[@]} -eq 0 ]]; then
  exit 0
fi

echo "install_deps: installing ${missing[*]}" >&2
SUDO=""
if [[ $(id -u) -ne 0 ]]; then
  if command -v sudo >/dev/null; then SUDO="sudo"; else
    echo "install_deps: need root (or sudo) to install: ${missing[*]}" >&2
    exit 1
  fi
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
