#!/bin/sh
# Benchmark (issue 12): `bendrig verify designs/c47-buildup.yaml` (both laws:
# the field string once, rk8pd since it is undamped, the rig under thesis and
# froude, the froude rig with its inertia trolley) and the main job `bendrig
# design` on the same design (which runs the same verification).
#
#   BENDRIG=./bendrig sh tests/bench/verify.sh [REPEAT] [VERIFY_S] [DESIGN_S]   (or: make bench-verify)
#
# Runs each REPEAT times (default 5) and reports the best wall time and the
# CPU time (user + system) of that run, against the targets VERIFY_S (default
# 1 s) and DESIGN_S (default 2 s).  Exit 1 when a best wall time is over its
# target.  Use an optimised, non-sanitizer build; the machine's other load
# counts (the CPU time shows what the program itself costs).
set -eu
: "${BENDRIG:=./bendrig}"
: "${srcdir:=.}"
n=${1:-5}
lim_v=${2:-1}
lim_d=${3:-2}
dir=$(mktemp -d "${TMPDIR:-/tmp}/bendrig-bench.XXXXXX")
trap 'rm -rf "$dir"' EXIT INT TERM
design=$srcdir/designs/c47-buildup.yaml

# best NAME CMD...: the best of n runs, "wall cpu" into $dir/NAME
best() {
    name=$1
    shift
    : >"$dir/$name.all"
    i=0
    while [ "$i" -lt "$n" ]; do
        /usr/bin/time -f '%e %U %S' -o "$dir/t" "$@" >/dev/null 2>"$dir/err" ||
            { cat "$dir/err"; exit 1; }
        awk '{ printf "%s %.2f\n", $1, $2 + $3 }' "$dir/t" >>"$dir/$name.all"
        i=$((i + 1))
    done
    sort -n "$dir/$name.all" | head -n 1 >"$dir/$name"
}

best verify "$BENDRIG" verify "$design"
best design "$BENDRIG" design "$design" -o "$dir/out"
# the main job wrote the verification it timed
test -s "$dir/out/hkl.csv" || { echo "design wrote no hkl.csv"; exit 1; }
awk -v n="$n" -v lv="$lim_v" -v ld="$lim_d" '
    FILENAME ~ /verify$/ { vw = $1; vc = $2 }
    FILENAME ~ /design$/ { dw = $1; dc = $2 }
    END {
        printf "verify (both laws): best of %d %.2f s wall, %.2f s CPU (target %g s)\n", n, vw, vc, lv
        printf "design (main job):  best of %d %.2f s wall, %.2f s CPU (target %g s)\n", n, dw, dc, ld
        bad = 0
        if (vw > lv) { printf "verify: over the target\n"; bad = 1 }
        if (dw > ld) { printf "design: over the target\n"; bad = 1 }
        exit bad
    }' "$dir/verify" "$dir/design"
