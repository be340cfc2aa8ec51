#!/usr/bin/env bash
# Regenerates the frame figures in docs/figures/ from the current build: the
# README's and docs/render.md's demo frames, the style table of docs/render.md
# (each style, side, front and three-quarter, at walk, trot and gallop), the
# styles side by side, docs/motion.md's anatomy figure (every joint named, from
# the skeleton: it follows any change to the joints) and contact sheets, and
# docs/gait.md's footfall diagram. Look at every figure before committing: a
# figure is a claim about what the product draws.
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

# Each style from the side, front and three-quarter cameras, walk / trot / gallop.
for style in hull skeleton both; do
  for gait in walk:150 trot:225 gallop:320; do
    name="${gait%%:*}" frame="${gait##*:}"
    render "$fig/style-$style-$name.png" "$frame" --size 480x270 --style "$style"
    for camera in front three-quarter; do
      render "$fig/style-$style-$name-$camera.png" "$frame" --size 480x270 \
        --style "$style" --camera "$camera"
    done
  done
done
# The three styles side by side (README, docs/render.md).
oiiotool "$fig/style-hull-trot.png" "$fig/style-skeleton-trot.png" "$fig/style-both-trot.png" \
  --mosaic 3x1 -o "$fig/styles-trot.png"

# docs/motion.md's anatomy figure: the standing dog (frame 0) with every
# joint's name beside it, from the side and from the three-quarter camera
# (where the left and right legs part). Both cameras frame the dog from its own
# size, so the middle 60 % of the width and 20-82 % of the height hold it
# whatever the skeleton's proportions.
for camera in follow three-quarter; do
  render "$tmp/anatomy-$camera.png" 0 --size 1600x900 --style skeleton --labels \
    --camera "$camera"
  oiiotool "$tmp/anatomy-$camera.png" --cut 960x558+320+180 -o "$tmp/anatomy-$camera-cut.png"
done
oiiotool "$tmp/anatomy-follow-cut.png" "$tmp/anatomy-three-quarter-cut.png" --mosaic 2x1 \
  -o "$fig/anatomy.png"

# docs/gait.md's footfall diagram.
"$dogwalk" diagram scenes/transitions.txt -o "$fig/footfall-transitions.png" --overwrite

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
