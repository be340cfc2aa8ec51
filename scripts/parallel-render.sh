#!/usr/bin/env bash
# Renders a dogwalk script as chunks of frames run by GNU parallel, on this
# machine or over ssh on several that share OUTDIR (docs/scale-out.md, "GNU
# parallel"), then checks that every frame is on disk.
#
#   scripts/parallel-render.sh SCRIPT OUTDIR [OPTIONS] [-- RENDER OPTIONS]
#
# Frames go to OUTDIR/NAME.0000.png ... (NAME: the script's file name without
# its extension). Each chunk is one `dogwalk render --frames A-B --skip-existing`;
# the last chunk's end may pass the script's end (dogwalk clamps it). Running
# the same command again after a failure renders only what is missing.
#
#   --chunk N          frames per chunk (default 100)
#   --jobs N           chunks at once on each machine (default: cores / threads)
#   --threads N        threads of each chunk (default 1)
#   --sshlogin LIST    run chunks on these machines too (parallel's --sshlogin,
#                      e.g. ':,node1,node2'; ':' is this one); SCRIPT, OUTDIR and
#                      dogwalk must be at the same paths there
#   --dogwalk PATH     the dogwalk to run (default: dogwalk on PATH)
#
# RENDER OPTIONS after `--` go to every `dogwalk render`: --size, --camera,
# --format, --hud, --png-compression, --line-width.
# A script `dogwalk check` refuses is refused with check's message and exit
# code before anything runs; so is a bad render option (frame 0 is rendered
# into a temporary folder first). Exit codes: 0 every frame is there, 1 usage,
# 2 bad script or options (dogwalk's code), 4 a chunk failed or a frame is missing.
set -euo pipefail

me=parallel-render.sh
usage() { awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$0" >&2; exit 1; }
die() { echo "$me: $1" >&2; exit "${2:-1}"; }

script="" outdir="" chunk=100 jobs="" threads=1 sshlogin="" dogwalk=""
render_args=()
need() { [[ $# -ge 2 && -n "$2" ]] || die "$1 needs a value"; }
while [[ $# -gt 0 ]]; do
  case "$1" in
    --chunk) need "$@"; chunk="$2"; shift 2 ;;
    --jobs) need "$@"; jobs="$2"; shift 2 ;;
    --threads) need "$@"; threads="$2"; shift 2 ;;
    --sshlogin) need "$@"; sshlogin="$2"; shift 2 ;;
    --dogwalk) need "$@"; dogwalk="$2"; shift 2 ;;
    -h|--help) usage ;;
    --) shift; render_args=("$@"); break ;;
    -*) echo "$me: unknown option $1" >&2; usage ;;
    *) if [[ -z "$script" ]]; then script="$1"; elif [[ -z "$outdir" ]]; then outdir="$1"; else usage; fi; shift ;;
  esac
done
[[ -n "$script" && -n "$outdir" ]] || usage
positive() { [[ "$2" =~ ^[1-9][0-9]{0,8}$ ]] || die "$1 '$2' is not a whole number of at least 1"; }
positive --chunk "$chunk"
positive --threads "$threads"
if [[ -z "$jobs" ]]; then
  jobs=$(( $(nproc) / threads ))
  (( jobs >= 1 )) || jobs=1
fi
positive --jobs "$jobs"
for a in "${render_args[@]}"; do
  case "$a" in
    --frames*|--output*|-o|--fps*|--threads*|--skip-existing|--overwrite|--quiet|--progress*)
      die "$a is set by $me for each chunk; give only --size, --camera, --format, --hud, --png-compression or --line-width after --" ;;
  esac
done
command -v parallel > /dev/null || die "GNU parallel not found (scripts/setup.sh installs it)"
source "$(dirname "${BASH_SOURCE[0]}")/farm-preflight.sh"

mkdir -p "$outdir"
outdir=$(cd "$outdir" && pwd)
name=$(basename "$script"); name=${name%.*}
pattern="$outdir/$name.%04d.$format"

# One line per chunk, "A-B"; -q quotes every argument for the shell parallel
# runs each command in (here and over ssh), so paths may hold spaces.
remote=()
[[ -z "$sshlogin" ]] || remote=(--sshlogin "$sshlogin")
chunks=$(( (frames + chunk - 1) / chunk ))
echo "$me: $frames frames in $chunks chunks of $chunk, $jobs at a time, $threads threads each" >&2
set +e
for ((first = 0; first < frames; first += chunk)); do echo "$first-$((first + chunk - 1))"; done |
  parallel --will-cite -q -j "$jobs" --halt soon,fail=1 --tag "${remote[@]}" \
    "$dogwalk" render "$script" --frames {} --threads "$threads" --skip-existing \
    --progress none --output "$pattern" "${render_args[@]}"
failed=$?
set -e
if [[ $failed -ne 0 ]]; then
  die "a chunk failed (parallel exit $failed; its output is above); run the same command again to render what is missing" 4
fi
for ((k = 0; k < frames; k++)); do
  printf -v f "$pattern" "$k"  # no subshell: a long script has 100,000s of frames
  [[ -f "$f" ]] || die "frame $f is missing after every chunk succeeded" 4
done
echo "$me: all $frames frames are in $outdir" >&2
