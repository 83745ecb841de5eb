# A design whose only pair needs rigid 2.36 m blocks (thesis Table 6: three
# 2-7/8 in blocks) in the C-47 bend: the tightest lab radius is 6.86 m, so the
# chord with 1.905 in clearance is 1.63 m and the bend check fails; no pair
# passes, so bendrig check exits 1.
set -e
rc=0
"$BENDRIG" check size/tight-blocks.yaml >"$TMP/out" 2>"$TMP/err" || rc=$?
test "$rc" = 1
test ! -s "$TMP/err"
grep -q '2-3/8 DP 4.85  2-7/8 DP 6.85           bend    FAIL' "$TMP/out"
grep -q '3 blocks of 2.360 m > chord 1.627 m' "$TMP/out"
grep -q '^no pair passes (1 checked)$' "$TMP/out"
# the bill of materials needs a passing pair
! grep -q 'bill of materials' "$TMP/out"
