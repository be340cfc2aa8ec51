#!/usr/bin/env bash
# Sets up (installs what is missing, builds) and runs every test through CTest,
# then a bounded fuzzing smoke run (scripts/fuzz.sh: 25 s per target).
#   DOGWALK_SKIP_FUZZ=1 scripts/test.sh   CTest only
# The ASan+UBSan run of the suite is scripts/sanitize.sh (docs/robustness.md).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
ctest --test-dir "${BUILD_DIR:-build}" --output-on-failure -j "$(nproc)"
if [ "${DOGWALK_SKIP_FUZZ:-0}" != 1 ]; then
  scripts/fuzz.sh
fi
