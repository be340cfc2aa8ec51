#!/usr/bin/env bash
# Renders a dogwalk script on a Slurm cluster: an array job with one task per
# chunk of frames, then a job that runs only when every task succeeded
# (--dependency=afterok), checks that every frame is on disk and makes the
# video with make-video.sh (docs/scale-out.md, "Slurm").
#
#   scripts/slurm-render.sh SCRIPT OUTDIR [OPTIONS] [-- RENDER OPTIONS]
#
# SCRIPT and OUTDIR must be on storage every node sees, at the same path.
# Frames go to OUTDIR/NAME.0000.png ... (NAME: the script's file name without
# its extension), the video to OUTDIR.mp4, logs to OUTDIR/logs/:
# render-JOB_TASK.log for each task, video-JOB.log for the last job.
#
#   --chunk N          frames per task (default 100, more when the script has
#                      over 100,000 frames: at most 1000 tasks, under Slurm's
#                      default MaxArraySize of 1001)
#   --threads N        threads of each task, and its --cpus-per-task (default 2)
#   --chunks LIST      submit only these tasks, e.g. 3 or 0,4-5: finish a job
#                      whose tasks failed or were cancelled (the others' frames
#                      are kept; tasks pass --skip-existing)
#   --max-running N    at most N tasks at once (--array=...%N)
#   --partition P, --account A, --time T, --mem M   given to sbatch for both jobs
#   --sbatch-arg ARG   any other sbatch option for both jobs (repeatable)
#   --dogwalk PATH     the dogwalk the nodes run (default: dogwalk on PATH)
#   --make-video PATH  the make-video.sh the nodes run (default: beside this script)
#   --video FILE       the video (default OUTDIR.mp4)
#   --overwrite-video  replace an existing video (otherwise refused before submitting)
#   --no-video         only check that every frame is there (EXR renders never make one)
#   --log-dir DIR      the logs' folder (default OUTDIR/logs)
#   --wait             wait for both jobs; exit 0 when every frame is there (and the video)
#   --poll SECONDS     how often --wait asks Slurm (default 5)
#
# RENDER OPTIONS after `--` go to every `dogwalk render`: --size, --camera,
# --format, --hud, --png-compression, --line-width. The frame selection, the
# output, fps, threads and progress are this script's to set.
#
# Before submitting anything it runs `dogwalk check SCRIPT` (a script check
# refuses is refused with check's message and exit code) and renders frame 0
# with the render options into a temporary folder (a bad option is refused the
# same way). Prints `render_job=ID` and `video_job=ID` on stdout.
# Exit codes: 0 submitted (with --wait: done), 1 usage, 2 bad script or
# options (dogwalk's code), 3 sbatch failed, 4 a job failed (--wait).
set -euo pipefail

me=slurm-render.sh
usage() { awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$0" >&2; exit 1; }
die() { echo "$me: $1" >&2; exit "${2:-1}"; }

script="" outdir="" chunk="" threads=2 chunks="" max_running="" dogwalk="" video=""
make_video="$(cd "$(dirname "$0")" && pwd)/make-video.sh"
overwrite_video=0 no_video=0 log_dir="" wait=0 poll=5
sbatch_args=() render_args=()
need() { [[ $# -ge 2 && -n "$2" ]] || die "$1 needs a value"; }
while [[ $# -gt 0 ]]; do
  case "$1" in
    --chunk) need "$@"; chunk="$2"; shift 2 ;;
    --threads) need "$@"; threads="$2"; shift 2 ;;
    --chunks) need "$@"; chunks="$2"; shift 2 ;;
    --max-running) need "$@"; max_running="$2"; shift 2 ;;
    --partition|--account|--time|--mem) need "$@"; sbatch_args+=("$1=$2"); shift 2 ;;
    --sbatch-arg) need "$@"; sbatch_args+=("$2"); shift 2 ;;
    --dogwalk) need "$@"; dogwalk="$2"; shift 2 ;;
    --make-video) need "$@"; make_video="$2"; shift 2 ;;
    --video) need "$@"; video="$2"; shift 2 ;;
    --overwrite-video) overwrite_video=1; shift ;;
    --no-video) no_video=1; shift ;;
    --log-dir) need "$@"; log_dir="$2"; shift 2 ;;
    --wait) wait=1; shift ;;
    --poll) need "$@"; poll="$2"; shift 2 ;;
    -h|--help) usage ;;
    --) shift; render_args=("$@"); break ;;
    -*) echo "$me: unknown option $1" >&2; usage ;;
    *) if [[ -z "$script" ]]; then script="$1"; elif [[ -z "$outdir" ]]; then outdir="$1"; else usage; fi; shift ;;
  esac
done
[[ -n "$script" && -n "$outdir" ]] || usage
positive() { [[ "$2" =~ ^[1-9][0-9]{0,8}$ ]] || die "$1 '$2' is not a whole number of at least 1"; }
[[ -z "$chunk" ]] || positive --chunk "$chunk"
positive --threads "$threads"
[[ -z "$max_running" ]] || positive --max-running "$max_running"
[[ "$poll" =~ ^[0-9]+([.][0-9]+)?$ ]] || die "--poll '$poll' is not a number of seconds"
for a in "${render_args[@]}"; do
  case "$a" in
    --frames*|--output*|-o|--fps*|--threads*|--skip-existing|--overwrite|--quiet|--progress*)
      die "$a is set by $me for each task; give only --size, --camera, --format, --hud, --png-compression or --line-width after --" ;;
  esac
done

source "$(dirname "${BASH_SOURCE[0]}")/farm-preflight.sh"
ext=$format

if [[ -z "$chunk" ]]; then
  chunk=$(( (frames + 999) / 1000 ))
  (( chunk >= 100 )) || chunk=100
fi
tasks=$(( (frames + chunk - 1) / chunk ))
if [[ -n "$chunks" ]]; then
  # Slurm's own index syntax, checked here so a typo is not a queued job.
  [[ "$chunks" =~ ^[0-9]+(-[0-9]+)?(,[0-9]+(-[0-9]+)?)*$ ]] || die "--chunks '$chunks' is not a list of task numbers such as 3 or 0,4-5"
  IFS=, read -ra parts <<< "$chunks"
  for part in "${parts[@]}"; do
    for n in ${part/-/ }; do
      (( 10#$n < tasks )) || die "--chunks: task $n does not exist; the job has tasks 0-$((tasks - 1)) ($frames frames, $chunk a task)"
    done
  done
  array=$chunks
else
  array=0-$((tasks - 1))
fi
[[ -z "$max_running" ]] || array+="%$max_running"

# Every path absolute (the nodes do not share this shell's folder), checked
# before anything is made or submitted.
outdir=$(realpath -m "$outdir")
name=$(basename "$script"); name=${name%.*}
pattern="$outdir/$name.%04d.$ext"
log_dir=$(realpath -m "${log_dir:-$outdir/logs}")
if [[ "$ext" != png ]]; then no_video=1; fi
if [[ $no_video -eq 0 ]]; then
  video=$(realpath -m "${video:-$outdir.mp4}")
  [[ -x "$make_video" ]] || die "--make-video $make_video is not an executable file"
  make_video=$(realpath "$make_video")
  if [[ -e "$video" && $overwrite_video -eq 0 ]]; then
    die "$video exists; pass --overwrite-video to replace it, or --video FILE"
  fi
fi
command -v sbatch > /dev/null || die "sbatch not found: run this on a Slurm submit host" 3
mkdir -p "$outdir" "$log_dir"

q() { printf '%q' "$1"; }
render_opts=""
for a in "${render_args[@]}"; do render_opts+=" $(q "$a")"; done

# One task: its chunk's frames; the last chunk's end may pass the script's end,
# which dogwalk clamps. --skip-existing lets a requeued task finish the chunk.
render_job=$(sbatch --parsable --job-name="dogwalk-$name" --array="$array" \
    --cpus-per-task="$threads" --chdir="$outdir" --output="$log_dir/render-%A_%a.log" \
    "${sbatch_args[@]}" <<EOF
#!/bin/bash
set -u
first=\$((SLURM_ARRAY_TASK_ID * $chunk))
last=\$((first + $chunk - 1))
echo "dogwalk: task \$SLURM_ARRAY_TASK_ID of job \$SLURM_ARRAY_JOB_ID on \$(hostname): frames \$first-\$last"
exec $(q "$dogwalk") render $(q "$script") --frames "\$first-\$last" --threads $threads \\
  --skip-existing --progress lines --output $(q "$pattern")$render_opts
EOF
) || die "sbatch failed submitting the render tasks" 3
render_job=${render_job%%;*}

# The last job: every frame present (a task that failed leaves this job
# cancelled: --kill-on-invalid-dep), then the video.
video_cmd=""
if [[ $no_video -eq 0 ]]; then
  video_cmd="$(q "$make_video") $(q "$outdir") $(q "$video") --fps $(q "$fps")"
  [[ $overwrite_video -eq 0 ]] || video_cmd+=" --overwrite"
fi
video_job=$(sbatch --parsable --job-name="dogwalk-$name-video" --dependency="afterok:$render_job" \
    --kill-on-invalid-dep=yes --cpus-per-task=1 --chdir="$outdir" --output="$log_dir/video-%j.log" \
    "${sbatch_args[@]}" <<EOF
#!/bin/bash
set -euo pipefail
for ((k = 0; k < $frames; k++)); do
  printf -v f $(q "$pattern") "\$k"
  [[ -f "\$f" ]] || { echo "dogwalk: frame \$f is missing (the script has $frames frames)" >&2; exit 2; }
done
echo "dogwalk: all $frames frames are in $(q "$outdir")"
$video_cmd
EOF
) || { scancel "$render_job" 2> /dev/null || true; die "sbatch failed submitting the video job; cancelled render job $render_job" 3; }
video_job=${video_job%%;*}

echo "render_job=$render_job"
echo "video_job=$video_job"
echo "$me: $frames frames in $tasks tasks of $chunk (array $array), $threads threads each; logs in $log_dir/render-${render_job}_*.log and $log_dir/video-$video_job.log" >&2
[[ $wait -eq 1 ]] || exit 0

# --wait: until no task of either job is pending or running.
active='JobState=(PENDING|RUNNING|CONFIGURING|COMPLETING|SUSPENDED|REQUEUED|REQUEUE_HOLD|REQUEUE_FED|RESIZING|SIGNALING|STAGE_OUT)'
while scontrol -o show job "$render_job" 2> /dev/null | grep -Eq "$active" ||
      scontrol -o show job "$video_job" 2> /dev/null | grep -Eq "$active"; do
  sleep "$poll"
done
state=$(scontrol -o show job "$video_job" 2> /dev/null | grep -o 'JobState=[A-Z_]*' | cut -d= -f2 || true)
if [[ "$state" == COMPLETED ]]; then
  echo "$me: done: $frames frames in $outdir${video:+, video $video}" >&2
  exit 0
fi
echo "$me: the video job $video_job ended ${state:-in an unknown state} (log $log_dir/video-$video_job.log)" >&2
failed=""
while read -r line; do
  task=$(grep -o 'ArrayTaskId=[0-9]*' <<< "$line" | cut -d= -f2)
  st=$(grep -o 'JobState=[A-Z_]*' <<< "$line" | cut -d= -f2)
  [[ -n "$task" && "$st" != COMPLETED ]] || continue
  echo "$me: task $task (frames $((task * chunk))-$((task * chunk + chunk - 1))): $st, log $log_dir/render-${render_job}_$task.log" >&2
  failed+="${failed:+,}$task"
done < <(scontrol -o show job "$render_job" 2> /dev/null)
[[ -z "$failed" ]] || echo "$me: resubmit them with: $0 $(q "$script") $(q "$outdir") --chunks $failed ..." >&2
exit 4
