#!/bin/sh
# Benchmark of the implicit chain stepper (issue 19), not a test: prints timings.
#
#   tests/bench/c47-implicit.sh [BENDRIG]      (default: ./bendrig)
#
# The C-47 field string (tests/bench/c47-field-300s.yaml: 2-3/8 in drillpipe,
# one block per joint, tripped out at 0.1 m/s for 300 s):
# 1. 9.1 m joints (477 blocks) with rk8pd and with the implicit stepper: CPU
#    time of each whole `bendrig simulate`, and the largest relative HKL
#    difference over the 601 output times.  Targets: implicit under 0.3 s,
#    HKL within 0.1 %.
# 2. 3 m joints (1446 blocks), implicit: the time ratio to 9.1 m (target at
#    most 3.5 for 3.0 times the blocks: linear cost); 27 m stands (162
#    blocks) with both steppers for scale.
# 3. The same 477-block string undamped (simulation.damping 0): rk8pd, the
#    implicit stepper and auto (the default), CPU and the largest HKL
#    difference from rk8pd.  Targets: auto within 1e-5 of rk8pd's HKL
#    (relative) and no slower than rk8pd (auto takes rk8pd for an undamped
#    chain: TR-BDF2 damps the waves that ring there).
# The 1000-block, 60 s figure (target 0.2 s) is `bendrig bench`'s "field 1000
# joints" row (chain_run alone).
set -eu
here=$(cd "$(dirname "$0")" && pwd)
bendrig=${1:-./bendrig}
design="$here/c47-field-300s.yaml"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/c47-implicit.XXXXXX")
trap 'rm -rf "$tmp"' EXIT INT TERM

# CPU seconds (user + sys) of one run of "$@", the mean of RUNS runs (default 5:
# /usr/bin/time counts in 10 ms), its stdout to $tmp/last.csv.
runs=${RUNS:-5}
cpu_of() {
    /usr/bin/time -f "%U %S" sh -c 'i=0; while [ $i -lt '"$runs"' ]; do "$@" >"'"$tmp"'/last.csv"; i=$((i+1)); done' \
        sh "$@" 2>"$tmp/time"
    tail -n 1 "$tmp/time" | awk -v n="$runs" '{ printf "%.3f", ($1 + $2) / n }'
}

# Largest |a - b| / b over the HKL column of two simulate CSVs (%).
diff_of() {
    paste -d, "$1" "$2" | awk -F, 'NR > 1 { d = ($3 - $6) / $6; if (d < 0) d = -d; if (d > m) m = d }
        END { printf "%.2e", m * 100 }'
}

t_imp=$(cpu_of "$bendrig" simulate "$design" --stepper implicit)
cp "$tmp/last.csv" "$tmp/imp.csv"
t_ref=$(cpu_of "$bendrig" simulate "$design" --stepper rk8pd)
cp "$tmp/last.csv" "$tmp/ref.csv"
t_auto=$(cpu_of "$bendrig" simulate "$design")
t_imp3=$(cpu_of "$bendrig" simulate "$design" --stepper implicit --joint 3m)
t_imp27=$(cpu_of "$bendrig" simulate "$design" --stepper implicit --joint 27m)
t_ref27=$(cpu_of "$bendrig" simulate "$design" --stepper rk8pd --joint 27m)
undamped="$tmp/undamped.yaml"
sed -e 's|^  damping: .*|  damping: 0 N*s/m|' -e "s|\.\./\.\./designs|$here/../../designs|" "$design" >"$undamped"
u_ref=$(cpu_of "$bendrig" simulate "$undamped" --stepper rk8pd)
cp "$tmp/last.csv" "$tmp/uref.csv"
u_imp=$(cpu_of "$bendrig" simulate "$undamped" --stepper implicit)
cp "$tmp/last.csv" "$tmp/uimp.csv"
u_auto=$(cpu_of "$bendrig" simulate "$undamped")
cp "$tmp/last.csv" "$tmp/uauto.csv"
echo "# C-47 field string, 300 s trip, process CPU time"
echo "27 m stands (162 blocks), rk8pd:     $t_ref27 s"
echo "27 m stands (162 blocks), implicit:  $t_imp27 s"
echo "9.1 m joints (477 blocks), rk8pd:    $t_ref s"
echo "9.1 m joints (477 blocks), implicit: $t_imp s (target < 0.3 s)"
echo "9.1 m joints, auto (picks implicit): $t_auto s"
echo "HKL implicit vs rk8pd, worst of 601 output times: $(diff_of "$tmp/imp.csv" "$tmp/ref.csv") % (target < 0.1 %)"
echo "# the same string undamped"
echo "undamped, rk8pd:    $u_ref s"
echo "undamped, implicit: $u_imp s, HKL within $(diff_of "$tmp/uimp.csv" "$tmp/uref.csv") % of rk8pd"
echo "undamped, auto:     $u_auto s, HKL within $(diff_of "$tmp/uauto.csv" "$tmp/uref.csv") % of rk8pd (target < 1e-3 %, no slower than rk8pd)"
echo "3 m joints (1446 blocks), implicit:  $t_imp3 s, $(echo "$t_imp3 $t_imp" | awk '{ printf "%.2f", $1 / $2 }') x the 9.1 m time (target <= 3.5 x)"
