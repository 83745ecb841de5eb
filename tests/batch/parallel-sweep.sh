#!/bin/sh
# Fan a cases file out with GNU parallel, one job per row (doc/batch.md).
#
#   parallel-sweep.sh DESIGN CASES OUTDIR [PARALLEL OPTIONS...]
#
# Runs `bendrig sweep DESIGN --cases CASES --rows N -o OUTDIR/row-N.jsonl`
# for every row N, logging each job in OUTDIR/joblog.  Run it again with
# --resume-failed to rerun only the rows whose job failed (or never ran);
# add -S host1,host2 (and --sshdelay, --transferfile) to spread over
# machines that share the files.  A row's file is written whole or not at
# all (-o renames into place), and the job exits 0 even when the row's
# checks FAIL (that is data in the line): only a row that could not run
# (exit 3: its values refused; 4: system) counts as failed.
set -eu
: "${BENDRIG:=bendrig}"
design=$1 cases=$2 out=$3
shift 3
mkdir -p "$out"
# data rows: every line that is not blank, a comment or the header
rows=$(grep -cv '^[[:space:]]*\(#\|$\)' "$cases")
rows=$((rows - 1))
seq 1 "$rows" | parallel --joblog "$out/joblog" "$@" \
    "$BENDRIG" sweep "$design" --cases "$cases" --rows {} -j 1 -o "$out/row-{}.jsonl"
