# Sourced by scripts/parallel-render.sh and scripts/slurm-render.sh: the checks
# both farm paths make before anything runs or is queued. Expects $me, die(),
# $dogwalk (may be empty), $script and the array render_args; sets $dogwalk and
# $script to absolute paths, $frames, $fps and $format from `dogwalk check`
# (--format among the render options wins), and renders frame 0 with the
# render options into a temporary folder, so a bad script or option is refused
# here with dogwalk's own message and exit code.

# The nodes run what this machine names, by absolute path.
if [[ -z "$dogwalk" ]]; then
  dogwalk=$(command -v dogwalk) || die "dogwalk is not on PATH; install it or pass --dogwalk PATH"
fi
[[ -x "$dogwalk" ]] || die "--dogwalk $dogwalk is not an executable file"
dogwalk=$(cd "$(dirname "$dogwalk")" && pwd)/$(basename "$dogwalk")
[[ -f "$script" ]] || die "$script: no such file" 2
script=$(cd "$(dirname "$script")" && pwd)/$(basename "$script")

# The script as `dogwalk check` sees it; its refusal is passed on verbatim.
preflight_err=$(mktemp)
preflight_probe=$(mktemp -d)
trap 'rm -rf "$preflight_err" "$preflight_probe"' EXIT
summary=$("$dogwalk" check "$script" 2> "$preflight_err") || { code=$?; cat "$preflight_err" >&2; exit "$code"; }
frames=$(awk '$1 == "frames" { print $2 }' <<< "$summary")
fps=$(awk '$1 == "fps" { print $2 }' <<< "$summary")
format=$(awk '$1 == "format" { print $2 }' <<< "$summary")
[[ "$frames" =~ ^[0-9]+$ && -n "$fps" && -n "$format" ]] ||
  die "cannot read frames, fps and format from \`dogwalk check $script\`"
for ((i = 0; i < ${#render_args[@]}; i++)); do
  case "${render_args[i]}" in
    --format) format="${render_args[i + 1]:-}" ;;
    --format=*) format="${render_args[i]#--format=}" ;;
  esac
done

# Frame 0 with the render options, so a bad option fails here, not in every chunk.
"$dogwalk" render "$script" --frames 0 --threads 1 --quiet --output "$preflight_probe/probe.%04d.$format" \
    "${render_args[@]}" 2> "$preflight_err" || { code=$?; cat "$preflight_err" >&2; exit "$code"; }
