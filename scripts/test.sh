#!/usr/bin/env bash
# Sets up (installs what is missing, builds) and runs every test through CTest,
# then a bounded fuzzing smoke run (scripts/fuzz.sh: 25 s per target).
#   DOGWALK_SKIP_FUZZ=1 scripts/test.sh   CTest only
#   DOGWALK_SANITIZE=1 scripts/test.sh    also the whole suite under ASan+UBSan
# The sanitizer run (scripts/sanitize.sh) is not on by default: it adds ~14 min
# on 2 cores (build and run), which would take the total near the 30 min
# budget (docs/robustness.md, "Sanitizers").
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
ctest --test-dir "${BUILD_DIR:-build}" --output-on-failure -j "$(nproc)"
if [ "${DOGWALK_SKIP_FUZZ:-0}" != 1 ]; then
  scripts/fuzz.sh
fi
if [ "${DOGWALK_SANITIZE:-0}" = 1 ]; then
  scripts/sanitize.sh
fi
