# A design whose only pair needs rigid 2.36 m blocks (thesis Table 6: three
# 2-7/8 in blocks) in the C-47 bend: the tightest lab radius is 6.86 m, so the
# exact chord 2 sqrt((D - d)(2R + d)) of a 2.875 in block in the 4.655 in API
# drift is 1.5796 m and the bend check fails; no pair
# passes, so bendrig check exits 1.
set -e
rc=0
"$BENDRIG" check size/tight-blocks.yaml >"$TMP/out" 2>"$TMP/err" || rc=$?
test "$rc" = 1
test ! -s "$TMP/err"
grep -q '2-3/8 DP 4.85  2-7/8 DP 6.85           bend    FAIL' "$TMP/out"
grep -q '3 blocks of 2.360 m > chord 1.5796 m' "$TMP/out"
grep -q '^no pair passes (1 checked)$' "$TMP/out"
# the bill of the closest pair says it is not for ordering
grep -q '^bill of materials: .* chain (FAIL: the pair fails a check; not for ordering)$' "$TMP/out"
