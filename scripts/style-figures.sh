#!/usr/bin/env bash
# Regenerates the frame figures in docs/figures/ from the current build: the
# README's and docs/render.md's demo frames, the style table of docs/render.md
# (each style, side and three-quarter, at walk, trot and gallop), the styles
# side by side, and docs/motion.md's contact sheets. Look at every figure
# before committing: a figure is a claim about what the product draws.
#
#   scripts/style-figures.sh [BUILD_DIR]     (default: build)
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
dogwalk="$build/dogwalk"
fig=docs/figures
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
command -v oiiotool >/dev/null || { echo "style-figures.sh: oiiotool is missing (scripts/setup.sh installs openimageio-tools)" >&2; exit 1; }

render() {  # render OUT FRAME [options...]: one demo frame to OUT
  local out="$1" frame="$2"; shift 2
  "$dogwalk" render scenes/demo.txt --frames "$frame" --output "$tmp/one.####.png" \
    --overwrite --quiet "$@"
  mv "$tmp/one.$(printf %04d "$frame").png" "$out"
}

# The front page and docs/render.md's first figures.
render "$fig/render-demo-trot.png" 225 --hud
render "$fig/render-demo-gallop-three-quarter.png" 330 --camera three-quarter

# Each style from the side and the three-quarter camera, walk / trot / gallop.
for style in hull skeleton both; do
  for gait in walk:150 trot:225 gallop:320; do
    name="${gait%%:*}" frame="${gait##*:}"
    render "$fig/style-$style-$name.png" "$frame" --size 480x270 --style "$style"
    render "$fig/style-$style-$name-three-quarter.png" "$frame" --size 480x270 \
      --style "$style" --camera three-quarter
  done
done
# The three styles side by side (README, docs/render.md).
oiiotool "$fig/style-hull-trot.png" "$fig/style-skeleton-trot.png" "$fig/style-both-trot.png" \
  --mosaic 3x1 -o "$fig/styles-trot.png"

# docs/motion.md's contact sheets: one trot cycle (2.4 m/s) and one gallop
# cycle (6.5 m/s) every 1/20 s.
for sheet in trot:420-441:3 gallop:630-651:3; do
  name="${sheet%%:*}" frames="${sheet#*:}"
  for camera in follow three-quarter; do
    rm -f "$tmp"/cs.*.png
    "$dogwalk" render scenes/demo.txt --fps 60 --frames "$frames" --size 400x225 \
      --camera "$camera" --output "$tmp/cs.####.png" --overwrite --quiet
    suffix=""; [[ "$camera" == follow ]] || suffix="-$camera"
    oiiotool "$tmp"/cs.*.png --mosaic 4x2 -o "$fig/contact-$name$suffix.png"
  done
done
echo "style-figures.sh: figures regenerated in $fig; look at each before committing" >&2
