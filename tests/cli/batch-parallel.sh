# The GNU parallel example (tests/batch/parallel-sweep.sh, doc/batch.md;
# issue 16) on a 20-row cases file: the first pass loses row 7 (a wrapper
# makes its job exit 4 while a marker exists, as a crashed node would), the
# merge refuses the incomplete set, --resume-failed reruns row 7 alone, and
# the merged rows equal one `bendrig sweep --cases` of the whole file.  Rows
# whose checks FAIL (pass 0 at high friction) are jobs that exited 0.
# The rows: tests/batch/example-cases.csv.
set -eu
D=$srcdir/designs/c47-buildup.yaml
B=$srcdir/tests/batch
cp "$B/example-cases.csv" "$TMP/cases.csv"
cat >"$TMP/flaky" <<EOS
#!/bin/sh
prev=
for a; do
    if [ "\$prev" = --rows ] && [ "\$a" = 7 ] && [ -e "$TMP/break" ]; then exit 4; fi
    prev=\$a
done
exec "$BENDRIG" "\$@"
EOS
chmod +x "$TMP/flaky"
export PARALLEL_HOME="$TMP/.parallel"
touch "$TMP/break"
rc=0
BENDRIG="$TMP/flaky" sh "$B/parallel-sweep.sh" "$D" "$TMP/cases.csv" "$TMP/out" --will-cite \
    -j 2 --tmpdir "$TMP" || rc=$?
[ "$rc" -eq 1 ] # parallel: one job failed
[ ! -e "$TMP/out/row-7.jsonl" ]
[ -e "$TMP/out/row-8.jsonl" ]
[ "$(awk 'NR > 1' "$TMP/out/joblog" | wc -l)" -eq 20 ]
rc=0
sh "$B/merge-rows.sh" "$TMP/out" 20 >"$TMP/all.jsonl" 2>"$TMP/merge.err" || rc=$?
[ "$rc" -eq 1 ]
grep -qx "merge-rows: missing rows: 7" "$TMP/merge.err"
rm "$TMP/break"
BENDRIG="$TMP/flaky" sh "$B/parallel-sweep.sh" "$D" "$TMP/cases.csv" "$TMP/out" --will-cite \
    -j 2 --tmpdir "$TMP" --resume-failed
# the second pass ran row 7 only: 21 jobs logged, the last one row 7 with exit 0
[ "$(awk 'NR > 1' "$TMP/out/joblog" | wc -l)" -eq 21 ]
awk -F '\t' 'END { if ($1 != 7 || $7 != 0) exit 1 }' "$TMP/out/joblog"
sh "$B/merge-rows.sh" "$TMP/out" 20 >"$TMP/all.jsonl"
"$BENDRIG" sweep "$D" --cases "$TMP/cases.csv" >"$TMP/one.jsonl"
cmp "$TMP/all.jsonl" "$TMP/one.jsonl"
# some rows FAIL every pair and still exited 0
grep -q '"pass":0,' "$TMP/all.jsonl"
[ "$(awk -F '\t' 'NR > 1 && $7 != 0' "$TMP/out/joblog" | wc -l)" -eq 1 ] # only the lost row 7
