# The shipped Volve 15/9-F-12 example (issue 13 item 2): a 5 in string whose
# only passing chain is the collar `size --solve` found; the drillpipe and
# HWDP chains FAIL inside.  The main job recommends it and writes everything.
set -e
D=../../designs/volve-f12-buildup.yaml
"$BENDRIG" design "$D" -o "$TMP/out" >"$TMP/stdout"
grep -q '^recommended: 5 DP 19.50 field pipe, 4-3/4 DC chain$' "$TMP/stdout"
grep -q '^checks:      1 of 5 pairs pass$' "$TMP/stdout"
for f in size.csv drag.csv check.txt report.pdf layout.pdf; do test -s "$TMP/out/$f"; done
for p in '3-1/2 DP 15.50' '4 DP 15.70' '4-1/2 DP 20.00' '3-1/2 HWDP 25.30'; do
    grep -q "^ *5 DP 19.50 *$p *inside *FAIL" "$TMP/out/check.txt"
done
grep -q '^ *5 DP 19.50 *4-3/4 DC *inside *PASS' "$TMP/out/check.txt"
"$BENDRIG" size "$D" --solve --format csv | awk -F, '$3 == "yes" && $10 == "yes"' | grep -c . | grep -qx 1
# with drillpipe chain candidates only, nothing passes: the report's page 1
# says which chain would (the solve)
"$BENDRIG" report "$D" --set 'lab.chain_pipes=[3-1/2 DP 15.50, 4 DP 15.70, 4-1/2 DP 20.00]' -o "$TMP/r.pdf"
pdftotext -f 1 -l 1 "$TMP/r.pdf" - | tr '\n' ' ' >"$TMP/p1.txt"
grep -q 'No chain candidate does: 4-1/2 DP 20.00 fails on its mass 29.76 kg/m < 46.05 kg/m at OD 114.30 mm; 4 DP 15.70 fails on its mass' "$TMP/p1.txt"
grep -q 'lightest first: 80 mm BAR (bar, 39.46 kg/m' "$TMP/p1.txt"
