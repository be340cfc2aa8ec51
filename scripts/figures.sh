#!/usr/bin/env bash
# Writes docs/figures.md, the one place the measured figures stand: the
# whole-process benchmarks (scripts/bench-render.sh), the Google Benchmark
# programs (scripts/bench-google.sh) and the counts of test cases the docs
# mention (from the test binary's own list), under a header naming the commit,
# the machine, the date and the load average. Other documents link to its rows
# (docs/figures.md#pose-poseevaluate) instead of quoting the numbers;
# scripts/check-figures.sh (CTest: docs.figures_have_one_source) fails when
# one does.
#   scripts/figures.sh            # quick: REPEAT=1 BENCH_FRAMES=150 MIN_TIME=0.1, about 15 minutes
#   REPEAT=5 BENCH_FRAMES=600 MIN_TIME=1 scripts/figures.sh   # full: about 15 minutes; on an idle machine
#   FIGURES_OUT=/tmp/f.md scripts/figures.sh    # somewhere else
#   FARM_ONLY=1 scripts/figures.sh    # only the render-farm section (about a minute a
#                                     # REPEAT), replaced in place; its heading names its own commit
# Build first (Release, with benchmarks and tests): scripts/setup.sh.
set -euo pipefail
cd "$(dirname "$0")/.."

BUILD=${BUILD_DIR:-build}
export BUILD_DIR=$BUILD
export REPEAT=${REPEAT:-1}
export MIN_TIME=${MIN_TIME:-0.1}
export BENCH_FRAMES=${BENCH_FRAMES:-150}
OUT_FILE=${FIGURES_OUT:-docs/figures.md}

commit=$(git rev-parse --short HEAD)
if [ -z "$(git status --porcelain 2>/dev/null)" ]; then tree="clean working tree"; else tree="working tree dirty: uncommitted changes were measured"; fi
start_load=$(cut -d' ' -f1-3 /proc/loadavg)
start_date=$(date -u '+%Y-%m-%d %H:%M UTC')
body=$(mktemp); trap 'rm -f "$body"' EXIT

# The render-farm section: tests/farm/slurm_test.sh's whole 1-node Slurm run
# against a local render of the same frames, best of REPEAT runs. Between
# <!-- farm:start --> and <!-- farm:end -->, so FARM_ONLY=1 can replace it alone.
farm_section() {
  local times best_slurm="" best_local="" best_startup="" best_cluster="" i load
  load=$(cut -d' ' -f1 /proc/loadavg)
  times=$(mktemp)
  for ((i = 0; i < REPEAT; i++)); do
    FARM_TIMES=$times tests/farm/slurm_test.sh "$BUILD/dogwalk" . > /dev/null ||
      { echo "figures: tests/farm/slurm_test.sh failed; no farm figures" >&2; rm -f "$times"; return 1; }
    # shellcheck disable=SC1090
    . "$times"
    best_slurm=$(awk -v a="${best_slurm:-$slurm_s}" -v b="$slurm_s" 'BEGIN { print (b < a) ? b : a }')
    best_local=$(awk -v a="${best_local:-$local_s}" -v b="$local_s" 'BEGIN { print (b < a) ? b : a }')
    best_startup=$(awk -v a="${best_startup:-$startup_s}" -v b="$startup_s" 'BEGIN { print (b < a) ? b : a }')
    best_cluster=$(awk -v a="${best_cluster:-$cluster_s}" -v b="$cluster_s" 'BEGIN { print (b < a) ? b : a }')
  done
  rm -f "$times"
  local per_task
  per_task=$(awk -v s="$best_slurm" -v l="$best_local" -v n="$tasks" 'BEGIN { printf "%.2f", (s - l) / n }')
  local cmd="FARM_TIMES=FILE tests/farm/slurm_test.sh $BUILD/dogwalk ."
  echo '<!-- farm:start -->'
  echo
  echo "### Render farm: Slurm on one node against a local render"
  echo
  echo "Measured at \`$(git rev-parse --short HEAD)\` ($tree) on $(date -u '+%Y-%m-%d %H:%M UTC'), load $load, best of $REPEAT run(s) of"
  echo "tests/farm/slurm_test.sh: $frames frames of 160x90 in $tasks array tasks of 7 (\`--threads 1\`) on the"
  echo "test's private one-node cluster ($(nproc) CPUs), \`scripts/slurm-render.sh --wait --poll 0.2\`"
  echo "from submission until the video job has ended, against one \`dogwalk render\` of the same frames."
  echo "Frames this small make the run all overhead: it measures what a task costs, not rendering."
  if awk -v l="$load" -v n="$(nproc)" 'BEGIN { exit !(l > n) }'; then
    echo "**Noisy:** the load average was above the $(nproc) cores when these runs began; other"
    echo "programs shared the machine, and every process start-up here is slower for it."
  fi
  echo
  echo "| id | figure | measured | load | command |"
  echo "|---|---|---|---|---|"
  printf '| <a id="farm-slurm-run"></a>`farm-slurm-run` | %s frames in %s Slurm tasks plus the video job, submit to done | %s s | %s | `%s` |\n' "$frames" "$tasks" "$best_slurm" "$load" "$cmd"
  printf '| <a id="farm-local-run"></a>`farm-local-run` | the same %s frames, one local `dogwalk render` | %s s | %s | `%s` |\n' "$frames" "$best_local" "$load" "$cmd"
  printf '| <a id="farm-task-startup"></a>`farm-task-startup` | one `dogwalk render --frames 0` process: the start-up every task pays | %s s | %s | `%s` |\n' "$best_startup" "$load" "$cmd"
  printf '| <a id="farm-slurm-per-task"></a>`farm-slurm-per-task` | (Slurm run - local run) / %s tasks: scheduling, start-up and the video job, per task | %s s | %s | derived from the rows above |\n' "$tasks" "$per_task" "$load"
  printf '| <a id="farm-cluster-start"></a>`farm-cluster-start` | starting munged, slurmctld and slurmd until the node is idle | %s s | %s | `%s` |\n' "$best_cluster" "$load" "$cmd"
  echo
  echo '<!-- farm:end -->'
}

if [ "${FARM_ONLY:-0}" = 1 ]; then
  [ -f "$OUT_FILE" ] || { echo "figures: FARM_ONLY=1 replaces a section of $OUT_FILE, which does not exist" >&2; exit 1; }
  farm_section > "$body"
  if grep -q '^<!-- farm:start -->$' "$OUT_FILE"; then
    awk -v section="$body" '
      /^<!-- farm:start -->$/ { while ((getline line < section) > 0) print line; skip = 1; next }
      /^<!-- farm:end -->$/ { skip = 0; next }
      !skip' "$OUT_FILE" > "$OUT_FILE.new"
  else
    { cat "$OUT_FILE"; echo; cat "$body"; } > "$OUT_FILE.new"
  fi
  mv "$OUT_FILE.new" "$OUT_FILE"
  echo "figures: replaced the render-farm section of $OUT_FILE"
  exit 0
fi

# The eval section is left out: bench-google.sh runs the same benchmarks.
FIGURES=$body SECTIONS="startup png pnglevels exr exrcomp scaling memory compression" scripts/bench-render.sh
FIGURES=$body scripts/bench-google.sh

{ echo; farm_section || echo "(tests/farm/slurm_test.sh failed: no render-farm figures in this run)"; } >> "$body"

# Test counts: what the test binary itself lists (parameterised cases of a suite).
# A missing binary leaves the rows, saying so, rather than lose the run.
count_cases() {  # count_cases PROGRAM FILTER
  if [ -x "$BUILD/$1" ]; then
    "$BUILD/$1" --gtest_list_tests --gtest_filter="$2" | grep -c '^  '
  else
    echo "figures: $BUILD/$1 missing; test counts not taken" >&2
    echo "not counted ($BUILD/$1 was not built)"
  fi
}
{
  printf '\n### Test cases\n\n| id | what | count | command |\n|---|---|---|---|\n'
  printf '| <a id="catalogue"></a>`catalogue` | bad-input catalogue cases (tests/robustness/bad_input_test.cpp, `Catalogue/BadInputTest`) | %s | `%s --gtest_list_tests --gtest_filter='\''Catalogue/*'\''` |\n' \
    "$(count_cases dogwalk_tests 'Catalogue/*')" "$BUILD/dogwalk_tests"
  # bounds_test.cpp reads a frame back with OpenImageIO: it is in the image tests' program.
  printf '| <a id="bounds"></a>`bounds` | bounds cases refused (tests/robustness/bounds_test.cpp, `Bounds/BoundsTest`) | %s | `%s --gtest_list_tests --gtest_filter='\''Bounds/*'\''` |\n' \
    "$(count_cases dogwalk_image_tests 'Bounds/*')" "$BUILD/dogwalk_image_tests"
} >> "$body"

nproc=$(nproc)
end_load=$(cut -d' ' -f1-3 /proc/loadavg)
busy=$(awk -v a="${start_load%% *}" -v b="${end_load%% *}" -v n="$nproc" 'BEGIN { print (a > n || b > n) ? 1 : 0 }')
versions=""
for lib in libdeflate OpenEXR freetype2 OpenImageIO zlib libpng cairo benchmark; do
  versions+="$lib $(pkg-config --modversion "$lib" 2>/dev/null || echo '?'), "
done
{
  echo "# Measured figures"
  echo
  echo "<!-- Generated by scripts/figures.sh: do not edit by hand, run it again. -->"
  echo "Generated by \`scripts/figures.sh\`; every other document links to these rows"
  echo "instead of quoting the figures (checked by \`scripts/check-figures.sh\`, CTest"
  echo "\`docs.figures_have_one_source\`). Targets are issues 6 and 18's (docs/performance.md)."
  echo
  echo "| | |"
  echo "|---|---|"
  echo "| commit | \`$commit\` ($tree) |"
  echo "| date | $start_date to $(date -u '+%H:%M UTC') |"
  echo "| machine | $nproc cores (nproc), $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(awk '/MemTotal/ { printf "%.1f GiB", $2 / 1048576 }' /proc/meminfo) memory, $(. /etc/os-release && echo "$PRETTY_NAME") |"
  echo "| load average (1, 5, 15 min) | $start_load at the start, $end_load at the end |"
  echo "| libraries | ${versions%, } |"
  echo "| run | \`REPEAT=$REPEAT BENCH_FRAMES=$BENCH_FRAMES MIN_TIME=$MIN_TIME scripts/figures.sh\`: best of $REPEAT run(s) of each whole-process figure, frames 0-$((BENCH_FRAMES - 1)) of the bench scene, Google Benchmark for at least $MIN_TIME s each |"
  echo
  if [ "$busy" = 1 ]; then
    echo "**Noisy:** the load average was above the $nproc cores, so other programs shared"
    echo "the machine with these runs; ratios of runs that alternated (render against"
    echo "floor, against Cairo) suffer least, absolute times most."
  else
    echo "The load average stayed within the $nproc cores (the benchmarks' own threads)."
  fi
  echo "For figures to rely on, run \`REPEAT=5 BENCH_FRAMES=600 MIN_TIME=1 scripts/figures.sh\`"
  echo "on an idle machine (about 15 minutes) and commit the file it writes."
  echo
  echo "Whole-process figures render the first BENCH_FRAMES frames of \`scenes/bench.txt\`"
  echo "(600 frames of trot and gallop, 1280x720, follow camera; memory at most 300, the"
  echo "compression levels at most 150); what each program times: docs/performance.md,"
  echo "\"How to reproduce\". Every process pays its start-up (docs/performance.md), so"
  echo "fewer frames than 600 weigh it more: whole-render ratios to the floors come out"
  echo "higher, and scaling lower, than a 600-frame run on the same machine."
  echo "The load column is the 1-minute load average when the figure's runs began."
  cat "$body"
} > "$OUT_FILE"
echo "figures: wrote $OUT_FILE (commit $commit, load $start_load -> $end_load)"
