# No pair passes and the design simulates `chain: lab` (issue 13 item 7): the
# main job still writes the sizing, the checks, the report and the layout,
# says why there is no simulate.csv, says FAIL on page 1 and exits 1 (it exited 3
# and wrote nothing).  `bendrig simulate` alone still refuses.
set -e
rc=0
"$BENDRIG" design orderable/no-pass-sim.yaml -o "$TMP/out" >"$TMP/stdout" 2>"$TMP/stderr" || rc=$?
test "$rc" = 1
for f in size.csv drag.csv check.txt report.pdf layout.pdf; do test -s "$TMP/out/$f"; done
test ! -e "$TMP/out/simulate.csv" # hkl.csv is the verification (issue 12), written anyway
grep -q '^closest: *2-3/8 DP 4.85 field pipe, 2-7/8 DP 6.85 chain: FAIL' "$TMP/stdout"
grep -qF "simulation:  no simulate.csv: no pair with the field pipe passes the checks; hkl.csv and report section 7 simulate the closest pair (verify)" "$TMP/stdout"
test -s "$TMP/out/hkl.csv"
pdftotext "$TMP/out/report.pdf" - | grep -q 'Does the rig reproduce the field'
grep -q "$TMP/out/layout.pdf" "$TMP/stdout"
pdftotext -f 1 -l 1 "$TMP/out/report.pdf" - | tr '\n' ' ' >"$TMP/p1.txt"
grep -q 'FAIL: NO pair passes every check with the field pipe' "$TMP/p1.txt"
grep -q '0 of 1 (field pipe, chain pipe) pairs pass (fail no check)' "$TMP/p1.txt"
rc=0
"$BENDRIG" simulate orderable/no-pass-sim.yaml >/dev/null 2>"$TMP/sim.err" || rc=$?
test "$rc" = 3
grep -q 'no (field pipe, chain pipe) pair passes the checks' "$TMP/sim.err"
