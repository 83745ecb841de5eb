# Without lab.casing and field.trip the fit and inside checks fail and name
# the missing key; check exits 1; size still prints the forces (JSON nulls
# for the trip).
set -e
rc=0
"$BENDRIG" check size/no-casing.yaml >"$TMP/out" 2>"$TMP/err" || rc=$?
test "$rc" = 1
grep -q 'fit    FAIL .*no lab casing given (lab.casing)' "$TMP/out"
grep -q 'inside    FAIL .*no trip distance given (field.trip)' "$TMP/out"
"$BENDRIG" size size/no-casing.yaml --model chord --format json >"$TMP/size.json"
grep -q '"trip":{"distance":null,"velocity":null}' "$TMP/size.json"
