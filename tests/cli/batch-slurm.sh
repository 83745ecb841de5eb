# The Slurm job-array example (tests/batch/slurm-sweep.sbatch, doc/batch.md;
# issue 16) run by hand, SLURM_ARRAY_TASK_ID set for each of 20 rows: the
# merged rows equal one `bendrig sweep --cases`; a task outside the array or
# without its id fails; a row whose value the design refuses exits 3 and
# leaves no file.
set -eu
D=$srcdir/designs/c47-buildup.yaml
B=$srcdir/tests/batch
cp "$B/example-cases.csv" "$TMP/cases.csv"
export DESIGN="$D" CASES="$TMP/cases.csv" OUT="$TMP/out"
i=1
while [ $i -le 20 ]; do
    SLURM_ARRAY_TASK_ID=$i sh "$B/slurm-sweep.sbatch"
    i=$((i + 1))
done
sh "$B/merge-rows.sh" "$TMP/out" 20 >"$TMP/all.jsonl"
"$BENDRIG" sweep "$D" --cases "$TMP/cases.csv" >"$TMP/one.jsonl"
cmp "$TMP/all.jsonl" "$TMP/one.jsonl"
if SLURM_ARRAY_TASK_ID=21 sh "$B/slurm-sweep.sbatch" 2>/dev/null; then exit 1; fi
if (unset SLURM_ARRAY_TASK_ID; sh "$B/slurm-sweep.sbatch") 2>/dev/null; then exit 1; fi
printf 'field.friction\n0.2\n1.4\n' >"$TMP/bad.csv"
rc=0
CASES="$TMP/bad.csv" OUT="$TMP/bad" SLURM_ARRAY_TASK_ID=2 sh "$B/slurm-sweep.sbatch" 2>"$TMP/err" || rc=$?
[ "$rc" -eq 3 ]
[ ! -e "$TMP/bad/row-2.jsonl" ]
grep -q "bad.csv:3:1: error: friction must be between 0 and 1" "$TMP/err"
