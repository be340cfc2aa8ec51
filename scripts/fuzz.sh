#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan + UBSan; tests/fuzz/*_fuzz.cpp) in
# build-fuzz/ and runs each one, one after the other, from its seed corpus
# (tests/fuzz/corpus/<target>/) with its dictionary (tests/fuzz/<name>.dict).
#   scripts/fuzz.sh                  smoke run: 25 s per target (part of scripts/test.sh)
#   scripts/fuzz.sh --long SECONDS   long run, e.g. --long 600 (docs/robustness.md)
#   scripts/fuzz.sh --target script_fuzz --long 600   one target only
# New inputs found go to build-fuzz/corpus/<target>/ (kept between runs, not in
# git); a crash, leak, UB report, timeout or out-of-memory stops the run, leaves
# its input in build-fuzz/artifacts/<target>/ and makes this script fail.
# Reproduce one: build-fuzz/<target> build-fuzz/artifacts/<target>/crash-...
set -euo pipefail
cd "$(dirname "$0")/.."

seconds=25
only=""
while (($#)); do
  case "$1" in
    --long) seconds=${2:?--long needs SECONDS}; shift 2 ;;
    --seconds) seconds=${2:?--seconds needs SECONDS}; shift 2 ;;
    --target) only=${2:?--target needs a name}; shift 2 ;;
    -h|--help) sed -n '2,12p' "$0"; exit 0 ;;
    *) echo "fuzz.sh: unknown argument '$1'; expected --long SECONDS or --target NAME" >&2; exit 1 ;;
  esac
done

BUILD=${FUZZ_BUILD_DIR:-build-fuzz}
if [ ! -f "$BUILD/CMakeCache.txt" ]; then
  CXX=clang++ cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DDOGWALK_FUZZ=ON >&2
fi
cmake --build "$BUILD" -j "$(nproc)" >&2

status=0
for src in tests/fuzz/*_fuzz.cpp; do
  target=$(basename "$src" .cpp)
  [ -n "$only" ] && [ "$only" != "$target" ] && continue
  name=${target%_fuzz}
  work="$BUILD/corpus/$target"
  artifacts="$BUILD/artifacts/$target"
  mkdir -p "$work" "$artifacts"
  dict=()
  [ -f "tests/fuzz/$name.dict" ] && dict=(-dict="tests/fuzz/$name.dict")
  echo "fuzz.sh: $target for $seconds s" >&2
  log="$BUILD/$target.log"
  # -timeout: one input taking over 10 s is a hang; -rss_limit_mb: a blow-up.
  # The parsers read up to a few KB per line in practice; 64 KB inputs are plenty.
  if ! ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=0 UBSAN_OPTIONS=print_stacktrace=1 \
      "$BUILD/$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
      -max_len=65536 -print_final_stats=1 "${dict[@]}" -artifact_prefix="$artifacts/" \
      "$work" "tests/fuzz/corpus/$target" >"$log" 2>&1; then
    echo "fuzz.sh: $target FAILED; see $log and $artifacts/" >&2
    tail -n 60 "$log" >&2
    status=1
    continue
  fi
  # Summary: executions, rate, coverage, corpus size.
  grep -E '^stat::number_of_executed_units|^stat::average_exec_per_sec|^stat::peak_rss_mb' "$log" \
    | sed "s/^/fuzz.sh: $target /" >&2
  grep -E '^#[0-9]+.*(DONE|pulse)' "$log" | tail -n 1 | sed "s/^/fuzz.sh: $target /" >&2
done
exit $status
