# A design where no pipe pair passes: the job still writes everything, says
# so in the summary, and exits 1 like `bendrig check`.
set -e
rc=0
"$BENDRIG" design size/tight-blocks.yaml -o "$TMP/out" >"$TMP/stdout" 2>"$TMP/stderr" || rc=$?
test "$rc" = 1
grep -q '^checks: *0 of 1 pairs pass$' "$TMP/stdout"
grep -q '^closest: .*: FAIL (no pair with the field pipe passes every check' "$TMP/stdout"
test -s "$TMP/out/report.pdf"
pdftotext "$TMP/out/report.pdf" - | grep -q 'NO pair passes every check'
