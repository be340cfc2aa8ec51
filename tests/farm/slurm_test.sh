#!/usr/bin/env bash
# CTest farm.slurm: scripts/slurm-render.sh on a live one-node Slurm cluster
# (tests/farm/slurm_cluster.sh), started once for all three cases and torn
# down on any exit:
#   1. a script `dogwalk check` refuses is refused with check's message and
#      exit code, and nothing is queued;
#   2. a 30-frame render in 5 array tasks of 7 (the last, 28-34, runs past the
#      end) equals a local `dogwalk render` byte for byte, every task's log is
#      where the script says, and the video job made a 30-frame video;
#   3. one task is cancelled with scancel half-way through its chunk: the
#      video job is then cancelled too (its dependency can never be met), and
#      resubmitting that one task (--chunks 2) completes the set, identical to
#      the local render, and makes the video.
# Any failure prints the daemons' logs. Nothing is skipped: a missing package
# is a failure naming scripts/setup.sh.
#   tests/farm/slurm_test.sh DOGWALK SOURCE_DIR
#   FARM_TIMES=FILE ...      also write the measured wall times to FILE (scripts/figures.sh)
set -euo pipefail
dogwalk=$(realpath "$1")
src=$(realpath "$2")
submit=$src/scripts/slurm-render.sh
. "$src/tests/farm/slurm_cluster.sh"

tmp=$(mktemp -d /tmp/dogwalk-slurm-test.XXXXXX)
chmod 755 "$tmp"  # munged wants every folder above its socket open to all (o+x)
status=1
finish() {
  [[ $status -eq 0 ]] || { echo "farm.slurm: FAILED; the daemons' logs:" >&2; cluster_logs; }
  cluster_stop
  rm -rf "$tmp"
}
trap finish EXIT
fail() { echo "farm.slurm: FAIL: $*" >&2; exit 1; }
now() { date +%s.%N; }
seconds() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.2f", b - a }'; }
for cmd in ffmpeg ffprobe python3; do
  command -v "$cmd" > /dev/null || fail "$cmd not found; scripts/setup.sh installs it"
done

# 1 s at 30 fps, 160x90: frames 0-29, a walk speeding up.
cat > "$tmp/walk.txt" <<'EOF'
duration 1
size 160x90
0 1.0
1 2.4
EOF
t0=$(now)
"$dogwalk" render "$tmp/walk.txt" --quiet --output "$tmp/local/walk.%04d.png"
local_s=$(seconds "$t0" "$(now)")
t0=$(now)
"$dogwalk" render "$tmp/walk.txt" --quiet --frames 0 --output "$tmp/one/walk.%04d.png"
startup_s=$(seconds "$t0" "$(now)")
[[ $(ls "$tmp/local" | wc -l) -eq 30 ]] || fail "the local render did not write 30 frames"

same_as_local() {  # FOLDER: the same 30 file names as the local render, each the same bytes
  local folder=$1 f
  diff <(cd "$tmp/local" && ls) <(cd "$folder" && ls -I logs) > /dev/null ||
    fail "$folder holds other files than the local render: $(diff <(cd "$tmp/local" && ls) <(cd "$folder" && ls -I logs) | tr '\n' ' ')"
  for f in "$tmp"/local/*.png; do
    cmp -s "$f" "$folder/${f##*/}" || fail "$folder/${f##*/} differs from the local render's"
  done
}
video_frames() { ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 "$1"; }
job_field() {  # JOB FIELD: e.g. JobState of one job or array task
  scontrol -o show job "$1" | grep -o "$2=[^ ]*" | head -n 1 | cut -d= -f2
}
wait_idle() {  # until nothing is pending or running, at most 60 s
  local i
  for ((i = 0; i < 300; i++)); do
    [[ -z "$(squeue -h -o %i)" ]] && return 0
    sleep 0.2
  done
  squeue >&2
  fail "jobs still queued after 60 s"
}

t0=$(now)
cluster_start "$tmp/cluster" || fail "the cluster did not start (logs above)"
cluster_s=$(seconds "$t0" "$(now)")
echo "farm.slurm: cluster up in $cluster_s s ($SLURM_CONF)"

# --- 1. a bad script never reaches the queue
t_case=$(now)
printf 'duration 2\n0 1.0\n1 fast\n' > "$tmp/bad.txt"
expected_err=$("$dogwalk" check "$tmp/bad.txt" 2>&1 > /dev/null) && fail "dogwalk check accepted bad.txt"
set +e
out=$("$submit" "$tmp/bad.txt" "$tmp/out-bad" --dogwalk "$dogwalk" 2> "$tmp/bad.err")
code=$?
set -e
[[ $code -eq 2 ]] || fail "slurm-render.sh exited $code on a bad script, expected 2 as dogwalk check: $(cat "$tmp/bad.err")"
[[ "$(cat "$tmp/bad.err")" == "$expected_err" ]] || fail "slurm-render.sh said '$(cat "$tmp/bad.err")', dogwalk check said '$expected_err'"
[[ -z "$out" ]] || fail "slurm-render.sh printed '$out' for a bad script"
[[ "$(scontrol show jobs)" == "No jobs in the system" ]] || fail "a job was queued for a bad script: $(scontrol show jobs)"
[[ ! -e "$tmp/out-bad" ]] || fail "slurm-render.sh made $tmp/out-bad for a bad script"
# A bad render option is refused the same way, before queueing.
set +e
"$submit" "$tmp/walk.txt" "$tmp/out-bad" --dogwalk "$dogwalk" -- --size 99999x9 > /dev/null 2> "$tmp/bad.err"
code=$?
set -e
[[ $code -eq 2 ]] || fail "slurm-render.sh exited $code on --size 99999x9, expected 2: $(cat "$tmp/bad.err")"
grep -q -- '--size' "$tmp/bad.err" || fail "the --size refusal does not name --size: $(cat "$tmp/bad.err")"
[[ "$(scontrol show jobs)" == "No jobs in the system" ]] || fail "a job was queued for a bad --size"
echo "farm.slurm: case 1 ok: a bad script and a bad option are refused before queueing ($(seconds "$t_case" "$(now)") s)"

# --- 2. the whole render through Slurm
t0=$(now)
"$submit" "$tmp/walk.txt" "$tmp/out" --dogwalk "$dogwalk" --chunk 7 --threads 1 \
  --wait --poll 0.2 > "$tmp/ids" 2> "$tmp/submit.err" ||
  fail "slurm-render.sh --wait failed: $(cat "$tmp/submit.err")"
slurm_s=$(seconds "$t0" "$(now)")
render_job=$(sed -n 's/^render_job=//p' "$tmp/ids")
video_job=$(sed -n 's/^video_job=//p' "$tmp/ids")
[[ -n "$render_job" && -n "$video_job" ]] || fail "no job ids printed: $(cat "$tmp/ids")"
same_as_local "$tmp/out"
[[ $(scontrol -o show job "$render_job" | grep -c 'JobState=COMPLETED') -eq 5 ]] ||
  fail "expected 5 completed array tasks: $(scontrol -o show job "$render_job" | grep -o 'ArrayTaskId=[^ ]* JobState=[^ ]*' | tr '\n' ' ')"
for task in 0 1 2 3 4; do
  log=$tmp/out/logs/render-${render_job}_$task.log
  [[ -f "$log" ]] || fail "task $task's log $log is missing"
  first=$((task * 7))
  grep -q "frames $first-$((first + 6))\$" "$log" || fail "$log does not name frames $first-$((first + 6)): $(cat "$log")"
  grep -q '^dogwalk: wrote ' "$log" || fail "$log has no summary line: $(cat "$log")"
done
grep -q 'frames 28-34$' "$tmp/out/logs/render-${render_job}_4.log"  # the overshooting chunk
grep -q 'dogwalk: wrote 2 frames' "$tmp/out/logs/render-${render_job}_4.log" ||
  fail "the last task did not clamp 28-34 to 2 frames: $(cat "$tmp/out/logs/render-${render_job}_4.log")"
[[ -f "$tmp/out.mp4" ]] || fail "no video $tmp/out.mp4: $(cat "$tmp/out/logs/video-$video_job.log" 2>&1)"
n=$(video_frames "$tmp/out.mp4")
[[ "$n" == 30 ]] || fail "the video has $n frames, expected 30"
echo "farm.slurm: case 2 ok: 5 tasks in $slurm_s s, frames identical to the local render ($local_s s), video of 30 frames"

# --- 3. a task cancelled mid-chunk, then resubmitted
t_case=$(now)
# The wrapper renders the first half of chunk 2 (frames 14-16), then starts
# dogwalk on the whole chunk and stops it (SIGSTOP) before it draws anything,
# standing for a task still at work; the test cancels it there. Every other
# call goes straight to dogwalk.
cat > "$tmp/dogwalk-stalls" <<EOF
#!/bin/bash
if [[ " \$* " == *" --frames 14-20 "* && ! -e $tmp/stalled ]]; then
  args=("\$@")
  for ((i = 0; i < \${#args[@]}; i++)); do [[ "\${args[i]}" != 14-20 ]] || args[i]=14-16; done
  $dogwalk "\${args[@]}" || exit
  $dogwalk "\$@" & pid=\$!
  kill -STOP \$pid
  touch $tmp/stalled
  wait \$pid
  exit
fi
exec $dogwalk "\$@"
EOF
chmod +x "$tmp/dogwalk-stalls"
"$submit" "$tmp/walk.txt" "$tmp/out2" --dogwalk "$tmp/dogwalk-stalls" --chunk 7 --threads 1 \
  > "$tmp/ids" 2> "$tmp/submit.err" || fail "slurm-render.sh failed: $(cat "$tmp/submit.err")"
render_job=$(sed -n 's/^render_job=//p' "$tmp/ids")
video_job=$(sed -n 's/^video_job=//p' "$tmp/ids")
for ((i = 0; i < 300; i++)); do [[ -e "$tmp/stalled" ]] && break; sleep 0.1; done
[[ -e "$tmp/stalled" ]] || fail "task 2 never reached the middle of its chunk: $(cat "$tmp/out2/logs/render-${render_job}_2.log" 2>&1)"
scancel "${render_job}_2"
wait_idle
[[ "$(job_field "${render_job}_2" JobState)" == CANCELLED ]] || fail "task 2 is $(job_field "${render_job}_2" JobState), expected CANCELLED"
[[ "$(job_field "$video_job" JobState)" == CANCELLED ]] || fail "the video job is $(job_field "$video_job" JobState) after a task was cancelled, expected CANCELLED"
[[ "$(job_field "$video_job" Reason)" == DependencyNeverSatisfied ]] || fail "the video job's reason is $(job_field "$video_job" Reason)"
[[ ! -e "$tmp/out2.mp4" ]] || fail "a video was made from an incomplete set"
for k in 14 15 16; do [[ -f $(printf "$tmp/out2/walk.%04d.png" $k) ]] || fail "frame $k of the cancelled chunk's first half is missing"; done
for k in 17 18 19 20; do [[ ! -e $(printf "$tmp/out2/walk.%04d.png" $k) ]] || fail "frame $k was written, but its task was stopped before drawing"; done
# The cancelled task's leftovers must not spoil the resumed set: no stray temporaries either.
"$submit" "$tmp/walk.txt" "$tmp/out2" --dogwalk "$tmp/dogwalk-stalls" --chunk 7 --threads 1 \
  --chunks 2 --wait --poll 0.2 > "$tmp/ids" 2> "$tmp/submit.err" ||
  fail "resubmitting chunk 2 failed: $(cat "$tmp/submit.err")"
render_job2=$(sed -n 's/^render_job=//p' "$tmp/ids")
[[ $(scontrol -o show job "$render_job2" | wc -l) -eq 1 ]] || fail "--chunks 2 submitted more than one task"
grep -q 'kept 3 existing' "$tmp/out2/logs/render-${render_job2}_2.log" ||
  fail "the resubmitted task did not keep the 3 frames on disk: $(cat "$tmp/out2/logs/render-${render_job2}_2.log")"
same_as_local "$tmp/out2"
[[ -z "$(find "$tmp/out2" -name '.*' -type f)" ]] || fail "temporaries left: $(find "$tmp/out2" -name '.*' -type f)"
n=$(video_frames "$tmp/out2.mp4")
[[ "$n" == 30 ]] || fail "the resumed video has $n frames, expected 30"
echo "farm.slurm: case 3 ok: a task cancelled mid-chunk, resubmitted with --chunks 2, set identical ($(seconds "$t_case" "$(now)") s)"

echo "farm.slurm: times: cluster start $cluster_s s; 30 frames in 5 Slurm tasks (with the video job) $slurm_s s; local render $local_s s; one 1-frame dogwalk process $startup_s s"
if [[ -n "${FARM_TIMES:-}" ]]; then
  printf 'cluster_s=%s\nslurm_s=%s\nlocal_s=%s\nstartup_s=%s\ntasks=5\nframes=30\n' \
    "$cluster_s" "$slurm_s" "$local_s" "$startup_s" > "$FARM_TIMES"
fi
status=0
