#!/usr/bin/env bash
# The core starts without OpenImageIO (docs/performance.md, "Start-up"): the
# executable does not link it, --version, check, trace, export and render of
# PNG and EXR frames with the HUD never load it, and diagram loads it through
# the dogwalk-oiio module. Loaded libraries are read from the dynamic
# loader's own log (LD_DEBUG=libs).
#   tests/lean_core_test.sh BUILD/dogwalk SOURCE_DIR
set -euo pipefail
dw=$1 src=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "lean_core: $*" >&2; exit 1; }

if ldd "$dw" | grep -q 'libOpenImageIO'; then fail "$dw links OpenImageIO: $(ldd "$dw" | grep OpenImageIO)"; fi
# loads CMD...: prints the shared objects the dynamic loader opened for CMD.
loads() { LD_DEBUG=libs LD_DEBUG_OUTPUT="$tmp/ld" "$@" >/dev/null 2>&1; cat "$tmp"/ld.* | sed -n 's/.*calling init: //p'; rm -f "$tmp"/ld.*; }
scene=$src/scenes/demo.txt
for cmd in "--version" "check $scene" "trace $scene -o $tmp/t.csv" "export $scene -o $tmp/e.bvh" \
           "render $scene --frames 100-101 --size 320x180 --hud --output $tmp/p.####.png" \
           "render $scene --frames 100-101 --size 320x180 --hud --format exr --output $tmp/x.####.exr"; do
  # shellcheck disable=SC2086
  got=$(loads "$dw" $cmd)
  [ -n "$got" ] || fail "no loader log for 'dogwalk $cmd'"
  if grep -q -e OpenImageIO -e dogwalk-oiio <<<"$got"; then fail "'dogwalk $cmd' loaded OpenImageIO"; fi
done
[ -s "$tmp/p.0101.png" ] && [ -s "$tmp/x.0101.exr" ] || fail "render wrote no frames"
got=$(loads "$dw" diagram "$scene" -o "$tmp/d.png")
grep -q dogwalk-oiio <<<"$got" || fail "'dogwalk diagram' did not load the dogwalk-oiio module"
grep -q libOpenImageIO <<<"$got" || fail "'dogwalk diagram' did not load OpenImageIO"
[ -s "$tmp/d.png" ] || fail "diagram wrote nothing"
echo "lean_core: ok"
