# Shared by the install tests (sourced, not run). Needs $src (the source tree)
# and $build (the build tree) set; gives a temporary folder $tmp (removed on
# exit), a short script $work/walk.txt that names no dog with its frames
# rendered by the build tree's binary ($built) into $ref, and helpers to run
# a program with the source and build trees hidden.
set -euo pipefail
unset DOGWALK_DATA_DIR  # the tests set it where they mean to

tmp=$(mktemp -d "${TMPDIR:-/tmp}/dogwalk-install-test-XXXXXX")
tmp=$(cd "$tmp" && pwd -P)  # the installed binary sees canonical paths (/proc/self/exe)
trap 'rm -rf "$tmp"' EXIT

fail() {
  printf 'FAIL: %s\n' "$@" >&2
  exit 1
}

# Private mount namespace, so empty read-only tmpfs mounts can cover the
# source and build trees for the program under test and for nothing else
# (root: unshare -m; otherwise an unprivileged user namespace, unshare -rm).
hide=()
if [ "$(id -u)" = 0 ] && unshare -m true 2>/dev/null; then
  hide=(unshare -m)
elif unshare -rm true 2>/dev/null; then
  hide=(unshare -rm)
else
  echo "note: no mount namespace here (unshare), so the source and build trees stay visible;" \
       "the relocated prefix alone shows that the installed binary does not use them" >&2
fi

# hidden CMD...: runs CMD with $src and $build covered (a build tree inside
# the source tree is covered with it). The caller's cwd must be outside both,
# or the program could still reach them through it.
hidden() {
  if ((${#hide[@]} == 0)); then
    "$@"
    return
  fi
  DOGWALK_HIDE_SRC=$src DOGWALK_HIDE_BUILD=$build "${hide[@]}" /bin/sh -c '
    for d in "$DOGWALK_HIDE_SRC" "$DOGWALK_HIDE_BUILD"; do
      [ -d "$d" ] || continue
      mount -t tmpfs -o size=16k,mode=0555 dogwalk-hidden "$d" || exit 125
    done
    unset DOGWALK_HIDE_SRC DOGWALK_HIDE_BUILD
    exec "$@"' sh "$@"
}

# expect CODE STDERR CMD...: runs CMD hidden; its exit code must be CODE and
# its whole stderr STDERR. Its stdout is left in $tmp/out.
expect() {
  local code=$1 err=$2 rc=0
  shift 2
  hidden "$@" > "$tmp/out" 2> "$tmp/err" || rc=$?
  [ "$rc" = "$code" ] || fail "exit $rc, expected $code: $*" "$(cat "$tmp/err")"
  [ "$(cat "$tmp/err")" = "$err" ] || fail "stderr of: $*" "$(cat "$tmp/err")" "expected:" "$err"
}

# expect_out TEXT: the last command's stdout holds the line TEXT.
expect_out() {
  grep -qxF -- "$1" "$tmp/out" || fail "stdout has no line '$1':" "$(cat "$tmp/out")"
}

# same_frames DIR: DIR holds exactly the reference frames, byte for byte.
same_frames() {
  diff -r "$ref" "$1" > /dev/null || fail "frames in $1 differ from the build tree's in $ref"
}

work=$tmp/work
ref=$tmp/ref
mkdir -p "$work" "$ref"
cat > "$work/walk.txt" << 'EOF'
# Names no dog, so it needs the default dog from the data folder.
duration 0.2
size 160x90
0    0.8
0.2  1.5
EOF
"$built" render "$work/walk.txt" --output "$ref/walk.####.png" --quiet
[ "$(ls "$ref" | wc -l)" = 6 ] || fail "the build tree's binary did not render 6 reference frames"
cd "$work"

hidden test ! -e "$src/scenes/dogs/default.dog" || fail "the source tree is not hidden"
hidden test ! -e "$built" || fail "the build tree is not hidden"
