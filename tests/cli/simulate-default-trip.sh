# A simulation block without `chain` simulates the designed rig, and without
# `block` its trip is the design's under the law (issue 12): 30 m / f =
# 0.4491 m in both laws, ending at 2 + 3 + 29.85 / 0.1 = 303.5 s (thesis) or
# 303.5 / sqrt(66.8) = 37.1339 s (froude); a field chain takes the field
# trip (30 m); a list of blocks still needs its block.
set -eu
fail() { echo "FAIL: $*"; exit 1; }
sed "s#c47-buildup-survey.csv#$srcdir/designs/c47-buildup-survey.csv#" \
    "$srcdir/designs/c47-buildup.yaml" >"$TMP/d.yaml"
printf 'simulation:\n  friction: { law: resisting }\n' >>"$TMP/d.yaml"
"$BENDRIG" simulate "$TMP/d.yaml" --format json >"$TMP/th.json"
grep -q '"travel":0.449101796' "$TMP/th.json" || fail "thesis travel: $(cat "$TMP/th.json")"
"$BENDRIG" simulate "$TMP/d.yaml" | tail -1 | grep -q '^303.5,0.449101796[0-9]*,' || fail "thesis end"
"$BENDRIG" simulate "$TMP/d.yaml" --set lab.scaling=froude | tail -1 |
    grep -q '^37.1338[0-9]*,0.449101796[0-9]*,' || fail "froude end"
# six simulated masses: the counterweight and the recommended chain's 5 blocks
grep -q '"displacement":\[[^],]*\(,[^],]*\)\{5\}\]' "$TMP/th.json" || fail "not the rig"
sed 's/^  friction: { law: resisting }$/  chain: field/' "$TMP/d.yaml" >"$TMP/f.yaml"
"$BENDRIG" simulate "$TMP/f.yaml" --format json | grep -q '"travel":30,' || fail "field trip"
# a field chain with no trip to default to
grep -v "^  trip:" "$TMP/f.yaml" >"$TMP/n.yaml"
rc=0
"$BENDRIG" simulate "$TMP/n.yaml" >"$TMP/out" 2>"$TMP/err" || rc=$?
[ "$rc" = 3 ] || fail "no trip: exit $rc"
grep -q 'no block motion (block:) and no field.trip' "$TMP/err" || fail "no trip: $(cat "$TMP/err")"
[ -s "$TMP/out" ] && fail "printed without a trip"
exit 0
