#!/usr/bin/env bash
# CTest farm.parallel: scripts/parallel-render.sh against a local render.
#   1. 30 frames in 5 chunks of 7, two at a time, into a folder whose path has
#      a space: byte-identical to one `dogwalk render`, the last chunk (28-34)
#      running past the end and clamped;
#   2. a chunk that fails makes the script fail (exit 4) naming it; running the
#      same command again renders only what is missing and completes the set;
#   3. a script `dogwalk check` refuses is refused with check's message and
#      exit code, before anything runs.
#   tests/farm/parallel_test.sh DOGWALK SOURCE_DIR
set -euo pipefail
dogwalk=$(realpath "$1")
src=$(realpath "$2")
run=$src/scripts/parallel-render.sh
tmp=$(mktemp -d /tmp/dogwalk-parallel-test.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "farm.parallel: FAIL: $*" >&2; exit 1; }
command -v parallel > /dev/null || fail "GNU parallel not found; scripts/setup.sh installs it"

cat > "$tmp/walk.txt" <<'EOF'
duration 1
size 160x90
0 1.0
1 2.4
EOF
"$dogwalk" render "$tmp/walk.txt" --quiet --output "$tmp/local/walk.%04d.png"
[[ $(ls "$tmp/local" | wc -l) -eq 30 ]] || fail "the local render did not write 30 frames"
same_as_local() {
  local folder=$1 f
  [[ "$(cd "$tmp/local" && ls)" == "$(cd "$folder" && ls)" ]] ||
    fail "$folder holds other files than the local render: $(cd "$folder" && ls | tr '\n' ' ')"
  for f in "$tmp"/local/*.png; do
    cmp -s "$f" "$folder/${f##*/}" || fail "$folder/${f##*/} differs from the local render's"
  done
}

# --- 1
out="$tmp/out dir"
"$run" "$tmp/walk.txt" "$out" --chunk 7 --jobs 2 --dogwalk "$dogwalk" 2> "$tmp/err" ||
  fail "parallel-render.sh failed: $(cat "$tmp/err")"
same_as_local "$out"
grep -q $'^28-34\tdogwalk: wrote 2 frames' "$tmp/err" || fail "the chunk 28-34 was not clamped to 2 frames: $(cat "$tmp/err")"
[[ $(grep -c $'^[0-9]*-[0-9]*\tdogwalk: wrote ' "$tmp/err") -eq 5 ]] || fail "expected 5 chunks' summaries: $(cat "$tmp/err")"
grep -q 'all 30 frames are in' "$tmp/err" || fail "no completion line: $(cat "$tmp/err")"
echo "farm.parallel: case 1 ok: 5 chunks identical to the local render"

# --- 2
cat > "$tmp/dogwalk-fails" <<EOF
#!/bin/bash
[[ " \$* " != *" --frames 10-19 "* ]] || { echo "chunk 10-19 fails on purpose" >&2; exit 3; }
exec "$dogwalk" "\$@"
EOF
chmod +x "$tmp/dogwalk-fails"
set +e
"$run" "$tmp/walk.txt" "$tmp/out2" --chunk 10 --jobs 1 --dogwalk "$tmp/dogwalk-fails" 2> "$tmp/err"
code=$?
set -e
[[ $code -eq 4 ]] || fail "a failing chunk gave exit $code, expected 4: $(cat "$tmp/err")"
grep -q 'chunk 10-19 fails on purpose' "$tmp/err" || fail "the failing chunk's message is not shown: $(cat "$tmp/err")"
grep -q 'a chunk failed' "$tmp/err" || fail "no failure summary: $(cat "$tmp/err")"
"$run" "$tmp/walk.txt" "$tmp/out2" --chunk 10 --jobs 2 --dogwalk "$dogwalk" 2> "$tmp/err" ||
  fail "running again failed: $(cat "$tmp/err")"
grep -q $'^10-19\tdogwalk: wrote 10 frames' "$tmp/err" || fail "the rerun did not render chunk 10-19: $(cat "$tmp/err")"
grep -q $'^0-9\tdogwalk: wrote 0 frames .*kept 10 existing' "$tmp/err" || fail "the rerun did not keep chunk 0-9: $(cat "$tmp/err")"
same_as_local "$tmp/out2"
echo "farm.parallel: case 2 ok: a failed chunk fails the run; running again completes it"

# --- 3
printf 'duration 2\n0 1.0\n1 fast\n' > "$tmp/bad.txt"
expected=$("$dogwalk" check "$tmp/bad.txt" 2>&1 > /dev/null) && fail "dogwalk check accepted bad.txt"
set +e
"$run" "$tmp/bad.txt" "$tmp/out3" --dogwalk "$dogwalk" > "$tmp/out" 2> "$tmp/err"
code=$?
set -e
[[ $code -eq 2 ]] || fail "a bad script gave exit $code, expected 2"
[[ "$(cat "$tmp/err")" == "$expected" ]] || fail "parallel-render.sh said '$(cat "$tmp/err")', dogwalk check said '$expected'"
[[ ! -s "$tmp/out" && ! -e "$tmp/out3" ]] || fail "something ran for a bad script"
echo "farm.parallel: case 3 ok: a bad script is refused with dogwalk check's message"
