#!/usr/bin/env bash
# Install the Debian packages driftlab needs, only those that are missing.
# Usage: tools/install_deps.sh [--with-browser] [--with-fuzz]
#   --with-browser  chromium, for the test that renders report.html
#   --with-fuzz     clang and its runtime, for the libFuzzer targets
set -euo pipefail

packages=(cmake make g++ pkg-config
  libeigen3-dev libceres-dev libsuitesparse-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  libgeographiclib-dev libgtest-dev libgmock-dev libbenchmark-dev libmatio-dev libfast-float-dev
  python3 python3-numpy python3-matplotlib)
for arg in "$@"; do
  case "$arg" in
    --with-browser) packages+=(chromium) ;;
    --with-fuzz) packages+=(clang libclang-rt-14-dev) ;;
    *) echo "install_deps: unknown option $arg" >&2; exit 2 ;;
  esac
done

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
