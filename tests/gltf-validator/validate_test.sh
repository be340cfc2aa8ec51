#!/usr/bin/env bash
# Every kind of glTF dogwalk exports (.gltf and .glb, orthographic and
# perspective camera, with the body mesh and without, a turning script's) passes the Khronos glTF Validator with no error and no
# warning. scripts/setup.sh installs the validator (package.json here) into
# SOURCE_DIR/.cache/gltf-validator.
#   tests/gltf-validator/validate_test.sh DOGWALK SOURCE_DIR
set -euo pipefail
dogwalk="$1" src="$2"
modules="$src/.cache/gltf-validator/node_modules"
[[ -d "$modules/gltf-validator" ]] || { echo "validate_test: $modules/gltf-validator missing: run scripts/setup.sh" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
printf 'duration 3\n0 0\n1 1.5\n3 5\n' > "$tmp/s.txt"
"$dogwalk" export "$tmp/s.txt" -o "$tmp/follow.gltf" --camera follow
"$dogwalk" export "$tmp/s.txt" -o "$tmp/three-quarter.glb" --camera three-quarter
"$dogwalk" export "$tmp/s.txt" -o "$tmp/bones.gltf" --no-mesh
# A turning script: full joint rotations and the side branches' translations.
printf 'duration 3\nsize 640x360\n0 1.2\n1 2 turn 60 ease\n3 2 turn 60\n' > "$tmp/turn.txt"
"$dogwalk" export "$tmp/turn.txt" -o "$tmp/turn.glb" --camera three-quarter
# The mesh is there to be validated (and left out by --no-mesh).
grep -q '"name": "dogwalk_body"' "$tmp/follow.gltf" || { echo "validate_test: no body mesh in follow.gltf" >&2; exit 1; }
if grep -q '"dogwalk_body"' "$tmp/bones.gltf"; then echo "validate_test: --no-mesh wrote a mesh" >&2; exit 1; fi
NODE_PATH="$modules" node "$src/tests/gltf-validator/validate.js" "$tmp/follow.gltf" "$tmp/three-quarter.glb" "$tmp/bones.gltf" "$tmp/turn.glb"
