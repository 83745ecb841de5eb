# bendrig simulate: CSV time series of the thesis case (issue 5), options after
# DESIGN, -o writes the file atomically, --blocks adds x and v per block.
set -e
d=../../designs/thesis-chain.yaml
"$BENDRIG" simulate "$d" -o "$TMP/hkl.csv"
test "$(head -n 1 "$TMP/hkl.csv")" = "time [s],bpos [m],hkl [N]"
# 0 .. 30 s every 0.1 s: 301 samples and the header
test "$(wc -l <"$TMP/hkl.csv")" -eq 302
# stepwise maximum 5046.53 N at 13.1 s (issue 5: 5046.6 N from ode45), travel 55.5 mm
# (times in full: 13.100000000000001 is 131 steps of 0.1 s)
awk -F, '$1 > 13.0999 && $1 < 13.1001 { ok = ($3 > 5046.4 && $3 < 5046.7) } END { exit !ok }' "$TMP/hkl.csv"
awk -F, '$1 > 29.9999 && $1 < 30.0001 { ok = ($2 > 0.05549 && $2 < 0.05551) } END { exit !ok }' "$TMP/hkl.csv"
# stdout is the same text
"$BENDRIG" simulate "$d" | cmp - "$TMP/hkl.csv"
# --blocks: x1 v1 .. x4 v4; block 4 moves 55.21 mm up (x is MD, positive downward)
"$BENDRIG" simulate --blocks "$d" >"$TMP/blocks.csv"
test "$(head -n 1 "$TMP/blocks.csv")" = \
  "time [s],bpos [m],hkl [N],x1 [m],v1 [m/s],x2 [m],v2 [m/s],x3 [m],v3 [m/s],x4 [m],v4 [m/s]"
awk -F, '$1 > 29.9999 && $1 < 30.0001 { ok = ($10 < -0.05516 && $10 > -0.05526) } END { exit !ok }' "$TMP/blocks.csv"
# field units: hkl in lbf
"$BENDRIG" simulate "$d" --units field | head -n 1 | grep -q 'hkl \[lbf\]'
# a failed run leaves no output file behind
if "$BENDRIG" simulate sim/typo.yaml -o "$TMP/bad.csv" 2>/dev/null; then exit 1; fi
test ! -e "$TMP/bad.csv"
# --format table prints an aligned table with the same samples
"$BENDRIG" simulate "$d" --format table | grep -q '^ *13.10 '
