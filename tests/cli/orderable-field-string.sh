# field.string is the field pipe (issue 13 item 1): with the chains it had
# before `size --solve`, ISCWSA No. 1 passes only with the lighter 2-3/8 and
# 2-7/8 in field candidates, which used to be recommended; now none is, the
# check says why and exits 1, and the main job says FAIL.
set -e
D=../../designs/iscwsa1-buildup.yaml
S='lab.chain_pipes=[2-7/8 DP 6.85, 3-1/2 DP 9.50, 4 DP 11.85]'
rc=0
"$BENDRIG" check "$D" --model chord --set "$S" >"$TMP/check.txt" || rc=$?
test "$rc" = 1
tail -n 1 "$TMP/check.txt" | grep -qx 'no pair with the field pipe 3-1/2 DP 9.50 passes (4 of 9 pairs pass with other field candidates; bendrig size --solve says which chain would)'
# the bill is of the closest pair, which is not for ordering
grep -q '^bill of materials: 3-1/2 DP 9.50 in the field, .* (FAIL: the pair fails a check; not for ordering)$' "$TMP/check.txt"
rc=0
"$BENDRIG" design "$D" --model chord --set "$S" -o "$TMP/out" >"$TMP/design.txt" || rc=$?
test "$rc" = 1
grep -q '^closest:     3-1/2 DP 9.50 field pipe, .* chain: FAIL' "$TMP/design.txt"
# and with the solve's chains (the shipped file) its own string passes
"$BENDRIG" check "$D" --model chord | tail -n 1 | grep -qx '10 of 15 pairs pass; best: 3-1/2 DP 9.50 with a 3-1/2 DP 15.50 chain'
