#!/usr/bin/env bash
# CTest install.prefix: `cmake --install` into a temporary prefix, which is
# then moved, so no path known at build or install time is right; then the
# installed binary runs with the source and build trees hidden (lib.sh) and
# must render a script that names no dog exactly as the build tree's binary
# does, and explain itself when its data folder is gone.
#   install_test.sh CMAKE BUILD_DIR DOGWALK_BINARY SOURCE_DIR VERSION
set -euo pipefail
cmake=$1 build=$2 built=$3 src=$4 version=$5
. "$src/tests/install/lib.sh"

"$cmake" --install "$build" --prefix "$tmp/stage" > "$tmp/install.log" ||
  fail "cmake --install failed:" "$(cat "$tmp/install.log")"
mv "$tmp/stage" "$tmp/prefix"
prefix=$tmp/prefix
bin=$prefix/bin/dogwalk
data=$prefix/share/dogwalk
for f in bin/dogwalk share/dogwalk/scenes/dogs/default.dog share/dogwalk/scenes/dogs/leg-cycles.txt \
         share/dogwalk/scenes/demo.txt share/dogwalk/scenes/all-forms.txt \
         share/doc/dogwalk/README.md share/doc/dogwalk/docs/cli.md; do
  [ -f "$prefix/$f" ] || fail "not installed: $f"
done

expect 0 "" "$bin" --version
expect_out "dogwalk $version"

# The default dog comes from the relocated prefix.
expect 0 "" "$bin" check walk.txt
expect_out "dog        (default)"
expect 0 "" "$bin" render walk.txt --quiet
same_frames out/walk
# The diagram's OpenImageIO module is found in the relocated prefix.
expect 0 "" "$bin" diagram walk.txt -o diagram.png
[ -s diagram.png ] || fail "the installed binary wrote no diagram"
# An installed example names its dog relative to itself (dog dogs/default.dog).
expect 0 "" "$bin" check "$data/scenes/all-forms.txt"
expect_out "dog        $data/scenes/dogs/default.dog  (line 11)"

# The data folder gone: a script naming no dog is refused, saying where the
# binary looked and how to override; anything else still works.
mv "$data" "$tmp/data"
expect 2 "dogwalk: cannot find the default dog: looked for $data/scenes/dogs/default.dog (installed beside the executable in $prefix/bin); set DOGWALK_DATA_DIR or pass --data-dir DIR to name dogwalk's data folder (the one holding scenes/dogs/default.dog), or name a dog in the script with 'dog FILE'" \
  "$bin" check walk.txt
[ -z "$(cat "$tmp/out")" ] || fail "a refused check wrote to stdout"
expect 0 "" "$bin" --version
mkdir own-dog
cp "$tmp/data/scenes/dogs/default.dog" "$tmp/data/scenes/dogs/leg-cycles.txt" own-dog/
printf 'dog own-dog/default.dog\n' | cat - walk.txt > own.txt
expect 0 "" "$bin" check own.txt

# Both overrides, and an override that is wrong.
expect 0 "" env DOGWALK_DATA_DIR="$tmp/data" "$bin" check walk.txt
rm -r out
expect 0 "" "$bin" --data-dir "$tmp/data" render walk.txt --quiet
same_frames out/walk
expect 2 "--data-dir: '$tmp/none' is not a folder; expected dogwalk's data folder, which holds scenes/dogs/default.dog (such as an installed <prefix>/share/dogwalk or a source tree)" \
  "$bin" --data-dir "$tmp/none" check own.txt
expect 2 "DOGWALK_DATA_DIR: '$work' holds no scenes/dogs/default.dog; expected dogwalk's data folder (such as an installed <prefix>/share/dogwalk or a source tree)" \
  env DOGWALK_DATA_DIR="$work" "$bin" check walk.txt
echo "install.prefix: ok (hidden with: ${hide[*]:-nothing})"
