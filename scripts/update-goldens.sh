#!/usr/bin/env bash
# Regenerates the golden reference frames in tests/golden/ref/ from the current
# build, then lists what changed. Review every changed frame (open the PNGs;
# `git diff --stat tests/golden/ref`) before committing: a golden update is a
# claim that the new pictures are right.
#
#   scripts/update-goldens.sh [BUILD_DIR]     (default: build)
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
cmake --build "$build" -j2 --target dogwalk dogwalk_image_tests
DOGWALK_UPDATE_GOLDENS=1 "$build/dogwalk_image_tests" --gtest_filter='*Golden*:-GoldenCompare.*' --gtest_brief=1
# Check that the new references pass as references.
"$build/dogwalk_image_tests" --gtest_filter='*Golden*' --gtest_brief=1
git status --short tests/golden/ref
echo "update-goldens.sh: references regenerated; review the changed files above before committing" >&2
