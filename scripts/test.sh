#!/usr/bin/env bash
# Sets up (installs what is missing, builds) and runs every test through CTest,
# then a bounded fuzzing smoke run (scripts/fuzz.sh: 25 s per target) and the
# whole suite again under ASan+UBSan (scripts/sanitize.sh). Measured budget on
# 2 cores: docs/robustness.md, "Sanitizers".
#   DOGWALK_SKIP_FUZZ=1 DOGWALK_SKIP_SANITIZE=1 scripts/test.sh   CTest only
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
ctest --test-dir "${BUILD_DIR:-build}" --output-on-failure -j "$(nproc)"
if [ "${DOGWALK_SKIP_FUZZ:-0}" != 1 ]; then
  scripts/fuzz.sh
fi
if [ "${DOGWALK_SKIP_SANITIZE:-0}" != 1 ]; then
  scripts/sanitize.sh
fi
