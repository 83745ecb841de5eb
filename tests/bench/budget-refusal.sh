#!/bin/sh
# Benchmark of the simulation budget (issue 17 item 5), not a test: prints how
# long each expensive input of the issue takes to be refused (wall clock of
# the whole process, which exits 3 before integrating anything).
#
#   tests/bench/budget-refusal.sh [BENDRIG]      (default: ./bendrig)
set -u
here=$(cd "$(dirname "$0")/../data" && pwd)
bendrig=$(cd "$(dirname "${1:-./bendrig}")" && pwd)/$(basename "${1:-./bendrig}")
tmp=$(mktemp -d "${TMPDIR:-/tmp}/budget-refusal.XXXXXX")
trap 'rm -rf "$tmp"' EXIT INT TERM
cp "$here/fit/small.yaml" "$tmp/hourly.yaml"
awk 'BEGIN { print "time [s],bpos [m],hkl [N],bottom [N]";
             for (i = 0; i < 10000; i++) printf "%d,%.6f,5300,4200\n", i * 3600, i < 2 ? 0 : 1e-6 * (i - 1) * 3600 }' \
    >"$tmp/small-log.csv"
# Milliseconds of wall clock of "$@" (its exit status in $tmp/rc).
ms_of() {
    t0=$(date +%s%N)
    "$@" >/dev/null 2>&1
    echo $? >"$tmp/rc"
    t1=$(date +%s%N)
    echo $(((t1 - t0) / 1000000))
}
cd "$here" || exit 1
echo "# refused before integrating: wall-clock ms (exit status)"
for c in "simulate budget/hold-interval.yaml" \
         "simulate budget/k-tanh.yaml --stepper rk8pd" \
         "simulate budget/spring.yaml --stepper rk8pd" \
         "simulate sim/c47-field.yaml --field --joint 0.03 --stepper rk8pd" \
         "fit $tmp/hourly.yaml"; do
    # shellcheck disable=SC2086
    ms=$(ms_of "$bendrig" $c)
    echo "$ms ms (exit $(cat "$tmp/rc")): bendrig $c"
done
