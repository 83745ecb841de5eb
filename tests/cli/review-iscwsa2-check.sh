# The design a new user wrote from the man pages for a public survey
# (tests/data/review/iscwsa2-buildup.yaml, ISCWSA test well No. 2, first
# build 2000-3600 ft) keeps working: check exits 1, since its only chain
# heavy enough, the 4-3/4 DC, clears the 17 ppf casing's 4.767 in drift by
# 0.017 in (0.43 mm), below min_clearance 3 mm (fit FAIL), and the frictionless forces equal w * delta TVD, computed
# outside bendrig (python, minimum curvature over the published stations):
# TVD 1072.319 m at MD 3600 ft, 2991.924 m at TD 12500 ft, MD 2000 ft at
# 609.6 m (vertical above); w = 14.00 ppf * 9.81 * (1 - 10.5 ppg / 7850)
# = 20.8343 kg/m * 9.81 * 0.83972 = 171.626 N/m, so the lower force is
# 171.626 * 1919.605 = 329455 N, the upper 171.626 * 2382.324 = 408869 N
# and the static hookload 171.626 * 2991.924 = 513493 N.  The factor is
# 1600 ft / 10 m = 48.768.
set -e
st=0
"$BENDRIG" check review/iscwsa2-buildup.yaml >"$TMP/out" 2>"$TMP/err" || st=$?
test "$st" -eq 1
test ! -s "$TMP/err"
grep -q '^checks (model soft-string, factor 48.77)' "$TMP/out"
grep -q '^    4 DP 14.00 *4-3/4 DC *fit *FAIL .*clearance 0.4 mm below 3.0 mm (drift 121.1 mm' "$TMP/out"
tail -n 1 "$TMP/out" | grep -q 'no pair passes (15 checked)'
"$BENDRIG" drag review/iscwsa2-buildup.yaml --set field.friction=0 --format csv >"$TMP/drag.csv"
# (the CSV has every digit: rounded to newtons here)
awk -F, -v OFS=, '$1 == "4 DP 14.00" { for (i = 2; i <= 7; i++) $i = sprintf("%.0f", $i); print }' \
    "$TMP/drag.csv" >"$TMP/drag-n.csv"
grep -q '^4 DP 14.00,329455,408869,' "$TMP/drag-n.csv"
grep -q ',513493,513493,513493,' "$TMP/drag-n.csv" # then buckling (no hole given) and overpull
