#!/usr/bin/env bash
# CTest install.deb: `cpack -G DEB` (into a temporary folder, not the build
# tree) makes dogwalk_<version>_<arch>.deb holding the binary, the data folder
# and the docs under /usr, with Depends derived by dpkg-shlibdeps; the package
# unpacked into a temporary root (dpkg-deb -x, nothing installed on this
# machine) renders with the source and build trees hidden, exactly as the
# build tree's binary. Exit 77 (skipped) without dpkg-dev or file.
#   deb_test.sh CPACK BUILD_DIR DOGWALK_BINARY SOURCE_DIR VERSION
set -euo pipefail
cpack=$1 build=$2 built=$3 src=$4 version=$5
for tool in dpkg-deb dpkg-shlibdeps file; do
  if ! command -v "$tool" > /dev/null; then
    echo "skip: $tool is missing (Debian packages dpkg-dev and file; scripts/setup.sh installs them)"
    exit 77
  fi
done
. "$src/tests/install/lib.sh"

"$cpack" -G DEB --config "$build/CPackConfig.cmake" -B "$tmp/pkg" > "$tmp/cpack.log" 2>&1 ||
  fail "cpack failed:" "$(cat "$tmp/cpack.log")"
deb=$tmp/pkg/dogwalk_${version}_$(dpkg --print-architecture).deb
[ -f "$deb" ] || fail "no $deb; cpack made:" "$(ls "$tmp/pkg")"

dpkg-deb -c "$deb" | awk '{print $NF}' > "$tmp/contents"
for f in ./usr/bin/dogwalk ./usr/share/dogwalk/scenes/dogs/default.dog \
         ./usr/share/dogwalk/scenes/dogs/leg-cycles.txt ./usr/share/dogwalk/scenes/demo.txt \
         ./usr/share/doc/dogwalk/README.md; do
  grep -qxF "$f" "$tmp/contents" || fail "the package has no $f"
done
! grep -q dogwalk_tests "$tmp/contents" || fail "the package holds the test binary"

field() { dpkg-deb -f "$deb" "$1"; }
[ "$(field Package)" = dogwalk ] || fail "Package: $(field Package)"
[ "$(field Version)" = "$version" ] || fail "Version: $(field Version)"
[ -n "$(field Maintainer)" ] || fail "no Maintainer"
[[ "$(field Description)" != *";"* ]] || fail "a CMake list leaked into Description: $(field Description)"
# Depends comes from the binary's shared libraries (dpkg-shlibdeps).
depends=$(field Depends)
for lib in libc6 libstdc++6 libopenimageio libopenexr libfreetype libdeflate libtbb libfmt; do
  [[ ", $depends" == *", $lib"* ]] || fail "Depends has no $lib: $depends"
done

dpkg-deb -x "$deb" "$tmp/root"
bin=$tmp/root/usr/bin/dogwalk
expect 0 "" "$bin" --version
expect_out "dogwalk $version"
expect 0 "" "$bin" render walk.txt --quiet
same_frames out/walk
expect 0 "" "$bin" diagram walk.txt -o diagram.png   # through the packaged OpenImageIO module
[ -s diagram.png ] || fail "the packaged binary wrote no diagram"
echo "install.deb: ok, $(basename "$deb"), Depends: $depends (hidden with: ${hide[*]:-nothing})"
