#!/usr/bin/env bash
# Assembles a folder of dogwalk PNG frames (NAME.0000.png, NAME.0001.png, ...)
# into an H.264 MP4 that plays everywhere (yuv420p, even size, faststart),
# converted with the BT.709 matrix and tagged BT.709, TV range.
#
#   scripts/make-video.sh FRAME_FOLDER [OUTPUT.mp4] [--fps N | --script FILE] [--overwrite]
#
# FRAME_FOLDER  holds one numbered PNG sequence (e.g. out/demo from `dogwalk render`)
# OUTPUT.mp4    default: FRAME_FOLDER.mp4 (out/demo -> out/demo.mp4)
# --fps N       frames per second of the render (default 30, the script default)
# --script FILE take the fps from the speed script the frames were rendered from
#               (`dogwalk check FILE`; dogwalk from $DOGWALK, build/, or PATH)
# --overwrite   replace OUTPUT.mp4 if it exists (otherwise that is an error)
#
# The first frame on disk becomes the video's start (-start_number), so a
# render of --frames 120-239 makes a 4 s video. Frames must be contiguous:
# a gap (a frame not rendered yet) is an error naming the first missing file.
# Odd widths or heights are padded by one pixel of the frame's edge colour,
# because yuv420p needs even sizes. Exit codes: 0 ok, 1 usage, 2 bad frames,
# 3 ffmpeg failed.
set -euo pipefail

usage() { sed -n '2,22p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 1; }

folder="" output="" fps=30 overwrite=0 script=""
while [[ $# -gt 0 ]]; do
  case "$1" in
    --fps) [[ $# -ge 2 ]] || usage; fps="$2"; shift 2 ;;
    --fps=*) fps="${1#--fps=}"; shift ;;
    --script) [[ $# -ge 2 ]] || usage; script="$2"; shift 2 ;;
    --script=*) script="${1#--script=}"; shift ;;
    --overwrite) overwrite=1; shift ;;
    -h|--help) usage ;;
    -*) echo "make-video.sh: unknown option $1" >&2; usage ;;
    *) if [[ -z "$folder" ]]; then folder="$1"; elif [[ -z "$output" ]]; then output="$1"; else usage; fi; shift ;;
  esac
done
[[ -n "$folder" ]] || usage
if [[ -n "$script" ]]; then
  dogwalk="${DOGWALK:-}"
  if [[ -z "$dogwalk" ]]; then
    here="$(cd "$(dirname "$0")/.." && pwd)"
    if [[ -x "$here/build/dogwalk" ]]; then dogwalk="$here/build/dogwalk"; else dogwalk=dogwalk; fi
  fi
  summary=$("$dogwalk" check "$script") || { echo "make-video.sh: cannot read the fps of $script (dogwalk check failed)" >&2; exit 2; }
  fps=$(awk '$1 == "fps" { print $2; exit }' <<< "$summary")
  [[ -n "$fps" ]] || { echo "make-video.sh: dogwalk check $script printed no fps" >&2; exit 2; }
fi
if ! [[ "$fps" =~ ^[0-9]+([.][0-9]+)?(/[0-9]+)?$ ]] || [[ "$fps" =~ ^0+([.]0*)?$ ]]; then
  echo "make-video.sh: --fps '$fps' is not a frame rate; expected a number above 0 such as 30 or 30000/1001" >&2
  exit 1
fi
folder="${folder%/}"
[[ -d "$folder" ]] || { echo "make-video.sh: $folder is not a folder" >&2; exit 2; }
[[ -n "$output" ]] || output="$folder.mp4"
if [[ -e "$output" && $overwrite -eq 0 ]]; then
  echo "make-video.sh: $output exists; pass --overwrite to replace it" >&2
  exit 1
fi
command -v ffmpeg > /dev/null || { echo "make-video.sh: ffmpeg not found (scripts/setup.sh installs it)" >&2; exit 3; }

# The sequence: PREFIX DIGITS .png, numbers possibly longer than the padding.
shopt -s nullglob
files=("$folder"/*.png)
[[ ${#files[@]} -gt 0 ]] || { echo "make-video.sh: no PNG frames in $folder" >&2; exit 2; }
prefix="" pad=0 first="" last=""
for f in "${files[@]}"; do
  name="${f##*/}"
  if ! [[ "$name" =~ ^(.*[^0-9])?([0-9]+)\.png$ ]]; then
    echo "make-video.sh: $f has no frame number before .png" >&2; exit 2
  fi
  p="${BASH_REMATCH[1]}" digits="${BASH_REMATCH[2]}" n=$((10#${BASH_REMATCH[2]}))
  if [[ -z "$first" ]]; then
    prefix="$p" pad=${#digits} first=$n last=$n
  elif [[ "$p" != "$prefix" ]]; then
    echo "make-video.sh: $folder holds more than one sequence ('$prefix' and '$p'); give a folder with one" >&2; exit 2
  else
    (( n < first )) && first=$n
    (( n > last )) && last=$n
    (( ${#digits} < pad )) && pad=${#digits}
  fi
done
count=${#files[@]}
if (( count != last - first + 1 )); then
  for ((n = first; n <= last; n++)); do
    f=$(printf "%s/%s%0${pad}d.png" "$folder" "$prefix" "$n")
    [[ -e "$f" ]] || { echo "make-video.sh: frame $f is missing ($count frames for $first..$last); render it first" >&2; exit 2; }
  done
fi

pattern="$folder/${prefix//%/%%}%0${pad}d.png"
if ! ffmpeg -hide_banner -loglevel error -nostdin -y \
    -framerate "$fps" -start_number "$first" -i "$pattern" \
    -vf "pad=ceil(iw/2)*2:ceil(ih/2)*2:0:0:color=0xEBE8E2,scale=out_color_matrix=bt709:out_range=tv,format=yuv420p" \
    -c:v libx264 -preset medium -crf 18 -pix_fmt yuv420p \
    -colorspace bt709 -color_primaries bt709 -color_trc bt709 -color_range tv \
    -movflags +faststart \
    "$output"; then
  echo "make-video.sh: ffmpeg failed making $output" >&2
  exit 3
fi
echo "make-video.sh: $output: $count frames from $first at $fps fps" >&2
