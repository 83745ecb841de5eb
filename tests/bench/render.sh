#!/bin/sh
# Benchmark of the renderers (issue 6), not a test: prints timings.
#
#   tests/bench/render.sh [BENDRIG]      (default: ./bendrig)
#
# Renders the C-47 report and layout RUNS times each and prints, per run,
# the wall time (elapsed) and the process CPU time (user + sys) of
# `bendrig report` and `bendrig layout` (each includes loading the design,
# sizing, checks and every drag model), their sum, and `bendrig size`
# (the same computation without drawing) for comparison.
# Target: both PDFs for C-47 in under 0.5 s together.
set -eu
here=$(cd "$(dirname "$0")/../.." && pwd)
bendrig=${1:-./bendrig}
runs=${RUNS:-10}
design="$here/designs/c47-buildup.yaml"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/bendrig-bench.XXXXXX")
trap 'rm -rf "$tmp"' EXIT INT TERM

# "elapsed cpu" in ms per run of "$@", over $runs runs.
measure() {
    /usr/bin/time -f "%e %U %S" sh -c 'i=0; while [ $i -lt '"$runs"' ]; do "$@" >/dev/null; i=$((i+1)); done' \
        sh "$@" 2>&1 >/dev/null | tail -n 1 |
        awk -v n="$runs" '{ printf "%.0f %.0f", $1 * 1000 / n, ($2 + $3) * 1000 / n }'
}

set -- $(measure "$bendrig" report "$design" -o "$tmp/report.pdf")
report_wall=$1 report_cpu=$2
set -- $(measure "$bendrig" layout "$design" -o "$tmp/layout.pdf")
layout_wall=$1 layout_cpu=$2
set -- $(measure "$bendrig" size "$design")
size_wall=$1 size_cpu=$2
pages=$(pdfinfo "$tmp/report.pdf" 2>/dev/null | sed -n 's/^Pages: *//p')

echo "# per run, mean of $runs runs (ms): wall  cpu"
printf 'report (%s pages)        %6s %6s\n' "${pages:-?}" "$report_wall" "$report_cpu"
printf 'layout                   %6s %6s\n' "$layout_wall" "$layout_cpu"
printf 'both PDFs                %6s %6s   (target < 500 ms)\n' \
    $((report_wall + layout_wall)) $((report_cpu + layout_cpu))
printf 'size (no drawing)        %6s %6s\n' "$size_wall" "$size_cpu"
