#!/bin/sh
# Benchmark of the dynamic chain (issue 5), not a test: prints timings.
#
#   tests/bench/chain-bench.sh [BENDRIG]      (default: ./bendrig)
#
# 1. Whole-process CPU time (user + sys) of `bendrig simulate` on the thesis
#    case (designs/thesis-chain.yaml: 4 blocks, 30 s, stepwise), averaged over
#    RUNS runs, and of `bendrig --version` (program start-up alone) for
#    comparison.  Target: under 20 ms.
# 2. `bendrig bench`: chain_run alone on the thesis case and on field strings
#    of 10, 100, 1000 and 5000 joints over 60 s; the cost column
#    (us per block per simulated second) stays flat = linear growth.
#    Target: 1000 joints over 60 s under 2 s.
set -eu
here=$(cd "$(dirname "$0")/../.." && pwd)
bendrig=${1:-./bendrig}
runs=${RUNS:-50}
design="$here/designs/thesis-chain.yaml"

# CPU seconds of running "$@" $runs times, from the shell's children times.
cpu_of() {
    /usr/bin/time -f "%U %S" sh -c 'i=0; while [ $i -lt '"$runs"' ]; do "$@" >/dev/null; i=$((i+1)); done' \
        sh "$@" 2>&1 >/dev/null | tail -n 1 | awk -v n="$runs" '{ printf "%.1f", ($1 + $2) * 1000 / n }'
}

echo "# process CPU time per run (ms), mean of $runs runs"
echo "simulate thesis-chain.yaml (stepwise): $(cpu_of "$bendrig" simulate "$design") ms"
echo "simulate --format json:                $(cpu_of "$bendrig" simulate "$design" --format json) ms"
echo "bendrig --version (start-up only):     $(cpu_of "$bendrig" --version) ms"
echo
echo "# bendrig bench (chain_run only, process CPU time)"
# shellcheck disable=SC2086
"$bendrig" bench ${BENCH_ARGS:-}
