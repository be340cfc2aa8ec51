#!/usr/bin/env bash
# The Google Benchmark programs' figures, one line each: build/pose_bench,
# gait_bench, render_bench and script_parse_bench (bench/*.cpp), one core each.
# Prints CPU time per iteration and, where the benchmark counts items, items
# per second (frames/s for pose and gait evaluation, the targets of issue 6:
# >= 200,000 frames/s a core). Figures are printed, never asserted.
#   scripts/bench-google.sh                       # every benchmark, --benchmark_min_time=0.5
#   MIN_TIME=2 PROGRAMS="pose_bench gait_bench" scripts/bench-google.sh
#   FIGURES=FILE scripts/bench-google.sh          # also append a Markdown table to FILE
# scripts/figures.sh runs this with FIGURES set to make docs/figures.md.
set -euo pipefail
cd "$(dirname "$0")/.."

BUILD=${BUILD_DIR:-build}
MIN_TIME=${MIN_TIME:-0.5}
PROGRAMS=${PROGRAMS:-"pose_bench gait_bench render_bench script_parse_bench"}
command -v jq >/dev/null || { echo "bench-google: jq missing (Debian package 'jq')" >&2; exit 1; }
for p in $PROGRAMS; do
  [ -x "$BUILD/$p" ] || { echo "bench-google: $BUILD/$p missing; build with -DDOGWALK_BUILD_BENCHMARKS=ON" >&2; exit 1; }
done

# What each benchmark's items are (its SetItemsProcessed), for the table.
unit_of() {
  case "$1" in
    BM_PoseEvaluate* | BM_PoseAt* | BM_GaitAt*) echo "frames/s" ;;
    BM_BuildTimeline*) echo "script seconds/s" ;;
    BM_ParseScript*) echo "keyframes/s" ;;
    BM_FrameSelection*) echo "frames selected/s" ;;
    *) echo "items/s" ;;
  esac
}
# grouped N: N rounded, with thousands separated by commas (1234567.8 -> 1,234,568).
grouped() {
  awk -v v="$1" 'BEGIN { s = sprintf("%.0f", v); o = ""
    while (length(s) > 3) { o = "," substr(s, length(s) - 2) o; s = substr(s, 1, length(s) - 3) }
    print s o }'
}
# A figure's id: the program and benchmark, lower case (pose-poseevaluate, gait-gaitat-3600).
id_of() { echo "${1%_bench}-${2#BM_}" | tr 'A-Z' 'a-z' | sed 's/[^a-z0-9]\{1,\}/-/g; s/-$//'; }

if [ -n "${FIGURES:-}" ]; then
  printf '\n### Inner loops (Google Benchmark, one thread, --benchmark_min_time=%s)\n\n' "$MIN_TIME" >> "$FIGURES"
  printf '| id | benchmark | CPU time per iteration | rate | load | command |\n|---|---|---|---|---|---|\n' >> "$FIGURES"
fi
printf '%-44s %24s %24s\n' benchmark "CPU time per iteration" rate
for p in $PROGRAMS; do
  l=$(cut -d' ' -f1 /proc/loadavg)
  cmd="$BUILD/$p --benchmark_min_time=$MIN_TIME"
  # name, CPU and wall time and their unit, items/s (or empty), the counters
  # worth showing; '|'-separated, since read would merge empty tab fields.
  "$BUILD/$p" --benchmark_min_time="$MIN_TIME" --benchmark_format=json 2>/dev/null |
    jq -r '.benchmarks[] | select(.run_type != "aggregate") |
           [.name, .cpu_time, .real_time, .time_unit, (.items_per_second // ""),
            ([(if .table_kib then "tables \(.table_kib | floor) KiB" else empty end),
              (if .bytes then "file \(.bytes | floor) B" else empty end)] | join(", "))]
           | map(tostring) | join("|")' |
    while IFS='|' read -r name cpu real unit ips extra; do
      # A time in the unit that keeps it from 1 to 1000 where it can, 4 digits.
      human() {
        awk -v v="$1" -v u="$unit" 'BEGIN { split("ns us ms s", n, " "); for (i = 1; i <= 4; ++i) if (n[i] == u) k = i
          while (v >= 1000 && k < 4) { v /= 1000; ++k } while (v < 1 && k > 1) { v *= 1000; --k }
          printf "%.4g %s", v, (n[k] == "us" ? "µs" : n[k]) }'
      }
      shown="$(human "$cpu")"
      # Wall time too where it is 20 % more: work done on other threads (OpenEXR's pool).
      awk -v c="$cpu" -v r="$real" 'BEGIN { exit !(r > 1.2 * c) }' && shown="$shown (wall $(human "$real"))"
      rate=""
      [ -n "$ips" ] && rate="$(grouped "$ips") $(unit_of "$name")"
      printf '%-44s %24s %24s  %s\n' "$p $name" "$shown" "$rate" "${extra:+($extra)}"
      if [ -n "${FIGURES:-}" ]; then
        id=$(id_of "$p" "$name")
        printf '| <a id="%s"></a>`%s` | `%s` `%s`%s | %s | %s | %s | `%s --benchmark_filter='\''^%s$'\''` |\n' \
          "$id" "$id" "$p" "$name" "${extra:+ ($extra)}" "$shown" "${rate:-}" "$l" "$cmd" "$name" >> "$FIGURES"
      fi
    done
done
