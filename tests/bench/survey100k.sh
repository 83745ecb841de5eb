#!/bin/sh
# Benchmark (issue 7): survey + flatten + drag of a 100000-station survey.
#
#   BENDRIG=./bendrig BENCH=./tests/bench/bench-survey \
#     sh tests/bench/survey100k.sh [STATIONS] [LIMIT_S]      (or: make bench-survey)
#
# Generates a survey (a 10 km well: vertical to 1000 m, a 0 -> 90 deg build
# turning 20 -> 380 deg (through north) to 9000 m, horizontal to 10000 m) and
# a design on it.  BENCH (tests/bench/bench-survey.c) times the chain itself:
# read + minimum curvature, flatten, soft-string drag; the pass/fail is its
# total CPU time against LIMIT_S (default 0.5 s).  Then, for information, the
# three whole commands (`bendrig survey`, `flatten`, `drag`: start-up, read,
# compute and printing 100000-row tables) are timed too.  Exit 1 when the
# chain is over the limit.  Use an optimised, non-sanitizer build.
set -eu
: "${BENDRIG:=./bendrig}"
: "${BENCH:=./tests/bench/bench-survey}"
n=${1:-100000}
limit=${2:-0.5}
dir=$(mktemp -d "${TMPDIR:-/tmp}/bendrig-bench.XXXXXX")
trap 'rm -rf "$dir"' EXIT INT TERM

awk -v n="$n" 'BEGIN {
    print "md_m,inc_deg,azi_deg"
    for (i = 0; i < n; i++) {
        md = 10000.0 * i / (n - 1)
        if (md <= 1000) { inc = 0; azi = 20 }
        else if (md <= 9000) { f = (md - 1000) / 8000; inc = 90 * f; azi = 20 + 360 * f }
        else { inc = 90; azi = 20 }
        while (azi >= 360) azi -= 360
        printf "%.6f,%.6f,%.6f\n", md, inc, azi
    }
}' >"$dir/big.csv"
cat >"$dir/big.yaml" <<EOT
name: benchmark, $n stations
survey: big.csv
section: { from: 1000 m, to: 9000 m }
field: { string: 2-3/8 DP 4.85, friction: 0.25 }
lab: { bent_pipe_length: 10 m }
EOT

# Nanoseconds since the epoch.
now() { date +%s%N; }
run() {
    what=$1
    shift
    t0=$(now)
    "$BENDRIG" "$@" >"$dir/out.txt" 2>"$dir/err.txt" || {
        echo "bench: bendrig $* failed:" >&2
        cat "$dir/err.txt" >&2
        exit 2
    }
    t1=$(now)
    ms=$(( (t1 - t0) / 1000000 ))
    printf "  %-8s %6d ms  (%s lines of output)\n" "$what" "$ms" "$(wc -l <"$dir/out.txt")"
    total=$((total + t1 - t0))
}
echo "bench: $n stations, $(wc -c <"$dir/big.csv") bytes"
"$BENCH" "$dir/big.yaml" >"$dir/bench.txt" || exit 2
cat "$dir/bench.txt"
chain=$(awk '$1 == "total" { print $3 }' "$dir/bench.txt")

echo "whole commands (wall clock, including start-up and printing):"
total=0
run survey survey "$dir/big.csv"
run flatten flatten "$dir/big.csv" --from 1000 --to 9000
run drag drag "$dir/big.yaml"
echo "commands $((total / 1000000)) ms"
awk -v t="$chain" -v l="$limit" 'BEGIN { exit !(t <= l * 1000) }' || {
    echo "bench: FAILED: survey + flatten + drag took $chain ms CPU > $limit s"
    exit 1
}
echo "bench: ok: survey + flatten + drag of $n stations in $chain ms CPU (limit $limit s)"
