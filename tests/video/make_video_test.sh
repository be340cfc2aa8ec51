#!/usr/bin/env bash
# scripts/make-video.sh and the README's plain ffmpeg line on a 10-frame
# render that starts past frame 0 at 24 fps: the MP4s must be yuv420p, 24 fps,
# 10 frames, tagged BT.709 / TV range.
#   tests/video/make_video_test.sh DOGWALK SOURCE_DIR
set -euo pipefail
dogwalk="$1" src="$2"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "make_video_test: $*" >&2; exit 1; }

printf 'duration 2\nfps 24\nsize 160x90\n0 0\n0.5 1\n2 1\n' > "$tmp/s.txt"
"$dogwalk" render "$tmp/s.txt" --frames 7-16 --output "$tmp/f/s.####.png" --quiet

check() {  # check FILE: ffprobe's view of the first video stream
  local got
  got=$(ffprobe -v error -select_streams v:0 -count_frames \
        -show_entries stream=pix_fmt,r_frame_rate,nb_read_frames,color_space,color_transfer,color_primaries,color_range \
        -of default=noprint_wrappers=1 "$1")
  for want in pix_fmt=yuv420p r_frame_rate=24/1 nb_read_frames=10 color_space=bt709 \
              color_transfer=bt709 color_primaries=bt709 color_range=tv; do
    grep -qx "$want" <<< "$got" || fail "$1: expected $want, ffprobe says: $(tr '\n' ' ' <<< "$got")"
  done
}

DOGWALK="$dogwalk" "$src/scripts/make-video.sh" "$tmp/f" "$tmp/a.mp4" --script "$tmp/s.txt" 2> "$tmp/log" \
  || fail "make-video.sh failed: $(cat "$tmp/log")"
check "$tmp/a.mp4"
# A second run refuses the existing video.
if "$src/scripts/make-video.sh" "$tmp/f" "$tmp/a.mp4" --fps 24 2> "$tmp/log"; then fail "existing output not refused"; fi
grep -q "exists; pass --overwrite" "$tmp/log" || fail "unexpected message: $(cat "$tmp/log")"

# The README's plain ffmpeg line, with this render's fps, first frame and paths.
line=$(grep -m1 '^ffmpeg -framerate' "$src/README.md") || fail "README.md has no plain ffmpeg line"
line=${line//-framerate 30/-framerate 24}
line=${line//-start_number 0/-start_number 7}
line=${line//out\/demo\/demo.%04d.png/$tmp/f/s.%04d.png}
line=${line//out\/demo.mp4/$tmp/b.mp4}
[[ "$line" == *"$tmp/b.mp4"* ]] || fail "README line not in the expected form: $line"
(eval "${line/ffmpeg /ffmpeg -nostdin -loglevel error }") || fail "README line failed: $line"
check "$tmp/b.mp4"
echo "make_video_test: ok"
