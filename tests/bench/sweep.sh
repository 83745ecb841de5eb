#!/bin/sh
# Benchmark (issue 16): 1000 cases of size + check in one `bendrig sweep`.
#
#   BENDRIG=./bendrig sh tests/bench/sweep.sh [CASES] [LIMIT_S] [JOBS]   (or: make bench-sweep)
#
# Varies field.friction of designs/c47-buildup.yaml over CASES values (default
# 1000) and times the whole command (wall clock: load once, CASES x (design
# copy + overrides + sizing + checks) on JOBS workers, default every core,
# results in case order).  Checks that CASES JSON lines came out and that -j 1
# gives the same bytes, then compares the wall time with LIMIT_S (default
# 10 s).  Exit 1 when over the limit.  Use an optimised, non-sanitizer build
# (the machine's other load counts: run it on a quiet machine).
set -eu
: "${BENDRIG:=./bendrig}"
: "${srcdir:=.}"
n=${1:-1000}
limit=${2:-10}
jobs=${3:-}
dir=$(mktemp -d "${TMPDIR:-/tmp}/bendrig-bench.XXXXXX")
trap 'rm -rf "$dir"' EXIT INT TERM
design=$srcdir/designs/c47-buildup.yaml
# n values from 0.10 up to 0.40 - step: step = 0.3 / n
step=$(awk -v n="$n" 'BEGIN { printf "%.12g", 0.3 / n }')
range="field.friction=0.1:$(awk -v n="$n" -v s="$step" 'BEGIN { printf "%.12g", 0.1 + (n - 1) * s }'):$step"
jopt=${jobs:+-j $jobs}

t0=$(date +%s.%N)
# shellcheck disable=SC2086
"$BENDRIG" sweep "$design" --vary "$range" $jopt >"$dir/all.jsonl"
t1=$(date +%s.%N)
got=$(wc -l <"$dir/all.jsonl")
[ "$got" -eq "$n" ] || { echo "sweep: $got lines, want $n"; exit 1; }
"$BENDRIG" sweep "$design" --vary "$range" -j 1 >"$dir/one.jsonl"
t2=$(date +%s.%N)
cmp -s "$dir/all.jsonl" "$dir/one.jsonl" || { echo "sweep: -j 1 differs"; exit 1; }
awk -v a="$t0" -v b="$t1" -v c="$t2" -v n="$n" -v lim="$limit" -v j="${jobs:-all cores}" 'BEGIN {
    w = b - a; printf "sweep: %d cases of size + check in %.2f s on %s (%.2f ms per case); -j 1: %.2f s\n", n, w, j, 1000 * w / n, c - b
    if (w > lim) { printf "sweep: over the limit of %g s\n", lim; exit 1 }
    printf "sweep: under the limit of %g s\n", lim
}'
