#!/usr/bin/env bash
# Installs every Debian package dogwalk needs that is missing, then configures
# and builds it in Release under build/. Idempotent: with nothing missing and
# nothing changed it only checks and returns.
#   scripts/setup.sh            build only
#   BUILD_DIR=dir scripts/setup.sh
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(
  build-essential cmake pkg-config
  libopenexr-dev libimath-dev libdeflate-dev libfreetype-dev   # frames and HUD (the core)
  libopenimageio-dev openimageio-tools                        # diagram module, image tests
  libcli11-dev libfmt-dev libtbb-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  ffmpeg fonts-dejavu-core
  libpng-dev libcairo2-dev          # benchmark baselines only (scripts/bench-render.sh)
  hyperfine                         # start-up times in scripts/bench-render.sh
  time                              # /usr/bin/time -v: peak memory in scripts/bench-render.sh
  clang libclang-rt-14-dev          # fuzzing and sanitizer builds
  dpkg-dev file                     # cpack -G DEB: dpkg-shlibdeps, and file to find the binaries
)

missing=()
for p in "${PACKAGES[@]}"; do
  # No pipe into `grep -q`: under pipefail an early grep exit could SIGPIPE
  # dpkg-query and make an installed package look missing.
  [ "$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null)" = "install ok installed" ] || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}" >&2
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO=sudo; fi
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
fi

BUILD_DIR=${BUILD_DIR:-build}
if [ ! -f "$BUILD_DIR/CMakeCache.txt" ]; then
  cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release >&2
fi
cmake --build "$BUILD_DIR" -j "$(nproc)" >&2
