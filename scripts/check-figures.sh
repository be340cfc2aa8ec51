#!/usr/bin/env bash
# Fails when a document states one of the measured figures that only
# docs/figures.md (written by scripts/figures.sh) may hold, or links to a row
# of it that does not exist. Cheap: reads Markdown, runs no benchmark.
#   scripts/check-figures.sh [REPO_DIR]     # CTest: docs.figures_have_one_source
#   scripts/check-figures.sh --self-test    # CTest: docs.check_figures_self_test
# Checked in README.md and docs/*.md other than docs/figures.md, in prose and
# tables; code (fenced blocks and `spans`) is left out, since an example of a
# message (`35.2 frames/s`) is not a figure. The figures, one pattern each:
#   evaluation rates        "210,000 frames/s", "4.1 million frames/s", "6 100 script seconds per second"
#   time per evaluation     "4.7 µs CPU per frame"
#   whole-render times      "2.1 ms of wall time per frame", "1.19-1.23x what plain libpng"
#   speed-up against Cairo  "4.44x" on a line naming Cairo, "2x faster than Cairo"
#   peak memory per format  "139 MiB (PNG)"
#   test case counts        "55 in the table", "32 cases"
# Two things are not figures and pass: a bound ("render <= 1.25x the encode
# floor", ">= 200,000 frames/s": a target), and a sentence that names the
# commit its number was measured at (history: "before the sparse frame
# (349091b) peak RSS at 1920x1080 was 196.9 MiB (PNG)").
set -euo pipefail

# --self-test: the check on a made-up tree, so it is known to catch what it
# claims to and pass what it claims to (CTest: docs.check_figures_self_test).
if [ "${1:-}" = --self-test ]; then
  tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
  mkdir "$tmp/docs"
  echo '| <a id="pose"></a>`pose` | 337,568 frames/s, 4.44x faster than Cairo |' > "$tmp/docs/figures.md"
  cat > "$tmp/docs/bad.md" <<'DOC'
Pose evaluation: 4.7 µs CPU per frame, about 210,000
frames/s; gait alone 4.1 million frames/s; building 4 900–6 100 script seconds per second.
A render takes 2.1 ms of wall time per frame, 1.19-1.23x what plain libpng takes.
| PNG against Cairo | **4.44x** |
It peaks at 139 MiB (PNG). Its cases (55 in the table) and 32
cases more. See [pose](figures.md#nope).
DOC
  cat > "$tmp/README.md" <<'DOC'
Targets: render <= 1.25x the encode floor, >= 200,000 frames/s, >= 2x faster than Cairo.
Before the sparse frame (349091b) it peaked at 196.9 MiB (PNG).
Progress reads `35.2 frames/s`; pose evaluation: [figures.md#pose](docs/figures.md#pose).
```
dogwalk: wrote 480 frames in 13.6 s (35.3 frames/s)
```
DOC
  out=$("$0" "$tmp" 2>/dev/null) && { echo "self-test: the check passed a tree with figures in it" >&2; exit 1; }
  expected="docs/bad.md:1: time per evaluation: 4.7 µs CPU per frame
docs/bad.md:1: evaluation rate: 210,000 frames/s
docs/bad.md:2: evaluation rate: 4.1 million frames/s
docs/bad.md:2: evaluation rate: 4 900–6 100 script seconds per second
docs/bad.md:3: whole-render time: 2.1 ms of wall time per frame
docs/bad.md:3: ratio to a floor: 1.19-1.23x what plain libpng
docs/bad.md:4: speed-up against Cairo: 4.44x
docs/bad.md:5: peak memory: 139 MiB (PNG)
docs/bad.md:5: test case count: 55 in the table
docs/bad.md:5: test case count: 32 cases
docs/bad.md: links to figures.md#nope, which docs/figures.md does not have"
  if [ "$(sort <<< "$out")" != "$(sort <<< "$expected")" ]; then
    echo "self-test: expected" >&2; echo "$expected" >&2; echo "got" >&2; echo "$out" >&2; exit 1
  fi
  echo "check-figures self-test: ok"
  exit 0
fi

repo=${1:-$(dirname "$0")/..}
cd "$repo"
[ -f docs/figures.md ] || { echo "check-figures: docs/figures.md missing (scripts/figures.sh writes it)" >&2; exit 1; }

status=0
for doc in README.md docs/*.md; do
  [ "$doc" = docs/figures.md ] && continue
  # Fenced blocks blanked and inline code removed, line breaks kept, so a
  # figure broken over two lines is found and its line number is right.
  hits=$(perl -CSD -Mutf8 -0777 -ne '
    my @lines = split /\n/, $_, -1;
    my $fence = 0;
    for (@lines) {
      if (/^\s*(```|~~~)/) { $fence = !$fence; $_ = ""; next }
      $_ = "" if $fence;
    }
    my $text = join "\n", @lines;
    $text =~ s/`[^`]*`/"\n" x (() = $& =~ \/\n\/g)/ge;
    my @rules = (
      ["evaluation rate", qr/\d[\d,. \x{2013}-]*\s+(million\s+)?(frames|keyframes|script\s+seconds)(\/s|\s+per\s+second|\s+a\s+second)/i],
      ["time per evaluation", qr/\d[\d.,]*\s?(µs|us)\b[^.|]{0,20}\bper\s+frame/],
      ["whole-render time", qr/\d[\d.,]*\s?ms\s+(of\s+(wall|thread|CPU)\s+time\s+)?(per|a)\s+frame/],
      ["ratio to a floor", qr/\d[\d.,\x{2013}-]*\s?x\s+(what\s+plain\s+libpng|the\s+(encode\s+)?floor|OIIO\s+alone)/],
      ["speed-up against Cairo", qr/\d[\d.]*\s?(x|×|times)\s+faster\s+than\s+Cairo/],
      ["peak memory", qr/\d[\d.]*\s?MiB\s+\((PNG|EXR)\)/],
      ["test case count", qr/\b\d+\s+in\s+the\s+table\b|\b\d+\s+(bad-input\s+|catalogue\s+|bounds\s+)?cases\b/],
    );
    my $report = sub {
      my ($why, $at, $hit) = @_;
      # A bound is a target, not a figure: "<= 1.25x the encode floor", ">= 200,000 frames/s".
      return if substr($text, 0, $at) =~ /(<=|>=|<|>|\x{2264}|\x{2265})\s*$/;
      # History is not a rival figure: a sentence naming the commit it was
      # measured at ("before the sparse frame (349091b) ... 196.9 MiB (PNG)") may stay.
      my $from = rindex(substr($text, 0, $at), ". ");
      $from = 0 if $from < 0;
      my $to = index($text, ". ", $at + length($hit));
      $to = length($text) if $to < 0;
      return if substr($text, $from, $to - $from) =~ /\b(?=[0-9a-f]*[0-9])(?=[0-9a-f]*[a-f])[0-9a-f]{7,40}\b/;
      my $line = 1 + (() = substr($text, 0, $at) =~ /\n/g);
      $hit =~ s/\s+/ /g;
      print "$line: $why: $hit\n";
    };
    for my $rule (@rules) {
      my ($why, $re) = @$rule;
      while ($text =~ /$re/g) { $report->($why, $-[0], $&) }
    }
    # A speed-up on a line that names Cairo: "4.44x", "4.4-4.6x".
    while ($text =~ /^.*Cairo.*$/mg) {
      my ($start, $row) = ($-[0], $&);
      while ($row =~ /\d[\d.\x{2013}-]*\s?(x|×)(?=[\s,;).*]|$)/g) {
        $report->("speed-up against Cairo", $start + $-[0], $&);
      }
    }
  ' "$doc" | sort -n)
  if [ -n "$hits" ]; then
    status=1
    while IFS= read -r hit; do echo "$doc:$hit"; done <<< "$hits"
  fi
  # Every link to a row of docs/figures.md names an id the file has.
  for id in $(grep -o 'figures\.md#[A-Za-z0-9_-]*' "$doc" | sed 's/.*#//' | sort -u); do
    grep -q "<a id=\"$id\"></a>" docs/figures.md || { echo "$doc: links to figures.md#$id, which docs/figures.md does not have"; status=1; }
  done
done
if [ "$status" != 0 ]; then
  echo "check-figures: the figures above belong in docs/figures.md (scripts/figures.sh writes it);" >&2
  echo "link to its row instead, e.g. [docs/figures.md#pose-poseevaluate](figures.md#pose-poseevaluate)" >&2
fi
exit "$status"
