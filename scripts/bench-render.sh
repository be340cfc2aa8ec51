#!/usr/bin/env bash
# Whole-process benchmark of `dogwalk render` against the targets of issue 6
# (docs/performance.md). Renders scenes/bench.txt (600 frames, 1280x720) and
# compares, on the same frames and thread count:
#   PNG  dogwalk render  vs  build/png_floor (libpng level 1, no filter, encode only)
#        dogwalk render --style skeleton
#                        vs  build/cairo_baseline --png libpng (Cairo drawing the same stick
#                            figure, then the same libpng settings: level 1, no filter)
#        dogwalk render --style skeleton --png-compression 6 (level 6, no filter)
#                        vs  build/cairo_baseline (Cairo drawing + cairo_surface_write_to_png:
#                            libpng's defaults, level 6 with adaptive filters)
#   EXR  dogwalk render --format exr  vs  build/openexr_floor (OpenEXR alone writing the same
#                                         pixels) and build/exr_floor (OIIO writing them)
# and start-up (hyperfine: --version, check, a 1-frame render), dogwalk's PNG
# levels 1, 6, 9 against libpng's at the same level, every --exr-compression
# (size and time against OpenEXR alone) at 720p, 1080p and 4K,
# then 1 vs 2 threads, peak RSS of a 1-minute and a 60-minute script (same
# 300 frames) at 1280x720 and 1920x1080, gait and pose evaluation speed, and
# the PNG compression levels. Figures are printed, never asserted.
#   scripts/bench-render.sh                 # everything, best of 3 runs each
#   REPEAT=5 THREADS=2 scripts/bench-render.sh
#   SECTIONS="png exr" scripts/bench-render.sh   # startup png pnglevels exr exrcomp scaling memory eval compression
#   EXR_SIZES=1920x1080 EXR_METHODS="rle dwaa" SECTIONS=exrcomp scripts/bench-render.sh  # some EXR cases
#   BENCH_FRAMES=150 scripts/bench-render.sh  # quick: the first 150 frames of every render
#                                             # (memory and compression: at most 300 and 150 as always)
#   FIGURES=FILE scripts/bench-render.sh      # also append each figure as a Markdown row to FILE
# Take figures on a quiet machine: the load average is printed next to each.
# scripts/figures.sh runs this with FIGURES set to make docs/figures.md.
set -euo pipefail
cd "$(dirname "$0")/.."

BUILD=${BUILD_DIR:-build}
OUT=${BENCH_DIR:-$BUILD/bench}
THREADS=${THREADS:-$(nproc)}
REPEAT=${REPEAT:-3}
SECTIONS=${SECTIONS:-"startup png pnglevels exr exrcomp scaling memory eval compression"}
SCENE=scenes/bench.txt
DW=$BUILD/dogwalk
for tool in dogwalk png_floor cairo_baseline exr_floor openexr_floor pose_bench gait_bench; do
  [ -x "$BUILD/$tool" ] || { echo "bench-render: $BUILD/$tool missing; build first (scripts/setup.sh)" >&2; exit 1; }
done
[ -x /usr/bin/time ] || { echo "bench-render: /usr/bin/time missing (Debian package 'time'; scripts/setup.sh installs it)" >&2; exit 1; }
mkdir -p "$OUT"

load() { cut -d' ' -f1 /proc/loadavg; }
now() { date +%s.%N; }
# wall_s CMD...: the wall time of one run, in seconds.
wall_s() {
  local t0 t1
  t0=$(now); "$@" >/dev/null; t1=$(now)
  awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.4f", b - a }'
}
# min_of A B: the smaller number; an empty A is no number yet. An empty B (a
# tool that printed no figure) stops the script rather than count as 0.
min_of() {
  [ -n "$2" ] || { echo "bench-render: a run printed no figure" >&2; exit 1; }
  awk -v a="$1" -v b="$2" 'BEGIN { printf "%.4f", (a == "" || b < a) ? b : a }'
}
# best_wall_s CMD...: the shortest wall time of REPEAT runs, in seconds.
best_wall_s() {
  local best=""
  for _ in $(seq "$REPEAT"); do best=$(min_of "$best" "$(wall_s "$@")"); done
  echo "$best"
}
# best_field KEY CMD...: the smallest KEY=value printed by REPEAT runs of a baseline tool.
best_field() {
  local key=$1 best="" v
  shift
  for _ in $(seq "$REPEAT"); do
    v=$("$@" | tr ' ' '\n' | sed -n "s/^$key=//p")
    best=$(min_of "$best" "$v")
  done
  awk -v v="$best" 'BEGIN { printf "%.3f", v }'
}
field() { tr ' ' '\n' | sed -n "s/^$1=//p"; }
ms_per_frame() { awk -v s="$1" -v n="$2" 'BEGIN { printf "%.3f", 1000 * s / n }'; }
# verdict VALUE OP TARGET: "ok" or "MISSED" (printed, not asserted).
verdict() { awk -v v="$1" -v op="$2" -v t="$3" 'BEGIN { ok = (op == "<=") ? v <= t : (op == "<") ? v < t : v >= t; print ok ? "ok" : "MISSED" }'; }
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.3f", a / b }'; }
line() { printf '%-44s %s\n' "$1" "$2"; }
# With FIGURES=FILE, each section appends a Markdown table to FILE and each
# figure a row: figure ID WHAT VALUE TARGET LOAD (docs/figures.md, scripts/figures.sh).
figures_section() {
  [ -n "${FIGURES:-}" ] || return 0
  SECTION_CMD="REPEAT=$REPEAT BENCH_FRAMES=$FRAMES SECTIONS=$2 scripts/bench-render.sh"
  printf '\n### %s\n\n| id | figure | measured | target | load | command |\n|---|---|---|---|---|---|\n' "$1" >> "$FIGURES"
}
figure() {
  [ -n "${FIGURES:-}" ] || return 0
  printf '| <a id="%s"></a>`%s` | %s | %s | %s | %s | `%s` |\n' "$1" "$1" "$2" "$3" "$4" "$5" "$SECTION_CMD" >> "$FIGURES"
}
bytes_per_frame() { echo $(( $(du -cb "$1"/*.png | tail -1 | cut -f1) / $2 )); }

ALL_FRAMES=$("$DW" check "$SCENE" | awk '$1 == "frames" { print $2 }')
FRAMES=${BENCH_FRAMES:-$ALL_FRAMES}
[ "$FRAMES" -ge 1 ] && [ "$FRAMES" -le "$ALL_FRAMES" ] || { echo "bench-render: BENCH_FRAMES must be 1 to $ALL_FRAMES" >&2; exit 1; }
SEL=(--frames "0-$((FRAMES - 1))")
MEM_FRAMES=$(( FRAMES < 300 ? FRAMES : 300 )); LEVEL_FRAMES=$(( FRAMES < 150 ? FRAMES : 150 ))
echo "== dogwalk bench-render  $(date -u '+%Y-%m-%d %H:%M UTC')  commit $(git rev-parse --short HEAD 2>/dev/null || echo '?')"
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), load $(cut -d' ' -f1-3 /proc/loadavg)"
echo "scene: $SCENE, frames 0-$((FRAMES - 1)) of $ALL_FRAMES at 1280x720; threads $THREADS; best of $REPEAT runs"

render_png() { "$DW" render "$SCENE" "${SEL[@]}" --output "$OUT/png/bench.####.png" --overwrite --quiet --threads "$1" "${@:2}"; }

if [[ " $SECTIONS " == *" startup "* ]]; then
  echo; echo "== Start-up (hyperfine, median wall time of 20 runs after 3 warm-ups)"
  figures_section "Start-up (hyperfine: median wall time of 20 runs, mean CPU time)" startup
  command -v hyperfine >/dev/null || { echo "bench-render: hyperfine missing (scripts/setup.sh installs it)" >&2; exit 1; }
  mkdir -p "$OUT/startup"
  # startup ID TARGET_MS WHAT CMD: one hyperfine run; median wall and mean user+system CPU, ms.
  startup() {
    local id=$1 target=$2 what=$3; shift 3
    local l json med cpu
    l=$(load); json="$OUT/startup/$id.json"
    hyperfine --runs 20 --warmup 3 --style none --export-json "$json" "$*" >/dev/null 2>&1
    med=$(python3 -c "import json,sys; r=json.load(open(sys.argv[1]))['results'][0]; print('%.1f %.1f' % (r['median']*1000, (r['user']+r['system'])*1000))" "$json")
    cpu=${med#* }; med=${med% *}
    line "$what" "$med ms wall (median), $cpu ms CPU  target < $target ms  $(verdict "$med" '<' "$target")  (load $l)"
    figure "$id" "$what: median wall, mean CPU (user + system)" "**$med ms**, $cpu ms CPU" "< $target ms ($(verdict "$med" '<' "$target"))" "$l"
  }
  startup startup-version 20 "dogwalk --version" "$DW --version"
  startup startup-check 40 "dogwalk check scenes/demo.txt" "$DW check scenes/demo.txt"
  startup startup-render1 60 "dogwalk render, 1 frame 1280x720 PNG" "$DW render scenes/demo.txt --frames 100 --output $OUT/startup/one.####.png --overwrite --quiet"
  libs=$(ldd "$DW" | wc -l)
  line "shared objects the executable lists (ldd)" "$libs"
  figure startup-libs "shared objects \`ldd build/dogwalk\` lists (OpenImageIO's module for diagram not among them)" "$libs" "" ""
fi

if [[ " $SECTIONS " == *" png "* ]]; then
  echo; echo "== PNG 1280x720 (ms per frame of wall time)"
  figures_section "PNG 1280x720, $THREADS threads, ms per frame of wall time" png
  rm -rf "$OUT/png" "$OUT/png-skeleton" "$OUT/png-floor" "$OUT/cairo" "$OUT/cairo-1" "$OUT/png-6" "$OUT/cairo-6"
  render_png "$THREADS"   # warm: creates the files, so later runs replace them like the floor does
  cairo_run() { "$BUILD/cairo_baseline" "$SCENE" "${SEL[@]}" --threads "$THREADS" "$@"; }
  # Render, floor and Cairo alternate, so all see the same machine (a shared VM
  # drifts by 10 % over minutes); the best of REPEAT of each is kept.
  # Equal PNG settings first: dogwalk's own (zlib level 1, no row filter).
  # Cairo draws the skeleton, so it is set against `--style skeleton`; the
  # floor against the default hull style, whose frames it encodes.
  render_skeleton() { "$DW" render "$SCENE" "${SEL[@]}" --style skeleton --output "$OUT/png-skeleton/bench.####.png" --overwrite --quiet --threads "$THREADS"; }
  render_skeleton
  l=$(load); s=""; s_sk=""; floor_ms=""; cairo1_ms=""; draw_ms=""
  for _ in $(seq "$REPEAT"); do
    s=$(min_of "$s" "$(wall_s render_png "$THREADS")")
    s_sk=$(min_of "$s_sk" "$(wall_s render_skeleton)")
    floor_ms=$(min_of "$floor_ms" "$("$BUILD/png_floor" --input "$OUT/png" --output "$OUT/png-floor" --threads "$THREADS" --level 1 | field ms_per_frame)")
    out=$(cairo_run --output "$OUT/cairo-1" --png libpng --level 1 --filter none)
    cairo1_ms=$(min_of "$cairo1_ms" "$(echo "$out" | field ms_per_frame)")
    draw_ms=$(min_of "$draw_ms" "$(echo "$out" | field draw_ms_per_frame)")
  done
  render_ms=$(ms_per_frame "$s" "$FRAMES"); skeleton_ms=$(ms_per_frame "$s_sk" "$FRAMES"); floor_ms=$(awk -v v="$floor_ms" 'BEGIN { printf "%.3f", v }')
  cairo1_ms=$(awk -v v="$cairo1_ms" 'BEGIN { printf "%.3f", v }'); draw_ms=$(awk -v v="$draw_ms" 'BEGIN { printf "%.3f", v }')
  echo "-- equal PNG settings: zlib level 1, no row filter, 8-bit RGB (dogwalk's default)"
  line "dogwalk render (whole process)" "$render_ms ms  (hull style, the default; load $l)"
  line "dogwalk render --style skeleton" "$skeleton_ms ms"
  line "png_floor (libpng level 1, no filter)" "$floor_ms ms  (alternating with the render)"
  line "cairo_baseline --png libpng (level 1, none)" "$cairo1_ms ms  (draw alone $draw_ms ms of thread time)"
  r=$(ratio "$render_ms" "$floor_ms"); line "render / floor" "$r   target < 1 (issue 18)  $(verdict "$r" '<' 1)"
  figure png-floor "whole dogwalk render, start-up included / png_floor, encodes alone (render $render_ms ms, floor $floor_ms ms)" "**$r**" "< 1 ($(verdict "$r" '<' 1))" "$l"
  r=$(ratio "$skeleton_ms" "$floor_ms"); line "render --style skeleton / floor" "$r"
  figure png-floor-skeleton "whole dogwalk render --style skeleton / png_floor of the hull frames (skeleton $skeleton_ms ms, floor $floor_ms ms)" "**$r**" "" "$l"
  r=$(ratio "$cairo1_ms" "$skeleton_ms"); line "cairo / render --style skeleton (speed-up, equal settings)" "$r   target >= 2     $(verdict "$r" '>=' 2)"
  figure cairo-equal "Cairo / dogwalk --style skeleton (the same stick figure) at equal PNG settings, level 1, no filter (Cairo $cairo1_ms ms, of which drawing $draw_ms ms of thread time; dogwalk $skeleton_ms ms)" "**${r}x**" ">= 2 ($(verdict "$r" '>=' 2))" "$l"

  # Cairo's own settings: cairo_surface_write_to_png keeps libpng's defaults,
  # level 6 with adaptive row filters. dogwalk has no row filters, so the
  # closest it comes is --png-compression 6 (level 6, no filter); the third
  # run, Cairo through plain libpng at level 6 without filters, is dogwalk's
  # setting exactly and shows what the filters cost.
  render_png6() { "$DW" render "$SCENE" "${SEL[@]}" --style skeleton --png-compression 6 --output "$OUT/png-6/bench.####.png" --overwrite --quiet --threads "$THREADS"; }
  render_png6
  l=$(load); s6=""; cairo_ms=""; cairo6_ms=""
  for _ in $(seq "$REPEAT"); do
    s6=$(min_of "$s6" "$(wall_s render_png6)")
    cairo_ms=$(min_of "$cairo_ms" "$(cairo_run --output "$OUT/cairo" | field ms_per_frame)")
    cairo6_ms=$(min_of "$cairo6_ms" "$(cairo_run --output "$OUT/cairo-6" --png libpng --level 6 --filter none | field ms_per_frame)")
  done
  render6_ms=$(ms_per_frame "$s6" "$FRAMES")
  cairo_ms=$(awk -v v="$cairo_ms" 'BEGIN { printf "%.3f", v }'); cairo6_ms=$(awk -v v="$cairo6_ms" 'BEGIN { printf "%.3f", v }')
  echo "-- Cairo's own PNG settings: cairo_surface_write_to_png, zlib level 6 with adaptive row filters"
  line "dogwalk render --style skeleton --png-compression 6" "$render6_ms ms  (level 6, no row filter; load $l)"
  line "cairo_baseline (write_to_png)" "$cairo_ms ms  (level 6, adaptive filters)"
  line "cairo_baseline --png libpng (level 6, none)" "$cairo6_ms ms  (dogwalk's level-6 settings)"
  r=$(ratio "$cairo_ms" "$render6_ms"); line "cairo write_to_png / render level 6" "$r   (filters differ: adaptive against none)"
  figure cairo-own "Cairo with cairo_surface_write_to_png (level 6, adaptive filters: $cairo_ms ms) / dogwalk --png-compression 6 (level 6, no filter: $render6_ms ms)" "**${r}x**" "" "$l"
  r6=$(ratio "$cairo6_ms" "$render6_ms"); line "cairo libpng level 6 / render level 6" "$r6   (equal settings at level 6)"
  figure cairo-6 "Cairo through libpng at level 6, no filter ($cairo6_ms ms) / dogwalk --png-compression 6 ($render6_ms ms): equal settings at level 6" "**${r6}x**" "" "$l"
  b=$(bytes_per_frame "$OUT/png" "$FRAMES")/$(bytes_per_frame "$OUT/png-floor" "$FRAMES")/$(bytes_per_frame "$OUT/cairo-1" "$FRAMES")
  line "bytes/frame, level 1: dogwalk/floor/cairo" "${b//\// \/ }"
  figure png-bytes-1 "bytes per frame at level 1, no filter: dogwalk / png_floor / Cairo" "${b//\// \/ }" "" ""
  b=$(bytes_per_frame "$OUT/png-6" "$FRAMES")/$(bytes_per_frame "$OUT/cairo-6" "$FRAMES")/$(bytes_per_frame "$OUT/cairo" "$FRAMES")
  line "bytes/frame, level 6: dogwalk/cairo/cairo's own" "${b//\// \/ }  (no filter / no filter / adaptive)"
  figure png-bytes-6 "bytes per frame at level 6: dogwalk / Cairo without filters / Cairo's write_to_png with adaptive filters" "${b//\// \/ }" "" ""
fi

if [[ " $SECTIONS " == *" pnglevels "* ]]; then
  echo; echo "== PNG levels: dogwalk against libpng at the same level (frames 0-$((LEVEL_FRAMES - 1)), no filter)"
  figures_section "PNG levels, dogwalk against libpng at the same level, no row filter (frames 0-$((LEVEL_FRAMES - 1)), $THREADS threads)" pnglevels
  printf '%-6s %16s %16s %10s %14s %14s %10s\n' level "dogwalk ms" "libpng ms" "time" "dogwalk B" "libpng B" "size"
  for level in 1 6 9; do
    l=$(load)
    rm -rf "$OUT/pl-$level" "$OUT/pl-floor-$level"
    run_pl() { "$DW" render "$SCENE" --frames "0-$((LEVEL_FRAMES - 1))" --png-compression "$level" --output "$OUT/pl-$level/c.####.png" --overwrite --quiet --threads "$THREADS"; }
    run_pl
    s=""; f=""
    for _ in $(seq "$REPEAT"); do
      s=$(min_of "$s" "$(wall_s run_pl)")
      f=$(min_of "$f" "$("$BUILD/png_floor" --input "$OUT/pl-$level" --output "$OUT/pl-floor-$level" --threads "$THREADS" --level "$level" | field ms_per_frame)")
    done
    dms=$(ms_per_frame "$s" "$LEVEL_FRAMES"); f=$(awk -v v="$f" 'BEGIN { printf "%.3f", v }')
    db=$(bytes_per_frame "$OUT/pl-$level" "$LEVEL_FRAMES"); fb=$(bytes_per_frame "$OUT/pl-floor-$level" "$LEVEL_FRAMES")
    printf '%-6s %16s %16s %10s %14s %14s %10s\n' "$level" "$dms" "$f" "$(ratio "$dms" "$f")" "$db" "$fb" "$(ratio "$db" "$fb")"
    figure "pnglevel-$level" "level $level: whole dogwalk render / libpng encodes alone, ms per frame; bytes per frame dogwalk / libpng" "$dms / $f ms ($(ratio "$dms" "$f")); $db / $fb B ($(ratio "$db" "$fb"))" "time < 1, size <= 1 ($(verdict "$(ratio "$dms" "$f")" '<' 1), $(verdict "$(ratio "$db" "$fb")" '<=' 1))" "$l"
  done
fi

if [[ " $SECTIONS " == *" exr "* ]]; then
  echo; echo "== EXR 1280x720, half RGBA + Z, zip (ms per frame of wall time)"
  figures_section "EXR 1280x720, half RGBA + Z, zip, $THREADS threads, ms per frame of wall time" exr
  rm -rf "$OUT/exr" "$OUT/exr-floor"
  render_exr() { "$DW" render "$SCENE" "${SEL[@]}" --format exr --output "$OUT/exr/bench.####.exr" --overwrite --quiet --threads "$THREADS"; }
  render_exr
  l=$(load); s=""; exr_floor_ms=""; openexr_ms=""
  for _ in $(seq "$REPEAT"); do
    s=$(min_of "$s" "$(wall_s render_exr)")
    openexr_ms=$(min_of "$openexr_ms" "$("$BUILD/openexr_floor" --input "$OUT/exr" --output "$OUT/openexr-floor" --threads "$THREADS" | field ms_per_frame)")
    exr_floor_ms=$(min_of "$exr_floor_ms" "$("$BUILD/exr_floor" --input "$OUT/exr" --output "$OUT/exr-floor" --threads "$THREADS" ${EXR_FLOOR_FLAGS:-} | field ms_per_frame)")
  done
  exr_ms=$(ms_per_frame "$s" "$FRAMES"); exr_floor_ms=$(awk -v v="$exr_floor_ms" 'BEGIN { printf "%.3f", v }')
  openexr_ms=$(awk -v v="$openexr_ms" 'BEGIN { printf "%.3f", v }')
  line "dogwalk render --format exr" "$exr_ms ms  (load $l)"
  line "openexr_floor (OpenEXR write of the same pixels)" "$openexr_ms ms  (alternating with the render)"
  line "exr_floor (OIIO write of the same pixels)" "$exr_floor_ms ms"
  r=$(ratio "$exr_ms" "$openexr_ms"); line "render / OpenEXR alone" "$r   target <= 1  $(verdict "$r" '<=' 1)"
  figure exr-openexr "whole dogwalk render --format exr / openexr_floor, writes alone (render $exr_ms ms, OpenEXR alone $openexr_ms ms)" "**$r**" "<= 1 ($(verdict "$r" '<=' 1))" "$l"
  r=$(ratio "$exr_ms" "$exr_floor_ms"); line "render / OIIO alone" "$r   target <= 1.25  $(verdict "$r" '<=' 1.25)"
  figure exr-floor "dogwalk render --format exr / exr_floor, OIIO writing the same pixels (render $exr_ms ms, OIIO alone $exr_floor_ms ms)" "**$r**" "<= 1.25 ($(verdict "$r" '<=' 1.25))" "$l"
  l=$(load); v=$(best_field ms_per_frame "$BUILD/exr_floor" --input "$OUT/exr" --output "$OUT/exr-floor" --threads "$THREADS" --exr-threads -1)
  line "(exr_floor without OpenEXR's pool, exr_threads -1)" "$v ms  (load $l)"
  figure exr-no-pool "exr_floor without OpenEXR's pool (exr_threads -1), ms per frame" "$v" "" "$l"
fi

if [[ " $SECTIONS " == *" exrcomp "* ]]; then
  echo; echo "== EXR compression (--exr-compression; whole render against OpenEXR alone writing the same pixels)"
  figures_section "EXR compression (--exr-compression), $THREADS threads: whole render / openexr_floor, ms and bytes per frame" exrcomp
  printf '%-10s %-6s %7s %12s %14s %8s %14s\n' size method frames "dogwalk ms" "OpenEXR ms" ratio "bytes/frame"
  # exr_case SIZE METHOD FRAMES: one row.
  exr_case() {
    local size=$1 method=$2 n=$3 l s f dms b
    l=$(load); rm -rf "$OUT/ec" "$OUT/ec-floor"
    run_ec() { "$DW" render "$SCENE" --frames "0-$((n - 1))" --size "$size" --format exr --exr-compression "$method" --output "$OUT/ec/c.####.exr" --overwrite --quiet --threads "$THREADS"; }
    run_ec
    s=""; f=""
    for _ in $(seq "$REPEAT"); do
      s=$(min_of "$s" "$(wall_s run_ec)")
      f=$(min_of "$f" "$("$BUILD/openexr_floor" --input "$OUT/ec" --output "$OUT/ec-floor" --threads "$THREADS" | field ms_per_frame)")
    done
    dms=$(ms_per_frame "$s" "$n"); f=$(awk -v v="$f" 'BEGIN { printf "%.3f", v }')
    b=$(( $(du -cb "$OUT/ec"/*.exr | tail -1 | cut -f1) / n ))
    printf '%-10s %-6s %7s %12s %14s %8s %14s\n' "$size" "$method" "$n" "$dms" "$f" "$(ratio "$dms" "$f")" "$b"
    figure "exr-$method${4:-}" "$size --exr-compression $method, $n frames: whole render / OpenEXR alone, ms per frame; bytes per frame" "$dms / $f ms ($(ratio "$dms" "$f")); $b B" "<= 1 ($(verdict "$(ratio "$dms" "$f")" '<=' 1))" "$l"
  }
  # Every method at each size (issue 18); fewer frames at the larger sizes,
  # so each size takes about as long. EXR_SIZES and EXR_METHODS pick some.
  for size in ${EXR_SIZES:-1280x720 1920x1080 3840x2160}; do
    case $size in
      1280x720) n=$LEVEL_FRAMES; id_suffix="" ;;
      1920x1080) n=$(( LEVEL_FRAMES < 30 ? LEVEL_FRAMES : 30 )); id_suffix=-1080p ;;
      3840x2160) n=$(( LEVEL_FRAMES < 10 ? LEVEL_FRAMES : 10 )); id_suffix=-4k ;;
      *) n=$(( LEVEL_FRAMES < 10 ? LEVEL_FRAMES : 10 )); id_suffix=-$size ;;
    esac
    for method in ${EXR_METHODS:-none rle zips zip piz pxr24 b44 b44a dwaa dwab}; do
      exr_case "$size" "$method" "$n" "$id_suffix"
    done
  done
fi

if [[ " $SECTIONS " == *" scaling "* ]]; then
  echo; echo "== Scaling (PNG 1280x720, whole process)"
  figures_section "Scaling (PNG 1280x720, whole process)" scaling
  l=$(load); s1=""; s2=""
  for _ in $(seq "$REPEAT"); do  # alternating, like the PNG section
    s1=$(min_of "$s1" "$(wall_s render_png 1)")
    s2=$(min_of "$s2" "$(wall_s render_png 2)")
  done
  line "1 thread" "$(ms_per_frame "$s1" "$FRAMES") ms per frame  (load $l)"
  line "2 threads" "$(ms_per_frame "$s2" "$FRAMES") ms per frame"
  r=$(ratio "$s1" "$s2"); line "speed-up 2 threads / 1" "$r   target >= 1.8   $(verdict "$r" '>=' 1.8)"
  figure scaling "2 threads against 1 ($(ms_per_frame "$s1" "$FRAMES") -> $(ms_per_frame "$s2" "$FRAMES") ms per frame of a whole $FRAMES-frame render)" "**$r**" ">= 1.8 ($(verdict "$r" '>=' 1.8))" "$l"
fi

if [[ " $SECTIONS " == *" memory "* ]]; then
  echo; echo "== Peak resident memory (the same $MEM_FRAMES frames of a 1-minute and a 60-minute script)"
  figures_section "Peak resident memory, $THREADS threads (the same $MEM_FRAMES frames of a 1-minute and a 60-minute script)" memory
  rss_mb() {  # rss_mb NAME ARGS...: runs dogwalk render under /usr/bin/time -v, prints MB
    local name=$1; shift
    rm -rf "$OUT/mem-$name"
    /usr/bin/time -v -o "$OUT/mem-$name.time" "$DW" render "$@" --frames "0-$((${RSS_FRAMES:-$MEM_FRAMES} - 1))" --quiet --threads "$THREADS" >/dev/null
    awk '/Maximum resident set size/ { printf "%.1f", $NF / 1024 }' "$OUT/mem-$name.time"
  }
  /usr/bin/time -v -o "$OUT/mem-check.time" "$DW" check scenes/bench-60min.txt >/dev/null
  v=$(awk '/Maximum resident set size/ { printf "%.1f", $NF / 1024 }' "$OUT/mem-check.time")
  line "no frames (dogwalk check: libraries, dog, timeline)" "$v MiB"
  figure rss-check "peak RSS with no frame (dogwalk check of the 60-minute script: libraries, dog, timeline)" "$v MiB" "" "$(load)"
  for size in 1280x720 1920x1080; do
    for fmt in png exr; do
      l=$(load)
      a=$(rss_mb "1min-$size-$fmt" scenes/bench-1min.txt --size "$size" --format "$fmt" --output "$OUT/mem-1min-$size-$fmt/m.####.$fmt")
      b=$(rss_mb "60min-$size-$fmt" scenes/bench-60min.txt --size "$size" --format "$fmt" --output "$OUT/mem-60min-$size-$fmt/m.####.$fmt")
      g=$(awk -v a="$a" -v b="$b" 'BEGIN { printf "%+.1f", 100 * (b - a) / a }')
      line "$size $fmt: 1 min / 60 min" "$a MiB / $b MiB  ($g %, target within 10 %: $(verdict "${g#[+-]}" '<=' 10))  (load $l)"
      figure "rss-$size-$fmt" "peak RSS $size $fmt: 1-minute / 60-minute script (difference)" "$a / $b MiB ($g %)" "within 10 % ($(verdict "${g#[+-]}" '<=' 10))" "$l"
      if [ "$size" = 1920x1080 ]; then
        peak=$(awk -v a="$a" -v b="$b" 'BEGIN { print (a > b ? a : b) }')
        if [ "$fmt" = png ]; then cap_mb=80; else cap_mb=100; fi   # issue 18
        cap=$(awk -v m="$cap_mb" 'BEGIN { printf "%.1f", m * 1e6 / 1048576 }')
        line "$size $fmt: peak of both" "$peak MiB  target < $cap_mb MB (= $cap MiB)  $(verdict "$peak" '<' "$cap")"
        figure "rss-peak-$fmt" "peak RSS at $size $fmt, $THREADS threads, the larger of both scripts" "**$peak MiB**" "< $cap_mb MB = $cap MiB ($(verdict "$peak" '<' "$cap"))" "$l"
      fi
    done
  done
  # 4K: the frame's rows for libdeflate and the EXR blocks grow with the size
  # (docs/performance.md, "Memory"); 30 frames of the 1-minute script.
  for fmt in png exr; do
    l=$(load)
    v=$(RSS_FRAMES=$(( MEM_FRAMES < 30 ? MEM_FRAMES : 30 )) rss_mb "1min-4k-$fmt" scenes/bench-1min.txt --size 3840x2160 --format "$fmt" --output "$OUT/mem-1min-4k-$fmt/m.####.$fmt")
    line "3840x2160 $fmt: peak, 30 frames" "$v MiB  (load $l)"
    figure "rss-4k-$fmt" "peak RSS at 3840x2160 $fmt, $THREADS threads, 30 frames of the 1-minute script" "$v MiB" "" "$l"
  done
fi

if [[ " $SECTIONS " == *" eval "* ]]; then
  # Not written to FIGURES: scripts/bench-google.sh is the source of these two
  # figures in docs/figures.md (the same benchmarks, with the others).
  echo; echo "== Evaluation (one core; Google Benchmark items_per_second)"
  ips() { "$@" --benchmark_format=csv 2>/dev/null | awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i == "items_per_second") c = i } NR > 1 { printf "%.0f", $c }'; }
  l=$(load)
  pose=$(ips "$BUILD/pose_bench" --benchmark_filter='BM_PoseEvaluate$' --benchmark_min_time=0.5)
  gait=$(ips "$BUILD/gait_bench" --benchmark_filter='BM_GaitAt/3600$' --benchmark_min_time=0.5)
  line "pose (gait lookup, curves, IK, trunk, FK)" "$pose frames/s   target >= 200000  $(verdict "$pose" '>=' 200000)  (load $l)"
  line "gait alone (GaitTimeline::At, 1 h script)" "$gait frames/s   target >= 200000  $(verdict "$gait" '>=' 200000)"
fi

if [[ " $SECTIONS " == *" compression "* ]]; then
  echo; echo "== PNG compression (--png-compression; frames 0-$((LEVEL_FRAMES - 1)), $THREADS threads, whole process)"
  figures_section "PNG compression (--png-compression; frames 0-$((LEVEL_FRAMES - 1)) of the bench scene, $THREADS threads, whole process)" compression
  l=$(load)
  declare -A level_ms level_bytes
  for level in 0 1 3 6 9; do
    rm -rf "$OUT/level-$level"
    run_level() { "$DW" render "$SCENE" --frames "0-$((LEVEL_FRAMES - 1))" --png-compression "$level" --output "$OUT/level-$level/c.####.png" --overwrite --quiet --threads "$THREADS"; }
    run_level
    level_ms[$level]=$(ms_per_frame "$(best_wall_s run_level)" "$LEVEL_FRAMES")
    level_bytes[$level]=$(( $(du -cb "$OUT/level-$level"/*.png | tail -1 | cut -f1) / LEVEL_FRAMES ))
  done
  printf '%-6s %13s %16s %12s %12s\n' level "ms per frame" "bytes per frame" "time vs 1" "size vs 1"
  for level in 0 1 3 6 9; do
    printf '%-6s %13s %16s %12s %12s\n' "$level" "${level_ms[$level]}" "${level_bytes[$level]}" \
      "$(ratio "${level_ms[$level]}" "${level_ms[1]}")" "$(ratio "${level_bytes[$level]}" "${level_bytes[1]}")"
    figure "level-$level" "--png-compression $level: ms per frame, bytes per frame (time, size against level 1)" \
      "${level_ms[$level]} ms, ${level_bytes[$level]} B ($(ratio "${level_ms[$level]}" "${level_ms[1]}"), $(ratio "${level_bytes[$level]}" "${level_bytes[1]}"))" "" "$l"
  done
  echo "(load $(load))"
fi
echo; echo "load at the end: $(cut -d' ' -f1-3 /proc/loadavg)"
