# bendrig sweep --cases (issue 16): a cases file with a unit in a header
# gives the same results as the --vary grid of the same values; a bad cell is
# reported at its line and column, and nothing is printed (exit 3); the
# file's row count times a --vary grid is the number of cases.
set -eu
D=../../designs/c47-buildup.yaml
printf '# friction and lab length\nfield.friction,lab.bent_pipe_length [m]\n0.2,8\n0.2,12\n0.3,8\n0.3,12\n' >"$TMP/cases.csv"
"$BENDRIG" sweep $D --cases "$TMP/cases.csv" >"$TMP/file.jsonl"
"$BENDRIG" sweep $D --vary field.friction=0.2,0.3 --vary 'lab.bent_pipe_length=8:12:4 m' >"$TMP/grid.jsonl"
cmp "$TMP/file.jsonl" "$TMP/grid.jsonl"
"$BENDRIG" sweep $D --cases "$TMP/cases.csv" --vary lab.counterweight.max_mass=300,400,500 --format csv >"$TMP/x.csv"
[ "$(wc -l <"$TMP/x.csv")" -eq 13 ]
printf 'field.friction\n0.2\n0.3\n1.4\n' >"$TMP/bad.csv"
rc=0
"$BENDRIG" sweep $D --cases "$TMP/bad.csv" >"$TMP/out" 2>"$TMP/err" || rc=$?
[ "$rc" -eq 3 ]
[ ! -s "$TMP/out" ]
grep -qx "bendrig: $TMP/bad.csv:4:1: error: friction must be between 0 and 1, got '1.4'" "$TMP/err"
grep -qx "bendrig: sweep: 1 of 3 cases did not run; nothing written" "$TMP/err"
printf 'field.friction,lab.bent_pipe_length\n0.2,\n' >"$TMP/blank.csv"
rc=0
"$BENDRIG" sweep $D --cases "$TMP/blank.csv" >"$TMP/out" 2>"$TMP/err" || rc=$?
[ "$rc" -eq 3 ]
grep -q "blank.csv:2:.*: error: lab.bent_pipe_length of case 1 is missing" "$TMP/err"
# the design from standard input (its files relative to the current folder),
# and --set under every case, give the same lines but for their provenance
noprov() { sed 's/,"provenance":{.*}$/}/' "$@"; }
(cd "$(dirname $D)" && "$BENDRIG" sweep - --vary field.friction=0.2,0.3 <c47-buildup.yaml) \
    >"$TMP/stdin.jsonl"
"$BENDRIG" sweep $D --vary field.friction=0.2,0.3 >"$TMP/file2.jsonl"
noprov "$TMP/stdin.jsonl" >"$TMP/stdin.np"
noprov "$TMP/file2.jsonl" >"$TMP/file2.np"
cmp "$TMP/stdin.np" "$TMP/file2.np"
grep -q '"design":{"path":"-",' "$TMP/stdin.jsonl"
"$BENDRIG" sweep $D --set 'lab.bent_pipe_length=12 m' --vary field.friction=0.2,0.3 >"$TMP/set.jsonl"
"$BENDRIG" sweep $D --vary field.friction=0.2,0.3 --vary 'lab.bent_pipe_length=12:12:1 m' |
    sed 's/,"lab.bent_pipe_length":"12 m"//' | noprov >"$TMP/vary12.jsonl"
noprov "$TMP/set.jsonl" >"$TMP/set.np"
cmp "$TMP/set.np" "$TMP/vary12.jsonl"
grep -q '"overrides":\["lab.bent_pipe_length=12 m"\]' "$TMP/set.jsonl"
