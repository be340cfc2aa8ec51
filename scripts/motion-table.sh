#!/usr/bin/env bash
# Prints docs/motion.md section 8's table: `dogwalk check --motion` at the six
# speeds the motion-realism issue names, each script easing from a stand to the
# speed over 2.5 s and holding it to 10 s. Each cell is the figure, the real
# dog's range in brackets, in bold and marked `out` when outside it.
#   scripts/motion-table.sh [BUILD_DIR]      (default: build)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
speeds=(0.6 0.9 2.0 2.4 3.5 6)
for v in "${speeds[@]}"; do
  printf '0 0\n0.5 0 ease\n3 %s\n10 %s\n' "$v" "$v" > "$tmp/v$v.txt"
  "$build/dogwalk" check --motion "$tmp/v$v.txt" > "$tmp/v$v.out"
done
python3 - "$tmp" "${speeds[@]}" <<'PY'
import re, sys
folder, speeds = sys.argv[1], sys.argv[2:]
# A figure line: name, value, unit, "real dog", range or "-", then ok / OUT.
line = re.compile(r'^  (.+?)\s+(-?[0-9.]+) (\S+)\s+real dog (.+?)\s*(ok|OUT)?\s*$')
names, units, cells = [], {}, {}
for v in speeds:
    in_block = False
    for text in open(f'{folder}/v{v}.out'):
        if text.startswith(('walk at', 'trot at', 'gallop at')):
            if in_block:
                break  # the first steady gait of the script is the one held
            in_block = True
            continue
        m = line.match(text.rstrip('\n')) if in_block else None
        if not m:
            continue
        name, value, unit, real, verdict = m.groups()
        if name not in units:
            names.append(name)
            units[name] = unit
        shown = f'{float(value):.3g}'
        if shown == '-0':
            shown = '0'
        real = real.strip()
        cell = shown if real == '-' else f'{shown} ({real.replace(" - ", "–")})'
        cells[(name, v)] = f'**{cell}** out' if verdict == 'OUT' else cell
print('| figure | unit | ' + ' | '.join(f'{v} m/s' for v in speeds) + ' |')
print('|---|---|' + '---|' * len(speeds))
for name in names:
    print(f'| {name} | {units[name]} | ' + ' | '.join(cells.get((name, v), '') for v in speeds) + ' |')
PY
