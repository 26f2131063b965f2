#!/usr/bin/env bash
# Sets up everything vgrasp needs on a Debian 12 machine (as root, or with the packages
# already there): Debian packages for the C++ core, a virtual environment in .venv with
# vgrasp and its Python dependencies installed from this checkout (with the test tools and
# Ray, the cluster engine of `vgrasp experiment`, which the tests use). Idempotent.
set -euo pipefail
cd "$(dirname "$0")/.."

DEB_PACKAGES=(
  build-essential cmake ninja-build pkg-config
  python3 python3-venv python3-dev
  zlib1g-dev libeigen3-dev libopencv-core-dev libopencv-imgproc-dev libopencv-imgcodecs-dev
  libtomlplusplus-dev libgtest-dev libmujoco-dev
  chromium
  libsodium-dev
  clang-format
  libdeflate-dev libisal-dev
  libcli11-dev
)

if command -v apt-get >/dev/null 2>&1; then
  missing=()
  for p in "${DEB_PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if [ ${#missing[@]} -gt 0 ]; then
    echo "setup: installing Debian packages: ${missing[*]}"
    SUDO=""
    [ "$(id -u)" -eq 0 ] || SUDO="sudo"
    $SUDO apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
  fi
else
  echo "setup: apt-get not found; install the equivalents of: ${DEB_PACKAGES[*]}" >&2
fi

PYTHON=${PYTHON:-python3}
if [ ! -x .venv/bin/python ]; then
  echo "setup: creating the virtual environment .venv"
  "$PYTHON" -m venv .venv
fi
echo "setup: installing vgrasp into .venv (builds the C++ core)"
.venv/bin/python -m pip install --quiet --disable-pip-version-check ".[test,cluster]"
echo "setup: done ($(.venv/bin/vgrasp --version))"
