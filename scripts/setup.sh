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
  slurm-wlm munge                   # tests/farm/slurm_test.sh starts its own one-node cluster
  parallel python3-yaml             # tests/farm/parallel_test.sh, tests/farm/openjd_test.py
  libtinygltf-dev nlohmann-json3-dev  # glTF export (src/dogwalk/output/gltf_writer.cpp)
  blender python3-numpy             # BlenderRoundTrip test: imports the glTF (numpy) and BVH headless
  nodejs                            # the Khronos glTF Validator (npm, below) in gltf.validator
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
  # Installing munge and slurm-wlm enables and starts their system services
  # (under systemd, or through their init scripts where no policy-rc.d stops
  # that); the tests start private daemons of their own, so the services of
  # the packages this run installed are stopped and disabled again.
  units=()
  case " ${missing[*]} " in *" munge "*) units+=(munge) ;; esac
  case " ${missing[*]} " in *" slurm-wlm "*) units+=(slurmctld slurmd) ;; esac
  for unit in "${units[@]}"; do
    if [ -d /run/systemd/system ]; then
      $SUDO systemctl disable --now "$unit" >&2 2>/dev/null || true
    elif [ -x "/etc/init.d/$unit" ]; then
      $SUDO "/etc/init.d/$unit" stop >&2 2>/dev/null || true
    fi
  done
fi

BUILD_DIR=${BUILD_DIR:-build}
if [ ! -f "$BUILD_DIR/CMakeCache.txt" ]; then
  cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release >&2
fi
cmake --build "$BUILD_DIR" -j "$(nproc)" >&2

# The Khronos glTF Validator for the CTest test gltf.validator, from npm at the
# version tests/gltf-validator/package-lock.json pins, into .cache/ (git-ignored;
# shared by every build folder, the sanitizer build's too).
npm_dir=.cache/gltf-validator
if ! cmp -s tests/gltf-validator/package-lock.json "$npm_dir/package-lock.json" ||
   [ ! -f "$npm_dir/node_modules/gltf-validator/package.json" ]; then
  if ! command -v npm > /dev/null; then  # Debian's nodejs comes without npm
    SUDO=""
    if [ "$(id -u)" -ne 0 ]; then SUDO=sudo; fi
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends npm >&2
  fi
  mkdir -p "$npm_dir"
  cp tests/gltf-validator/package.json tests/gltf-validator/package-lock.json "$npm_dir/"
  (cd "$npm_dir" && npm ci --no-audit --no-fund --loglevel=error) >&2
fi
