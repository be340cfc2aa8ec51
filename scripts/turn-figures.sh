#!/usr/bin/env bash
# Regenerates docs/figures/turn-figure-eight.png: frames of scenes/figure-eight.txt from
# the three-quarter camera (which frames the whole track of a turning script), each cut
# to a window round the dog, four left-turn frames above four right-turn ones.
#
#   scripts/turn-figures.sh [BUILD_DIR]     (default: build)
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
dogwalk="$build/dogwalk"
script=scenes/figure-eight.txt
frames=(60 90 120 150 200 230 260 290)
size=3840x2160 cut_w=480 cut_h=380
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
command -v oiiotool >/dev/null || { echo "turn-figures.sh: oiiotool is missing (scripts/setup.sh installs openimageio-tools)" >&2; exit 1; }
list=$(IFS=,; echo "${frames[*]}")
"$dogwalk" render "$script" --frames "$list" --size "$size" --camera three-quarter \
  --output "$tmp/f.####.png" --overwrite --quiet
"$dogwalk" trace "$script" -o "$tmp/trace.csv"
# The window's centre: the withers and pelvis projected with the three-quarter camera of a
# turning script (src/dogwalk/render/camera.cpp, MakePathCamera), which looks from the
# settings' azimuth and elevation at the middle of the track's box, from the distance at
# which the track fits (the root's track from the trace's root_x, root_z; the dog's size
# from frame 0's joints, as FramingOf).
python3 - "$tmp/trace.csv" "$size" "$cut_w" "$cut_h" "${frames[@]}" <<'PY' > "$tmp/cuts.txt"
import csv, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
w, h = (int(v) for v in sys.argv[2].split("x"))
cw, ch = int(sys.argv[3]), int(sys.argv[4])
wanted = set(int(f) for f in sys.argv[5:])
joints = [k[:-2] for k in rows[0] if k.endswith("_x") and k != "root_x"]
xs = [float(rows[0][j + "_x"]) for j in joints]
length, height = max(max(xs) - min(xs), 0.1), max(max(float(rows[0][j + "_y"]) for j in joints), 0.1)
rx = [float(r["root_x"]) for r in rows]; rz = [float(r["root_z"]) for r in rows]
ex, ez = max(rx) - min(rx), max(rz) - min(rz)
target = ((max(rx) + min(rx)) / 2, height * 0.45, (max(rz) + min(rz)) / 2)
az, el, vfov = math.radians(40), math.radians(18), math.radians(30)
radius = 0.5 * math.hypot(ex, ez) + 0.5 * length
t = math.tan(vfov / 2)
dist = 1.1 * max(radius / (t * (w / h)), (radius * math.sin(el) + height) / t)
d = (math.cos(el) * math.sin(az), math.sin(el), math.cos(el) * math.cos(az))
eye = tuple(target[i] + d[i] * dist for i in range(3))
def norm(v): n = math.sqrt(sum(c * c for c in v)); return tuple(c / n for c in v)
def cross(a, b): return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])
def dot(a, b): return sum(a[i] * b[i] for i in range(3))
fwd = norm(tuple(target[i] - eye[i] for i in range(3)))
right = norm(cross(fwd, (0, 1, 0))); up = cross(right, fwd)
f = (h / 2) / t
for r in rows:
    if int(r["frame"]) not in wanted: continue
    p = [(float(r["withers_" + a]) + float(r["pelvis_" + a])) / 2 for a in "xyz"]
    v = tuple(p[i] - eye[i] for i in range(3))
    s = f / dot(v, fwd)
    px, py = w / 2 + dot(v, right) * s, h / 2 - dot(v, up) * s
    left = min(max(0, round(px - cw / 2)), w - cw)
    top = min(max(0, round(py - ch / 2)), h - ch)
    print(r["frame"], f"{cw}x{ch}+{left}+{top}")
PY
cuts=()
while read -r frame box; do
  oiiotool "$tmp/f.$(printf %04d "$frame").png" --cut "$box" -o "$tmp/cut.$frame.png"
  cuts+=("$tmp/cut.$frame.png")
done < "$tmp/cuts.txt"
oiiotool "${cuts[@]}" --mosaic 4x2 -o docs/figures/turn-figure-eight.png
echo "turn-figures.sh: docs/figures/turn-figure-eight.png regenerated; look at it before committing" >&2
