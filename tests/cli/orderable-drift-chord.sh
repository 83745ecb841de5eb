# lab.casing.drift overrides the API drift; the bend rule is the exact chord
# 2 sqrt((D - d)(2R + d)): 2-7/8 in (d 0.073025 m) in D 4.78 in (0.121412 m)
# at R 6.862 m gives 2 sqrt(0.048387 x 13.797025) = 1.6341 m (issue 13 item 4).
# The same design without lab.low_side_max: 3 of 24 intervals, 12.4 % of the
# section, on the low side is above the default 10 %: high-side FAILs.
set -e
rc=0
"$BENDRIG" check orderable/c47-drift-id.yaml >"$TMP/out" || rc=$?
test "$rc" = 1
grep -q 'chord 1.6341 m at R 6.862 m (lab MD 6.912 m) in drift 121.4 mm' "$TMP/out"
grep -q 'clearance 48.4 mm >= 3.0 mm (drift 121.4 mm, block OD 73.0 mm)' "$TMP/out"
grep -q 'high-side    FAIL .*3 of 24 intervals on the low side, 12.4 % of the section (> 10 %); worst 60 N (lab) at MD 1038.5 m' "$TMP/out"
# the shipped example allows 15 %: the same intervals WARN
"$BENDRIG" check ../../designs/c47-buildup.yaml >"$TMP/c47"
grep -q 'high-side    WARN .*3 of 24 intervals on the low side, 12.4 % of the section (<= 15 %)' "$TMP/c47"
