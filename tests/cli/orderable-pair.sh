# --pair FIELD,CHAIN (issue 13 item 1) picks the pair for check, simulate,
# verify, layout, report and design alike; C-47 keeps its own string,
# 2-3/8 DP 4.85, as the recommended field pipe.  (verify: verify-pair-*.)
set -e
P="2-3/8 DP 4.85,3-1/2 DP 9.50"
D=../../designs/c47-buildup.yaml
"$BENDRIG" design "$D" -o "$TMP/rec" >"$TMP/rec.txt"
grep -q '^recommended: 2-3/8 DP 4.85 field pipe, 2-7/8 DP 6.85 chain$' "$TMP/rec.txt"
# check: the named pair passes, so exit 0; the JSON names every pair as before
"$BENDRIG" check "$D" --pair "$P" >"$TMP/check.txt"
"$BENDRIG" check "$D" --pair " 2-3/8 DP 4.85 , 3-1/2 DP 9.50 " >/dev/null
# design: the summary, size.csv and the report are of that pair (5 blocks of 1.021 m)
"$BENDRIG" design "$D" --pair "$P" -o "$TMP/out" >"$TMP/design.txt"
grep -q '^pair:        2-3/8 DP 4.85 field pipe, 3-1/2 DP 9.50 chain$' "$TMP/design.txt"
grep -q '5 blocks of 1.021 m' "$TMP/design.txt"
pdftotext "$TMP/out/report.pdf" - | tr '\n' ' ' | grep -q '2-3/8 DP 4.85 field pipe with a 3-1/2 DP 9.50 chain: 5 blocks of 1.021 m'
# report and layout alone draw the same pair
"$BENDRIG" report "$D" --pair "$P" -o "$TMP/r.pdf"
pdftotext "$TMP/r.pdf" - | tr '\n' ' ' | grep -q '2-3/8 DP 4.85 field pipe with a 3-1/2 DP 9.50 chain'
"$BENDRIG" layout "$D" --pair "$P" -o "$TMP/l.pdf"
pdftotext "$TMP/l.pdf" - | grep -q '3-1/2 DP 9.50'
if pdftotext "$TMP/l.pdf" - | grep -q '2-7/8 DP 6.85'; then exit 1; fi
# simulate: a `chain: lab` design simulates the named pair's chain (4 blocks
# of the 2-7/8 DP 6.85 pair there, 5 + 1 entries here: differs from the default)
"$BENDRIG" simulate sim/c47-lab.yaml --format json >"$TMP/s0.json"
"$BENDRIG" simulate sim/c47-lab.yaml --pair "2-3/8 DP 4.85,2-7/8 DP 6.85" --format json >"$TMP/s1.json"
"$BENDRIG" simulate sim/c47-lab.yaml --pair "2-3/8 DP 4.85,3-1/2 DP 9.50" --format json >"$TMP/s2.json"
cmp -s "$TMP/s0.json" "$TMP/s2.json" # the recommended pair there is this one
if cmp -s "$TMP/s1.json" "$TMP/s2.json"; then exit 1; fi
# verify takes the common option too (one parser: cmd.c)
"$BENDRIG" help verify | grep -q -- '--pair FIELD,CHAIN  *this (field pipe, chain pipe) pair instead'
# a failing pair is drawn and run, and the exit status says it fails
rc=0
"$BENDRIG" check "$D" --pair "2-3/8 DP 4.85,2-3/8 DP 4.85" >/dev/null || rc=$?
test "$rc" = 1
rc=0
"$BENDRIG" design "$D" --pair "2-3/8 DP 4.85,2-3/8 DP 4.85" -o "$TMP/f" >"$TMP/f.txt" || rc=$?
test "$rc" = 1
grep -q '^pair:        2-3/8 DP 4.85 field pipe, 2-3/8 DP 4.85 chain: FAIL (it fails a check)$' "$TMP/f.txt"
pdftotext "$TMP/f/report.pdf" - | tr '\n' ' ' | grep -q 'FAIL: this pair, chosen with --pair, fails a check'
