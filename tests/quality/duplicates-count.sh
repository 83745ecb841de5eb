#!/bin/sh
# Issue 11's code-quality measure: how many pairs of places in src/ share
# six or more same-shape lines, by the `duplicates` tool, and how many of
# them are not marked boilerplate.  Not part of `make check`: the tool is
# not a build dependency (it is installed on the project's own machine
# only); without it this exits 77 (skipped).  Run it as
#     make duplicates-count        or    sh tests/quality/duplicates-count.sh
# MAX_PAIRS=N and MAX_NOT_BOILERPLATE=N make it fail (exit 1) above N.
# Prints "pairs N", "not boilerplate N", then the non-boilerplate rows.
srcdir=${srcdir:-$(dirname "$0")/../..}
DUPLICATES=${DUPLICATES:-duplicates}
if ! command -v "$DUPLICATES" >/dev/null 2>&1; then
    echo "duplicates-count: SKIP: no '$DUPLICATES' program on PATH"
    exit 77
fi
out=$(cd "$srcdir/src" && "$DUPLICATES" --seconds 120 --most 200) || exit 1
case $out in
*incomplete:*) echo "duplicates-count: the tool did not finish:"; echo "$out" | grep incomplete; exit 1 ;;
esac
pairs=$(echo "$out" | sed -n '1s/^\([0-9][0-9]*\) pairs.*/\1/p')
[ -n "$pairs" ] || pairs=0 # "no duplicates (N files read)"
rows=$(echo "$out" | grep -c '^D[0-9]')
if [ "$rows" -ne "$pairs" ]; then
    echo "duplicates-count: $pairs pairs but $rows rows listed (raise --most)"
    exit 1
fi
notbp=$(echo "$out" | grep '^D[0-9]' | grep -vc 'boilerplate')
echo "pairs $pairs"
echo "not boilerplate $notbp"
echo "$out" | grep '^D[0-9]' | grep -v 'boilerplate'
if [ -n "$MAX_PAIRS" ] && [ "$pairs" -gt "$MAX_PAIRS" ]; then
    echo "duplicates-count: FAIL: $pairs pairs > $MAX_PAIRS"
    exit 1
fi
if [ -n "$MAX_NOT_BOILERPLATE" ] && [ "$notbp" -gt "$MAX_NOT_BOILERPLATE" ]; then
    echo "duplicates-count: FAIL: $notbp not boilerplate > $MAX_NOT_BOILERPLATE"
    exit 1
fi
exit 0
