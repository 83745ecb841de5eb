# bendrig simulate on a full design with `chain: field` (issue 5): the C-47
# string (1408.5 m survey + 1829.5 + 1099.6 m below = 4337.6 m) in 9.1 m
# joints is 476 joints plus a 6.0 m bottom joint (a remainder >= half a joint
# stays a joint) = 477 blocks; in 30 m joints 144 plus 17.6 m = 145 blocks.
set -e
"$BENDRIG" simulate sim/c47-field.yaml --format json >"$TMP/j9.json"
"$BENDRIG" simulate sim/c47-field.yaml --joint 30m --format json >"$TMP/j30.json"
count() { sed 's/.*"displacement":\[//; s/\].*//' "$1" | tr ',' '\n' | wc -l; }
test "$(count "$TMP/j9.json")" -eq 477
test "$(count "$TMP/j30.json")" -eq 145
# the static HKL (eqs. 59/63 per joint) barely depends on the joint length:
# within 1 % between 9.1 and 30 m joints
s9=$(sed 's/.*"hkl_static":\([^,]*\),.*/\1/' "$TMP/j9.json")
s30=$(sed 's/.*"hkl_static":\([^,]*\),.*/\1/' "$TMP/j30.json")
awk -v a="$s9" -v b="$s30" 'BEGIN { r = (a - b) / a; if (r < 0) r = -r; exit !(a > 1e5 && r < 0.01) }'
# --field on a file without a survey is an error
if "$BENDRIG" simulate ../../designs/thesis-chain.yaml --field 2>"$TMP/err"; then exit 1; fi
grep -q "a field chain needs a full design" "$TMP/err"
# a bad --joint is a usage error (status 2)
set +e
"$BENDRIG" simulate sim/c47-field.yaml --joint -3m 2>/dev/null
test $? -eq 2
