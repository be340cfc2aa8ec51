#!/usr/bin/env bash
# Builds dogwalk and its tests with AddressSanitizer and UndefinedBehaviorSanitizer
# (CMake option DOGWALK_SANITIZE) in build-asan/ and runs the whole CTest suite
# under them: the CLI tests run the sanitized dogwalk binary too. Any report
# (leak, overflow, use after free, undefined behaviour) fails the test it is in.
# The `farm` tests (tests/farm/*.sh: Slurm, GNU parallel, OpenJD) are left out:
# they test the scripts around dogwalk, whose own runs the other tests cover.
# So is OutputSafety.DevicesAndStandardOutputAreWrittenDirectly: at the exit of
# its `dogwalk diagram ... -o /dev/null` (a trot), LeakSanitizer's own tracer
# crashes (signal 11 reading a bogus dynamic-TLS range that OpenImageIO's
# dependency chain, dlopen'ed with the dogwalk-oiio.so module, leaves); not
# scanning TLS (use_tls=0) instead reports dozens of third-party blocks held in
# TLS. The test runs in the Release suite; the other diagram tests run here.
#   scripts/sanitize.sh                 build and run every test
#   scripts/sanitize.sh -R BadInput     extra arguments go to ctest
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${SANITIZE_BUILD_DIR:-build-asan}
if [ ! -f "$BUILD/CMakeCache.txt" ]; then
  # -g1: line tables only, which is all a sanitizer report's stack needs; full
  # debug information made this build (the longest step of scripts/test.sh)
  # markedly slower to compile and link.
  cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DDOGWALK_SANITIZE=ON \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG" -DDOGWALK_BUILD_BENCHMARKS=OFF >&2
fi
cmake --build "$BUILD" -j "$(nproc)" >&2
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ctest --test-dir "$BUILD" --output-on-failure -j "$(nproc)" --timeout 600 -LE '^farm$' \
  -E '^OutputSafety\.DevicesAndStandardOutputAreWrittenDirectly$' "$@"
