#!/bin/sh
# Merge the row files of a batch run into one JSON-lines file in row order
# (doc/batch.md):
#
#   merge-rows.sh OUTDIR ROWS > all.jsonl
#
# Exits 1, naming them, when rows are missing (a job that failed or never
# ran: resubmit those), so a merged file is always the whole study.
set -eu
out=$1 rows=$2
missing=""
i=1
while [ "$i" -le "$rows" ]; do
    [ -f "$out/row-$i.jsonl" ] || missing="$missing $i"
    i=$((i + 1))
done
if [ -n "$missing" ]; then
    echo "merge-rows: missing rows:$missing" >&2
    exit 1
fi
i=1
while [ "$i" -le "$rows" ]; do
    cat "$out/row-$i.jsonl"
    i=$((i + 1))
done
